"""The regeneration axiom and latency feasibility (Axiom 1, Thm 4.8; correction E6).

Axiom 1, corrected: every reset lies in the relative interior of A (-) w(dt + L_reg), i.e.
strictly inside every eroded admissible constraint (the space's own domain constraints need
only hold). Thm 4.8 also needs L_reg <= tau_dt(reset), which does not follow from the axiom.

The robust region we computed decides the axiom only one way: it lies inside the true erosion
(erosion.soundness, erosion.sos), so a reset strictly inside it is proved, but a reset outside
an SOS inner set refutes nothing. The true semantics is asked directly (`reset_interior`): the
interior of A (-) r is {x : dist(x, outside A) > r}, so a reset whose closed r_i-ball stays
strictly inside every constraint (UNSAT, one query per constraint) is proved by compactness,
and a drift |u| <= r_i reaching a point outside A, or its boundary, is a witness, re-checked
exactly (`refutation`) before REFUTED is printed.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from ..backends.base import Query
from ..model.logic import conjunction, disjunction
from ..foundation.numbers import show
from ..spec.types import S
from .base import Budget, Context, Meta, Outcome, Result, Verdict, ask, discharge, result
from ..model.model import at_most, below
from .outside import not_applicable
from .queries import displacement, moved, shifted
from .refutation import Decision, Witness, absence, decide, reaches, refuted
from .trace import point_text
from .witness import model_values

AXIOM = Meta("regeneration.axiom", "every reset lies in the relative interior of the robust region", "Axiom 1", "E6", "thm-4.8")
LATENCY = Meta(
    "regeneration.latency", "the latency fits the sampled horizon: L_reg <= tau_dt(reset)", "Thm 4.8 (5)", "E6", "thm-4.8"
)


@dataclass(frozen=True, slots=True)
class Probe:
    """One question about the true semantics: `query` (UNSAT proves its part of the claim), the
    `predicate` a counterexample must satisfy exactly, and `strict`, the same question asked
    for a point strictly outside A (its models round to rationals more often)."""

    query: Query
    predicate: sympy.Boolean
    strict: Query | None = None


@dataclass(frozen=True, slots=True)
class Direct:
    """The reset against the true erosion: PROVED, REFUTED with a decided witness, or not known."""

    verdict: Verdict
    outcome: Outcome
    probe: Probe | None = None  # the probe that failed
    decision: Decision | None = None  # for a sat answer: the exact re-check of its model


def _reset(ctx: Context) -> tuple[tuple[sympy.Expr, ...], tuple[sympy.Symbol, ...], sympy.Boolean]:
    """The reset as a start point, its free variables and its membership condition."""
    model = ctx.model
    if model.reset_point is not None:
        return model.reset_point, (), sympy.true
    x = model.symbols
    member = conjunction(*[(c.expr >= 0) if c.relation == ">=" else sympy.Eq(c.expr, 0) for c in model.reset_set])
    return x, x, member


def _probes(ctx: Context) -> list[Probe]:
    model = ctx.model
    start, free, member = _reset(ctx)
    u = displacement(model)
    y = shifted(model, start, u)
    probes = []
    if model.domain:
        formula = conjunction(member, sympy.Not(model.in_domain(start)))
        probes.append(Probe(Query("the reset lies in the space's domain", formula, "unsat", free), formula))
    if model.reset_point is None:  # a point of the set outside A is the clearest witness: no drift in it
        formula = conjunction(member, disjunction(*[below(p.expr) for p in model.pieces]))
        probes.append(Probe(Query("every point of the reset set lies in A", formula, "unsat", free), formula))
    for p, radius in zip(model.pieces, ctx.quantities.radii):
        near = conjunction(member, model.norm.within(u, radius), model.in_domain(y))
        g = moved(p.expr, model.symbols, y)
        name = f"admissible[{p.index}]: no drift of at most r = {show(radius)} from the reset reaches '{p.constraint.text}''s boundary"
        probes.append(
            Probe(
                Query(name, conjunction(near, at_most(g)), "unsat", (*free, *u)),
                conjunction(member, reaches(model, p, start, u, radius)),
                Query(name + " (strictly outside)", conjunction(near, below(g)), "unsat", (*free, *u)),
            )
        )
    return probes


def reset_interior(ctx: Context, budget: Budget | None = None) -> Direct:
    """Is every reset in the relative interior of the TRUE erosion A (-) r, by the spec's own A,
    norm and drift? Shared with erosion.interior, for which a proved reset is an interior point;
    without a `budget` (the caller's obligation's) it has one of its own."""
    budget = budget or ctx.budget()
    probes = _probes(ctx)
    outcome = discharge(ctx.backend, [p.query for p in probes], budget)
    if outcome.verdict is not Verdict.REFUTED:
        return Direct(outcome.verdict, outcome)
    query, answer = outcome.failure()
    probe = next(p for p in probes if p.query is query)
    if probe.strict is not None:  # a clearer model if the budget allows; the failed query's otherwise
        clearer = ask(ctx.backend, probe.strict, budget)
        answer = clearer if clearer.status == "sat" else answer
    decision = decide(probe.predicate, model_values(answer, query.variables))
    return Direct(Verdict.REFUTED if decision.witness else Verdict.UNKNOWN, outcome, probe, decision)


def _joined(*outcomes: Outcome | None) -> Outcome:
    out = Outcome(Verdict.UNKNOWN)
    for o in outcomes:
        if o is not None:
            out.sent += o.sent
            out.answers += o.answers
            out.seconds += o.seconds
    return out


def _refutation_text(ctx: Context, witness: Witness) -> str:
    model = ctx.model
    start = model.reset_point or witness.point(model.symbols)
    who = point_text(model, start) if model.reset_point is not None else f"the reset {point_text(model, start)} of the reset set"
    u = displacement(model)
    named = f"the reset {who}" if model.reset_point is not None else who
    if model.in_domain(start) is not sympy.true:  # the domain probe: no drift involved
        return f"{named} is outside the space's domain"
    at_start = dict(zip(model.symbols, start))
    outside_at_start = next((p for p in model.pieces if p.expr.xreplace(at_start) < 0), None)
    if outside_at_start is not None:  # no drift needed: the reset itself is outside A (exact values)
        return (
            f"{named} is outside A: '{outside_at_start.constraint.text}' fails, so the object starts outside the "
            "admissible set; the horizons from it do not apply"
        )
    drift = witness.point(u)
    y = tuple(a + b for a, b in zip(start, drift))
    failing = [(p, r) for p, r in zip(model.pieces, ctx.quantities.radii) if p.expr.subs(dict(zip(model.symbols, y))) <= 0]
    p, r = failing[0]
    if all(v == 0 for v in drift):
        return (
            f"{named} is on the boundary of A: '{p.constraint.text}' holds with equality there and its gradient is "
            "not zero, so points just beyond it are outside A and a drift of any size can leave A at once (tau* = 0)"
        )
    where = (
        f"outside A ('{p.constraint.text}' fails)"
        if p.expr.subs(dict(zip(model.symbols, y))) < 0
        else f"the boundary of A ('{p.constraint.text}' holds with equality and its gradient is not zero there, "
        "so points just beyond it are outside A)"
    )
    shown = ", ".join(show(v) for v in drift)
    return (
        f"{who} is not in the interior of A (-) r: the drift u = ({shown}), of norm at most r = {show(r)}, "
        f"reaches {point_text(model, y)}, {where}; a reset there may have to request again at the first sample"
    )


def check_axiom(ctx: Context) -> Result:
    model, q = ctx.model, ctx.quantities
    location = model.spec.reset.location
    x = model.symbols
    start, _, member = _reset(ctx)
    where = point_text(model, model.reset_point) if model.reset_point is not None else "every point of the reset set"
    budget = ctx.budget()
    nonempty = None
    if model.reset_point is None:
        nonempty = discharge(ctx.backend, [Query("the reset set is non-empty", member, "sat", x)], budget)
        if nonempty.verdict is Verdict.REFUTED:
            return absence(AXIOM, nonempty, "the reset set is empty", location=location)
    inner = None
    if q.robust_region is not None:  # cheap, and a proof only: the robust region lies in the true erosion
        if model.reset_point is not None:  # plain numbers at the point: no m-fold comparison of polynomials
            outside = disjunction(sympy.Not(model.in_domain(start)), *[moved(e, x, start) <= 0 for e in q.robust_region])
            inner = discharge(ctx.backend, [Query("the reset point", outside, "unsat")], budget)
        else:
            outside = disjunction(sympy.Not(model.in_domain(x)), *[at_most(e) for e in q.robust_region])
            inner = discharge(
                ctx.backend, [Query("every point of the reset set", conjunction(member, outside), "unsat", x)], budget
            )
        if inner.verdict is Verdict.PROVED:
            return result(
                AXIOM,
                _joined(nonempty, inner),
                Verdict.PROVED,
                f"{where} is strictly inside the robust region",
                location=location,
            )
    direct = reset_interior(ctx, budget)
    radii = ", ".join(sorted({show(r) for r in q.radii}))
    if direct.verdict is Verdict.PROVED:
        note = (
            ""
            if q.robust_region is None
            else "; it is outside the robust region we computed (an under-approximation of A (-) r), so the "
            "runtime may request again at its first sample"
        )
        return result(
            AXIOM,
            _joined(nonempty, direct.outcome),
            Verdict.PROVED,
            f"{where}: every point within r = {radii} of it is strictly inside A, so it lies in the interior of A (-) r{note}",
            location=location,
        )
    if direct.decision is not None:
        return refuted(
            AXIOM,
            _joined(nonempty, direct.outcome),
            direct.decision,
            lambda w: _refutation_text(ctx, w),
            f"the reset may not be inside A (-) r = {radii}",
            location=location,
        )
    return result(
        AXIOM,
        _joined(nonempty, inner, direct.outcome),
        direct.verdict,
        "could not decide whether the reset is inside the robust region"
        + (
            " (it is outside the robust region we computed, which is only an under-approximation when it comes from SOS)"
            if inner is not None
            else ""
        ),
        location=location,
    )


def _latency_probes(ctx: Context, tau_dt: sympy.Rational) -> list[Query]:
    """At the sample s = tau_dt the worst case can be outside A (-) r, by the true semantics: a
    drift |u| <= w_i(s) + r_i from the reset strictly outside constraint i. Balls of a norm add
    (B(a) + B(b) = B(a + b)), so u splits into a drift of at most w_i(s) to the sample point
    y = reset + u w_i(s) / (w_i(s) + r_i), in the space because the domain is convex, and a
    further drift of at most r_i out of A: y is not in A (-) r. One query per constraint; a
    model (u, s) is the witness, and L_reg > s is checked exactly beside it."""
    model, q = ctx.model, ctx.quantities
    start, free, member = _reset(ctx)  # from a reset set: the worst reset is a free point of it
    u = displacement(model)
    z = shifted(model, start, u)
    return [
        Query(
            f"admissible[{p.index}]: the worst case is still in A (-) r at the sample {show(tau_dt)} s",
            conjunction(
                member,
                sympy.Eq(S, tau_dt),
                model.norm.within(u, p.modulus(S) + q.radii[p.index]),
                model.in_domain(z),
                p.expr.subs(dict(zip(model.symbols, z))) < 0,
            ),
            "unsat",
            (*free, *u, S),
        )
        for p in model.pieces
    ]


def check_latency(ctx: Context) -> Result:
    model, q = ctx.model, ctx.quantities
    location = model.spec.location_of("timing.latency")
    if (skipped := not_applicable(LATENCY, ctx, location=location)) is not None:
        return skipped
    if q.tau_dt is None and q.tau_robust is not None and q.tau_robust.crossing.infinite:
        return result(
            LATENCY,
            None,
            Verdict.PROVED,
            "tau_dt = inf: the reset never leaves the robust region, so any latency fits",
            location=location,
        )
    if q.tau_dt is None:
        return result(LATENCY, None, Verdict.UNKNOWN, "tau_dt(reset) is not known (see horizon.sampled)", location=location)
    latency = model.effective_latency
    gap = f"; requests are at least {show(q.min_inter_request)} s apart in the closed loop" if q.min_inter_request else ""
    if model.effective_latency != model.latency:
        gap += f" (effective latency {show(latency)} s: regenerations take effect on the next sample)"
    if latency <= q.tau_dt:  # exact rational comparison
        return result(
            LATENCY, None, Verdict.PROVED, f"L_reg = {show(latency)} s <= tau_dt = {show(q.tau_dt)} s{gap}", location=location
        )
    outcome = discharge(ctx.backend, _latency_probes(ctx, q.tau_dt), ctx.timeout_s)
    if outcome.verdict is Verdict.REFUTED:
        query, answer = outcome.failure()
        decision = decide(query.formula, model_values(answer, query.variables))
    else:
        decision = Decision(
            None,
            "the solver found no drift outside the robust region at that sample "
            f"({', '.join(f'{a.status}' for a in outcome.answers)})",
        )

    def text(w: Witness) -> str:
        start = model.reset_point or w.point(model.symbols)
        z = tuple(a + b for a, b in zip(start, w.point(displacement(model))))
        piece = next(p for p in model.pieces if p.expr.subs(dict(zip(model.symbols, z))) < 0)
        bound = piece.modulus(q.tau_dt) + q.radii[piece.index]
        return (
            f"L_reg = {show(latency)} s exceeds tau_dt = {show(q.tau_dt)} s: a drift of norm at most "
            f"w({show(q.tau_dt)}) + r = {show(bound)} (the worst case by the sample {show(q.tau_dt)} s, then at most r "
            f"more) takes the reset {point_text(model, start)} to {point_text(model, z)}, outside A ('{piece.constraint.text}' fails), so that "
            "sample can be outside the robust region and request; Thm 4.8 needs every regeneration to land by tau_dt(reset)"
        )

    return refuted(
        LATENCY,
        outcome,
        decision,
        text,
        f"L_reg = {show(latency)} s exceeds tau_dt = {show(q.tau_dt)} s, "
        "but no exact witness of the worst case at that sample was found",
        location=location,
    )
