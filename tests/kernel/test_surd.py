"""The kernel's exact numbers a + b sqrt(m) (`cips_verify/kernel/surd.py`) against sympy's exact
algebraic numbers: construction, field arithmetic, comparisons of any two radicands by squares,
floor and ceil, hashing, and the reader's round trip of the printed form.

sympy is the independent computation here (the kernel may not import it): it collects square
factors of a radicand itself (sqrt(8) is 2*sqrt(2)), so a difference of two equal numbers is
structurally zero and the sign of a non-zero one is decided by its own exact evaluation.
"""

from __future__ import annotations

import math
from fractions import Fraction

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_kernel.poly import Unsupported
from cips_kernel.expressions import polynomial
from cips_kernel.surd import Nested, Surd, compare, sign3

small = st.fractions(min_value=-20, max_value=20, max_denominator=12)
radicand = st.one_of(
    st.fractions(min_value=0, max_value=30, max_denominator=9), st.integers(0, 12).map(lambda k: Fraction(k * k, 4))
)  # perfect squares too


def exact(x: Fraction | Surd) -> sympy.Expr:
    x = Surd.of(x)
    return sympy.Rational(x.a) + sympy.Rational(x.b) * sympy.sqrt(sympy.Rational(x.m))


def rational(q: Fraction) -> sympy.Rational:
    return sympy.Rational(q.numerator, q.denominator)


def truth(a: Fraction, b: Fraction, m: Fraction) -> sympy.Expr:
    return rational(a) + rational(b) * sympy.sqrt(rational(m))


def sign(e: sympy.Expr) -> int:
    e = sympy.expand(sympy.radsimp(e))  # a quotient of surds has its denominator rationalised
    return 0 if e == 0 else (1 if e.is_positive else -1)


@given(small, small, radicand)
def test_a_surd_is_the_number_a_plus_b_sqrt_m(a, b, m):
    s = Surd(a, b, m)
    assert sympy.expand(exact(s) - truth(a, b, m)) == 0
    if b == 0 or math.isqrt(m.numerator) ** 2 == m.numerator and math.isqrt(m.denominator) ** 2 == m.denominator:
        assert isinstance(s.exact(), Fraction) and s.exact() == truth(a, b, m)  # a rational part only
    else:
        assert s.b == b and s.m == m


@pytest.mark.parametrize(
    "a, b, m, kept",
    [
        (Fraction(1), Fraction(0), Fraction(7), Fraction(1)),  # b = 0: the radicand is dropped
        (Fraction(-1), Fraction(3), Fraction(9, 4), Fraction(7, 2)),  # a perfect square
        (Fraction(2), Fraction(-5), Fraction(0), Fraction(2)),  # sqrt(0)
    ],
)
def test_a_surd_with_a_rational_value_is_that_rational(a, b, m, kept):
    s = Surd(a, b, m)
    assert s.b == 0 and s.m == 0 and s.exact() == kept and hash(s) == hash(kept)


def test_a_negative_radicand_is_refused():
    with pytest.raises(Unsupported, match="negative"):
        Surd(Fraction(0), Fraction(1), Fraction(-2))


@given(small, small, radicand, small, small, radicand)
def test_compare_is_the_sign_of_the_difference_for_any_two_radicands(a, b, m, c, d, n):
    x, y = Surd(a, b, m), Surd(c, d, n)
    want = sign(truth(a, b, m) - truth(c, d, n))
    assert compare(x, y) == want == -compare(y, x)
    assert (x < y, x <= y, x == y, x >= y, x > y) == (want < 0, want <= 0, want == 0, want >= 0, want > 0)


@given(small, small, radicand, small, radicand)
def test_sign3_is_the_sign_of_a_plus_two_roots(a, b, m, c, n):
    assert sign3(a, b, m, c, n) == sign(truth(a, b, m) + rational(c) * sympy.sqrt(rational(n)))


@pytest.mark.parametrize(
    "x, y, want",
    [
        (Surd(Fraction(0), Fraction(1), Fraction(8)), Surd(Fraction(0), Fraction(2), Fraction(2)), 0),  # one number
        (Surd(Fraction(1), Fraction(1), Fraction(2)), Surd(Fraction(1), Fraction(1), Fraction(2)), 0),
        (Surd(Fraction(3), Fraction(-2), Fraction(2)), Surd(Fraction(0), Fraction(1), Fraction(3)), -1),  # 0.17 < 1.73
        (Surd(Fraction(-3), Fraction(2), Fraction(2)), Fraction(0), -1),  # -0.17: negative a, positive b
        (Surd(Fraction(3), Fraction(-2), Fraction(2)), Fraction(0), 1),  # 0.17: positive a, negative b
        (Surd(Fraction(-2), Fraction(1), Fraction(4)), Fraction(0), 0),  # m a perfect square: -2 + 2
        (Surd(Fraction(0), Fraction(1), Fraction(2)), Fraction(99, 70), -1),  # sqrt(2) = 1.41421.. < 1.41428..
        (Surd(Fraction(0), Fraction(-1), Fraction(2)), Surd(Fraction(0), Fraction(-1), Fraction(3)), 1),  # negative b
    ],
)
def test_edge_comparisons(x, y, want):
    assert compare(x, y) == sign(exact(x) - exact(y)) == want


def test_equal_numbers_hash_alike():
    eight, two = Surd(Fraction(1), Fraction(1), Fraction(8)), Surd(Fraction(1), Fraction(2), Fraction(2))
    assert eight == two and hash(eight) == hash(two) and len({eight, two}) == 1
    assert Surd(Fraction(5)) == Fraction(5) and hash(Surd(Fraction(5))) == hash(Fraction(5))
    assert Surd(Fraction(1), Fraction(1), Fraction(2)) != Surd(Fraction(1), Fraction(-1), Fraction(2))


@given(small, small, small, small, radicand)
def test_field_arithmetic_in_one_radicand(a, b, c, d, m):
    x, y = Surd(a, b, m), Surd(c, d, m)
    ex, ey = exact(x), exact(y)
    assert sympy.expand(exact(x + y) - (ex + ey)) == 0
    assert sympy.expand(exact(x - y) - (ex - ey)) == 0
    assert sympy.expand(exact(x * y) - ex * ey) == 0
    assert sympy.expand(exact(-x) + ex) == 0
    assert sympy.expand(exact(x**3) - ex**3) == 0
    assert sign(exact(abs(x)) - sympy.Abs(ex)) == 0
    if sign(ey) != 0:
        assert sign(exact(x / y) - ex / ey) == 0
        assert sign(exact(c / y) - rational(c) / ey) == 0
    else:
        with pytest.raises(ZeroDivisionError):
            x / y


@given(small, small, st.integers(1, 20), st.integers(1, 6))
def test_radicands_whose_ratio_is_a_square_share_a_field(a, b, m, k):
    x, y = Surd(a, b, Fraction(m)), Surd(Fraction(1), Fraction(1), Fraction(m * k * k))
    assert sign(exact(x + y) - exact(x) - exact(y)) == 0 and sign(exact(x * y) - exact(x) * exact(y)) == 0


def test_two_fields_are_refused_in_one_number():
    with pytest.raises(Unsupported, match="sqrt"):
        Surd.sqrt(Fraction(2)) + Surd.sqrt(Fraction(3))
    with pytest.raises(Unsupported):
        Surd.sqrt(Fraction(2)) * Surd(Fraction(1), Fraction(1), Fraction(3))


@given(small, st.fractions(min_value=-(10**6), max_value=10**6, max_denominator=7), radicand)
def test_floor_and_ceil_are_exact(a, b, m):
    s = Surd(a, b, m)
    assert math.floor(s) == sympy.floor(exact(s)) and math.ceil(s) == sympy.ceiling(exact(s))


@given(small, small, radicand)
def test_the_printed_form_reads_back_to_the_same_number(a, b, m):
    s = Surd(a, b, m)
    read = polynomial(str(s), ()).get((), Fraction(0))
    assert compare(read, s) == 0


@settings(max_examples=50)
@given(st.lists(st.tuples(small, small, radicand), min_size=1, max_size=6))
def test_sorting_by_compare_agrees_with_sympy(values):
    numbers = [Surd(*v) for v in values]
    ordered = sorted(numbers)
    assert all(sign(exact(p) - exact(q)) <= 0 for p, q in zip(ordered, ordered[1:]))


def nested(n: Nested | Fraction) -> sympy.Expr:
    if not isinstance(n, Nested):
        return rational(n)  # b = 0: a rational
    return rational(n.a) + rational(n.b) * sympy.sqrt(exact(n.x))


def nested_sign(e: sympy.Expr) -> int:
    """The sign of a number with nested radicals, by sympy's own exact evaluation (high precision
    with a proof of zero by minimal polynomial when the digits do not decide)."""
    if sympy.minimal_polynomial(e, sympy.Symbol("t")).subs("t", 0) == 0:
        return 0
    return 1 if sympy.N(e, 60) > 0 else -1


positive = st.fractions(min_value=0, max_value=30, max_denominator=9)


@settings(max_examples=60, deadline=None)
@given(small, small, positive, small, radicand, small, small, radicand)
def test_a_nested_radical_compares_exactly_with_a_surd(a, b, p, q, m, c, d, n):
    """sign(a + b sqrt(p + q sqrt m) - (c + d sqrt n)): the inner number is kept >= 0."""
    inner = Surd(p, q, m)
    if compare(inner, 0) < 0:
        inner = -inner
    x = Nested(a, b, inner.exact() if isinstance(inner, Surd) else inner)
    y = Surd(c, d, n)
    assert compare(x, y) == nested_sign(nested(x) - exact(y))


@settings(max_examples=40, deadline=None)
@given(small, small, positive, small, radicand)
def test_a_nested_radical_floors_and_shifts_exactly(a, b, p, q, m):
    inner = Surd(p, q, m)
    if compare(inner, 0) < 0 or isinstance(inner.exact(), Fraction):
        return
    x = Nested(a, b, inner)
    assert math.floor(x) == sympy.floor(nested(x))
    shifted = (x - Fraction(1, 8)) / Fraction(1, 5)
    assert sympy.simplify(nested(shifted) - (nested(x) - sympy.Rational(1, 8)) * 5) == 0


def test_the_reader_reads_a_recorded_nested_radical_but_not_one_in_a_constraint():
    """cassini_two_lobes' tau* (the distance to a quartic's boundary) as `check` records it."""
    tau = polynomial("sqrt(-51 + 10*sqrt(102))/20", ())[()]
    assert isinstance(tau, Nested)
    trigger = polynomial("-1/8 + sqrt(-51 + 10*sqrt(102))/20", ())[()]
    assert trigger == tau - Fraction(1, 8) and trigger != tau
    assert compare(tau, Fraction(35353, 100000)) > 0 > compare(tau, Fraction(35354, 100000))
    with pytest.raises(Unsupported, match="nested"):
        polynomial("x - sqrt(1 + sqrt(2))", ("x",))
    with pytest.raises(Unsupported):
        compare(tau, Nested(Fraction(0), Fraction(1), Surd.sqrt(Fraction(3))))
