"""Drift (Def 3.1(4) with correction E3): the bound is a modulus of continuity, and an
explicit trajectory obeys it.

A modulus w must be non-decreasing, vanish at 0 and be subadditive: those three facts are
what make A (-) w(dt + L_reg) sound (the triangle inequality over the blind time) and are each
proved by the solver. It must also tend to 0 at 0 (without that, the continuous part of
Thm 4.1 fails: proofs/ thm-4.1.mutation-discontinuous-modulus); every expression of the spec
language is continuous where it is defined, so w(0) = 0 gives it. A trajectory C(s) obeys the bound when |C(s2) - C(s1)| <= w(s2 - s1) for
all 0 <= s1 <= s2 <= T (per constraint with its own bound: `_Bound`); sigma*sqrt(s) with a claimed Lipschitz constant is refuted with a
witness interval, as it must be (its slope is unbounded at 0). Every refutation's values (a, b;
s1, s2; the instant s where C is not real) are re-checked exactly against the failed query, which
is the spec's own statement (`refutation.decide`); without a witness the verdict is unknown.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from ..backends.base import Query
from ..model.logic import conjunction
from ..model.norms import Norm
from ..foundation.numbers import expr_text, show
from ..spec.types import Drift, H, S
from .base import Context, Meta, Result, Verdict, discharge, result
from .refutation import Witness, decide, refuted
from .witness import model_values

MODULUS = Meta("drift.modulus", "the drift bound is a modulus of continuity", "Def 3.1(4)", "E3", "lem-4.2")
TRAJECTORY = Meta("drift.trajectory", "the trajectory obeys the drift bound on [0, T]", "Def 3.1(4)", "E3")

A, B = sympy.symbols("a b", real=True)
S1, S2 = sympy.symbols("s1 s2", real=True)


def _sqrt_arguments(expr: sympy.Expr) -> list[sympy.Expr]:
    return [p.base for p in sympy.preorder_traversal(expr) if isinstance(p, sympy.Pow) and p.exp.q == 2 and p.base.free_symbols]


def _defined(expr: sympy.Expr, var: sympy.Symbol, upper: sympy.Expr | None, what: str) -> list[Query]:
    """Every sqrt argument is >= 0 where the expression is used (so the encoding is exact)."""
    box = [var >= 0] + ([var <= upper] if upper is not None else [])
    return [
        Query(f"{what}: sqrt({expr_text(arg)}) is defined", conjunction(*box, arg < 0), "unsat", (var,))
        for arg in _sqrt_arguments(expr)
    ]


def check_modulus(ctx: Context) -> Result:
    drifts = tuple(dict.fromkeys(p.drift.modulus for p in ctx.model.pieces))
    queries: list[Query] = []
    location = ctx.model.spec.location_of("drift")
    nonzero = {w: w.subs(H, 0) for w in drifts if w.subs(H, 0) != 0}
    if nonzero:  # decided exactly, without the solver: the witness is h = 0 itself
        said = "; ".join(f"w(0) = {expr_text(z)} for w(h) = {expr_text(w)}" for w, z in nonzero.items())
        return refuted(
            MODULUS,
            None,
            decide(conjunction(*[sympy.Ne(z, 0) for z in nonzero.values()]), {}),
            lambda _: f"{said}: a modulus must vanish at 0",
            f"could not decide whether {said} is 0",
            location=location,
        )
    for w in drifts:
        label = f"w(h) = {expr_text(w)}"
        queries += _defined(w, H, None, label)
        queries.append(
            Query(f"{label} is non-decreasing", conjunction(A >= 0, B >= A, w.subs(H, A) > w.subs(H, B)), "unsat", (A, B))
        )
        queries.append(
            Query(
                f"{label} is subadditive",
                conjunction(A >= 0, B >= 0, w.subs(H, A + B) > w.subs(H, A) + w.subs(H, B)),
                "unsat",
                (A, B),
            )
        )
    outcome = discharge(ctx.backend, queries, ctx.timeout_s)
    moduli = ", ".join(f"w(h) = {expr_text(w)}" for w in drifts)
    if outcome.verdict is Verdict.PROVED:
        return result(
            MODULUS, outcome, Verdict.PROVED, f"{moduli}: w(0) = 0, continuous, non-decreasing, subadditive", location=location
        )
    if outcome.verdict is Verdict.REFUTED:
        query, answer = outcome.failure()

        def text(w: Witness) -> str:
            return f"not a modulus: {query.name} fails at " + ", ".join(f"{k.name} = {show(v)}" for k, v in w.values)

        return refuted(
            MODULUS,
            outcome,
            decide(query.formula, model_values(answer, query.variables)),
            text,
            f"the solver says {query.name} is false",
            location=location,
        )
    return result(MODULUS, outcome, outcome.verdict, f"could not decide whether {moduli} is a modulus", location=location)


@dataclass(frozen=True, slots=True)
class _Bound:
    """One drift bound a trajectory must obey: w, and the part of C it bounds.

    The top-level `drift` bounds the whole certificate in the space's norm. A constraint with
    its own drift (correction E5) bounds only what that constraint can see: C's change on the
    coordinates the constraint reads, in the quotient norm |v|_S = min{|u| : u_S = v_S}. That
    is exactly what its erosion uses (a ball of radius w_i in the full norm, tested against
    that one constraint, which cannot tell u from any u' with u'_S = u_S); for the max, sum
    and diagonal norms it is the norm of v_S alone, for a weighted norm M the form
    ((M^-1)_SS)^-1.
    """

    name: str
    modulus: sympy.Expr
    drift: Drift
    coordinates: tuple[int, ...]
    norm: Norm
    owner: str | None  # the constraint whose own bound it is; None for the top-level drift


def _bounds(model) -> list[_Bound]:
    out: list[_Bound] = []
    everything = tuple(range(len(model.symbols)))
    for p in model.pieces:
        own = model.spec.admissible[p.index].drift is not None
        read = tuple(i for i, x in enumerate(model.symbols) if x in p.expr.free_symbols) if own else everything
        key = (p.drift.modulus, read, p.constraint.text if own else None)
        if any((b.modulus, b.coordinates, b.owner) == key for b in out):
            continue
        w = expr_text(p.drift.modulus)
        if own:
            seen = ", ".join(model.symbols[i].name for i in read)
            name = f"'{p.constraint.text}': C's change in ({seen}) <= w(s2 - s1) for w(h) = {w}"
        else:
            name = f"|C(s2) - C(s1)| <= w(s2 - s1) for w(h) = {w}"
        out.append(_Bound(name, p.drift.modulus, p.drift, read, model.norm.quotient(read), p.constraint.text if own else None))
    return out


def _change(traj, bound: _Bound, s1, s2) -> tuple[sympy.Expr, ...]:
    return tuple(traj[i].subs(S, s2) - traj[i].subs(S, s1) for i in bound.coordinates)


def check_trajectory(ctx: Context) -> Result | None:
    model = ctx.model
    stated = model.spec.trajectory  # the model's C(s) is built from it: both or neither
    if model.trajectory is None or stated is None:
        return None
    location = stated.location
    traj = model.trajectory
    queries: list[Query] = []
    for component in traj:
        queries += _defined(component, S, model.window, "C(s)")
    bounds = {b.name: b for b in _bounds(model)}
    for b in bounds.values():
        formula = conjunction(
            S1 >= 0, S2 >= S1, S2 <= model.window, sympy.Not(b.norm.within(_change(traj, b, S1, S2), b.modulus.subs(H, S2 - S1)))
        )
        queries.append(Query(b.name, formula, "unsat", (S1, S2)))
    outcome = discharge(ctx.backend, queries, ctx.timeout_s)
    described = "C(s) = (" + ", ".join(stated.texts) + ")"
    per = " (each constraint's own bound on what it reads)" if any(b.owner for b in bounds.values()) else ""
    if outcome.verdict is Verdict.PROVED:
        return result(
            TRAJECTORY,
            outcome,
            Verdict.PROVED,
            f"{described} obeys the drift bound{per} on [0, {show(model.window)}]",
            location=location,
        )
    if outcome.verdict is not Verdict.REFUTED:
        return result(
            TRAJECTORY, outcome, outcome.verdict, f"could not decide whether {described} obeys the drift bound", location=location
        )
    query, answer = outcome.failure()
    decision = decide(query.formula, model_values(answer, query.variables))
    if query.variables == (S,):  # an undefined C(s): the witness is the instant s
        return refuted(
            TRAJECTORY,
            outcome,
            decision,
            lambda w: f"{query.name.split(': ')[1]} fails at s = {show(w[S])}: C(s) is not real there",
            f"the solver says {query.name.split(': ')[1]} fails",
            location=location,
        )
    b = bounds[query.name]

    def text(w: Witness) -> str:
        s1, s2 = w[S1], w[S2]
        moved = b.norm.value(_change(traj, b, s1, s2))
        allowed = b.modulus.subs(H, s2 - s1)
        kind = (
            f"Lipschitz constant {show(b.drift.lipschitz)}" if b.drift.lipschitz is not None else f"w(h) = {expr_text(b.modulus)}"
        )
        whose = f"the {kind} of '{b.owner}'" if b.owner else f"the {kind}"
        seen = "" if not b.owner else f" in ({', '.join(model.symbols[i].name for i in b.coordinates)})"
        cex = f"{described} violates the drift bound: on [{show(s1)}, {show(s2)}] C moves {show(moved)}{seen}, but {whose} allows {show(allowed)}"
        if b.drift.lipschitz is not None and any(_sqrt_arguments(c) for c in traj):
            cex += (
                " (correction E3: a sqrt envelope has unbounded slope at 0, so no Lipschitz constant bounds it;"
                " use a modulus such as max(L*h, sigma*sqrt(h)))"
            )
        return cex

    return refuted(
        TRAJECTORY, outcome, decision, text, f"the solver says {described} violates the drift bound", location=location
    )
