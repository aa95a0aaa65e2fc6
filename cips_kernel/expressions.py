"""The kernel's expression parser: a spec's polynomial and constraint texts -> exact polynomials.

A small whitelisting parser (numbers, coordinate names, `+ - * /` with division by numbers,
`**` with a non-negative integer exponent, parentheses, sqrt of a number as an exact surd)
into polynomials over the rationals (`poly`). Anything else (max, a modulus of continuity, an
equality constraint) raises `Unsupported`: the kernel then builds no statement from it. The
names of the spec are data here, never identifiers of the kernel.
"""

from __future__ import annotations

from fractions import Fraction

from .poly import Mono, Poly, Tokens, Unsupported, plus, times
from .surd import Nested


class _Parser(Tokens):
    """expr := term (('+'|'-') term)*; term := unary (('*'|'/') unary)*;
    unary := '-' unary | power; power := atom ('**' integer)?; atom := number | name | '(' expr ')'."""

    def __init__(self, text: str, names: tuple[str, ...]):
        super().__init__(text)
        self.names = names

    def expr(self) -> Poly:
        out = self.term()
        while self.peek() in ("+", "-"):
            sign = Fraction(1 if self.take() == "+" else -1)
            out = plus(out, self.term(), sign)
        return out

    def term(self) -> Poly:
        out = self.unary()
        while self.peek() in ("*", "/"):
            if self.take() == "*":
                out = times(out, self.unary())
            else:
                divisor = self.unary()
                if set(divisor) - {self.zero} or not divisor:
                    raise Unsupported("division by something other than a non-zero number")
                out = {m: c / divisor[self.zero] for m, c in out.items()}
        return out

    @property
    def zero(self) -> Mono:
        return (0,) * len(self.names)

    def unary(self) -> Poly:
        if self.peek() == "-":
            self.take()
            return {m: -c for m, c in self.unary().items()}
        return self.power()

    def power(self) -> Poly:
        base = self.atom()
        if self.peek() == "**":
            self.take()
            exponent = self.take()
            if not exponent.isdigit():
                raise Unsupported(f"the exponent {exponent!r} is not a non-negative integer")
            out = {self.zero: Fraction(1)}
            for _ in range(int(exponent)):
                out = times(out, base)
            return out
        return base

    def atom(self) -> Poly:
        token = self.take()
        if token == "(":
            out = self.expr()
            self.take(")")
            return out
        if token[0].isdigit() or token[0] == ".":
            return {self.zero: Fraction(token)} if Fraction(token) else {}
        if token in self.names:
            return {tuple(int(n == token) for n in self.names): Fraction(1)}
        if token == "sqrt" and self.peek() == "(":  # sqrt of a number: an exact `surd.Surd`
            inner = self.atom()
            if set(inner) - {self.zero}:
                raise Unsupported("sqrt of something other than a number")
            radicand = inner.get(self.zero, Fraction(0))
            if self.names and not isinstance(radicand, Fraction):
                raise Unsupported("a nested radical in an expression of the coordinates")
            value = Nested.sqrt(radicand)  # a recorded number may be a nested radical
            return {self.zero: value} if value else {}  # type: ignore[dict-item]  # a surd coefficient: Poly's +, *, / and signs are exact on it too
        raise Unsupported(f"{token!r} is not a coordinate, a number or an operator the kernel reads")


def polynomial(text: str, names: tuple[str, ...]) -> Poly:
    parser = _Parser(text, names)
    out = parser.expr()
    if parser.peek() is not None:
        raise Unsupported(f"unexpected {parser.peek()!r} in {text!r}")
    return {m: c for m, c in out.items() if c}


def constraint(text: str, names: tuple[str, ...]) -> Poly:
    """'lhs <= rhs' or 'lhs >= rhs' as g with the constraint g >= 0."""
    for op, sign in (("<=", -1), (">=", 1)):
        if text.count(op) == 1 and "==" not in text:
            lhs, rhs = text.split(op)
            return {m: c * sign for m, c in plus(polynomial(lhs, names), polynomial(rhs, names), Fraction(-1)).items() if c}
    raise Unsupported(f"{text!r} is not one closed inequality")
