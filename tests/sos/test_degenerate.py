"""Constraints with a repeated factor: the same set, a boundary where the polynomial has a
multiple zero (the float search for the nearest outside point lost accuracy there).

`polys.reduced` is the square-free part with its sign; the numeric search runs on it, the
certificate and the witness on the constraint as written, so nothing about the proof changes.
"""

from __future__ import annotations

import sympy

from cips_verify.obligations import Verdict
from cips_verify.sos.polys import reduced

X, Y = sympy.symbols("x y")


def test_odd_powers_keep_one_factor_and_even_powers_drop():
    # -(x^2 + y^2 - 4)^3 >= 0 is 4 - x^2 - y^2 >= 0; (x - 3)^2 (1 - x^2 - y^2) >= 0 is the disk
    # and the line x = 3, whose complement's closure is the disk's (the line has no interior)
    assert sympy.expand(reduced(-(X**2 + Y**2 - 4) ** 3, (X, Y)) - (4 - X**2 - Y**2)) == 0
    assert sympy.expand(reduced((X - 3) ** 2 * (1 - X**2 - Y**2), (X, Y)) - (1 - X**2 - Y**2)) == 0
    assert reduced(1 - X**2 - Y**2, (X, Y)) is None
    assert reduced((1 - X) * (X + 2), (X, Y)) is None  # two distinct factors: square-free already


CUBED = """cips: 1
name: cubed-disk
space: {coordinates: [x, y]}
admissible: ["(x**2 + y**2 - 4)**3 <= 0"]
drift: {lipschitz: 0.45}
timing: {sample_period: 0.1, latency: 0.1}
regeneration: {reset: {x: 0, y: 0}}
window: 20
sos: {degree: 6, box: {x: [-2.1, 2.1], y: [-2.1, 2.1]}}
"""


def test_a_cubed_disk_has_a_certified_horizon_around_its_true_value(run_check):
    """The boundary is 2 from the reset, L = 0.45: tau* = 40/9. Before, no outside point was
    found (a triple zero) and the horizon was unknown. The bracket must hold 40/9 whatever the
    SDP's last bits; the trigger's latest sample 4.3 s lands at 4.4 s < 40/9, the next at 4.5 s."""
    report = run_check(CUBED, timeout_s=30.0)
    by_id = {r.id: r for r in report.results}
    assert by_id["horizon.continuous"].verdict is Verdict.PROVED, by_id["horizon.continuous"].summary
    c = report.quantities.tau_star.crossing
    assert c.lo <= sympy.Rational(40, 9) <= c.hi and c.lo > sympy.Rational(44, 10)
    assert report.quantities.trigger_sample == sympy.Rational(43, 10)
    assert by_id["horizon.trigger"].verdict is Verdict.PROVED, by_id["horizon.trigger"].summary
