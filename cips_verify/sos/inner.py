"""The SOS inner set of one eroded constraint: solve, round, check exactly, back off.

`inner_set` returns a certificate only after the exact checker (`verify.py`) accepts it.
When the rounded candidate fails (typically: the projected Gram matrix is not PSD), the SDP is
solved again with a larger margin, i.e. q shrunk further and the Gram matrices pushed further
inside the PSD cone; every attempt is recorded so the report can say what happened.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from .blocks import refusal, remedy
from .certificate import Certificate
from .problem import ErosionProblem, Program, compile_program
from .rounding import candidate
from .sdp import size, solve
from .verify import failure

MARGINS = (1e-6, 1e-5, 1e-4, 1e-3)


@dataclass(frozen=True, slots=True)
class Attempt:
    margin: float
    solver: str
    status: str
    solve_seconds: float
    check_seconds: float
    outcome: str  # "verified" or why not


@dataclass(frozen=True, slots=True)
class InnerSet:
    certificate: Certificate | None  # exact and verified, or None
    attempts: tuple[Attempt, ...]
    program: Program
    seconds: float

    @property
    def reason(self) -> str:
        """Why there is no certificate (the last attempt's outcome)."""
        return self.attempts[-1].outcome if self.attempts else "no attempt"

    def describe(self) -> str:
        shown = "; ".join(f"margin {a.margin:g}: {a.solver} {a.status}, {a.outcome}" for a in self.attempts)
        blocks = sorted((len(b) for b in self.program.sigma), reverse=True)
        return f"degree {self.program.degree}, {len(self.program.group)} sign flip(s), SOS blocks {blocks}; {shown}"


def inner_set(problem: ErosionProblem, margins: tuple[float, ...] = MARGINS, memory: int | None = None) -> InnerSet:
    """`memory`: the SDP's ceiling in bytes (default `blocks.memory_limit`); above it the
    answer is no inner set, with the estimate and what would shrink it."""
    start = time.perf_counter()
    program = compile_program(problem)
    attempts = []
    refused = refusal(size(program), memory)
    for margin in margins:
        if refused is None:
            numeric = solve(program, margin)
            if numeric.status.startswith("too large"):
                refused = numeric.status.removeprefix("too large: ")
        if refused is not None:  # the same size at every margin
            attempts.append(
                Attempt(margin, "none", "too large", 0.0, 0.0, f"{refused}; {remedy(program.degree, len(program.group))}")
            )
            break
        if not numeric.ok:
            attempts.append(Attempt(margin, numeric.solver, numeric.status, numeric.seconds, 0.0, "no numeric solution"))
            if numeric.status.startswith("infeasible"):
                break  # a larger margin only shrinks the feasible set
            continue
        t = time.perf_counter()
        cert, why = candidate(program, numeric)
        if cert is not None:
            why = failure(cert) or ""
        check = time.perf_counter() - t
        attempts.append(Attempt(margin, numeric.solver, numeric.status, numeric.seconds, check, why or "verified"))
        if not why:
            return InnerSet(cert, tuple(attempts), program, time.perf_counter() - start)
    return InnerSet(None, tuple(attempts), program, time.perf_counter() - start)
