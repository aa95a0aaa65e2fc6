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

import time
from collections.abc import Callable

import sympy

from ..backends.base import Answer, Query
from ..model.erosion import NotExact
from ..model.logic import conjunction
from ..model.model import Model, at_least, below
from ..foundation.names import smt_name
from ..sos import containment
from ..sos.escape import search
from ..sos.polys import to_terms
from ..foundation.numbers import show
from ..quantities.derive import latest_request, takes_effect
from ..spec.types import Claim
from . import sos_horizons
from .erosion import exact_evidence, region_text
from .base import Budget, Context, Meta, Outcome, Result, Sent, Verdict, ask, decided, discharge, result, sent
from .queries import DELTA, displacement, escape, reach_from_reset
from .refutation import Decision, Witness, decide, refuted, sign, truth
from .sos_erosion import certified, inclusion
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
    budget = ctx.budget()
    exact = _exact_region(ctx, claim, region, written, budget)
    if exact is not None:
        return exact
    queries = [escape(model, p, region, f"admissible[{p.index}] {p.constraint.text}") for p in model.pieces]
    outcome = discharge(ctx.backend, queries, budget)
    if outcome.verdict is Verdict.PROVED:
        return result(
            REGION,
            outcome,
            Verdict.PROVED,
            f"'{written}': no drift from a sample inside it leaves A before the regeneration lands",
            location=claim.location,
        )
    if outcome.verdict is not Verdict.REFUTED:
        claimed = containment.read(region, model.symbols, model.norm) if len(model.symbols) > 1 and not model.domain else None
        found = None if claimed is None else _escape(ctx, claim, claimed, region, written, budget)
        return found or result(REGION, outcome, outcome.verdict, f"could not decide '{written}'", location=claim.location)
    query, answer = outcome.failure()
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
        return result(
            REGION,
            outcome,
            Verdict.UNKNOWN,
            f"the solver found an escape from '{written}', but {decision.reason}",
            location=claim.location,
        )
    return _unsound(ctx, claim, written, outcome, text, witness)


def _unsound(ctx: Context, claim: Claim, written: str, outcome: Outcome, text: str, witness) -> Result:
    """REFUTED with the exactly checked trace, and the sound region beside it."""
    robust = ctx.quantities.robust_region
    sound = f"; the sound region is {region_text(robust)}" if robust is not None else ""
    return result(
        REGION,
        outcome,
        Verdict.REFUTED,
        f"'{written}' is unsound{sound}",
        counterexample=text,
        witness=witness,
        location=claim.location,
    )


def _exact_region(ctx: Context, claim: Claim, region: tuple[sympy.Expr, ...], written: str, budget: Budget) -> Result | None:
    """The claim above 1-D decided without the escape query (which times out there): proved when it
    lies in every share of A (-) r that exact evidence proves sound (`containment`: a bounded
    polytope's vertices, a ball's triangle inequality or least value on a face; an SOS inner
    set's q by a solver query about the claim alone, no drift in it), refuted only by a sample
    of the claim and a drift leaving A, both exact (`escape.search`, re-checked and told by
    `trace.checked_trace`). None, and the escape query decides, where no rule reads the claim
    or the shares, or an exact share does not hold the claim (a counterexample exists, and the
    solver finds one at once; `_region` searches itself when it does not answer); an SOS inner
    set that does not hold it, without an exact escape, is unknown (the solver's escape query
    about a quartic times out)."""
    model, q = ctx.model, ctx.quantities
    if len(model.symbols) < 2 or model.domain or any(c.relation != ">=" for c in claim.constraints) or q.radii is None:
        return None
    claimed = containment.read(region, model.symbols, model.norm)
    if claimed is None:
        return None
    outcome = Outcome(Verdict.PROVED)
    how = set()
    for piece, radius in zip(model.pieces, q.radii):
        found = _inside_share(ctx, claimed, region, piece, radius, budget)
        if found is None or not isinstance(piece.erosion, NotExact) and found[0] is not True:
            return None  # the escape query decides (it finds a counterexample quickly), then `_escape`
        if found[0] is not True:
            escaped = _escape(ctx, claim, claimed, region, written, budget)
            if escaped is not None:
                return escaped
            outcome.verdict = Verdict.UNKNOWN
            outcome.sent += found[1]
            how.add(found[2])
            continue
        statement = escape(model, piece, region, f"admissible[{piece.index}] {piece.constraint.text}")
        outcome.sent += [
            *found[1],
            decided(
                statement, "unsat", f"exact rule: the claim lies in a share proved sound ({found[2]}), by the lemmas above", 0.0
            ),
        ]
        how.add(found[2])
    outcome.seconds = budget.spent()
    if outcome.verdict is Verdict.UNKNOWN:
        return result(
            REGION,
            outcome,
            Verdict.UNKNOWN,
            f"could not decide '{written}': {'; '.join(sorted(how))}; no exact sample and drift leaving A was found either",
            location=claim.location,
        )
    return result(
        REGION,
        outcome,
        Verdict.PROVED,
        f"'{written}' lies inside every share of A (-) r, each proved sound "
        f"exactly ({'; '.join(sorted(how))}): no drift from a sample inside it leaves A before the regeneration "
        "lands",
        location=claim.location,
    )


def _inside_share(
    ctx: Context, claimed, region: tuple[sympy.Expr, ...], piece, radius: sympy.Expr, budget: Budget
) -> tuple[bool, list, str] | None:
    """Whether the claim lies in the piece's share, with the evidence (the share proved sound,
    then each containment) and how; None where the share has no exact evidence or a
    containment has no rule. An SOS inner set under-approximates the share: False there is
    no refutation (the caller looks for an escape, or says unknown)."""
    model = ctx.model
    x = model.symbols
    name = f"admissible[{piece.index}] {piece.constraint.text}"
    if isinstance(piece.erosion, NotExact):
        sp = next((s for s in ctx.quantities.sos if s.index == piece.index), None)
        if sp is None or sp.inner is None or sp.inner.certificate is None:
            return None
        shares = sp.constraints
        sound: Sent | None = certified(
            ctx, piece, inclusion(ctx, piece, shares, sp.radius, name), sp.inner.certificate, shares, sp.radius
        )
        what = f"{name}: inside its certified SOS inner set"
    else:
        shares = piece.eroded_exactly(radius)  # the branch above takes the pieces without an exact rule
        sound = exact_evidence(ctx, piece, radius, inclusion(ctx, piece, shares, radius, name))
        what = f"{name}: {piece.erosion.method}"
    if sound is None or sound.status != "unsat":
        return None
    sents = [sound]
    for k, e in enumerate(shares):
        started = time.monotonic()
        # a lemma about the claim and the share, named apart from the statement (`_exact_region`
        # records that under the constraint's name: the escape query, decided by these lemmas)
        query = Query(
            f"the claim lies in share {k} of admissible {piece.index}",
            conjunction(*[at_least(c) for c in region], below(e)),
            "unsat",
            x,
        )
        inside = containment.inside(claimed, e, x, model.norm, sign)
        if inside is not None:
            rule = "vertices" if isinstance(claimed, containment.Polytope) else "triangle inequality / least value on a face"
            sents.append(decided(query, "unsat" if inside else "sat", f"exact rule: {rule}", time.monotonic() - started))
            if not inside:
                return False, sents, what
            continue
        if not isinstance(piece.erosion, NotExact):
            return None
        answer = ask(ctx.backend, query, budget)
        sents.append(sent(query, answer))
        if answer.status != "unsat":
            return False, sents, f"{name}: the claim is not shown inside its SOS inner set ({answer.status})"
    return True, sents, what


def _violates(model: Model, g: sympy.Expr) -> Callable[[tuple[sympy.Rational, ...]], bool]:
    """y -> g(y) < 0, decided exactly: the point y is outside the constraint g >= 0."""
    return lambda y: sign(g.subs(dict(zip(model.symbols, y)))) == -1


def _escape(ctx: Context, claim: Claim, claimed, region: tuple[sympy.Expr, ...], written: str, budget: Budget) -> Result | None:
    """A refutation from an exact sample of the claim and an exact drift leaving A (`escape.search`),
    re-checked against the escape statement and told as a trace; None when none is found."""
    model = ctx.model
    tries = [(piece, starts) for starts in containment.candidates(claimed, model.norm) for piece in model.pieces]
    for piece, starts in tries:
        g = to_terms(piece.expr, model.symbols)
        if g is None:
            continue
        radius = model.radius(piece)
        found = search(
            g, starts, model.norm, radius, lambda u, b: truth(model.norm.within(u, b)) is True, _violates(model, piece.expr)
        )
        if found is None:
            continue
        p, u = found
        values = (*zip(model.symbols, p), *zip(displacement(model), u), (DELTA, model.blind_time))
        answer = Answer("sat", 0.0, "", "exact search", tuple((smt_name(s), str(v)) for s, v in values))
        decision, text, witness = checked_trace(model, piece, answer, f"'{written}'", region, simplify=False)
        if decision.witness is None:
            continue
        query = escape(model, piece, region, f"admissible[{piece.index}] {piece.constraint.text}")
        outcome = Outcome(
            Verdict.REFUTED,
            [decided(query, "sat", "exact witness (rational arithmetic)", budget.spent(), text)],
            seconds=budget.spent(),
        )
        return _unsound(ctx, claim, written, outcome, text, witness)
    return None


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


def _latest(ctx: Context) -> str:
    """The latest sound request, as far as it is known: exactly, or where tau* is only a
    certified bracket (an SOS lower end), the range it lies in; the trigger derived from the
    lower end is then the latest request *proved* sound, not the latest sound one, and a
    claim later than it can still be proved (by its own query)."""
    q, model = ctx.quantities, ctx.model
    if q.trigger_time is None:
        return ""
    if q.tau_star is None or not sos_horizons.applies(ctx) or not sos_horizons.bracket_only(ctx, q.tau_star.binding_piece()):
        return f"; the latest sound request is {show(q.trigger_time)} s"
    c = q.tau_star.crossing
    return (
        f"; tau* is known only as the certified bracket [{show(c.lo)}, {show(c.hi)}] s, so the latest sound request "
        f"lies in [{show(q.trigger_time)}, {show(latest_request(model, c.hi))}] s (requests up to {show(q.trigger_time)} s "
        "are proved sound from its lower end)"
    )


def _trigger(ctx: Context, claim: Claim) -> Result:
    """A request at T takes effect at e(T) (`quantities.takes_effect`): T is sound iff the worst
    case from the reset is still in the closed A at e(T), on or off the sample grid."""
    model = ctx.model
    if claim.value is None:  # not from the parser, which gives every trigger_time claim its value
        raise ValueError("a trigger_time claim without its value")
    value = sympy.Rational(claim.value.numerator, claim.value.denominator)
    lands = takes_effect(model, value)
    when = f"takes effect at {show(lands)} s"
    if lands != value + model.latency:
        when = f"completes at {show(value + model.latency)} s and takes effect at the next sample, {show(lands)} s"
    queries = [
        reach_from_reset(
            model,
            p.modulus(lands),
            (p.expr,),
            f"admissible[{p.index}] holds until the request at {show(value)} s takes effect",
            "unsat",
        )
        for p in model.pieces
    ]
    budget = ctx.budget()
    outcome = discharge(ctx.backend, queries, budget)
    latest = _latest(ctx)
    if outcome.verdict is Verdict.PROVED:
        return result(
            TRIGGER,
            outcome,
            Verdict.PROVED,
            f"a request {show(value)} s after each reset {when}, still in A{latest}",
            location=claim.location,
        )
    if outcome.verdict is not Verdict.REFUTED:
        return result(
            TRIGGER, outcome, outcome.verdict, f"could not decide the trigger time {show(value)} s", location=claim.location
        )
    query, answer = outcome.failure()
    piece = model.pieces[queries.index(query)]
    full = reach_from_reset(model, piece.modulus(lands), (piece.expr,), query.name, "unsat", full=True)
    decision = _clearest(ctx, full, budget) or decide(query.formula, model_values(answer, query.variables))
    outcome.seconds = budget.spent()

    def text(w: Witness) -> str:
        u = w.point(displacement(model))
        start = model.reset_point or w.point(model.symbols)  # from a reset set: the worst reset the model found
        y = tuple(a + b for a, b in zip(start, u))
        return (
            f"trigger time {show(value)} s is too late{latest}: reset to {point_text(model, start)}; "
            f"request at t = {show(value)} s {when}, when a drift of {show(model.norm.value(u))} (the bound is "
            f"w({show(lands)}) = {show(piece.modulus(lands))}) can have reached {point_text(model, y)}: outside A "
            f"('{piece.constraint.text}' fails)"
        )

    return refuted(TRIGGER, outcome, decision, text, f"the trigger time {show(value)} s may be too late", location=claim.location)
