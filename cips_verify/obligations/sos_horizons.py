"""Horizons and the trigger from the reset when some constraint has only an SOS inner set.

The same statements as `horizons.py` (Def 3.4, Thm 4.1, Thm 4.8; corrections E1, E8, E10), with the
evidence the exact class cannot give: for a constraint without an exact rule, "the worst case is
still inside at radius rho" is an exact ball-containment certificate (`sos.distance`, checked by
`sos.verify` through `sos_erosion.certified`, so the claim is compared with the constraint, the
pinned reset and the radius first), and "it can be outside at radius rho" is an exact rational
witness u with |u| <= rho and g(reset + u) < 0 (for the inner set: q < 0, or a point beyond one
of its box faces). Constraints with an exact rule keep their z3 queries (`queries.reach`).

From a reset set the certificate's region is the set and the witness a pair (a reset of the
set, a drift from it); in 1-D (the nearest root of g) and in 2-D under a quadratic norm
(`sos.lagrange`) tau* is exact and its 1e-13 bracket goes to nlsat, as does any radius that
falls past a certificate in 1-D or 2-D: a tau* exactly on the sample grid (the quartic
[-2, -1] u [1, 2] from 1.5 at 0.1 per second: tau* = 5 s) is then decided, the request landing
at tau* itself still in the closed A.

Otherwise tau* is a certified bracket [tau_lo, tau_hi], not an exact value; the trigger uses tau_lo
(`quantities.derive`), so "its sample takes effect in time" rests on the lower end and "the next
sample is too late" on the upper one: when the next sample falls inside the bracket the trigger
is unknown, never guessed (nlsat's unsat there says the lower end understated tau*: `_open`).
tau_dt is the first sample at which the worst case can leave the SOS robust set, the runtime's
own trigger region; a reset outside that under-approximation refutes nothing (correction E6,
`refutation`).
"""

from __future__ import annotations

import dataclasses
import time
from fractions import Fraction

import sympy

from ..backends.base import Expected, Query
from ..model.logic import conjunction
from ..foundation.numbers import show
from ..quantities.derive import takes_effect, trigger_rule
from ..quantities.sos import Exit
from .base import Budget, Context, Meta, Outcome, Result, Sent, Verdict, decided, discharge, result
from .queries import reach
from .refutation import sign, truth
from .sos_erosion import NLSAT_DIMENSION, certified


def _exits(ctx: Context, robust: bool) -> dict[int, Exit | str | None]:
    return {h.index: (h.robust if robust else h.admissible) for h in ctx.quantities.sos_horizons}


def _shown(c) -> str:
    return f"[{show(c.lo)}, {show(c.hi)}]"


def _constraint(ctx: Context, index: int, robust: bool) -> sympy.Expr:
    """The polynomial an exit's certificate is about: g itself, or the q of its inner set."""
    if not robust:
        return ctx.model.pieces[index].expr
    return next(sp.constraints[0] for sp in ctx.quantities.sos if sp.index == index)


def _region(ctx: Context) -> tuple[sympy.Expr, ...]:
    """The certificate's region: the reset pinned (x_i - x0_i >= 0 and x0_i - x_i >= 0), or the
    reset set's own constraints."""
    model = ctx.model
    if model.reset_point is None:
        return tuple(c.expr for c in model.reset_set)
    return tuple(e for x, v in zip(model.symbols, model.reset_point) for e in (x - v, v - x))


def _query(
    ctx: Context, radius: sympy.Expr, violated: tuple[sympy.Expr, ...], name: str, expect: Expected, pinned: bool = True
) -> Query:
    """`queries.reach` from any x of the certificate's region (`_region`: the reset point pinned
    by x_i - x0_i >= 0 and x0_i - x_i >= 0, or the reset set), so the query names the
    coordinates the certificate's claim is over and a re-checker can state the claim at them;
    `pinned=False`: from the reset point itself (the z3 queries of constraints with a rule)."""
    model = ctx.model
    if model.reset_point is not None and not pinned:
        return reach(model, model.reset_point, radius, violated, name, expect)
    found = reach(model, model.symbols, radius, violated, name, expect)
    member = conjunction(*[e >= 0 for e in _region(ctx)])
    return Query(found.name, conjunction(member, found.formula), expect, (*model.symbols, *found.variables))


def _rational(v: Fraction) -> sympy.Rational:
    return sympy.Rational(v.numerator, v.denominator)


def _at_most(a: sympy.Expr, b: sympy.Expr) -> bool:
    s = sign(b - a)
    return s is not None and s >= 0


def inside(ctx: Context, index: int, robust: bool, radius: sympy.Expr, name: str) -> list[Sent]:
    """Every reset's ball of this radius stays in the constraint (or its inner set): the SOS
    certificate at rho_lo >= radius, and for the inner set each box face (its exact slack from a
    reset point, its own certificate from a reset set)."""
    model, found = ctx.model, _exits(ctx, robust)[index]
    g = _constraint(ctx, index, robust)
    query = _query(ctx, radius, (g,), name, "unsat")
    if not isinstance(found, Exit) or found.inside is None:
        return [decided(query, "unknown", "none", 0.0, "no certified exit")]
    if not _at_most(radius, _rational(found.inside.radius)):
        return [
            decided(
                query, "unknown", "none", 0.0, f"the radius {show(radius)} exceeds the certified rho_lo = {show(found.rho_lo)}"
            )
        ]
    piece = model.pieces[index]
    out = [
        certified(ctx, piece, query, found.inside.certificate, _region(ctx), radius, " (balls around the reset)", constraint=g)
    ]
    if robust:
        faces = next(sp.constraints[1:] for sp in ctx.quantities.sos if sp.index == index)
        for k, face in enumerate(faces):
            what = f"{name}: box face {face} >= 0"
            if model.reset_point is not None:
                out.append(_face(ctx, model.reset_point, face, radius, what))
            else:
                out.append(
                    certified(
                        ctx,
                        piece,
                        _query(ctx, radius, (face,), what, "unsat"),
                        found.faces[k].certificate,
                        _region(ctx),
                        radius,
                        " (balls around the reset set)",
                        constraint=face,
                    )
                )
    return out


def _face(ctx: Context, reset: tuple[sympy.Rational, ...], face: sympy.Expr, radius: sympy.Expr, name: str) -> Sent:
    """a.x0 + b >= radius |a|_*: the ball around the reset point x0 stays on the inner side of a
    box face, exactly."""
    model = ctx.model
    query = reach(model, reset, radius, (face,), name, "unsat")
    poly = sympy.Poly(face, *model.symbols)
    normal = tuple(poly.coeff_monomial(s) for s in model.symbols)
    slack = face.subs(dict(zip(model.symbols, reset)))
    holds = _at_most(radius * model.norm.dual(normal), slack)
    return decided(
        query, "unsat" if holds else "unknown", "exact: slack >= r |a|_*", 0.0, "" if holds else "the face is within the radius"
    )


def outside(ctx: Context, index: int, robust: bool, radius: sympy.Expr, name: str) -> Sent:
    """Some drift of norm at most `radius` leaves the constraint (or its inner set): the exact
    witness of the bracket's upper end (from a reset of the set, checked to be in it), or a
    point just beyond the nearest box face."""
    model, found = ctx.model, _exits(ctx, robust)[index]
    g = _constraint(ctx, index, robust)
    query = _query(ctx, radius, (g,), name, "sat")
    if not isinstance(found, Exit):
        return decided(query, "unknown", "none", 0.0, "no certified exit")
    if found.face is not None and model.reset_point is not None:  # a face exit is found from a reset point only
        return _beyond_face(ctx, model.reset_point, index, radius, name)
    start = model.reset_point if found.reset is None else tuple(_rational(v) for v in found.reset)
    if found.outside is None or start is None:  # not so: every other exit has its outside point and its start
        return decided(query, "unknown", "none", 0.0, "no certified point outside the constraint to start from")
    bound = _rational(found.outside.radius)
    if not _at_most(bound, radius):
        return decided(query, "unknown", "none", 0.0, f"the radius {show(radius)} is below the certified rho_hi = {show(bound)}")
    member = truth(conjunction(*[c.expr.subs(dict(zip(model.symbols, start))) >= 0 for c in model.reset_set]))
    u = tuple(_rational(v) for v in found.outside.displacement)
    point = tuple(a + b for a, b in zip(start, u))
    value = sympy.expand(g.subs(dict(zip(model.symbols, point))))
    ok = member is not False and value < 0 and truth(model.norm.within(u, bound)) is True
    where = "" if found.reset is None else f"from the reset ({', '.join(show(v) for v in start)}) of the set, "
    text = f"{where}u = ({', '.join(show(v) for v in u)}), |u| <= {show(bound)}: {show(value)} < 0 at the reset + u"
    return decided(
        query,
        "sat" if ok else "unknown",
        "exact witness (rational arithmetic)",
        0.0,
        text,
        exit_witness=((tuple(str(v) for v in u), None if found.reset is None else tuple(str(v) for v in start)) if ok else None),
    )


def _beyond_face(ctx: Context, reset: tuple[sympy.Rational, ...], index: int, radius: sympy.Expr, name: str) -> Sent:
    """A rational point past the nearest box face of the inner set, within `radius` (axis faces,
    so the drift is along one axis and its norm is its length under every norm but a weighted one)."""
    model = ctx.model
    faces = next(sp.constraints[1:] for sp in ctx.quantities.sos if sp.index == index)
    query = reach(model, reset, radius, faces, name, "sat")
    n = len(model.symbols)
    if any(model.norm.value(tuple(sympy.Integer(int(i == j)) for j in range(n))) != 1 for i in range(n)):
        return decided(query, "unknown", "none", 0.0, "a box-face witness needs unit axes (not so under this weighted norm)")
    subs = dict(zip(model.symbols, reset))
    for face in faces:
        poly = sympy.Poly(face, *model.symbols)
        axis = next(i for i, s in enumerate(model.symbols) if poly.coeff_monomial(s) != 0)
        direction = -sympy.sign(poly.coeff_monomial(model.symbols[axis]))
        slack = face.subs(subs) / abs(poly.coeff_monomial(model.symbols[axis]))
        step = _between(slack, radius)
        if step is None:
            continue
        u = tuple(direction * step if i == axis else sympy.Integer(0) for i in range(len(model.symbols)))
        point = tuple(a + b for a, b in zip(reset, u))
        if face.subs(dict(zip(model.symbols, point))) < 0:
            return decided(
                query,
                "sat",
                "exact witness (rational arithmetic)",
                0.0,
                f"u = ({', '.join(show(v) for v in u)}) crosses the box face {face} >= 0",
                exit_witness=(tuple(str(v) for v in u), None),
            )
    return decided(query, "unknown", "none", 0.0, "no box face within the radius")


def _between(low: sympy.Expr, high: sympy.Expr) -> sympy.Rational | None:
    """A rational t with low < t <= high, when there is room."""
    if not _at_most(low, high) or sign(high - low) == 0:
        return None
    for digits in range(3, 40):
        t = sympy.Rational(Fraction(str(sympy.N((low + high) / 2, digits))))
        if sign(t - low) == 1 and _at_most(t, high):
            return t
    return None


def _evidence(ctx: Context, budget: Budget, z3_queries: list[Query], exact: list[Sent], open_: str = "") -> Outcome:
    """The exact evidence first, then the z3 queries of the constraints with an exact rule.

    A refutation is against a quantity we derived, so our bug (error), never the spec's; except
    for `open_`, the "too late" query of an instant inside a certified bracket (`_open`): its
    unsat says the true horizon is later than the lower end we used, so a quantity built on that
    end is safe but not the latest, which is unknown, not a contradiction."""
    start = time.monotonic()
    outcome = discharge(ctx.backend, z3_queries, budget) if z3_queries else Outcome(Verdict.PROVED)
    outcome.sent = exact + outcome.sent
    if outcome.verdict is Verdict.REFUTED and outcome.failed is not None and outcome.failed[0].name == open_:
        outcome.verdict = Verdict.UNKNOWN
        outcome.sent = [dataclasses.replace(s, reason=_OPEN) if s.name == open_ else s for s in outcome.sent]
    elif outcome.verdict is Verdict.REFUTED:
        outcome.verdict = Verdict.ERROR
    for sent in exact:
        if sent.status != sent.expect and outcome.verdict is Verdict.PROVED:
            outcome.verdict = Verdict.UNKNOWN  # missing evidence; an under-approximation never refutes
    outcome.seconds = time.monotonic() - start
    return outcome


def _summary(outcome: Outcome, proved: str, failed: str) -> str:
    if outcome.verdict is Verdict.PROVED:
        return proved
    bad = next((s for s in outcome.sent if s.status != s.expect), None)
    return failed if bad is None else f"{failed}: '{bad.name}' is {bad.status}, expected {bad.expect} ({bad.reason})"


_OPEN = (
    "the worst case is still in the closed set then: that instant lies inside the certified bracket, so the "
    "horizon is later than the bracket's lower end this quantity was built on; safe, not proved the latest"
)


def _open(ctx: Context, index: int, robust: bool, radius: sympy.Expr) -> bool:
    """Whether "can be outside at `radius`" is open: the exit is known only as a bracket (no
    exact value) and the radius is below its witness's rho_hi, so either answer is possible."""
    found = _exits(ctx, robust).get(index)
    return (
        isinstance(found, Exit)
        and found.exact is None
        and found.face is None
        and found.rho_hi is not None
        and sign(found.rho_hi - radius) == 1
    )


def _nlsat(ctx: Context, sents: list[Sent]) -> bool:
    """Exact evidence that does not reach the radius asked (an exact tau* lies inside the
    certified bracket) is handed to nlsat where it decides such queries: 2-D, no SOS inner set
    (q's large rational coefficients are not worth its time)."""
    return len(ctx.model.symbols) <= NLSAT_DIMENSION and any(s.status != s.expect for s in sents)


def _split(
    ctx: Context,
    budget: Budget,
    robust: bool,
    at: sympy.Expr,
    what: str,
    binding: int | None,
    late: sympy.Expr | None,
    late_what: str,
) -> Outcome:
    """Inside at time `at` for every constraint; outside possible at `late` for the binding one."""
    model, q = ctx.model, ctx.quantities
    exits = _exits(ctx, robust)
    z3_queries, exact = [], []
    for p in model.pieces:
        radius = p.modulus(at)
        name = f"admissible[{p.index}]{' robust share' if robust else ''} holds {what}"
        if p.index in exits:
            sents = inside(ctx, p.index, robust, radius, name)
            if _nlsat(ctx, sents):  # beyond the certificate's radius (an exact tau* in 2-D): ask nlsat
                z3_queries.append(_query(ctx, radius, (_constraint(ctx, p.index, robust),), name, "unsat"))
            else:
                exact += sents
        else:
            region = tuple(e for e in p.eroded_exactly(q.radii[p.index]) if e.free_symbols) if robust else (p.expr,)
            z3_queries.append(_query(ctx, radius, region or (sympy.Integer(1),), name, "unsat", pinned=False))
    open_ = ""
    if late is not None and binding is not None:
        p = model.pieces[binding]
        name = f"admissible[{p.index}]{' robust share' if robust else ''} can fail {late_what}"
        if binding in exits:
            sent = outside(ctx, binding, robust, p.modulus(late), name)
            if _nlsat(ctx, [sent]):
                z3_queries.append(_query(ctx, p.modulus(late), (_constraint(ctx, binding, robust),), name, "sat"))
                open_ = name if _open(ctx, binding, robust, p.modulus(late)) else ""
            else:
                exact.append(sent)
        else:
            region = tuple(e for e in p.eroded_exactly(q.radii[p.index]) if e.free_symbols) if robust else (p.expr,)
            z3_queries.append(_query(ctx, p.modulus(late), region, name, "sat", pinned=False))
    return _evidence(ctx, budget, z3_queries, exact, open_)


def bracket_only(ctx: Context, index: int) -> bool:
    """Whether tau* through this constraint is known only as a certified bracket (its value
    then is the lower end), not exactly."""
    found = _exits(ctx, False).get(index)
    return isinstance(found, Exit) and found.exact is None


def check_continuous(ctx: Context, meta: Meta) -> Result:
    q = ctx.quantities
    if q.tau_star is None or q.tau_star.crossing.infinite:
        return result(meta, None, Verdict.UNKNOWN, "no certified horizon: " + "; ".join(q.notes or ("not found",)))
    c, b = q.tau_star.crossing, q.tau_star.binding_piece()
    outcome = _split(ctx, ctx.budget(), False, c.lo, f"up to {show(c.lo)} s", b, c.hi, f"at {show(c.hi)} s")
    name = ctx.model.pieces[b].constraint.text
    if not bracket_only(ctx, b):
        how = (
            f"; exact in {len(ctx.model.symbols)}-D: the one critical distance in the certified bracket"
            if b in _exits(ctx, False)
            else ""
        )
        text = f"tau* = {show(c.exact)} s (bracket [{show(c.lo)}, {show(c.hi)}]{how}), binding '{name}'"
    else:
        text = (
            f"tau* in {_shown(c)} s (certified: a ball-containment certificate below, an exact witness above; "
            f"the lower end is used for the trigger), binding '{name}'"
        )
    return result(meta, outcome, outcome.verdict, _summary(outcome, text, "the bracket for tau* was not proved"))


def check_sampled(ctx: Context, meta: Meta) -> Result:
    q, model = ctx.quantities, ctx.model
    if q.tau_robust is None or q.tau_dt is None:
        return result(meta, None, Verdict.UNKNOWN, "no certified sampled horizon: " + "; ".join(q.notes or ("not found",)))
    if q.tau_dt == 0:
        return result(
            meta,
            None,
            Verdict.UNKNOWN,
            "the reset is outside the SOS robust set (an under-approximation, "
            "so this refutes nothing; regeneration.axiom decides it against the true erosion)",
        )
    dt = model.sample_period
    k = int(q.tau_dt / dt)
    outcome = _split(
        ctx,
        ctx.budget(),
        True,
        q.tau_dt - dt,
        f"at the sample {show(q.tau_dt - dt)} s",
        q.tau_robust.piece,
        q.tau_dt,
        f"at the sample {show(q.tau_dt)} s",
    )
    text = (
        f"tau_dt = {show(q.tau_dt)} s (sample {k}): the worst case leaves the robust region in {_shown(q.tau_robust.crossing)} s"
    )
    return result(meta, outcome, outcome.verdict, _summary(outcome, text, f"tau_dt = {show(q.tau_dt)} s was not proved"))


def check_trigger(ctx: Context, meta: Meta) -> Result:
    """The trigger from tau*'s lower end: its latest sample takes effect in time (every
    constraint inside), the next sample too late (the binding one's witness); with
    `next_sample` also the trigger itself and any later instant (as `horizons.check_trigger`)."""
    q, model = ctx.quantities, ctx.model
    if q.trigger_time is None:
        return result(meta, None, Verdict.UNKNOWN, "no certified horizon: " + "; ".join(q.notes or ("not found",)))
    if q.tau_star is None:  # not with a trigger time, which is derived from tau* (`quantities.latest_request`)
        raise ValueError("a trigger time without tau*")
    dt, b = model.sample_period, q.tau_star.binding_piece()
    if sign(q.trigger_time) == -1 and bracket_only(ctx, b):
        # not refused by `check.require_feasible`: only the bracket's lower end is below L_reg
        c = q.tau_star.crossing
        return result(
            meta,
            None,
            Verdict.UNKNOWN,
            f"tau* in {_shown(c)} s: its certified lower end is below L_reg = {show(model.effective_latency)} s "
            "and its upper end is not, so no request (not even one at the reset instant) is proved to take "
            "effect in time, nor the spec proved infeasible; tau* is not known exactly",
        )
    sample = q.trigger_sample
    runs = [
        (
            takes_effect(model, sample),
            f"for a request at {show(sample)} s",
            takes_effect(model, sample + dt),
            f"for a request at the next sample {show(sample + dt)} s",
        )
    ]
    if model.spec.timing.takes_effect == "next_sample" and q.trigger_time != sample:
        lands = takes_effect(model, q.trigger_time)
        runs.append(
            (lands, f"for a request at {show(q.trigger_time)} s", lands + dt, f"for any request after {show(q.trigger_time)} s")
        )
    outcome, budget = Outcome(Verdict.PROVED), ctx.budget()
    for at, what, late, late_what in runs:
        part = _split(
            ctx,
            budget,
            False,
            at,
            f"when {what} takes effect at {show(at)} s",
            b,
            late,
            f"when {late_what} takes effect at {show(late)} s",
        )
        outcome.sent += part.sent
        outcome.seconds += part.seconds
        if part.verdict is not Verdict.PROVED and outcome.verdict is Verdict.PROVED:
            outcome.verdict = part.verdict
    source = " from tau*'s certified lower end" if bracket_only(ctx, b) else ""
    text = (
        f"trigger = {trigger_rule(model)} = {show(q.trigger_time)} s{source}; latest sample "
        f"{show(sample)} s (takes effect at {show(takes_effect(model, sample))} s; the next sample would be too late)"
    )
    return result(meta, outcome, outcome.verdict, _summary(outcome, text, "the trigger time was not proved"))


def applies(ctx: Context) -> bool:
    """Whether the horizons rest on SOS exits (some constraint without an exact rule, a reset point or set)."""
    return bool(ctx.quantities.sos_horizons)
