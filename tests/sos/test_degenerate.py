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
    assert sympy.expand(reduced(-((X**2 + Y**2 - 4) ** 3), (X, Y)) - (4 - X**2 - Y**2)) == 0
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


def test_a_cubic_constraint_gets_a_verified_inner_set():
    """g(x + r w) of a cubic g has the term r^3 w^3; the multipliers' w-degree was cut at 3, so
    the free SOS term could not carry it (it would need w^4, which nothing cancelled) and every
    odd-degree constraint was infeasible. 1 - x^3 - y^2 >= 0 in [-1, 1]^2 eroded by 1/50: its
    inner set exists (the origin keeps g >= 1 - 0.02^3 - 0.02^2 > 0 under any drift of 0.02)."""
    from fractions import Fraction as F

    from cips_verify.sos.inner import inner_set
    from cips_verify.sos.polys import to_terms
    from cips_verify.sos.problem import ErosionProblem
    from cips_verify.sos.verify import verify

    problem = ErosionProblem(
        ("x", "y"), to_terms(1 - X**3 - Y**2, (X, Y)), "euclidean", F(1, 50), (F(-1), F(-1)), (F(1), F(1)), 4
    )
    found = inner_set(problem)
    assert found.certificate is not None, found.describe()
    assert verify(found.certificate)


CUSP = """cips: 1
name: cusp
space: {coordinates: [x, y]}
admissible: ["y**2 <= x**3", "x <= 1"]
drift: {lipschitz: 0.1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration: {reset: {x: 0.7, y: 0}}
window: 20
sos: {degree: 4, box: {x: [0, 1], y: [-1, 1]}}
"""


def test_the_cusp_is_proved_end_to_end(run_check):
    """A = {y^2 <= x^3, x <= 1} (a cusp at 0), reset (0.7, 0), L = 0.1, r = 0.02. The curve's
    nearest point (t, t^1.5) solves 3t^2 + 2t - 1.4 = 0, t ~ 0.427, at distance ~ 0.39 > 0.3,
    the distance to x = 1: tau* = 0.3 / 0.1 = 3 s through x <= 1, trigger 2.9 s. Before, the
    cubic's inner set was infeasible and check stopped with an internal error."""
    report = run_check(CUSP, timeout_s=30.0)
    by_id = {r.id: r for r in report.results}
    assert by_id["erosion.sos"].verdict is Verdict.PROVED, by_id["erosion.sos"].summary
    assert report.quantities.tau_star.crossing.exact == 3 and report.quantities.trigger_time == sympy.Rational(29, 10)
    assert report.verdict is Verdict.PROVED
