"""Counterexample traces a person can check by hand (the shape of correction E1's V2V story).

A solver model of an escape query gives a sample x (inside some region, so no request), a
drift u and a time delta <= dt + L_reg with |u| <= w(delta) and x + u outside A. The trace is
the admissible trajectory c(t) = x + u * min(1, w(t) / w(delta)) (admissible because w is
non-decreasing and subadditive), read at the samples and at the instant the regeneration
requested at the next sample lands. Every number is re-checked exactly before it is printed.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from ..backends.base import Answer
from ..model import Model, Piece
from ..model.logic import conjunction
from ..foundation.names import smt_name
from ..foundation.numbers import show
from .queries import DELTA, displacement, escape
from .refutation import Decision, decide, sign
from .witness import exactly, model_values, nicer


def point_text(model: Model, point: tuple[sympy.Expr, ...]) -> str:
    units = dict(model.spec.space.units)
    if len(point) == 1:
        unit = units.get(model.symbols[0].name, "")
        return f"{model.symbols[0].name} = {show(point[0])}{(' ' + unit) if unit else ''}"
    names = ", ".join(s.name for s in model.symbols)
    return f"({names}) = ({', '.join(show(v) for v in point)})"


def escape_trace(
    model: Model,
    piece: Piece,
    answer: Answer,
    region_name: str,
    region: tuple[sympy.Expr, ...] | None = None,
    *,
    simplify: bool = True,
) -> tuple[str, tuple[tuple[str, str], ...]]:
    """The trace text and the exact values behind it. `simplify=False` keeps the solver's
    values (they were asked for on the region's boundary, the clearest case already)."""
    x_syms, u_syms = model.symbols, displacement(model)
    values = model_values(answer, (*x_syms, *u_syms, DELTA))
    values.setdefault(DELTA, model.blind_time)
    region = region if region is not None else ()

    def escapes(v: dict) -> bool:
        """The escape at the full blind time, as every escape query pins it: a witness made
        shorter must still satisfy the query it is filed under (with delta free it shrank to 0
        beside u = 0, and recheck failed the true certificate of a one-sided claimed region)."""
        x = tuple(v[s] for s in x_syms)
        u = tuple(v[s] for s in u_syms)
        y = tuple(a + b for a, b in zip(x, u))
        subs_x, subs_y = dict(zip(x_syms, x)), dict(zip(x_syms, y))
        return v[DELTA] == model.blind_time and exactly(
            conjunction(
                model.in_domain(x),
                *[e.subs(subs_x) >= 0 for e in region],
                model.norm.within(u, piece.modulus(v[DELTA])),
                model.in_domain(y),
                piece.expr.subs(subs_y) < 0,
            )
        )

    if simplify and all(s in values for s in (*x_syms, *u_syms)) and escapes(values):
        values = nicer(values, escapes)
    x = tuple(values.get(s, sympy.Integer(0)) for s in x_syms)
    u = tuple(values.get(s, sympy.Integer(0)) for s in u_syms)
    delta = values[DELTA]
    witness = tuple((smt_name(s), str(values[s])) for s in (*x_syms, *u_syms)) + ((smt_name(DELTA), str(delta)),)
    steps = escape_steps(model, piece, x, u, delta, region, region_name)
    if len(steps) == 1:  # no drift needed: the sample itself is outside A
        return (
            f"{point_text(model, x)} is inside {region_name} but outside A ('{piece.constraint.text}' fails): "
            "a sample there requests nothing while the certificate is already invalid"
        ), witness
    size, full = model.norm.value(u), piece.modulus(delta)
    drift = "at the full bound" if sign(size - full) == 0 else f"of norm {show(size)} (the bound is {show(full)})"
    told = "; ".join(f"{point_text(model, step.point)} at t = {show(step.t)}{step.note}" for step in steps)
    return told + f": outside A ('{piece.constraint.text}' fails), with drift {drift}", witness


@dataclass(frozen=True, slots=True)
class Step:
    """One instant of a counterexample trace: the state at time t (from the trace's first
    instant), what the engine does there (`note`, as the text says it after the time), and
    whether the state is outside A (the last step is)."""

    t: sympy.Expr
    point: tuple[sympy.Expr, ...]
    note: str
    outside: bool = False


def escape_steps(
    model: Model,
    piece: Piece,
    x: tuple[sympy.Expr, ...],
    u: tuple[sympy.Expr, ...],
    delta: sympy.Expr,
    region: tuple[sympy.Expr, ...],
    region_name: str,
) -> tuple[Step, ...]:
    """The trace of the escape (x, u, delta) of `piece` from `region`: the sample before x where
    the path can be drawn back one period inside the region (Lipschitz drift), the sample x, the
    next sample, and x + u when the regeneration lands (or before the next sample). One step
    when x itself is outside A. The report's figure and `simulate --replay` draw these."""
    x_syms = model.symbols
    dt, latency = model.sample_period, model.effective_latency
    full = piece.modulus(delta)
    y = tuple(a + b for a, b in zip(x, u))
    if sign(piece.expr.subs(dict(zip(x_syms, x)))) == -1:
        return (Step(sympy.Integer(0), x, f" (inside {region_name}, outside A)", True),)

    def at(t: sympy.Expr) -> tuple[sympy.Expr, ...]:
        scale = sympy.Min(1, piece.modulus(t) / full) if full != 0 else 1
        return tuple(sympy.expand(a + b * scale) for a, b in zip(x, u))

    steps = []
    t0 = sympy.Integer(0)
    if piece.drift.lipschitz is not None and full != 0:
        prior = tuple(a - b * dt / delta for a, b in zip(x, u))
        subs = dict(zip(x_syms, prior))
        if exactly(conjunction(model.in_domain(prior), *[e.subs(subs) >= 0 for e in region])):
            steps.append(Step(t0, prior, ""))
            t0 = dt
    steps.append(Step(t0, x, f" (inside {region_name}: no request)"))
    if delta > dt:
        z = at(dt)
        subs = dict(zip(x_syms, z))
        inside = exactly(conjunction(*[e.subs(subs) >= 0 for e in region])) if region else False
        steps.append(Step(t0 + dt, z, f" ({'still inside: no request yet' if inside else 'request sent'})"))
        when = (
            ", when the regeneration lands"
            if delta == dt + latency
            else (f", before the regeneration lands at t = {show(t0 + dt + latency)}")
        )
        steps.append(Step(t0 + delta, y, when, True))
    else:
        steps.append(Step(t0 + delta, y, ", before the next sample", True))
    return tuple(steps)


def checked_trace(
    model: Model, piece: Piece, answer: Answer, region_name: str, region: tuple[sympy.Expr, ...], *, simplify: bool = True
) -> tuple[Decision, str, tuple[tuple[str, str], ...]]:
    """A solver's escape model re-checked exactly against the escape statement itself (a point
    of `region`, a drift within w(delta), delta within the blind time, a point outside A: the
    spec's own A, norm and drift), then told as a trace. Without a witness the text is empty
    and the caller's verdict is unknown, never refuted (refuted means a concrete
    counterexample)."""
    values = model_values(answer, (*model.symbols, *displacement(model), DELTA))
    values.setdefault(DELTA, model.blind_time)  # the clearest query fixes the full blind time
    decision = decide(escape(model, piece, region, "").formula, values, simplify=simplify)
    if decision.witness is None:
        return decision, "", ()
    checked = Answer("sat", 0.0, "", "exact re-check", decision.witness.pairs())
    text, witness = escape_trace(model, piece, checked, region_name, region, simplify=simplify)
    return decision, text, witness


# the obligations whose counterexample is an escape trace, and the region each escapes from
ESCAPES = ("claims.robust_region", "sampling.latency_safety")


def result_steps(model: Model, robust: tuple[sympy.Expr, ...] | None, result) -> tuple[Step, ...]:
    """The steps of a refuted escape obligation, rebuilt from its recorded witness (the exact
    x, u and delta that were re-checked before the counterexample was printed) and the spec:
    the same `escape_steps` that told its text. Empty where the result has no escape witness."""
    if result.id not in ESCAPES or not result.witness:
        return ()
    if result.id == "claims.robust_region":
        claimed = [c for c in model.spec.claims if c.kind == "robust_region"]
        region = tuple(c.expr for c in claimed[0].constraints) if claimed else ()
        name = f"'{', '.join(c.text for c in claimed[0].constraints)}'" if claimed else "the claim"
    else:
        region, name = robust or (), "the robust region"
    values = model_values(
        Answer("sat", 0.0, "", "recorded witness", result.witness), (*model.symbols, *displacement(model), DELTA)
    )
    x = tuple(values.get(s, sympy.Integer(0)) for s in model.symbols)
    u = tuple(values.get(s, sympy.Integer(0)) for s in displacement(model))
    delta = values.get(DELTA, model.blind_time)
    y = {s: a + b for s, a, b in zip(model.symbols, x, u)}
    failing = [p for p in model.pieces if sign(p.expr.subs(y)) == -1]
    if not failing:
        return ()
    return escape_steps(model, failing[0], x, u, delta, region, name)
