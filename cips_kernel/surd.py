"""Exact numbers a + b sqrt(m) (a, b, m rational), for radii, horizons and norms that are not rational.

A modulus max(L h, sigma sqrt(h)) at the rational h = dt + L_reg (correction E3), the euclidean dual
norm sqrt(a.a) of a halfspace's normal and the weighted one sqrt(n' W^-1 n) (Def 3.2) are such
numbers. Arithmetic stays inside one field Q(sqrt(m)) and refuses to mix two radicands whose
ratio is not a square (`Unsupported`); comparisons are exact for any two radicands by sign
checks of squares (`sign3`), so min, max and floor of these numbers need no float.
"""

from __future__ import annotations

import abc
import math
from fractions import Fraction

from .poly import Unsupported


def _square_root(q: Fraction) -> Fraction | None:
    n, d = math.isqrt(q.numerator), math.isqrt(q.denominator)
    return Fraction(n, d) if n * n == q.numerator and d * d == q.denominator else None


def _sign(q: Fraction) -> int:
    return (q > 0) - (q < 0)


def _two(a: Fraction, b: Fraction, m: Fraction) -> int:
    """sign(a + b sqrt(m)), m >= 0."""
    sa, sb = _sign(a), _sign(b)
    if sb == 0 or m == 0:
        return sa
    if sa in (0, sb):
        return sb
    bigger = a * a - b * b * m
    return sa if bigger > 0 else sb if bigger < 0 else 0


def sign3(a: Fraction, b: Fraction, m: Fraction, c: Fraction, n: Fraction) -> int:
    """sign(a + b sqrt(m) + c sqrt(n)) exactly: the two roots' sign, then a^2 against their square."""
    sb, sc = (_sign(b) if m else 0), (_sign(c) if n else 0)
    if sb == 0 or sc in (0, sb):
        s_root = sb or sc
    else:
        bigger = b * b * m - c * c * n
        s_root = sb if bigger > 0 else sc if bigger < 0 else 0
    sa = _sign(a)
    if s_root == 0 or sa in (0, s_root):
        return sa or s_root
    rest = _two(a * a - b * b * m - c * c * n, -2 * b * c, m * n)  # a^2 - (b sqrt m + c sqrt n)^2
    return sa if rest > 0 else s_root if rest < 0 else 0


class _Radical(abc.ABC):
    """a + b sqrt(r) ordered, tested and floored by `compare` (Surd: r = m; Nested: r = x)."""

    __slots__ = ()
    a: Fraction  # the slots of each subclass
    b: Fraction

    @abc.abstractmethod
    def _radicand(self) -> Fraction | Surd:
        """r: Surd and Nested each define it; _Radical itself cannot be built (an abstract base)."""

    def sign(self) -> int:
        return compare(self, 0)

    def __bool__(self) -> bool:
        return self.sign() != 0

    def __floor__(self) -> int:
        root = math.isqrt(math.floor(self.b * self.b * self._radicand()))  # within 1 of |b| sqrt(r)
        k = math.floor(self.a + (root if self.b >= 0 else -root))
        while compare(self, k) < 0:
            k -= 1
        while compare(self, k + 1) >= 0:
            k += 1
        return k

    def __eq__(self, other: object) -> bool:
        try:
            return isinstance(other, (int, Fraction, _Radical)) and compare(self, other) == 0
        except Unsupported:
            return False  # two different inner radicands: not shown equal

    def __lt__(self, other: object) -> bool:
        return compare(self, other) < 0

    def __le__(self, other: object) -> bool:
        return compare(self, other) <= 0

    def __gt__(self, other: object) -> bool:
        return compare(self, other) > 0

    def __ge__(self, other: object) -> bool:
        return compare(self, other) >= 0

    def __str__(self) -> str:
        r = self._radicand()
        return f"{self.a} + {self.b}*sqrt({r})" if self.a else f"{self.b}*sqrt({r})"

    __repr__ = __str__


class Surd(_Radical):
    """a + b sqrt(m); a number with b == 0 or a square m is its rational part (see `exact`)."""

    __slots__ = ("a", "b", "m")

    def __init__(self, a: Fraction, b: Fraction = Fraction(0), m: Fraction = Fraction(0)):
        if m < 0:
            raise Unsupported(f"sqrt({m}) of a negative number")
        root = _square_root(Fraction(m))
        if root is not None:
            a, b, m = Fraction(a) + Fraction(b) * root, Fraction(0), Fraction(0)
        elif b == 0:
            m = Fraction(0)
        self.a, self.b, self.m = Fraction(a), Fraction(b), Fraction(m)

    @staticmethod
    def sqrt(q: Fraction) -> Surd:
        return Surd(Fraction(0), Fraction(1), Fraction(q))

    @staticmethod
    def of(x: object) -> Surd:
        if isinstance(x, Surd):
            return x
        if isinstance(x, (int, Fraction)):
            return Surd(Fraction(x))
        raise TypeError(x)

    def exact(self) -> Fraction | Surd:
        return self.a if self.b == 0 else self

    def _common(self, other: Surd) -> tuple[Fraction, Fraction]:
        """(other's b over this radicand, the radicand); refuses two incompatible radicands."""
        if other.b == 0:
            return Fraction(0), self.m
        if self.b == 0:
            return other.b, other.m
        k = _square_root(other.m / self.m)
        if k is None:
            raise Unsupported(f"sqrt({self.m}) and sqrt({other.m}) in one exact number")
        return other.b * k, self.m

    def __add__(self, other: object) -> Fraction | Surd:
        try:
            o = Surd.of(other)
        except TypeError:
            return NotImplemented
        b, m = self._common(o)
        return Surd(self.a + o.a, self.b + b, m).exact()

    __radd__ = __add__

    def __neg__(self) -> Fraction | Surd:
        return Surd(-self.a, -self.b, self.m).exact()

    def __sub__(self, other: object) -> Fraction | Surd:
        return self + (-Surd.of(other))

    def __rsub__(self, other: object) -> Fraction | Surd:
        return Surd.of(other) + (-self)

    def __mul__(self, other: object) -> Fraction | Surd:
        try:
            o = Surd.of(other)
        except TypeError:
            return NotImplemented
        b, m = self._common(o)
        return Surd(self.a * o.a + self.b * b * m, self.a * b + self.b * o.a, m).exact()

    __rmul__ = __mul__

    def __truediv__(self, other: object) -> Fraction | Surd:
        o = Surd.of(other)
        norm = o.a * o.a - o.b * o.b * o.m  # (a + b sqrt m)(a - b sqrt m), non-zero unless o == 0
        if norm == 0:
            raise ZeroDivisionError("division by zero")
        return self * Surd(o.a / norm, -o.b / norm, o.m)

    def __rtruediv__(self, other: object) -> Fraction | Surd:
        return Surd.of(other) / self

    def __pow__(self, e: int) -> Fraction | Surd:
        out: Fraction | Surd = Fraction(1)
        for _ in range(e):
            out = out * self
        return out

    def __abs__(self) -> Fraction | Surd:
        return self if self.sign() >= 0 else -self

    def _radicand(self) -> Fraction:
        return self.m

    def sign(self) -> int:
        return _two(self.a, self.b, self.m)

    def __ceil__(self) -> int:
        k = math.floor(self)
        return k if compare(self, k) == 0 else k + 1

    def __hash__(self) -> int:
        """Equal numbers hash alike: a and b^2 m (with b's sign) do not depend on how m is written."""
        return hash(self.a) if self.b == 0 else hash((self.a, self.b * abs(self.b) * self.m))


class Nested(_Radical):
    """a + b sqrt(X), X a non-negative rational or `Surd`: a nested radical such as tau* =
    sqrt(-51 + 10 sqrt(102))/20, the distance to a quartic's boundary (cassini_two_lobes).

    Only what a horizon needs: adding and scaling by rationals, and exact comparison with
    rationals, surds and nested radicals of the same X (`compare`); anything else raises
    `Unsupported` (the statement is then not re-derived)."""

    __slots__ = ("a", "b", "x")

    def __init__(self, a: Fraction, b: Fraction, x: Fraction | Surd):
        if compare(x, 0) < 0:
            raise Unsupported(f"sqrt({x}) of a negative number")
        self.a, self.b, self.x = Fraction(a), Fraction(b), x

    @staticmethod
    def sqrt(x: Fraction | Surd) -> Fraction | Surd | Nested:
        return Surd.sqrt(x).exact() if isinstance(x, (int, Fraction)) else Nested(Fraction(0), Fraction(1), x).exact()

    def exact(self) -> Fraction | Surd | Nested:
        if self.b == 0:
            return self.a
        return self.a + self.b * Surd.sqrt(self.x).exact() if isinstance(self.x, Fraction) else self

    def _rational(self, other: object) -> Fraction:
        if not isinstance(other, (int, Fraction)):
            raise Unsupported(f"a nested radical and {other} in one exact number")
        return Fraction(other)

    def __add__(self, other: object) -> Nested:
        return Nested(self.a + self._rational(other), self.b, self.x)

    __radd__ = __add__

    def __neg__(self) -> Nested:
        return Nested(-self.a, -self.b, self.x)

    def __sub__(self, other: object) -> Nested:
        return self + (-self._rational(other))

    def __rsub__(self, other: object) -> Nested:
        return -self + other

    def __mul__(self, other: object) -> Fraction | Surd | Nested:
        k = self._rational(other)
        return Nested(self.a * k, self.b * k, self.x).exact()

    __rmul__ = __mul__

    def __truediv__(self, other: object) -> Fraction | Surd | Nested:
        return self * (1 / self._rational(other))

    def _radicand(self) -> Fraction | Surd:
        return self.x

    def __hash__(self) -> int:
        return hash((self.a, self.b * abs(self.b), hash(self.x)))


Exact = Fraction | Surd | Nested  # a number the kernel derives: rational, a surd, or a nested radical


def _nested_sign(n: Nested, y: Fraction | Surd) -> int:
    """sign(a + b sqrt(X) - y): with z = y - a, sign(b sqrt X - z) from the sign of b^2 X - z^2
    (both sides of sqrt(b^2 X) vs |z| are non-negative), exact by `sign3`."""
    z = Surd.of(y - n.a)
    if n.b == 0:
        return -z.sign()
    x = Surd.of(n.x)
    # b^2 X - z^2 = (b^2 x.a - z.a^2 - z.b^2 z.m) + b^2 x.b sqrt(x.m) - 2 z.a z.b sqrt(z.m)
    squares = sign3(n.b * n.b * x.a - z.a * z.a - z.b * z.b * z.m, n.b * n.b * x.b, x.m, -2 * z.a * z.b, z.m)
    if n.b > 0:  # sign(|b| sqrt X - z)
        return 1 if z.sign() < 0 else squares
    return -1 if z.sign() > 0 else -squares  # -sign(|b| sqrt X - (-z))


def compare(x: object, y: object) -> int:
    """sign(x - y) for rationals, surds of any two radicands, and nested radicals (against those,
    or against one of the same inner radicand)."""
    if isinstance(x, Nested) and isinstance(y, Nested):
        if compare(x.x, y.x) != 0:
            raise Unsupported(f"sqrt({x.x}) and sqrt({y.x}) compared")
        return _nested_sign(Nested(x.a - y.a, x.b - y.b, x.x), Fraction(0))
    if isinstance(x, Nested):
        return _nested_sign(x, Surd.of(y))
    if isinstance(y, Nested):
        return -_nested_sign(y, Surd.of(x))
    p, q = Surd.of(x), Surd.of(y)
    return sign3(p.a - q.a, p.b, p.m, -q.b, q.m)
