"""Counterexample traces a person can check by hand (the shape of correction E1's V2V story).

A solver model of an escape query gives a sample x (inside some region, so no request), a
drift u and a time delta <= dt + L_reg with |u| <= w(delta) and x + u outside A. The trace is
the admissible trajectory c(t) = x + u * min(1, w(t) / w(delta)) (admissible because w is
non-decreasing and subadditive), read at the samples and at the instant the regeneration
requested at the next sample lands. Every number is re-checked exactly before it is printed.
"""

from __future__ import annotations

import sympy

from ..backends.base import Answer
from ..model import Model, Piece
from ..model.logic import conjunction
from ..names import smt_name
from ..numbers import show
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


def escape_trace(model: Model, piece: Piece, answer: Answer, region_name: str,
                 region: tuple[sympy.Expr, ...] | None = None, *, simplify: bool = True,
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
        return v[DELTA] == model.blind_time and exactly(conjunction(
            model.in_domain(x), *[e.subs(subs_x) >= 0 for e in region],
            model.norm.within(u, piece.modulus(v[DELTA])), model.in_domain(y),
            piece.expr.subs(subs_y) < 0))

    if simplify and all(s in values for s in (*x_syms, *u_syms)) and escapes(values):
        values = nicer(values, escapes)
    x = tuple(values.get(s, sympy.Integer(0)) for s in x_syms)
    u = tuple(values.get(s, sympy.Integer(0)) for s in u_syms)
    delta = values[DELTA]
    dt, latency = model.sample_period, model.effective_latency
    full = piece.modulus(delta)

    def at(t: sympy.Expr) -> tuple[sympy.Expr, ...]:
        scale = sympy.Min(1, piece.modulus(t) / full) if full != 0 else 1
        return tuple(sympy.expand(a + b * scale) for a, b in zip(x, u))

    witness = tuple((smt_name(s), str(values[s])) for s in (*x_syms, *u_syms)) + ((smt_name(DELTA), str(delta)),)
    if sign(piece.expr.subs(dict(zip(x_syms, x)))) == -1:  # no drift needed: the sample itself is outside A
        return (f"{point_text(model, x)} is inside {region_name} but outside A ('{piece.constraint.text}' fails): "
                "a sample there requests nothing while the certificate is already invalid"), witness
    steps = []
    t0 = sympy.Integer(0)
    lipschitz = piece.drift.lipschitz is not None
    if lipschitz and full != 0:
        prior = tuple(a - b * dt / delta for a, b in zip(x, u))
        subs = dict(zip(x_syms, prior))
        if exactly(conjunction(model.in_domain(prior), *[e.subs(subs) >= 0 for e in region])):
            steps.append(f"{point_text(model, prior)} at t = 0")
            t0 = dt
    steps.append(f"{point_text(model, x)} at t = {show(t0)} (inside {region_name}: no request)")
    y = tuple(a + b for a, b in zip(x, u))
    if delta > dt:
        z = at(dt)
        subs = dict(zip(x_syms, z))
        inside = exactly(conjunction(*[e.subs(subs) >= 0 for e in region])) if region else False
        note = "still inside: no request yet" if inside else "request sent"
        steps.append(f"{point_text(model, z)} at t = {show(t0 + dt)} ({note})")
        when = ", when the regeneration lands" if delta == dt + latency else (
            f", before the regeneration lands at t = {show(t0 + dt + latency)}")
        steps.append(f"{point_text(model, y)} at t = {show(t0 + delta)}{when}")
    else:
        steps.append(f"{point_text(model, y)} at t = {show(t0 + delta)}, before the next sample")
    size = model.norm.value(u)
    drift = "at the full bound" if sign(size - full) == 0 else f"of norm {show(size)} (the bound is {show(full)})"
    return "; ".join(steps) + f": outside A ('{piece.constraint.text}' fails), with drift {drift}", witness


def checked_trace(model: Model, piece: Piece, answer: Answer, region_name: str, region: tuple[sympy.Expr, ...],
                  *, simplify: bool = True) -> tuple[Decision, str, tuple[tuple[str, str], ...]]:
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
