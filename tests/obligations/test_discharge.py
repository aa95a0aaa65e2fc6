"""How answers become verdicts: obligations.base.discharge, Report.verdict, cli.combined.

Only an answer equal to what every query expects proves; unknown and error never become
proved; a refutation (the opposite definite answer) outranks both and stops the run.
"""

from __future__ import annotations

import time

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.backends.base import Answer, Query
from cips_verify.pipeline import Report
from cips_verify.cli.main import combined
from cips_verify.foundation.errors import ExitCode
from cips_verify.obligations.base import Result, Verdict, discharge

x = sympy.Symbol("x", real=True)


class Scripted:
    """A backend that gives the scripted statuses in order and records what it was asked."""

    name = "scripted"

    def __init__(self, statuses: list[str], delay: float = 0.0) -> None:
        self.statuses = list(statuses)
        self.asked: list[str] = []
        self.delay = delay

    def solve(self, query: Query, timeout_s: float) -> Answer:
        self.asked.append(query.name)
        if self.delay:
            time.sleep(self.delay)
        status = self.statuses[len(self.asked) - 1]
        return Answer(
            status,
            self.delay,
            "(check-sat)",
            "scripted",
            (("x", "1/2"),) if status == "sat" else (),
            "why" if status in ("unknown", "error") else "",
        )

    def close(self) -> None:
        pass


def queries(expects: list[str]) -> list[Query]:
    return [Query(f"q{i}", x > i, e, (x,)) for i, e in enumerate(expects)]


def test_all_as_expected_is_proved():
    outcome = discharge(Scripted(["unsat", "sat", "unsat"]), queries(["unsat", "sat", "unsat"]), 10)
    assert outcome.verdict is Verdict.PROVED
    assert outcome.failed is None
    assert [s.status for s in outcome.sent] == ["unsat", "sat", "unsat"]


def test_unknown_never_becomes_proved():
    outcome = discharge(Scripted(["unknown", "unsat"]), queries(["unsat", "unsat"]), 10)
    assert outcome.verdict is Verdict.UNKNOWN
    assert outcome.failed[0].name == "q0"


def test_refuted_outranks_an_earlier_unknown_and_stops_the_run():
    backend = Scripted(["unknown", "sat", "unsat"])
    outcome = discharge(backend, queries(["unsat", "unsat", "unsat"]), 10)
    assert outcome.verdict is Verdict.REFUTED
    assert outcome.failed[0].name == "q1"  # the counterexample, not the unknown
    assert outcome.failed[1].value("x") == "1/2"
    assert backend.asked == ["q0", "q1"]


def test_a_witness_query_answered_unsat_refutes():
    outcome = discharge(Scripted(["unsat"]), queries(["sat"]), 10)
    assert outcome.verdict is Verdict.REFUTED


@pytest.mark.parametrize("statuses", [["error", "unknown"], ["unknown", "error"], ["error", "unsat"]])
def test_error_outranks_unknown(statuses):
    outcome = discharge(Scripted(statuses), queries(["unsat", "unsat"]), 10)
    assert outcome.verdict is Verdict.ERROR


def test_the_timeout_is_a_budget_over_the_obligation():
    backend = Scripted(["unsat", "unsat", "unsat"], delay=0.05)
    outcome = discharge(backend, queries(["unsat", "unsat", "unsat"]), 0.04)
    assert outcome.verdict is Verdict.UNKNOWN
    assert backend.asked == ["q0"]  # the rest were not sent once the budget ran out
    assert [s.status for s in outcome.sent] == ["unsat", "unknown", "unknown"]


STATUSES = ("sat", "unsat", "unknown", "error")


def reference_verdict(pairs: list[tuple[str, str]]) -> Verdict:
    """The combination rule from its definition: the first definite opposite answer refutes;
    otherwise any error, then any unknown; proved only if every answer is the expected one."""
    for expect, status in pairs:
        if status in ("sat", "unsat") and status != expect:
            return Verdict.REFUTED
    if any(status == "error" for _, status in pairs):
        return Verdict.ERROR
    if any(status == "unknown" for _, status in pairs):
        return Verdict.UNKNOWN
    return Verdict.PROVED


@given(st.lists(st.tuples(st.sampled_from(("sat", "unsat")), st.sampled_from(STATUSES)), min_size=1, max_size=8))
def test_combination_rule(pairs):
    backend = Scripted([status for _, status in pairs])
    outcome = discharge(backend, queries([expect for expect, _ in pairs]), 10)
    assert outcome.verdict is reference_verdict(pairs)
    if outcome.verdict is Verdict.PROVED:
        assert all(status == expect for expect, status in pairs)
    if outcome.verdict is Verdict.REFUTED:
        # stops at the first refutation, which is the reported failure
        first = next(i for i, (e, s) in enumerate(pairs) if s in ("sat", "unsat") and s != e)
        assert len(backend.asked) == first + 1
        assert outcome.failed[0].name == f"q{first}"


def _result(verdict: Verdict) -> Result:
    return Result("id", "title", "paper", None, None, verdict, 0.0, "summary")


@given(st.lists(st.sampled_from(list(Verdict)), min_size=1, max_size=10))
def test_report_verdict_and_exit_code(verdicts):
    report = Report(None, None, None, tuple(_result(v) for v in verdicts), 0.0)  # type: ignore[arg-type]
    if Verdict.REFUTED in verdicts:
        assert report.verdict is Verdict.REFUTED and report.exit_code == ExitCode.REFUTED
    elif Verdict.ERROR in verdicts or Verdict.UNKNOWN in verdicts:
        assert report.verdict in (Verdict.ERROR, Verdict.UNKNOWN)
        assert report.exit_code == ExitCode.UNKNOWN
    else:
        assert report.verdict is Verdict.PROVED and report.exit_code == ExitCode.PROVED


PER_SPEC = [ExitCode.PROVED, ExitCode.REFUTED, ExitCode.UNKNOWN, ExitCode.INVALID, ExitCode.INTERNAL]


@given(st.lists(st.sampled_from(PER_SPEC), min_size=1, max_size=6))
def test_combined_exit_code_is_the_worst(codes):
    # README: with several specs, 4 over 3 over 1 over 2 over 0 (signals end the run, not a spec)
    rank = {ExitCode.INTERNAL: 4, ExitCode.INVALID: 3, ExitCode.REFUTED: 2, ExitCode.UNKNOWN: 1, ExitCode.PROVED: 0}
    assert combined(codes) == max(codes, key=rank.__getitem__)
