"""The law of the first passage of Brownian motion with drift, enclosed at rational points.

For X_s = mu s + sigma W_s (W a standard Brownian motion, mu >= 0, sigma > 0) and a level a > 0,

    P(sup_{s<=t} X_s >= a) = Q(z1) + e^(2 mu a / sigma^2) Q(z2),
    z1 = (a - mu t) / (sigma sqrt t),  z2 = (a + mu t) / (sigma sqrt t),

(the reflection principle with Girsanov's change of drift; mu = 0 gives 2 Q(a / (sigma sqrt t)),
the reflection principle P(sup W >= a) = 2 P(W_t >= a)). The factor e^(2 mu a/sigma^2) is huge
where Q(z2) is tiny; written with the Mills ratio R = Q/phi the two cancel exactly:
e^(2 mu a/sigma^2) phi(z2) = phi(z1), so the second term is phi(z1) R(z2) and no enclosure
multiplies an overflow by an underflow.

The probability is non-decreasing in t and non-increasing in a (the event grows with t and
shrinks with a), which is what lets one rational point stand for an interval of times or levels.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import mpmath
from mpmath import iv, libmp

from .gauss import density, exact, mills, precise, tail


@dataclass(frozen=True, slots=True)
class Enclosure:
    """A probability p with lo <= p <= hi, both exact rationals (the interval's endpoints)."""

    lo: Fraction
    hi: Fraction

    def __add__(self, other: Enclosure) -> Enclosure:
        return Enclosure(self.lo + other.lo, min(Fraction(1), self.hi + other.hi))

    def text(self) -> str:
        return (
            f"[{mpmath.nstr(mpmath.mpf(self.lo.numerator) / self.lo.denominator, 8)}, "
            f"{mpmath.nstr(mpmath.mpf(self.hi.numerator) / self.hi.denominator, 8)}]"
        )


BITS = 160  # an endpoint's bits once rounded outward
FLOOR = Fraction(1, 2**400)  # a probability below this is stated as "at most FLOOR"


def _outward(end: tuple, rounding: str) -> Fraction:
    """A raw binary endpoint rounded outward to BITS bits, as an exact rational (through an
    mpf it would round to mpmath's working precision, in either direction)."""
    return Fraction(*libmp.to_rational(libmp.mpf_pos(end, BITS, rounding)))


def enclosure(x: iv.mpf) -> Enclosure:
    """The interval as exact rationals, outward: a tiny probability is kept as 0 <= p <= FLOOR,
    so that no rational carries a denominator of thousands of digits."""
    low, high = x._mpi_
    if _tiny(high):
        return Enclosure(Fraction(0), FLOOR)
    lo = Fraction(0) if _tiny(low) else max(Fraction(0), _outward(low, libmp.round_floor))
    return Enclosure(lo, min(Fraction(1), _outward(high, libmp.round_ceiling)))


def _tiny(end: tuple) -> bool:
    """|end| < FLOOR, read from the raw form (sign, mantissa, exponent, bits): below 2^(exp + bits)."""
    _, man, exp, bits = end
    return not man or exp + bits < -400


def exit_by(mu: iv.mpf, sigma: iv.mpf, a: iv.mpf, t: Fraction) -> Enclosure:
    """P(sup_{s<=t} (mu s + sigma W_s) >= a) for intervals mu >= 0, sigma > 0, a > 0 and t > 0.

    mu, sigma and a are intervals because a constraint's dual norm can be irrational (sqrt 2);
    the enclosure holds at every point of them."""
    assert t > 0
    with precise():
        spread = sigma * iv.sqrt(exact(t))
        z1 = (a - mu * exact(t)) / spread
        z2 = (a + mu * exact(t)) / spread
        return enclosure(tail(z1) + density(z1) * mills(z2))


def pointwise(sigma: iv.mpf, a: iv.mpf, t: Fraction) -> Enclosure:
    """P(sigma W_t >= a) at the single time t: what a pointwise tube bounds (Def 4.2 of the
    paper), half the pathwise probability of the same level (correction E4)."""
    with precise():
        return enclosure(tail(a / (sigma * iv.sqrt(exact(t)))))
