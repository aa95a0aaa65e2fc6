"""The chance-constrained obligations of a spec with a brownian drift source (correction E4).

Pathwise, not pointwise: every probability is that of the path leaving A *somewhere* on an
interval (`stochastic.passage`, the first-passage law), and every comparison with the risk is
decided on an interval enclosure at a rational point (`stochastic.envelope`): proved means the
enclosure's upper end is <= the budget; a refutation names a scenario (the reset, the
adversary's drift toward one constraint, the claimed request) and its probability's lower end
above the risk. The statement and the counterexample to the pointwise form are in
proofs/chance_pathwise.md.

A stochastic spec runs these instead of the deterministic horizons, erosion and claims, which
would read only the drift's deterministic part.
"""

from __future__ import annotations

import time
from fractions import Fraction

import sympy

from ..foundation.numbers import show
from ..model.shapes import Halfspace
from ..quantities.derive import latest_request, takes_effect
from ..quantities.horizon import linear_program
from ..stochastic.envelope import Boundary, Chance
from ..stochastic.gauss import exact
from ..stochastic.laws import Ball, Polyhedron
from ..stochastic.model import Outside, chance_of, noise, rational
from ..stochastic.passage import Enclosure
from .base import Context, Meta, Result, Verdict, result

CLASS = Meta("chance.class", "the reset is inside A and A's exit probability under the noise is bounded", "Def 4.2", "E4")
HORIZON = Meta("chance.horizon", "tau*: P(the worst case leaves A by tau*) <= risk, pathwise", "Def 4.2, Rem 4.3", "E4")
REGION = Meta("chance.robust_region", "each blind window from the robust region risks at most risk/N", "Rem 4.3, Alg 2", "E4")
AXIOM = Meta("chance.axiom", "the reset lies in the interior of the chance robust region", "Axiom 1", "E6")
TRIGGER = Meta("chance.trigger", "a request at the trigger time takes effect by tau*", "Rem 4.3, Thm 4.8", "E4")
CLAIMED_REGION = Meta(
    "chance.claims.robust_region", "the claimed robust region is sound under the chance constraint", "Rem 4.3, Alg 2", "E4"
)
CLAIMED_TRIGGER = Meta(
    "chance.claims.trigger_time", "the claimed trigger time is sound under the chance constraint", "Rem 4.3, Thm 4.8", "E4"
)


def probability(p: Enclosure) -> str:
    return p.text()


def _values(point_name: str, boundary: Boundary) -> tuple[tuple[str, str], ...]:
    """The exact figures behind a grid quantity, for the certificate's witness values."""
    out = [(point_name, str(boundary.proved.at)), (f"{point_name}.p_hi", str(boundary.proved.probability.hi))]
    if boundary.beyond is not None:
        out += [
            (f"{point_name}.beyond", str(boundary.beyond.at)),
            (f"{point_name}.beyond.p_lo", str(boundary.beyond.probability.lo)),
        ]
    return tuple(out)


def _chance(ctx: Context) -> Chance | Outside:
    return chance_of(ctx.model)


def check_class(ctx: Context) -> Result:
    start = time.monotonic()
    chance = _chance(ctx)
    if isinstance(chance, Outside) and chance.refutes:
        return result(CLASS, None, Verdict.REFUTED, chance.reason, seconds=time.monotonic() - start, counterexample=chance.reason)
    if isinstance(chance, Outside):
        return result(CLASS, None, Verdict.UNKNOWN, f"not decided: {chance.reason}", seconds=time.monotonic() - start)
    sigma, _ = noise(ctx.model)
    shape = "a euclidean ball" if isinstance(chance.law, Ball) else "polyhedral"
    return result(
        CLASS,
        None,
        Verdict.PROVED,
        f"A is {shape}, the deterministic part is Lipschitz and the noise is {show(rational(sigma))}*W: "
        f"bounded by {chance.law.describe()}",
        seconds=time.monotonic() - start,
    )


def _decided(meta: Meta, ctx: Context, build) -> Result | None:
    chance = _chance(ctx)
    if isinstance(chance, Outside):
        return None
    start = time.monotonic()
    verdict, summary, extra = build(chance)
    return result(meta, None, verdict, summary, seconds=time.monotonic() - start, **extra)


def check_horizon(ctx: Context) -> Result | None:
    def build(chance: Chance):
        h = chance.horizon
        what = "the exact (1 - risk) quantile" if chance.law.brackets else "the union bound's risk point"
        tight = (
            ""
            if h.beyond is None
            else (
                f"; at {show(rational(h.beyond.at))} s it is {probability(h.beyond.probability)} > risk, so {what} "
                f"lies in [{show(rational(h.proved.at))}, {show(rational(h.beyond.at))}] s"
            )
        )
        return (
            Verdict.PROVED,
            (
                f"P(leave A by tau* = {show(rational(h.proved.at))} s) in {probability(h.proved.probability)} <= risk "
                f"{show(rational(chance.risk))} ({chance.law.describe()}, monotone in t){tight}"
            ),
            {"witness": (("risk", str(chance.risk)), *_values("tau_star", h))},
        )

    return _decided(HORIZON, ctx, build)


def check_region(ctx: Context) -> Result | None:
    def build(chance: Chance):
        r = chance.radius
        return (
            Verdict.PROVED,
            (
                f"rho = {show(rational(r.proved.at))}: from R's boundary one blind window of "
                f"{show(rational(chance.blind))} s leaves A with P in {probability(r.proved.probability)} <= risk/N = "
                f"{show(rational(chance.risk))}/{chance.windows} (N = floor(T/dt) + 2 windows per life, union bound)"
            ),
            {
                "witness": (
                    ("risk", str(chance.risk)),
                    ("windows", str(chance.windows)),
                    ("window_risk", str(chance.window_risk)),
                    ("blind", str(chance.blind)),
                    *_values("rho", r),
                )
            },
        )

    return _decided(REGION, ctx, build)


def check_axiom(ctx: Context) -> Result | None:
    """The closed loop's theorem needs the reset strictly inside R. Outside it, its guarantee is
    not shown, but nothing is refuted either: R is where the union bound over N windows holds,
    a sufficient condition, not a necessary one."""

    def build(chance: Chance):
        rho = chance.radius.proved.at
        if chance.law.margins(rho) is None:
            return (
                Verdict.UNKNOWN,
                (
                    f"the reset is not strictly inside the chance robust region (rho = {show(rational(rho))}), so the "
                    "closed loop is not shown safe: some margin at the reset is at most rho |k|_*"
                ),
                {},
            )
        return (Verdict.PROVED, f"every margin at the reset exceeds rho |k|_* (rho = {show(rational(rho))})", {})

    return _decided(AXIOM, ctx, build)


def check_trigger(ctx: Context) -> Result | None:
    def build(chance: Chance):
        tau = rational(chance.horizon.proved.at)
        trigger = latest_request(ctx.model, tau)
        if trigger < 0:
            return _too_late(ctx, chance, tau)
        effect = takes_effect(ctx.model, trigger)
        if not effect <= tau:  # latest_request's contract, compared exactly rather than trusted
            return (
                Verdict.ERROR,
                (
                    f"the request at {show(trigger)} s takes effect at {show(effect)} s, after tau* = "
                    f"{show(tau)} s: the trigger rule broke its contract"
                ),
                {},
            )
        return (
            Verdict.PROVED,
            (
                f"a request at {show(trigger)} s takes effect at {show(effect)} s <= tau* = {show(tau)} s, where "
                f"P(leave A) <= risk"
            ),
            {"witness": (("trigger", sympy.sstr(trigger)), ("effect", sympy.sstr(effect)))},
        )

    return _decided(TRIGGER, ctx, build)


def _too_late(ctx: Context, chance: Chance, tau: sympy.Expr):
    """No request time reaches tau*: refuted when even a request at the reset lands where one
    adversary has left A with probability above the risk (its lower end), else unknown (the
    latency's effect lies between tau* and where the excess is shown)."""
    effect = takes_effect(ctx.model, sympy.Integer(0))
    p = chance.law.scenario(Fraction(int(effect.p), int(effect.q)))
    if p.lo > chance.risk:
        return (
            Verdict.REFUTED,
            (
                f"the latency {show(ctx.model.effective_latency)} s exceeds tau* = {show(tau)} s: a request at the reset "
                f"takes effect at {show(effect)} s, when the worst case has left A with probability {probability(p)} > "
                f"risk {show(rational(chance.risk))}"
            ),
            {
                "counterexample": f"P(leave A by {show(effect)} s) >= {float(p.lo):.6g} > risk",
                "witness": (("effect", sympy.sstr(effect)), ("p_lo", str(p.lo)), ("risk", str(chance.risk))),
            },
        )
    return (
        Verdict.UNKNOWN,
        (
            f"the latency {show(ctx.model.effective_latency)} s exceeds tau* = {show(tau)} s, but at {show(effect)} s the "
            f"probability is not shown above the risk (P in {probability(p)})"
        ),
        {},
    )


def check_claims(ctx: Context) -> list[Result] | None:
    chance = _chance(ctx)
    if isinstance(chance, Outside) or not ctx.model.spec.claims:
        return None
    out = []
    for claim in ctx.model.spec.claims:
        start = time.monotonic()
        verdict, summary, extra = (
            _trigger_claim(ctx, chance, claim.value)
            if claim.kind == "trigger_time"
            else _region_claim(ctx, chance, claim.constraints)
        )
        meta = CLAIMED_TRIGGER if claim.kind == "trigger_time" else CLAIMED_REGION
        out.append(result(meta, None, verdict, summary, seconds=time.monotonic() - start, location=claim.location, **extra))
    return out


def _trigger_claim(ctx: Context, chance: Chance, claimed: Fraction | None):
    if claimed is None:  # not from the parser, which gives every trigger_time claim its value
        raise ValueError("a trigger_time claim without its value")
    model = ctx.model
    value = rational(claimed)
    effect = takes_effect(model, value)
    tau = rational(chance.horizon.proved.at)
    if effect <= tau:
        return (Verdict.PROVED, f"trigger {show(value)} s: takes effect at {show(effect)} s <= tau* = {show(tau)} s", {})
    t = Fraction(int(effect.p), int(effect.q))
    p = chance.law.scenario(t)
    if p.lo > chance.risk:
        return (
            Verdict.REFUTED,
            (
                f"trigger {show(value)} s: the regeneration takes effect at {show(effect)} s, and the worst case from "
                f"the reset has left A by then with probability {probability(p)} > risk {show(rational(chance.risk))}"
            ),
            {
                "counterexample": f"P(leave A by {show(effect)} s) >= {float(p.lo):.6g} > risk",
                "witness": (("effect", sympy.sstr(effect)), ("p_lo", str(p.lo)), ("risk", str(chance.risk))),
            },
        )
    return (
        Verdict.UNKNOWN,
        (
            f"trigger {show(value)} s: its effect at {show(effect)} s lies between tau* = {show(tau)} s and where the "
            f"probability is shown to exceed the risk (P in {probability(p)})"
        ),
        {},
    )


def _region_claim(ctx: Context, chance: Chance, constraints) -> tuple:
    """A claimed robust region P, a polyhedron: its least margin on each face of A is an exact
    linear program (`horizon.linear_program`, certified by its dual). Proved when the union
    bound holds from those margins (every window from a point of P has at least them); a P
    reaching A's boundary or beyond is refuted in 1-D by the point, unknown above 1-D (the
    program's value is known, not its point); a P that is only too close to the boundary for
    the bound is unknown (the bound over N windows is sufficient, not tight)."""
    model = ctx.model
    text = ", ".join(c.text for c in constraints)
    if not isinstance(chance.law, Polyhedron):
        return (Verdict.UNKNOWN, f"robust region [{text}]: a claimed region for a ball is not decided under noise yet", {})
    rows = []
    for c in constraints:
        poly = sympy.Poly(c.expr, *model.symbols)
        if poly.total_degree() != 1 or c.relation != ">=":
            return (Verdict.UNKNOWN, f"'{c.text}' is not a linear inequality: only a polyhedral claim is decided", {})
        rows.append((tuple(poly.coeff_monomial(x) for x in model.symbols), poly.coeff_monomial(1)))
    margins = []
    for line in chance.law.lines:
        face = model.pieces[line.index].shape
        if not isinstance(face, Halfspace):  # `linear.law` builds a Polyhedron's lines from halfspaces only
            raise ValueError(f"piece {line.index} is no halfspace, so no face of a polyhedron")
        status, least = linear_program(face.normal, rows)
        if status == "infeasible":
            return (Verdict.UNKNOWN, f"robust region [{text}] is empty", {})
        margin = None if least is None else sympy.Rational(least + face.offset)
        if margin is None or margin <= 0:
            return _leaves(model, text, line, rows, margin)
        margins.append(exact(Fraction(int(margin.p), int(margin.q))))
    p = chance.law.from_reset_to_robust(tuple(margins), chance.blind)
    budget = f"risk/N = {show(rational(chance.risk))}/{chance.windows}"
    if p.hi <= chance.window_risk:
        return (
            Verdict.PROVED,
            (f"robust region [{text}]: a blind window from it leaves A with P in {probability(p)} <= {budget}"),
            {"witness": (("p_hi", str(p.hi)),)},
        )
    return (
        Verdict.UNKNOWN,
        (
            f"robust region [{text}]: a blind window from its boundary leaves A with P in "
            f"{probability(p)}, not shown <= {budget} (the chance robust region moves each face in by "
            f"{show(rational(chance.radius.proved.at))} |k|_*)"
        ),
        {},
    )


def _leaves(model, text: str, line, rows, margin) -> tuple:
    """The claimed region reaches A's boundary (margin <= 0) or is unbounded toward a face: in
    1-D the point is an end of the claimed interval (or one far beyond it), checked exactly."""
    why = "is unbounded toward" if margin is None else f"has margin {show(margin)} <= 0 on"
    if len(model.symbols) != 1:
        return (
            Verdict.UNKNOWN,
            (
                f"robust region [{text}] {why} '{line.text}', so it is not inside A's interior "
                "(the least margin is exact; a point above 1-D is not computed, so this is not shown as a refutation)"
            ),
            {},
        )
    x = model.symbols[0]
    g = model.pieces[line.index].expr
    rising = sympy.Poly(g, x).all_coeffs()[0] > 0  # the face's value grows with x: its least is at the lower end
    ends = [-offset / normal[0] for normal, offset in rows if (normal[0] > 0) == rising]
    if ends:
        point = max(ends) if rising else min(ends)
    else:
        base = [-offset / normal[0] for normal, offset in rows]
        point = (min(base, default=0) - 10**6) if rising else (max(base, default=0) + 10**6)
    assert g.subs(x, point) <= 0 and all(n[0] * point + o >= 0 for n, o in rows)
    return (
        Verdict.REFUTED,
        (f"the claimed region [{text}] contains {x} = {show(point)}, outside A's interior ('{line.text}')"),
        {"counterexample": f"{x} = {show(point)}", "witness": ((x.name, sympy.sstr(point)),)},
    )


OBLIGATIONS = (check_class, check_region, check_axiom, check_horizon, check_trigger, check_claims)
