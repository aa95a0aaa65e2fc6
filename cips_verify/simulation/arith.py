"""The two number kinds the simulation runs in: exact (the default) and float.

Every scenario and region is written once, as numpy code, and runs in either kind:

- `EXACT` holds values as `Rationals` (integer numerators over one denominator), or as numpy
  object arrays of sympy algebraic numbers where a square root makes a value irrational (the UAV's sqrt modulus, correction E3).
  Signs are decided exactly (`exact_sign`), so a certificate that lands exactly on a boundary
  is on it, not 1e-16 to either side.
- `FLOAT` holds float64 arrays: fast, vectorised, and wrong exactly at ties. The engine re-decides
  every float decision that falls within `Arith.tie_band` of zero in `EXACT` and reports where
  doubles would have decided differently (correction E2: "compare times exactly").

`evaluate` interprets a sympy expression from the spec (its constraints, moduli, trajectories)
over such arrays by walking the expression tree: nothing is printed to code and executed.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from fractions import Fraction
from functools import reduce
from typing import Any

import numpy as np
import sympy

from .rationals import Rationals

_X = sympy.Symbol("x_sign")
_TRUSTED_DIGITS = 30  # sympy's evalf returns this many correct significant digits


def rational(value: Any) -> Fraction:
    """A Fraction from an int, Fraction or sympy Rational."""
    if isinstance(value, Fraction):
        return value
    if isinstance(value, int):
        return Fraction(value)
    if isinstance(value, sympy.Rational):
        return Fraction(int(value.p), int(value.q))
    raise TypeError(f"{value!r} is not rational")


def number(value: Any) -> sympy.Expr:
    """An internal number (int, Fraction, numpy integer, sympy value) as sympy.

    `strict=True`: sympy refuses strings here, so no text can ever be parsed on this path.
    """
    return sympy.sympify(value, strict=True)  # strict: never parses a string (see docstring)


def exact_sign(value: Any) -> int:
    """The sign of a real algebraic number, exactly.

    Rationals compare directly. An irrational is never zero, so its sign is that of an
    approximation accurate to `_TRUSTED_DIGITS` significant digits; a value that looks like zero
    is decided by its minimal polynomial (x: it is zero; degree > 1: it is not, and more digits
    separate it from zero).
    """
    if isinstance(value, (int, np.integer, Fraction)):
        return int(value > 0) - int(value < 0)
    v = number(value)
    if v.is_Rational:
        return (v.p > 0) - (v.p < 0)
    approx, scale = _estimate(v)
    if abs(approx) > _CLEAR * (1 + scale):
        return 1 if approx > 0 else -1
    for digits in (_TRUSTED_DIGITS, 4 * _TRUSTED_DIGITS, 16 * _TRUSTED_DIGITS):
        approx = sympy.re(v.evalf(digits))
        if approx != 0 and abs(approx) > sympy.Float(10) ** (-(digits // 2)):
            return 1 if approx > 0 else -1
        if digits == _TRUSTED_DIGITS:
            poly = sympy.minimal_polynomial(v, _X, polys=True)
            if poly.degree() == 1:
                return exact_sign(sympy.Rational(-poly.nth(0), poly.nth(1)))
    raise ArithmeticError(f"cannot separate {value} from zero")


_CLEAR = 1e-9  # a double this far from zero, relative to the terms summed, has the right sign


def _estimate(v: sympy.Expr) -> tuple[float, float]:
    """A double approximation of a sum of products of rationals and square roots, and the
    magnitude of what was summed: its rounding error is below 1e-14 of that magnitude, so a
    value clear of zero by `_CLEAR` of it has its sign (a fast path for `exact_sign`)."""
    if v.is_Rational:
        return float(v), abs(float(v))
    if isinstance(v, sympy.Add):
        parts = [_estimate(a) for a in v.args]
        return sum(p[0] for p in parts), sum(p[1] for p in parts)
    if isinstance(v, sympy.Mul):
        value, scale = 1.0, 1.0
        for a in v.args:
            x, m = _estimate(a)
            value, scale = value * x, scale * m
        return value, scale
    if isinstance(v, sympy.Pow) and v.exp == sympy.Rational(1, 2):
        x, m = _estimate(v.base)
        return math.sqrt(max(x, 0.0)), math.sqrt(m)
    return 0.0, math.inf  # anything else: no fast answer


def _exact(value: Any) -> Any:
    """A number in the exact kind: Fraction when rational, else a sympy number."""
    if isinstance(value, Fraction):
        return value
    if isinstance(value, numbers.Integral):
        return Fraction(int(value))
    v = number(value)
    return rational(v) if v.is_Rational else v


def _exact_sqrt(value: Any) -> Any:
    if isinstance(value, Fraction) and value >= 0:
        n, d = math.isqrt(value.numerator), math.isqrt(value.denominator)
        if n * n == value.numerator and d * d == value.denominator:
            return Fraction(n, d)
    return _exact(sympy.sqrt(number(value)))


def _exact_min(a: Any, b: Any) -> Any:
    return a if exact_sign(_exact(b) - _exact(a)) >= 0 else b


def _exact_max(a: Any, b: Any) -> Any:
    return a if exact_sign(_exact(a) - _exact(b)) >= 0 else b


_sign_each = np.frompyfunc(exact_sign, 1, 1)
_sqrt_each = np.frompyfunc(_exact_sqrt, 1, 1)
_min_each = np.frompyfunc(_exact_min, 2, 1)
_max_each = np.frompyfunc(_exact_max, 2, 1)


def _objects(x: Any) -> Any:
    return x.objects() if isinstance(x, Rationals) else x


def _rationals(x: Any) -> Rationals | None:
    if isinstance(x, Rationals):
        return x
    if isinstance(x, Fraction):
        return Rationals.of(x)
    if isinstance(x, (int, np.integer)):
        return Rationals.of(Fraction(int(x)))  # int(): a numpy integer's numerator would stay fixed-width
    return None


@dataclass(frozen=True, slots=True)
class Arith:
    """One number kind: constants, the few operations scenarios need, and exact-or-float signs."""

    exact: bool
    tie_band: float = 1e-9  # FLOAT: |value| <= tie_band * (1 + scale) is re-decided exactly

    @property
    def name(self) -> str:
        return "exact" if self.exact else "float"

    def const(self, value: Any) -> Any:
        if self.exact:
            return _exact(value)
        return float(value) if isinstance(value, (int, Fraction)) else float(sympy.N(value, 20))

    def seconds(self, ticks: Any, quantum: Fraction) -> Any:
        """Tick counts as seconds."""
        if self.exact:
            return Rationals(ticks) * quantum
        return np.asarray(ticks, dtype=float) * float(quantum)

    def sqrt(self, x: Any) -> Any:
        if not self.exact:
            return np.sqrt(x)
        if isinstance(x, Rationals):
            root = x.sqrt()
            return root if root is not None else _sqrt_each(x.objects())
        return _sqrt_each(x) if isinstance(x, np.ndarray) else _exact_sqrt(_exact(x))

    def _pairwise(self, a: Any, b: Any, name: str, each: Any, floats: Any) -> Any:
        if not self.exact:
            return floats(a, b)
        ra, rb = _rationals(a), _rationals(b)
        if ra is not None and rb is not None and (isinstance(a, Rationals) or isinstance(b, Rationals)):
            return getattr(ra, name)(rb)  # an array of rationals; two scalars stay a scalar
        return each(_objects(a), _objects(b))

    def minimum(self, a: Any, b: Any) -> Any:
        return self._pairwise(a, b, "minimum", _min_each, np.minimum)

    def maximum(self, a: Any, b: Any) -> Any:
        return self._pairwise(a, b, "maximum", _max_each, np.maximum)

    def absolute(self, x: Any) -> Any:
        return self.maximum(x, -x) if self.exact else np.abs(x)

    def where(self, condition: np.ndarray, a: Any, b: Any) -> Any:
        if not self.exact:
            return np.where(condition, a, b)
        ra, rb = _rationals(a), _rationals(b)
        if ra is not None and rb is not None:
            return ra.where(condition, rb)
        return np.where(condition, _objects(a), _objects(b))

    def broadcast(self, x: Any, shape: tuple[int, ...]) -> Any:
        if isinstance(x, Rationals):
            return x.broadcast(shape)
        if isinstance(x, np.ndarray):
            return np.broadcast_to(x, shape)
        return np.full(shape, x, dtype=object if self.exact else float)

    def sign(self, x: Any) -> Any:
        """Exact signs in EXACT; float signs (ties undecided) in FLOAT."""
        if not self.exact:
            return np.sign(x).astype(np.int8)
        if isinstance(x, Rationals):
            return x.sign()
        if isinstance(x, np.ndarray):
            return np.asarray(_sign_each(x), dtype=np.int8)
        return np.int8(exact_sign(x))

    def to_float(self, x: Any) -> np.ndarray:
        if isinstance(x, Rationals):
            return x.floats()
        if isinstance(x, np.ndarray) and x.dtype == object:
            return np.asarray(np.frompyfunc(lambda v: float(sympy.N(v, 20)), 1, 1)(x), dtype=float)
        return np.asarray(x, dtype=float)


EXACT = Arith(exact=True)
FLOAT = Arith(exact=False)


def evaluate(expr: sympy.Expr, env: dict[sympy.Symbol, Any], arith: Arith) -> Any:
    """The value of a spec expression (polynomials, sqrt, abs, min, max) over arrays in `env`."""
    if not expr.free_symbols:
        return arith.const(expr)
    if isinstance(expr, sympy.Symbol):
        return env[expr]
    args = [evaluate(a, env, arith) for a in expr.args]
    if isinstance(expr, sympy.Add):
        return reduce(lambda a, b: a + b, args)
    if isinstance(expr, sympy.Mul):
        return reduce(lambda a, b: a * b, args)
    if isinstance(expr, sympy.Pow):
        exponent = expr.exp
        if exponent.is_Integer:
            return args[0] ** int(exponent)
        if exponent == sympy.Rational(1, 2):
            return arith.sqrt(args[0])
    if isinstance(expr, sympy.Max):
        return reduce(arith.maximum, args)
    if isinstance(expr, sympy.Min):
        return reduce(arith.minimum, args)
    if isinstance(expr, sympy.Abs):
        return arith.absolute(args[0])
    raise ValueError(f"cannot evaluate {expr} in a simulation")
