"""Inter-sample and latency safety of the closed-loop engine (Lem 4.2, Alg 2; ERRATA E1, E2).

From any sample in the robust region (a sample that does not trigger), every admissible drift
stays in A for the whole blind time dt + L_reg: until the next sample, and then until a
regeneration requested there takes effect. This is the formula with time in it: for every
delta in [0, dt + L_reg] and |u| <= w(delta), x + u stays in each admissible constraint.
"""

from __future__ import annotations

from ..numbers import show
from .base import Context, Meta, Result, Verdict, discharge, result
from .queries import escape
from .trace import escape_trace

SAFETY = Meta("sampling.latency_safety", "no drift leaves A before a requested regeneration lands", "Lem 4.2, Alg 2", "E1, E2", "lem-4.2")


def check(ctx: Context) -> Result:
    model, q = ctx.model, ctx.quantities
    if q.robust_region is None:
        return result(SAFETY, None, Verdict.UNKNOWN, "no exact robust region (needs SOS under-approximation)")
    queries = [escape(model, p, q.robust_region, f"admissible[{p.index}] {p.constraint.text}") for p in model.pieces]
    outcome = discharge(ctx.backend, queries, ctx.timeout_s)
    blind = f"dt + L_reg = {show(model.sample_period)} + {show(model.effective_latency)} s"
    if outcome.verdict is Verdict.PROVED:
        return result(SAFETY, outcome, Verdict.PROVED, f"from every non-triggering sample, A holds for the blind time {blind}")
    if outcome.verdict is Verdict.REFUTED:
        query, answer = outcome.failed
        piece = model.pieces[queries.index(query)]
        text, witness = escape_trace(model, piece, answer, "the robust region")
        return result(SAFETY, outcome, Verdict.REFUTED, "a sample in the robust region can still leave A", counterexample=text, witness=witness)
    return result(SAFETY, outcome, outcome.verdict, f"could not decide safety over the blind time {blind}")
