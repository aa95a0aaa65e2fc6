"""Labelled obligations and their results.

Every obligation has a stable id (`erosion.soundness`), the paper result it discharges, the
ERRATA item that corrects it, and the machine-checked theorem in proofs/ that justifies the
step from "these queries are UNSAT" to "the runtime is safe". Its verdict is one of four:
only `proved` counts; `unknown` (timeouts included) and `error` are never a pass.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from enum import StrEnum
from typing import TYPE_CHECKING

from ..backends.base import Answer, Backend, Query
from ..errors import Location

if TYPE_CHECKING:
    from ..model import Model
    from ..quantities import Quantities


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


def discharge(backend: Backend, queries: list[Query], timeout_s: float) -> Outcome:
    """Run queries in order (cheapest first, as given) within one time budget, and combine
    their answers.

    A query whose answer is the opposite of what it expects refutes the obligation and stops
    the run: the model is the counterexample. Unknown and error answers are kept and make the
    obligation unknown or error unless a later query refutes it.
    """
    start = time.monotonic()
    outcome = Outcome(Verdict.PROVED)
    for query in queries:
        left = timeout_s - (time.monotonic() - start)  # the timeout is the obligation's budget
        if left <= 0:
            answer = Answer("unknown", 0.0, "", "none", (), f"the obligation's {timeout_s:g} s budget ran out")
        else:
            answer = backend.solve(query, left)
        outcome.answers.append(answer)
        outcome.sent.append(
            Sent(query.name, query.expect, answer.status, answer.engine, answer.seconds, answer.smt2, answer.reason)
        )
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
    """What every obligation may read: the model, its exact quantities and the backend."""

    model: Model
    quantities: Quantities
    backend: Backend
    timeout_s: float

