"""The regeneration axiom and latency feasibility (Axiom 1, Thm 4.8; ERRATA E6).

Axiom 1, corrected: every reset lies in the relative interior of A (-) w(dt + L_reg), i.e.
strictly inside every eroded admissible constraint (the space's own domain constraints need
only hold). Thm 4.8 also needs L_reg <= tau_dt(reset), which does not follow from the axiom.
"""

from __future__ import annotations

import sympy

from ..backends.base import Query
from ..numbers import show
from .base import Context, Meta, Result, Verdict, discharge, result
from .trace import point_text
from .witness import model_values

AXIOM = Meta("regeneration.axiom", "every reset lies in the relative interior of the robust region", "Axiom 1", "E6", "thm-4.8")
LATENCY = Meta("regeneration.latency", "the latency fits the sampled horizon: L_reg <= tau_dt(reset)", "Thm 4.8 (5)", "E6", "thm-4.8")


def check_axiom(ctx: Context) -> Result:
    model, q = ctx.model, ctx.quantities
    location = model.spec.reset.location
    if q.robust_region is None:
        return result(AXIOM, None, Verdict.UNKNOWN, "no exact robust region (needs SOS under-approximation)", location=location)
    x = model.symbols
    outside = sympy.Or(sympy.Not(model.in_domain(x)), *[e <= 0 for e in q.robust_region])
    if model.reset_point is not None:
        at = dict(zip(x, model.reset_point))
        queries = [Query("the reset point", outside.subs(at), "unsat")]
        where = point_text(model, model.reset_point)
    else:
        inside_set = sympy.And(*[(c.expr >= 0) if c.relation == ">=" else sympy.Eq(c.expr, 0) for c in model.reset_set])
        queries = [Query("the reset set is non-empty", inside_set, "sat", x),
                   Query("every point of the reset set", sympy.And(inside_set, outside), "unsat", x)]
        where = "every point of the reset set"
    outcome = discharge(ctx.backend, queries, ctx.timeout_s)
    if outcome.verdict is Verdict.PROVED:
        return result(AXIOM, outcome, Verdict.PROVED, f"{where} is strictly inside the robust region", location=location)
    if outcome.verdict is Verdict.REFUTED:
        query, answer = outcome.failed
        if query.expect == "sat":
            text = "the reset set is empty"
        else:
            bad = model.reset_point or tuple(model_values(answer, x).get(s, sympy.Integer(0)) for s in x)
            text = (f"{point_text(model, bad)} is not strictly inside the robust region: after such a reset the "
                    "first sample may already request again (Axiom 1 needs the interior)")
        return result(AXIOM, outcome, Verdict.REFUTED, text, counterexample=text, location=location)
    return result(AXIOM, outcome, outcome.verdict, "could not decide whether the reset is inside the robust region", location=location)


def check_latency(ctx: Context) -> Result:
    model, q = ctx.model, ctx.quantities
    location = model.spec.location_of("timing.latency")
    if q.tau_dt is None and q.tau_robust is not None and q.tau_robust.crossing.infinite:
        return result(LATENCY, None, Verdict.PROVED, "tau_dt = inf: the reset never leaves the robust region, so any latency fits",
                      location=location)
    if q.tau_dt is None:
        return result(LATENCY, None, Verdict.UNKNOWN, "tau_dt(reset) is not known (see horizon.sampled)", location=location)
    latency = model.effective_latency
    gap = f"; requests are at least {show(q.min_inter_request)} s apart in the closed loop" if q.min_inter_request else ""
    if model.effective_latency != model.latency:
        gap += f" (effective latency {show(latency)} s: regenerations take effect on the next sample)"
    if latency <= q.tau_dt:  # exact rational comparison
        return result(LATENCY, None, Verdict.PROVED, f"L_reg = {show(latency)} s <= tau_dt = {show(q.tau_dt)} s{gap}", location=location)
    text = (f"L_reg = {show(latency)} s exceeds tau_dt = {show(q.tau_dt)} s: a regeneration requested at the "
            "first failing sample lands after the reset could have left the robust region")
    return result(LATENCY, None, Verdict.REFUTED, text, counterexample=text, location=location)
