"""Rigorous enclosures of the Gaussian tail Q(z) = P(Z >= z) and the Mills ratio
R(z) = Q(z) / phi(z), in mpmath's interval arithmetic (`iv`, which ships with sympy).

mpmath's `iv.erfc` does not evaluate, so the tail is built from two classical expansions whose
truncation error has a proved bound:

- |z| < 3: R(z) = sqrt(pi/2) e^(z^2/2) - sum_{n>=0} z^(2n+1) / (2n+1)!!, all terms of one sign;
  past n0 the ratio of consecutive terms is z^2/(2n+3) < 1, so the tail after the N-th term is
  at most |term_N| / (1 - z^2/(2N+3)).
- z >= 3: Laplace's continued fraction R(z) = 1/(z + 1/(z + 2/(z + 3/(z + ...)))); its
  partial denominators and numerators are positive, so two consecutive approximants enclose R.

An interval argument is enclosed pointwise: each approximant is evaluated in interval
arithmetic over the whole argument interval, and R lies between two consecutive ones at every
point, so the hull of their enclosures contains R over the interval.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from fractions import Fraction

from mpmath import iv, libmp

SERIES_LIMIT = 3  # |z| below this: the series; at or above: the continued fraction
PRECISION = 40  # decimal digits of the interval endpoints
TERMS = 80  # series terms; at |z| <= 3 the last is below 9^80 / 161!! (about 1e-70)


def depth(z: float) -> int:
    """How deep the continued fraction goes at z >= 3: its two approximants close in roughly
    like e^(-2 z sqrt(2 n)), so this depth gives about 40 digits. Any depth encloses R (the
    enclosure is a hull of two approximants); the depth only sets how tight."""
    return min(600, math.ceil(2 * (25 / z) ** 2) + 10)


@contextmanager
def precise() -> Iterator[None]:
    """iv's working precision at PRECISION digits for a computation (or more, where a caller has
    set more: `obligations.refutation` refines a sign), restored after (iv has no workdps of its
    own)."""
    saved = iv.dps
    iv.dps = max(saved, PRECISION)
    try:
        yield
    finally:
        iv.dps = saved


def exact(value: Fraction | int) -> iv.mpf:
    """A rational as the tightest interval of the working precision."""
    value = Fraction(value)
    with precise():
        return iv.mpf(value.numerator) / value.denominator


def ends(x: iv.mpf) -> tuple[Fraction, Fraction]:
    """The interval's endpoints as exact rationals, from its raw binary form. Comparing an
    interval with a Python number goes through mpmath's conversion inside a bare `except:`,
    which would swallow a KeyboardInterrupt (the command line's SIGTERM and Ctrl-C), so every
    decision here compares these instead."""
    lo, hi = x._mpi_
    return Fraction(*libmp.to_rational(lo)), Fraction(*libmp.to_rational(hi))


def hull(a: iv.mpf, b: iv.mpf) -> iv.mpf:
    return iv.mpf([min(a.a, b.a), max(a.b, b.b)])


def _series(z: iv.mpf) -> iv.mpf:
    total, term = iv.mpf(0), z
    for n in range(TERMS):
        total += term
        term = term * z * z / (2 * n + 3)
    ratio = z * z / (2 * TERMS + 3)
    assert ends(ratio)[1] < 1
    tail = abs(term) / (1 - ratio)
    # every term of the series has the sign of z, so the sum lies between total and total + tail*sign
    lo, hi = ends(z)
    rest = iv.mpf([0, tail.b]) if lo >= 0 else iv.mpf([-tail.b, tail.b]) if hi > 0 else iv.mpf([-tail.b, 0])
    return iv.sqrt(iv.pi / 2) * iv.exp(z * z / 2) - (total + rest)


def _fraction(z: iv.mpf, levels: int) -> iv.mpf:
    value = z
    for k in range(levels, 0, -1):
        value = z + k / value
    return 1 / value


def mills(z: iv.mpf) -> iv.mpf:
    """An interval containing R(z) = Q(z)/phi(z) at every point of z."""
    lo, hi = ends(z)
    with precise():
        if lo >= SERIES_LIMIT:
            n = depth(float(lo))
            return hull(_fraction(z, n), _fraction(z, n + 1))
        if -SERIES_LIMIT - 1 < lo and hi < SERIES_LIMIT + 1:  # where TERMS terms reach far past PRECISION
            return _series(z)
        raise ValueError("the Mills ratio of a negative argument below -3 is not needed: use tail()")


def density(z: iv.mpf) -> iv.mpf:
    """phi(z) = e^(-z^2/2) / sqrt(2 pi)."""
    with precise():
        return iv.exp(-z * z / 2) / iv.sqrt(2 * iv.pi)


def tail(z: iv.mpf) -> iv.mpf:
    """An interval containing Q(z) = P(Z >= z), Z standard normal, at every point of z."""
    with precise():
        if ends(z)[1] <= -SERIES_LIMIT:
            return 1 - density(-z) * mills(-z)
        return density(z) * mills(z)
