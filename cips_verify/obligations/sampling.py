"""Inter-sample and latency safety of the closed-loop engine (Lem 4.2, Alg 2; corrections E1, E2).

From any sample in the robust region (a sample that does not trigger), every admissible drift
stays in A for the whole blind time dt + L_reg: until the next sample, and then until a
regeneration requested there takes effect. This is the formula with time in it: for every
delta in [0, dt + L_reg] and |u| <= w(delta), x + u stays in each admissible constraint.
Exact evidence first: an exact erosion certificate at r_i (balls above 2-D, SOS
inner sets), or the exact rule of the piece's erosion (`queries.argued`), decides it, since the
robust region lies in the piece's certified or eroded region and w(delta) <= w(dt + L_reg)
(drift.modulus); z3 decides what no exact argument covers.
"""

from __future__ import annotations

import sympy

from ..model import Model, Piece
from ..foundation.numbers import show
from .base import Context, Meta, Result, Verdict, discharge, result
from .queries import escape, ruled
from .sos_erosion import certified, evidence
from .trace import checked_trace

# why an erosion certificate at r_i = w_i(dt + L_reg) also covers every shorter drift
MONOTONE = "; every delta <= dt + L_reg has w(delta) <= r_i since w is non-decreasing (drift.modulus)"
SAFETY = Meta(
    "sampling.latency_safety", "no drift leaves A before a requested regeneration lands", "Lem 4.2, Alg 2", "E1, E2", "lem-4.2"
)


def own_share(
    model: Model, piece: Piece, region: tuple[sympy.Expr, ...], members: frozenset[sympy.Expr]
) -> tuple[sympy.Expr, ...]:
    """The piece's own exact erosion when it is part of `region`, else the whole region.

    The robust region lies in each piece's share, so an escape that is impossible from the
    share is impossible from the region: one small query per constraint instead of m queries
    that each carry all m constraints (for speed). Asking from the share only ever makes the
    question weaker (more sat), never unsound; a sat answer is asked again with the region.
    `members` is `region` as a set, made once for all pieces (once per piece, it made the
    obligation quadratic: 22 s of 10^4 bounds).
    """
    eroded = piece.eroded(model.radius(piece))
    share = tuple(e for e in eroded or () if e.free_symbols)
    if not share or not all(e in members for e in share):  # an empty region is (-1,): no share of it
        return region
    return share


def check(ctx: Context) -> Result:
    model, q = ctx.model, ctx.quantities
    if q.robust_region is None:
        return result(SAFETY, None, Verdict.UNKNOWN, "no exact robust region (needs SOS under-approximation)")
    queries, pieces, exact = [], [], []
    members = frozenset(q.robust_region)
    for p in model.pieces:
        share = own_share(model, p, q.robust_region, members)
        query = escape(model, p, share, f"admissible[{p.index}] {p.constraint.text}")
        found = evidence(ctx, p, q.radii[p.index])
        # the robust region lies in the certified region (or the share), and w(delta) <= r_i
        sent = certified(ctx, p, query, *found, q.radii[p.index], MONOTONE) if found is not None else None
        if sent is None or sent.status != "unsat":
            sent = ruled(model, p, query, share, q.radii[p.index], MONOTONE)
        if sent is not None and sent.status == "unsat":
            exact.append(sent)
            continue
        queries.append(query)
        pieces.append(p)
    budget = ctx.budget()
    outcome = discharge(ctx.backend, queries, budget)
    if outcome.verdict is not Verdict.PROVED:  # a share alone is weaker: ask again with the whole region
        queries = [escape(model, p, q.robust_region, query.name) for p, query in zip(pieces, queries)]
        first = outcome.seconds
        outcome = discharge(ctx.backend, queries, budget)
        outcome.seconds += first
    outcome.sent[:0] = exact
    outcome.seconds += sum(s.seconds for s in exact)
    blind = f"dt + L_reg = {show(model.sample_period)} + {show(model.effective_latency)} s"
    if outcome.verdict is Verdict.PROVED:
        how = f" ({'; '.join(sorted({s.engine.removesuffix(MONOTONE) for s in exact}))}{MONOTONE})" if exact else ""
        return result(
            SAFETY, outcome, Verdict.PROVED, f"from every non-triggering sample, A holds for the blind time {blind}{how}"
        )
    if outcome.verdict is Verdict.REFUTED:
        query, answer = outcome.failure()
        piece = pieces[queries.index(query)]
        decision, text, witness = checked_trace(model, piece, answer, "the robust region", q.robust_region)
        if decision.witness is None:
            return result(SAFETY, outcome, Verdict.UNKNOWN, f"the solver found an escape, but {decision.reason}")
        return result(
            SAFETY,
            outcome,
            Verdict.REFUTED,
            "a sample in the robust region can still leave A",
            counterexample=text,
            witness=witness,
        )
    return result(SAFETY, outcome, outcome.verdict, f"could not decide safety over the blind time {blind}")
