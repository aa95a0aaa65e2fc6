"""Chance-constrained bounds re-derived with rationals only: the first-passage probability of
Brownian motion with drift, enclosed by exact rational arithmetic (no mpmath, no float).

    P(sup_{s<=t} (mu s + sigma W_s) >= a) = Q(z1) + phi(z1) R(z2),
    z1 = (a - mu t)/(sigma sqrt t),  z2 = (a + mu t)/(sigma sqrt t),

R the Mills ratio Q/phi (the factor e^(2 mu a/sigma^2) of the reflection-principle form cancels
against phi(z2) exactly). The bounds, each proved:

- exp(x): Taylor at x / 2^k (|x / 2^k| <= 1/2, remainder below 2 |y|^n / n!), squared k times;
- pi: Machin's 16 atan(1/5) - 4 atan(1/239), atan by its alternating series (partial sums
  bracket it);
- sqrt: integer square roots of the scaled numerator and denominator;
- R(z), |z| < 3: sqrt(pi/2) e^(z^2/2) - sum z^(2n+1)/(2n+1)!!, the tail after N terms below
  |term_N| / (1 - z^2/(2N+3)); z >= 3: Laplace's continued fraction, two consecutive
  approximants on either side (positive partial numerators and denominators).

Every intermediate is an interval [lo, hi] of rationals rounded outward to BITS significant
bits, so no denominator grows without bound. The caller states what it checks: `at_most`
(the upper end <= a budget: a proof) and `above` (the lower end > a budget: a refutation).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

from .surd import Surd

BITS = 192  # significant bits an endpoint keeps, rounded outward
SERIES_LIMIT = 3
TERMS = 80


def _round(q: Fraction, up: bool) -> Fraction:
    """q rounded to BITS significant bits, toward +inf when `up`, else toward -inf."""
    if q == 0:
        return q
    shift = BITS - (abs(q.numerator).bit_length() - q.denominator.bit_length())
    scaled = q * (Fraction(2) ** shift)
    whole = math.ceil(scaled) if up else math.floor(scaled)
    return Fraction(whole) / (Fraction(2) ** shift)


@dataclass(frozen=True, slots=True)
class Interval:
    """The closed interval [lo, hi] of rationals."""

    lo: Fraction
    hi: Fraction

    @staticmethod
    def of(q: Fraction | int) -> Interval:
        q = Fraction(q)
        return Interval(q, q)

    def out(self) -> Interval:
        return Interval(_round(self.lo, False), _round(self.hi, True))

    def __add__(self, o: Interval) -> Interval:
        return Interval(self.lo + o.lo, self.hi + o.hi).out()

    def __sub__(self, o: Interval) -> Interval:
        return Interval(self.lo - o.hi, self.hi - o.lo).out()

    def __neg__(self) -> Interval:
        return Interval(-self.hi, -self.lo)

    def __mul__(self, o: Interval) -> Interval:
        ends = (self.lo * o.lo, self.lo * o.hi, self.hi * o.lo, self.hi * o.hi)
        return Interval(min(ends), max(ends)).out()

    def __truediv__(self, o: Interval) -> Interval:
        if o.lo <= 0 <= o.hi:
            raise ZeroDivisionError("an interval divisor that contains 0")
        return self * Interval(1 / o.hi, 1 / o.lo)

    def scale(self, q: Fraction) -> Interval:
        return self * Interval.of(q)


def sqrt(x: Interval) -> Interval:
    """[sqrt(lo), sqrt(hi)] enclosed, lo >= 0."""
    assert x.lo >= 0

    def root(q: Fraction, up: bool) -> Fraction:
        shift = 2 * BITS
        n = q.numerator * (1 << shift) // q.denominator + (1 if up else 0)
        r = math.isqrt(n)
        if up and r * r < n:
            r += 1
        return Fraction(r, 1 << BITS)

    return Interval(root(x.lo, False), root(x.hi, True))


def _exp_small(y: Fraction, up: bool) -> Fraction:
    """e^y for |y| <= 1/2: the first 60 Taylor terms summed exactly, remainder below
    2 |y|^60 / 60! (e^|y| < 2), then rounded outward once."""
    total, term = Fraction(0), Fraction(1)
    for k in range(60):
        total += term
        term = term * y / (k + 1)
    bound = 2 * abs(y) ** 60 / math.factorial(60)
    return _round(total + bound if up else total - bound, up)


def exp(x: Interval) -> Interval:
    """e^x over the interval (monotone: the ends' bounds)."""

    def one(q: Fraction, up: bool) -> Fraction:
        k = max(0, abs(q).numerator.bit_length() - abs(q).denominator.bit_length() + 2)
        value = _exp_small(q / (1 << k), up)
        for _ in range(k):
            value = _round(value * value, up)
        return value

    return Interval(one(x.lo, False), one(x.hi, True))


def _atan_inverse(n: int) -> Interval:
    """atan(1/n), n >= 2: partial sums of the alternating series with decreasing terms bracket it."""
    total, k = Fraction(0), 0
    while True:
        term = Fraction(1, (2 * k + 1) * n ** (2 * k + 1))
        nxt = total + term if k % 2 == 0 else total - term
        if term < Fraction(1, 2 ** (BITS + 8)):
            return Interval(min(total, nxt), max(total, nxt))
        total, k = nxt, k + 1


PI = _atan_inverse(5).scale(Fraction(16)) - _atan_inverse(239).scale(Fraction(4))


def density(z: Interval) -> Interval:
    """phi(z) = e^(-z^2/2) / sqrt(2 pi)."""
    square = z * z
    if z.lo <= 0 <= z.hi:
        square = Interval(Fraction(0), square.hi)
    return exp(-square.scale(Fraction(1, 2))) / sqrt(PI.scale(Fraction(2)))


def _series(z: Interval) -> Interval:
    total, term = Interval.of(0), z
    for n in range(TERMS):
        total = total + term
        term = term * z * z.scale(Fraction(1, 2 * n + 3))
    ratio = max(abs(z.lo), abs(z.hi)) ** 2 / (2 * TERMS + 3)
    assert ratio < 1
    tail = max(abs(term.lo), abs(term.hi)) / (1 - ratio)
    rest = Interval(Fraction(0) if z.lo >= 0 else -tail, tail if z.hi > 0 else Fraction(0))
    square = z * z
    if z.lo <= 0 <= z.hi:
        square = Interval(Fraction(0), square.hi)
    return sqrt(PI.scale(Fraction(1, 2))) * exp(square.scale(Fraction(1, 2))) - (total + rest)


def _fraction(z: Interval, levels: int) -> Interval:
    value = z
    for k in range(levels, 0, -1):
        value = z + Interval.of(k) / value
    return Interval.of(1) / value


def mills(z: Interval) -> Interval:
    """R(z) = Q(z)/phi(z) enclosed, z > -4."""
    if z.lo >= SERIES_LIMIT:
        n = min(600, math.ceil(2 * (25 / float(z.lo)) ** 2) + 10)
        a, b = _fraction(z, n), _fraction(z, n + 1)
        return Interval(min(a.lo, b.lo), max(a.hi, b.hi))
    assert z.lo > -SERIES_LIMIT - 1 and z.hi < SERIES_LIMIT + 1
    return _series(z)


def tail(z: Interval) -> Interval:
    """Q(z) = P(Z >= z) enclosed."""
    if z.hi <= -SERIES_LIMIT:
        return Interval.of(1) - density(-z) * mills(-z)
    return density(z) * mills(z)


def passage(mu: Interval, sigma: Interval, a: Interval, t: Fraction) -> Interval:
    """P(sup_{s<=t} (mu s + sigma W_s) >= a), mu >= 0, sigma > 0, a > 0, t > 0, enclosed."""
    assert t > 0 and sigma.lo > 0
    spread = sigma * sqrt(Interval.of(t))
    z1 = (a - mu.scale(t)) / spread
    z2 = (a + mu.scale(t)) / spread
    p = tail(z1) + density(z1) * mills(z2)
    return Interval(max(Fraction(0), p.lo), min(Fraction(1), p.hi))


def enclose(x: Fraction | Surd) -> Interval:
    """An exact a + b sqrt(m) as an interval."""
    if isinstance(x, Fraction):
        return Interval.of(x)
    return Interval.of(x.a) + Interval.of(x.b) * sqrt(Interval.of(x.m))


@dataclass(frozen=True, slots=True)
class Line:
    """One constraint k.x + b >= 0 as a 1-D process: pathwise k.c(s) + b >= start - rate s -
    scale B_s with rate L |k|_* and scale sigma |k|_2 (the adversary's drift along k is at most
    L |k|_* by Hoelder, k.W is a Brownian motion of scale |k|_2), B standard. For a euclidean
    ball the tangent face at the nearest boundary point: rate L, scale sigma."""

    rate: Interval
    scale: Interval


def union(lines: tuple[Line, ...], levels: tuple[Interval, ...], t: Fraction) -> Interval:
    """The union bound over the constraints: the sum of their first-passage enclosures (faces of
    one law, a box's sides from its centre, evaluated once)."""
    total, seen = Interval.of(0), {}
    for line, level in zip(lines, levels):
        if (line, level) not in seen:
            seen[line, level] = passage(line.rate, line.scale, level, t)
        total = total + seen[line, level]
    return total


def ball(rate: Interval, noise: Interval, a: Interval, t: Fraction, n: int) -> Fraction:
    """An upper bound of P(leave the euclidean ball by t) from margin a, in R^n: pathwise
    |c(s) - c| <= |x0 - c| + L s + sigma |W_s|, and Doob's inequality for exp(theta |W|^2) at its
    best theta gives (2u/n)^(n/2) e^(n/2 - u) with u = r^2/(2t), r = (a - L t)/sigma, when
    u > n/2 (else the bound 1)."""
    r = (a - rate.scale(t)) / noise
    if r.lo <= 0:
        return Fraction(1)
    u = (r * r).scale(Fraction(1, 2) / t)
    if u.lo <= Fraction(n, 2):
        return Fraction(1)
    base = u.scale(Fraction(2, n))
    factor = Interval.of(1)
    for _ in range(n // 2):
        factor = factor * base
    if n % 2:
        factor = factor * sqrt(base)
    return min(Fraction(1), (factor * exp(Interval.of(Fraction(n, 2)) - u)).hi)
