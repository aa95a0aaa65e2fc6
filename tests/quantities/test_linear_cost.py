"""The shortcuts that make `check`'s cost linear in the number of constraints (for speed) give
the same objects and the same exact decisions as the slow road.

- `model.at_least` / `above` / `at_most` / `below` build a comparison unevaluated only when sympy's own
  evaluation could not decide it, so the formula (and its SMT-LIB2 text in a certificate) is the
  object `e >= 0` would have given;
- `queries.premises` reads each rule once at a symbolic centre and radius and instantiates it:
  its verdict on a halfspace must be Hoelder's inequality computed by hand in Fractions;
- `horizon.first_crossing` answers a rational line without root isolation, and must agree with
  the general road (`general_crossing`) on it.
"""

from __future__ import annotations

from fractions import Fraction

import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.quantities.horizon import first_crossing, general_crossing
from cips_verify.model import build
from cips_verify.model.model import above, at_least, at_most, below
from cips_verify.obligations.queries import argued, premises
from cips_verify.spec import load_spec_text

X, Y = sympy.Symbol("x", real=True), sympy.Symbol("y", real=True)
P = sympy.Symbol("p", positive=True)  # a signed symbol: sympy can decide comparisons in it
ATOMS = (X, Y, P, X * Y, X**2, P**2, sympy.Integer(1))

rationals = st.fractions(min_value=-50, max_value=50, max_denominator=40)


@st.composite
def expressions(draw) -> sympy.Expr:
    """Sums of a few atoms with rational coefficients: linear, quadratic, ground, or in p > 0."""
    atoms = draw(st.lists(st.sampled_from(ATOMS), min_size=1, max_size=4))
    coefficients = draw(st.lists(rationals, min_size=len(atoms), max_size=len(atoms)))
    return sympy.Add(*[sympy.Rational(c.numerator, c.denominator) * a for c, a in zip(coefficients, atoms)])


@given(expressions())
def test_cheap_comparisons_are_sympys_own(e: sympy.Expr) -> None:
    assert at_least(e) == (e >= 0)
    assert above(e) == (e > 0)
    assert below(e) == (e < 0)
    assert at_most(e) == (e <= 0)


def test_decided_comparisons_still_evaluate() -> None:
    # p > 0 and a square are signed: the shortcut must not keep these as open relations
    assert at_least(P + 1) is sympy.true
    assert below(X**2 + 1) is sympy.false
    assert at_least(-(X**2) - 1) is sympy.false
    assert isinstance(at_least(X + 1), sympy.GreaterThan)


SPEC = """cips: 1
name: wedge
space: {{coordinates: [x, y], norm: {norm}}}
admissible:
  - {a}*x + {b}*y >= {c}
drift: {{lipschitz: 1}}
timing: {{sample_period: 0.1, latency: 0.1}}
regeneration:
  reset: {{x: 0, y: 0}}
window: 10
"""


def _dual(norm: str, a: Fraction, b: Fraction) -> Fraction:
    return {"max": abs(a) + abs(b), "sum": max(abs(a), abs(b))}[norm]


@given(
    st.sampled_from(["max", "sum"]),
    st.fractions(min_value=1, max_value=9, max_denominator=7),
    rationals,
    rationals,
    rationals,
    rationals,
    st.fractions(min_value=0, max_value=30, max_denominator=9),
)
def test_hoelder_rule_at_a_ground_centre_is_the_hand_computed_slack(norm, a, b, c, x0, y0, r) -> None:
    """B_r((x0, y0)) lies in {a x + b y >= c} iff a x0 + b y0 - c - r |(a, b)|_* >= 0, computed
    here in Fractions; the cached rule must decide the same, at every drawn radius."""
    model = build(load_spec_text(SPEC.format(norm=norm, a=a, b=b, c=c), "<wedge>"))
    g = model.pieces[0].expr
    centre = (sympy.Rational(x0.numerator, x0.denominator), sympy.Rational(y0.numerator, y0.denominator))
    radius = sympy.Rational(r.numerator, r.denominator)
    slack = a * x0 + b * y0 - c - r * _dual(norm, a, b)
    found = premises(model, g, centre, radius)
    assert found is not None and len(found.conditions) == 1
    assert found.conditions[0] == sympy.Rational(slack.numerator, slack.denominator)
    assert (argued(model, g, centre, radius) is not None) == (slack >= 0)


def test_the_rule_at_the_coordinates_is_the_eroded_constraint() -> None:
    """At the centre x itself the condition is g - r|a|_*: the erosion's own constraint."""
    model = build(load_spec_text(SPEC.format(norm="euclidean", a=3, b=4, c=-10), "<wedge>"))
    g = model.pieces[0].expr
    found = premises(model, g, model.symbols, sympy.Rational(1, 2))
    x, y = model.symbols
    assert sympy.expand(found.conditions[0] - (3 * x + 4 * y + 10 - sympy.Rational(5, 2))) == 0
    assert argued(model, g, model.symbols, sympy.Rational(1, 2), (found.conditions[0],)) is not None
    assert argued(model, g, model.symbols, sympy.Rational(1, 2), (g,)) is None  # the uneroded region is too big


@given(rationals, rationals)
def test_a_line_crosses_where_root_isolation_says(c0: Fraction, c1: Fraction) -> None:
    """The shortcut for f = c0 + c1 s (every halfspace under a Lipschitz bound) against the
    general road on the same line: the same exact crossing and bracket, or both infinite."""
    s = sympy.Symbol("s", real=True)
    f = sympy.Rational(c0.numerator, c0.denominator) + sympy.Rational(c1.numerator, c1.denominator) * s
    assert first_crossing(f, s) == general_crossing(f, s)
