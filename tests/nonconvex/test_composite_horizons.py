"""Horizons for every drift bound the spec accepts: composite moduli inverted exactly.

The UAV composite (sources lipschitz 0.55 and modulus 0.95 sqrt(h)) on the disk x^2 + y^2 <= 2.25
from the centre: every horizon is the first s with w(s) = 1.5 (tau*) or w(s) = 1.5 - r (the
robust disk), r = w(dt + L_reg) = w(0.45). Each expected value below is solved by hand.
"""

from __future__ import annotations

import sympy

from cips_verify.quantities.horizon import first_crossing

s = sympy.Symbol("s", nonnegative=True)
Q = sympy.Rational


def test_orthogonal_combination_is_inverted_exactly():
    # sqrt((0.55 s)^2 + 0.95^2 s) = 1.5  <=>  0.3025 s^2 + 0.9025 s - 2.25 = 0
    w = sympy.sqrt(Q(121, 400) * s**2 + Q(361, 400) * s)
    found = first_crossing(Q(3, 2) - w, s)
    expected = (-Q(361, 400) + sympy.sqrt(Q(361, 400) ** 2 + 4 * Q(121, 400) * Q(9, 4))) / (2 * Q(121, 400))
    assert found is not None and abs(sympy.N(found.exact - expected, 50)) < 1e-40
    assert found.lo <= expected <= found.hi


def test_an_irrational_radius_goes_through_the_field_norm():
    # sum combination: r = 0.2475 + 0.95 sqrt(0.45). (1.5 - r - w)(1.5 + r + w) is quartic in
    # t = sqrt(s) with coefficients in Q(sqrt(5)), beyond the quadratic formula; its first
    # crossing is w(s) = 1.5 - r: 0.55 t^2 + 0.95 t = 1.2525 - 0.95 sqrt(0.45)
    r = Q(99, 400) + Q(19, 20) * sympy.sqrt(Q(9, 20))
    w = Q(11, 20) * s + Q(19, 20) * sympy.sqrt(s)
    found = first_crossing(sympy.expand((Q(3, 2) - r - w) * (Q(3, 2) + r + w)), s)
    c = Q(3, 2) - r
    t = (-Q(19, 20) + sympy.sqrt(Q(361, 400) + 4 * Q(11, 20) * c)) / (2 * Q(11, 20))
    assert found is not None and abs(sympy.N(found.exact - t**2, 40)) < 1e-30
    assert found.lo <= sympy.N(t**2, 40) <= found.hi


def test_a_radicand_that_can_be_negative_stays_outside_the_class():
    assert first_crossing(1 - sympy.sqrt(s - 1), s) is None
    assert first_crossing(1 - sympy.sqrt(s**2 - s), s) is None


UAV = """cips: 1
name: uav-composite
space: {{coordinates: [x, y]}}
admissible: [x**2 + y**2 <= 2.25]
drift:
  combine: {combine}
  sources: [{{lipschitz: 0.55}}, {{modulus: 0.95*sqrt(h)}}]
timing: {{sample_period: 0.1, latency: 0.35}}
regeneration:
  reset: {{x: 0, y: 0}}
window: 100
"""


def test_every_combination_has_its_sampled_horizon():
    """tau_dt is the first sample after w(s) = 1.5 - w(0.45): by hand, sum: 0.55 t^2 + 0.95 t =
    1.2525 - 0.95 sqrt(0.45) gives t ~ 0.5018, s ~ 0.2518, so 0.3; orthogonal: w(0.45) ~ 0.6751,
    w(s) = 0.8249 at s ~ 0.6126, so 0.7; max: w(0.45) = 0.95 sqrt(0.45) ~ 0.6373, w(s) = 0.8627 at
    s ~ 0.8247 (the sqrt branch), so 0.9. tau* is 1, ~1.61685 and 900/361."""
    from cips_verify.model import build
    from cips_verify.quantities.derive import derive
    from cips_verify.spec.loader import load_spec_text

    expected = {"sum": (Q(3, 10), 1), "orthogonal": (Q(7, 10), 1.6168479733), "max": (Q(9, 10), 900 / 361)}
    for combine, (tau_dt, tau) in expected.items():
        q = derive(build(load_spec_text(UAV.format(combine=combine))))
        assert q.tau_dt == tau_dt, combine
        assert abs(float(q.tau_star.crossing.exact) - tau) < 1e-9, combine
