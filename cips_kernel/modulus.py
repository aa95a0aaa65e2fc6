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

from fractions import Fraction

from .poly import Tokens, Unsupported, number
from .surd import Surd, compare

Form = tuple[tuple[Fraction, Fraction], ...]  # ((A_i, B_i), ...): max_i (A_i h + B_i sqrt(h))
Value = Fraction | Surd


def _sum(p: Form, q: Form) -> Form:
    return tuple((a + c, b + d) for a, b in p for c, d in q)


class _Parser(Tokens):
    """mexpr := mterm ('+' mterm)*; mterm := factor (('*' | '/') factor)*;
    factor := number | VAR | 'sqrt' '(' mexpr ')' | 'max' '(' mexpr (',' mexpr)* ')' | '(' mexpr ')'.
    A value is a rational constant or a Form in VAR."""

    def __init__(self, text: str, var: str):
        super().__init__(text)
        self.var = var

    def expr(self) -> Fraction | Form:
        out = self.term()
        while self.peek() == "+":
            self.take()
            right = self.term()
            if isinstance(out, Fraction) or isinstance(right, Fraction):
                raise Unsupported("a constant added to a modulus (w(0) would not be 0)")
            out = _sum(out, right)
        return out

    def term(self) -> Fraction | Form:
        out = self.factor()
        while self.peek() in ("*", "/"):
            op, right = self.take(), self.factor()
            if op == "/":
                if not isinstance(right, Fraction) or right <= 0:
                    raise Unsupported("a modulus divided by something other than a positive number")
                right = 1 / right
            if isinstance(out, Fraction) and isinstance(right, Fraction):
                out = out * right
            elif isinstance(out, Fraction) or isinstance(right, Fraction):
                k, form = (out, right) if isinstance(out, Fraction) else (right, out)
                out = tuple((k * a, k * b) for a, b in form)
            else:
                raise Unsupported("a product of two terms in h")
        return out

    def factor(self) -> Fraction | Form:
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
            if any(isinstance(a, Fraction) for a in args):
                raise Unsupported(f"{token} of a constant in a modulus")
            if token == "max":
                return tuple(pair for form in args for pair in form)
            [(pairs)] = args
            if len(pairs) != 1 or pairs[0][1] != 0:
                raise Unsupported("sqrt of anything but c*h in a modulus")
            return ((Fraction(0), Surd.sqrt(pairs[0][0]).exact()),)
        raise Unsupported(f"{token!r} in a modulus")


def parse(text: str, var: str = "h") -> Form:
    parser = _Parser(text, var)
    out = parser.expr()
    if parser.peek() is not None or isinstance(out, Fraction):
        raise Unsupported(f"the modulus {text!r} is not a function of {var} the kernel reads")
    if any(isinstance(b, Surd) for _, b in out):  # sqrt(c h) with c not a rational square
        raise Unsupported(f"an irrational coefficient in the modulus {text!r}")
    return out


def combine(kind: str, sources: list[Form]) -> Form:
    if kind == "max":
        return tuple(pair for form in sources for pair in form)
    if kind == "sum":
        out: Form = ((Fraction(0), Fraction(0)),)
        for form in sources:
            out = _sum(out, form)
        return out
    raise Unsupported(f"a {kind!r} combination of drifts")


def smallest(values: list[Value]) -> Value:
    out = values[0]
    for v in values[1:]:
        out = v if compare(v, out) < 0 else out
    return out


def biggest(values: list[Value]) -> Value:
    return -smallest([-v for v in values])


def value(form: Form, h: Fraction) -> Value:
    """w(h) exactly, in Q(sqrt(h))."""
    root = Surd.sqrt(h)
    return biggest([a * h + b * root for a, b in form])


def inverse(form: Form, d: Fraction) -> Value | None:
    """sup{s >= 0 : w(s) <= d} for d >= 0 (None: w is 0, the sup is infinite)."""
    roots = []
    for a, b in form:
        if a == 0 and b == 0:
            continue
        if a == 0:
            roots.append((d / b) ** 2)
        elif b == 0:
            roots.append(d / a)
        else:  # t = sqrt(s) solves a t^2 + b t = d
            t = Surd(-b / (2 * a), 1 / (2 * a), b * b + 4 * a * d)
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
