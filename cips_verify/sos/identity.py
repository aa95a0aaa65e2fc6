"""Exact identity certificates for the erosion rules of balls and halfspaces (any dimension).

z3's nlsat stops answering "ball inside ball" from 3-D up (performance-anchors.md), yet the
erosion of a ball or a halfspace has a one-line proof: the triangle (Cauchy-Schwarz)
inequality, which for a quadratic norm N(v) = v'Wv is a polynomial identity. With
a = rho - r (inside) or b = rho + r (outside):

    a r (rho^2 - N(v + u)) = rho r (a^2 - N(v)) + rho a (r^2 - N(u)) + N(r v - a u)
    b r (N(v + u) - rho^2) = rho r (N(v) - b^2) + rho b (r^2 - N(u)) + N(r v + b u)

and for a halfspace a'x + beta >= 0 eroded by r d, d = |a|_* = sqrt(a' W^-1 a), p = W^-1 a:

    2 r d (a'(x + u) + beta) = 2 r d (a'x + beta - r d) + d^2 (r^2 - N(u)) + N(r p + d u)

(under the max norm it is linear: r |a|_1 + a'u = sum_i |a_i| (r + sign(a_i) u_i)). Each is
written as a `Certificate` (constant multipliers, one PSD Gram block) and decided by the exact
checker, in milliseconds in any dimension. The numbers must be rational; otherwise there is no
certificate here and the solver's query stands.
"""

from __future__ import annotations

from fractions import Fraction
from math import isqrt

import sympy

from ..model.norms import Max, Norm
from ..model.shapes import Ellipsoid, Halfspace, Shape
from .certificate import Block, Certificate, ErosionClaim, Multiplier
from .polys import add_monomials, rational, to_terms, unit

ONE = Fraction(1)


def identity_certificate(
    shape: Shape,
    norm: Norm,
    symbols: tuple[sympy.Symbol, ...],
    expr: sympy.Expr,
    eroded: tuple[sympy.Expr, ...],
    radius: sympy.Expr,
) -> Certificate | None:
    """The certificate that `eroded` (the exact rule's constraints) is sound for `expr >= 0`."""
    r = rational(radius)
    region = tuple(e for e in eroded if e.free_symbols)  # constants are decided exactly elsewhere
    g = to_terms(expr, symbols)
    read = [to_terms(e, symbols) for e in region]
    region_terms = tuple(t for t in read if t is not None)
    if r is None or r <= 0 or g is None or len(region_terms) != len(read) or len(region) != 1:
        return None
    claim = ErosionClaim(tuple(s.name for s in symbols), g, region_terms, norm.kind, r, norm.sos_weights())
    weights = norm.rational_matrix()  # a quadratic norm's N(v) = v'Wv, exactly; None otherwise
    if isinstance(shape, Halfspace):
        read_normal = [rational(v) for v in shape.normal]
        a = [v for v in read_normal if v is not None]
        if len(a) != len(read_normal):
            return None
        if isinstance(norm, Max):
            return _max_halfspace(claim, a, r)
        return None if weights is None else _halfspace(claim, a, rational(norm.dual(shape.normal)), weights, r)
    if isinstance(shape, Ellipsoid) and weights is not None:
        return _ball(claim, shape, weights, r)
    return None  # the sum norm's ball is not a premise of its own (the checker bounds it by the euclidean one)


def _max_halfspace(claim: ErosionClaim, a: list[Fraction], r: Fraction) -> Certificate:
    """The linear identity; the ball's premises follow the region's: r - u_i, r + u_i for each i."""
    n = len(a)
    zero = (0,) * (2 * n)
    multipliers = [Multiplier((0,), (Block((zero,), ((ONE,),)),))]
    for i, ai in enumerate(a):
        if ai != 0:
            premise = 1 + 2 * i + (1 if ai > 0 else 0)
            multipliers.append(Multiplier((premise,), (Block((zero,), ((abs(ai),),)),)))
    return Certificate(
        claim,
        (Fraction(0),) * n,
        (ONE,) * n,
        ONE,
        ONE,
        tuple(multipliers),
        (),
        "identity r |a|_1 + a.u = sum |a_i| (r + sign(a_i) u_i)",
    )


def _halfspace(claim: ErosionClaim, a: list[Fraction], d: Fraction | None, weights, r: Fraction) -> Certificate | None:
    """The Cauchy-Schwarz identity, with d = |a|_* (None when irrational: no certificate)."""
    n = len(a)
    zero, center, half = (0,) * (2 * n), (Fraction(0),) * n, (ONE,) * n
    if d is None or d == 0:
        return None
    basis = (zero,) + tuple(unit(2 * n, n + i) for i in range(n))
    gram = [[r * r * d * d] + [r * d * ai for ai in a]]
    gram += [[r * d * a[i]] + [d * d * weights[i][j] for j in range(n)] for i in range(n)]
    multipliers = (Multiplier((0,), (Block((zero,), ((2 * r * d,),)),)), Multiplier((1,), (Block((zero,), ((d * d,),)),)))
    return Certificate(
        claim,
        center,
        half,
        ONE,
        2 * r * d,
        multipliers,
        (Block(basis, _frozen(gram)),),
        "Cauchy-Schwarz identity for a halfspace",
    )


def _ball(claim: ErosionClaim, shape: Ellipsoid, weights, r: Fraction) -> Certificate | None:
    """g = sigma (rho^2 - N(x - c)) inside, sigma (N(x - c) - rho^2) outside; sigma, rho read off g."""
    n = len(claim.coordinates)
    read = [rational(c) for c in shape.center]
    center = [c for c in read if c is not None]
    if len(center) != len(read):
        return None
    sign = 1 if shape.inside else -1  # g = sign * sigma * (rho^2 - N)
    norm_sq = _quadratic_form(weights, center)
    g, e = dict(claim.constraint), dict(claim.region[0])
    square = unit(n, 0, 2)
    sigma = -sign * g.get(square, Fraction(0)) / weights[0][0]
    if sigma <= 0:
        return None
    rho = _sqrt(sign * _value(g, center) / sigma)
    if rho is None:
        return None
    edge = rho - r if shape.inside else rho + r  # a inside, b outside
    kappa = -sign * e.get(square, Fraction(0)) / weights[0][0]
    if edge <= 0 or kappa <= 0:
        return None
    if not (_proportional(g, sign * sigma, rho * rho, norm_sq) and _proportional(e, sign * kappa, edge * edge, norm_sq)):
        return None
    twice = tuple(unit(2 * n, i) for i in range(2 * n))
    cross = -edge * r if shape.inside else edge * r  # N(r v -+ edge u)
    gram = [
        [
            (r * r if i < n and j < n else edge * edge if i >= n and j >= n else cross) * weights[i % n][j % n]
            for j in range(2 * n)
        ]
        for i in range(2 * n)
    ]
    zero = (0,) * (2 * n)
    multipliers = (
        Multiplier((0,), (Block((zero,), ((rho * r / kappa,),)),)),
        Multiplier((1,), (Block((zero,), ((rho * edge,),)),)),
    )
    what = "ball" if shape.inside else "ball complement"
    return Certificate(
        claim,
        tuple(center),
        (ONE,) * n,
        ONE,
        edge * r / sigma,
        multipliers,
        (Block(twice, _frozen(gram)),),
        f"triangle-inequality identity for a {what} of the norm",
    )


def _quadratic_form(weights, center) -> dict:
    """N(x - c) = (x - c)' W (x - c) as a coefficient dictionary over x."""
    n = len(center)
    out: dict = {}
    for i in range(n):
        for j in range(n):
            w = weights[i][j]
            if w == 0:
                continue
            for mono, coeff in (
                (add_monomials(unit(n, i), unit(n, j)), w),
                (unit(n, i, 1), -w * center[j]),
                (unit(n, j, 1), -w * center[i]),
                ((0,) * n, w * center[i] * center[j]),
            ):
                out[mono] = out.get(mono, Fraction(0)) + coeff
    return out


def _proportional(poly: dict, factor: Fraction, constant: Fraction, norm_sq: dict) -> bool:
    """poly == factor * (constant - norm_sq), exactly."""
    expected = {m: -factor * c for m, c in norm_sq.items()}
    zero = (0,) * len(next(iter(norm_sq)))
    expected[zero] = expected.get(zero, Fraction(0)) + factor * constant
    keys = set(poly) | set(expected)
    return all(poly.get(m, Fraction(0)) == expected.get(m, Fraction(0)) for m in keys)


def _value(poly: dict, point) -> Fraction:
    total = Fraction(0)
    for mono, coeff in poly.items():
        term = coeff
        for x, e in zip(point, mono):
            term *= x**e
        total += term
    return total


def _sqrt(q: Fraction) -> Fraction | None:
    if q <= 0:
        return None
    a, b = isqrt(q.numerator), isqrt(q.denominator)
    return Fraction(a, b) if a * a == q.numerator and b * b == q.denominator else None


def _frozen(rows) -> tuple[tuple[Fraction, ...], ...]:
    return tuple(tuple(Fraction(v) for v in row) for row in rows)
