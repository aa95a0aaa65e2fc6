"""The exact distance from a point to a planar algebraic curve (exact where it can be).

In 2-D under a quadratic norm |v|^2 = v' W v, the nearest point p of {g = 0} to x0 is a
critical point of the distance on the curve or a singular point of it; either way

    g(p) = 0,   (W (p - x0)) x grad g(p) = 0   (the 2-D cross product),   D = |p - x0|^2.

Eliminating p by two resultants leaves a polynomial in D alone whose positive real roots hold
every critical value (and possibly values of complex points: spurious). The distance is the
root in the certified bracket [rho_lo^2, rho_hi^2] when exactly one root lies there; then its
square root is exact (sympy's root isolation) and the obligations prove its 1e-13 bracket with
nlsat. A degenerate system (the resultant vanishes identically, as for a circle around x0) or
several roots in the bracket give None, and the certified bracket stands.
"""

from __future__ import annotations

import sympy

from ..quantities.horizon import exact_sign
from .certificate import Matrix


def exact_distance(
    g: sympy.Expr,
    symbols: tuple[sympy.Symbol, ...],
    point: tuple[sympy.Rational, ...],
    weights: Matrix | None,
    lo: sympy.Rational,
    hi: sympy.Rational,
) -> sympy.Expr | None:
    """The exact dist(point, {g = 0}) when it is the only critical value in [lo, hi], else None."""
    if len(symbols) != 2:
        return None
    x, y = symbols
    d = sympy.Dummy("t")  # D = |p - x0|^2, the eliminated unknown
    w = (
        sympy.eye(2)
        if weights is None
        else sympy.Matrix([[sympy.Rational(v.numerator, v.denominator) for v in row] for row in weights])
    )
    v = sympy.Matrix([x - point[0], y - point[1]])
    wv = w * v
    cross = sympy.expand(wv[0] * sympy.diff(g, y) - wv[1] * sympy.diff(g, x))
    square = sympy.expand(d - (v.T * w * v)[0, 0])
    try:
        first = sympy.resultant(sympy.expand(g), square, y)
        second = sympy.resultant(cross, square, y)
        eliminated = sympy.expand(sympy.resultant(first, second, x))
    except (sympy.PolynomialError, NotImplementedError):  # no exact value: the certified SOS bracket stands
        return None
    if eliminated == 0 or not eliminated.has(d):
        return None
    inside = []
    for factor, _ in sympy.factor_list(sympy.Poly(eliminated, d))[1]:
        for root in sympy.Poly(factor, d).real_roots():
            if exact_sign(root - lo**2) >= 0 and exact_sign(hi**2 - root) >= 0:
                inside.append(root)
    if len(inside) != 1:
        return None
    return sympy.sqrtdenest(sympy.sqrt(inside[0]))
