"""`drift.dynamics`: the drift bound covers the dynamics.

C(t) moves at the rate g = DC(x) f(x, u, d), so a Lipschitz bound L is sound for every motion
that stays in the operating set exactly when |g| <= L there, for every input and disturbance in
their boxes (Def 3.1(4); a Lipschitz drift is the modulus L*h, correction E3). The bound L is the
derived one (`model.dynamics`) unless the spec states `drift:`, which is then a claim held
against it.

Proved: by the exact Bernstein certificate of `model.dynamics` (its upper end is at most L), or
by z3 answering unsat to "some point of the operating set and some input has |g| > L", through
the Backend and the obligation's budget; whichever decides. Refuted: only with a point of the
operating set and inputs at which |g| > L, re-checked exactly (`refutation.decide`): the
derivation's witness when it already exceeds L, else z3's model. recheck's kernel re-derives it
(`cips_kernel/dynamics.py`: its own cover of the box by Bernstein coefficients below the
recorded `drift_bound`, and this result's `witness` re-evaluated exactly for the lower end).
"""

from __future__ import annotations

import time

import sympy

from ..backends.base import Query
from ..model.dynamics import DriftBound, bound_of
from ..model.dynamics.targets import norm_targets
from ..model.logic import conjunction, disjunction
from ..foundation.numbers import show
from .base import Context, Meta, Result, Sent, Verdict, decided, discharge, result
from .refutation import decide, refuted
from .witness import model_values

DYNAMICS = Meta(
    "drift.dynamics",
    "the drift bound covers the dynamics: sup |DC(x) f(x, u, d)| <= L over the operating set",
    "Def 3.1(4)",
    "E3",
)


def exceeds(bound: DriftBound, level: sympy.Expr) -> sympy.Boolean:
    """Some state of the operating set, input and disturbance with |g| > level (the negation of
    the claim |g| <= level, as the solver is asked it)."""
    p = bound.problem
    targets, squared = norm_targets(p.rate, p.norm)
    cap = sympy.expand(level**2) if squared else level
    where = [sympy.Ge(e, 0) if r == ">=" else sympy.Eq(e, 0) for e, r in p.constraints]
    where += [conjunction(x >= lo, x <= hi) for x, (lo, hi) in zip(p.variables, p.box)]
    return conjunction(*where, disjunction(*[t > cap for t in targets]))


def operating(bound: DriftBound, spec) -> str:
    """Which operating set the bound holds over, in words."""
    parts = ["A"]
    if spec.dynamics.box:
        parts.append("the box " + ", ".join(f"{b.name} in [{show(_q(b.lo))}, {show(_q(b.hi))}]" for b in spec.dynamics.box))
    if spec.dynamics.invariant:
        parts.append("the invariant " + ", ".join(f"'{c.text}'" for c in spec.dynamics.invariant))
    return " intersected with ".join(parts)


def _q(v) -> sympy.Rational:
    return sympy.Rational(v.numerator, v.denominator)


def _point(bound: DriftBound) -> str:
    kinds = dict((s.name, kind) for s, kind in bound.problem.names)
    return ", ".join(
        f"{name} = {show(_q(v))}" + (f" ({kinds[name]})" if kinds[name] != "state" else "") for name, v in bound.witness
    )


def _bracket(bound: DriftBound) -> str:
    if bound.lower is None:
        return f"at most {show(bound.upper)} (no point of the operating set found)"
    if bound.exact:
        return f"exactly {show(bound.upper)}, reached at {_point(bound)}"
    return f"in [{show(bound.lower)}, {show(bound.upper)}], the lower end reached at {_point(bound)}"


def _bernstein(bound: DriftBound, level: sympy.Expr) -> Sent:
    """The exact certificate as one decided query: the Bernstein coefficients of every leaf box
    are at most `upper`, so the query is the closed comparison upper > level (false when the
    certificate covers the level), which a re-checker decides by exact evaluation."""
    start = time.monotonic()
    holds = sympy.simplify(bound.upper - level) <= 0
    closed = Query(
        f"sup |DC f| <= {show(bound.upper)} <= {show(level)} (Bernstein, {bound.leaves} boxes)",
        sympy.StrictGreaterThan(bound.upper, level, evaluate=False),
        "unsat",
    )
    return decided(
        closed,
        "unsat" if holds else "unknown",
        "exact bernstein",
        time.monotonic() - start,
        "" if holds else "the Bernstein upper end is above the level",
    )


def check(ctx: Context) -> Result | None:
    spec = ctx.model.spec
    bound = bound_of(spec)
    if bound is None:
        return None
    start = time.monotonic()
    location = spec.location_of("dynamics")
    derived = not spec.stated_drift
    drift = spec.drift
    if drift is None:  # not with dynamics: the spec states the global drift or it is derived from them (spec.schema.build)
        raise ValueError(f"{spec.name}: dynamics without a global drift")
    level = bound.upper if derived else drift.lipschitz
    where = operating(bound, spec)
    if level is None:
        return result(
            DYNAMICS,
            None,
            Verdict.UNKNOWN,
            f"the stated drift {drift.text} is not a Lipschitz constant; "
            f"the dynamics give sup |DC f| {_bracket(bound)} over {where}",
            location=location,
            seconds=time.monotonic() - start,
        )
    level = level if isinstance(level, sympy.Expr) else _q(level)
    predicate = exceeds(bound, level)
    symbols = tuple(s for s, _ in bound.problem.names)
    if bound.lower is not None and sympy.simplify(bound.lower - level) > 0:
        given = dict(bound.witness)
        values = {s: sympy.Rational(given[s.name].numerator, given[s.name].denominator) for s in symbols}
        return refuted(
            DYNAMICS,
            None,
            decide(predicate, values, simplify=False),
            lambda w: (
                f"the stated drift {show(level)} is below the dynamics' rate: at {_point(bound)} "
                f"|DC f| = {show(bound.lower)} > {show(level)} over {where}"
            ),
            "the derivation's witness failed its exact re-check",
            location=location,
            seconds=time.monotonic() - start,
        )
    exact = _bernstein(bound, level)
    outcome = discharge(ctx.backend, [Query(f"|DC f| <= {show(level)} on {where}", predicate, "unsat", symbols)], ctx.timeout_s)
    outcome.sent.insert(0, exact)
    said = f"sup |DC f| {_bracket(bound)} over {where}"
    use = f"the drift used is L = {show(level)}" + (" (derived)" if derived else " (stated, a claim)")
    if exact.status == "unsat" or outcome.verdict is Verdict.PROVED:
        engines = " and ".join(
            e for e, ok in (("Bernstein", exact.status == "unsat"), ("z3", outcome.verdict is Verdict.PROVED)) if ok
        )
        return result(
            DYNAMICS,
            outcome,
            Verdict.PROVED,
            f"{said}; {use}, proved by {engines}",
            witness=tuple((n, str(v)) for n, v in bound.witness),
            location=location,
        )
    if outcome.verdict is Verdict.REFUTED and outcome.failed is not None:
        values = model_values(outcome.failed[1], symbols)
        return refuted(
            DYNAMICS,
            outcome,
            decide(predicate, values),
            lambda w: (
                f"the stated drift {show(level)} is below the dynamics' rate: at "
                + ", ".join(f"{s.name} = {show(v)}" for s, v in w.values)
                + f" |DC f| > {show(level)} ({said})"
            ),
            "z3's point above the stated drift",
            location=location,
        )
    return result(DYNAMICS, outcome, outcome.verdict, f"{said}; could not decide whether {use} bounds it", location=location)
