"""From dynamics to a drift bound: L = sup |DC(x) f(x, u, d)| over the operating set.

The certificate C(x) moves at the rate g = DC(x) f(x, u, d) (the chain rule), so over any
interval |C(t) - C(t')| <= L |t - t'| with L the supremum of the norm of g over the states the
system can be in and the inputs and disturbances it can receive: the drift bound of Def 3.1(4)
as a Lipschitz constant. The norm is the space's, so the target is a polynomial per norm kind:
+-g_i (max), sum_i sigma_i g_i for every sign vector (sum), g'Wg (euclidean, weighted: then
L is the square root of its supremum).

Each target is maximised over a box that contains the operating set (the operating box, the
bounds A gives a coordinate that is a state variable, the input and disturbance boxes) by exact
Bernstein branch and bound (`bernstein`): `upper` is proved there, `lower` is attained at a
point of the operating set itself (A, box and invariant checked exactly). The derived drift is
`upper`; `obligations.dynamics` proves it again with z3 and holds a stated drift against it.

    bernstein.py   exact Bernstein bounds on boxes, branch and bound
    targets.py     the variables, their box, the targets of the norm, the operating set
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

import sympy

from ...spec.types import Constraint, Drift, DynamicsSpec, H, NormSpec, Spec
from . import bernstein
from .targets import Problem, problem


@dataclass(frozen=True, slots=True)
class DriftBound:
    """The derived bound as a certified bracket: lower <= sup <= upper (norm values).

    `witness` is a state, input and disturbance of the operating set at which the norm of g is
    `lower` (exactly evaluated); `upper` is proved by exact Bernstein coefficients on `leaves`
    boxes. With a quadratic norm both ends are square roots of the squared norm's bracket.
    """

    problem: Problem
    lower: sympy.Expr | None
    upper: sympy.Expr
    witness: tuple[tuple[str, Fraction], ...]
    leaves: int

    @property
    def exact(self) -> bool:
        return self.lower is not None and sympy.simplify(self.lower - self.upper) == 0

    def drift(self) -> Drift:
        """The drift the rest of the pipeline uses: w(h) = upper * h."""
        lipschitz = Fraction(int(self.upper.p), int(self.upper.q)) if self.upper.is_Rational else None
        return Drift(
            self.upper * H, lipschitz, f"lipschitz {sympy.sstr(self.upper)} (derived from the dynamics)", self.problem.location
        )


def _root(value: Fraction, squared: bool) -> sympy.Expr:
    exact = sympy.Rational(value.numerator, value.denominator)
    return sympy.sqrt(exact) if squared else exact


@lru_cache(maxsize=16)  # the spec stage and drift.dynamics ask for the same bound
def derive(
    dynamics: DynamicsSpec,
    admissible: tuple[Constraint, ...],
    norm: NormSpec,
    coordinates: tuple[sympy.Symbol, ...],
    reset: tuple[Fraction, ...] | None,
) -> DriftBound:
    """Bracket L over the operating set; raises SpecError when a needed variable is unbounded."""
    p = problem(dynamics, admissible, norm, coordinates, reset)
    best: tuple[Fraction, bernstein.Point] | None = None  # the largest attained value and where
    upper = Fraction(0)
    leaves = 0
    for target in p.targets:
        found = bernstein.maximise(target, p.box, p.feasible, p.empty)
        leaves += found.leaves
        upper = max(upper, found.upper)
        if found.lower is not None and found.point is not None and (best is None or found.lower > best[0]):
            best = (found.lower, found.point)
    if best is None:
        return DriftBound(p, None, _root(upper, p.squared), (), leaves)
    lower = p.norm_value(best[1])  # the norm at the witness: at least the best target's value
    return DriftBound(p, _root(lower, p.squared), _root(max(upper, lower), p.squared), p.witness(best[1]), leaves)


def bound_of(spec: Spec) -> DriftBound | None:
    """The derived bound of a spec with `dynamics:`, None without."""
    if spec.dynamics is None:
        return None
    constraints = tuple(entry.constraint for entry in spec.admissible)
    return derive(spec.dynamics, constraints, spec.space.norm, spec.space.symbols, spec.reset.point)


__all__ = ["DriftBound", "Problem", "bound_of", "derive"]
