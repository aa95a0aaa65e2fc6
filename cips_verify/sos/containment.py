"""Whether a claimed region lies in one share {e >= 0} of A (-) r, by exact rules (no solver).

Two shapes of claim are read (`read`):

- a bounded polytope (linear constraints, every coordinate bounded above and below by a
  one-variable one) is the convex hull of its vertices, so it lies in a convex set {e >= 0}
  (e linear, or quadratic with a negative semidefinite quadratic part) iff every vertex does;
  a vertex with e < 0 is a point of the claim outside the share;
- a ball B(c1, rho1) of a quadratic norm's own form lies in a halfspace a.x + b >= 0 iff
  a.c1 + b >= rho1 |a|_* (the least value of a linear function on the ball), and in a ball
  B(c, rho) of the same form iff |c1 - c| + rho1 <= rho (the triangle inequality; necessary
  too, the point of the claim farthest from c being that far).

Every comparison is an exact sign (`obligations.refutation.sign`, algebraic numbers included).
A share of another form, or a claim of another shape, has no rule here (None): the caller asks
a solver, or says unknown.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import sympy

from ..model.norms import Norm, Quadratic
from ..model.shapes import Ellipsoid, Halfspace, classify

MOST_COMBINATIONS = 20_000  # vertex enumeration tries this many n-subsets of the faces at most


@dataclass(frozen=True, slots=True)
class Polytope:
    vertices: tuple[tuple[sympy.Rational, ...], ...]


@dataclass(frozen=True, slots=True)
class Ball:
    """|x - center| <= radius in the space's (quadratic) norm."""

    center: tuple[sympy.Expr, ...]
    radius: sympy.Expr


Claimed = Polytope | Ball


def read(exprs: tuple[sympy.Expr, ...], symbols: tuple[sympy.Symbol, ...], norm: Norm) -> Claimed | None:
    """The claim {e >= 0 for e in exprs} as a bounded polytope or a ball of the norm; None else."""
    shapes = [classify(e, symbols) for e in exprs]
    faces = [s for s in shapes if isinstance(s, Halfspace)]
    if len(faces) == len(shapes):
        return _polytope(faces, len(symbols))
    if len(shapes) == 1 and isinstance(shapes[0], Ellipsoid):
        return _ball(shapes[0], norm)
    return None


def _polytope(faces: list[Halfspace], n: int) -> Polytope | None:
    """The vertices of a polytope whose every coordinate is bounded by one-variable faces (so it
    is bounded, and the hull of its vertices); None when unbounded so, empty, or too many faces."""
    for i in range(n):
        alone = [f.normal[i] for f in faces if all(a == 0 for j, a in enumerate(f.normal) if j != i)]
        if not any(a > 0 for a in alone) or not any(a < 0 for a in alone):
            return None
    combos = itertools.combinations(faces, n)
    vertices: list[tuple[sympy.Rational, ...]] = []
    for count, chosen in enumerate(combos):
        if count >= MOST_COMBINATIONS:
            return None
        matrix = sympy.Matrix([list(f.normal) for f in chosen])
        if matrix.det() == 0:
            continue
        point = tuple(matrix.LUsolve(sympy.Matrix([-f.offset for f in chosen])))
        if all(_value(f, point) >= 0 for f in faces) and point not in vertices:
            vertices.append(point)
    return Polytope(tuple(vertices)) if vertices else None


def _ball(shape: Ellipsoid, norm: Norm) -> Ball | None:
    """An ellipsoid of the norm's own form as the ball |x - c| <= rho of the norm."""
    k = _proportion(shape.matrix, norm)
    if k is None or not shape.inside:
        return None
    return Ball(shape.center, sympy.sqrt(shape.radius_squared / k))


def _proportion(matrix: sympy.Matrix, norm: Norm) -> sympy.Expr | None:
    """k with matrix = k * the norm's matrix, for a quadratic norm; None else."""
    if not isinstance(norm, Quadratic):
        return None
    m = norm.matrix
    k = matrix[0, 0] / m[0, 0]
    same = all(sympy.expand(matrix[i, j] - k * m[i, j]) == 0 for i in range(m.shape[0]) for j in range(m.shape[1]))
    return k if same and k > 0 else None


def _value(face: Halfspace, point: tuple[sympy.Expr, ...]) -> sympy.Expr:
    return sympy.expand(sum((a * v for a, v in zip(face.normal, point)), face.offset))


def _concave(e: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> bool:
    """e linear, or quadratic with a negative semidefinite Hessian: {e >= 0} is convex."""
    poly = sympy.Poly(e, *symbols)
    if poly.total_degree() <= 1:
        return True
    if poly.total_degree() > 2:
        return False
    hessian = sympy.hessian(e, symbols)
    return bool((-hessian).is_positive_semidefinite)


def at(e: sympy.Expr, symbols: tuple[sympy.Symbol, ...], point: tuple[sympy.Expr, ...]) -> sympy.Expr:
    return sympy.expand(e.subs(dict(zip(symbols, point))))


def inside(claim: Claimed, e: sympy.Expr, symbols: tuple[sympy.Symbol, ...], norm: Norm, sign) -> bool | None:
    """Whether the claim lies in {e >= 0}: True, False, or None (no exact rule for this pair).
    `sign` is the exact sign of a ground number (None when it cannot be told)."""
    if not e.free_symbols:
        s = sign(e)
        return None if s is None else s >= 0
    if isinstance(claim, Polytope):
        if not _concave(e, symbols):
            return None
        signs = [sign(at(e, symbols, v)) for v in claim.vertices]
        return None if None in signs else all(s >= 0 for s in signs)
    shape = classify(e, symbols)
    if isinstance(shape, Halfspace):
        s = sign(_value(shape, claim.center) - claim.radius * norm.dual(shape.normal))
    elif isinstance(shape, Ellipsoid) and shape.inside and (k := _proportion(shape.matrix, norm)) is not None:
        offset = tuple(a - b for a, b in zip(claim.center, shape.center))
        s = sign(sympy.sqrt(shape.radius_squared / k) - norm.value(offset) - claim.radius)
    else:
        return None
    return None if s is None else s >= 0


def candidates(claim: Claimed, norm: Norm) -> tuple[tuple[tuple[sympy.Rational, ...], ...], ...]:
    """Rational points of the claim to try as the sample of a counterexample, in tiers from the
    simplest: a polytope's vertices and the midpoints of each pair; a ball's centre (when
    rational) and, along each direction of a fixed integer grid, the rational point nearest its
    boundary at a 1/1000 step of the radius, then at a 1e-9 step (a claim only just too large
    has its escapes within that of its boundary). Every point is inside the claim exactly:
    each step is rounded down."""
    if isinstance(claim, Polytope):
        vs = claim.vertices
        mids = tuple(tuple((a + b) / 2 for a, b in zip(p, q)) for p, q in itertools.combinations(vs, 2))
        return (vs + mids,)
    if not all(c.is_Rational for c in claim.center):
        return ()
    tiers = []
    for steps in (10**3, 10**9):
        out = [tuple(claim.center)]
        for direction in grid(len(claim.center)):
            axis = tuple(sympy.Integer(v) for v in direction)
            length = sympy.Rational(sympy.floor(claim.radius / norm.value(axis) * steps), steps)
            out.append(tuple(c + length * a for c, a in zip(claim.center, axis)))
        tiers.append(tuple(out))
    return tuple(tiers)


def grid(n: int) -> tuple[tuple[int, ...], ...]:
    """Integer directions in {-k..k}^n without 0 (k = 3 up to 3-D, else 1), each once (no
    multiple of another): the fixed directions a counterexample is looked for along."""
    k = 3 if n <= 3 else 1
    return tuple(v for v in itertools.product(range(-k, k + 1), repeat=n) if any(v) and math.gcd(*v) == 1)
