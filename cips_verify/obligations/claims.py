"""Claims: the numbers an engineer already uses, proved or refuted (correction E1, Thm 4.8).

  - a claimed robust region (a trigger threshold such as gap >= 5.55) is sound when no drift
    from a sample inside it leaves A within dt + L_reg: the escape query of sampling safety
    with the claimed region in place of the computed one. A refutation is a trace whose
    values are re-checked exactly against the escape statement (`trace.checked_trace`).
  - a claimed trigger time T (request T seconds after each reset) is sound when the reset's
    worst case is still in A when the regeneration takes effect: at T + L_reg, or with
    `next_sample` at the first sample at or after it. A refutation is a drift from the reset
    re-checked exactly against the spec's constraint at that instant (`refutation.decide`).
Without an exactly checked witness the verdict is unknown, never refuted.
"""

from __future__ import annotations

import sympy

from ..backends.base import Query
from ..numbers import show
from ..quantities.derive import takes_effect
from ..spec.types import Claim
from .erosion import region_text
from .base import Budget, Context, Meta, Result, Verdict, ask, discharge, result
from .queries import displacement, escape, reach_from_reset
from .refutation import Decision, Witness, decide, refuted
from .trace import checked_trace, point_text
from .witness import model_values

REGION = Meta("claims.robust_region", "the claimed trigger threshold is sound", "Alg 2 Phase 1, Lem 4.2", "E1", "lem-4.2")
TRIGGER = Meta("claims.trigger_time", "the claimed open-loop trigger time is sound", "Thm 4.8", "E1, E10", "thm-4.8")


def check(ctx: Context) -> list[Result]:
    out = []
    for claim in ctx.model.spec.claims:
        out.append(_region(ctx, claim) if claim.kind == "robust_region" else _trigger(ctx, claim))
    return out


def _region(ctx: Context, claim: Claim) -> Result:
    model = ctx.model
    region = tuple(c.expr for c in claim.constraints)
    written = ", ".join(c.text for c in claim.constraints)
    queries = [escape(model, p, region, f"admissible[{p.index}] {p.constraint.text}") for p in model.pieces]
    budget = ctx.budget()
    outcome = discharge(ctx.backend, queries, budget)
    if outcome.verdict is Verdict.PROVED:
        return result(REGION, outcome, Verdict.PROVED, f"'{written}': no drift from a sample inside it leaves A before the regeneration lands",
                      location=claim.location)
    if outcome.verdict is not Verdict.REFUTED:
        return result(REGION, outcome, outcome.verdict, f"could not decide '{written}'", location=claim.location)
    query, answer = outcome.failed
    piece = model.pieces[queries.index(query)]
    # the clearest counterexample first (a sample on the claim's boundary, a full-length drift),
    # kept as the solver gave it once it passes the exact re-check; else the failed query's model
    clearest = ask(ctx.backend, escape(model, piece, region, query.name, clearest=region), budget)
    outcome.seconds = budget.spent()
    decision = None
    if clearest.status == "sat":
        decision, text, witness = checked_trace(model, piece, clearest, f"'{written}'", region, simplify=False)
    if decision is None or decision.witness is None:
        decision, text, witness = checked_trace(model, piece, answer, f"'{written}'", region)
    if decision.witness is None:
        return result(REGION, outcome, Verdict.UNKNOWN, f"the solver found an escape from '{written}', but {decision.reason}",
                      location=claim.location)
    robust = ctx.quantities.robust_region
    sound = f"; the sound region is {region_text(robust)}" if robust is not None else ""
    return result(REGION, outcome, Verdict.REFUTED, f"'{written}' is unsound{sound}", counterexample=text,
                  witness=witness, location=claim.location)


def _clearest(ctx: Context, clear: Query, budget: Budget) -> Decision | None:
    """The clearest counterexample, exactly checked: `clear` is the failed statement with more
    conditions (a sample on the claim's boundary, a drift of full length), so a model that
    passes the exact re-check of its formula is a witness of the statement as it stands. None
    when the solver gives no model, the budget has run out, or the model fails the re-check
    (the failed query's model is used)."""
    answer = ask(ctx.backend, clear, budget)
    if answer.status != "sat":
        return None
    decision = decide(clear.formula, model_values(answer, clear.variables))
    return decision if decision.witness is not None else None


def _trigger(ctx: Context, claim: Claim) -> Result:
    """A request at T takes effect at e(T) (`quantities.takes_effect`): T is sound iff the worst
    case from the reset is still in the closed A at e(T), on or off the sample grid."""
    model, q = ctx.model, ctx.quantities
    value = sympy.Rational(claim.value.numerator, claim.value.denominator)
    lands = takes_effect(model, value)
    when = f"takes effect at {show(lands)} s"
    if lands != value + model.latency:
        when = f"completes at {show(value + model.latency)} s and takes effect at the next sample, {show(lands)} s"
    queries = [reach_from_reset(model, p.modulus(lands), (p.expr,),
                     f"admissible[{p.index}] holds until the request at {show(value)} s takes effect", "unsat") for p in model.pieces]
    budget = ctx.budget()
    outcome = discharge(ctx.backend, queries, budget)
    latest = f"; the latest sound request is {show(q.trigger_time)} s" if q.trigger_time is not None else ""
    if outcome.verdict is Verdict.PROVED:
        return result(TRIGGER, outcome, Verdict.PROVED, f"a request {show(value)} s after each reset {when}, still in A{latest}",
                      location=claim.location)
    if outcome.verdict is not Verdict.REFUTED:
        return result(TRIGGER, outcome, outcome.verdict, f"could not decide the trigger time {show(value)} s", location=claim.location)
    query, answer = outcome.failed
    piece = model.pieces[queries.index(query)]
    full = reach_from_reset(model, piece.modulus(lands), (piece.expr,), query.name, "unsat", full=True)
    decision = _clearest(ctx, full, budget) or decide(query.formula, model_values(answer, query.variables))
    outcome.seconds = budget.spent()

    def text(w: Witness) -> str:
        u = w.point(displacement(model))
        start = model.reset_point or w.point(model.symbols)  # from a reset set: the worst reset the model found
        y = tuple(a + b for a, b in zip(start, u))
        return (f"trigger time {show(value)} s is too late{latest}: reset to {point_text(model, start)}; "
                f"request at t = {show(value)} s {when}, when a drift of {show(model.norm.value(u))} (the bound is "
                f"w({show(lands)}) = {show(piece.modulus(lands))}) can have reached {point_text(model, y)}: outside A "
                f"('{piece.constraint.text}' fails)")

    return refuted(TRIGGER, outcome, decision, text, f"the trigger time {show(value)} s may be too late", location=claim.location)
