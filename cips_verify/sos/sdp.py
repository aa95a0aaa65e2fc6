"""The SDP of a `Program`: the numeric candidate, nothing more.

One Gram block per block of each premise's multiplier and of the free SOS term, each >= margin
* I; one linear equation per monomial (coefficient matching); the objective is the integral of
q over the box (divided by a power of two: `block_sdp`). `block_sdp` builds it once, as the
`BlockSdp` of `blocks.py`; CLARABEL solves it directly, with no modelling layer (the
canonicalisation cost more than the solve), and cvxpy is the readable fallback, and the road
to SCS, for the same block SDP when CLARABEL fails. Any status but optimal is a failure; even an optimal solution is only a candidate until
`rounding.py` and the exact checker accept it (OPTIMAL_INACCURATE is not a proof, and
neither is OPTIMAL).

cvxpy is imported only for the fallback, inside the function: a spec whose programs CLARABEL
solves never pays for it (about a second of import).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..foundation.errors import optional
from . import isolated
from .blocks import PURPOSE, BlockSdp, Size, estimate, refusal, solve_blocks
from .certificate import Monomial
from .polys import power_of_two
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


def size(program: Program) -> Size:
    """The program's SDP size and memory estimate (`blocks.estimate`; the margin changes neither)."""
    sdp = block_sdp(program, 0.0)
    return estimate(sdp.sizes, sdp.rows, len(sdp.entries))


def solve(program: Program, margin: float, solvers: tuple[str, ...] = SOLVERS) -> Numeric:
    """The first solver's optimal answer, or the last failure; status "too large: <why>" and no
    solver at all (not the fallback either) when the SDP's memory estimate is above the
    machine's limit (`blocks.refusal`; `inner.inner_set` asks first, with its own limit)."""
    sdp = block_sdp(program, margin)
    why = refusal(estimate(sdp.sizes, sdp.rows, len(sdp.entries)))
    if why is not None:
        return Numeric("none", f"too large: {why}", 0.0, None, (), ())
    last = Numeric("none", "no solver named", 0.0, None, (), ())
    for name in solvers:
        last = _clarabel(program, sdp) if name == "CLARABEL" else _cvxpy(program, sdp, name)
        if last.ok or last.status.startswith("crashed"):  # a crash (an abort) would recur in the fallback, in this process
            return last
    return last


def block_sdp(program: Program, margin: float) -> BlockSdp:
    """The program's coefficient matching as one block SDP, Gram blocks in the order of the
    premises' blocks and then the free SOS term's; the free variables are q's coefficients.

    Every Gram block is >= margin * I and the constant is shrunk by the margin (g(x + u) - q -
    margin): the room the rounding needs (`rounding.py`)."""
    rows: dict[Monomial, int] = {}

    def row(m: Monomial) -> int:
        return rows.setdefault(m, len(rows))

    zero = (0,) * (2 * program.problem.n)
    grams = [(block, premise.poly) for premise in program.premises for block in premise.blocks]
    grams += [(block, {zero: Fraction(1)}) for block in program.sigma]
    entries = [
        (row(tuple(a + b + p for a, b, p in zip(za, zb, pm))), k, i, j, float(c))
        for k, (block, poly) in enumerate(grams)
        for i, za in enumerate(block)
        for j, zb in enumerate(block)
        for pm, c in poly.items()
    ]
    free = [(row(m), v, 1.0) for v, m in enumerate(program.q_monomials)]
    for m in (*program.target, zero):
        row(m)
    b = np.zeros(len(rows))
    for m, c in program.target.items():
        b[rows[m]] = float(c)
    b[rows[zero]] -= margin
    # the integral over [-1, 1]^n grows as 2^n (the constant's moment): at 24-D, 2^24 against
    # coefficients <= 1 left Clarabel at InsufficientProgress and NumericalError, and SCS took
    # 130 s; divided by the power of two above the largest moment (the same optimum) it solves
    # in 19 s
    scale = power_of_two(max((abs(m) for m in program.moments), default=Fraction(1)) or Fraction(1))
    moments = np.array([float(m / scale) for m in program.moments])
    return BlockSdp(
        len(rows), tuple(len(block) for block, _ in grams), tuple(entries), tuple(free), len(free), b, moments, margin
    )


def _numeric(
    program: Program, solver: str, status: str, seconds: float, q: np.ndarray, grams: list[np.ndarray], objective: float
) -> Numeric:
    """The Gram matrices handed back per premise (in `block_sdp`'s order), the rest to sigma."""
    multipliers, k = [], 0
    for premise in program.premises:
        multipliers.append(tuple(grams[k : k + len(premise.blocks)]))
        k += len(premise.blocks)
    return Numeric(solver, status, seconds, q, tuple(multipliers), tuple(grams[k:]), objective)


def _clarabel(program: Program, sdp: BlockSdp) -> Numeric:
    """The block SDP handed to Clarabel directly (`blocks.py`: no cvxpy import on the way), in a
    child process when it is large (`isolated`: an interrupt ends it at once, an abort is a failure)."""
    try:
        found = isolated.run(solve_blocks, sdp, 1e-8, estimate=estimate(sdp.sizes, sdp.rows, len(sdp.entries)).bytes)
    except isolated.Crashed as why:
        return Numeric("CLARABEL", f"crashed: {why}", 0.0, None, (), ())
    status = (
        "optimal"
        if found.status == "Solved"
        else "optimal_inaccurate"
        if found.ok
        else "infeasible"
        if "Infeasible" in found.status
        else found.status.lower()
    )
    if not found.ok:
        return Numeric("CLARABEL", status, found.seconds, None, (), ())
    return _numeric(program, "CLARABEL", status, found.seconds, found.free, list(found.blocks), float(sdp.objective @ found.free))


def _cvxpy(program: Program, sdp: BlockSdp, solver: str) -> Numeric:
    """The same block SDP through cvxpy: the readable fallback, and the road to SCS."""
    cp = optional("cvxpy", PURPOSE)
    sp = optional("scipy.sparse", PURPOSE)

    start = time.perf_counter()
    if sdp.margin is None:  # block_sdp always fixes the margin; a maximised one is distance.py's alone
        raise ValueError("the cvxpy fallback solves a block SDP of fixed margin only")
    per_block: list[list[tuple[int, int, float]]] = [[] for _ in sdp.sizes]
    for row, k, i, j, c in sdp.entries:
        per_block[k].append((row, i + j * sdp.sizes[k], c))
    variables, lhs, constraints = [], 0, []
    for size, entries in zip(sdp.sizes, per_block):
        x = cp.Variable((size, size), symmetric=True)
        rows, cols, values = zip(*entries)
        a = sp.csr_matrix((np.array(values), (rows, cols)), shape=(sdp.rows, size * size))
        lhs = lhs + a @ cp.vec(x, order="F")
        constraints.append(x >> sdp.margin * np.eye(size))
        variables.append(x)
    q = cp.Variable(sdp.nfree)
    rows, cols, values = zip(*sdp.free)
    constraints.append(lhs + sp.csr_matrix((values, (rows, cols)), shape=(sdp.rows, sdp.nfree)) @ q == sdp.b)
    problem = cp.Problem(cp.Maximize(sdp.objective @ q), constraints)
    try:
        problem.solve(solver=solver)
    except cp.error.SolverError as exc:
        return Numeric(solver, f"solver error: {exc}", time.perf_counter() - start, None, (), ())
    seconds = time.perf_counter() - start
    if q.value is None:
        return Numeric(solver, str(problem.status), seconds, None, (), ())
    return _numeric(
        program,
        solver,
        str(problem.status),
        seconds,
        np.array(q.value),
        [np.array(x.value) for x in variables],
        float(problem.value),
    )
