"""theorems.runner.run_many: the suite decided in fixed groups of forked processes (for speed)
says what deciding each theorem alone says, in the order asked, and a group that dies is an
error for each of its theorems, never a pass."""

from __future__ import annotations

import os
import time

import pytest

from cips_verify.theorems import THEOREMS, runner
from cips_verify.theorems.runner import GROUPS, run_many, run_theorem

# proved and refuted ones, from several modules, so that every group gets both kinds
CHOSEN = [t for t in THEOREMS if t.id.startswith(("thm-4.1", "lem-4.2", "alg-2"))]


def test_verdicts_and_counterexamples_are_those_of_each_theorem_decided_alone():
    assert len(CHOSEN) > 2 * GROUPS
    got = run_many(CHOSEN, 10.0)
    assert [r.id for r in got] == [t.id for t in CHOSEN]
    assert {r.verdict for r in got} == {"proved", "refuted"}
    for r, t in zip(got, CHOSEN):
        alone = run_theorem(t, 10.0)
        assert (r.verdict, r.counterexample is None) == (alone.verdict, alone.counterexample is None), t.id
        assert r.ok, (t.id, r.detail)


def test_a_theorem_whose_process_dies_is_an_error_and_the_rest_of_its_group_goes_on(monkeypatch):
    victim = CHOSEN[1]  # in group 1: its process exits while deciding it

    def dying(t, timeout_s=10.0):
        if t.id == victim.id:
            os._exit(3)
        return run_theorem(t, timeout_s)

    monkeypatch.setattr(runner, "run_theorem", dying)  # the forked groups inherit it
    got = {r.id: r for r in run_many(CHOSEN, 10.0)}
    assert got[victim.id].verdict == "error" and not got[victim.id].ok
    assert "died" in got[victim.id].detail and "exit code 3" in got[victim.id].detail
    assert all(got[t.id].ok for t in CHOSEN if t.id != victim.id)


@pytest.mark.slow  # waits out the limit and the grace
def test_a_theorem_past_its_limit_is_killed_and_unknown_never_proved(monkeypatch):
    # z3 does not always keep its own timeout: the process is killed once limit + grace pass,
    # and the theorems after it in its group are decided in a new process
    victim = CHOSEN[2]

    def hanging(t, timeout_s=10.0):
        if t.id == victim.id:
            time.sleep(60)
        return run_theorem(t, 10.0)  # the others: never cut by their own limit under load

    monkeypatch.setattr(runner, "run_theorem", hanging)
    start = time.monotonic()
    got = {r.id: r for r in run_many(CHOSEN, 2.0)}
    assert time.monotonic() - start < 40
    assert got[victim.id].verdict == "unknown" and "killed" in got[victim.id].detail
    # nothing else is given a verdict it should not have; a theorem slowed past the deadline by
    # a loaded machine may be unknown too, but the group goes on after the victim
    assert all(got[t.id].ok or got[t.id].verdict == "unknown" for t in CHOSEN)
    after = CHOSEN[CHOSEN.index(victim) + GROUPS :: GROUPS]
    assert after and any(got[t.id].ok for t in after)
