"""The enclosures of the Gaussian tail and of the first-passage law (cips_verify.stochastic).

The oracle is mpmath's own erfc at 60 digits, an independent implementation (not interval
arithmetic: a reference value, never a proof): every enclosure must contain it, and be tight
enough to decide the budgets the searches compare against.
"""

from __future__ import annotations

import itertools
from fractions import Fraction

import mpmath
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.stochastic.gauss import exact, tail
from cips_verify.stochastic.passage import FLOOR, exit_by, pointwise

mpmath.mp.dps = 60


def _q(z: Fraction) -> mpmath.mpf:
    return mpmath.erfc(mpmath.mpf(z.numerator) / z.denominator / mpmath.sqrt(2)) / 2


def _passage(mu: Fraction, sigma: Fraction, a: Fraction, t: Fraction) -> mpmath.mpf:
    m, s, a_, t_ = (mpmath.mpf(v.numerator) / v.denominator for v in (mu, sigma, a, t))
    z1 = (a_ - m * t_) / (s * mpmath.sqrt(t_))
    z2 = (a_ + m * t_) / (s * mpmath.sqrt(t_))
    return mpmath.ncdf(-z1) + mpmath.exp(2 * m * a_ / s**2) * mpmath.ncdf(-z2)


def _contains(enclosure, value: mpmath.mpf) -> bool:
    lo = mpmath.mpf(enclosure.lo.numerator) / enclosure.lo.denominator
    hi = mpmath.mpf(enclosure.hi.numerator) / enclosure.hi.denominator
    return lo <= value <= hi


rationals = st.fractions(min_value=-12, max_value=40, max_denominator=1000)


@settings(max_examples=60)
@given(rationals)
def test_the_tail_enclosure_contains_q_and_is_tight(z: Fraction) -> None:
    """Q(z) inside the interval, with at least 20 correct digits (the series at |z| < 2, the
    continued fraction above, 1 - phi R below -2)."""
    enclosure = tail(exact(z))
    lo, hi = mpmath.mpf(enclosure.a.a), mpmath.mpf(enclosure.b.b)
    q = _q(z)
    assert lo <= q <= hi
    assert (hi - lo) <= q * mpmath.mpf(10) ** -20


positive = st.fractions(min_value=Fraction(1, 100), max_value=20, max_denominator=100)


@settings(max_examples=40)
@given(st.fractions(min_value=0, max_value=10, max_denominator=100), positive, positive, positive)
def test_the_passage_enclosure_contains_the_closed_form(mu, sigma, a, t) -> None:
    p = exit_by(exact(mu), exact(sigma), exact(a), t)
    value = _passage(mu, sigma, a, t)
    if value < mpmath.mpf(FLOOR.numerator) / FLOOR.denominator:
        assert p.hi == FLOOR and p.lo == 0
    else:
        assert _contains(p, value)


def test_reflection_principle_without_drift() -> None:
    """mu = 0: P(sup_{s<=1} W_s >= 1.96) = 2 P(W_1 >= 1.96) = 2 * 0.0249979 = 0.0499958 (the
    normal table's 97.5% point is 1.959964, so 1.96 gives a little under 0.05)."""
    p = exit_by(exact(0), exact(1), exact(Fraction(196, 100)), Fraction(1))
    assert Fraction(49995, 10**6) < p.lo <= p.hi < Fraction(49996, 10**6)
    assert p.hi - p.lo < Fraction(1, 10**30)


def test_pointwise_tube_is_crossed_with_twice_its_risk() -> None:
    """Correction E4's counterexample: the pointwise 95% level of W_1 is 1.6448536; the path
    crosses it on [0, 1] with probability 2 * 0.05 = 0.10, twice the tube's stated risk."""
    level = exact(Fraction(16448536, 10**7))
    point = pointwise(exact(1), level, Fraction(1))
    path = exit_by(exact(0), exact(1), level, Fraction(1))
    assert Fraction(4999, 10**5) < point.lo <= point.hi < Fraction(5001, 10**5)
    assert Fraction(9999, 10**5) < path.lo <= path.hi < Fraction(10001, 10**5)


def test_probability_grows_with_time_and_falls_with_the_level() -> None:
    """The monotonicity every grid point's soundness rests on, at neighbouring rational points."""
    times = [Fraction(k, 10) for k in range(1, 60)]
    ps = [exit_by(exact(1), exact(1), exact(10), t) for t in times]
    assert all(a.hi <= b.lo or a.hi == FLOOR for a, b in itertools.pairwise(ps))
    levels = [Fraction(k, 4) for k in range(1, 40)]
    qs = [exit_by(exact(1), exact(1), exact(a), Fraction(1)) for a in levels]
    assert all(b.hi <= a.lo or b.hi == FLOOR for a, b in itertools.pairwise(qs))
