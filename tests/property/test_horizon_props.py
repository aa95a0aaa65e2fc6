"""first_crossing on random bias-and-noise envelopes, against closed forms.

For c > 0 and a, b >= 0 (not both 0):
  c - a s - b sqrt(s):     sqrt(s) = (-b + sqrt(b^2 + 4ac)) / (2a), the positive root (E5, sum)
  c - max(a s, b sqrt(s)): min(c/a, (c/b)^2)                                    (max)
  c - min(a s, b sqrt(s)): max(c/a, (c/b)^2)                                    (min)
and every bracket holds the exact value, width <= 1e-12, checked exactly.
"""

from __future__ import annotations

from fractions import Fraction

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.quantities.horizon import first_crossing

s = sympy.Symbol("s", real=True)


def q(lo, hi, den):
    return st.fractions(min_value=lo, max_value=hi, max_denominator=den).map(lambda f: sympy.Rational(f.numerator, f.denominator))


coefficient = q(Fraction(1, 100), 10, 100).filter(lambda v: v > 0)


def check_bracket(c, exact) -> None:
    assert exact.le(c.lo, c.exact) and exact.le(c.exact, c.hi)
    assert 0 < c.hi - c.lo <= sympy.Rational(1, 10**12)


@pytest.mark.slow
@given(a=coefficient, b=coefficient, c=coefficient)
def test_sum_envelope(a, b, c, exact):
    crossing = first_crossing(c - a * s - b * sympy.sqrt(s), s)
    root = ((-b + sympy.sqrt(b**2 + 4 * a * c)) / (2 * a)) ** 2
    assert exact.eq(crossing.exact, root)
    check_bracket(crossing, exact)


@pytest.mark.slow
@given(a=coefficient, b=coefficient, c=coefficient)
def test_max_and_min_envelopes(a, b, c, exact):
    linear, noise = c / a, (c / b) ** 2
    high = first_crossing(c - sympy.Max(a * s, b * sympy.sqrt(s)), s)
    low = first_crossing(c - sympy.Min(a * s, b * sympy.sqrt(s)), s)
    assert high.exact == min(linear, noise)
    assert low.exact == max(linear, noise)
    check_bracket(high, exact)
    check_bracket(low, exact)


@given(a=coefficient, c=q(-10, 10, 50))
def test_linear_start_sign(a, c, exact):
    crossing = first_crossing(c - a * s, s)
    assert crossing.exact == max(c / a, 0)  # already outside at 0 when c < 0; leaves when c = 0
    check_bracket(crossing, exact)


@pytest.mark.slow
@given(a=coefficient, b=coefficient, c=coefficient)
def test_quadratic_drift(a, b, c, exact):
    # c - a s - b s^2: the positive root of b s^2 + a s - c
    crossing = first_crossing(c - a * s - b * s**2, s)
    assert exact.eq(crossing.exact, (-a + sympy.sqrt(a**2 + 4 * b * c)) / (2 * b))
    check_bracket(crossing, exact)
