"""A square-root drift under `takes_effect: next_sample`, with tau* off the sample grid, derived
by hand; the checker and the re-checker's kernel must both give these numbers.

A = [-3.1, 3.1], w(h) = sqrt(h), dt = L_reg = 1/4, reset 0, next_sample:
- tau* = w^-1(3.1) = 9.61 s, off the grid (38 dt = 9.5 s, 39 dt = 9.75 s);
- r = w(dt + ceil(L_reg/dt) dt) = sqrt(1/2): the blind time runs to the sample after completion;
- the worst case leaves A (-) r = [-(3.1 - r), 3.1 - r] at (3.1 - r)^2 = 5.726 s, so the
  sampled horizon is the first sample after it, tau_dt = 23 dt = 23/4 s;
- the latest sound request is 37/4 s: it completes at 9.5 s, a sample, and takes effect there,
  before 9.61 s. A request at 9.25 s + 1e-7 completes just after 9.5 s and takes effect at
  9.75 s > tau*; so does tau* - L_reg = 9.36 s, the trigger of `on_completion`, which is unsound
  here (it completes at 9.61 s and waits for the sample at 9.75 s).
"""

from __future__ import annotations

from fractions import Fraction as Q

import pytest
import sympy

from cips_verify.pipeline import check
from cips_kernel.reader import read
from cips_kernel.statements import derive
from cips_verify.obligations import Verdict
from cips_verify.spec import load_spec_text

SPEC = """cips: 1
name: sqrt-next-sample
space: {coordinates: [x]}
admissible: [x <= 3.1, x >= -3.1]
drift: {modulus: sqrt(h)}
timing: {sample_period: 0.25, latency: 0.25, takes_effect: next_sample}
regeneration: {reset: {x: 0}}
window: 100
"""
TAU_STAR, TAU_DT, TRIGGER = Q(961, 100), Q(23, 4), Q(37, 4)
CLAIMS = {
    "the trigger": ("9.25", "proved"),
    "1e-7 before it": ("9.2499999", "proved"),
    "1e-7 after it": ("9.2500001", "refuted"),
    "on_completion's trigger": ("9.36", "refuted"),
    "the sample after it": ("9.5", "refuted"),
}


def _text(claim: str | None = None) -> str:
    return SPEC + (f"claims: {{trigger_time: {claim}}}\n" if claim else "")


def test_check_gives_the_hand_derived_numbers(backend, exact):
    report = check(load_spec_text(_text(), "<sqrt>"), backend, 20)
    assert report.verdict is Verdict.PROVED, [(r.id, r.summary) for r in report.results if r.verdict is not Verdict.PROVED]
    q = report.quantities
    assert all(exact.eq(r, sympy.sqrt(2) / 2) for r in q.radii) and len(q.radii) == 2
    assert exact.eq(q.tau_star.crossing.exact, TAU_STAR)
    assert q.tau_dt == TAU_DT and exact.eq(q.trigger_time, TRIGGER)


@pytest.mark.parametrize("name", CLAIMS)
def test_each_claim_gets_its_hand_derived_verdict_from_check_and_the_kernel(name, backend):
    claim, want = CLAIMS[name]
    results = {r.id: r for r in check(load_spec_text(_text(claim), "<sqrt>"), backend, 20).results}
    assert results["claims.trigger_time"].verdict is Verdict(want), results["claims.trigger_time"].summary
    kernel = derive(read(_text(claim)), {})
    assert kernel.decisions["claims.trigger_time"].verdict == want, kernel.decisions["claims.trigger_time"].reason
    assert (kernel.quantities["tau_star"], kernel.quantities["tau_dt"], kernel.quantities["trigger_time"]) == (
        TAU_STAR,
        TAU_DT,
        TRIGGER,
    )
    if want == "refuted":  # off the grid it waits for the next sample; on it, that sample is the next one
        said = results["claims.trigger_time"].counterexample
        assert "takes effect at the next sample, 9.75 s" in said or "takes effect at 9.75 s" in said, said
