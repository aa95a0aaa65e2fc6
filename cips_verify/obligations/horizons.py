"""Horizons from the reset, each exact and bracketed, each bracket proved (Def 3.4, with the semantics of docs/theory.md).

  - tau* (continuous, worst case): the reset's ball of radius w(s) stays in A for s <= lo
    (UNSAT) and can leave it at hi (SAT), so lo <= tau* <= hi.
  - tau_dt (sampled): the first sample k*dt at which the worst case can be outside the robust
    region: inside at (k - 1)*dt (UNSAT), outside possible at k*dt (SAT). tau_dt = 0 (the
    reset's own sample requests) is the one failure here, refuted only with a drift witness.
  - trigger: the latest request t_r that takes effect by tau* (tau* - L_reg on completion,
    floor(tau*/dt)*dt - L_reg with next_sample); its sample-grid version is proved safe, and
    the next sample proved too late.
  - an explicit trajectory's first exit from A: inside on [0, lo], outside at hi.
  - composition (Thm 4.10(1), correction E5): with several drift bounds, tau = min_i tau_i and the
    binding constraint is named.
Each bracket checks a quantity we derived: a solver answer against it is our bug, an ERROR.
"""

from __future__ import annotations

import dataclasses

import sympy

from ..backends.base import Expected, Query
from ..model.logic import conjunction
from ..foundation.numbers import show
from ..quantities.derive import takes_effect, trigger_rule
from ..spec.types import S
from . import sos_horizons
from .outside import not_applicable
from .base import Context, Meta, Outcome, Result, Sent, Verdict, discharge, result
from .queries import displacement, reach_from_reset, reach_ruled
from .refutation import Witness, decide, refuted
from .trace import point_text
from .witness import model_values

CONTINUOUS = Meta(
    "horizon.continuous", "worst-case horizon tau*(reset)", "Def 3.4 (1), Thm 4.5 (1), Cor 4.6", "E8, E9", "thm-4.5"
)
SAMPLED = Meta("horizon.sampled", "sampled horizon tau_dt(reset)", "Def 3.4, Thm 4.1", "E8", "thm-4.1")
TRIGGER = Meta(
    "horizon.trigger", "open-loop trigger time: the latest request that takes effect by tau*", "Thm 4.8", "E1, E10", "thm-4.8"
)
TRAJECTORY = Meta("horizon.trajectory", "first exit of the trajectory from A", "Def 3.4 (1)", None, "thm-4.1")
COMPOSITION = Meta(
    "composition.binding", "composite horizon is the minimum, binding constraint named", "Thm 4.10 (1)", "E5", "thm-4.10.1"
)


Checked = tuple[Query, Sent | None]  # a query, and its exact decision where a rule gives one


def _from_reset(ctx: Context, within: sympy.Expr, outside: tuple[sympy.Expr, ...], name: str, expect: Expected) -> Checked:
    """A `reach` query from the reset, decided by the exact rules where they apply (
    a ball of the norm inside a halfspace, a ball or a convex constraint under a polyhedral
    norm is a comparison of exact numbers, where nlsat can time out from 3-D)."""
    model = ctx.model
    query = reach_from_reset(model, within, outside, name, expect)
    return query, None if model.reset_point is None else reach_ruled(model, query, model.reset_point, within, outside)


def _bracket_queries(ctx: Context, lo: sympy.Expr, hi: sympy.Expr | None, binding: int | None, region_of) -> list[Checked]:
    """Safe at lo for every constraint (UNSAT); for the binding one, exit possible at hi (SAT)."""
    model = ctx.model
    queries = [
        _from_reset(ctx, p.modulus(lo), region_of(p), f"admissible[{p.index}] holds up to {show(lo)}", "unsat")
        for p in model.pieces
    ]
    if hi is not None and binding is not None:
        p = model.pieces[binding]
        queries.append(_from_reset(ctx, p.modulus(hi), region_of(p), f"admissible[{p.index}] can fail at {show(hi)}", "sat"))
    return queries


def _never(ctx: Context, region_of) -> list[Checked]:
    """For an infinite horizon: no drift ever leaves (UNSAT for every s >= 0)."""
    model = ctx.model
    t = sympy.Symbol("t", real=True)
    out: list[Checked] = []
    for p in model.pieces:
        q = reach_from_reset(model, p.modulus(t), region_of(p), f"admissible[{p.index}] holds for all s >= 0", "unsat")
        out.append((Query(q.name, conjunction(t >= 0, q.formula), "unsat", (*q.variables, t)), None))
    return out


def _admissible(p):
    return (p.expr,)


def _settle(ctx: Context, checked: list[Checked]) -> Outcome:
    """Exact decisions first, the solver for the rest, as one outcome."""
    exact = [s for _, s in checked if s is not None]
    asked = [q for q, s in checked if s is None]
    outcome = discharge(ctx.backend, asked, ctx.timeout_s)
    if ctx.model.reset_point is None:
        _confirm(asked, outcome)
    outcome.sent[:0] = exact
    outcome.seconds += sum(s.seconds for s in exact)
    return outcome


def _confirm(asked: list[Query], outcome: Outcome) -> None:
    """From a reset set a SAT model is a pair (reset in S, drift) that leaves: re-checked exactly
    against the query (`refutation.decide`) before it counts; one that fails makes the outcome
    unknown, with the reason."""
    for query, answer in zip(asked, outcome.answers):
        if query.expect != "sat" or answer.status != "sat":
            continue
        decision = decide(query.formula, model_values(answer, query.variables))
        if decision.witness is None and outcome.verdict is Verdict.PROVED:
            outcome.verdict = Verdict.UNKNOWN
            outcome.failed = (query, dataclasses.replace(answer, status="unknown", reason=decision.reason))


def _outcome_result(meta, ctx, checked: list[Checked], proved_text, failed_text, location=None) -> Result:
    """Every query here checks a quantity *we* derived (a bracket, an infinite horizon, a
    trigger), never a claim of the spec: a solver answer against one (lo proved and hi refuted
    inconsistently) is an internal inconsistency, ERROR, never a refutation of the spec."""
    outcome = _settle(ctx, checked)
    if outcome.verdict is Verdict.PROVED:
        return result(meta, outcome, Verdict.PROVED, proved_text, location=location)
    query, answer = outcome.failure()
    text = f"{failed_text(outcome)}: '{query.name}' is {answer.status}, expected {query.expect}"
    if outcome.verdict is Verdict.REFUTED:
        return result(
            meta,
            outcome,
            Verdict.ERROR,
            f"internal inconsistency (a bug of ours, not a property of the spec): {text}",
            location=location,
        )
    return result(meta, outcome, outcome.verdict, text, location=location)


def check_continuous(ctx: Context) -> Result:
    if (skipped := not_applicable(CONTINUOUS, ctx)) is not None:
        return skipped
    if sos_horizons.applies(ctx):  # a constraint without an exact rule: SOS evidence
        return sos_horizons.check_continuous(ctx, CONTINUOUS)
    binding = ctx.quantities.tau_star
    if binding is None:
        return result(CONTINUOUS, None, Verdict.UNKNOWN, _unknown_why(ctx.quantities))
    c = binding.crossing
    if c.infinite:
        return _outcome_result(
            CONTINUOUS,
            ctx,
            _never(ctx, _admissible),
            "tau* = inf: no admissible drift from the reset ever leaves A",
            lambda o: "could not prove that the reset never leaves A",
        )
    name = ctx.model.pieces[binding.binding_piece()].constraint.text
    text = f"tau* = {show(c.exact)} s (bracket [{show(c.lo)}, {show(c.hi)}]), binding '{name}'"
    return _outcome_result(
        CONTINUOUS,
        ctx,
        _bracket_queries(ctx, c.lo, c.hi, binding.binding_piece(), _admissible),
        text,
        lambda o: f"the bracket for tau* = {show(c.exact)} s was not proved",
    )


def check_sampled(ctx: Context) -> Result:
    if (skipped := not_applicable(SAMPLED, ctx)) is not None:
        return skipped
    if sos_horizons.applies(ctx):  # a constraint without an exact rule: SOS evidence
        return sos_horizons.check_sampled(ctx, SAMPLED)
    q, model = ctx.quantities, ctx.model
    if q.tau_robust is None or q.robust_region is None:
        return result(SAMPLED, None, Verdict.UNKNOWN, "no exact robust region" if q.robust_region is None else _unknown_why(q))

    def robust_of(p):
        return tuple(e for e in p.eroded(q.radii[p.index]) if e.free_symbols) or (sympy.Integer(1),)

    if q.tau_dt == 0:
        return _at_reset(ctx)
    if q.tau_dt is None:
        return _outcome_result(
            SAMPLED,
            ctx,
            _never(ctx, robust_of),
            "tau_dt = inf: the reset never leaves the robust region",
            lambda o: "could not prove that the reset never leaves the robust region",
        )
    k = int(q.tau_dt / model.sample_period)
    queries = _bracket_queries(ctx, q.tau_dt - model.sample_period, q.tau_dt, q.tau_robust.piece, robust_of)
    text = (
        f"tau_dt = {show(q.tau_dt)} s (sample {k}): the worst case leaves the robust region at "
        f"{show(q.tau_robust.crossing.exact)} s"
    )
    return _outcome_result(SAMPLED, ctx, queries, text, lambda o: f"tau_dt = {show(q.tau_dt)} s was not proved")


def _at_reset(ctx: Context) -> Result:
    """tau_dt = 0: the sample at the reset instant already requests. Refuted only with a drift u,
    |u| <= r_i, taking the reset strictly outside constraint i (the reset is then not in the
    true A (-) r, whatever region we computed); otherwise unknown, left to regeneration.axiom."""
    model, q = ctx.model, ctx.quantities
    queries = [
        reach_from_reset(
            model,
            q.radii[p.index],
            (p.expr,),
            f"admissible[{p.index}] holds within r = {show(q.radii[p.index])} of the reset",
            "unsat",
        )
        for p in model.pieces
    ]
    outcome = discharge(ctx.backend, queries, ctx.timeout_s)
    if outcome.verdict is not Verdict.REFUTED:
        return result(
            SAMPLED,
            outcome,
            Verdict.UNKNOWN,
            "tau_dt = 0 (the reset is outside the robust region we computed), but "
            f"no drift within r of the reset leaving A was found ({', '.join(a.status for a in outcome.answers)}); "
            "see regeneration.axiom",
        )
    query, answer = outcome.failure()
    piece = model.pieces[queries.index(query)]

    def text(w: Witness) -> str:
        start = model.reset_point or w.point(model.symbols)
        y = tuple(a + b for a, b in zip(start, w.point(displacement(model))))
        return (
            f"tau_dt = 0: the reset {point_text(model, start)} is not inside A (-) r: a drift within "
            f"r = {show(q.radii[piece.index])} reaches {point_text(model, y)}, outside A ('{piece.constraint.text}' fails), "
            "so the sample at the reset instant already requests"
        )

    return refuted(
        SAMPLED,
        outcome,
        decide(query.formula, model_values(answer, query.variables)),
        text,
        "tau_dt = 0 (the reset is outside the robust region we computed)",
    )


def check_trigger(ctx: Context) -> Result:
    """The derived trigger is the largest safe request time: a request at t_r takes effect at
    e(t_r) (`quantities.takes_effect`) and is safe iff e(t_r) <= tau*. Proved: the latest
    sample not after it is safe and the next sample is not; with `next_sample`, also the
    trigger itself (it takes effect at floor(tau*/dt)*dt) and that any later request takes
    effect one sample later, when the worst case can be outside A."""
    if (skipped := not_applicable(TRIGGER, ctx)) is not None:
        return skipped
    if sos_horizons.applies(ctx):  # a constraint without an exact rule: SOS evidence
        return sos_horizons.check_trigger(ctx, TRIGGER)
    q, model = ctx.quantities, ctx.model
    if q.trigger_time is None:
        kind = "no finite horizon, so no request is ever needed" if q.tau_star is not None else _unknown_why(q)
        verdict = Verdict.PROVED if q.tau_star is not None else Verdict.UNKNOWN
        return result(TRIGGER, None, verdict, kind)
    if q.tau_star is None:  # not with a trigger time, which is derived from tau* (`quantities.latest_request`)
        raise ValueError("a trigger time without tau*")
    dt, b = model.sample_period, model.pieces[q.tau_star.binding_piece()]

    def safe(at, what):
        lands = takes_effect(model, at)
        return [
            _from_reset(
                ctx,
                p.modulus(lands),
                (p.expr,),
                f"admissible[{p.index}]: a request at {what} takes effect at {show(lands)} s, still in A",
                "unsat",
            )
            for p in model.pieces
        ]

    def late(lands, what):
        return (
            reach_from_reset(
                model, b.modulus(lands), (b.expr,), f"a request at {what} takes effect at {show(lands)} s, too late", "sat"
            ),
            None,
        )

    queries = safe(q.trigger_sample, f"{show(q.trigger_sample)} s")
    queries.append(late(takes_effect(model, q.trigger_sample + dt), f"the next sample {show(q.trigger_sample + dt)} s"))
    if model.spec.timing.takes_effect == "next_sample" and q.trigger_time != q.trigger_sample:
        # every request after the trigger completes after the sample it takes effect at
        queries += safe(q.trigger_time, f"{show(q.trigger_time)} s")
        queries.append(late(takes_effect(model, q.trigger_time) + dt, f"any instant after {show(q.trigger_time)} s"))
    text = (
        f"trigger = {trigger_rule(model)} = {show(q.trigger_time)} s; latest sample {show(q.trigger_sample)} s "
        f"(takes effect at {show(takes_effect(model, q.trigger_sample))} s; the next sample would be too late)"
    )
    return _outcome_result(TRIGGER, ctx, queries, text, lambda o: "the trigger time was not proved")


def _unknown_why(q) -> str:
    return "no exact horizon: " + ("; ".join(q.notes) if q.notes else "a constraint's exit time is not known exactly")


def check_trajectory(ctx: Context) -> Result | None:
    model, q = ctx.model, ctx.quantities
    stated = model.spec.trajectory  # the model's C(s) is built from it: both or neither
    if model.trajectory is None or stated is None:
        return None
    location = stated.location
    if q.trajectory_exit is None:
        return result(TRAJECTORY, None, Verdict.UNKNOWN, "no exact first-exit time for this trajectory", location=location)
    subs = dict(zip(model.symbols, model.trajectory))
    c = q.trajectory_exit.crossing
    upper = model.window if c.infinite else c.lo
    queries: list[Checked] = [
        (
            Query(
                f"admissible[{p.index}] holds on [0, {show(upper)}]",
                conjunction(S >= 0, S <= upper, p.expr.subs(subs) < 0),
                "unsat",
                (S,),
            ),
            None,
        )
        for p in model.pieces
    ]
    if c.infinite:
        return _outcome_result(
            TRAJECTORY,
            ctx,
            queries,
            f"C(s) never leaves A (checked on the window [0, {show(model.window)}])",
            lambda o: "could not prove that the trajectory stays in A",
            location,
        )
    # "out just after": some instant in (lo, hi] is outside A (a point query at hi could land
    # back inside when two roots are closer than the bracket)
    b = q.trajectory_exit.binding_piece()
    queries.append(
        (
            Query(
                f"admissible[{b}] fails in ({show(c.lo)}, {show(c.hi)}]",
                conjunction(S > c.lo, S <= c.hi, model.pieces[b].expr.subs(subs) < 0),
                "sat",
                (S,),
            ),
            None,
        )
    )
    text = f"C(s) leaves A at s = {show(c.exact)} (bracket [{show(c.lo)}, {show(c.hi)}]), binding '{model.pieces[b].constraint.text}'"
    return _outcome_result(TRAJECTORY, ctx, queries, text, lambda o: f"the exit time {show(c.exact)} was not proved", location)


def check_composition(ctx: Context) -> Result | None:
    model, q = ctx.model, ctx.quantities
    if model.shared_drift or len(model.pieces) < 2:
        return None
    if (skipped := not_applicable(COMPOSITION, ctx)) is not None:
        return skipped
    known = [c for c in q.tau_pieces if c is not None]
    binding = q.tau_star  # None exactly when some constraint's horizon is (`quantities.derive`)
    if len(known) < len(q.tau_pieces) or binding is None:
        return result(COMPOSITION, None, Verdict.UNKNOWN, "a constraint's horizon is not known exactly")
    queries, parts = [], []
    for p, c in zip(model.pieces, known):
        if c.infinite:
            parts.append(f"'{p.constraint.text}': inf")
            continue
        parts.append(f"'{p.constraint.text}': {show(c.exact)} s")
        queries.append(_from_reset(ctx, p.modulus(c.lo), (p.expr,), f"admissible[{p.index}] holds up to {show(c.lo)}", "unsat"))
        queries.append(_from_reset(ctx, p.modulus(c.hi), (p.expr,), f"admissible[{p.index}] can fail at {show(c.hi)}", "sat"))
    named = "none (every horizon is infinite)" if binding.piece is None else f"'{model.pieces[binding.piece].constraint.text}'"
    text = f"tau_i: {'; '.join(parts)}; tau = min = {show(binding.crossing.exact)} s, binding {named}"
    return _outcome_result(COMPOSITION, ctx, queries, text, lambda o: "the per-constraint horizons were not proved")
