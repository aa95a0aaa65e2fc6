"""Recognise the shape of one admissible constraint, so it can be eroded exactly.

Erosion is exact for halfspaces under every norm (the face moves by r times the dual norm of
its normal), for ellipsoids and their complements under the matching quadratic norm (the
radius shrinks or grows by r), and for Euclidean balls under the max and sum norms (every
vertex of the polyhedral ball must stay inside). Anything else is `Other` and goes to the SOS
path (a later stage); the obligations report it as unknown, never as proved.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from .norms import is_positive_definite


@dataclass(frozen=True, slots=True)
class Halfspace:
    """normal . x + offset >= 0"""

    normal: tuple[sympy.Expr, ...]
    offset: sympy.Expr


@dataclass(frozen=True, slots=True)
class Ellipsoid:
    """scale * (radius^2 - (x - c)' M (x - c)) >= 0 (inside) or its negation (outside)."""

    matrix: sympy.ImmutableMatrix  # M, normalised so that M = the Gram matrix up to scale
    center: tuple[sympy.Expr, ...]
    radius_squared: sympy.Expr
    inside: bool


@dataclass(frozen=True, slots=True)
class Other:
    reason: str


Shape = Halfspace | Ellipsoid | Other


def classify(expr: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> Shape:
    """The shape of `expr >= 0` over the coordinates `symbols`."""
    poly = sympy.Poly(expr, *symbols)
    degree = poly.total_degree()
    if degree <= 0:
        return Other("the constraint does not depend on the coordinates")
    if degree == 1:
        normal = tuple(poly.coeff_monomial(s) for s in symbols)
        return Halfspace(normal, poly.coeff_monomial(1))
    if degree == 2:
        return _quadric(poly, symbols)
    return Other(f"a polynomial of degree {degree}")


def _quadric(poly: sympy.Poly, symbols: tuple[sympy.Symbol, ...]) -> Shape:
    n = len(symbols)
    hessian = sympy.Matrix(n, n, lambda i, j: sympy.diff(poly.as_expr(), symbols[i], symbols[j]))
    quad = -hessian / 2  # expr = -x' Q x + l.x + c0 with Q = quad
    linear = sympy.Matrix([poly.coeff_monomial(s) for s in symbols])
    constant = poly.coeff_monomial(1)
    leading = quad[0, 0]
    if leading == 0:
        return Other("a quadric that is not an ellipsoid")
    scale = leading
    matrix = sympy.ImmutableMatrix(quad / scale)  # positive definite iff an ellipsoid
    if not is_positive_definite(matrix):
        return Other("a quadric that is not an ellipsoid or its complement")
    # expr = scale * ( -(x-c)'M(x-c) + rho^2 ) with l = 2 scale M c
    center = matrix.inv() * linear / (2 * scale)
    # expr = scale * (rho^2 - (x-c)'M(x-c)): inside the ellipsoid when scale > 0, outside else
    radius_squared = sympy.expand(constant / scale + (center.T * matrix * center)[0, 0])
    if not radius_squared.is_positive:  # no real ellipsoid: the set is empty, a point or everything
        return Other("a quadric whose ellipsoid has no interior (radius^2 <= 0)")
    return Ellipsoid(matrix, tuple(center), radius_squared, bool(scale > 0))
