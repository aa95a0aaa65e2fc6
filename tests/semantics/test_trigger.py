"""Trigger times under both `takes_effect` rules, against a brute-force exact oracle.

The semantics of time and domains: with gap >= 3, L 8.5, dt 0.3, L_reg 0.3, reset 20 and `next_sample`, a
request at 1.7 s completes at 2.0 s and takes effect at the next sample, 2.1 s, when the worst
case is at 20 - 8.5 * 2.1 = 2.15 < 3: refuted. The latest safe request is
floor(2/0.3)*0.3 - 0.3 = 1.5 s. Every combination of: both rules; latency below, equal to and
above dt; tau* on and off the sample grid; claims on and off the grid, at the derived trigger,
1e-9 inside and 1e-9 outside. The verdict, the derived quantities and the refutation's witness
are compared with `oracle.Line`, which shares no code with the checker.
"""

from __future__ import annotations

import math
from fractions import Fraction as F

import pytest
import sympy

from cips_verify.obligations import Verdict

from .oracle import Line

EPS = F(1, 10**9)
LATENCIES = {"below dt": F(1, 10), "equal to dt": F(3, 10), "above dt": F(9, 20), "zero": F(0)}
RESETS = {"tau* on the grid": F(20), "tau* off the grid": F(41, 2)}  # tau* = 2 and 35/17


def line(latency: F, reset: F, next_sample: bool) -> Line:
    return Line(F(3), F(17, 2), F(3, 10), latency, reset, next_sample)


def text(spec_text, p: Line, claim: F | None = None) -> str:
    return spec_text(
        latency=p.latency,
        reset={"gap": p.reset},
        takes_effect="next_sample" if p.next_sample else None,
        claims={"trigger_time": claim} if claim is not None else None,
    )


def claims_for(p: Line) -> dict[str, F]:
    """On-grid and off-grid requests around the sound trigger."""
    trigger = p.trigger()
    tick = p.dt * math.floor(trigger / p.dt)
    return {
        "the trigger": trigger,
        "1e-9 inside": trigger - EPS,
        "1e-9 outside": trigger + EPS,
        "the latest tick not after it": tick,
        "the next tick": tick + p.dt,
        "off-grid, half a tick before": trigger - p.dt / 2,
        "off-grid, a third of a tick after": trigger + p.dt / 3,
    }


CASES = [
    (mode, lat, res, claim)
    for mode in (False, True)
    for lat in LATENCIES
    for res in RESETS
    for claim in claims_for(line(LATENCIES[lat], RESETS[res], mode))
]


def test_the_oracle_trigger_is_the_largest_safe_request():
    for mode in (False, True):
        for latency in LATENCIES.values():
            for reset in RESETS.values():
                p = line(latency, reset, mode)
                assert p.safe(p.trigger()) and not p.safe(p.trigger() + EPS)


def test_the_issue_example(run_check, spec_text):
    p = line(F(3, 10), F(20), True)
    assert p.trigger() == F(3, 2) and p.effect(F(17, 10)) == F(21, 10) and p.gap(F(21, 10)) == F(43, 20)
    report = run_check(text(spec_text, p, F(17, 10)))
    results = {r.id: r for r in report.results}
    assert results["claims.trigger_time"].verdict is Verdict.REFUTED
    assert "takes effect at the next sample, 2.1 s" in results["claims.trigger_time"].counterexample
    assert "gap = 2.15" in results["claims.trigger_time"].counterexample
    assert report.quantities.trigger_time == sympy.Rational(3, 2)
    assert results["horizon.trigger"].verdict is Verdict.PROVED
    proved = run_check(text(spec_text, p, F(3, 2)))
    assert {r.id: r.verdict for r in proved.results}["claims.trigger_time"] is Verdict.PROVED


@pytest.mark.parametrize("next_sample", [False, True], ids=["on_completion", "next_sample"])
@pytest.mark.parametrize("latency", list(LATENCIES), ids=list(LATENCIES))
@pytest.mark.parametrize("reset", list(RESETS), ids=list(RESETS))
def test_derived_trigger_and_its_obligation(next_sample, latency, reset, run_check, spec_text):
    p = line(LATENCIES[latency], RESETS[reset], next_sample)
    report = run_check(text(spec_text, p))
    q = report.quantities
    assert q.tau_star.crossing.exact == sympy.Rational(p.tau_star())
    assert q.trigger_time == sympy.Rational(p.trigger())
    assert q.trigger_sample == sympy.Rational(p.dt * math.floor(p.trigger() / p.dt))
    assert {r.id: r.verdict for r in report.results}["horizon.trigger"] is Verdict.PROVED


@pytest.mark.slow
@pytest.mark.parametrize(
    "next_sample,latency,reset,claim", CASES, ids=[f"{'next' if m else 'completion'}-{lat}-{res}-{c}" for m, lat, res, c in CASES]
)
def test_claimed_trigger_matches_the_oracle(next_sample, latency, reset, claim, run_check, spec_text):
    p = line(LATENCIES[latency], RESETS[reset], next_sample)
    value = claims_for(p)[claim]
    if value < 0:
        pytest.skip("a negative trigger time is not a claim a spec can make")
    report = run_check(text(spec_text, p, value))
    (result,) = [r for r in report.results if r.id == "claims.trigger_time"]
    expected = Verdict.PROVED if p.safe(value) else Verdict.REFUTED
    assert result.verdict is expected, result.summary
    if expected is Verdict.REFUTED:
        # the witness, re-checked exactly: a drift u from the reset within the bound at the
        # instant the oracle says the regeneration takes effect, ending outside A
        (u,) = [F(v) for _, v in result.witness]
        assert abs(u) <= p.lipschitz * p.effect(value)
        assert p.reset + u < p.d
        assert f"takes effect at {'the next sample, ' if p.effect(value) != value + p.latency else ''}" in result.counterexample
