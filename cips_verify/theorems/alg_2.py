"""Alg 2 (the closed-loop runtime engine): safety, with corrections E1, E2, E6.

The corrected engine samples every dt, reads the certificate AFTER applying a completed
regeneration (E2), requests a regeneration when the sample is outside A (-) w(dt + L_reg) and none
is pending (E2), and the regeneration takes effect when it completes, L_reg later (E1), with its
certificate in A (-) w(dt + L_reg) (Axiom 1, E6).

Safety is proved by an inductive invariant over the engine's state after each tick: the time p of
the last reference point (a sample in the robust region, or the reset point of the current
object), the pending flag and the landing time:

    Inv:  C(p) in A (-) r,  p <= now,  (not pending -> p = now),
          (pending -> now <= land <= p + dt + L_reg)

Obligations: Init (the first tick satisfies Inv), Step (Inv is preserved by one tick of the
engine), Safe (under Inv the certificate in effect at any time t in [now, now + dt] is in A). By
induction on ticks the engine is safe for every run, every trajectory, every number of
regenerations. The published engine (erosion L dt) is refuted by a bounded run (BMC) at the
paper's V2V numbers.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import z3

from .base import NegatedStatement, Theorem, theorem
from .encoding import Interval, Metric, Modulus, clean, conj, lipschitz_pairs, num, real_fn, zabs

D_MIN, L_V2V, DT, L_REG = Fraction(3), Fraction(17, 2), Fraction(3, 10), Fraction(1, 10)

_NOTE = """
Alg 2 corrected (E1, E2, E6), 1-D, any closed interval, any modulus: the engine that samples every
dt, reads after applying a completed regeneration, requests one (if none is pending) when the sample
is outside A (-) w(dt + L_reg), and whose regeneration takes effect when it completes L_reg later
with its certificate in A (-) w(dt + L_reg), keeps the certificate in effect inside A at all times.
Proof idea: the inductive invariant "the last reference point p (a robust sample or a reset point)
is in A (-) w(dt + L_reg), and the pending regeneration lands by p + dt + L_reg"; between ticks
every time is within dt + L_reg of a reference point of the object in effect (Lem 4.2).
Solver: three obligations (Init, Step, Safe) negated and disjoined; the pre-state, the two objects
(before and after a landing) and the modulus are uninterpreted, dt > 0, L_reg >= 0 symbolic. unsat:
the engine is safe for every run (induction over ticks).
"""

_NOTE_METRIC = """
Alg 2 corrected in any metric space and for any set A: the same invariant and obligations with
uninterpreted points, distance and set, and A (-) r any predicate with the ball property. unsat:
the engine is safe in every dimension and every norm, given an exact robust region (or any inner
approximation of A (-) w(dt + L_reg) that the engine tests against).
"""

_NOTE_V2V = """
Alg 2 corrected at the V2V numbers (d_min = 3, L = 8.5, dt = 0.3, L_reg = 0.1): the robust boundary
3 + 8.5 (0.3 + 0.1) = 6.4 m is safe for every run (E1: "z3 finds no counterexample there").
Solver: the invariant obligations of alg-2 with these numerals and the Lipschitz modulus 8.5 h.
unsat.
"""

_NOTE_V2V_NEXT = """
Alg 2 with the regeneration applied at the first tick at or after its completion (Alg 2 as printed,
E1): the latency is effectively D = ceil(L_reg / dt) dt = 0.3 and the robust boundary
3 + 8.5 (0.3 + 0.3) = 8.1 m is safe for every run at the V2V numbers.
Proof idea: the request made at tick k dt takes effect at the first tick >= k dt + L_reg, which is
<= k dt + D, and k dt <= p + dt; ticks are integers times dt.
Solver: invariant obligations as in alg-2 with integer tick counters. unsat.
"""

_NOTE_PUBLISHED = """
Alg 2 published (Phase 1 erodes by L dt): unsafe (E1). Bounded run at the paper's V2V numbers
(d_min = 3, L = 8.5, dt = 0.3, L_reg = 0.1, robust boundary 5.55 m): the gap is 8.1, 5.55, 3.0 at
t = 0, 0.3, 0.6 (5.55 is inside the closed region, so no trigger at 0.3); the trigger fires at 0.6 and
the packet lands at 0.7 with gap 2.15 < 3.
Solver: three ticks of the engine from a reset point in int(A (-) L dt); the gap at every time used,
8.5-Lipschitz between all of them (extended linearly). Witness selection: the gap closes at the
maximal rate and the sample before the trigger lies on the robust boundary. sat.
"""

_NOTE_ETC = """
Alg 2 with the paper's heuristic-ETC threshold 6.20 m (Sec. 6.3): unsafe for the same reason (E1).
Bounded run at the V2V numbers: gaps 8.75, 6.2, 3.65 at t = 0, 0.3, 0.6, trigger at 0.6, landing at
0.7 with gap 2.8 < 3. Same encoding and witness selection as alg-2.published. sat.
"""

_NOTE_V2V_NO_LATENCY = """
Mutation of alg-2.v2v: erode by L dt (the published 5.55 m) instead of L (dt + L_reg). Satisfiable:
the Safe obligation fails for a state with a pending regeneration (a reachable one is
alg-2.published). Also shows that the numeral instance's hypotheses admit the critical window.
"""

_NOTE_V2V_NO_ROUNDING = """
Mutation of alg-2.v2v-next-tick: keep the effect at the next tick but erode by L (dt + L_reg)
(6.4 m) instead of L (dt + ceil(L_reg / dt) dt) (8.1 m). Satisfiable: E1's "8.1 m for Alg 2 as
printed".
"""

_NOTE_NO_LATENCY = """
Mutation of alg-2: erode by w(dt) instead of w(dt + L_reg). Satisfiable: the Safe obligation fails
(a pending regeneration lands up to dt + L_reg after the last reference point).
"""

_NOTE_NEXT_TICK = """
Mutation of alg-2: the regeneration takes effect at the first tick at or after its completion (Alg 2
as printed) while the engine still erodes by w(dt + L_reg). Satisfiable: the old object stays in
effect up to 2 dt + L_reg after its last reference point (E1: the sound boundary is then 8.1 m, not
6.4 m).
"""


@dataclass(frozen=True)
class _Line:
    """1-D certificate space with an interval region and the closed-form erosion."""

    A: Interval

    def traj(self, name: str) -> z3.FuncDeclRef:
        return real_fn(name)

    def inA(self, x: z3.ExprRef) -> z3.BoolRef:
        return self.A.contains(x)

    def inE(self, x: z3.ExprRef, r: z3.ArithRef) -> z3.BoolRef:
        return self.A.eroded(x, r)

    def dist(self, x: z3.ExprRef, y: z3.ExprRef) -> z3.ArithRef:
        return zabs(y - x)

    def ball(self, x: z3.ExprRef, y: z3.ExprRef, r: z3.ArithRef) -> bool | z3.BoolRef:
        return True  # implied by the closed form of the erosion (def-3.2)

    def hyps(self) -> list[bool | z3.BoolRef]:
        return [self.A.wellformed()]


@dataclass(frozen=True)
class _Space:
    """Any metric space and any set (uninterpreted)."""

    M: Metric

    def traj(self, name: str) -> z3.FuncDeclRef:
        return self.M.traj(name)

    def inA(self, x: z3.ExprRef) -> z3.BoolRef:
        return self.M.inA(x)

    def inE(self, x: z3.ExprRef, r: z3.ArithRef) -> z3.BoolRef:
        return self.M.E(x, r)

    def dist(self, x: z3.ExprRef, y: z3.ExprRef) -> z3.ArithRef:
        return self.M.d(x, y)

    def ball(self, x: z3.ExprRef, y: z3.ExprRef, r: z3.ArithRef) -> bool | z3.BoolRef:
        return self.M.ball(x, y, r)

    def hyps(self) -> list[bool | z3.BoolRef]:
        return []


def _invariant_query(
    space: _Line | _Space,
    w: Modulus,
    dt: z3.ArithRef,
    lreg: z3.ArithRef,
    radius_arg: z3.ArithRef,
    *,
    next_tick: bool = False,
    symbolic: bool = True,
) -> NegatedStatement:
    """Init, Step and Safe for the engine with erosion radius r = w(radius_arg)."""
    r = w(radius_arg)
    ca, cb, c0 = space.traj("c_cur"), space.traj("c_new"), space.traj("c_init")
    now, p, land, t, land0 = z3.Reals("now p land t land_0")
    pending = z3.Bool("pending")

    def inv(obj_p: z3.ExprRef, now_: z3.ArithRef, p_: z3.ArithRef, pend: z3.BoolRef | bool, land_: z3.ArithRef) -> z3.BoolRef:
        pend_b = z3.BoolVal(pend) if isinstance(pend, bool) else pend
        return z3.And(
            space.inE(obj_p, r),
            p_ <= now_,
            z3.Implies(z3.Not(pend_b), p_ == now_),
            z3.Implies(pend_b, z3.And(now_ <= land_, land_ <= p_ + dt + lreg)),
        )

    hyps: list[bool | z3.BoolRef] = [*space.hyps(), w.nonneg(radius_arg)]
    if symbolic:
        hyps += [dt > 0, lreg >= 0]
    # Init: tick 0 reads the initial object's reset point, which is in A (-) r
    init_fails = z3.And(space.inE(c0(num(0)), r), z3.Not(inv(c0(num(0)), num(0), num(0), False, land0)))
    # Step: one tick of the engine
    now2 = now + dt
    applied = z3.And(pending, land <= now2)
    effect = now2 if next_tick else land  # when the new object takes effect
    hyps.append(z3.Implies(applied, space.inE(cb(effect), r)))  # Axiom 1: the reset point
    p_mid = z3.If(applied, effect, p)
    pending_mid = z3.And(pending, z3.Not(applied))

    def cur(time: z3.ArithRef) -> z3.ExprRef:  # the object in effect after this tick's landing
        return z3.If(applied, cb(time), ca(time))

    inside = space.inE(cur(now2), r)  # E2: read after applying
    p2 = z3.If(inside, now2, p_mid)
    trig = z3.And(z3.Not(inside), z3.Not(pending_mid))
    pending2 = z3.Or(pending_mid, trig)
    land2 = z3.If(trig, now2 + lreg, land)
    pre = inv(ca(p), now, p, pending, land)
    step_fails = z3.And(pre, z3.Not(inv(cur(p2), now2, p2, pending2, land2)))
    # Safe: the certificate in effect at t in [now, now + dt]
    if next_tick:
        new = z3.BoolVal(False)  # the pending object takes effect at a tick >= now + dt
    else:
        new = z3.And(pending, land <= t)
    obj_t = z3.If(new, cb(t), ca(t))
    hyps += [
        z3.Implies(new, space.inE(cb(land), r)),
        w.drift(space.dist(ca(p), ca(t)), p, t),
        w.mono(t - p, radius_arg),
        space.ball(ca(p), ca(t), r),
        w.drift(space.dist(cb(land), cb(t)), land, t),
        w.mono(t - land, radius_arg),
        space.ball(cb(land), cb(t), r),
    ]
    safe_fails = z3.And(pre, now <= t, t <= now + dt, z3.Not(space.inA(obj_t)))
    return NegatedStatement(hypotheses=clean(hyps), goal=z3.Or(init_fails, step_fails, safe_fails))


def _query_1d(*, latency: bool = True, next_tick: bool = False) -> NegatedStatement:
    dt, lreg = z3.Reals("dt L_reg")
    radius_arg = dt + lreg if latency else dt
    space = _Line(Interval.symbolic())
    return _invariant_query(space, Modulus("w"), dt, lreg, radius_arg, next_tick=next_tick)


def _query_metric() -> NegatedStatement:
    dt, lreg = z3.Reals("dt L_reg")
    return _invariant_query(_Space(Metric()), Modulus("w"), dt, lreg, dt + lreg)


def _query_v2v(*, latency: bool = True) -> NegatedStatement:
    dt, lreg = num(DT), num(L_REG)
    radius_arg = dt + lreg if latency else dt
    return _invariant_query(_Line(Interval.half_line(D_MIN)), Modulus(lipschitz=L_V2V), dt, lreg, radius_arg, symbolic=False)


def _query_v2v_next_tick(*, rounded: bool = True) -> NegatedStatement:
    """Regeneration applied at the first tick >= completion; ticks are integers n, k."""
    A = Interval.half_line(D_MIN)
    dt, lreg = DT, L_REG
    D = Fraction(-((-lreg) // dt)) * dt if rounded else lreg  # ceil(L_reg / dt) * dt = 3/10
    r = num(L_V2V * (dt + D))  # 5.1: the robust region [8.1, inf)
    ca, cb, c0 = real_fn("c_cur"), real_fn("c_new"), real_fn("c_init")
    n, k = z3.Ints("n k")  # now = n dt; the pending request was made at tick k
    p, land, t = z3.Reals("p land t")
    pending = z3.Bool("pending")

    def tick(i: z3.ArithRef) -> z3.ArithRef:
        return z3.ToReal(i) * num(dt)

    def inv(
        obj_p: z3.ExprRef,
        n_: z3.ArithRef,
        p_: z3.ArithRef,
        pend: z3.BoolRef,
        land_: z3.ArithRef,
        k_: z3.ArithRef,
    ) -> z3.BoolRef:
        now_ = tick(n_)
        return z3.And(
            A.eroded(obj_p, r),
            p_ <= now_,
            z3.Implies(z3.Not(pend), p_ == now_),
            z3.Implies(
                pend,
                z3.And(now_ < land_, land_ == tick(k_) + num(lreg), k_ <= n_, tick(k_) <= p_ + num(dt)),
            ),
        )

    zero_i = z3.IntVal(0)
    start = inv(c0(num(0)), zero_i, num(0), z3.BoolVal(False), num(0), zero_i)
    init_fails = z3.And(A.eroded(c0(num(0)), r), z3.Not(start))
    n2 = n + 1
    now2 = tick(n2)
    applied = z3.And(pending, land <= now2)

    def cur(time: z3.ArithRef) -> z3.ArithRef:
        return z3.If(applied, cb(time), ca(time))

    p_mid = z3.If(applied, now2, p)
    pending_mid = z3.And(pending, z3.Not(applied))
    inside = A.eroded(cur(now2), r)
    p2 = z3.If(inside, now2, p_mid)
    trig = z3.And(z3.Not(inside), z3.Not(pending_mid))
    pending2 = z3.Or(pending_mid, trig)
    land2 = z3.If(trig, now2 + num(lreg), land)
    k2 = z3.If(trig, n2, k)
    pre = inv(ca(p), n, p, pending, land, k)
    step_fails = z3.And(pre, z3.Not(inv(cur(p2), n2, p2, pending2, land2, k2)))
    now = tick(n)
    hyps = (
        n >= 0,
        z3.Implies(applied, A.eroded(cb(now2), r)),
        z3.Implies(p <= t, zabs(ca(t) - ca(p)) <= num(L_V2V) * (t - p)),
    )
    safe_fails = z3.And(pre, now <= t, t <= now + num(dt), z3.Not(A.contains(ca(t))))
    return NegatedStatement(hypotheses=hyps, goal=z3.Or(init_fails, step_fails, safe_fails))


def _query_bmc(threshold: Fraction) -> NegatedStatement:
    """Three ticks of the engine against the robust boundary `threshold` (V2V numbers)."""
    A = Interval.half_line(D_MIN)
    radius = threshold - D_MIN
    c = real_fn("c")
    ticks = [Fraction(0), DT, 2 * DT]
    lands = [tk + L_REG for tk in ticks]
    hyps: list[z3.BoolRef] = [A.eroded_interior(c(num(0)), num(radius))]  # Axiom 1 (published A_dt)
    hyps += lipschitz_pairs(c, sorted({*ticks, *lands}), L_V2V)
    triggers: list[z3.BoolRef] = []  # trigger at tick j (no request pending: none before)
    violations = []
    for j, tk in enumerate(ticks):
        inside = A.eroded(c(num(tk)), num(radius))
        trig = conj(z3.Not(inside), *[z3.Not(earlier) for earlier in triggers])
        # until this first regeneration lands the initial object is in effect: it must stay in A
        outside = [z3.Not(A.contains(c(num(s)))) for s in [*ticks[: j + 1], lands[j]]]
        violations.append(z3.And(trig, z3.Or(*outside)))
        triggers.append(trig)
    times = sorted({*ticks, *lands})
    witness = (
        c(num(DT)) == num(threshold),  # the sample before the trigger lies on the robust boundary
        *[c(num(b)) == c(num(a)) - num(L_V2V * (b - a)) for a, b in zip(times, times[1:])],
    )
    return NegatedStatement(hypotheses=tuple(hyps), goal=z3.Or(*violations), witness=witness)


THEOREMS: tuple[Theorem, ...] = (
    theorem(
        id="alg-2",
        paper="Alg 2",
        erratum="E1",
        form="corrected",
        expect="proved",
        scope="1-D, every closed interval, any modulus, every run (induction over ticks)",
        note=_NOTE,
        query=_query_1d,
    ),
    theorem(
        id="alg-2.metric",
        paper="Alg 2",
        erratum="E1",
        form="corrected",
        expect="proved",
        scope="any metric space, any set, any modulus, every run",
        note=_NOTE_METRIC,
        query=_query_metric,
    ),
    theorem(
        id="alg-2.v2v",
        paper="Alg 2",
        erratum="E1",
        form="corrected",
        expect="proved",
        scope="1-D instance (V2V), every run",
        note=_NOTE_V2V,
        query=_query_v2v,
    ),
    theorem(
        id="alg-2.v2v-next-tick",
        paper="Alg 2",
        erratum="E1",
        form="corrected",
        expect="proved",
        scope="1-D instance (V2V, effect at the next tick), every run",
        note=_NOTE_V2V_NEXT,
        query=_query_v2v_next_tick,
    ),
    theorem(
        id="alg-2.published",
        paper="Alg 2",
        erratum="E1",
        form="published",
        expect="refuted",
        scope="1-D instance (V2V: d_min = 3, L = 8.5, dt = 0.3, L_reg = 0.1), bounded run",
        note=_NOTE_PUBLISHED,
        query=lambda: _query_bmc(D_MIN + L_V2V * DT),
    ),
    theorem(
        id="alg-2.published-etc",
        paper="Alg 2",
        erratum="E1",
        form="published",
        expect="refuted",
        scope="1-D instance (V2V, heuristic ETC threshold 6.20 m), bounded run",
        note=_NOTE_ETC,
        query=lambda: _query_bmc(Fraction(31, 5)),
    ),
    theorem(
        id="alg-2.v2v.mutation-no-latency",
        paper="Alg 2",
        erratum="E1",
        form="mutation",
        expect="refuted",
        scope="1-D instance (V2V)",
        note=_NOTE_V2V_NO_LATENCY,
        query=lambda: _query_v2v(latency=False),
    ),
    theorem(
        id="alg-2.v2v-next-tick.mutation-no-rounding",
        paper="Alg 2",
        erratum="E1",
        form="mutation",
        expect="refuted",
        scope="1-D instance (V2V, effect at the next tick)",
        note=_NOTE_V2V_NO_ROUNDING,
        query=lambda: _query_v2v_next_tick(rounded=False),
    ),
    theorem(
        id="alg-2.mutation-no-latency",
        paper="Alg 2",
        erratum="E1",
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_NO_LATENCY,
        query=lambda: _query_1d(latency=False),
    ),
    theorem(
        id="alg-2.mutation-next-tick",
        paper="Alg 2",
        erratum="E1",
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_NEXT_TICK,
        query=lambda: _query_1d(next_tick=True),
    ),
)
