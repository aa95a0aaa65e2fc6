"""Labelled obligations and their results, and the one road every decision takes.

Every obligation has a stable id (`erosion.soundness`), the paper result it discharges, the
correction that applies (E1..E12, docs/corrections/), and the machine-checked theorem in proofs/ that justifies the
step from "these queries are UNSAT" to "the runtime is safe". Its verdict is one of four:
only `proved` counts; `unknown` (timeouts included) and `error` are never a pass.

Every query an obligation asks goes through the `Backend` protocol and is charged against the
obligation's `Budget` (`ask`; `discharge` for a list), follow-ups for a clearer counterexample
included, so `--timeout` bounds the whole obligation. Every query kept as evidence is recorded
one way (`sent`, or `decided` for an exact check that needed no solver), with the SMT-LIB2 text
of its formula, so a certificate lists what was shown whichever way it was decided.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from enum import StrEnum
from typing import TYPE_CHECKING

from ..backends.base import Answer, Backend, Query
from ..backends.z3_translate import smt2
from ..foundation.errors import Location

if TYPE_CHECKING:
    from ..model import Model
    from ..quantities.derive import Quantities


class Verdict(StrEnum):
    PROVED = "proved"
    REFUTED = "refuted"
    UNKNOWN = "unknown"
    ERROR = "error"


@dataclass(frozen=True, slots=True)
class Sent:
    """One query as sent and answered: the evidence behind a verdict."""

    name: str
    expect: str
    status: str
    engine: str
    seconds: float
    smt2: str
    reason: str = ""
    certificate: str = ""  # JSON of the exact certificate that decided it without a solver (sos.certificate)
    exit_witness: tuple[tuple[str, ...], tuple[str, ...] | None] | None = None  # an exact exit (u, the reset of the set it
    # starts from or None for the reset point), exact strings: the kernel's upper end of an SOS horizon (`brackets`)


@dataclass(frozen=True, slots=True)
class Result:
    id: str
    title: str
    paper: str
    erratum: str | None
    proof: str | None  # theorem id in proofs/ (cips_verify.theorems)
    verdict: Verdict
    seconds: float
    summary: str  # one line: what was shown, with the key numbers
    counterexample: str | None = None  # numbers a person can check by hand
    witness: tuple[tuple[str, str], ...] = ()  # exact values behind a counterexample or witness
    location: Location | None = None
    sent: tuple[Sent, ...] = ()


@dataclass(frozen=True, slots=True)
class Meta:
    """The labels of an obligation, written once next to its code."""

    id: str
    title: str
    paper: str
    erratum: str | None = None
    proof: str | None = None


@dataclass(slots=True)
class Outcome:
    """What running a list of queries gave: the combined verdict and the first failure."""

    verdict: Verdict
    sent: list[Sent] = field(default_factory=list)
    answers: list[Answer] = field(default_factory=list)
    failed: tuple[Query, Answer] | None = None
    seconds: float = 0.0

    def failure(self) -> tuple[Query, Answer]:
        """The first query that did not answer as expected, with its answer: `discharge` records
        one with every verdict but PROVED (for REFUTED, the answer's model is the
        counterexample). Asked of an outcome without one (built by hand, or proved) it raises: the
        caller read a failure that was never there."""
        if self.failed is None:
            raise ValueError(f"a {self.verdict.value} outcome without a failing query has no failure to show")
        return self.failed


@dataclass(frozen=True, slots=True)
class Budget:
    """One obligation's seconds (docs/reference/cli.md: `--timeout`, per obligation, shared by its queries):
    every query of the obligation is charged against the time since it began, and a query
    asked once it has run out is unknown, never a pass."""

    seconds: float
    started: float  # time.monotonic() when the obligation began

    @classmethod
    def starting(cls, seconds: float) -> Budget:
        return cls(seconds, time.monotonic())

    def spent(self) -> float:
        return time.monotonic() - self.started

    def left(self) -> float:
        return self.seconds - self.spent()


def ask(backend: Backend, query: Query, budget: Budget, most: float | None = None) -> Answer:
    """The backend's answer to one query within what is left of the obligation's budget (and
    within `most` seconds, for a question that should not take all of it)."""
    left = budget.left()
    if left <= 0:
        return Answer("unknown", 0.0, "", "none", (), f"the obligation's {budget.seconds:g} s budget ran out")
    return backend.solve(query, left if most is None else min(left, most))


def sent(query: Query, answer: Answer) -> Sent:
    """A solver's answer to `query`, as the certificate records it."""
    return Sent(query.name, query.expect, answer.status, answer.engine, answer.seconds, answer.smt2, answer.reason)


def decided(
    query: Query,
    status: str,
    engine: str,
    seconds: float,
    reason: str = "",
    certificate: str = "",
    exit_witness: tuple[tuple[str, ...], tuple[str, ...] | None] | None = None,
) -> Sent:
    """`query` decided without a solver (an exact certificate, witness or comparison), recorded
    as a solver's answer is: with the SMT-LIB2 text a backend would have been sent. Raises
    SolverError for a formula that has no such text (evidence must name what it decides)."""
    return Sent(
        query.name, query.expect, status, engine, seconds, smt2(query.formula, query.variables), reason, certificate, exit_witness
    )


def discharge(backend: Backend, queries: list[Query], budget: Budget | float) -> Outcome:
    """Run queries in order (cheapest first, as given) within one time budget, and combine
    their answers. A number of seconds starts a budget of its own, for an obligation that
    discharges once.

    A query whose answer is the opposite of what it expects refutes the obligation and stops
    the run: the model is the counterexample. Unknown and error answers are kept and make the
    obligation unknown or error unless a later query refutes it.
    """
    start = time.monotonic()
    budget = budget if isinstance(budget, Budget) else Budget(budget, start)
    outcome = Outcome(Verdict.PROVED)
    for query in queries:
        answer = ask(backend, query, budget)
        outcome.answers.append(answer)
        outcome.sent.append(sent(query, answer))
        if answer.status == query.expect:
            continue
        if answer.status in ("sat", "unsat"):
            outcome.verdict = Verdict.REFUTED
            outcome.failed = (query, answer)
            break
        if answer.status == "error":
            outcome.verdict = Verdict.ERROR
        elif outcome.verdict is Verdict.PROVED:
            outcome.verdict = Verdict.UNKNOWN
        if outcome.failed is None:
            outcome.failed = (query, answer)
    outcome.seconds = time.monotonic() - start
    return outcome


def result(meta: Meta, outcome: Outcome | None, verdict: Verdict, summary: str, **extra) -> Result:
    """A Result carrying the obligation's labels and the evidence of its queries."""
    return Result(
        id=meta.id,
        title=meta.title,
        paper=meta.paper,
        erratum=meta.erratum,
        proof=meta.proof,
        verdict=verdict,
        seconds=outcome.seconds if outcome else extra.pop("seconds", 0.0),
        summary=summary,
        sent=tuple(outcome.sent) if outcome else (),
        **extra,
    )


@dataclass(frozen=True, slots=True)
class Context:
    """What every obligation may read: the model, its exact quantities, the backend, each
    obligation's budget in seconds, and whether to measure what is not evidence (`volume`: the
    SOS inner sets' Monte Carlo volume ratio; off by default, no verdict rests on it)."""

    model: Model
    quantities: Quantities
    backend: Backend
    timeout_s: float
    volume: bool = False

    def budget(self) -> Budget:
        """A fresh budget for one obligation, started now."""
        return Budget.starting(self.timeout_s)
