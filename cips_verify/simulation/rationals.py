"""Exact rationals in bulk: integer numerators over one shared positive denominator.

An array of `Fraction`s normalises every element with a gcd after every operation (about 1-2 µs
each). Here an array is Python-int numerators (a numpy object array) over one denominator,
so + - * are a few integer operations per element and one integer product for the whole
array; comparisons are signs of numerators. Values stay exact; only their representation is
not reduced. The simulation's exact kind uses this for everything rational and falls back to
arrays of sympy numbers only where a square root is irrational (arith.py).
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

import numpy as np


def _ints(values: Any) -> np.ndarray:
    """Python-int numerators (int64 would overflow in products)."""
    array = np.asarray(values)
    return array if array.dtype == object else array.astype(object)


class Rationals:
    __slots__ = ("num", "den")
    __array_ufunc__ = None  # numpy defers mixed operations to these methods

    def __init__(self, num: Any, den: int = 1) -> None:
        self.num = num if isinstance(num, np.ndarray) and num.dtype == object else _ints(num)
        self.den = int(den)

    @staticmethod
    def of(values: Any) -> "Rationals":
        """From ints, Fractions or arrays of them (a common denominator is found once)."""
        flat = np.asarray(values, dtype=object)
        fractions = np.frompyfunc(Fraction, 1, 1)(flat) if flat.size else flat
        den = math.lcm(1, *{f.denominator for f in np.ravel(fractions)})
        num = np.frompyfunc(lambda f: f.numerator * (den // f.denominator), 1, 1)(fractions) if flat.size else flat
        return Rationals(np.asarray(num, dtype=object).reshape(flat.shape), den)

    # -- shape ------------------------------------------------------------------------------
    @property
    def shape(self) -> tuple[int, ...]:
        return self.num.shape

    @property
    def ndim(self) -> int:
        return self.num.ndim

    def __getitem__(self, index: Any) -> "Rationals | Fraction":
        part = self.num[index]
        if isinstance(part, np.ndarray):
            return Rationals(part, self.den)
        return Fraction(int(part), self.den)

    def broadcast(self, shape: tuple[int, ...]) -> "Rationals":
        return Rationals(np.broadcast_to(self.num, shape), self.den)

    # -- arithmetic ---------------------------------------------------------------------------
    @staticmethod
    def _pair(other: Any) -> tuple[Any, int] | None:
        if isinstance(other, Rationals):
            return other.num, other.den
        if isinstance(other, (int, np.integer)):
            return int(other), 1
        if isinstance(other, Fraction):
            return other.numerator, other.denominator
        return None

    def _align(self, other: Any) -> tuple[Any, Any, int] | None:
        pair = self._pair(other)
        if pair is None:
            return None
        num, den = pair
        common = self.den * den // math.gcd(self.den, den)
        return self.num * (common // self.den), num * (common // den), common

    def __add__(self, other: Any) -> Any:
        aligned = self._align(other)
        if aligned is None:
            return self.objects() + other
        a, b, den = aligned
        return Rationals(a + b, den)

    __radd__ = __add__

    def __sub__(self, other: Any) -> Any:
        aligned = self._align(other)
        if aligned is None:
            return self.objects() - other
        a, b, den = aligned
        return Rationals(a - b, den)

    def __rsub__(self, other: Any) -> Any:
        return (-self) + other

    def __neg__(self) -> "Rationals":
        return Rationals(-self.num, self.den)

    def __mul__(self, other: Any) -> Any:
        pair = self._pair(other)
        if pair is None:
            return self.objects() * other
        num, den = pair
        return Rationals(self.num * num, self.den * den)

    __rmul__ = __mul__

    def __truediv__(self, other: Any) -> Any:
        if isinstance(other, (int, np.integer, Fraction)):
            other = other if isinstance(other, Fraction) else Fraction(int(other))  # as `_pair`: a Python int
            sign = -1 if other < 0 else 1
            return Rationals(self.num * (sign * other.denominator), self.den * abs(other.numerator))
        return self.objects() / other

    def __pow__(self, exponent: int) -> "Rationals":
        if exponent < 0:
            raise ValueError("negative powers of arrays are not needed by any scenario")
        return Rationals(self.num**exponent, self.den**exponent)

    # -- exact decisions ------------------------------------------------------------------------
    def sign(self) -> np.ndarray:
        return (self.num > 0).astype(np.int8) - (self.num < 0).astype(np.int8)

    def objects(self) -> np.ndarray:
        """An object array of Fractions (for mixing with irrational sympy numbers)."""
        return np.frompyfunc(lambda n: Fraction(n, self.den), 1, 1)(self.num)

    def floats(self) -> np.ndarray:
        return np.asarray(np.frompyfunc(lambda n: n / self.den, 1, 1)(self.num), dtype=float)

    def sqrt(self) -> "Rationals | None":
        """The exact square root when every element is the square of a rational, else None."""
        num = self.num * self.den  # sqrt(n/d) = sqrt(n d) / d
        roots = np.frompyfunc(lambda v: math.isqrt(v) if v >= 0 else -1, 1, 1)(num)
        if np.all(roots * roots == num):
            return Rationals(roots, self.den)
        return None

    def minimum(self, other: Any) -> Any:
        aligned = self._align(other)
        if aligned is None:
            return None
        a, b, den = aligned
        return Rationals(np.minimum(a, b), den)

    def maximum(self, other: Any) -> Any:
        aligned = self._align(other)
        if aligned is None:
            return None
        a, b, den = aligned
        return Rationals(np.maximum(a, b), den)

    def where(self, condition: np.ndarray, other: Any) -> Any:
        """condition ? self : other."""
        aligned = self._align(other)
        if aligned is None:
            return None
        a, b, den = aligned
        return Rationals(np.where(condition, a, b), den)

    def argmin(self) -> int:
        return int(np.argmin(self.num.ravel()))
