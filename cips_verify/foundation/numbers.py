"""Exact numbers, shown so a person can check them by hand.

A terminating rational prints as a decimal (111/20 -> 5.55); any other exact value prints in
exact form with its approximation (900/361 ~ 2.4931). Floats never enter a proof: they only
appear here, for reading, and as the "value" field beside an exact one in JSON.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from fractions import Fraction

import sympy
from sympy.printing.str import StrPrinter


def is_terminating(q: sympy.Rational) -> bool:
    d = int(q.q)
    for p in (2, 5):
        while d % p == 0:
            d //= p
    return d == 1


def decimal(q: sympy.Rational) -> str:
    """The exact decimal expansion of a terminating rational."""
    sign = "-" if q < 0 else ""
    q = abs(q)
    whole, rest = divmod(int(q.p), int(q.q))
    if rest == 0:
        return f"{sign}{whole}"
    digits = []
    while rest:
        rest *= 10
        digit, rest = divmod(rest, int(q.q))
        digits.append(str(digit))
    return f"{sign}{whole}.{''.join(digits)}"


class _Printer(StrPrinter):
    """sympy's printer with terminating rationals as decimals ('gap - 6.4', not 'gap - 32/5')
    and the spec language's own lower-case max and min."""

    def _print_Pow(self, expr: sympy.Pow, rational: bool = False) -> str:
        exp = expr.exp
        if isinstance(exp, sympy.Rational) and not isinstance(exp, sympy.Integer) and exp != sympy.Rational(1, 2):
            # an exponent reads as a fraction, never as a decimal that looks like a float
            base = self.parenthesize(expr.base, sympy.printing.precedence.PRECEDENCE["Pow"])
            return f"{base}**({exp.p}/{exp.q})"
        return super()._print_Pow(expr, rational)

    def _print_Max(self, expr: sympy.Max) -> str:
        return "max(" + ", ".join(self._print(a) for a in sorted(expr.args, key=sympy.default_sort_key)) + ")"

    def _print_Min(self, expr: sympy.Min) -> str:
        return "min(" + ", ".join(self._print(a) for a in sorted(expr.args, key=sympy.default_sort_key)) + ")"

    def _print_Rational(self, expr: sympy.Rational) -> str:
        if is_terminating(expr) and len(str(expr.q)) <= 16:
            return decimal(expr)
        return super()._print_Rational(expr)


def expr_text(expr: sympy.Basic) -> str:
    return _Printer().doprint(expr)


LONG = 80  # characters of an exact value beyond which `show` gives it rounded


def show(value: sympy.Expr, digits: int = 6) -> str:
    """'5.55', '900/361 (~2.49307)', '21249/7220 - 18*sqrt(5)/19 (~0.824695)'."""
    if value is None:
        return "inf"
    if isinstance(value, Fraction):
        value = sympy.Rational(value.numerator, value.denominator)
    if isinstance(value, sympy.Rational):
        if is_terminating(value) and len(str(value.q)) <= 16:
            return decimal(value)
        text = str(value)
    else:
        text = expr_text(value)
    if len(text) > LONG:  # a person reads the rounded value; the exact one stays in JSON and certificates
        return f"~{approx(value, 17)} (exact: {len(text)} characters)"
    return f"{text} (~{approx(value, digits)})"


def approx(value: sympy.Expr, digits: int = 6) -> str:
    return f"{float(sympy.N(value, 30)):.{digits}g}"


def nearest_double(value: sympy.Expr | None) -> float | None:
    """The double nearest the exact value, for the `value` field of JSON quantities."""
    if value is None:
        return None
    return float(sympy.N(value, 40))


def from_model(text: str) -> sympy.Expr:
    """A model value from the backend: 'p/q' exactly, '~decimal' as the rational it spells."""
    if text.startswith("~"):
        return sympy.Rational(text[1:])
    num, _, den = text.partition("/")
    return sympy.Rational(int(num), int(den or 1))


# entries each cache of per-constraint work keeps (a constraint's text, shape, exact rule, its
# polynomial at a point): more than a 1 MB spec has constraints times the points asked about,
# since an evicted entry is built again on every later ask (from 4096 facets, the horizons'
# three passes over the pieces missed every time and grew quadratically)
CACHED = 1 << 17


@functools.lru_cache(maxsize=CACHED)
def constraint_text(expr: sympy.Expr, relation: str = ">=") -> str:
    """'gap >= 6.4' from the normalised form gap - 6.4 >= 0: constants to the right; once per
    constraint, however many summaries and rows show it."""
    constant = expr.as_independent(*expr.free_symbols, as_Add=True)[0] if expr.free_symbols else expr
    lhs = expr - constant
    if lhs.could_extract_minus_sign():
        flipped = {">=": "<=", "==": "=="}[relation]
        return f"{expr_text(-lhs)} {flipped} {expr_text(constant)}"
    return f"{expr_text(lhs)} {relation} {expr_text(-constant)}"


# how many constraints a one-line summary lists before it says how many more there are
LISTED = 8


def listing(exprs: Sequence[sympy.Expr], separator: str = ", ") -> str:
    """The constraints `exprs` as one readable line: all of them up to LISTED, else the first
    LISTED and a count of the rest. A 1024-facet region on one console line helps nobody, and
    printing it was a tenth of that spec's `check` (for speed); the JSON report lists every one."""
    shown = separator.join(constraint_text(e) for e in exprs[:LISTED])
    if len(exprs) <= LISTED:
        return shown
    return f"{shown}{separator}... ({len(exprs)} constraints in all; the JSON report lists each)"
