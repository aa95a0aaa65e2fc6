"""The SDP of a `Program`, built directly in cvxpy: the numeric candidate, nothing more.

One symmetric matrix variable per Gram block, each >= margin * I; one linear equation per
monomial (coefficient matching, as sparse matrices so cvxpy sees a few large products rather
than thousands of small expressions); the objective is the integral of q over the box.
CLARABEL first, called directly (`blocks.py`), SCS through cvxpy when CLARABEL fails. Any status but optimal is a failure; even an optimal
solution is only a candidate until `rounding.py` and the exact checker accept it (STYLE 3:
OPTIMAL_INACCURATE is not a proof, and neither is OPTIMAL).

cvxpy is imported only for the SCS fallback, inside the function: a spec whose programs CLARABEL
solves never pays for it (about a second of import).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .certificate import Monomial
from .problem import Program

SOLVERS = ("CLARABEL", "SCS")


@dataclass(frozen=True, slots=True)
class Numeric:
    solver: str
    status: str
    seconds: float
    q: np.ndarray | None  # coefficients of program.q_monomials
    multipliers: tuple[tuple[np.ndarray, ...], ...]  # per premise, per block
    sigma: tuple[np.ndarray, ...]
    objective: float | None = None

    @property
    def ok(self) -> bool:
        return self.status in ("optimal", "optimal_inaccurate") and self.q is not None


def solve(program: Program, margin: float, solvers: tuple[str, ...] = SOLVERS) -> Numeric:
    """The first solver's optimal answer, or the last failure."""
    last = None
    for name in solvers:
        last = _clarabel(program, margin) if name == "CLARABEL" else _solve_with(program, margin, name)
        if last.ok:
            return last
    return last


def _clarabel(program: Program, margin: float) -> Numeric:
    """The same program handed to Clarabel directly (`blocks.py`: no cvxpy import on the way)."""
    from .blocks import BlockSdp, solve_blocks

    rows: dict[Monomial, int] = {}

    def row(m: Monomial) -> int:
        return rows.setdefault(m, len(rows))

    entries, sizes = [], []
    grams = [(block, premise.poly) for premise in program.premises for block in premise.blocks]
    zero = (0,) * (2 * program.problem.n)
    grams += [(block, {zero: 1.0}) for block in program.sigma]
    for k, (block, poly) in enumerate(grams):
        sizes.append(len(block))
        entries += [(row(tuple(a + b + p for a, b, p in zip(za, zb, pm))), k, i, j, float(c))
                    for i, za in enumerate(block) for j, zb in enumerate(block) for pm, c in poly.items()]
    free = [(row(m), v, 1.0) for v, m in enumerate(program.q_monomials)]
    for m in program.target:
        row(m)
    row(zero)
    b = np.zeros(len(rows))
    for m, c in program.target.items():
        b[rows[m]] = float(c)
    b[rows[zero]] -= margin  # g(x + u) - q - margin: the shrink that leaves room for rounding
    moments = np.array([float(m) for m in program.moments])
    found = solve_blocks(BlockSdp(len(rows), tuple(sizes), tuple(entries), tuple(free), len(free), b, moments, margin),
                         tolerance=1e-8)
    status = ("optimal" if found.status == "Solved" else "optimal_inaccurate" if found.ok
              else "infeasible" if "Infeasible" in found.status else found.status.lower())
    if not found.ok:
        return Numeric("CLARABEL", status, found.seconds, None, (), ())
    multipliers, k = [], 0
    for premise in program.premises:
        multipliers.append(tuple(found.blocks[k:k + len(premise.blocks)]))
        k += len(premise.blocks)
    return Numeric("CLARABEL", status, found.seconds, found.free, tuple(multipliers), tuple(found.blocks[k:]),
                   float(moments @ found.free))


def _solve_with(program: Program, margin: float, solver: str) -> Numeric:
    import cvxpy as cp
    import scipy.sparse as sp

    start = time.perf_counter()
    rows: dict[Monomial, int] = {}

    def row(m: Monomial) -> int:
        return rows.setdefault(m, len(rows))

    triplets = []  # per block variable: (size, [(row, col, value)])
    for premise in program.premises:
        for block in premise.blocks:
            entries = [(row(tuple(a + b + p for a, b, p in zip(za, zb, pm))), i + j * len(block), coeff)
                       for i, za in enumerate(block) for j, zb in enumerate(block) for pm, coeff in premise.poly.items()]
            triplets.append((len(block), entries))
    for block in program.sigma:
        entries = [(row(tuple(a + b for a, b in zip(za, zb))), i + j * len(block), 1.0)
                   for i, za in enumerate(block) for j, zb in enumerate(block)]
        triplets.append((len(block), entries))
    q_rows = [row(m) for m in program.q_monomials]
    zero = (0,) * (2 * program.problem.n)
    for m in program.target:
        row(m)
    row(zero)
    b = np.zeros(len(rows))
    for m, c in program.target.items():
        b[rows[m]] = float(c)
    b[rows[zero]] -= margin  # g(x + u) - q - margin: the shrink that leaves room for rounding

    variables, lhs, constraints = [], 0, []
    for size, entries in triplets:
        x = cp.Variable((size, size), symmetric=True)
        r, c, v = zip(*entries)
        a = sp.csr_matrix((np.array(v, dtype=float), (r, c)), shape=(len(rows), size * size))
        lhs = lhs + a @ cp.vec(x, order="F")
        constraints.append(x >> margin * np.eye(size))
        variables.append(x)
    q = cp.Variable(len(q_rows))
    aq = sp.csr_matrix((np.ones(len(q_rows)), (q_rows, range(len(q_rows)))), shape=(len(rows), len(q_rows)))
    constraints.append(lhs + aq @ q == b)
    moments = np.array([float(m) for m in program.moments])
    problem = cp.Problem(cp.Maximize(moments @ q), constraints)
    try:
        problem.solve(solver=solver)
    except cp.error.SolverError as exc:
        return Numeric(solver, f"solver error: {exc}", time.perf_counter() - start, None, (), ())
    seconds = time.perf_counter() - start
    if q.value is None:
        return Numeric(solver, str(problem.status), seconds, None, (), ())
    values = [np.array(x.value) for x in variables]
    multipliers, k = [], 0
    for premise in program.premises:
        multipliers.append(tuple(values[k:k + len(premise.blocks)]))
        k += len(premise.blocks)
    return Numeric(solver, str(problem.status), seconds, np.array(q.value), tuple(multipliers), tuple(values[k:]),
                   float(problem.value))
