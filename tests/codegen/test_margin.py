"""The pieces of the margin proof, each against an independent computation.

- forms: centring and scaling give the constraint back exactly, and the expected shapes;
- analyse: the bound holds for every input tried, computed by Python doubles and numpy float32
  in the tree's order (no FMA) against exact Fractions;
- contract: no point of the box with V in the target is cut away;
- margin: the recorded shells cover [width, box_error] and each is absorbed.
"""

from __future__ import annotations

import math
import operator
from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.foundation.errors import ExportError
from cips_verify.codegen import FORMATS, plan
from cips_verify.codegen.floats import DOUBLE, FLOAT
from cips_verify.codegen.forms import form_of
from cips_verify.codegen.intervals import Interval
from cips_verify.codegen.margin import analyse, contract
from cips_verify.codegen.tree import Input, Literal, Node, Op, Shifted, build

from .boundary import exprs_of
from .conftest import PER_SPEC

OPERATIONS = {"+": operator.add, "-": operator.sub, "*": operator.mul}
x, y = sympy.symbols("x y", real=True)
XY = (x, y)


def test_forms_of_the_shapes_the_model_erodes():
    disk = form_of((x - 4) ** 2 + y**2 - 4, XY)
    assert (disk.centers, disk.relation, disk.threshold) == ((4, 0), ">=", 4)
    assert [(t.coefficient, t.variables) for t in disk.terms] == [(1, (0, 0)), (1, (1, 1))]
    ball = form_of(sympy.Rational(361, 4) - x**2 - y**2, XY)
    assert (ball.relation, ball.threshold) == ("<=", sympy.Rational(361, 4))
    wall = form_of(sympy.Rational(45, 2) - 3 * x - 4 * y, XY)
    assert [(t.coefficient, t.variables) for t in wall.terms] == [(3, (0,)), (4, (1,))] and wall.relation == "<="
    single = form_of(2 * x - 3, XY)  # one term: scaled to the input itself, compared exactly
    assert single.exact and single.threshold == sympy.Rational(3, 2)
    uav = form_of(sympy.Rational(3, 2) - 57 * sympy.sqrt(5) / 200 - x, XY)
    assert uav.exact and uav.relation == "<=" and uav.threshold == sympy.Rational(3, 2) - 57 * sympy.sqrt(5) / 200
    quartic = form_of(x**4 + 3 * x**2 * y**2 - x - 2, XY)  # the SOS path's inner sets: kept expanded
    assert quartic.centers == (0, 0) and [t.variables for t in quartic.terms] == [(0, 0, 0, 0), (0, 0, 1, 1), (0,)]


coefficients = st.integers(-5, 5)
centres = st.fractions(-10, 10, max_denominator=7)


@given(
    st.lists(st.tuples(coefficients, coefficients, coefficients), min_size=1, max_size=3),
    centres,
    centres,
    st.fractions(-50, 50, max_denominator=9),
)
def test_a_form_is_the_constraint_it_came_from(rows, cx, cy, c):
    a, b, k = rows[0]
    expr = sympy.expand(
        a * (x - cx) ** 2 + b * (y - cy) ** 2 + k * (x - cx) * (y - cy) + sum(r[0] * x + r[1] * y for r in rows[1:]) + c
    )
    if not expr.free_symbols or sympy.Poly(expr, x, y).total_degree() < 1:
        return
    f = form_of(expr, XY)
    t = [s - z for s, z in zip(XY, f.centers)]
    v = sum((term.coefficient * sympy.Mul(*[t[i] for i in term.variables]) for term in f.terms), sympy.Integer(0))
    sign = 1 if f.relation == ">=" else -1
    ratio = sympy.simplify(sympy.expand(sign * (v - f.threshold)) / expr)
    assert ratio.is_Rational and ratio > 0  # the same constraint, scaled by a positive constant


def _evaluate(node: Node, point: tuple[float, ...], real: str) -> float:
    """The tree in float arithmetic, in its order: what the C computes without contraction."""
    cast = float if real == "double" else np.float32
    if isinstance(node, Input):
        return cast(point[node.index])
    if isinstance(node, Literal):
        return cast(float(node.value))
    if isinstance(node, Shifted):
        return _evaluate(Op("-", Input(node.index), node.center), point, real)
    a, b = _evaluate(node.left, point, real), _evaluate(node.right, point, real)
    return OPERATIONS[node.op](a, b)  # only the one operation: the others may overflow where it does not


def _exact(node: Node, point: tuple[Fraction, ...]) -> Fraction:
    if isinstance(node, Input):
        return point[node.index]
    if isinstance(node, Literal):
        return Fraction(int(node.exact.p), int(node.exact.q))
    if isinstance(node, Shifted):
        return point[node.index] - _exact(node.center, point)
    return OPERATIONS[node.op](_exact(node.left, point), _exact(node.right, point))


@pytest.mark.parametrize("real", ["double", "float"])
@given(data=st.data())
def test_the_error_bound_holds_on_every_input_tried(real, data):
    fmt = FORMATS[real]
    cx, cy = data.draw(centres), data.draw(centres)
    expr = data.draw(
        st.sampled_from(
            [
                (x - cx) ** 2 + (y - cy) ** 2 - 2,
                3 * x - 7 * y + 1,
                (x - cx) ** 2 + 2 * y**2 + x * y - 5,
                sympy.Rational(57, 2**38) * x**4 + sympy.Rational(757, 2**38) * x**2 * y**2 - y - 1,
            ]
        )
    )
    tree = build(form_of(expr, XY), fmt)
    lo, width = data.draw(st.fractions(-1000, 1000, max_denominator=3)), data.draw(st.fractions(1, 2000, max_denominator=3))
    box = (Interval(lo, lo + width), Interval(-width, width))
    bound = analyse(tree, box, fmt)
    cast = float if real == "double" else (lambda v: float(np.float32(v)))
    for _ in range(20):
        point = tuple(cast(data.draw(st.floats(float(b.lo), float(b.hi)))) for b in box)
        if not all(b.lo <= Fraction(p) <= b.hi for b, p in zip(box, point)):
            continue  # rounding to float32 can step out of the box
        exact = _exact(tree, tuple(Fraction(p) for p in point))
        assert bound.value.lo <= exact <= bound.value.hi
        assert abs(Fraction(float(_evaluate(tree, point, real))) - exact) <= bound.error


@pytest.mark.parametrize("real", ["double", "float"])
@pytest.mark.parametrize("op", ["+", "-", "*"])
def test_each_rule_is_sound_and_within_a_factor_4_of_the_worst_error_seen(op, real):
    # one operation over [1, 2] x [8, 16], where rounding errors reach half an ulp of the result
    # (no Sterbenz: x - y is not exact there)
    fmt, tree = FORMATS[real], Op(op, Input(0), Input(1))
    box = (Interval(Fraction(1), Fraction(2)), Interval(Fraction(8), Fraction(16)))
    bound = analyse(tree, box, fmt).error
    rng = np.random.default_rng(5)
    cast = float if real == "double" else (lambda v: float(np.float32(v)))
    worst = Fraction(0)
    for a, b in rng.uniform(0, 1, size=(400, 2)):
        point = (cast(1 + a), cast(8 + 8 * b))
        error = abs(Fraction(float(_evaluate(tree, point, real))) - _exact(tree, tuple(map(Fraction, point))))
        assert error <= bound
        worst = max(worst, error)
    assert worst * 4 >= bound


@pytest.mark.slow
@given(st.fractions(-20, 20, max_denominator=5), st.fractions(0, 30, max_denominator=5), st.data())
@pytest.mark.parametrize("expr", [x**2 + 4 * y**2 - 3 * x * y + x, 2 * x - 3 * y, x**4 + x**2 * y**2 - y])
def test_contraction_never_cuts_away_a_point_of_the_target(expr, t_lo, t_width, data):
    form = form_of(expr, XY)
    box = (Interval(Fraction(-10), Fraction(10)), Interval(Fraction(-6), Fraction(6)))
    target = Interval(t_lo, t_lo + t_width)
    contracted = contract(form, box, target)
    for _ in range(30):
        point = tuple(data.draw(st.fractions(b.lo, b.hi, max_denominator=50)) for b in box)
        t = [p - Fraction(int(z.p), int(z.q)) for p, z in zip(point, form.centers)]
        value = sum(term.coefficient * math.prod(t[i] for i in term.variables) for term in form.terms)
        if target.lo <= value <= target.hi:
            assert contracted is not None and all(b.lo <= p <= b.hi for b, p in zip(contracted, point))


def _symbolic(node: Node, symbols: tuple[sympy.Symbol, ...]) -> sympy.Expr:
    """The tree's exact value as a polynomial (literals at their exact values)."""
    if isinstance(node, Input):
        return symbols[node.index]
    if isinstance(node, Literal):
        return node.exact
    if isinstance(node, Shifted):
        return symbols[node.index] - node.center.exact
    return OPERATIONS[node.op](_symbolic(node.left, symbols), _symbolic(node.right, symbols))


@pytest.mark.parametrize("real", ["double", "float"])
@pytest.mark.parametrize("name", PER_SPEC)
def test_every_conjunct_evaluates_a_positive_multiple_of_the_constraint_the_check_proved(name, real, report_of, plan_of):
    # what the margin is proved for (the tree) against what the check proved (the model, the
    # quantities: exact erosions and SOS inner sets alike), symbolically
    report = report_of(name)
    symbols = report.model.symbols
    for m in plan_of(name, real).tests:
        proved = exprs_of(report, m.name)
        assert sorted(map(str, (c.source.expr for c in m.conjuncts))) == sorted(map(str, proved))
        for c in m.conjuncts:
            sign = 1 if c.form.relation == ">=" else -1
            ratio = sympy.nsimplify(
                sympy.cancel(sympy.expand(sign * (_symbolic(c.tree, symbols) - c.form.threshold)) / sympy.expand(c.source.expr))
            )
            assert ratio.is_Rational and ratio > 0, (name, c.form.text, ratio)


@pytest.mark.parametrize("real", ["double", "float"])
@pytest.mark.parametrize("name", PER_SPEC)
@settings(max_examples=25, deadline=None)
@given(data=st.data())
def test_the_margin_bounds_the_float_evaluation_in_its_box_and_its_slab(name, real, plan_of, data):
    cast = float if real == "double" else (lambda v: float(np.float32(v)))
    inexact = [c for m in plan_of(name, real).tests for c in m.conjuncts if c.margin is not None]
    if not inexact:
        return
    c = data.draw(st.sampled_from(inexact))
    for box, error in ((c.margin.box, c.margin.box_error), (c.margin.slab, c.margin.error)):
        if box is None:
            continue
        assert all(b.bounded for b in box)  # the filters bound every input an inexact conjunct reads
        point = tuple(cast(data.draw(st.floats(float(b.lo), float(b.hi)))) for b in box)
        if not all(b.lo <= Fraction(p) <= b.hi for b, p in zip(box, point)):
            continue  # rounding to float32 can step out of the box
        exact = _exact(c.tree, tuple(Fraction(p) for p in point))
        assert abs(Fraction(float(_evaluate(c.tree, point, real))) - exact) <= error, (name, c.form.text, point)


@pytest.mark.parametrize("real", ["double", "float"])
@pytest.mark.parametrize("name", PER_SPEC)
def test_the_shells_of_every_inexact_conjunct_cover_the_box_and_are_absorbed(name, real, plan_of):
    for m in plan_of(name, real).tests:
        for c in m.conjuncts:
            if c.margin is None:
                assert c.form.exact
                continue
            g = c.margin
            assert g.error <= g.box_error
            edges = [g.width] + [b for _, b, _ in g.shells]
            assert [a for a, _, _ in g.shells] == edges[:-1]  # contiguous from the slab
            assert edges[-1] >= g.box_error  # out to where the box-wide bound takes over
            assert all(e < a + g.error for a, _, e in g.shells)


def test_an_input_bound_that_overflows_float_is_refused(report_of):
    with pytest.raises(ExportError, match="can overflow; give a smaller --input-bound"):
        plan(report_of("disk_obstacle"), FLOAT, Fraction(10**20))


def test_the_input_bound_changes_only_the_filtered_margins(report_of):
    near, far = plan(report_of("polytope_corridor"), DOUBLE, Fraction(10)), plan(report_of("polytope_corridor"), DOUBLE)
    wall_near, wall_far = near.robust_region.conjuncts[-1], far.robust_region.conjuncts[-1]
    assert wall_near.filters == wall_far.filters == (0,)
    assert wall_near.margin.box_error < wall_far.margin.box_error
    assert [c.threshold for c in near.robust_region.conjuncts[:-1]] == [c.threshold for c in far.robust_region.conjuncts[:-1]]


def test_a_float_margin_that_pushes_the_reset_out_is_refused(run_check, spec_text):
    # the reset 6.40000005 m is inside gap >= 6.4 exactly, but below 6.4 rounded up to a float
    report = run_check(spec_text(name="tight-reset", reset={"gap": "6.40000005"}))
    plan(report, DOUBLE)  # in double there is room
    with pytest.raises(ExportError, match="push the reset point out of the exported robust region"):
        plan(report, FLOAT)
