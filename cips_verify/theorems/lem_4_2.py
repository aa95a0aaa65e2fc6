"""Lem 4.2 (inter-sample safety), with correction E1: latency belongs in the erosion radius.

Corrected statement: if |C(t) - C(s)| <= w(|t - s|) and the sample C(t_k) is in A (-) w(dt + L_reg),
then C(t) is in A for every t in [t_k, t_k + dt + L_reg]: through the next sample and, if that
sample triggers a regeneration, through the latency until the regeneration takes effect. The
project's `check` obligations for inter-sample/latency safety and erosion cite `lem-4.2`.

As printed (radius L dt, interval [t_k, t_k + dt]) the lemma is true (`lem-4.2.as-printed`); what is
false is its use across the latency (`lem-4.2.published`, the V2V numbers of E1).
"""

from __future__ import annotations

from fractions import Fraction

import z3

from .base import NegatedStatement, Theorem, theorem
from .encoding import Interval, Metric, Modulus, clean, num, real_fn, zabs

# V2V (paper Sec. 2 and 6.1): d_min = 3 m, L = 8.5 m/s, dt = 0.3 s, L_reg = 0.1 s
D_MIN, L_V2V, DT, L_REG = Fraction(3), Fraction(17, 2), Fraction(3, 10), Fraction(1, 10)

_NOTE = """
Lem 4.2 corrected (E1), 1-D: if C(t_k) is in A (-) w(dt + L_reg), then C(t) is in A for all t in
[t_k, t_k + dt + L_reg].
Proof idea: |C(t) - C(t_k)| <= w(t - t_k) <= w(dt + L_reg) (w non-decreasing), so C(t) lies in the
closed ball of radius w(dt + L_reg) around C(t_k), which is inside A.
Solver: A a closed interval with finite or infinite ends (erosion in closed form, see def-3.2), w an
uninterpreted modulus (w(0) = 0, non-decreasing at the two arguments used), C an uninterpreted
trajectory, all parameters symbolic. unsat. Tight: lem-4.3 proves that a smaller radius admits a
trajectory leaving A before the regeneration lands.
"""

_NOTE_METRIC = """
Lem 4.2 corrected (E1) in any metric space, for any set A: the ball-membership step. If C(t_k) is
in A (-) r with r = w(dt + L_reg) and d(C(t_k), C(t)) <= w(t - t_k) for t in [t_k, t_k + dt + L_reg],
then C(t) is in A.
Solver: uninterpreted sort of points, uninterpreted distance and set; A (-) r is any predicate with
the ball property (used at the one point C(t)). unsat: holds in every dimension and every norm.
"""

_NOTE_AS_PRINTED = """
Lem 4.2 as printed: if C(t_k) is in A (-) L dt then C(t) is in A for t in [t_k, t_k + dt]. True
(here with a general modulus w in place of L h, 1-D, every closed interval).
Solver: as lem-4.2 with radius w(dt) and window dt. unsat. The error of the paper is to apply it
across the latency (lem-4.2.published, alg-2.published).
"""

_NOTE_PUBLISHED = """
Lem 4.2 as the paper applies it (V2V case study: "remains within A* throughout the inter-sample
interval prior to regeneration"): radius L dt, safety claimed until the regeneration takes effect at
t_k + dt + L_reg. False (E1).
Counterexample at the paper's parameters d_min = 3, L = 8.5, dt = 0.3, L_reg = 0.1: the sample
C(0.3) = 5.55 is in A (-) L dt = [5.55, inf), and C(0.7) = 2.15 < 3 at the instant the
regeneration lands. Witness selection: C(0.3) on the published robust boundary, the gap closing at
the maximal rate L. sat.
"""

_NOTE_NO_LATENCY = """
Mutation of lem-4.2: erode by w(dt) instead of w(dt + L_reg) (drop the latency term). Satisfiable:
with L_reg > 0 a trajectory at the maximal rate leaves A between t_k + dt and the landing.
"""

_NOTE_NO_MONOTONE = """
Mutation of lem-4.2: drop the monotonicity of the modulus. Satisfiable: w(t - t_k) may then exceed
w(dt + L_reg), and the erosion radius no longer bounds the drift inside the window.
"""


def _query_1d(*, radius_latency: bool = True, window_latency: bool = True, monotone: bool = True) -> NegatedStatement:
    A = Interval.symbolic()
    w = Modulus("w")
    c = real_fn("c")
    dt, lreg, tk, t = z3.Reals("dt L_reg t_k t")
    radius_arg = dt + lreg if radius_latency else dt
    window = dt + lreg if window_latency else dt
    hyps = [
        A.wellformed(),
        dt > 0,
        lreg >= 0,
        w.nonneg(radius_arg),  # r = w(radius_arg) >= 0
        A.eroded(c(tk), w(radius_arg)),
        tk <= t,
        t <= tk + window,
        w.drift(zabs(c(t) - c(tk)), tk, t),
        w.mono(t - tk, radius_arg) if monotone else True,
    ]
    return NegatedStatement(hypotheses=clean(hyps), goal=z3.Not(A.contains(c(t))))


def _query_metric() -> NegatedStatement:
    M = Metric()
    w = Modulus("w")
    c = M.traj("c")
    dt, lreg, tk, t = z3.Reals("dt L_reg t_k t")
    r = w(dt + lreg)
    hyps = [
        dt > 0,
        lreg >= 0,
        M.E(c(tk), r),
        tk <= t,
        t <= tk + dt + lreg,
        w.drift(M.d(c(tk), c(t)), tk, t),
        w.mono(t - tk, dt + lreg),
        M.ball(c(tk), c(t), r),
    ]
    return NegatedStatement(hypotheses=clean(hyps), goal=z3.Not(M.inA(c(t))))


def _query_published() -> NegatedStatement:
    A = Interval.half_line(D_MIN)
    c = real_fn("c")
    tk, land = DT, DT + DT + L_REG  # the sample at 0.3; the packet triggered at 0.6 lands at 0.7
    radius = L_V2V * DT  # the paper's erosion, 2.55 m: A (-) L dt = [5.55, inf)
    hyps = (
        A.eroded(c(num(tk)), num(radius)),
        zabs(c(num(land)) - c(num(tk))) <= num(L_V2V * (land - tk)),
    )
    witness = (
        c(num(tk)) == num(D_MIN + radius),  # the sample sits on the published robust boundary
        c(num(land)) == c(num(tk)) - num(L_V2V * (land - tk)),  # the gap closes at the maximal rate
    )
    return NegatedStatement(hypotheses=hyps, goal=z3.Not(A.contains(c(num(land)))), witness=witness)


THEOREMS: tuple[Theorem, ...] = (
    theorem(
        id="lem-4.2",
        paper="Lem 4.2",
        erratum="E1",
        form="corrected",
        expect="proved",
        scope="1-D, every closed interval, any modulus",
        note=_NOTE,
        query=_query_1d,
    ),
    theorem(
        id="lem-4.2.metric",
        paper="Lem 4.2",
        erratum="E1",
        form="corrected",
        expect="proved",
        scope="any metric space, any set (ball-membership step)",
        note=_NOTE_METRIC,
        query=_query_metric,
    ),
    theorem(
        id="lem-4.2.as-printed",
        paper="Lem 4.2",
        erratum=None,
        form="published",
        expect="proved",
        scope="1-D, every closed interval, any modulus",
        note=_NOTE_AS_PRINTED,
        query=lambda: _query_1d(radius_latency=False, window_latency=False),
    ),
    theorem(
        id="lem-4.2.published",
        paper="Lem 4.2",
        erratum="E1",
        form="published",
        expect="refuted",
        scope="1-D instance (V2V: d_min = 3, L = 8.5, dt = 0.3, L_reg = 0.1)",
        note=_NOTE_PUBLISHED,
        query=_query_published,
    ),
    theorem(
        id="lem-4.2.mutation-no-latency",
        paper="Lem 4.2",
        erratum="E1",
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_NO_LATENCY,
        query=lambda: _query_1d(radius_latency=False),
    ),
    theorem(
        id="lem-4.2.mutation-no-monotone",
        paper="Lem 4.2",
        erratum="E1",
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_NO_MONOTONE,
        query=lambda: _query_1d(monotone=False),
    ),
)
