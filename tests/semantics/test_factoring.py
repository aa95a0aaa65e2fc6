"""Quadrics that factor into two parallel halfspaces are slabs, eroded exactly.

Hand-derived cases (L 1, dt = L_reg = 0.1, so r = 0.2):
  - x**2 <= 1 in 2-D is -1 <= x <= 1 (y free); from (0.5, 3): tau* = 0.5 (the face x = 1),
    robust -0.8 <= x <= 0.8, tau_dt = 0.4 (first sample beyond 0.3), trigger 0.4;
  - (x - 1)*(x + 2) <= 0 is -2 <= x <= 1; from (-0.5, 3): tau* = 1.5 either way, robust
    -1.8 <= x <= 0.8, tau_dt = 1.4;
  - x**2 <= 2 under the sum norm: |x| <= sqrt(2), the dual norm of (1, 0) is max |a_i| = 1, so
    tau* = sqrt(2) - 0.5 from (0.5, 3);
  - 4 - (2x - y + 1)**2 >= 0 is -3 <= 2x - y <= 1;
  - x**2 >= 1 in 2-D is the complement of the open slab -1 < x < 1 (not convex): a ball misses
    the gap iff its image x +- r|e_1|_* on the normal does, so A (-) r is |x| >= 1.2; from
    (3, 0) under the sum norm tau* = 2, tau_dt = 1.9; from (1.1, 0) the axiom is refuted with
    the drift u = (-0.1, 0) to the boundary.
Not slabs: -x**2 >= 0 (a line, no interior), x**2 + 1 >= 0 (everything), y - x**2 >= 0 (a
parabola), (x - y)(x + y) <= 0 (two crossing lines), and in 1-D x**2 <= 1 stays a ball (its own
exact rule). Trying to make it lie: random factored quadrics, inside and outside, must give
exactly the set of the quadric (checked at random rational points).
"""

from __future__ import annotations

from fractions import Fraction as F

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.model.shapes import Ellipsoid, Halfspace, Slab, classify
from cips_verify.obligations import Verdict

X, Y = sympy.symbols("x y", real=True)
PLANE = dict(coordinates=["x", "y"], lipschitz=1, sample_period="0.1", latency="0.1", window=20)


def faces_of(shape: Slab) -> list[sympy.Expr]:
    return [sympy.expand(f.normal[0] * X + f.normal[1] * Y + f.offset) for f in shape.faces]


def same_set(faces: list[sympy.Expr], wanted: list[sympy.Expr]) -> bool:
    """Each face is a positive multiple of one wanted halfspace, and the other way round."""

    def multiple(a, b):
        k = sympy.cancel(a / b)
        return k.is_number and k > 0

    return all(any(multiple(f, w) for w in wanted) for f in faces) and all(any(multiple(f, w) for f in faces) for w in wanted)


@pytest.mark.parametrize(
    "expr, wanted",
    [
        (1 - X**2, [X + 1, 1 - X]),
        (-(X - 1) * (X + 2), [X + 2, 1 - X]),
        (4 - (2 * X - Y + 1) ** 2, [2 * X - Y + 3, 1 - 2 * X + Y]),
        (2 - X**2, [X + sympy.sqrt(2), sympy.sqrt(2) - X]),
    ],
)
def test_a_factoring_quadric_is_its_slab(expr, wanted):
    shape = classify(sympy.expand(expr), (X, Y))
    assert isinstance(shape, Slab)
    assert same_set(faces_of(shape), wanted)


@pytest.mark.parametrize("expr", [-(X**2), X**2 + 1, Y - X**2, -(X - Y) * (X + Y)])
def test_other_quadrics_are_not_slabs(expr):
    assert not isinstance(classify(sympy.expand(expr), (X, Y)), Slab)


@pytest.mark.parametrize("expr, wanted", [(X**2 - 1, [X + 1, 1 - X]), ((X - 1) * (X + 2), [X + 2, 1 - X])])
def test_a_factoring_quadric_outside_its_slab_is_the_slab_complement(expr, wanted):
    shape = classify(sympy.expand(expr), (X, Y))
    assert isinstance(shape, Slab) and not shape.inside
    assert same_set(faces_of(shape), wanted)


def test_in_one_dimension_a_slab_stays_a_ball():
    assert isinstance(classify(1 - X**2, (X,)), Ellipsoid)


coefficient = st.fractions(min_value=-4, max_value=4, max_denominator=6)


@pytest.mark.slow
@settings(max_examples=80, deadline=None)
@given(
    coefficient,
    coefficient,
    coefficient,
    st.fractions(min_value=F(1, 6), max_value=4, max_denominator=6),
    st.fractions(min_value=F(1, 4), max_value=3, max_denominator=4),
    st.booleans(),
    st.lists(st.tuples(coefficient, coefficient), min_size=8, max_size=8),
)
def test_a_random_factored_quadric_is_exactly_its_slab(a, b, t1, width, k, inside, points):
    if (a, b) == (0, 0):
        a = F(1)
    t = a * X + b * Y
    g = sympy.expand((-1 if inside else 1) * sympy.Rational(k) * (t - t1) * (t - t1 - width))
    shape = classify(g, (X, Y))
    assert isinstance(shape, Slab) and shape.inside == inside and all(isinstance(f, Halfspace) for f in shape.faces)
    faces = faces_of(shape)
    for px, py in points:
        at = {X: sympy.Rational(px), Y: sympy.Rational(py)}
        both = all(f.subs(at) >= 0 for f in faces)
        met = any(f.subs(at) <= 0 for f in faces)
        assert (g.subs(at) >= 0) == (both if inside else met)


def test_the_slab_spec(run_check, spec_text):
    report = run_check(spec_text(admissible=["x**2 <= 1"], reset={"x": "0.5", "y": 3}, **PLANE))
    assert report.verdict is Verdict.PROVED
    q = report.quantities
    assert q.tau_star.crossing.exact == sympy.Rational(1, 2) and q.tau_dt == sympy.Rational(2, 5)
    assert q.trigger_time == sympy.Rational(2, 5)
    x = report.model.symbols[0]
    assert set(q.robust_region) == {x + sympy.Rational(4, 5), sympy.Rational(4, 5) - x}
    soundness = next(r for r in report.results if r.id == "erosion.soundness")
    assert "slab" in soundness.summary and all(s.engine.startswith("exact rule") for s in soundness.sent)


def test_a_product_of_two_faces(run_check, spec_text):
    report = run_check(spec_text(admissible=["(x - 1)*(x + 2) <= 0"], reset={"x": "-0.5", "y": 3}, **PLANE))
    assert report.verdict is Verdict.PROVED
    assert report.quantities.tau_star.crossing.exact == sympy.Rational(3, 2)
    assert report.quantities.tau_dt == sympy.Rational(7, 5)


def test_an_irrational_slab_under_the_sum_norm(run_check, spec_text):
    report = run_check(spec_text(norm="sum", admissible=["x**2 <= 2"], reset={"x": "0.5", "y": 3}, **PLANE))
    assert report.verdict is Verdict.PROVED
    assert sympy.simplify(report.quantities.tau_star.crossing.exact - (sympy.sqrt(2) - sympy.Rational(1, 2))) == 0


def test_a_slab_complement(run_check, spec_text):
    report = run_check(spec_text(norm="sum", admissible=["x**2 >= 1"], reset={"x": 3, "y": 0}, **PLANE))
    assert report.verdict is Verdict.PROVED
    q = report.quantities
    assert q.tau_star.crossing.exact == 2 and q.tau_dt == sympy.Rational(19, 10)
    x = report.model.symbols[0]
    (robust,) = q.robust_region
    assert sympy.expand(robust - (x**2 - sympy.Rational(36, 25))) == 0  # |x| >= 1.2


def test_a_reset_too_near_the_gap_is_refuted(run_check, spec_text):
    report = run_check(spec_text(norm="sum", admissible=["x**2 >= 1"], reset={"x": "1.1", "y": 0}, **PLANE))
    axiom = next(r for r in report.results if r.id == "regeneration.axiom")
    assert axiom.verdict is Verdict.REFUTED and axiom.counterexample
    assert dict(axiom.witness)["u_x"] in ("-1/10", "-0.1")
