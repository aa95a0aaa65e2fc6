"""The query shapes the obligations share, built once so every obligation asks the same way.

Two questions cover almost everything the runtime's safety rests on:
  - *escape*: from a point x of some region (the robust region, a claimed threshold), can an
    admissible drift reach y = x + u with |u| <= w(delta), delta <= dt + L_reg, outside one
    admissible constraint? UNSAT for every constraint is inter-sample and latency safety
    (Lem 4.2 with correction E1); a model is a counterexample trace.
  - *reach*: from a fixed point x0 (the reset), can the drift reach outside a set within time t?
    UNSAT at lo and SAT at hi bracket a horizon.
Per constraint, never the whole region at once: erosion distributes over intersection, so one
small query per constraint is exact and scales.

Both questions ask whether a ball of the norm lies in a constraint, and where the constraint
has an exact rule (Hoelder for a halfspace or a slab, the triangle inequality for a ball or
ball complement of the norm, the vertex rule for a convex constraint under a polyhedral norm)
the answer is that rule's premises, compared exactly (`premises`, `argued`): exact evidence
first, the solver only where no rule applies.
"""

from __future__ import annotations

import functools
import itertools
import time
from dataclasses import dataclass

import sympy

from ..quantities import reset_sets
from ..backends.base import Expected, Query
from ..foundation.errors import SolverError
from ..model import Model, Piece
from ..model.logic import conjunction, disjunction
from ..model.model import at_least, below
from ..model.norms import Norm, Quadratic
from ..model.shapes import Cylinder, Ellipsoid, Halfspace, Slab, classify
from ..foundation.numbers import CACHED
from .base import Sent, decided
from .refutation import sign

DELTA = sympy.Symbol("delta", real=True)
# |u|_1 <= r as its 2^n facets up to this dimension: in 2-D, with the UAV's irrational radius
# 0.2475 + 57 sqrt(5)/200, nlsat decides a disk's escape query in 0.16 s with the facets and
# times out (30 s) with the ite form of |u_i| or with auxiliary t_i >= |u_i|; from 3-D none of
# the three decides a ball inside a ball, so more facets would only lengthen the query
FACET_DIMENSION = 2


def displacement(model: Model) -> tuple[sympy.Symbol, ...]:
    return tuple(sympy.Symbol(f"u_{x.name}", real=True) for x in model.symbols)


def shifted(model: Model, base: tuple[sympy.Expr, ...], u: tuple[sympy.Symbol, ...]) -> tuple[sympy.Expr, ...]:
    return tuple(b + d for b, d in zip(base, u))


def in_ball(model: Model, u: tuple[sympy.Symbol, ...], bound: sympy.Expr) -> sympy.Boolean:
    """|u| <= bound in the space's norm; the sum norm's ball as its facets s.u <= bound, s in
    {-1, 1}^n (FACET_DIMENSION), the same set as sum |u_i| <= bound without an ite per term."""
    return _ball(model.norm, u, bound)


@functools.lru_cache(maxsize=CACHED)
def _ball(norm: Norm, u: tuple[sympy.Symbol, ...], bound: sympy.Expr) -> sympy.Boolean:
    """`in_ball`, built once per radius: every constraint's query from the reset at one instant
    carries the same ball (for speed)."""
    if norm.kind != "sum" or len(u) > FACET_DIMENSION:
        return norm.within(u, bound)
    return conjunction(
        *[
            sum((s * c for s, c in zip(signs, u)), sympy.Integer(0)) <= bound
            for signs in itertools.product((-1, 1), repeat=len(u))
        ]
    )


def holds(exprs: tuple[sympy.Expr, ...], symbols, point) -> sympy.Boolean:
    if tuple(point) == tuple(symbols):  # the region itself: nothing to substitute
        return conjunction(*[at_least(e) for e in exprs])
    subs = dict(zip(symbols, point))
    return conjunction(*[at_least(e.subs(subs)) for e in exprs])


def escape(
    model: Model,
    piece: Piece,
    region: tuple[sympy.Expr, ...],
    name: str,
    *,
    clearest: tuple[sympy.Expr, ...] | None = None,
) -> Query:
    """Can drift from a point of `region` leave `piece` before a regeneration lands?

    The statement quantifies over every blind time delta in [0, dt + L_reg] and every drift
    |u| <= w(delta). drift.modulus proves w non-decreasing (Def 3.1(4), correction E3), so the union
    of those balls is the one ball |u| <= w(dt + L_reg) = r_i, and the question is asked in that
    form: with delta free, sqrt(delta) in w made nlsat time out where the equivalent query
    decides at once. delta stays in the query pinned at the full blind time, so a model still
    says when the drift lands outside A (the counterexample's trace reads it).

    With `clearest` (the region's constraints), ask only for x on the region's boundary and a
    full-length drift: the counterexample a person reads most easily.
    """
    x = model.symbols
    u = displacement(model)
    y = shifted(model, x, u)
    radius = model.radius(piece)
    parts = [
        model.in_domain(x),
        *[at_least(e) for e in region],  # flat: the conjunction would flatten a nested And anyway
        model.in_domain(y),
        below(moved(piece.expr, x, y)),
        sympy.Eq(DELTA, model.blind_time),
    ]
    if clearest is None:
        parts.append(in_ball(model, u, radius))
    else:
        parts += [disjunction(*[sympy.Eq(e, 0) for e in clearest]), model.norm.on_sphere(u, radius)]
    return Query(name, conjunction(*parts), "unsat", (*x, *u, DELTA))


def reach(
    model: Model,
    start: tuple[sympy.Expr, ...],
    within: sympy.Expr,
    outside: tuple[sympy.Expr, ...],
    name: str,
    expect: Expected,
    *,
    full: bool = False,
) -> Query:
    """Can the drift from `start` reach, within radius `within`, a point violating `outside`?

    With `full`, only drifts of exactly that length: the clearest counterexample to read.
    """
    u = displacement(model)
    y = shifted(model, start, u)
    formula = conjunction(
        model.norm.on_sphere(u, within) if full else in_ball(model, u, within),
        model.in_domain(y),
        disjunction(*[below(moved(e, model.symbols, y)) for e in outside]),
    )
    formula, roots = rooted(formula)
    return Query(name, formula, expect, (*u, *roots))


def rooted(formula: sympy.Boolean) -> tuple[sympy.Boolean, tuple[sympy.Symbol, ...]]:
    """The formula with every root of degree above 2 (b^(p/q), a fourth root in a modulus such
    as h^(1/4) at a time, or in the radius it gives) as a power of a fresh k >= 0 with
    k^q = b: the same statement in polynomials, which the solver decides (it has no such root;
    square roots it takes as they are). A root of a number b < 0 is not real, and no such k
    exists: the statement has no point there, as the original has none."""
    powers = sorted(
        {
            p
            for p in sympy.preorder_traversal(formula)
            if isinstance(p, sympy.Pow) and isinstance(p.exp, sympy.Rational) and p.exp.q > 2 and p.exp.p > 0
        },
        key=sympy.default_sort_key,
    )
    if not powers:
        return formula, ()
    roots: dict[tuple[sympy.Expr, int], sympy.Symbol] = {}
    for p in powers:
        roots.setdefault((p.base, int(p.exp.q)), sympy.Symbol(f"w{len(roots)}", real=True))
    replaced = formula.xreplace({p: roots[(p.base, int(p.exp.q))] ** int(p.exp.p) for p in powers})
    sides = [part for (base, q), k in roots.items() for part in (k >= 0, sympy.Eq(k**q, base))]
    return conjunction(replaced, *sides), tuple(roots.values())


def reset_start(model: Model) -> tuple[tuple[sympy.Expr, ...], tuple[sympy.Symbol, ...], sympy.Boolean]:
    """The reset as a start: the reset point (no free variables, no condition), or a free point
    of the reset set, its coordinates among the query's variables and its constraints conjoined,
    so that a model is a pair (a reset in S, a drift from it)."""
    if model.reset_point is not None:
        return model.reset_point, (), sympy.true
    return model.symbols, model.symbols, reset_sets.membership(model)


def reach_from_reset(
    model: Model, within: sympy.Expr, outside: tuple[sympy.Expr, ...], name: str, expect: Expected, *, full: bool = False
) -> Query:
    """`reach` from the reset point, or from a free point of the reset set (`reset_start`)."""
    start, free, member = reset_start(model)
    found = reach(model, start, within, outside, name, expect, full=full)
    if not free:
        return found
    return Query(found.name, conjunction(member, found.formula), expect, (*free, *found.variables))


@functools.lru_cache(maxsize=CACHED)
def moved(e: sympy.Expr, symbols: tuple[sympy.Symbol, ...], to: tuple[sympy.Expr, ...]) -> sympy.Expr:
    """e at the point `to`: one substitution per constraint and point, however many instants
    and obligations ask from there (the reset's brackets, the trigger, the composition)."""
    return e.xreplace(dict(zip(symbols, to)))


@dataclass(frozen=True, slots=True)
class Premises:
    """Conditions on a centre x, each `>= 0`, under which the closed ball B_r(x) of the space's
    norm lies in {g >= 0}, and the theorem that makes them sufficient (Def 3.2, correction E7)."""

    conditions: tuple[sympy.Expr, ...]
    argument: str


def premises(model: Model, g: sympy.Expr, centre: tuple[sympy.Expr, ...], radius: sympy.Expr) -> Premises | None:
    """The exact rule for `B_radius(centre) inside {g >= 0}`, or None where there is none.

    Read from the polynomial g itself, each shape checked to reproduce g exactly:
      - g = a.x + b: a.u >= -|a|_* |u| (Hoelder, the dual norm), so g(centre) - r|a|_* >= 0;
      - g = k f1 f2 with k > 0 and faces f1, f2 of a slab: the same for each face; with k < 0
        (outside the open slab) the ball's image t(x) +- r|a|_* on the normal must miss the
        open slab: r >= 0 and -(f1(centre) + r|a|_*)(f2(centre) + r|a|_*) >= 0;
      - g = s (rho^2 - k N(x - c)) with N the space's own quadratic norm squared: by the
        triangle inequality |x + u - c| <= |x - c| + |u|, so rho - sqrt(k) r >= 0 and
        (rho - sqrt(k) r)^2 - k N(centre - c) >= 0 (s > 0); for s < 0 (a ball complement)
        |x + u - c| >= |x - c| - |u|, so r >= 0 and k N(centre - c) - (rho + sqrt(k) r)^2 >= 0;
      - g concave (an ellipsoid, s > 0) and a polyhedral norm with unit-ball vertices v_j: the
        ball B_r(centre) is the convex hull of the centre + r v_j, so g(centre + r v_j) >= 0
        for every j (the vertex rule).
    A ball inside R^n is inside the domain too, so the domain never weakens these.

    The rule is read once per norm and constraint (`_rule`, at a symbolic centre and radius)
    and instantiated here: the horizons ask it at several radii per constraint (for speed).
    """
    found = _rule(model.norm, g, model.symbols)
    if found is None:
        return None
    subs = {_RADIUS: radius}
    if tuple(centre) != model.symbols:
        subs.update(zip(model.symbols, centre))
    # one simultaneous pass over each condition's tree: the keys are symbols, so nothing
    # but them is matched (subs' pattern search found the same, at several times the cost)
    return Premises(tuple(c.xreplace(subs) for c in found.conditions), found.argument)


# the radius while a rule is read: a Dummy, equal to no coordinate even one named r, and
# substituted before any condition leaves `premises`
_RADIUS = sympy.Dummy("r", real=True)


@functools.lru_cache(maxsize=CACHED)
def _rule(norm: Norm, g: sympy.Expr, x: tuple[sympy.Symbol, ...]) -> Premises | None:
    """`premises` at the centre x (the coordinates themselves) and the radius `_RADIUS`."""
    radius = _RADIUS
    if not g.is_polynomial(*x):  # a domain-relative erosion (Max/Min of pieces) has no rule here
        return None
    shape = classify(g, x)
    if isinstance(shape, Halfspace):
        if not _same(g, _face(shape, x), x):
            return None
        return Premises((g - radius * _dual(norm, shape.normal),), "Hoelder's inequality (the dual norm)")
    if isinstance(shape, Slab):
        faces = [_face(f, x) for f in shape.faces]
        scale = sympy.cancel(g / (faces[0] * faces[1]))
        if not scale.is_Rational or scale == 0 or (scale > 0) != shape.inside or not _same(g, scale * faces[0] * faces[1], x):
            return None
        moves = [radius * _dual(norm, f.normal) for f in shape.faces]
        if shape.inside:
            return Premises(
                tuple(e - m for e, m in zip(faces, moves)),
                "Hoelder's inequality on both faces of the slab (g is a positive multiple of their product)",
            )
        return Premises(
            (radius, -(faces[0] + moves[0]) * (faces[1] + moves[1])),
            "Hoelder's inequality on the normal: the ball's image is an interval of half-width r|a|_* that "
            "misses the open slab (g is a negative multiple of the faces' product)",
        )
    if isinstance(shape, Cylinder):  # the base's rule in the coordinates read, under the quotient norm
        found = _rule(norm.quotient(shape.read), g, tuple(x[i] for i in shape.read))
        return (
            None
            if found is None
            else Premises(
                found.conditions, f"{found.argument}, in the coordinates it reads (the quotient norm: the ball's shadow there)"
            )
        )
    if not isinstance(shape, Ellipsoid):
        return None
    offset = tuple(s - c for s, c in zip(x, shape.center))
    form = sympy.expand((sympy.Matrix(offset).T * shape.matrix * sympy.Matrix(offset))[0, 0])
    base = shape.radius_squared - form
    scale = sympy.cancel(g / base)
    if not scale.is_Rational or scale == 0 or not _same(g, scale * base, x):
        return None
    if isinstance(norm, Quadratic):
        k = shape.matrix[0, 0] / norm.matrix[0, 0]
        if (shape.matrix - k * norm.matrix).is_zero_matrix and k > 0:
            rho, grown = sympy.sqrt(shape.radius_squared), sympy.sqrt(k) * radius
            gap = k * norm.quadratic(tuple(s - c for s, c in zip(x, shape.center)))
            if scale > 0:
                return Premises((rho - grown, (rho - grown) ** 2 - gap), "the triangle inequality (a ball of the norm)")
            return Premises((radius, gap - (rho + grown) ** 2), "the triangle inequality (a ball complement of the norm)")
    vertices = norm.unit_ball_vertices()
    if scale > 0 and vertices is not None:
        moved = [g.subs({s: s + radius * v for s, v in zip(x, vertex)}, simultaneous=True) for vertex in vertices]
        return Premises(
            tuple(moved), f"the vertex rule (the {norm.kind}-ball is the hull of its {len(vertices)} vertices, A convex)"
        )
    return None


@functools.lru_cache(maxsize=CACHED)
def _dual(norm: Norm, normal: tuple[sympy.Expr, ...]) -> sympy.Expr:
    """|a|_*, once per normal: a constraint and its erosion share it, and so do the facets of
    a 1-D spec (the normals +-1)."""
    return norm.dual(normal)


def _face(face: Halfspace, symbols: tuple[sympy.Symbol, ...]) -> sympy.Expr:
    return sum((a * s for a, s in zip(face.normal, symbols)), face.offset)


def implied(condition: sympy.Expr, region: tuple[sympy.Expr, ...], symbols: tuple[sympy.Symbol, ...]) -> bool:
    """Does every point of {region >= 0} satisfy condition >= 0, by an exact comparison?

    A constant is decided by its exact sign; otherwise the condition must be one of the
    region's constraints up to a positive rational factor (no solver: a syntactic implication).
    """
    if not condition.free_symbols & set(symbols):
        verdict = sign(condition)
        return verdict is not None and verdict >= 0
    if condition in region:  # the usual case: the rule's premise is the eroded constraint itself
        return True
    for e in region:
        factor = sympy.cancel(condition / e)
        if factor.is_Rational and factor > 0 and _same(condition, factor * e, symbols):
            return True
    return False


def argued(
    model: Model, g: sympy.Expr, centre: tuple[sympy.Expr, ...], radius: sympy.Expr, region: tuple[sympy.Expr, ...] = ()
) -> str | None:
    """The exact argument that B_radius(centre) lies in {g >= 0} for every centre in `region`
    (or for the one ground centre), as the text a result records; None where none applies."""
    found = premises(model, g, centre, radius)
    if found is None or not all(implied(c, region, model.symbols) for c in found.conditions):
        return None
    return found.argument


def _same(a: sympy.Expr, b: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> bool:
    """a == b as polynomials in `symbols`, each coefficient compared by its exact sign."""
    difference = sympy.expand(a - b)
    if difference == 0:
        return True
    try:
        coefficients = sympy.Poly(difference, *symbols).coeffs()
    except sympy.PolynomialError:
        return False
    return all(sign(c) == 0 for c in coefficients)


def ruled(
    model: Model, piece: Piece, query: Query, region: tuple[sympy.Expr, ...], radius: sympy.Expr, note: str = ""
) -> Sent | None:
    """`query` (no x in `region` and |u| <= radius with x + u outside `piece`) decided UNSAT by
    an exact rule (`argued`) instead of a solver, recorded with the text a solver would have
    been sent and the argument as its engine; None where no rule applies (the solver then)."""
    start = time.monotonic()
    argument = argued(model, piece.expr, model.symbols, radius, region)
    return None if argument is None else _decided(query, f"{argument}, checked exactly{note}", start)


def reach_ruled(
    model: Model, query: Query, start: tuple[sympy.Expr, ...], within: sympy.Expr, outside: tuple[sympy.Expr, ...]
) -> Sent | None:
    """An UNSAT `reach` query decided by the exact rules: the ball of radius `within` around the
    ground point `start` lies in every constraint of `outside` (`argued`, each premise's exact
    sign); None where a rule is missing or a premise fails (the solver then)."""
    if query.expect != "unsat":
        return None
    started = time.monotonic()
    found = [argued(model, e, start, within) for e in outside]
    arguments = [a for a in found if a is not None]
    if len(arguments) < len(found):
        return None
    return _decided(query, f"{'; '.join(sorted(set(arguments)))}, checked exactly", started)


def _decided(query: Query, argument: str, started: float) -> Sent | None:
    """The exact decision as a certificate records a query (`base.decided`). A query that has
    no SMT-LIB2 text (a fourth root in the radius) is left to the solver path, which reports it
    as an error: evidence must name the query it decides."""
    try:
        return decided(query, "unsat", f"exact rule: {argument}", time.monotonic() - started)
    except SolverError:
        return None
