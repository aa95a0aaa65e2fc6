"""Exact numbers, tokens and polynomials over the rationals: the kernel's arithmetic base.

A polynomial is {exponents: coefficient}, one exponent per coordinate, zero coefficients
dropped; every operation is exact (Fraction), so a sign read off a polynomial is a proof. The
reader, the moduli, the surds and every rule build on this module and it imports none of them
(the kernel's modules form no cycle). `Unsupported` is the one error a part of the kernel
raises for an input it does not read: the kernel then builds no statement from it.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from fractions import Fraction


Mono = tuple[int, ...]
Poly = dict[Mono, Fraction]


class Unsupported(ValueError):
    """A part of the spec the kernel does not read (it then builds no statement from it)."""


_TOKEN = re.compile(r"\s*(?:(\d+(?:\.\d*)?|\.\d+)|([A-Za-z_][A-Za-z_0-9]*)|(\*\*|<=|>=|==|[-+*/(),]))")


def number(text: object) -> Fraction:
    """A YAML scalar as an exact rational: '5.55' -> 111/20 (never through a float)."""
    if not isinstance(text, str) or not re.fullmatch(r"[-+]?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?", text.strip()):
        raise Unsupported(f"{text!r} is not a number")
    return Fraction(text.strip())


class Tokens:
    """The tokens of an expression (numbers, names, operators), read left to right; shared by the
    spec's expressions and the moduli (`modulus`)."""

    def __init__(self, text: str):
        self.tokens, self.at, pos = [], 0, 0
        text = text.strip()
        while pos < len(text):
            match = _TOKEN.match(text, pos)
            if match is None or match.end() == pos or match.lastindex is None:  # a token group always matches
                raise Unsupported(f"cannot read {text!r} at {text[pos:]!r}")
            self.tokens.append(match.group(match.lastindex))
            pos = match.end()

    def peek(self) -> str | None:
        return self.tokens[self.at] if self.at < len(self.tokens) else None

    def take(self, wanted: str | None = None) -> str:
        token = self.peek()
        if token is None or (wanted is not None and token != wanted):
            raise Unsupported(f"expected {wanted!r}" if wanted else "the expression ends early")
        self.at += 1
        return token


def unit(n: int, i: int) -> Mono:
    return tuple(int(j == i) for j in range(n))


def const(n: int, c: Fraction) -> Poly:
    return {(0,) * n: Fraction(c)} if c else {}


def var(n: int, i: int, c: Fraction = Fraction(1)) -> Poly:
    return {unit(n, i): Fraction(c)}


def identity(n: int) -> tuple[tuple[Fraction, ...], ...]:
    """The euclidean norm's form (its weight matrix)."""
    return tuple(tuple(Fraction(int(i == j)) for j in range(n)) for i in range(n))


def plus(a: Poly, b: Poly, k: Fraction = Fraction(1)) -> Poly:
    out = dict(a)
    for m, c in b.items():
        out[m] = out.get(m, Fraction(0)) + k * c
    return {m: c for m, c in out.items() if c}


def total(polys: Iterable[Poly]) -> Poly:
    out: Poly = {}
    for p in polys:
        out = plus(out, p)
    return out


def times(a: Poly, b: Poly) -> Poly:
    out: Poly = {}
    for ma, ca in a.items():
        for mb, cb in b.items():
            m = tuple(i + j for i, j in zip(ma, mb))
            out[m] = out.get(m, Fraction(0)) + ca * cb
    return {m: c for m, c in out.items() if c}


def compose(p: Poly, images: list[Poly] | tuple[Poly, ...], n: int) -> Poly:
    """p(images): each variable of p replaced by a polynomial in n variables."""
    cache: dict[tuple[int, int], Poly] = {}

    def power(i: int, e: int) -> Poly:
        if e == 0:
            return const(n, Fraction(1))
        if (i, e) not in cache:
            cache[(i, e)] = times(power(i, e - 1), images[i])
        return cache[(i, e)]

    out: Poly = {}
    for mono, coeff in p.items():
        term = const(n, coeff)
        for i, e in enumerate(mono):
            if e:
                term = times(term, power(i, e))
        out = plus(out, term)
    return out


def multiple(p: Poly, q: Poly) -> bool:
    """p = lam q for some lam > 0 (q non-zero): the same constraint p >= 0 (or atom p > 0)."""
    p, q = {m: c for m, c in p.items() if c}, {m: c for m, c in q.items() if c}
    if not q or set(p) != set(q):
        return False
    m0 = next(iter(q))
    ratio = p[m0] / q[m0]
    return ratio > 0 and all(p[m] == ratio * q[m] for m in q)


def interval(
    polys: Iterable[Poly], i: int, n: int, lo: Fraction | None = None, hi: Fraction | None = None
) -> tuple[Fraction | None, Fraction | None]:
    """[lo, hi] narrowed by each p >= 0 of `polys` that is a + b v_i (b != 0) in the variable i alone
    (None: unbounded on that side)."""
    zero, u = (0,) * n, unit(n, i)
    for p in polys:
        b = p.get(u, Fraction(0))
        if b and set(p) <= {zero, u}:
            edge = -p.get(zero, Fraction(0)) / b
            if b > 0:
                lo = edge if lo is None else max(lo, edge)
            else:
                hi = edge if hi is None else min(hi, edge)
    return lo, hi


def evaluate(p: Poly, point: tuple[Fraction, ...]) -> Fraction:
    out = Fraction(0)
    for mono, coeff in p.items():
        term = coeff
        for x, e in zip(point, mono):
            term *= x**e
        out += term
    return out
