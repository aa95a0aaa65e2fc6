"""horizon.first_crossing: inf{t >= 0 : f(t) < 0}, exactly, with a proved-width bracket.

Every expected value is derived by hand from the function (a root of a linear or quadratic
equation in t or sqrt(t)); every bracket is checked with exact arithmetic: lo <= exact <= hi,
hi - lo <= 1e-12, and for polynomials also that f does not change sign on [0, lo].
"""

from __future__ import annotations

import pytest
import sympy

from cips_verify.quantities.horizon import Crossing, bracket, first_crossing

s = sympy.Symbol("s", real=True)
Q = sympy.Rational
WIDTH = Q(1, 10**12)


def assert_bracket(c: Crossing, exact) -> None:
    assert not c.infinite
    assert isinstance(c.lo, sympy.Rational) and isinstance(c.hi, sympy.Rational)
    assert exact.le(c.lo, c.exact), f"lo = {c.lo} > {c.exact}"
    assert exact.le(c.exact, c.hi), f"hi = {c.hi} < {c.exact}"
    assert 0 < c.hi - c.lo <= WIDTH


def test_linear_crossing_is_the_rational_root(exact):
    # 1.5 - 0.55 s < 0 exactly for s > 1.5 / 0.55 = 30/11 (the UAV's deterministic horizon)
    c = first_crossing(Q(3, 2) - Q(11, 20) * s, s)
    assert c.exact == Q(30, 11)
    assert_bracket(c, exact)


def test_sum_of_bias_and_noise_crosses_at_exactly_one_second(exact):
    # correction E5: 0.55 s + 0.95 sqrt(s) = 1.5 at s = 1 (0.55 + 0.95), not at 900/361
    c = first_crossing(Q(3, 2) - Q(11, 20) * s - Q(19, 20) * sympy.sqrt(s), s)
    assert c.exact == 1
    assert c.lo == 1 and c.hi == 1 + Q(1, 10**13)
    assert_bracket(c, exact)


def test_max_of_two_envelopes_takes_the_earlier_one(exact):
    # max(0.55 s, 0.95 sqrt(s)) = 1.5: the sqrt piece first, at (1.5/0.95)^2 = 900/361
    c = first_crossing(Q(3, 2) - sympy.Max(Q(11, 20) * s, Q(19, 20) * sympy.sqrt(s)), s)
    assert c.exact == Q(900, 361)
    assert_bracket(c, exact)


def test_min_of_two_envelopes_takes_the_later_one(exact):
    # min(0.55 s, 0.95 sqrt(s)) is 0.55 s until s = (0.95/0.55)^2 ~ 2.98 > 30/11
    c = first_crossing(Q(3, 2) - sympy.Min(Q(11, 20) * s, Q(19, 20) * sympy.sqrt(s)), s)
    assert c.exact == Q(30, 11)
    assert_bracket(c, exact)


def test_min_with_a_constant_piece():
    # min(1, 2 - s) < 0 iff s > 2
    assert first_crossing(sympy.Min(1, 2 - s), s).exact == 2


def test_abs_piece_crossing_on_the_far_side():
    # 2 - |s - 1| < 0 for s > 3 (and s < -1, which is not in [0, inf))
    assert first_crossing(2 - sympy.Abs(s - 1), s).exact == 3


@pytest.mark.parametrize(
    "f",
    [1 + s, (s - 1) ** 2, sympy.Integer(0), 1 - 2 * sympy.sqrt(s) + s, sympy.Max(1 - s, 0)],
    ids=["increasing", "touches-zero", "zero", "square-of-1-minus-sqrt", "max-with-zero"],
)
def test_never_negative_is_infinite(f):
    # a function that touches 0 without going below it never crosses: A is closed
    c = first_crossing(f, s)
    assert c is not None and c.infinite
    assert c.lo is None and c.hi is None


@pytest.mark.parametrize(
    "f",
    [-1 - s, s - 1, -s, s - 2 * sympy.sqrt(s), 1 - sympy.Abs(s - 3)],
    ids=["negative", "negative-then-positive", "zero-then-negative", "sqrt-dip", "abs"],
)
def test_negative_at_or_right_after_zero_is_zero(f, exact):
    c = first_crossing(f, s)
    assert c.exact == 0
    assert_bracket(c, exact)


def test_irrational_root_is_exact_radical(exact):
    c = first_crossing(2 - s**2, s)
    assert c.exact == sympy.sqrt(2)
    assert_bracket(c, exact)
    # the bracket is tight where it matters: lo^2 <= 2 <= hi^2 with rationals only
    assert c.lo**2 <= 2 <= c.hi**2


def test_radical_root_with_irrational_coefficient(exact):
    # 2 - sqrt(3) s < 0 for s > 2/sqrt(3)
    c = first_crossing(2 - sympy.sqrt(3) * s, s)
    assert exact.eq(c.exact, 2 / sympy.sqrt(3))
    assert_bracket(c, exact)


def test_cubic_root_is_a_root_object_with_exact_bracket(exact):
    f = s**3 - 2 * s**2 + Q(1, 10)
    c = first_crossing(f, s)
    assert_bracket(c, exact)
    assert exact.sign(f.subs(s, c.exact)) == 0  # it is a root
    poly = sympy.Poly(f, s)
    assert poly.count_roots(0, c.lo) == 0  # no earlier root: f > 0 on [0, lo]
    assert f.subs(s, 0) > 0
    assert f.subs(s, c.hi) < 0  # and negative just after


def test_sqrt_crossing_irrational(exact):
    # 1 - s - sqrt(s) = 0 at sqrt(s) = (sqrt(5) - 1)/2, s = (3 - sqrt(5))/2
    c = first_crossing(1 - s - sympy.sqrt(s), s)
    assert exact.eq(c.exact, (3 - sympy.sqrt(5)) / 2)
    assert_bracket(c, exact)


def test_outside_the_supported_class_is_none():
    assert first_crossing(1 - sympy.sqrt(s - 1), s) is None  # sqrt of a shifted variable


@pytest.mark.parametrize(
    ("f", "want"),
    [
        (5 - s ** Q(1, 4), 625),  # s^(1/4) = 5 at s = 5^4: with s = k^4, 5 - k < 0 iff k > 5
        (1 - s ** Q(1, 3), 1),  # k^3 = s: 1 - k < 0 iff k > 1
        # s = k^4: 5 - k - k^2 = 0 at k = (sqrt(21) - 1)/2, so s = k^4 = (71 - 11 sqrt(21))/2 ~ 10.30
        (5 - s ** Q(1, 4) - sympy.sqrt(s), (71 - 11 * sympy.sqrt(21)) / 2),
        (2 - s ** Q(3, 4), 2 * sympy.cbrt(2)),  # k^3 = 2 at k = cbrt(2): s = k^4 = 2 cbrt(2)
    ],
)
def test_roots_of_any_degree_cross_where_the_polynomial_statement_does(f, want, exact):
    c = first_crossing(f, s)
    assert exact.eq(c.exact, want)
    assert_bracket(c, exact)


def test_two_roots_closer_than_the_numeric_tolerance_are_not_merged():
    # (s - 1)(s - 1 - 1e-25) < 0 on (1, 1 + 1e-25): the crossing is 1, not "never"
    c = first_crossing(sympy.expand((s - 1) * (s - 1 - Q(1, 10**25))), s)
    assert c is not None and c.exact == 1


def test_a_tiny_scale_does_not_hide_the_sign():
    # 1e-50 (1 - s) is negative for s > 1 however small the factor
    c = first_crossing(Q(1, 10**50) * (1 - s), s)
    assert c is not None and c.exact == 1


@pytest.mark.parametrize(
    "value",
    [
        Q(0),
        Q(1, 3),
        Q(900, 361),
        sympy.sqrt(2),
        Q(21249, 7220) - 18 * sympy.sqrt(5) / 19,
        sympy.CRootOf(sympy.Symbol("x") ** 3 - 3 * sympy.Symbol("x") + 1, 2),
    ],
)
def test_bracket_holds_every_kind_of_value(value, exact):
    lo, hi = bracket(value)
    assert exact.le(lo, value) and exact.le(value, hi)
    assert hi - lo == Q(1, 10**13)
    assert lo.q in (1, *[10**k for k in range(1, 14)]) or (10**13) % lo.q == 0  # a readable decimal
