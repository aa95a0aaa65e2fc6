"""A constraint without an exact rule takes the SOS path by itself when A is bounded:
degree 4 and a box that provably holds A; the spec's `sos:` key overrides both.

Hand-derived cases (L 1 unless said, dt = L_reg = 0.1, reset at the origin):
  - the ellipse x^2 + 4 y^2 <= 4 under the euclidean norm (no exact rule: the norm is not the
    ellipse's): the nearest boundary points are (0, +-1), tau* = 1, trigger tau* - L_reg = 0.9;
    its box is the support function's, [-2, 2] x [-1, 1];
  - the unit disk under the weighted norm sqrt(4 x^2 + y^2): the W-nearest boundary points are
    (0, +-1) at W-distance 1, tau* = 1;
  - the Cassini peanut ((x-1)^2 + y^2)((x+1)^2 + y^2) <= 1.21, L 0.4, dt 0.1, L_reg 0.15,
    reset (1, 0): along the axis (x^2 - 1)^2 = 1.21 gives x = sqrt(2.1), nearer than the
    vertical exit (y^2 = (sqrt(20.84) - 4)/2 ~ 0.28), so tau* = (sqrt(2.1) - 1)/0.4 =
    sqrt(210)/4 - 2.5 with or without the spec's box; its radial bound is sqrt(2.1) < 1.45.
Not bounded, no box: x^2 - y^2 <= 1 (between two hyperbola branches) stays unknown with the hint
to add `sos:`. Trying to make it lie: random bounded quartics must keep every point of the set
inside the box found (a property, exact).
"""

from __future__ import annotations

from fractions import Fraction as F

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.model import build
from cips_verify.model.shapes import bounding_box
from cips_verify.obligations import Verdict
from cips_verify.spec import load_spec_text

X, Y = sympy.symbols("x y", real=True)
PLANE = dict(coordinates=["x", "y"], lipschitz=1, sample_period="0.1", latency="0.1", reset={"x": 0, "y": 0}, window=20)
PEANUT = dict(
    coordinates=["x", "y"],
    admissible=["((x - 1)**2 + y**2)*((x + 1)**2 + y**2) <= 1.21"],
    lipschitz="0.4",
    sample_period="0.1",
    latency="0.15",
    reset={"x": 1, "y": 0},
    window=60,
)


def results(report) -> dict:
    return {r.id: r for r in report.results}


def test_an_ellipse_under_the_euclidean_norm(run_check, spec_text):
    report = run_check(spec_text(admissible=["x**2 + 4*y**2 <= 4"], **PLANE), timeout_s=60)
    assert report.model.spec.sos.degree == 4
    assert report.model.spec.sos.box == ((F(-2), F(2)), (F(-1), F(1)))
    assert results(report)["erosion.sos"].verdict is Verdict.PROVED
    assert report.verdict is Verdict.PROVED
    assert report.quantities.tau_star.crossing.exact == 1
    assert report.quantities.trigger_time == sympy.Rational(9, 10)


def test_a_disk_under_a_weighted_norm(run_check, spec_text):
    report = run_check(spec_text(norm={"weighted": [[4, 0], [0, 1]]}, admissible=["x**2 + y**2 <= 1"], **PLANE), timeout_s=60)
    assert report.verdict is Verdict.PROVED
    assert report.quantities.tau_star.crossing.exact == 1


@pytest.mark.slow
def test_the_peanut_without_and_with_the_sos_key(run_check, spec_text):
    auto = run_check(spec_text(**PEANUT), timeout_s=60)
    given_box = {"degree": 4, "box": {"x": ["-1.5", "1.5"], "y": ["-0.6", "0.6"]}}
    written = run_check(spec_text(sos=given_box, **PEANUT), timeout_s=60)
    assert written.model.spec.sos.box == ((F(-3, 2), F(3, 2)), (F(-3, 5), F(3, 5)))  # the key overrides
    assert auto.model.spec.sos.box == ((F(-29, 20), F(29, 20)),) * 2  # sqrt(2.1) ~ 1.4491, rounded up
    exact = sympy.sqrt(210) / 4 - sympy.Rational(5, 2)
    for report in (auto, written):
        assert report.verdict is Verdict.PROVED
        assert sympy.simplify(report.quantities.tau_star.crossing.exact - exact) == 0


def test_an_unbounded_region_gets_no_box(run_check, spec_text):
    report = run_check(spec_text(admissible=["x**2 - y**2 <= 1"], **PLANE))
    assert report.model.spec.sos is None
    sos = results(report)["erosion.sos"]
    assert sos.verdict is Verdict.UNKNOWN and "sos:" in sos.summary


def test_a_bounded_constraint_bounds_a_region_with_an_unbounded_one(spec_text):
    # x^2 y^2 <= 1 alone is unbounded (the axes); the disk bounds A, so its box is used
    model = build(load_spec_text(spec_text(admissible=["x**2*y**2 <= 1", "x**2 + y**2 <= 4"], **PLANE), "<test>"))
    assert model.spec.sos.box == ((F(-2), F(2)), (F(-2), F(2)))


small = st.fractions(min_value=-3, max_value=3, max_denominator=4)


RAYS = (
    (1, 0),
    (0, 1),
    (-1, 0),
    (0, -1),
    (1, 1),
    (-1, 1),
    (1, -1),
    (-1, -1),
    (F(3, 5), F(4, 5)),
    (F(-4, 5), F(3, 5)),
    (F(12, 13), F(-5, 13)),
    (F(-15, 17), F(-8, 17)),
)
T = sympy.Symbol("t", real=True)


@pytest.mark.slow
@settings(max_examples=60, deadline=None)
@given(st.fractions(min_value=F(1, 4), max_value=4, max_denominator=4), small, small, small, small, small)
def test_every_point_of_a_bounded_quartic_lies_in_its_box(c, a, b, d, e, f):
    """Along each ray from the origin, the farthest point of {g >= 0} (the largest real root of
    g on the ray, an exact algebraic number) must be inside the box."""
    g = sympy.expand(c - (X**2 + Y**2) ** 2 + a * X**2 + b * Y**2 + d * X * Y + e * X + f * Y)
    box = bounding_box(g, (X, Y))
    assert box is not None  # the top form -(x^2 + y^2)^2 is negative definite: always bounded
    for dx, dy in RAYS:
        roots = sympy.Poly(g.subs({X: T * dx, Y: T * dy}), T).real_roots()
        if not roots:
            continue
        far = max(roots)
        px, py = far * dx, far * dy
        assert box[0][0] <= px <= box[0][1] and box[1][0] <= py <= box[1][1], (g, box, (dx, dy))


@pytest.mark.slow
@settings(max_examples=40, deadline=None)
@given(
    st.fractions(min_value=F(1, 4), max_value=4, max_denominator=8),
    st.fractions(min_value=F(1, 4), max_value=4, max_denominator=8),
    small,
    small,
    st.fractions(min_value=F(1, 4), max_value=9, max_denominator=4),
)
def test_an_ellipse_box_is_its_support_function_rounded_out(p, q, cx, cy, rho2):
    g = sympy.expand(rho2 - p * (X - cx) ** 2 - q * (Y - cy) ** 2)
    (x_lo, x_hi), (y_lo, y_hi) = bounding_box(g, (X, Y))
    hx, hy = sympy.sqrt(sympy.Rational(rho2) / p), sympy.sqrt(sympy.Rational(rho2) / q)
    for lo, hi, c, h in ((x_lo, x_hi, cx, hx), (y_lo, y_hi, cy, hy)):
        assert lo <= c - h and c + h <= hi  # holds the ellipse
        assert c - h - lo <= sympy.Rational(1, 100) and hi - (c + h) <= sympy.Rational(1, 100)  # and no more
