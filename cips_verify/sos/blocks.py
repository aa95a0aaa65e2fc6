"""A block SDP in Clarabel's standard form, without a modelling layer (off the critical path).

cvxpy costs about a second to import, more than the SOS programs of a 2-D spec take to solve,
so the programs are handed to Clarabel directly: the decision vector is the scaled upper
triangles svec(X_k) of the Gram blocks (off-diagonals times sqrt 2, column-major, Clarabel's
PSD triangle cone), then free variables, then optionally a common margin t; the constraints are
the coefficient-matching equations (zero cone), X_k - m I in the PSD cone (m the fixed margin,
or t), and t <= 1. Sign-flip symmetry leaves many 1x1 and 2x2 blocks; those go to the cheaper
nonnegative and second-order cones, which hold exactly the same matrices (a third off the
Clarabel time of the 3-D degree-6 peanut; for speed). The answer is numeric, a candidate only
(`rounding.py`, `verify.py`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from ..foundation.errors import optional

ROOT2 = math.sqrt(2.0)
PURPOSE = "the SOS solve (a bounded non-convex A)"  # what `optional` says needs the solver
# Iterative refinement polishes every KKT solve: a third of Clarabel's time on the 3-D degree-6
# peanut, and not needed at the 1e-8 of the inner-set programs (same optimum to 1e-11; the
# exact check decides anyway). The 1e-12 programs that maximise a margin keep it.
REFINE_BELOW = 1e-9


@dataclass(frozen=True, slots=True)
class BlockSdp:
    rows: int  # coefficient-matching equations
    sizes: tuple[int, ...]  # one PSD Gram block each
    entries: tuple[tuple[int, int, int, int, float], ...]  # (row, block, i, j, c): c * X_block[i, j] enters row
    free: tuple[tuple[int, int, float], ...]  # (row, variable, c): c * f_variable enters row
    nfree: int
    b: np.ndarray  # right-hand sides
    objective: np.ndarray  # maximise objective . f
    margin: float | None  # X_k >= margin I; None: maximise a common margin t <= 1 instead


@dataclass(frozen=True, slots=True)
class BlockSolution:
    status: str
    seconds: float
    blocks: tuple[np.ndarray, ...]
    free: np.ndarray
    margin: float

    @property
    def ok(self) -> bool:
        return self.status in ("Solved", "AlmostSolved")


def solve_blocks(sdp: BlockSdp, tolerance: float = 1e-10) -> BlockSolution:
    clarabel = optional("clarabel", PURPOSE)
    sp = optional("scipy.sparse", PURPOSE)

    start = time.perf_counter()
    offsets, k = [], 0
    for size in sdp.sizes:
        offsets.append(k)
        k += size * (size + 1) // 2
    first_free = k
    t_index = first_free + sdp.nfree if sdp.margin is None else None
    nvars = first_free + sdp.nfree + (1 if t_index is not None else 0)

    def slot(block: int, i: int, j: int) -> int:
        i, j = min(i, j), max(i, j)
        return offsets[block] + j * (j + 1) // 2 + i

    rows, cols, vals = [], [], []
    for row, block, i, j, c in sdp.entries:
        rows.append(row)
        cols.append(slot(block, i, j))
        vals.append(c if i == j else c / ROOT2)
    for row, var, c in sdp.free:
        rows.append(row)
        cols.append(first_free + var)
        vals.append(c)
    b = list(sdp.b)
    cones = [clarabel.ZeroConeT(sdp.rows)]
    at = sdp.rows
    for block, size in enumerate(sdp.sizes):  # s = M svec(X - m I) in the block's cone
        transform, cone = _cone(size)
        for combination in transform:
            diagonal = 0.0
            for i, j, c in combination:
                rows.append(at)
                cols.append(slot(block, i, j))
                vals.append(-c)
                diagonal += c if i == j else 0.0
            if diagonal and t_index is not None:
                rows.append(at)
                cols.append(t_index)
                vals.append(diagonal)
            b.append(-sdp.margin * diagonal if t_index is None else 0.0)
            at += 1
        cones.append(cone)
    q = np.zeros(nvars)
    q[first_free:first_free + sdp.nfree] = -sdp.objective
    if t_index is not None:  # t <= 1
        rows.append(at)
        cols.append(t_index)
        vals.append(1.0)
        b.append(1.0)
        at += 1
        cones.append(clarabel.NonnegativeConeT(1))
        q[t_index] = -1.0
    a = sp.csc_matrix((vals, (rows, cols)), shape=(at, nvars))
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_gap_abs = settings.tol_gap_rel = settings.tol_feas = tolerance
    settings.max_iter = 200
    settings.iterative_refinement_enable = tolerance < REFINE_BELOW
    solver = clarabel.DefaultSolver(sp.csc_matrix((nvars, nvars)), q, a, np.array(b), cones, settings)
    found = solver.solve()
    x = np.array(found.x)
    blocks = []
    for block, size in enumerate(sdp.sizes):
        m = np.zeros((size, size))
        for j in range(size):
            for i in range(j + 1):
                v = x[slot(block, i, j)]
                m[i, j] = m[j, i] = v if i == j else v / ROOT2
        blocks.append(m)
    margin = float(x[t_index]) if t_index is not None else float(sdp.margin)
    return BlockSolution(str(found.status), time.perf_counter() - start, tuple(blocks),
                         x[first_free:first_free + sdp.nfree], margin)


def _cone(size: int):
    """The cone of one Gram block and the rows M that map svec(X) into it: a 1x1 block is a
    nonnegative number, a 2x2 one [[a, b], [b, c]] is PSD iff (a + c, a - c, 2b) is in the
    second-order cone (cheaper for the solver than a PSD cone), larger ones stay PSD cones.
    Each row of M is a list of (i, j, c): c times svec's entry for X[i, j]."""
    clarabel = optional("clarabel", PURPOSE)

    if size == 1:
        return [[(0, 0, 1.0)]], clarabel.NonnegativeConeT(1)
    if size == 2:
        return [[(0, 0, 1.0), (1, 1, 1.0)], [(0, 0, 1.0), (1, 1, -1.0)], [(0, 1, ROOT2)]], clarabel.SecondOrderConeT(3)
    return [[(i, j, 1.0)] for j in range(size) for i in range(j + 1)], clarabel.PSDTriangleConeT(size)
