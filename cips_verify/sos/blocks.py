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
# Memory: every PSD cone of svec length t puts dense t x t float64 matrices into Clarabel's KKT
# system and its factor (the 24-D peanut's one 325-monomial block, t = 52975, died allocating
# exactly 8 t^2 = 22450805000 bytes; the 16-D one's 153 block, t = 11781, held 7.3 GB, about
# DENSE_COPIES such matrices); the sparse rest costs about SPARSE bytes per nonzero and row.
DENSE_COPIES = 7
SPARSE = 200
FALLBACK = 4 * 2**30  # the limit when /proc/meminfo cannot be read


@dataclass(frozen=True, slots=True)
class Size:
    """What an SDP will cost before it is built: its Gram blocks, equations and an upper
    estimate of the solver's memory (`estimate`)."""

    sizes: tuple[int, ...]
    rows: int
    entries: int
    bytes: int

    def describe(self) -> str:
        largest = max(self.sizes, default=0)
        return (
            f"about {self.bytes / 2**30:.3g} GiB (Gram blocks up to {largest} monomials, {len(self.sizes)} blocks, "
            f"{self.rows} equations)"
        )


def estimate(sizes: tuple[int, ...], rows: int, entries: int = 0) -> Size:
    """The solver's memory for Gram blocks of these sizes, `rows` equations and `entries`
    coefficients: the dense KKT parts of the PSD cones, plus the sparse rest."""
    svec = [s * (s + 1) // 2 for s in sizes]
    dense = sum(t * t for s, t in zip(sizes, svec) if s > 2)  # 1x1 and 2x2 blocks are cheap cones (`_cone`)
    sparse = entries + rows + 2 * sum(svec)
    return Size(tuple(sizes), rows, entries, 8 * DENSE_COPIES * dense + SPARSE * sparse)


def memory_limit() -> int:
    """The default ceiling of one SDP's memory: half of MemAvailable, else FALLBACK."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024 // 2
    except (OSError, ValueError, IndexError):
        pass
    return FALLBACK


def refusal(size: Size, memory: int | None = None) -> str | None:
    """Why an SDP of this size is not solved (it would not fit in `memory` bytes, default
    `memory_limit()`), or None when it may be."""
    limit = memory_limit() if memory is None else memory
    if size.bytes <= limit:
        return None
    return f"the SDP needs {size.describe()}, above the memory limit of {limit / 2**30:.3g} GiB"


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


def remedy(degree: int, flips: int) -> str:
    """What would shrink a refused program of this SOS degree, split by this many sign flips."""
    split = (
        f"{flips} sign flip(s) of the constraint already split it into blocks"
        if flips
        else "no sign flip of the constraint was found to split it into blocks"
    )
    return f"a lower sos.degree than {degree} would shrink it ({split})"


def solve_blocks(sdp: BlockSdp, tolerance: float = 1e-10, memory: int | None = None) -> BlockSolution:
    """Clarabel's answer, or status "TooLarge: <why>" without solving when the estimate is above
    the memory limit (`refusal`): an allocation failure inside the solver aborts the process."""
    start = time.perf_counter()
    why = refusal(estimate(sdp.sizes, sdp.rows, len(sdp.entries)), memory)
    if why is not None:
        return BlockSolution(f"TooLarge: {why}", 0.0, (), np.zeros(0), 0.0)
    clarabel = optional("clarabel", PURPOSE)
    sp = optional("scipy.sparse", PURPOSE)

    offsets, k = [], 0
    for size in sdp.sizes:
        offsets.append(k)
        k += size * (size + 1) // 2
    first_free = k
    fixed = sdp.margin  # None exactly when the margin t is a variable, at t_index
    t_index = first_free + sdp.nfree if fixed is None else None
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
            b.append(-fixed * diagonal if fixed is not None else 0.0)
            at += 1
        cones.append(cone)
    q = np.zeros(nvars)
    q[first_free : first_free + sdp.nfree] = -sdp.objective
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
    margin = float(fixed) if fixed is not None else float(x[t_index])
    return BlockSolution(
        str(found.status), time.perf_counter() - start, tuple(blocks), x[first_free : first_free + sdp.nfree], margin
    )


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
