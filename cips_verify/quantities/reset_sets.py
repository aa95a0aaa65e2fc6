"""Horizons from a reset SET for the exact shapes: the worst reset decides.

With a reset set S every point of S may be the state a regeneration leaves, so each horizon is
the minimum over S of the point's horizon (Def 3.4 taken over the set): tau*(S) = min over x in
S of tau*(x), and the same for the exit from the robust region behind tau_dt. Where S is a
polyhedron (every reset constraint linear) the minimum is exact:

  - a constraint whose erosion is linear in x (a halfspace g = a.x + b, both faces of a slab):
    the eroded slack is g(x) - r|a|_*, so the worst reset is the one of least g, an exact linear
    program over S (`horizon.linear_program`); unbounded below means a reset outside A (0);
  - a ball of the norm, or any ellipsoid with a vertex rule (concave eroded constraints): a
    concave function attains its minimum over a polytope at a vertex, so the worst reset is a
    vertex of S, each vertex's horizon exact as for a point (an unbounded S is not inside a
    bounded ball: some reset is outside A, horizon 0);
  - the complement of a ball of the space's quadratic norm: the worst reset is the one nearest
    the centre, min over S of |x - c|, a quadratic program solved exactly by active sets
    (`horizon.polyhedron_distance`);
  - the complement of a slab t1 < a.x < t2: two linear programs give the interval a.x(S), and
    the worst reset is its end nearest the slab (S convex lies on one side or meets it).

A reset set that is one ball B(c', rho) of the space's quadratic norm has closed forms instead
(`_from_ball`): a linear erosion's least value over it is normal . c' - rho |normal|_*, and
against the norm's ball or its complement the worst reset is the farthest or nearest point of
B(c', rho) from the centre, at |c - c'| +- rho.

On the line (one coordinate) any reset set of polynomial constraints is a finite union of
closed intervals with exact algebraic ends (`line_components`, from the constraints' real
roots). Where each interval lies inside the interior of a piece, the distance from x to the
points of the space outside the piece is min(x - a', b' - x) for the fixed nearest points a', b'
on either side: concave on the interval, so its least value, and with it every horizon, is at
an end (`line_ends`); the caller takes each end's horizon as a reset point's.

Inside a polyhedral domain a polyhedral S against a flat piece (a halfspace, a slab's faces)
has its worst reset at the least distance from S to the domain's points outside a face
(`polyhedra_distance`; the caller, quantities.derive, measures it as for a point).

Everything else raises `InexactDistance` with the reason (a non-linear reset constraint above
1-D, an ellipsoid without a rule, a curved piece inside a domain, irrational LP data); the caller
reports the horizon unknown. The numbers here are the quantities the obligations then prove with
the reset a free point of S.
"""

from __future__ import annotations

import itertools

import sympy

from .horizon import (
    INFINITE,
    PRECISION,
    Crossing,
    InexactDistance,
    Row,
    exact_sign,
    first_crossing,
    linear_program,
    polyhedron_distance,
    vertices,
)
from ..model import Model, Piece
from ..model.erosion import norm_ball
from ..model.logic import conjunction
from ..model.norms import Quadratic
from ..model.shapes import Cylinder, Ellipsoid, Slab, classify
from ..spec.types import S


def reset_rows(model: Model) -> list[Row]:
    """The reset set as rows normal . x + offset >= 0 (an equality as two rows); raises when a
    constraint is not linear, since only a polyhedral set has an exact worst reset here."""
    rows: list[Row] = []
    for c in model.reset_set:
        poly = sympy.Poly(c.expr, *model.symbols)
        if poly.total_degree() > 1:
            raise InexactDistance(f"the reset constraint '{c.text}' is not linear, so the worst reset is not computed exactly")
        row = (tuple(poly.coeff_monomial(x) for x in model.symbols), poly.coeff_monomial(1))
        rows.append(row)
        if c.relation == "==":
            rows.append((tuple(-a for a in row[0]), -row[1]))
    return rows


def polyhedral(model: Model) -> bool:
    """Every reset constraint is linear (the set is a polyhedron)."""
    return all(sympy.Poly(c.expr, *model.symbols).total_degree() <= 1 for c in model.reset_set)


def membership(model: Model) -> sympy.Boolean:
    """x in S as a formula over the coordinates: the horizon queries start from a free point of
    the set, so a model of one is a pair (a reset in S, a drift from it)."""
    return conjunction(*[c.expr >= 0 if c.relation == ">=" else sympy.Eq(c.expr, 0) for c in model.reset_set])


def exit_time(model: Model, piece: Piece, offset: sympy.Expr) -> Crossing:
    """min over x in S of inf{s : B(x, offset + w(s)) leaves piece}: with offset 0 the worst
    reset's exit time from the constraint, with offset r_i its exit from the robust region.

    A reset strictly outside the robust region already (offset > 0) is refused rather than
    given horizon 0: tau_dt would then be the reset's own sample, which regeneration.axiom
    decides with its own witness."""
    ball = reset_ball(model)
    if ball is not None:
        return _earliest(_from_ball(model, piece, ball, offset + piece.modulus(S)))
    rows = reset_rows(model)
    if linear_program((0,) * len(model.symbols), rows)[0] == "infeasible":
        raise InexactDistance("the reset set is empty")
    eroded = piece.eroded(offset + piece.modulus(S))
    if eroded is None:
        raise InexactDistance(f"'{piece.constraint.text}' has no exact erosion rule")
    parts = [_linear_part(model, e) for e in eroded]
    linear = [part for part in parts if part is not None]
    if len(linear) == len(parts):
        slacks = [_least(rows, normal) + rest for normal, rest in linear]
    elif _concave(piece):
        slacks = _at_vertices(model, rows, eroded)
    elif isinstance(piece.shape, Ellipsoid) and isinstance(model.norm, Quadratic) and len(eroded) == 1:
        slacks = [_outside_ball(model.norm, piece.shape, rows, offset + piece.modulus(S))]
    elif isinstance(piece.shape, Slab):
        slacks = [_outside_slab(model, piece.shape, rows, offset + piece.modulus(S))]
    else:
        raise InexactDistance(
            f"the worst reset of the set for '{piece.constraint.text}' (a shape without a convex rule) is not computed exactly"
        )
    found = _earliest(slacks)
    if offset != 0 and found.exact == 0 and any(f == -sympy.oo or exact_sign(sympy.expand(f.subs(S, 0))) < 0 for f in slacks):
        raise InexactDistance("a point of the reset set is outside the robust region (see regeneration.axiom)")
    return found


def polyhedra_distance(norm, first: list[Row], second: list[Row]) -> sympy.Expr:
    """min |x - y| over x in the polytope `first` and y in the polyhedron `second`, exactly
    (`sympy.oo` when `second` is empty; `first` is non-empty and bounded, a reset set).

      - they meet (one linear program): 0;
      - a polyhedral norm (max, sum): a linear program over (x, y, t), t the bounds on
        |y_i - x_i| as in `horizon.polyhedron_distance`;
      - a quadratic norm in 1-D or 2-D: some nearest pair has a vertex of one of the two sets
        (a pair interior to two edges has parallel edges, and sliding along them keeps the
        distance until the bounded one's edge ends), so the answer is the least point-to-
        polyhedron distance from the vertices of each to the other (`polyhedron_distance`).
    Anything else raises `InexactDistance`."""
    n = norm.dimension
    if linear_program((0,) * n, [*first, *second])[0] != "infeasible":
        return sympy.Integer(0)
    if linear_program((0,) * n, second)[0] == "infeasible":
        return sympy.oo
    epigraph = norm.linear_epigraph()
    if epigraph is not None:
        width = max(epigraph) + 1
        rows: list[Row] = [(tuple(a) + (0,) * (n + width), b) for a, b in first]
        rows += [((0,) * n + tuple(a) + (0,) * width, b) for a, b in second]
        for i in range(n):
            for sign in (1, -1):  # t_j - sign * (y_i - x_i) >= 0
                normal = [0] * (2 * n + width)
                normal[i], normal[n + i], normal[2 * n + epigraph[i]] = sign, -sign, 1
                rows.append((tuple(normal), 0))
        return linear_program((0,) * (2 * n) + (1,) * width, rows)[1]
    if n > 2:
        raise InexactDistance(
            f"the distance from a reset set to a polyhedron under the {norm.kind} norm in {n}-D is not computed exactly"
        )
    candidates = [polyhedron_distance(norm, v, second) for v in vertices(first, n)]
    candidates += [polyhedron_distance(norm, w, first) for w in vertices(second, n)]
    if not candidates:  # two sets without vertices (strips, half-planes): no pair is known to be nearest
        raise InexactDistance("neither the reset set nor the points outside the piece have a vertex")
    return min(candidates, key=lambda d: sympy.N(d, 60))


def require_inside_domain(model: Model, domain: list[Row]) -> None:
    """The polyhedral reset set is non-empty and inside the domain (else the horizon is refused:
    regeneration.axiom decides a reset outside the space with its own witness)."""
    rows = reset_rows(model)
    if linear_program((0,) * len(model.symbols), rows)[0] == "infeasible":
        raise InexactDistance("the reset set is empty")
    if any(_least(rows, normal) + rest < 0 for normal, rest in domain):
        raise InexactDistance("a point of the reset set is outside the space's domain (see regeneration.axiom)")


def reset_ball(model: Model) -> tuple[tuple[sympy.Expr, ...], sympy.Expr] | None:
    """(centre, radius) when the reset set is one closed ball of the space's quadratic norm,
    |x - c| <= rho (one constraint k (rho'^2 - N(x - c)) >= 0 with the norm's own matrix up to
    the factor k, so rho = rho' / sqrt(k)); None for any other set."""
    if len(model.reset_set) != 1 or model.reset_set[0].relation != ">=" or not model.norm.is_quadratic:
        return None
    shape = classify(model.reset_set[0].expr, model.symbols)
    return norm_ball(shape, model.norm) if isinstance(shape, Ellipsoid) and shape.inside else None


def _from_ball(
    model: Model, piece: Piece, ball: tuple[tuple[sympy.Expr, ...], sympy.Expr], radius: sympy.Expr
) -> list[sympy.Expr]:
    """The slacks of the worst reset of the ball B(c', rho) against piece (-) radius, exactly:
      - a linear erosion normal . x + rest: its least value over the ball, normal . c' - rho |normal|_*
        (Hoelder's equality case: the ball reaches that far along the dual point);
      - the norm's ball |x - c| <= R: the farthest reset is at |c - c'| + rho from c, so the
        slack is R - |c - c'| - rho - radius;
      - its complement |x - c| >= R: the nearest reset is at max(0, |c - c'| - rho), slack
        |c - c'| - rho - R - radius when the ball leaves out c, else a reset is inside the
        excluded ball (-oo).
    Distances are in the norm (a shape k N(x - c) has radius R = sqrt(radius^2 / k))."""
    centre, rho = ball
    eroded = piece.eroded(radius)
    if eroded is None:
        raise InexactDistance(f"'{piece.constraint.text}' has no exact erosion rule")
    parts = [_linear_part(model, e) for e in eroded]
    linear = [part for part in parts if part is not None]
    if len(linear) == len(parts):
        return [
            sympy.expand(sum(a * c for a, c in zip(normal, centre)) + rest - rho * model.norm.dual(normal))
            for normal, rest in linear
        ]
    shape = piece.shape
    own = norm_ball(shape, model.norm) if isinstance(shape, Ellipsoid) else None  # None for any other shape
    if not isinstance(shape, Ellipsoid) or own is None:
        raise InexactDistance(
            f"the worst reset of the ball for '{piece.constraint.text}' (not a ball of the norm or a "
            "halfspace) is not computed exactly"
        )
    at, big = own
    apart = model.norm.value(tuple(a - b for a, b in zip(at, centre)))
    if shape.inside:
        return [sympy.expand(big - apart - rho - radius)]
    if exact_sign(sympy.expand(apart - rho)) < 0:
        return [-sympy.oo]
    return [sympy.expand(apart - rho - big - radius)]


def _linear_part(model: Model, e: sympy.Expr) -> tuple[tuple[sympy.Expr, ...], sympy.Expr] | None:
    """e = normal . x + rest(s) with a constant normal, or None when e is not of that form."""
    if not e.is_polynomial(*model.symbols):
        return None
    poly = sympy.Poly(e, *model.symbols)
    normal = tuple(poly.coeff_monomial(x) for x in model.symbols)
    if poly.total_degree() > 1 or any(a.has(S) for a in normal):
        return None
    return normal, poly.coeff_monomial(1)


def _least(rows: list[Row], normal: tuple[sympy.Expr, ...]) -> sympy.Expr:
    """min over S of normal . x, exactly; -oo when S is unbounded in that direction."""
    status, value = linear_program(normal, rows)
    return -sympy.oo if status == "unbounded" else value


def _concave(piece: Piece) -> bool:
    """The shapes whose eroded constraints are concave in x: a ball or an ellipsoid, inside (its
    rule is (rho - r)^2 - k N(x - c) or, under a polyhedral norm, the moved vertices' slacks),
    and a cylinder over one (the same in the coordinates it reads)."""
    shape = piece.shape.base if isinstance(piece.shape, Cylinder) else piece.shape
    return isinstance(shape, Ellipsoid) and shape.inside


def _at_vertices(model: Model, rows: list[Row], eroded: tuple[sympy.Expr, ...]) -> list[sympy.Expr]:
    """The eroded slacks at every vertex of S (a concave function's minimum over a polytope);
    an unbounded S has points outside any bounded constraint, so its slack is -oo."""
    if not _bounded(rows, len(model.symbols)):
        return [-sympy.oo]
    return [sympy.expand(e.subs(dict(zip(model.symbols, v)))) for v in vertices(rows, len(model.symbols)) for e in eroded]


def _bounded(rows: list[Row], n: int) -> bool:
    return all(
        linear_program(tuple(sign * int(i == j) for j in range(n)), rows)[0] == "optimal" for i in range(n) for sign in (1, -1)
    )


def _outside_ball(norm: Quadratic, shape: Ellipsoid, rows: list[Row], radius: sympy.Expr) -> sympy.Expr:
    """The complement of the norm's ball |x - c| >= rho (k N(x - c) >= rho^2, N the norm's
    square): the worst reset is the nearest to c, so the slack is dist(c, S) - (rho + radius)
    measured in |.|_M = sqrt(k) |.| (the erosion rule's own scale)."""
    k = shape.matrix[0, 0] / norm.matrix[0, 0]
    nearest = polyhedron_distance(norm, shape.center, rows)
    return sympy.expand(sympy.sqrt(k) * nearest - sympy.sqrt(shape.radius_squared) - sympy.sqrt(k) * radius)


def _outside_slab(model: Model, shape: Slab, rows: list[Row], radius: sympy.Expr) -> sympy.Expr:
    """The closed complement of the open slab t1 < a.x < t2: the convex S has the interval
    [t_lo, t_hi] of a.x; entirely below (t_hi <= t1) its worst reset is the one of t_hi, with the
    gap t1 - t_hi to the open slab, entirely above its worst is t_lo, with t_lo - t2; otherwise S
    meets the open slab, a reset outside A (slack -oo). The face moves by r|a|_* (Hoelder)."""
    low, high = shape.faces  # a.x - t1 >= 0 and t2 - a.x >= 0
    size = model.norm.dual(low.normal)
    t_lo, t_hi = _least(rows, low.normal), -_least(rows, high.normal)
    t1, t2 = -low.offset, high.offset
    for gap in (t1 - t_hi, t_lo - t2):
        if gap.is_finite and exact_sign(gap) >= 0:
            return sympy.expand(gap - radius * size)
    return -sympy.oo


def _earliest(slacks: list[sympy.Expr]) -> Crossing:
    """The first s at which one slack is negative (a -oo slack is negative at once)."""
    if any(f == -sympy.oo for f in slacks):
        return Crossing.at(sympy.Integer(0))
    found = [first_crossing(f, S) for f in slacks]
    crossings = [c for c in found if c is not None]
    if len(crossings) < len(found):
        raise InexactDistance("the worst reset's exit is outside the exact class (polynomials, sqrt(s), max, min, abs)")
    finite = [c for c in crossings if not c.infinite]
    return min(finite, key=Crossing.order) if finite else INFINITE


Interval = tuple[sympy.Expr, sympy.Expr]  # [lo, hi], ends exact (algebraic) or -oo / oo


def line_components(model: Model) -> list[Interval]:
    """The reset set on the line as its maximal closed intervals, in order, exactly.

    Between consecutive real roots of the constraints every constraint keeps its sign, read at a
    rational probe; at a root, a constraint vanishes iff the root is one of its own (sympy's
    roots of irreducible factors are canonical, so a shared root is the same object), and any
    other sign is that of a non-zero algebraic number."""
    (x,) = model.symbols
    polys = [sympy.Poly(c.expr, x) for c in model.reset_set]
    if not all(p.domain.is_QQ or p.domain.is_ZZ for p in polys):
        raise InexactDistance("a reset constraint has irrational coefficients")
    own = [set(p.real_roots()) if p.degree() > 0 else set() for p in polys]
    points = sorted(set().union(*own), key=lambda v: v.evalf(PRECISION))

    def member(at: sympy.Expr, on_root: bool) -> bool:
        for c, p, roots in zip(model.reset_set, polys, own):
            sign = 0 if on_root and at in roots else exact_sign(p.as_expr().subs(x, at))
            if sign == 0 and on_root and at not in roots:
                raise InexactDistance(f"the sign of '{c.text}' at {at} is not decided exactly")
            if sign < 0 or (c.relation == "==" and sign != 0):
                return False
        return True

    cells: list[tuple[sympy.Expr, sympy.Expr, bool]] = []  # (lo, hi, in S), points and open gaps alternating
    edges = [-sympy.oo, *points, sympy.oo]
    for left, right in itertools.pairwise(edges):
        cells.append((left, right, member(_probe(left, right), False)))
        if right != sympy.oo:
            cells.append((right, right, member(right, True)))
    out: list[Interval] = []
    for lo, hi, inside in cells:
        if not inside:
            continue
        if out and out[-1][1] == lo:
            out[-1] = (out[-1][0], hi)
        else:
            out.append((lo, hi))
    return out


def _probe(left: sympy.Expr, right: sympy.Expr) -> sympy.Rational:
    """A rational strictly between two consecutive roots (or beyond the outermost)."""
    if left == -sympy.oo and right == sympy.oo:
        return sympy.Integer(0)
    if left == -sympy.oo:
        return sympy.floor(right.evalf(PRECISION)) - 1
    if right == sympy.oo:
        return sympy.ceiling(left.evalf(PRECISION)) + 1
    if left.is_Rational and right.is_Rational:
        return (left + right) / 2
    return sympy.Rational(str(sympy.Float((left.evalf(PRECISION) + right.evalf(PRECISION)) / 2, PRECISION)))


def line_ends(model: Model, piece: Piece) -> list[sympy.Expr] | None:
    """The finite ends of the reset set's intervals (where its worst reset is), or None when
    some interval is not inside the interior of the piece (a reset outside A or on its
    boundary: the horizon is 0). Refused: an empty set, a reset outside the domain."""
    (x,) = model.symbols
    components = line_components(model)
    if not components:
        raise InexactDistance("the reset set is empty")
    g = sympy.Poly(piece.expr, x)
    crossings = g.real_roots() if g.degree() > 0 else []
    ends: list[sympy.Expr] = []
    for lo, hi in components:
        if any(_within(r, lo, hi) for r in crossings):
            return None
        if exact_sign(g.as_expr().subs(x, _probe(lo, hi) if lo != hi else lo)) < 0:
            return None
        for end in (lo, hi):
            # a domain row d = a x + b holds along an unbounded end iff a points that way
            outside = [
                exact_sign(d.subs(x, end)) < 0
                if end.is_finite
                else exact_sign(sympy.Poly(d, x).coeff_monomial(x)) * (1 if end > 0 else -1) < 0
                for d in model.domain
            ]
            if any(outside):
                raise InexactDistance("a point of the reset set is outside the space's domain (see regeneration.axiom)")
            if end.is_finite and end not in ends:
                ends.append(end)
    return ends


def _within(root: sympy.Expr, lo: sympy.Expr, hi: sympy.Expr) -> bool:
    """lo <= root <= hi for exact algebraic numbers (equal ones are the same object)."""
    if root in (lo, hi):
        return True
    value = root.evalf(PRECISION)
    return (lo == -sympy.oo or lo.evalf(PRECISION) < value) and (hi == sympy.oo or value < hi.evalf(PRECISION))
