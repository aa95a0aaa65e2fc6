"""Exact erosion A (-) r of one constraint, with r symbolic (Def 3.2 as corrected by E7).

`erode` returns closed constraints `e(x, r) >= 0` whose conjunction is exactly
{ x : the closed ball B_r(x) lies inside the constraint's set }, or the reason it cannot.
Keeping r symbolic lets one formula serve three purposes: the robust region (r = w(dt + L_reg)),
the worst-case horizon from a reset point (the first r at which the point leaves the eroded
set is its distance to the complement) and the sampled horizon (erosion composes: eroding by
a then by b is eroding by a + b in a normed space).

Inside a domain D (interior and boundary are relative to the space: docs/theory.md) the erosion of a
halfspace {g >= 0} is {x in D : every y in D with |y - x| <= r has g(y) >= 0}, i.e.
dist(x, D n {g <= 0}) >= r; `erode_in_domain` computes it exactly where it can (see there)
and otherwise keeps the R^n erosion, a sound under-approximation marked `exact=False`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import overload

import sympy

from .norms import Norm, Quadratic
from .shapes import Cylinder, Ellipsoid, Halfspace, Other, Shape, Slab


@dataclass(frozen=True, slots=True)
class Erosion:
    """The eroded constraint: every expression >= 0. `method` names the exact rule used."""

    constraints: tuple[sympy.Expr, ...]
    method: str
    exact: bool = True  # False: a sound under-approximation of the erosion relative to the domain


@dataclass(frozen=True, slots=True)
class NotExact:
    """No exact rule applies; the SOS path under-approximates such sets."""

    reason: str


@overload
def erode(shape: Halfspace, norm: Norm, symbols: tuple[sympy.Symbol, ...], r: sympy.Expr) -> Erosion: ...
@overload
def erode(shape: Shape, norm: Norm, symbols: tuple[sympy.Symbol, ...], r: sympy.Expr) -> Erosion | NotExact: ...
def erode(shape: Shape, norm: Norm, symbols: tuple[sympy.Symbol, ...], r: sympy.Expr) -> Erosion | NotExact:
    """A halfspace always has its exact rule (the overload says so, for a slab's faces)."""
    if isinstance(shape, Other):
        return NotExact(f"{shape.reason}: needs SOS under-approximation")
    if isinstance(shape, Cylinder):
        # the ball B_r(x) projects onto the coordinates read as the ball of the quotient norm
        # (|v|_S = min{|u| : u_S = v}, attained), so B_r(x) lies in the cylinder iff that ball
        # around x_S lies in the base: the base's own rule under the quotient norm
        base = erode(shape.base, norm.quotient(shape.read), tuple(symbols[i] for i in shape.read), r)
        if isinstance(base, NotExact):
            return base
        return Erosion(base.constraints, base.method + " in the coordinates it reads (the quotient norm)")
    if isinstance(shape, Halfspace):
        value = sum((a * x for a, x in zip(shape.normal, symbols)), shape.offset)
        return Erosion((value - r * norm.dual(shape.normal),), f"halfspace, face moved by r*|a|_* ({norm.kind})")
    if isinstance(shape, Slab) and shape.inside:
        faces = [erode(face, norm, symbols, r) for face in shape.faces]
        return Erosion(
            tuple(c for f in faces for c in f.constraints),
            f"slab (a quadric that factors), each face moved by r*|a|_* ({norm.kind})",
        )
    if isinstance(shape, Slab):
        # B_r(x) projects onto the normal as [t - r|a|_*, t + r|a|_*] (the support function), so
        # it misses the open slab t1 < t < t2 iff t + r|a|_* <= t1 or t - r|a|_* >= t2
        grown = [
            sum((a * x for a, x in zip(face.normal, symbols)), face.offset) + r * norm.dual(face.normal) for face in shape.faces
        ]
        return Erosion(
            (-grown[0] * grown[1],),
            f"slab complement (a quadric that factors), the gap grown by r*|a|_* on each side ({norm.kind})",
        )
    return _erode_ellipsoid(shape, norm, symbols, r)


Row = tuple[tuple[sympy.Expr, ...], sympy.Expr]  # normal . x + offset >= 0


@overload
def erode_in_domain(
    shape: Halfspace, norm: Norm, symbols: tuple[sympy.Symbol, ...], r: sympy.Expr, domain: tuple[Row, ...]
) -> Erosion: ...
@overload
def erode_in_domain(
    shape: Shape, norm: Norm, symbols: tuple[sympy.Symbol, ...], r: sympy.Expr, domain: tuple[Row, ...]
) -> Erosion | NotExact: ...
def erode_in_domain(
    shape: Shape, norm: Norm, symbols: tuple[sympy.Symbol, ...], r: sympy.Expr, domain: tuple[Row, ...]
) -> Erosion | NotExact:
    """The erosion relative to the polyhedral domain D (rational rows; the semantics of docs/theory.md).

    For a halfspace g = a.x + b >= 0, with P = D n {g <= 0}:
      - D n {g < 0} empty: the certificate can never violate g inside the space, nothing
        erodes (no constraint);
      - a unit vector u with a.u = -|a|_* (the face's nearest direction) that D recedes along
        (d_j . u >= 0 for every domain row): from x in D the path x + t u stays in D and meets
        {g = 0} at distance g(x)/|a|_*, so the R^n rule g - r |a|_* >= 0 is exact;
      - in 2-D under a quadratic norm, F = D n {g = 0} is a segment or ray p0 + t w, t in
        [t_lo, t_hi], of the line {g = 0}; for x in D with g(x) >= 0 the nearest point of P lies
        on F (the segment from x to P crosses F inside the convex D), and |x - (p0 + t w)|^2 =
        dist(x, line)^2 + (t - t(x))^2 |w|^2 (M-orthogonal parts, t(x) the projection's
        parameter). So dist(x, P) >= r iff g - r|a|_* >= 0, or t(x) <= t_lo and |x - v_lo| >= r
        (the end v_lo is nearest), or t(x) >= t_hi and |x - v_hi| >= r: one Max/Min constraint.
    Anything else keeps the R^n erosion, sound but smaller: `exact=False`, so nothing is refuted
    from it.
    """
    free = erode(shape, norm, symbols, r)
    if domain and isinstance(shape, Slab) and shape.inside:  # each face relative to the domain; exact when both are
        faces = [erode_in_domain(face, norm, symbols, r, domain) for face in shape.faces]
        return Erosion(
            tuple(c for f in faces for c in f.constraints),
            "; ".join(f"face {i}: {f.method}" for i, f in enumerate(faces)),
            all(f.exact for f in faces),
        )
    if not domain or isinstance(free, NotExact):
        return free
    if not isinstance(shape, Halfspace):  # a curved constraint (or a slab's complement) cut by the domain
        return Erosion(
            free.constraints, free.method + "; the R^n erosion, smaller than the one relative to the domain", exact=False
        )
    from ..quantities.horizon import linear_program

    status, low = linear_program(shape.normal, list(domain))
    if status == "infeasible" or (status == "optimal" and low + shape.offset >= 0):
        return Erosion((), "never violated inside the domain: nothing to erode")
    if _recedes(norm, shape.normal, domain):
        return Erosion(free.constraints, free.method + "; exact in the domain (it recedes along the face's normal)")
    if len(symbols) == 2 and isinstance(norm, Quadratic):
        relative = _planar_relative(shape, norm, symbols, r, domain)
        if relative is not None:
            return Erosion(
                (relative,), "halfspace cut by the domain: face moved by r*|a|_*, and r around the face's ends in the domain"
            )
    return Erosion(free.constraints, free.method + "; the R^n erosion, smaller than the one relative to the domain", exact=False)


def _recedes(norm: Norm, a: tuple[sympy.Expr, ...], domain: tuple[Row, ...]) -> bool:
    """Whether some nearest direction u of the face (a.u = -|a|_* |u|) is a recession direction of D."""
    candidates = [tuple(-v for v in u) for u in norm.dual_points(a)]
    return any(all(sympy.expand(sum(d * u for d, u in zip(normal, c))) >= 0 for normal, _ in domain) for c in candidates)


def _planar_relative(
    shape: Halfspace, norm: Quadratic, symbols: tuple[sympy.Symbol, ...], r: sympy.Expr, domain: tuple[Row, ...]
) -> sympy.Expr | None:
    m = norm.matrix
    a = sympy.Matrix(shape.normal)
    x = sympy.Matrix(symbols)
    g = (a.T * x)[0, 0] + shape.offset
    w = sympy.Matrix([-a[1], a[0]])
    p0 = -shape.offset * a / (a.T * a)[0, 0]
    steep = m.inv() * a
    dual = (a.T * steep)[0, 0]
    projection = x - g / dual * steep
    t_of_x = sympy.expand((w.T * m * (projection - p0))[0, 0] / (w.T * m * w)[0, 0])
    lows, highs = [], []
    for normal, offset in domain:
        d = sympy.Matrix(normal)
        slope, rest = (d.T * w)[0, 0], (d.T * p0)[0, 0] + offset
        if slope > 0:
            lows.append(-rest / slope)
        elif slope < 0:
            highs.append(-rest / slope)
        elif rest < 0:
            return None  # the line misses the domain
    options = [g - r * sympy.sqrt(dual)]
    for ends, sign in ((lows, 1), (highs, -1)):
        if ends:
            t_end = max(ends) if sign == 1 else min(ends)
            v = p0 + t_end * w
            options.append(sympy.Min(sign * (t_end - t_of_x), g, sympy.expand(norm.quadratic(tuple(x - v))) - r**2))
    if lows and highs and max(lows) > min(highs):
        return None
    return sympy.Max(*options) if len(options) > 1 else options[0]


def _erode_ellipsoid(shape: Ellipsoid, norm: Norm, symbols: tuple[sympy.Symbol, ...], r: sympy.Expr) -> Erosion | NotExact:
    offset = tuple(x - c for x, c in zip(symbols, shape.center))
    if isinstance(norm, Quadratic) and proportional(shape.matrix, norm.matrix):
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
    if shape.inside and vertices is not None and proportional(shape.matrix, sympy.eye(len(symbols))):
        # a convex set holds a polytope iff it holds its vertices
        k = shape.matrix[0, 0]
        constraints = []
        for vertex in vertices:
            moved = tuple(o + v * r for o, v in zip(offset, vertex))
            constraints.append(shape.radius_squared - k * sum(m**2 for m in moved))
        return Erosion(tuple(constraints), f"euclidean ball, every vertex of the {norm.kind}-ball inside")
    what = "ellipsoid" if shape.inside else "ellipsoid complement"
    return NotExact(f"an {what} under the {norm.kind} norm has no exact erosion rule: needs SOS under-approximation")


def norm_ball(shape: Shape, norm: Norm) -> tuple[tuple[sympy.Expr, ...], sympy.Expr] | None:
    """(centre, R) when the shape is a ball of the quadratic norm |x - c| <= R or its complement
    |x - c| >= R (k N(x - c) against rho^2, N the norm's square, so R = rho / sqrt(k)); None for
    any other shape or norm."""
    if not (isinstance(norm, Quadratic) and isinstance(shape, Ellipsoid) and proportional(shape.matrix, norm.matrix)):
        return None
    k = shape.matrix[0, 0] / norm.matrix[0, 0]
    return shape.center, sympy.sqrt(shape.radius_squared / k)


def proportional(a: sympy.Matrix, b: sympy.Matrix) -> bool:
    if a.shape != b.shape or b[0, 0] == 0:
        return False
    k = a[0, 0] / b[0, 0]
    return all(sympy.simplify(a[i, j] - k * b[i, j]) == 0 for i in range(a.shape[0]) for j in range(a.shape[1]))
