"""Exact decisions about the constants a model produces: rationals and radicals.

Robust-region thresholds such as 1.5 - 57*sqrt(5)/200 (UAV) are irrational. To round one to a
float toward the safe side, or to compare it with a float, we enclose it in a rational
interval (exact arithmetic; square roots bounded outward by integer isqrt) and tighten the
enclosure until the decision is forced. Rationals are decided directly. sympy's own
comparisons evaluate numerically and are not used for anything a proof rests on.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from typing import TypeVar

import sympy

from ..foundation.errors import ExportError
from .floats import Direction, FloatFormat, round_to
from .intervals import Interval, sqrt_down, sqrt_up

START_BITS = 128
T = TypeVar("T")  # what a refinement decides: a rounded float, a sign
MAX_BITS = 1 << 14  # a constant this close to a float (or to zero) is almost surely rational in disguise


def as_fraction(value: sympy.Expr) -> Fraction | None:
    """The exact rational, or None when the value is irrational (after expansion)."""
    value = sympy.expand(value)
    if isinstance(value, sympy.Rational):
        return Fraction(int(value.p), int(value.q))
    return None


def enclose(value: sympy.Expr, bits: int) -> Interval:
    """A rational interval containing `value`, sqrt endpoints within 2^-bits."""
    if isinstance(value, sympy.Rational):
        return Interval.point(Fraction(int(value.p), int(value.q)))
    if isinstance(value, sympy.Add):
        total = Interval.point(Fraction(0))
        for arg in value.args:
            total = total + enclose(arg, bits)
        return total
    if isinstance(value, sympy.Mul):
        product = Interval.point(Fraction(1))
        for arg in value.args:
            product = product * enclose(arg, bits)
        return product
    if isinstance(value, sympy.Pow) and value.exp == sympy.Rational(1, 2):
        lo, hi = enclose(value.base, bits).ends()
        if lo < 0:
            raise ExportError(f"cannot enclose {value}: the square root of a possibly negative number")
        return Interval(sqrt_down(lo, bits), sqrt_up(hi, bits))
    if isinstance(value, sympy.Pow) and isinstance(value.exp, sympy.Integer) and value.exp > 0:
        base = enclose(value.base, bits)
        result = Interval.point(Fraction(1))
        for _ in range(int(value.exp)):
            result = result * base
        return result.intersect(base.square()) if int(value.exp) == 2 else result
    if isinstance(value, (sympy.Max, sympy.Min)):
        parts = [enclose(arg, bits).ends() for arg in value.args]
        pick = max if isinstance(value, sympy.Max) else min
        return Interval(pick(lo for lo, _ in parts), pick(hi for _, hi in parts))
    raise ExportError(f"cannot export the constant {value}: only rationals and square roots of them are supported")


def _refine(value: sympy.Expr, decide: Callable[[Interval], T | None]) -> T:
    """Tighten the enclosure until `decide(interval)` returns something other than None."""
    bits = START_BITS
    while bits <= MAX_BITS:
        answer = decide(enclose(value, bits))
        if answer is not None:
            return answer
        bits *= 2
    raise ExportError(f"could not separate {value} from a float at {MAX_BITS} bits: is it rational in disguise?")


def round_exact(value: sympy.Expr, fmt: FloatFormat, direction: Direction) -> Fraction:
    """The float nearest `value` in `direction`, decided by exact comparison."""
    value = sympy.expand(value)
    exact = as_fraction(value)
    if exact is not None:
        return round_to(exact, fmt, direction)

    def decide(box: Interval) -> Fraction | None:
        # an irrational is never a float, so both ends round to the same float once tight enough
        lo, hi = box.ends()
        low, high = round_to(lo, fmt, direction), round_to(hi, fmt, direction)
        return low if low == high else None

    return _refine(value, decide)


def compare(value: sympy.Expr, q: Fraction) -> int:
    """The sign of value - q, exactly: -1, 0 or 1."""
    value = sympy.expand(value)
    exact = as_fraction(value)
    if exact is not None:
        return (exact > q) - (exact < q)

    def decide(box: Interval) -> int | None:
        lo, hi = box.ends()
        if lo > q:
            return 1
        if hi < q:
            return -1
        return None

    return _refine(value, decide)
