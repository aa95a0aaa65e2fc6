"""Lem 4.4 (surrogate safety) and Def 4.1 (dominance), with correction E10.

Corrected statement: let the surrogate u dominate the true certificate c in SIGNED distance to the
boundary, sd(u(t)) <= sd(c(t)). If a sample u(t_k) is in A (-) w(dt), then c(t_k) is in A (-) w(dt)
(so tau_surr <= tau_dt) and c stays in A on [t_k, t_k + dt]; hence c is in A on [0, tau_surr], and
with latency the regeneration must COMPLETE by tau_surr (be initiated at tau_surr - L_reg).

Published and false: (a) dominance in dist(x, A^c), which is 0 on the whole complement: with
Delta t = 0 (allowed by Def 3.1) a surrogate resting on the boundary dominates a true certificate
that has left A; (b) triggering at tau_surr is not safe once the regeneration takes L_reg.
"""

from __future__ import annotations

from fractions import Fraction

import z3

from .base import NegatedStatement, Theorem, theorem
from .encoding import Interval, Modulus, clean, lipschitz_pairs, num, real_fn, zabs, zmax

D_MIN, L_V2V, DT, L_REG = Fraction(3), Fraction(17, 2), Fraction(3, 10), Fraction(1, 10)

_NOTE = """
Lem 4.4 corrected (E10), 1-D, any modulus: if sd(u(t_k)) <= sd(c(t_k)) (sd the signed distance to
the boundary of A) and u(t_k) is in A (-) w(dt), then c(t_k) is in A (-) w(dt) and c(t) is in A for
t in [t_k, t_k + dt]. Applied to every sample before tau_surr: tau_surr <= tau_dt and c stays in A on
[0, tau_surr], so a regeneration that completes by tau_surr is safe.
Proof idea: in a normed space A (-) r = {sd >= r} for r >= 0, so dominance carries membership from
u to c; then Lem 4.2.
Solver: A a closed interval with at least one finite end (sd = min(x - lo, hi - x) over the finite
ends), u and c uninterpreted, w an uninterpreted modulus, dt >= 0 (Delta t = 0 included). The
universal "every sample before tau_surr" is used at the one sample t_k <= t. unsat.
"""

_NOTE_PUBLISHED = """
Lem 4.4 with Def 4.1 as published (dominance in dist(x, A^c)): false for Delta t = 0 (E10).
dist(x, A^c) is 0 on the whole complement, so a surrogate resting on the boundary "dominates" a
true certificate that is outside A: the surrogate never leaves A_0 = A (tau_surr = inf) while the
true certificate does.
Solver: A = [3, inf), L = 1, Delta t = 0; c L-Lipschitz from c(0) in A; dominance at both time
points used (for a constant u on the boundary it then holds at every time). Witness selection: u
constant, c starts on the boundary and leaves at the maximal rate, t = 1. sat: u = 3, c(0) = 3,
c(1) = 2.
"""

_NOTE_LATENCY = """
Lem 4.4 published, with latency: "triggering R at or before tau_surr guarantees validity" is false
when R takes L_reg to complete (E10: the regeneration must complete by tau_surr).
Counterexample with the V2V numbers (surrogate = the true gap, radius L dt): samples 8.1, 5.55, 3.0
at t = 0, 0.3, 0.6 so tau_surr = 0.6; triggered there, the regeneration lands at 0.7 with gap
2.15 < 3. Witness selection: the gap closes at the maximal rate, C(0.3) on the boundary 5.55. sat.
"""

_NOTE_DIST_POSITIVE = """
Lem 4.4 with Def 4.1's dist(x, A^c) dominance is TRUE when the erosion radius is positive
(w(dt) > 0): then dist(u, A^c) >= w(dt) > 0, so dist(c, A^c) > 0 puts c inside A, where dist(., A^c)
is the signed distance. The published failure (lem-4.4.published) needs radius 0 (Delta t = 0 or a
modulus that vanishes at dt); with latency the substantive error is lem-4.4.published-latency.
Solver: as lem-4.4 with max(0, sd) in place of sd and w(dt) > 0. unsat.
"""

_NOTE_DIST = """
Mutation of lem-4.4: dominance measured by dist(x, A^c) = max(0, sd(x)) instead of the signed
distance. Satisfiable (with erosion radius 0): E10's reason to use the signed distance.
"""


def _query(*, signed: bool = True, positive_radius: bool = False) -> NegatedStatement:
    A = Interval.symbolic()
    w = Modulus("w")
    u, c = real_fn("u"), real_fn("c")
    dt, tk, t = z3.Reals("dt t_k t")
    r = w(dt)

    def rank(x: z3.ArithRef) -> z3.ArithRef:
        return A.sd(x) if signed else zmax(num(0), A.sd(x))

    hyps = [
        A.wellformed(),
        A.proper(),
        dt >= 0,
        w.nonneg(dt),
        r > 0 if positive_radius else True,
        tk >= 0,
        tk <= t,
        t <= tk + dt,
        A.eroded(u(tk), r),  # a sample of the surrogate before tau_surr
        rank(u(tk)) <= rank(c(tk)),  # dominance at that sample
        w.drift(zabs(c(t) - c(tk)), tk, t),
        w.mono(t - tk, dt),
    ]
    goal = z3.Or(z3.Not(A.eroded(c(tk), r)), z3.Not(A.contains(c(t))))
    return NegatedStatement(hypotheses=clean(hyps), goal=goal)


def _query_published() -> NegatedStatement:
    A = Interval.half_line(D_MIN)
    L = num(1)
    u, c = real_fn("u"), real_fn("c")
    t = z3.Real("t")
    zero = num(0)

    def dist_c(x: z3.ArithRef) -> z3.ArithRef:  # dist(x, A^c) for A = [3, inf)
        return zmax(zero, x - num(D_MIN))

    hyps = (
        t > 0,
        A.contains(c(zero)),
        zabs(c(t) - c(zero)) <= L * t,
        A.contains(u(zero)),  # Delta t = 0: A_0 = A; the surrogate has not left it
        A.contains(u(t)),
        dist_c(u(zero)) <= dist_c(c(zero)),
        dist_c(u(t)) <= dist_c(c(t)),
    )
    witness = (u(t) == u(zero), t == 1, c(zero) == num(D_MIN), c(t) == c(zero) - L * t)
    return NegatedStatement(hypotheses=hyps, goal=z3.Not(A.contains(c(t))), witness=witness)


def _query_latency() -> NegatedStatement:
    A = Interval.half_line(D_MIN)
    c = real_fn("c")
    radius = L_V2V * DT  # published erosion L dt
    ticks = [Fraction(0), DT, 2 * DT]
    land = ticks[-1] + L_REG
    hyps = [
        A.eroded_interior(c(num(0)), num(radius)),  # C(R(I), 0) in int(A_dt) (Axiom 1)
        A.eroded(c(num(ticks[0])), num(radius)),
        A.eroded(c(num(ticks[1])), num(radius)),
        z3.Not(A.eroded(c(num(ticks[2])), num(radius))),  # tau_surr = 0.6: trigger there
        *lipschitz_pairs(c, [*ticks, land], L_V2V),
    ]
    witness = (
        c(num(ticks[1])) == num(D_MIN + radius),
        *[c(num(b)) == c(num(a)) - num(L_V2V * (b - a)) for a, b in zip(ticks, [*ticks[1:], land])],
    )
    return NegatedStatement(hypotheses=tuple(hyps), goal=z3.Not(A.contains(c(num(land)))), witness=witness)


THEOREMS: tuple[Theorem, ...] = (
    theorem(
        id="lem-4.4",
        paper="Lem 4.4",
        erratum="E10",
        form="corrected",
        expect="proved",
        scope="1-D, every closed interval with a boundary, any modulus",
        note=_NOTE,
        query=_query,
    ),
    theorem(
        id="lem-4.4.published",
        paper="Lem 4.4",
        erratum="E10",
        form="published",
        expect="refuted",
        scope="1-D instance (A = [3, inf), L = 1, Delta t = 0)",
        note=_NOTE_PUBLISHED,
        query=_query_published,
    ),
    theorem(
        id="lem-4.4.published-latency",
        paper="Lem 4.4",
        erratum="E10",
        form="published",
        expect="refuted",
        scope="1-D instance (V2V: d_min = 3, L = 8.5, dt = 0.3, L_reg = 0.1)",
        note=_NOTE_LATENCY,
        query=_query_latency,
    ),
    theorem(
        id="lem-4.4.dist-complement-positive-radius",
        paper="Lem 4.4",
        erratum="E10",
        form="corrected",
        expect="proved",
        scope="1-D, every closed interval with a boundary, any modulus with w(dt) > 0",
        note=_NOTE_DIST_POSITIVE,
        query=lambda: _query(signed=False, positive_radius=True),
    ),
    theorem(
        id="lem-4.4.mutation-dist-complement",
        paper="Lem 4.4",
        erratum="E10",
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_DIST,
        query=lambda: _query(signed=False),
    ),
)
