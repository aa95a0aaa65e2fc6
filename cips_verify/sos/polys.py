"""sympy expressions <-> the certificate's exact polynomial terms.

The model speaks sympy; certificates and the checker speak dictionaries of Fractions. The
conversion refuses irrational coefficients (None), because the checker decides identities
over the rationals only.
"""

from __future__ import annotations

from fractions import Fraction

import sympy
from sympy import QQ
from sympy.polys.rings import ring

from .certificate import Matrix, Monomial, Terms, terms


def rational(value: sympy.Expr) -> Fraction | None:
    """An exact sympy number as a Fraction, or None when it is not rational."""
    value = sympy.expand(value)  # exact: (sqrt(5) - 1)**2 - 6 + 2*sqrt(5) becomes 0, never a guess
    if isinstance(value, sympy.Rational):
        return Fraction(int(value.p), int(value.q))
    return None


def to_terms(expr: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> Terms | None:
    """expr as Terms over `symbols`, or None when a coefficient is not rational."""
    poly = sympy.Poly(sympy.expand(expr), *symbols)
    out = {}
    for mono, coeff in poly.terms():
        if not isinstance(coeff, sympy.Rational):
            return None
        out[tuple(mono)] = Fraction(int(coeff.p), int(coeff.q))
    return terms(out)


def reduced(expr: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> sympy.Expr | None:
    """expr's square-free part with its sign: each factor of odd power once, each of even power
    dropped; None when expr has no repeated factor. expr = reduced * (a square), so {expr < 0}
    lies in {reduced < 0} and differs from it by a set without interior (the zeros of the even
    factors): the two have one closure, so one distance from any point. A numeric hint only.
    The factorisation (17 s for the 24-D peanut) runs only when one line does not already
    show that there is no repeated factor (`_square_free_on_a_line`)."""
    expanded = sympy.expand(expr)
    if _square_free_on_a_line(expanded, symbols):
        return None
    constant, factors = sympy.factor_list(expanded, *symbols)
    if all(e == 1 for _, e in factors):
        return None
    return sympy.expand(constant * sympy.Mul(*[f for f, e in factors if e % 2 == 1]))


def _square_free_on_a_line(expr: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> bool:
    """True only when expr has no repeated factor, shown on the line x = a + t b: if expr =
    f^2 g, then q(t) = expr(a + t b) = f(a + t b)^2 g(a + t b), and f(a + t b) is not constant
    when q has expr's degree (the top form of expr, f_top^2 g_top, is then nonzero at b), so
    its root is a double root of q. A square-free q of full degree rules that out; anything
    else is no answer (False), and the factorisation decides."""
    if not symbols:
        return False
    t = sympy.Dummy("t")
    a = [sympy.Rational(2 * i + 1, 7) for i in range(len(symbols))]
    b = [sympy.Rational(3 + i * i, 5 + i) for i in range(len(symbols))]
    poly = sympy.Poly(expr, *symbols)
    if poly.is_zero or poly.total_degree() == 0:
        return False
    line = substituted(tuple(_poly_terms(poly)), [ai + t * bi for ai, bi in zip(a, b)], (t,))
    q = sympy.Poly.from_dict({m: sympy.Rational(c.numerator, c.denominator) for m, c in line.items()}, t, domain="QQ")
    return q.degree() == poly.total_degree() and sympy.gcd(q, q.diff(t)).degree() == 0


def _poly_terms(poly: sympy.Poly) -> list[tuple[Monomial, Fraction]]:
    return [(tuple(m), Fraction(int(c.p), int(c.q))) for m, c in poly.terms()]


def substituted(p: Terms, images: list[sympy.Expr], variables) -> dict[Monomial, Fraction]:
    """p(images) expanded over `variables`, exactly (the programs' targets and premises), in
    sympy's polynomial ring over QQ: 0.2 s for the 24-D peanut at (x0 + y + rho w), against
    10 s through `sympy.expand`. The powers of each image are computed once."""
    field, *_ = ring(list(variables), QQ)
    # images are the program's own expressions (a 0 may come as a Python int): never a user's string
    converted = [field.from_expr(image if isinstance(image, sympy.Basic) else sympy.Integer(image)) for image in images]
    powers: list[list] = [[field.one] for _ in converted]
    total = field.zero
    for mono, coeff in p:
        term = field(QQ(coeff.numerator, coeff.denominator))
        for i, e in enumerate(mono):
            if e:
                while len(powers[i]) <= e:
                    powers[i].append(powers[i][-1] * converted[i])
                term = term * powers[i][e]
        total += term
    return {tuple(m): Fraction(int(c.numerator), int(c.denominator)) for m, c in total.items() if c}


def to_expr(t: Terms, symbols: tuple[sympy.Symbol, ...]) -> sympy.Expr:
    return sympy.Add(*[sympy.Rational(c.numerator, c.denominator) * sympy.Mul(*[s**e for s, e in zip(symbols, m)]) for m, c in t])


def unit(nvars: int, i: int, power: int = 1) -> Monomial:
    return tuple(power if j == i else 0 for j in range(nvars))


def add_monomials(a: Monomial, b: Monomial) -> Monomial:
    return tuple(x + y for x, y in zip(a, b))


def ball_premises(
    norm: str, weights: Matrix | None, nvars: int, first: int = 0
) -> list[tuple[dict[Monomial, Fraction], tuple[int, ...]]]:
    """The displacement ball over w = u / r (variables first, first + 1, ... of nvars) as
    polynomials 1 - ..., each with the indices of the checker's displacement premises it stands
    for: max, (r - u_i)(r + u_i) = r^2 (1 - w_i^2), premises 2i and 2i + 1; euclidean, sum and
    weighted, r^2 - u'Wu = r^2 (1 - w'Ww), premise 0 (W the identity but for a weighted norm;
    the sum ball lies inside the euclidean one, so a certificate over the latter covers it)."""
    n = nvars - first
    zero = (0,) * nvars
    if norm == "max":
        return [({zero: Fraction(1), unit(nvars, first + i, 2): Fraction(-1)}, (2 * i, 2 * i + 1)) for i in range(n)]
    w = weights if norm == "weighted" else tuple(tuple(Fraction(int(i == j)) for j in range(n)) for i in range(n))
    if w is None:
        raise ValueError("the weighted norm's ball needs its weight matrix")
    ball = {zero: Fraction(1)}
    for i in range(n):
        for j in range(n):
            if w[i][j]:
                m = add_monomials(unit(nvars, first + i), unit(nvars, first + j))
                ball[m] = ball.get(m, Fraction(0)) - w[i][j]
    return [(ball, (0,))]


def power_of_two(biggest: Fraction) -> Fraction:
    """The least power of two at least `biggest`: a scale that keeps a program's numbers exact."""
    k = Fraction(1)
    while k < biggest:
        k *= 2
    while k / 2 >= biggest:
        k /= 2
    return k
