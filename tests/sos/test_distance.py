"""Certified distances from a reset to the outside of a non-convex constraint.

The bracket [rho_lo, rho_hi] must contain the true distance, decided independently of the SOS
machinery: z3's nlsat (exact real algebraic decision, 2-D) must find no point of {g < 0} within
rho_lo of the reset and one within rho_hi. Certificates are checked by the exact checker and
tampered ones refused; the trigger derived from the lower end lands while the worst case is
still in A.
"""

from __future__ import annotations

from dataclasses import replace
from fractions import Fraction as F

import pytest
import sympy
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from cips_verify.backends.base import Query
from cips_verify.backends.z3_backend import Z3Backend
from cips_verify.model import build
from cips_verify.quantities.derive import derive
from cips_verify.sos.certificate import Block, Multiplier
from cips_verify.sos.distance import Space, bracket, contained, value
from cips_verify.sos.polys import to_terms
from cips_verify.sos.verify import failure
from cips_verify.spec.loader import load_spec_text

X, Y = sympy.symbols("x y", real=True)
U = sympy.symbols("v0 v1", real=True)
EUCLIDEAN = Space(("x", "y"), "euclidean")


@pytest.fixture(scope="module")
def z3():
    backend = Z3Backend()
    yield backend
    backend.close()


def cassini(a: F, c: F) -> sympy.Expr:
    """c - d1^2 d2^2 with foci (+-a, 0): a peanut for c a little above a^4, two ovals below."""
    q = sympy.Rational
    return q(c.numerator, c.denominator) - ((X - q(a)) ** 2 + Y**2) * ((X + q(a)) ** 2 + Y**2)


def reaches(z3, g: sympy.Expr, point, radius: F, norm: str = "euclidean") -> str:
    """Does some |u| <= radius take point + u into {g < 0}? (nlsat's exact answer)"""
    r = sympy.Rational(radius.numerator, radius.denominator)
    ball = U[0] ** 2 + U[1] ** 2 <= r**2 if norm == "euclidean" else sympy.And(*[abs(u) <= r for u in U])
    shifted = g.subs({X: sympy.Rational(point[0]) + U[0], Y: sympy.Rational(point[1]) + U[1]}, simultaneous=True)
    return z3.solve(Query("reach", sympy.And(ball, shifted < 0), "unsat", U), 60.0).status


peanuts = st.tuples(st.fractions(F(3, 4), F(5, 4), max_denominator=8), st.fractions(F(11, 10), F(2), max_denominator=20))


@pytest.mark.slow
@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(peanuts, st.fractions(F(-3, 2), F(3, 2), max_denominator=16), st.fractions(F(-1, 2), F(1, 2), max_denominator=16))
def test_the_bracket_contains_the_true_distance(z3, shape, px, py):
    a, c = shape
    g = cassini(a, c * a**4)
    p = to_terms(g, (X, Y))
    assume(value(p, (px, py)) > F(1, 100))
    found = bracket(p, (px, py), EUCLIDEAN, 4, 6.0)
    assert found.outside is not None and found.inside is not None
    assert failure(found.inside.certificate) is None
    u = found.outside.displacement
    assert value(p, (px + u[0], py + u[1])) < 0 and EUCLIDEAN.within(u, found.outside.radius)
    assert found.inside.radius <= found.outside.radius
    assert reaches(z3, g, (px, py), found.inside.radius) == "unsat"
    assert reaches(z3, g, (px, py), found.outside.radius) == "sat"


def test_the_bracket_is_tight_on_the_published_peanut():
    """Cassini d1 d2 <= 1.1 from a focus (1, 0): the nearest point is (sqrt(2.1), 0) (the boundary
    curves away from the focus faster than the circle of that radius), so d = sqrt(2.1) - 1, and
    the bracket's relative width is at most 1e-6."""
    g = cassini(F(1), F(121, 100))
    found = bracket(to_terms(g, (X, Y)), (F(1), F(0)), EUCLIDEAN, 4, 6.0)
    d = sympy.sqrt(sympy.Rational(21, 10)) - 1
    lo, hi = (sympy.Rational(r.numerator, r.denominator) for r in (found.inside.radius, found.outside.radius))
    assert lo <= d <= hi
    assert (hi - lo) / lo <= sympy.Rational(1, 10**6)


def test_under_the_max_norm_a_corner_reaches_first(z3):
    """The same peanut under the max norm: the square's corner meets the boundary before the
    axis point sqrt(2.1) - 1 ~ 0.449 (so the max-norm distance is smaller); nlsat confirms both
    ends of the bracket, which is again 1e-6 wide."""
    g = cassini(F(1), F(121, 100))
    found = bracket(to_terms(g, (X, Y)), (F(1), F(0)), Space(("x", "y"), "max"), 4, 6.0)
    lo, hi = found.inside.radius, found.outside.radius
    assert hi < F(449, 1000)
    assert (hi - lo) / lo <= F(1, 10**6)
    assert reaches(z3, g, (F(1), F(0)), lo, "max") == "unsat"
    assert reaches(z3, g, (F(1), F(0)), hi, "max") == "sat"


def test_a_ball_that_crosses_the_boundary_has_no_certificate():
    g = cassini(F(1), F(121, 100))
    p = to_terms(g, (X, Y))
    assert contained(p, (F(1), F(0)), EUCLIDEAN, F(46, 100), 4) is None  # d ~ 0.44914
    assert contained(p, (F(1), F(0)), EUCLIDEAN, F(44, 100), 4) is not None


def test_a_tampered_certificate_is_refused():
    p = to_terms(cassini(F(1), F(121, 100)), (X, Y))
    found = contained(p, (F(1), F(0)), EUCLIDEAN, F(2, 5), 4)
    cert = found.certificate
    bigger = replace(cert, claim=replace(cert.claim, radius=F(1, 2)))
    assert failure(bigger) is not None  # the identity is for radius 2/5
    moved = replace(cert, center=(F(11, 10), F(0)))
    assert failure(moved) is not None  # pinned at another reset
    first = cert.multipliers[0]
    negative = Multiplier(
        first.premises,
        (Block(first.blocks[0].basis, tuple(tuple(-v for v in row) for row in first.blocks[0].gram)), *first.blocks[1:]),
    )
    assert failure(replace(cert, multipliers=(negative, *cert.multipliers[1:]))) is not None


SPEC = """cips: 1
name: random-peanut
space: {{coordinates: [x, y]}}
admissible:
  - ((x - {a})**2 + y**2)*((x + {a})**2 + y**2) <= {c}
drift: {{lipschitz: {lip}}}
timing: {{sample_period: {dt}, latency: {lat}}}
regeneration:
  reset: {{x: {px}, y: {py}}}
window: 60
sos: {{degree: 4, box: {{x: [-2, 2], y: [-1, 1]}}}}
"""


@pytest.mark.slow
@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    peanuts,
    st.fractions(F(1, 2), F(3, 2), max_denominator=8),
    st.sampled_from([F(1, 10), F(1, 5)]),
    st.sampled_from([F(1, 20), F(1, 10)]),
    st.fractions(F(1, 5), F(2), max_denominator=5),
)
def test_the_trigger_never_lands_after_the_worst_case_leaves_a(z3, shape, px, dt, lat, lip):
    a, c = shape
    text = SPEC.format(a=a, c=c * a**4, lip=lip, dt=dt, lat=lat, px=px, py=0)
    spec = load_spec_text(text)
    model = build(spec)
    g = model.pieces[0].expr
    assume(value(to_terms(g, model.symbols), (px, F(0))) > F(1, 100))
    q = derive(model)
    assume(q.trigger_time is not None and q.trigger_sample is not None and q.trigger_sample >= 0)
    lands = q.trigger_sample + lat
    radius = lands * lip
    point = (px, F(0))
    g_xy = g.subs(dict(zip(model.symbols, (X, Y))))
    assert reaches(z3, g_xy, point, F(radius.p, radius.q)) == "unsat"  # still in A when it takes effect
    hi = q.tau_star.crossing.hi
    assert reaches(z3, g_xy, point, F(hi.p, hi.q) * lip) == "sat"  # the bracket's upper end is an exit
