"""Recognise the shape of one admissible constraint, so it can be eroded exactly.

Erosion is exact for halfspaces under every norm (the face moves by r times the dual norm of
its normal), for quadrics that factor into two parallel halfspaces (a slab: each face moves so;
erosion distributes over intersection, correction E7), for ellipsoids and their complements under the matching quadratic norm (the
radius shrinks or grows by r), and for Euclidean balls under the max and sum norms (every
vertex of the polyhedral ball must stay inside); a quadric in fewer coordinates than the space
(a cylinder) by the same rules in those coordinates, under the quotient norm. Anything else is `Other` and goes to the SOS
path (a later stage); the obligations report it as unknown, never as proved.
"""

from __future__ import annotations

import functools

from dataclasses import dataclass

import sympy

from ..foundation.numbers import CACHED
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
class Slab:
    """A quadric k (t - t1)(t2 - t) >= 0 in t = a.x, t1 < t2, that factors into two parallel
    halfspaces, the faces a.x - t1 >= 0 and t2 - a.x >= 0: with k > 0 (`inside`) both hold
    (x**2 <= 1 is -1 <= x <= 1); with k < 0 one fails or a face is met, the closed complement
    of the open slab (x**2 >= 1 is x <= -1 or x >= 1)."""

    faces: tuple[Halfspace, Halfspace]
    inside: bool = True


@dataclass(frozen=True, slots=True)
class Cylinder:
    """An ellipsoid (or its complement) in the coordinates `read` only, a strict subset: the
    set {x : x_read in base} (x**2 + y**2 <= 9 in R^3). `base` is over those coordinates alone."""

    read: tuple[int, ...]
    base: Ellipsoid


@dataclass(frozen=True, slots=True)
class Other:
    reason: str


Shape = Halfspace | Ellipsoid | Slab | Cylinder | Other


@functools.lru_cache(maxsize=CACHED)
def classify(expr: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> Shape:
    """The shape of `expr >= 0` over the coordinates `symbols`, read once per constraint: the
    model reads it, and so do the exact rules of every obligation that asks about it."""
    face = _linear(expr, symbols)
    if face is not None:
        return face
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


def _linear(expr: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> Halfspace | None:
    """a.x + b read off the terms of an expression that is visibly one (each term a number
    times one coordinate, or a number), without building a polynomial; None otherwise, and
    `classify` reads the polynomial (a face of a 1024-facet polygon is read four times)."""
    terms = expr.as_coefficients_dict()
    if not all((t in symbols or t == 1) and c.is_number for t, c in terms.items()):
        return None
    normal = tuple(terms.get(s, sympy.Integer(0)) for s in symbols)
    if all(c == 0 for c in normal):
        return None
    return Halfspace(normal, terms.get(sympy.Integer(1), sympy.Integer(0)))


def _quadric(poly: sympy.Poly, symbols: tuple[sympy.Symbol, ...]) -> Shape:
    n = len(symbols)
    # expr = -x' Q x + l.x + c0 with Q = quad, read off the sparse terms (a dense Hessian of the
    # expression costs minutes at 64 coordinates)
    quad, linear, constant = sympy.zeros(n, n), sympy.zeros(n, 1), sympy.Integer(0)
    for exponents, c in poly.terms():
        used = [i for i, e in enumerate(exponents) if e]
        if not used:
            constant = c
        elif sum(exponents) == 1:
            linear[used[0]] = c
        elif len(used) == 1:
            quad[used[0], used[0]] = -c
        else:
            quad[used[0], used[1]] = quad[used[1], used[0]] = -c / 2
    slab = _slab(quad, linear, constant) if n > 1 else None  # in 1-D a slab is a ball: the Ellipsoid rules
    if slab is not None:
        return slab
    read = tuple(i for i in range(n) if any(m[i] for m in poly.monoms()))
    if len(read) < n:  # a quadric in fewer coordinates: a cylinder over its shape there
        base = _quadric(sympy.Poly(poly.as_expr(), *[symbols[i] for i in read]), tuple(symbols[i] for i in read))
        if isinstance(base, Ellipsoid):
            return Cylinder(read, base)
        return base if isinstance(base, Other) else Other("a quadric that is not an ellipsoid")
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


def _slab(quad: sympy.Matrix, linear: sympy.Matrix, constant: sympy.Expr) -> Slab | Other | None:
    """The slab t1 <= a.x <= t2 (lam > 0) or its complement (lam < 0) when expr = -lam (a.x)^2
    + mu a.x + c0, i.e. Q has rank one (Q = lam a a') and the linear part is parallel to a;
    None when Q is not of that form (an ellipsoid, a saddle, a parabola). The roots t1 < t2 of
    -lam t^2 + mu t + c0 are the faces, exact (a sqrt of a rational where the discriminant is
    not a square); without two roots the set is a line, empty or everything (no slab)."""
    n = quad.shape[0]
    pivot = next((i for i in range(n) if quad[i, i] != 0), None)
    if pivot is None:
        return None
    lam = quad[pivot, pivot]
    a = quad[:, pivot] / lam  # normalised so that a[pivot] = 1
    mu = linear[pivot]
    if not (quad - lam * a * a.T).is_zero_matrix or not (linear - mu * a).is_zero_matrix:
        return None
    discriminant = mu**2 + 4 * lam * constant
    if discriminant <= 0:
        return Other("a quadric that is a hyperplane, empty or everything (no slab with interior)")
    roots = ((mu - sympy.sqrt(discriminant)) / (2 * lam), (mu + sympy.sqrt(discriminant)) / (2 * lam))
    if lam < 0:  # dividing by a negative lam reverses the order
        roots = roots[::-1]
    normal = tuple(a)
    return Slab((Halfspace(normal, -roots[0]), Halfspace(tuple(-v for v in normal), roots[1])), bool(lam > 0))


def bounding_box(expr: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> tuple[tuple[sympy.Rational, sympy.Rational], ...] | None:
    """A rational box that provably holds {expr >= 0}, or None where no bound is shown here.

    An ellipsoid (inside) is held by c_i +- sqrt(rho^2 (M^-1)_ii), its support function, rounded
    out to hundredths. Any other polynomial g of even degree d is bounded radially: on the
    sphere |x| = rho each homogeneous part g_k is at most rho^k times `_crude`(g_k) (every
    monomial lies in [-1, 1] on the unit sphere, one with even exponents in [0, 1]), and the top
    part at most rho^d (crude(g_d + t |x|^d) - t) with t its smallest pure-power coefficient's
    size, or at most rho^d (crude(mixed part) - t n^(1 - d/2)) (on the unit sphere the pure powers
    sum to at least n^(1 - d/2), the power mean: x^4 + y^4 >= 1/2), whichever is less; when that is negative, U(rho) = sum_k bound_k rho^k < 0 beyond its largest real root
    R, so g < 0 outside the ball of radius R (Cauchy's argument, in exact arithmetic).
    """
    shape = classify(expr, symbols)
    if isinstance(shape, Ellipsoid):
        if not shape.inside:
            return None
        inverse = shape.matrix.inv()
        halves = [sympy.sqrt(shape.radius_squared * inverse[i, i]) for i in range(len(symbols))]
        return tuple((_below(c - h), _above(c + h)) for c, h in zip(shape.center, halves))
    poly = sympy.Poly(expr, *symbols)
    degree = poly.total_degree()
    if degree < 2 or degree % 2 or not all(c.is_Rational for c in poly.coeffs()):
        return None
    parts: dict[int, sympy.Expr] = {}
    for monomial, c in poly.terms():
        parts[sum(monomial)] = parts.get(sum(monomial), sympy.Integer(0)) + c * sympy.Mul(
            *[s**e for s, e in zip(symbols, monomial)]
        )
    top = sympy.Poly(parts[degree], *symbols)
    pure = [top.coeff_monomial(s**degree) for s in symbols]
    if any(c >= 0 for c in pure):
        return None
    t = min(-c for c in pure)
    mixed = parts[degree] - sum(c * s**degree for c, s in zip(pure, symbols))
    leading = min(
        _crude(parts[degree] + t * sum(s**2 for s in symbols) ** (degree // 2), symbols) - t,
        _crude(mixed, symbols) - t * sympy.Rational(1, len(symbols) ** (degree // 2 - 1)),
    )
    if leading >= 0:
        return None
    rho = sympy.Symbol("t", positive=True)  # |x|, in a univariate polynomial that meets no query
    bound = sympy.Poly(leading * rho**degree + sum(_crude(p, symbols) * rho**k for k, p in parts.items() if k < degree), rho)
    roots = [hi for (lo, hi), _ in bound.intervals(eps=sympy.Rational(1, 1000))]
    radius = _above(max([sympy.Rational(r) for r in roots] + [sympy.Integer(0)]))
    return tuple((-radius, radius) for _ in symbols)


def _crude(form: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> sympy.Rational:
    """An upper bound of a form on the unit sphere: its positive coefficients on monomials with
    even exponents (those lie in [0, 1]) plus |c| for every other monomial (in [-1, 1])."""
    poly = sympy.Poly(sympy.expand(form), *symbols)
    return sum((max(c, 0) if all(e % 2 == 0 for e in m) else abs(c) for m, c in poly.terms()), sympy.Integer(0))


def _above(value: sympy.Expr) -> sympy.Rational:
    """A rational at least `value`, rounded up to hundredths (exact comparison by sympy's ceiling)."""
    return sympy.Rational(sympy.ceiling(value * 100), 100)


def _below(value: sympy.Expr) -> sympy.Rational:
    return sympy.Rational(sympy.floor(value * 100), 100)
