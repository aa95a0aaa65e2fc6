"""Exact erosion A (-) r of one constraint, with r symbolic (Def 3.2 as corrected by E7).

`erode` returns closed constraints `e(x, r) >= 0` whose conjunction is exactly
{ x : the closed ball B_r(x) lies inside the constraint's set }, or the reason it cannot.
Keeping r symbolic lets one formula serve three purposes: the robust region (r = w(dt + L_reg)),
the worst-case horizon from a reset point (the first r at which the point leaves the eroded
set is its distance to the complement) and the sampled horizon (erosion composes: eroding by
a then by b is eroding by a + b in a normed space).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from .norms import Norm
from .shapes import Ellipsoid, Halfspace, Other, Shape


@dataclass(frozen=True, slots=True)
class Erosion:
    """The eroded constraint: every expression >= 0. `method` names the exact rule used."""

    constraints: tuple[sympy.Expr, ...]
    method: str


@dataclass(frozen=True, slots=True)
class NotExact:
    """No exact rule applies; the SOS path under-approximates such sets."""

    reason: str


def erode(shape: Shape, norm: Norm, symbols: tuple[sympy.Symbol, ...], r: sympy.Expr) -> Erosion | NotExact:
    if isinstance(shape, Other):
        return NotExact(f"{shape.reason}: needs SOS under-approximation")
    if isinstance(shape, Halfspace):
        value = sum((a * x for a, x in zip(shape.normal, symbols)), shape.offset)
        return Erosion((value - r * norm.dual(shape.normal),), f"halfspace, face moved by r*|a|_* ({norm.kind})")
    return _erode_ellipsoid(shape, norm, symbols, r)


def _erode_ellipsoid(shape: Ellipsoid, norm: Norm, symbols: tuple[sympy.Symbol, ...], r: sympy.Expr) -> Erosion | NotExact:
    offset = tuple(x - c for x, c in zip(symbols, shape.center))
    matches = norm.is_quadratic and _proportional(shape.matrix, norm.matrix)
    if matches:
        # the norm's own ball: |x - c|_M <= rho erodes to |x - c|_M <= rho - r (and the reverse
        # for a complement), with |.|_M = sqrt(k) |.|_norm for the proportionality constant k
        k = shape.matrix[0, 0] / norm.matrix[0, 0]
        rho = sympy.sqrt(shape.radius_squared)
        scaled = sympy.sqrt(k) * r
        q = norm.quadratic(offset) * k
        if shape.inside:
            return Erosion((rho - scaled, (rho - scaled) ** 2 - q), "ball of the norm, radius shrunk by r")
        return Erosion((q - (rho + scaled) ** 2,), "ball complement of the norm, radius grown by r")
    vertices = norm.unit_ball_vertices()
    if shape.inside and vertices is not None and _proportional(shape.matrix, sympy.eye(len(symbols))):
        # a convex set holds a polytope iff it holds its vertices
        k = shape.matrix[0, 0]
        constraints = []
        for vertex in vertices:
            moved = tuple(o + v * r for o, v in zip(offset, vertex))
            constraints.append(shape.radius_squared - k * sum(m**2 for m in moved))
        return Erosion(tuple(constraints), f"euclidean ball, every vertex of the {norm.kind}-ball inside")
    what = "ellipsoid" if shape.inside else "ellipsoid complement"
    return NotExact(f"an {what} under the {norm.kind} norm has no exact erosion rule: needs SOS under-approximation")


def _proportional(a: sympy.Matrix, b: sympy.Matrix) -> bool:
    if a.shape != b.shape or b[0, 0] == 0:
        return False
    k = a[0, 0] / b[0, 0]
    return all(sympy.simplify(a[i, j] - k * b[i, j]) == 0 for i in range(a.shape[0]) for j in range(a.shape[1]))
