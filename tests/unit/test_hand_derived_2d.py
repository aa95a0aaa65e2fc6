"""Two-dimensional specs whose every number is derived by hand here, then claims a hair on
either side of the sound trigger time (the verdict must flip exactly there).

Rotated face, max norm: A = {x + 2y <= 10}, L = 1, dt = 0.5, L_reg = 0.2, reset 0. The dual of the
  max norm is the sum norm, |(1, 2)|_1 = 3: r = w(0.7) = 0.7, robust x + 2y <= 10 - 2.1 = 7.9;
  tau* = 10/3; the worst case leaves the robust region at 7.9/3 = 79/30, so tau_dt = 3 (the next
  0.5 s sample); trigger 10/3 - 0.2 = 47/15.
Coupled weighted norm: |v|^2 = v'Mv with M = [[2, 1], [1, 2]], A = {x <= 5}, same timing.
  M^-1 = [[2, -1], [-1, 2]]/3, so |(1, 0)|_* = sqrt(2/3) = sqrt(6)/3: robust x <= 5 - 7 sqrt(6)/30;
  tau* = 5/(sqrt(6)/3) = 5 sqrt(6)/2; trigger 5 sqrt(6)/2 - 1/5.
Diamond, sum norm, next_sample: |x| + |y| <= 2 as four faces, L = 2, dt = L_reg = 0.25, reset
  (0, -1/2). The dual (max) norm of each normal (+-1, +-1) is 1: r = w(0.5) = 1, robust
  |x| + |y| <= 1. From the reset, x - y = 1/2 and x + y = -1/2 are 3/2 from their faces: tau* =
  3/4 (face x - y <= 2, first in order); the robust region is left at 1/4, on a sample, where the
  worst case is still on its (closed) boundary, so tau_dt = 1/2; a request at sample t takes
  effect at t + 1/4, so the latest is 1/2. A request at 0.51 (off the grid) completes at 0.76
  and takes effect at the next sample, 1 s: too late.
A domain that cuts the ball: space y <= 0, A = {x + 2y <= 10}, euclidean, L = 1, dt = 0.5,
  L_reg = 0.2, reset (0, -1). In R^2 the face is 12/sqrt(5) ~ 5.37 away, at (2.4, 3.8), outside
  the space; within it the nearest point of {y <= 0, x + 2y >= 10} is the corner (10, 0):
  tau* = sqrt(101); the worst case leaves the robust region at sqrt(101) - 0.7 ~ 9.35, so
  tau_dt = 9.5; trigger sqrt(101) - 0.2.
"""

from __future__ import annotations

import pytest
import sympy

from cips_verify.pipeline import check
from cips_verify.obligations import Verdict
from cips_verify.spec import load_spec

Q = sympy.Rational
SQRT6 = sympy.sqrt(6)

ROTATED = """cips: 1
name: rotated-face-max-norm
space: {coordinates: [x, y], norm: max}
admissible: [x + 2*y <= 10]
drift: {lipschitz: 1}
timing: {sample_period: 0.5, latency: 0.2}
regeneration: {reset: {x: 0, y: 0}}
window: 100
"""
WEIGHTED = """cips: 1
name: weighted-coupled
space:
  coordinates: [x, y]
  norm: {weighted: [[2, 1], [1, 2]]}
admissible: [x <= 5]
drift: {lipschitz: 1}
timing: {sample_period: 0.5, latency: 0.2}
regeneration: {reset: {x: 0, y: 0}}
window: 100
"""
DIAMOND = """cips: 1
name: diamond-sum-next-sample
space: {coordinates: [x, y], norm: sum}
admissible: [x + y <= 2, x - y <= 2, -x + y <= 2, -x - y <= 2]
drift: {lipschitz: 2}
timing: {sample_period: 0.25, latency: 0.25, takes_effect: next_sample}
regeneration: {reset: {x: 0, y: -0.5}}
window: 100
"""
CUT = """cips: 1
name: domain-cuts-the-ball
space: {coordinates: [x, y], domain: [y <= 0]}
admissible: [x + 2*y <= 10]
drift: {lipschitz: 1}
timing: {sample_period: 0.5, latency: 0.2}
regeneration: {reset: {x: 0, y: -1}}
window: 100
"""
CASES = {  # spec, robust region (constraints >= 0), tau*, tau_dt, trigger time
    "rotated": (ROTATED, [Q(79, 10) - sympy.Symbol("x") - 2 * sympy.Symbol("y")], Q(10, 3), Q(3), Q(47, 15)),
    "weighted": (WEIGHTED, [5 - 7 * SQRT6 / 30 - sympy.Symbol("x")], 5 * SQRT6 / 2, Q(11, 2), 5 * SQRT6 / 2 - Q(1, 5)),
    "diamond": (DIAMOND, None, Q(3, 4), Q(1, 2), Q(1, 2)),
    "domain": (CUT, None, sympy.sqrt(101), Q(19, 2), sympy.sqrt(101) - Q(1, 5)),
}


def _checked(tmp_path, backend, text: str, claim: str | None = None):
    path = tmp_path / "spec.yaml"
    path.write_text(text + (f"claims: {{trigger_time: {claim}}}\n" if claim else ""), encoding="utf-8")
    return check(load_spec(path), backend, 20)


@pytest.mark.parametrize("name", CASES)
def test_every_quantity_is_the_hand_derived_one(name, tmp_path, backend, exact):
    text, robust, tau_star, tau_dt, trigger = CASES[name]
    report = _checked(tmp_path, backend, text)
    assert report.verdict is Verdict.PROVED, [(r.id, r.summary) for r in report.results if r.verdict is not Verdict.PROVED]
    q = report.quantities
    assert exact.eq(q.tau_star.crossing.exact, tau_star)
    assert q.tau_dt == tau_dt
    assert exact.eq(q.trigger_time, trigger)
    if robust is not None:
        x, y = report.model.symbols
        plain = {sympy.Symbol("x"): x, sympy.Symbol("y"): y}
        assert [sympy.expand(e) for e in q.robust_region] == [sympy.expand(e.xreplace(plain)) for e in robust]


@pytest.mark.parametrize("name", CASES)
@pytest.mark.parametrize("side", [-1, 1])
def test_a_claim_a_hair_past_the_sound_trigger_is_refuted_and_one_before_it_proved(name, side, tmp_path, backend):
    text, _, _, _, trigger = CASES[name]
    claim = sympy.Rational(sympy.floor(trigger * 10**6) + (1 if side > 0 else 0), 10**6)  # within 1e-6 of it
    if claim == trigger:
        claim += Q(side, 10**7)
    report = _checked(tmp_path, backend, text, f"{float(claim)!r}" if claim.q <= 10**7 else str(claim))
    verdict = {r.id: r.verdict for r in report.results}["claims.trigger_time"]
    assert verdict is (Verdict.REFUTED if claim > trigger else Verdict.PROVED), (claim, trigger)


def test_an_off_grid_request_waits_for_the_next_sample(tmp_path, backend):
    report = _checked(tmp_path, backend, DIAMOND, "0.51")
    (claim,) = [r for r in report.results if r.id == "claims.trigger_time"]
    assert claim.verdict is Verdict.REFUTED
    assert "takes effect at the next sample, 1 s" in claim.counterexample
