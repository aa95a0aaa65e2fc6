"""Moduli of continuity the kernel reads exactly: w(h) = max_i (A_i h + B_i sqrt(h)), A_i, B_i >= 0.

A Lipschitz bound L is ((L, 0),); `modulus:` texts built from numbers >= 0, h, sqrt(c*h), `*`,
`/` by numbers, `+` and max(...), and `combine: sum | max` of such sources (correction E3, E5),
all have this normal form: a sum distributes over a max (max(p, q) + r = max(p + r, q + r)).
Each term is non-decreasing, subadditive and 0 at 0, so w is a modulus (Def 3.1(4)); with
t = sqrt(s) every term is a quadratic in t, so sup{s : w(s) <= d} is min_i of the roots of
A_i t^2 + B_i t = d, an exact `Surd`. Anything else (a minus sign, orthogonal combination, a
product of two h terms) raises `Unsupported` and the kernel builds no statement from it.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import TypeVar

from .poly import Tokens, Unsupported, number
from .surd import Surd, compare

Form = tuple[tuple[Fraction, Fraction], ...]  # ((A_i, B_i), ...): max_i (A_i h + B_i sqrt(h))
Value = Fraction | Surd
Terms = tuple[tuple[Fraction, Value], ...]  # a Form as parsed, before `parse` refuses an irrational B_i
N = TypeVar("N", Fraction, Value)  # the kind of number `smallest` and `biggest` return: that of their list
T = TypeVar("T", Form, Terms)  # a sum of two Forms is a Form


def _sum(p: T, q: T) -> T:
    return tuple((a + c, b + d) for a, b in p for c, d in q)


class _Parser(Tokens):
    """mexpr := mterm ('+' mterm)*; mterm := factor (('*' | '/') factor)*;
    factor := number | VAR | 'sqrt' '(' mexpr ')' | 'max' '(' mexpr (',' mexpr)* ')' | '(' mexpr ')'.
    A value is a rational constant or a Form in VAR."""

    def __init__(self, text: str, var: str):
        super().__init__(text)
        self.var = var

    def expr(self) -> Fraction | Terms:
        out = self.term()
        while self.peek() == "+":
            self.take()
            right = self.term()
            if isinstance(out, Fraction) or isinstance(right, Fraction):
                raise Unsupported("a constant added to a modulus (w(0) would not be 0)")
            out = _sum(out, right)
        return out

    def term(self) -> Fraction | Terms:
        out = self.factor()
        while self.peek() in ("*", "/"):
            op, right = self.take(), self.factor()
            if op == "/":
                if not isinstance(right, Fraction) or right <= 0:
                    raise Unsupported("a modulus divided by something other than a positive number")
                right = 1 / right
            match out, right:
                case Fraction(), Fraction():
                    out = out * right
                case (Fraction() as k, tuple() as form) | (tuple() as form, Fraction() as k):
                    out = tuple((k * a, k * b) for a, b in form)
                case _:
                    raise Unsupported("a product of two terms in h")
        return out

    def factor(self) -> Fraction | Terms:
        token = self.take()
        if token == "(":
            out = self.expr()
            self.take(")")
            return out
        if token[0].isdigit() or token[0] == ".":
            return number(token)
        if token == self.var:
            return ((Fraction(1), Fraction(0)),)
        if token in ("sqrt", "max"):
            self.take("(")
            args = [self.expr()]
            while token == "max" and self.peek() == ",":
                self.take()
                args.append(self.expr())
            self.take(")")
            forms = [a for a in args if not isinstance(a, Fraction)]
            if len(forms) < len(args):
                raise Unsupported(f"{token} of a constant in a modulus")
            if token == "max":
                return tuple(pair for form in forms for pair in form)
            [(pairs)] = forms
            if len(pairs) != 1 or pairs[0][1] != 0:
                raise Unsupported("sqrt of anything but c*h in a modulus")
            return ((Fraction(0), Surd.sqrt(pairs[0][0]).exact()),)
        raise Unsupported(f"{token!r} in a modulus")


def parse(text: str, var: str = "h") -> Form:
    parser = _Parser(text, var)
    out = parser.expr()
    if parser.peek() is not None or isinstance(out, Fraction):
        raise Unsupported(f"the modulus {text!r} is not a function of {var} the kernel reads")
    form = tuple((a, b) for a, b in out if isinstance(b, Fraction))
    if len(form) < len(out):  # sqrt(c h) with c not a rational square
        raise Unsupported(f"an irrational coefficient in the modulus {text!r}")
    return form


def combine(kind: str, sources: list[Form]) -> Form:
    if kind == "max":
        return tuple(pair for form in sources for pair in form)
    if kind == "sum":
        out: Form = ((Fraction(0), Fraction(0)),)
        for form in sources:
            out = _sum(out, form)
        return out
    raise Unsupported(f"a {kind!r} combination of drifts")


def smallest(values: Sequence[N]) -> N:
    out = values[0]
    for v in values[1:]:
        out = v if compare(v, out) < 0 else out
    return out


def biggest(values: Sequence[N]) -> N:
    return -smallest([-v for v in values])


def value(form: Form, h: Fraction) -> Value:
    """w(h) exactly, in Q(sqrt(h))."""
    root = Surd.sqrt(h)
    return biggest([a * h + b * root for a, b in form])


def inverse(form: Form, d: Value) -> Value | None:
    """sup{s >= 0 : w(s) <= d} for d >= 0 (None: w is 0, the sup is infinite)."""
    roots: list[Value] = []
    for a, b in form:
        if a == 0 and b == 0:
            continue
        if a == 0:
            roots.append((d / b) ** 2)
        elif b == 0:
            roots.append(d / a)
        else:  # t = sqrt(s) solves a t^2 + b t = d
            discriminant = b * b + 4 * a * d
            if not isinstance(discriminant, Fraction):
                raise Unsupported(f"w^-1({d}) through a term in both h and sqrt(h): a nested radical")
            t = Surd(-b / (2 * a), 1 / (2 * a), discriminant)
            roots.append(t * t)
    return smallest(roots) if roots else None


def first_sample(form: Form, dt: Fraction, below: Value, bound: int | None = None) -> int:
    """The least k >= 1 with w(k dt) > below (w non-decreasing and not 0), given w(bound dt) >
    below; without a bound (w^-1(below) has two radicands, e.g. below = d - w(dt + L_reg) for a
    w with both terms) one is found by doubling k, each step compared exactly."""
    if compare(below, 0) < 0:
        return 0
    if bound is None:
        bound = 1
        while compare(value(form, bound * dt), below) <= 0:
            bound *= 2
    lo, hi = 0, bound  # w(lo dt) <= below < w(hi dt)
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if compare(value(form, mid * dt), below) > 0:
            hi = mid
        else:
            lo = mid
    return hi
