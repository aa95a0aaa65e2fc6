"""The query shapes the obligations share, built once so every obligation asks the same way.

Two questions cover almost everything the runtime's safety rests on:
  - *escape*: from a point x of some region (the robust region, a claimed threshold), can an
    admissible drift reach y = x + u with |u| <= w(delta), delta <= dt + L_reg, outside one
    admissible constraint? UNSAT for every constraint is inter-sample and latency safety
    (Lem 4.2 as corrected by ERRATA E1); a model is a counterexample trace.
  - *reach*: from a fixed point x0 (the reset), can the drift reach outside a set within time t?
    UNSAT at lo and SAT at hi bracket a horizon.
Per constraint, never the whole region at once: erosion distributes over intersection, so one
small query per constraint is exact and scales.
"""

from __future__ import annotations

import sympy

from ..backends.base import Query
from ..model import Model, Piece

DELTA = sympy.Symbol("delta", real=True)


def displacement(model: Model) -> tuple[sympy.Symbol, ...]:
    return tuple(sympy.Symbol(f"u_{x.name}", real=True) for x in model.symbols)


def shifted(model: Model, base: tuple[sympy.Expr, ...], u: tuple[sympy.Symbol, ...]) -> tuple[sympy.Expr, ...]:
    return tuple(b + d for b, d in zip(base, u))


def holds(exprs: tuple[sympy.Expr, ...], symbols, point) -> sympy.Boolean:
    subs = dict(zip(symbols, point))
    return sympy.And(*[e.subs(subs) >= 0 for e in exprs])


def escape(
    model: Model,
    piece: Piece,
    region: tuple[sympy.Expr, ...],
    name: str,
    *,
    clearest: tuple[sympy.Expr, ...] | None = None,
) -> Query:
    """Can drift from a point of `region` leave `piece` before a regeneration lands?

    With `clearest` (the region's constraints), ask only for x on the region's boundary and a
    full-length drift at the full blind time: the counterexample a person reads most easily.
    """
    x = model.symbols
    u = displacement(model)
    y = shifted(model, x, u)
    blind = model.blind_time
    parts = [
        model.in_domain(x),
        sympy.And(*[e >= 0 for e in region]),
        model.in_domain(y),
        piece.expr.subs(dict(zip(x, y))) < 0,
    ]
    if clearest is None:
        parts += [DELTA >= 0, DELTA <= blind, model.norm.within(u, piece.modulus(DELTA))]
        variables = (*x, *u, DELTA)
    else:
        parts += [
            sympy.Or(*[sympy.Eq(e, 0) for e in clearest]),
            model.norm.on_sphere(u, piece.modulus(blind)),
        ]
        variables = (*x, *u)
    return Query(name, sympy.And(*parts), "unsat", variables)


def reach(
    model: Model,
    start: tuple[sympy.Expr, ...],
    within: sympy.Expr,
    outside: tuple[sympy.Expr, ...],
    name: str,
    expect: str,
    *,
    full: bool = False,
) -> Query:
    """Can the drift from `start` reach, within radius `within`, a point violating `outside`?

    With `full`, only drifts of exactly that length: the clearest counterexample to read.
    """
    u = displacement(model)
    y = shifted(model, start, u)
    subs = dict(zip(model.symbols, y))
    formula = sympy.And(
        model.norm.on_sphere(u, within) if full else model.norm.within(u, within),
        model.in_domain(y),
        sympy.Or(*[e.subs(subs) < 0 for e in outside]),
    )
    return Query(name, formula, expect, u)
