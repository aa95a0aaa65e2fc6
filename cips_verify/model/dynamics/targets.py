"""The optimisation problem behind a derived drift bound: variables, box, targets, operating set.

The operating set is {x : C(x) in A} n box n invariant, with inputs and disturbances
in their boxes. A state variable the rate g = DC(x) f depends on must be bounded, by the
operating box or by A itself (a coordinate that is a state variable, bounded by a constraint
such as `v >= 0`); otherwise the supremum may be infinite and the spec is refused.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy

from ...foundation.errors import Location, SpecError
from ...spec.types import Constraint, DynamicsSpec, NormSpec
from ..norms import Norm, Quadratic
from . import bernstein


def _frac(value: sympy.Rational) -> Fraction:
    return Fraction(int(value.p), int(value.q))


def to_poly(expr: sympy.Expr, variables: tuple[sympy.Symbol, ...]) -> bernstein.Poly:
    poly = sympy.Poly(sympy.expand(expr), *variables, domain="QQ")
    return {tuple(m): _frac(sympy.Rational(c)) for m, c in poly.terms() if c != 0}


def rate(dynamics: DynamicsSpec) -> tuple[sympy.Expr, ...]:
    """g_i = sum_j dC_i/dx_j f_j: how fast each coordinate moves (the chain rule)."""
    return tuple(
        sympy.expand(sum((sympy.diff(c, x) * f for x, f in zip(dynamics.state, dynamics.flow)), sympy.Integer(0)))
        for c in dynamics.certificate
    )


def norm_targets(g: tuple[sympy.Expr, ...], norm: NormSpec) -> tuple[tuple[sympy.Expr, ...], bool]:
    """Polynomials whose largest supremum is sup |g|: v.g for each vertex v of the dual unit ball
    when it is a polytope (|g| = max of them), else |g|^2 itself for a quadratic norm."""
    space = Norm.from_spec(norm, len(g))
    vertices = space.dual_ball_vertices()
    if vertices is not None:
        return tuple(sympy.expand(sum((v * gi for v, gi in zip(vertex, g)), sympy.Integer(0))) for vertex in vertices), False
    if not isinstance(space, Quadratic):  # never: a polyhedral norm's dual ball always has its vertices
        raise TypeError(f"the {space.kind} norm has neither integer dual-ball vertices nor a quadratic form")
    return (sympy.expand(space.quadratic(g)),), True


def _linear_bound(c: Constraint, x: sympy.Symbol) -> tuple[Fraction | None, Fraction | None]:
    """(lo, hi) that a constraint `a x + b >= 0` in the one variable x gives, else (None, None)."""
    if c.relation != ">=" or c.expr.free_symbols != {x}:
        return None, None
    poly = sympy.Poly(c.expr, x)
    if poly.degree() != 1:
        return None, None
    a, b = (sympy.Rational(v) for v in poly.all_coeffs())
    if not (a.is_Rational and b.is_Rational):
        return None, None
    edge = _frac(-b / a)
    return (edge, None) if a > 0 else (None, edge)


@dataclass(frozen=True, slots=True)
class Problem:
    variables: tuple[sympy.Symbol, ...]  # the branch-and-bound variables: state, then inputs, disturbances
    box: bernstein.Box
    targets: tuple[bernstein.Poly, ...]
    squared: bool  # the targets bound |g|^2 (euclidean, weighted)
    rate: tuple[sympy.Expr, ...]  # g = DC f, in the state, inputs and disturbances
    constraints: tuple[tuple[sympy.Expr, str], ...]  # the operating set in the state: (expr, '>=' | '==')
    filler: tuple[tuple[sympy.Symbol, Fraction], ...]  # values of the state variables outside the box
    norm: NormSpec
    names: tuple[tuple[sympy.Symbol, str], ...]  # every symbol and what it is (state, input, disturbance)
    location: Location | None = None  # the spec's `dynamics:` key, for the errors it raises

    def _assignment(self, point: bernstein.Point) -> dict[sympy.Symbol, Fraction]:
        return {**dict(self.filler), **dict(zip(self.variables, point))}

    def feasible(self, point: bernstein.Point) -> bool:
        """The point lies in the operating set (exactly; the box holds by construction)."""
        values = self._assignment(point)
        for expr, relation in self.constraints:
            value = expr.subs(values)
            if not value.is_Rational or value < 0 or (relation == "==" and value != 0):
                return False
        return True

    def empty(self, box: bernstein.Box) -> bool:
        """Some operating constraint in the box's variables fails on the whole box."""
        for poly, relation in self._box_constraints:
            lo, hi = bernstein.bounds(poly, box, bernstein.degrees(poly, len(box)))
            if hi < 0 or (relation == "==" and lo > 0):
                return True
        return False

    @property
    def _box_constraints(self) -> tuple[tuple[bernstein.Poly, str], ...]:
        inside = set(self.variables)
        return tuple((to_poly(e, self.variables), r) for e, r in self.constraints if e.free_symbols <= inside)

    def witness(self, point: bernstein.Point) -> tuple[tuple[str, Fraction], ...]:
        values = self._assignment(point)
        return tuple((symbol.name, values[symbol]) for symbol, _ in self.names if symbol in values)

    def norm_value(self, point: bernstein.Point) -> Fraction:
        """|g| at a point (its square for quadratic norms), exactly."""
        values = self._assignment(point)
        targets, _ = norm_targets(tuple(gi.subs(values) for gi in self.rate), self.norm)
        return max(_frac(sympy.Rational(t)) for t in targets)


def problem(
    dynamics: DynamicsSpec,
    admissible: tuple[Constraint, ...],
    norm: NormSpec,
    coordinates: tuple[sympy.Symbol, ...],
    reset: tuple[Fraction, ...] | None,
) -> Problem:
    g = rate(dynamics)
    targets, squared = norm_targets(g, norm)
    on_state = dict(zip(coordinates, dynamics.certificate))
    constraints = [(sympy.expand(c.expr.subs(on_state, simultaneous=True)), c.relation) for c in admissible]
    constraints += [(c.expr, c.relation) for c in dynamics.invariant]
    bounds: dict[sympy.Symbol, list[Fraction | None]] = {x: [None, None] for x in dynamics.state}
    for b in dynamics.box:
        bounds[b.symbol] = [b.lo, b.hi]
    for expr, relation in constraints:
        for x in dynamics.state:
            lo, hi = _linear_bound(Constraint("", expr, relation, None), x)
            current = bounds[x]
            if lo is not None and (current[0] is None or lo > current[0]):
                current[0] = lo
            if hi is not None and (current[1] is None or hi < current[1]):
                current[1] = hi
    used = set().union(*(t.free_symbols for t in targets))
    for x in dynamics.state:
        lo, hi = bounds[x]
        if x in used and (lo is None or hi is None):
            side = "below" if lo is None else "above"
            raise SpecError(
                f"the certificate's rate DC(x) f = {', '.join(sympy.sstr(e) for e in g)} depends on the state "
                f"variable '{x.name}', which the operating set does not bound {side}, so the drift bound may be infinite",
                dynamics.location,
                "dynamics.operating.box",
                f"Bound it in the operating box, e.g. 'operating: {{box: {{{x.name}: [0, 30]}}}}'.",
            )
        if lo is not None and hi is not None and lo > hi:
            raise SpecError(
                f"the operating set is empty: '{x.name}' must lie in [{lo}, {hi}]",
                dynamics.location,
                "dynamics.operating",
                "Widen the operating box or fix A.",
            )
    state_box = {x: (lo, hi) for x, (lo, hi) in bounds.items() if lo is not None and hi is not None}
    boxed = tuple(x for x in dynamics.state if x in state_box)
    ranged = dynamics.inputs + dynamics.disturbances
    variables = boxed + tuple(b.symbol for b in ranged)
    box = tuple(state_box[x] for x in boxed) + tuple((b.lo, b.hi) for b in ranged)
    start = dict(zip(coordinates, reset)) if reset is not None else {}
    filler = tuple((x, start.get(x, Fraction(0))) for x in dynamics.state if x not in boxed)
    names = (
        tuple((x, "state") for x in dynamics.state)
        + tuple((b.symbol, "input") for b in dynamics.inputs)
        + tuple((b.symbol, "disturbance") for b in dynamics.disturbances)
    )
    return Problem(
        variables,
        box,
        tuple(to_poly(t, variables) for t in targets),
        squared,
        g,
        tuple(constraints),
        filler,
        norm,
        names,
        dynamics.location,
    )
