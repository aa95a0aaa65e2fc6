"""Exact real algebraic arithmetic for the oracle: signs, comparisons, rational brackets.

Every verdict the oracle gives rests on `sign`, which decides the sign of a real algebraic
number (rationals, square roots, sympy root objects) exactly: a 120-digit approximation
decides it unless the number is within 1e-100 of zero, and then the minimal polynomial says
whether it *is* zero. Floats are used only to pick test points, never to decide.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction

import sympy

Number = Fraction | int | sympy.Expr
_X = sympy.Symbol("x_oracle_sign")
# what the checker's exact strings may contain: numbers, arithmetic, sqrt, root objects, and Max/Min
# (a halfspace eroded relative to a domain is one Max/Min constraint)
_EXACT_TEXT = re.compile(r"[0-9+\-*/(). ,a-zA-Z_]*")
_EXACT_NAMES = {
    "sqrt": sympy.sqrt,
    "Max": sympy.Max,
    "Min": sympy.Min,
    "CRootOf": sympy.CRootOf,
    "Rational": sympy.Rational,
    "oo": sympy.oo,
}


def Q(value: Number) -> sympy.Expr:
    """A Fraction, int or sympy number as a sympy number."""
    if isinstance(value, Fraction):
        return sympy.Rational(value.numerator, value.denominator)
    if isinstance(value, int):
        return sympy.Integer(value)
    return value


def sign(value: Number) -> int:
    if isinstance(value, (float, sympy.Float)):
        raise TypeError(f"{value!r} is a float: the oracle decides signs of exact numbers only")
    v = Q(value)
    if v.is_Rational:
        return int(bool(v > 0)) - int(bool(v < 0))
    approx = sympy.N(v, 120)
    if abs(sympy.im(approx)) > sympy.Rational(1, 10**90):
        raise ArithmeticError(f"{value} is not real")
    approx = sympy.re(approx)
    if abs(approx) > sympy.Rational(1, 10**100):
        return 1 if approx > 0 else -1
    poly = sympy.minimal_polynomial(v, _X)
    if sympy.Poly(poly, _X).degree() == 1 and poly.subs(_X, 0) == 0:
        return 0
    raise ArithmeticError(f"{value} is within 1e-100 of 0 but not 0: refine the oracle")


def eq(a: Number, b: Number) -> bool:
    return sign(Q(a) - Q(b)) == 0


def le(a: Number, b: Number) -> bool:
    return sign(Q(b) - Q(a)) >= 0


def lt(a: Number, b: Number) -> bool:
    return sign(Q(b) - Q(a)) > 0


def floor(value: Number) -> int:
    """floor of a real algebraic number, exactly."""
    v = Q(value)
    k = math.floor(sympy.N(v, 60))
    while not le(k, v):
        k -= 1
    while le(k + 1, v):
        k += 1
    return k


def ceil(value: Number) -> int:
    return -floor(-Q(value))


def rational_below(value: Number, digits: int = 12) -> Fraction:
    """The largest multiple of 10^-digits not above value."""
    return Fraction(floor(Q(value) * 10**digits), 10**digits)


def rational_above(value: Number, digits: int = 12) -> Fraction:
    return Fraction(ceil(Q(value) * 10**digits), 10**digits)


def parse(text: str, names: dict[str, sympy.Symbol] | None = None) -> sympy.Expr:
    """An exact value or expression as the checker's JSON prints it (README: "`exact` is
    parsable by sympy"). The text is the checker's output, not a user's: it is still fenced to
    arithmetic, sqrt, root objects and the given symbol names before sympy reads it."""
    if not _EXACT_TEXT.fullmatch(text):
        raise ValueError(f"unexpected characters in exact value {text!r}")
    allowed = {**_EXACT_NAMES, **(names or {})}
    for word in re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text):
        if word not in allowed:
            raise ValueError(f"unexpected name {word!r} in exact value {text!r}")
    return sympy.parse_expr(
        text,
        local_dict=dict(allowed),
        global_dict={"Integer": sympy.Integer, "Float": sympy.Float, "Symbol": sympy.Symbol, **_EXACT_NAMES},
    )
