"""The small interface every solver backend implements.

A `Query` is an existential question over the reals, built by an obligation as a sympy
formula. For a proof obligation the formula is the *negation* of the claim, so UNSAT proves it
and a model is a counterexample; for a witness (A is non-empty, a trajectory can leave A just
after the horizon) the formula is the claim itself and SAT is what is expected.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Protocol

import sympy

Status = Literal["sat", "unsat", "unknown", "error"]
Expected = Literal["unsat", "sat"]  # what a query should answer: UNSAT for a proof, SAT for a witness


@dataclass(frozen=True, slots=True)
class Query:
    name: str  # e.g. "admissible[0]": which part of the obligation this query discharges
    formula: sympy.Boolean
    expect: Expected
    variables: tuple[sympy.Symbol, ...] = ()  # whose values a model should report
    nonlinear_hint: bool | None = None  # None: the backend decides from the formula


@dataclass(frozen=True, slots=True)
class Answer:
    status: Status
    seconds: float
    smt2: str  # the exact text sent to the solver
    engine: str  # which solver and tactic answered, e.g. "z3 qfnra-nlsat"
    model: tuple[tuple[str, str], ...] = ()  # variable -> exact value ("p/q") or "~decimal" for algebraic
    reason: str = ""  # why unknown / error

    def value(self, name: str) -> str | None:
        for key, val in self.model:
            if key == name:
                return val
        return None


class Backend(Protocol):
    """A decision procedure for `Query`s. `unknown` and `error` are never a pass."""

    name: str

    def begin(self) -> None:
        """A new spec: the answers from now on depend on no query asked before (its models,
        and so its counterexamples, are the same whichever specs were checked first)."""

    def solve(self, query: Query, timeout_s: float) -> Answer: ...

    def close(self) -> None: ...
