"""The worst reset of a reset set (Def 3.4 over every reset), by two closed arguments.

- A **bounded polytope** (every constraint of the set linear): the distance from x to the
  complement of a convex set K, sup{t : x + t B inside K}, is concave in x on K, so its least
  value over the polytope is at a vertex; and so is the distance to the complement of the
  convex share. Only constraints whose set is convex use it (a halfspace, a slab, a ball, the
  vertex rule's ball): the complement of a ball is not convex and its distance is not concave.
  The vertices are the solutions of every n independent faces that satisfy the rest, exactly;
  the polytope is bounded iff its recession cone {u : a_j.u >= 0} has no extreme ray (a ray
  is tight on n - 1 independent faces, its direction their null space, either way along it).
- A **ball of the norm** B(c, rho) (euclidean, weighted): every distance to a set is
  1-Lipschitz in the norm, and from the point c + rho v, v the unit direction towards the
  nearest point of the complement, it is exactly d(c) - rho; so the worst reset is at d(c) - rho,
  for any constraint whose distance from the point c is exact.

Every number is exact (Fraction or `Surd`); a reset set of any other form gets no worst reset.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import replace
from fractions import Fraction

from .modulus import smallest
from .poly import Poly, evaluate
from .reader import Spec
from .rules import Share, combination
from .shapes import BALL, HALFSPACE, SOS, VERTEX, Slab, ball, exactly, linear, matrix, rule
from .surd import Surd, compare

Point = tuple[Fraction, ...]


def _ray(rows: list[list[Fraction]], n: int) -> list[Fraction] | None:
    """A non-zero u with a.u = 0 for the n - 1 rows: u_i = 1 and the rest solved exactly, for the
    first i where that system is independent (None: the rows are dependent, no extreme ray)."""
    for i in range(n):
        rest = combination([[r[j] for r in rows] for j in range(n) if j != i], [-r[i] for r in rows])
        if rest is not None:
            return rest[:i] + [Fraction(1)] + rest[i:]
    return None


def corners(spec: Spec) -> list[Point] | None:
    """The vertices of a reset set of linear constraints when it is a non-empty bounded polytope
    (None otherwise)."""
    n = len(spec.coordinates)
    rows = [linear(p, n) for p in spec.reset_set or ()]
    faces = [f for f in rows if f is not None]
    if not faces or len(faces) < len(rows):
        return None
    normals = [a for a, _ in faces]
    for subset in itertools.combinations(normals, n - 1):
        u = _ray(list(subset), n)
        if u is not None and any(all(sum(s * x * y for x, y in zip(a, u)) >= 0 for a in normals) for s in (1, -1)):
            return None  # an extreme ray of the recession cone: unbounded
    out = set()
    for tight in itertools.combinations(faces, n):
        x = combination([[a[i] for a, _ in tight] for i in range(n)], [-c for _, c in tight])
        if x is not None and all(sum(p * q for p, q in zip(a, x)) + c >= 0 for a, c in faces):
            out.add(tuple(x))
    return sorted(out) or None


def convex(g: Poly, spec: Spec) -> bool:
    """Is {g >= 0} convex by its shape (a halfspace, a slab, a ball of the norm or under the vertex rule)?"""
    kind, shape = rule(g, spec)
    return (
        kind == HALFSPACE
        or (isinstance(shape, Slab) and shape.inside)
        or (kind in (BALL, VERTEX) and isinstance(shape, tuple) and shape[0])
    )


def norm_ball(spec: Spec) -> tuple[Point, Fraction | Surd] | None:
    """(c, rho) when the reset set is one ball of the space's quadratic norm."""
    if spec.norm not in ("euclidean", "weighted") or not spec.reset_set or len(spec.reset_set) != 1:
        return None
    shape = ball(spec.reset_set[0], len(spec.coordinates), matrix(spec))
    return (tuple(shape[1]), Surd.sqrt(shape[2]).exact()) if shape is not None and shape[0] else None


def _low(values: list[Fraction | Surd | None]) -> Fraction | Surd | None:
    known = [v for v in values if v is not None]
    return None if len(known) < len(values) else smallest(known)


def worst(shares: list[Share | None], build: Callable[[int, Spec], Share | None], spec: Spec) -> list[Share | None]:
    """Each share with the distances of its worst reset; `build(k, point_spec)` is share k again
    for the spec whose reset is that one point (a vertex, or the ball's centre). The ball rule
    needs paths that stay in the space, so not with a domain."""
    if spec.reset is not None or not spec.reset_set:
        return shares
    disk, points = None if spec.domain else norm_ball(spec), corners(spec)
    out: list[Share | None] = []
    for k, s in enumerate(shares):
        if s is None or s.never or s.rule == SOS:
            out.append(s)
        elif disk is not None:
            p = build(k, replace(spec, reset=disk[0], reset_set=None))
            less: Callable[[Fraction | Surd | None], Fraction | Surd | None] = (  # noqa: E731
                lambda d: None if d is None else exactly(lambda: d - disk[1])
            )
            out.append(
                replace(
                    s,
                    distance=less(None if p is None else p.distance),
                    robust_distance=less(None if p is None else p.robust_distance),
                )
            )
        elif points is not None and convex(spec.constraints[k].g, spec):
            at = [build(k, replace(spec, reset=v, reset_set=None)) for v in points]
            out.append(
                replace(
                    s,
                    distance=_low([None if p is None else p.distance for p in at]),
                    robust_distance=_low([None if p is None else p.robust_distance for p in at]),
                )
            )
        else:
            out.append(s)
    return out


def outside(spec: Spec, region: list[tuple[Poly, str]]) -> Point | None:
    """A vertex of a polytope reset set where an exact share is not positive: a reset that is
    not in the robust region's interior (Axiom 1 fails there)."""
    for v in corners(spec) or []:
        if any(how != SOS and compare(evaluate(p, v), 0) <= 0 for p, how in region):
            return v
    return None
