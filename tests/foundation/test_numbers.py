"""numbers: exact display (decimals for terminating rationals), solver model values, the
constraint text of reports, and the nearest double of the JSON `value` field."""

from __future__ import annotations

import math
from fractions import Fraction

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.foundation.numbers import (
    constraint_text,
    decimal,
    expr_text,
    from_model,
    is_terminating,
    nearest_double,
    show,
)

Q = sympy.Rational
gap, e = sympy.symbols("gap e", real=True)


@pytest.mark.parametrize(
    ("q", "text"),
    [
        (Q(111, 20), "5.55"),
        (Q(-5, 4), "-1.25"),
        (Q(3), "3"),
        (Q(0), "0"),
        (Q(1, 1024), "0.0009765625"),
        (Q(-1, 8), "-0.125"),
        (Q(32, 5), "6.4"),
    ],
)
def test_decimal_is_the_exact_expansion(q, text):
    assert decimal(q) == text
    assert Q(text) == q


@given(st.integers(-(10**9), 10**9), st.integers(0, 12), st.integers(0, 12))
def test_decimal_round_trips_every_terminating_rational(n, twos, fives):
    q = Q(n, 2**twos * 5**fives)
    assert is_terminating(q)
    assert Q(decimal(q)) == q


@pytest.mark.parametrize(
    ("q", "terminating"), [(Q(1, 3), False), (Q(7, 40), True), (Q(900, 361), False), (Q(5), True), (Q(1, 6), False)]
)
def test_is_terminating(q, terminating):
    assert is_terminating(q) is terminating


def test_show_prints_decimals_exact_fractions_and_radicals():
    assert show(Q(111, 20)) == "5.55"
    assert show(Fraction(1, 4)) == "0.25"
    assert show(None) == "inf"
    assert show(Q(900, 361)) == "900/361 (~2.49307)"
    text = show(Q(21249, 7220) - 18 * sympy.sqrt(5) / 19)
    assert text.startswith("21249/7220 - 18*sqrt(5)/19 (~0.82469")
    assert show(Q(-1, 3)) == "-1/3 (~-0.333333)"


def test_expr_text_uses_decimals_and_lower_case_max():
    assert expr_text(gap - Q(32, 5)) == "gap - 6.4"
    assert expr_text(sympy.Max(Q(11, 20) * sympy.Symbol("h"), Q(19, 20) * sympy.sqrt(sympy.Symbol("h")))).startswith("max(")
    assert "Max" not in expr_text(sympy.Min(gap, 1))


@pytest.mark.parametrize(
    ("text", "value"),
    [("111/20", Q(111, 20)), ("-3/4", Q(-3, 4)), ("7", Q(7)), ("0", Q(0)), ("~1.25", Q(5, 4)), ("~-1.4142", Q(-14142, 10000))],
)
def test_from_model_reads_exact_and_approximate_values(text, value):
    got = from_model(text)
    assert got == value
    assert isinstance(got, sympy.Rational)


def test_constraint_text_puts_constants_on_the_right():
    assert constraint_text(gap - Q(32, 5)) == "gap >= 6.4"
    assert constraint_text(Q(3, 2) - e) == "e <= 1.5"
    assert constraint_text(-e + Q(3, 2) - 57 * sympy.sqrt(5) / 200) == "e <= 1.5 - 57*sqrt(5)/200"
    assert constraint_text(gap - 3, "==") == "gap == 3"
    assert constraint_text(3 - gap, "==") == "gap == 3"


def _is_nearest(d: float, value, exact) -> bool:
    """No double is strictly closer to value than d (exact comparison)."""
    dq = Fraction(d)
    for other in (math.nextafter(d, math.inf), math.nextafter(d, -math.inf)):
        oq = Fraction(other)
        # |other - v| < |d - v|  <=>  (other - v)^2 < (d - v)^2
        v = sympy.sympify(value)
        lhs = (Q(oq.numerator, oq.denominator) - v) ** 2
        rhs = (Q(dq.numerator, dq.denominator) - v) ** 2
        if exact.lt(sympy.expand(lhs), sympy.expand(rhs)):
            return False
    return True


@given(q=st.fractions(min_value=-(10**6), max_value=10**6, max_denominator=10**9))
def test_nearest_double_of_a_rational(q, exact):
    value = Q(q.numerator, q.denominator)
    d = nearest_double(value)
    assert d == float(value)  # sympy's own correctly rounded conversion agrees
    assert _is_nearest(d, value, exact)


@pytest.mark.parametrize(
    "value", [Q(900, 361), sympy.sqrt(2), Q(15473, 7220), 57 * sympy.sqrt(5) / 200, Q(21249, 7220) - 18 * sympy.sqrt(5) / 19]
)
def test_nearest_double_of_the_paper_numbers(value, exact):
    d = nearest_double(value)
    assert _is_nearest(d, value, exact)
    assert nearest_double(None) is None


def test_a_long_exact_value_is_shown_rounded_with_its_length():
    """A 2x161-digit rational (10^160 + 1) / (3 * 10^160) is about 0.3333...: a person reads 17
    significant digits, never the 320 digits (those stay in JSON and certificates)."""
    big = sympy.Rational(10**160 + 1, 3 * 10**160)
    text = show(big)
    assert text.startswith("~0.33333333333333") and f"exact: {len(str(big))} characters" in text
    assert len(text) < 60


def test_a_short_exact_value_is_shown_exactly():
    assert show(sympy.Rational(900, 361)) == "900/361 (~2.49307)"
