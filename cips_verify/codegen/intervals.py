"""Closed intervals with exact rational endpoints, and rational bounds on square roots.

The margin proof is an interval argument checked in rationals: every endpoint is a
`Fraction`, every square root is bounded by integer `isqrt` from the right side, so nothing
here rounds the wrong way. An endpoint may be `None` (unbounded) only where a box says a
coordinate is not bounded yet; products and magnitudes require bounded intervals, and asking
for one otherwise is a bug in the caller.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction


@dataclass(frozen=True, slots=True)
class Interval:
    lo: Fraction | None  # None: unbounded below
    hi: Fraction | None  # None: unbounded above

    @staticmethod
    def point(q: Fraction) -> "Interval":
        return Interval(q, q)

    @property
    def bounded(self) -> bool:
        return self.lo is not None and self.hi is not None

    @property
    def empty(self) -> bool:
        return self.lo is not None and self.hi is not None and self.lo > self.hi

    def ends(self) -> tuple[Fraction, Fraction]:
        """(lo, hi) of a bounded interval (every enclosure of a constant is one); asked of an
        unbounded interval it raises: a bug in the caller."""
        if self.lo is None or self.hi is None:
            raise ValueError(f"the interval [{self.lo}, {self.hi}] is unbounded: it has no finite ends")
        return self.lo, self.hi

    def magnitude(self) -> Fraction:
        """max |x| over the interval."""
        assert self.lo is not None and self.hi is not None
        return max(abs(self.lo), abs(self.hi))

    def __add__(self, other: "Interval") -> "Interval":
        lo = None if self.lo is None or other.lo is None else self.lo + other.lo
        hi = None if self.hi is None or other.hi is None else self.hi + other.hi
        return Interval(lo, hi)

    def __neg__(self) -> "Interval":
        return Interval(None if self.hi is None else -self.hi, None if self.lo is None else -self.lo)

    def __sub__(self, other: "Interval") -> "Interval":
        return self + (-other)

    def scale(self, k: Fraction) -> "Interval":
        if k < 0:
            return (-self).scale(-k)
        return Interval(None if self.lo is None else k * self.lo, None if self.hi is None else k * self.hi)

    def __mul__(self, other: "Interval") -> "Interval":
        products = [a * b for a in self.ends() for b in other.ends()]
        return Interval(min(products), max(products))

    def square(self) -> "Interval":
        """{x^2}: tighter than self * self, which forgets that both factors are the same x."""
        assert self.lo is not None and self.hi is not None
        if self.lo >= 0:
            return Interval(self.lo**2, self.hi**2)
        if self.hi <= 0:
            return Interval(self.hi**2, self.lo**2)
        return Interval(Fraction(0), self.magnitude() ** 2)

    def intersect(self, other: "Interval") -> "Interval":
        lo = self.lo if other.lo is None else other.lo if self.lo is None else max(self.lo, other.lo)
        hi = self.hi if other.hi is None else other.hi if self.hi is None else min(self.hi, other.hi)
        return Interval(lo, hi)


def sqrt_down(q: Fraction, bits: int) -> Fraction:
    """A rational <= sqrt(q), within 2^-bits of it (q >= 0)."""
    scale = 4**bits
    return Fraction(math.isqrt(q.numerator * scale // q.denominator), 2**bits)


def sqrt_up(q: Fraction, bits: int) -> Fraction:
    """A rational >= sqrt(q), within 2^-bits of it (q >= 0)."""
    low = sqrt_down(q, bits)
    return low if low * low == q else low + Fraction(1, 2**bits)
