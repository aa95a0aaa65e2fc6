"""The robust region A (-) r with r = w(dt + L_reg) (Def 3.2 with corrections E1, E7).

Each admissible constraint is eroded exactly by its shape's rule (model.erosion) and the
result is proved sound one query per constraint: no x in the eroded constraint and u with
|u| <= r_i has x + u outside it. Exact evidence decides first: an identity
certificate above 2-D, else the rule's own argument checked exactly (`queries.argued`); the
solver decides the rest. Constraints without an exact rule are under-approximated by SOS
(erosion.sos). Erosion distributes over intersection exactly, so the robust region is sound
when every piece is. correction E6: the region must also have interior;
only the exact rules can show it has none (an SOS inner set is smaller than A (-) r).
"""

from __future__ import annotations

import time
from fractions import Fraction

import sympy

from ..backends.base import Query
from ..model.erosion import NotExact
from ..model.logic import conjunction
from ..model.model import above
from ..model.shapes import bounding_box
from ..foundation.numbers import listing, show
from ..sos.polys import to_terms
from .base import Context, Meta, Outcome, Result, Sent, Verdict, decided, discharge, result
from .refutation import Witness, absence, decide, refuted, sign, truth
from .queries import moved, ruled
from .regeneration import reset_interior
from .sos_erosion import certified, evidence, inclusion
from .trace import point_text
from .witness import model_values

SOUNDNESS = Meta("erosion.soundness", "the robust region A (-) w(dt + L_reg) is sound", "Def 3.2", "E1, E7", "lem-4.2")
INTERIOR = Meta("erosion.interior", "the robust region has non-empty interior", "Axiom 1", "E6", "lem-4.2")


def region_text(exprs: tuple[sympy.Expr, ...] | None) -> str:
    """The robust region as a report writes it; None (a constraint's SOS inner set was not
    found, so the region is not known) says so."""
    if exprs is None:
        return "not known (a constraint without an exact rule has no certified SOS inner set: see erosion.sos)"
    if any(not e.free_symbols for e in exprs):
        return "empty"
    return listing(exprs)


def check_soundness(ctx: Context) -> Result | None:
    """The exact pieces; pieces without an exact rule are `erosion.sos`'s (None if that is all).

    Exact evidence first, the solver second: above 2-D a piece with an exact
    identity certificate (triangle inequality, Cauchy-Schwarz) is decided by the exact checker,
    which the re-checker re-verifies; otherwise a piece whose eroded constraints are the
    premises of its rule, read again from its polynomial and compared exactly (`queries.argued`:
    Hoelder for a halfspace, the triangle inequality for a ball or ball complement of the norm,
    the vertex rule for a convex constraint under a polyhedral norm), is proved by that rule.
    Only the rest go to z3 (a domain-relative erosion, whose Max/Min form no rule reads).
    """
    model, q = ctx.model, ctx.quantities
    queries, methods, exact = [], [], []
    for piece, radius in zip(model.pieces, q.radii):
        if isinstance(piece.erosion, NotExact):
            continue
        query = inclusion(ctx, piece, piece.eroded_exactly(radius), radius, f"admissible[{piece.index}] {piece.constraint.text}")
        sent = exact_evidence(ctx, piece, radius, query)
        if sent is not None:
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
        query, answer = outcome.failure()
        decision = decide(query.formula, model_values(answer, query.variables))

        def text(w: Witness) -> str:
            values = ", ".join(f"{k.name} = {show(v)}" for k, v in w.values)
            return f"{query.name}: the eroded constraint is unsound: {values} (x in it, |u| <= r, x + u outside A)"

        return refuted(SOUNDNESS, outcome, decision, text, f"{query.name}: the solver says the eroded constraint is unsound")
    return result(SOUNDNESS, outcome, outcome.verdict, summary + "; the solver could not decide soundness")


def exact_evidence(ctx: Context, piece, radius: sympy.Expr, query: Query) -> Sent | None:
    """The exact proof (no solver) that a piece with an exact rule erodes soundly at `radius`:
    its identity certificate, else its rule's own argument (`queries.ruled`); None where
    neither applies. `query` is the inclusion it decides (`sos_erosion.inclusion`). Shared with
    `claims`, whose exact rule holds a claim against the shares this proves sound."""
    found = evidence(ctx, piece, radius)
    sent = certified(ctx, piece, query, *found, radius) if found is not None else None
    if sent is None or sent.status != "unsat":
        sent = ruled(ctx.model, piece, query, tuple(e for e in piece.eroded(radius) if e.free_symbols), radius)
    return sent if sent is not None and sent.status == "unsat" else None


def _reset_inside(
    ctx: Context, point: tuple[sympy.Rational, ...], region: tuple[sympy.Expr, ...], constants: list[sympy.Expr]
) -> Outcome | None:
    """The reset point strictly inside every eroded constraint, decided exactly (plain numbers at
    the point, no solver): then it is an interior point of the robust region. The fallback when
    the solver's query does not answer in the budget: at 10^4 constraints building it takes the
    whole budget (for speed); the solver's own point is printed whenever it answers."""
    model = ctx.model
    started = time.monotonic()
    x = model.symbols
    if model.in_domain(point) is not sympy.true or not all(sign(moved(e, x, point)) == 1 for e in region):
        return None
    if not all(sign(c) == 1 for c in constants):
        return None
    query = Query("the reset point is strictly inside every eroded constraint", sympy.true, "sat")
    seconds = time.monotonic() - started
    return Outcome(
        Verdict.PROVED, [decided(query, "sat", "exact", seconds, "the reset point substituted exactly")], seconds=seconds
    )


def _covered(ctx: Context) -> Result | None:
    """A ⊖ r shown empty by one constraint without an exact rule (`sos.cover`: every point of a
    box holding it is within r_i of a rational point outside it, checked exactly), without a
    domain: then no reset lies in its interior. None where no cover is found."""
    from ..sos.cover import cover  # numpy: only for a constraint without an exact rule

    model, q = ctx.model, ctx.quantities
    if model.domain or q.radii is None:
        return None
    started = time.monotonic()
    for piece, radius in zip(model.pieces, q.radii):
        if not isinstance(piece.erosion, NotExact):
            continue
        g, box, low = to_terms(piece.expr, model.symbols), bounding_box(piece.expr, model.symbols), _rational_below(radius)
        if g is None or box is None or low is None:
            continue
        fractions = tuple((Fraction(int(a.p), int(a.q)), Fraction(int(b.p), int(b.q))) for a, b in box)
        found = cover(
            g,
            fractions,
            model.norm,
            low,
            lambda v, b: (
                truth(
                    model.norm.within(
                        tuple(sympy.Rational(c.numerator, c.denominator) for c in v), sympy.Rational(b.numerator, b.denominator)
                    )
                )
                is True
            ),
        )
        if found is None:
            continue
        text = (
            f"A eroded by r = {show(radius)} is empty: every point of '{piece.constraint.text}' is within r of a point "
            f"outside it ({found.describe(tuple(s.name for s in model.symbols))}): no reset can lie inside it; "
            "sample faster, cut the latency, or tighten the drift bound"
        )
        query = Query(
            f"admissible[{piece.index}]: an exact cover of its box by cells within r of outside points", sympy.true, "sat"
        )
        seconds = time.monotonic() - started
        outcome = Outcome(
            Verdict.REFUTED, [decided(query, "sat", "exact cover (rational arithmetic)", seconds, text)], seconds=seconds
        )
        return absence(INTERIOR, outcome, text, location=model.spec.location_of("timing"))
    return None


def _rational_below(value: sympy.Expr) -> Fraction | None:
    """value itself when rational, else a rational a little below it (exact comparison)."""
    if value.is_Rational:
        return Fraction(int(value.p), int(value.q))
    low = sympy.Rational(sympy.floor(value * 10**9), 10**9)
    return Fraction(int(low.p), int(low.q)) if low > 0 and sign(value - low) == 1 else None


def check_interior(ctx: Context) -> Result:
    """Proved by a point strictly inside the robust region (it lies in the true erosion), or
    directly by the reset (`regeneration.reset_interior`). Refuted only when every piece has an
    exact rule, so that the robust region IS the true erosion; an SOS inner set with no interior
    is an under-approximation, which refutes nothing."""
    model, q = ctx.model, ctx.quantities
    x = model.symbols
    outcome = None
    budget = ctx.budget()  # one budget for the interior point and the reset's probes
    if q.robust_region is not None:
        constants = [e for p, r in zip(model.pieces, q.radii) for e in (p.eroded(r) or ()) if not e.free_symbols]
        strict = conjunction(
            model.in_domain(x), *[above(e) for e in q.robust_region], *[c > 0 for c in constants]
        )  # one flattening
        query = Query("a point strictly inside every eroded constraint", strict, "sat", x)
        outcome = discharge(ctx.backend, [query], budget)
        if outcome.verdict is Verdict.PROVED:
            values = model_values(outcome.answers[0], x)
            point = ", ".join(f"{s.name} = {show(values.get(s, sympy.Integer(0)))}" for s in x)
            return result(INTERIOR, outcome, Verdict.PROVED, f"e.g. {point} is an interior point")
        start = model.reset_point  # None for a reset set: no one point to try
        reset = (
            None if outcome.verdict is Verdict.REFUTED or start is None else _reset_inside(ctx, start, q.robust_region, constants)
        )
        if reset is not None and start is not None:
            return result(
                INTERIOR,
                reset,
                Verdict.PROVED,
                f"the reset {point_text(model, start)} is an interior point: strictly inside every "
                f"eroded constraint, checked exactly (the solver's query: {outcome.answers[0].status})",
            )
        # exact rules relative to the domain: only then is the robust region A (-) r itself
        exact = not any(isinstance(p.erosion, NotExact) or not p.erosion.exact for p in model.pieces)
        if outcome.verdict is Verdict.REFUTED and exact:  # exact rules: the robust region is A (-) r itself
            radii = ", ".join(sorted({show(r) for r in q.radii}))
            return absence(
                INTERIOR,
                outcome,
                f"A eroded by r = {radii} has empty interior ({region_text(q.robust_region) or 'empty'}): "
                "no reset can lie inside it; sample faster, cut the latency, or tighten the drift bound",
                location=model.spec.location_of("timing"),
            )
    if model.reset_point is not None:
        direct = reset_interior(ctx, budget)
        if direct.verdict is Verdict.PROVED:
            return result(
                INTERIOR,
                direct.outcome,
                Verdict.PROVED,
                f"the reset {point_text(model, model.reset_point)} is an interior point: every point within "
                f"r of it is strictly inside A (see regeneration.axiom)",
            )
    empty = _covered(ctx)
    if empty is not None:
        return empty
    if outcome is None:
        why = "no exact robust region (needs SOS under-approximation)"
    elif outcome.verdict is Verdict.REFUTED:
        why = (
            "the robust region we computed (an SOS inner set, or the R^n erosion inside the domain) has no "
            "interior point, but it under-approximates A (-) r, so this refutes nothing about A (-) r itself"
        )
    else:
        why = "could not decide whether the robust region has interior"
    if model.reset_point is not None:
        why += "; nor is the reset a proved interior point"
    verdict = Verdict.ERROR if outcome is not None and outcome.verdict is Verdict.ERROR else Verdict.UNKNOWN
    return result(INTERIOR, outcome, verdict, why)
