"""The types of the machine-checked paper results.

A `Theorem` is one statement about the paper: its corrected form (corrections E1..E12), its published
form where that is false, or a mutation (a corrected form with one hypothesis weakened). Every
statement is checked the same way: `build()` returns the assertions of the *negation* of the
statement, and the solver decides them.

    unsat  -> the statement is proved (no counterexample exists)
    sat    -> the statement is refuted (the model is a counterexample)
    unknown, timeout, exception -> never a pass (only a proof counts)

A `NegatedStatement` keeps the parts of that negation apart, so that tests can check that the
hypotheses of a proved statement are satisfiable on their own (a proof from contradictory
hypotheses would be vacuous) and so that the witness-selection constraints of a published
counterexample are visible. (It is not a `backends.base.Query`, one labelled formula for a backend.)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import z3

Form = Literal["corrected", "published", "mutation"]
Expect = Literal["proved", "refuted"]
Verdict = Literal["proved", "refuted", "unknown", "error"]


@dataclass(frozen=True, slots=True)
class NegatedStatement:
    """The negation of a statement, in three labelled parts.

    `hypotheses`: the assumptions of the statement, with every universal axiom instantiated at the
    finitely many terms the proof uses (weakening an assumption is sound for a proof).
    `goal`: the negated conclusion (a disjunction when the statement has several parts).
    `witness`: only for published counterexamples: constraints that select the extremal model
    the correction quotes (e.g. "the gap closes at the maximal rate"). They only shrink the model set, so
    a model of all three parts is still a counterexample.
    """

    hypotheses: tuple[z3.BoolRef, ...]
    goal: z3.BoolRef
    witness: tuple[z3.BoolRef, ...] = ()

    def assertions(self) -> list[z3.BoolRef]:
        return [*self.hypotheses, self.goal, *self.witness]


@dataclass(frozen=True, slots=True)
class Theorem:
    """One machine-checked statement about the paper.

    `id` is stable (other code cites it); `paper` names the result by the paper's LaTeX counters
    (e.g. "Lem 4.2"); `erratum` the correction (e.g. "E1", docs/corrections/e1.md) or None; `note` is the human-readable
    statement, proof idea and what the solver proved; `build` returns the assertions of the
    negation; `scope` says where the statement is proved ("1-D", "any metric space", ...);
    `query` returns the same assertions split into parts (see `NegatedStatement`); `logic` is the
    SMT-LIB logic written into the .smt2 file (None: derived from the formula).
    """

    id: str
    paper: str
    erratum: str | None
    form: Form
    expect: Expect
    note: str
    build: Callable[[], list[z3.BoolRef]]
    scope: str = ""
    query: Callable[[], NegatedStatement] | None = None
    logic: str | None = None

    @property
    def title(self) -> str:
        """The first line of the note: the statement in one sentence."""
        return self.note.strip().splitlines()[0]


def theorem(
    *,
    id: str,
    paper: str,
    erratum: str | None,
    form: Form,
    expect: Expect,
    scope: str,
    note: str,
    query: Callable[[], NegatedStatement],
    logic: str | None = None,
) -> Theorem:
    """Make a `Theorem` whose `build` is the concatenation of the parts of `query`."""

    def build() -> list[z3.BoolRef]:
        return query().assertions()

    return Theorem(
        id=id,
        paper=paper,
        erratum=erratum,
        form=form,
        expect=expect,
        note=note.strip() + "\n",
        build=build,
        scope=scope,
        query=query,
        logic=logic,
    )


@dataclass(frozen=True, slots=True)
class TheoremResult:
    """What the solver said about one theorem.

    `counterexample` (for sat answers) maps every constant and every application of an
    uninterpreted function that occurs in the formula to its exact value in the model, as text
    (`"111/20"`, never a float), e.g. `{"c(3/10)": "111/20"}`.
    """

    id: str
    paper: str
    form: Form
    expected: Expect
    verdict: Verdict
    seconds: float
    counterexample: dict[str, str] | None
    detail: str

    @property
    def ok(self) -> bool:
        return self.verdict == self.expected
