"""The robust region A (-) r with r = w(dt + L_reg) (Def 3.2 as corrected by ERRATA E1, E7).

Each admissible constraint is eroded exactly by its shape's rule (model.erosion) and the
result is proved sound by the solver, one query per constraint: no x in the eroded constraint
and u with |u| <= r_i has x + u outside it (above 2-D, by an exact identity certificate where
one exists). Constraints without an exact rule are under-approximated by SOS (erosion.sos). Erosion distributes over intersection exactly, so
the robust region is sound when every piece is. ERRATA E6: the region must also have interior.
"""

from __future__ import annotations

import sympy

from ..backends.base import Query
from ..model.erosion import NotExact
from ..numbers import constraint_text, show
from .base import Context, Meta, Result, Verdict, discharge, result
from .sos_erosion import certified, evidence, inclusion
from .witness import model_values

SOUNDNESS = Meta("erosion.soundness", "the robust region A (-) w(dt + L_reg) is sound", "Def 3.2", "E1, E7", "lem-4.2")
INTERIOR = Meta("erosion.interior", "the robust region has non-empty interior", "Axiom 1", "E6", "lem-4.2")


def region_text(exprs: tuple[sympy.Expr, ...]) -> str:
    if any(not e.free_symbols for e in exprs):
        return "empty"
    return ", ".join(constraint_text(e) for e in exprs)


def check_soundness(ctx: Context) -> Result | None:
    """The exact pieces; pieces without an exact rule are `erosion.sos`'s (None if that is all).

    Above 2-D, where nlsat times out on balls, a piece with an exact identity certificate
    (triangle inequality, Cauchy-Schwarz) is decided by the exact checker instead of z3.
    """
    model, q = ctx.model, ctx.quantities
    queries, methods, exact = [], [], []
    for piece, radius in zip(model.pieces, q.radii):
        if isinstance(piece.erosion, NotExact):
            continue
        eroded = piece.eroded(radius)
        query = inclusion(ctx, piece, eroded, radius, f"admissible[{piece.index}] {piece.constraint.text}")
        found = evidence(ctx, piece, radius)
        if found is not None:
            sent = certified(ctx, piece, query, *found, radius)
            if sent.status == "unsat":
                exact.append(sent)
                methods.append(f"{piece.erosion.method}, {sent.engine}")
                continue
        queries.append(query)
        methods.append(piece.erosion.method)
    if not methods:
        return None
    outcome = discharge(ctx.backend, queries, ctx.timeout_s)
    outcome.sent[:0] = exact
    outcome.seconds += sum(s.seconds for s in exact)
    radii = ", ".join(sorted({show(r) for r in q.radii}))
    summary = f"r = {radii}; robust region {region_text(q.robust_region)}"
    if outcome.verdict is Verdict.PROVED:
        return result(SOUNDNESS, outcome, Verdict.PROVED, summary + f" ({'; '.join(sorted(set(methods)))})")
    if outcome.verdict is Verdict.REFUTED:  # a wrong erosion rule: a bug of ours, shown plainly
        query, answer = outcome.failed
        values = model_values(answer, query.variables)
        cex = ", ".join(f"{k.name} = {show(v)}" for k, v in values.items())
        return result(SOUNDNESS, outcome, Verdict.REFUTED, f"{query.name}: the eroded constraint is unsound", counterexample=cex)
    return result(SOUNDNESS, outcome, outcome.verdict, summary + "; the solver could not decide soundness")


def check_interior(ctx: Context) -> Result:
    model, q = ctx.model, ctx.quantities
    if q.robust_region is None:
        return result(INTERIOR, None, Verdict.UNKNOWN, "no exact robust region (needs SOS under-approximation)")
    x = model.symbols
    strict = sympy.And(model.in_domain(x), *[e > 0 for e in q.robust_region])
    constants = [e for p, r in zip(model.pieces, q.radii) for e in (p.eroded(r) or ()) if not e.free_symbols]
    query = Query("a point strictly inside every eroded constraint", sympy.And(strict, *[c > 0 for c in constants]), "sat", x)
    outcome = discharge(ctx.backend, [query], ctx.timeout_s)
    if outcome.verdict is Verdict.PROVED:
        values = model_values(outcome.answers[0], x)
        point = ", ".join(f"{s.name} = {show(values.get(s, sympy.Integer(0)))}" for s in x)
        return result(INTERIOR, outcome, Verdict.PROVED, f"e.g. {point} is an interior point")
    if outcome.verdict is Verdict.REFUTED:
        radii = ", ".join(sorted({show(r) for r in q.radii}))
        text = (f"A eroded by r = {radii} has empty interior ({region_text(q.robust_region) or 'empty'}): "
                "no reset can lie inside it; sample faster, cut the latency, or tighten the drift bound")
        return result(INTERIOR, outcome, Verdict.REFUTED, text, counterexample=text,
                      location=model.spec.location_of("timing"))
    return result(INTERIOR, outcome, outcome.verdict, "could not decide whether the robust region has interior")
