"""Thm 4.8 (optimal single step with latency), in its open-loop worst-case form (corrections E1, E6).

From a known reset point x, with the worst-case horizon tau*(x) = sup{s : w(s) <= sd(x)} and
L_reg <= tau*(x): initiating R at t_r = tau*(x) - L_reg is safe for every admissible trajectory,
any later initiation is unsafe for the worst-case trajectory, and t_r >= 0. On a sampled actuator
the grid point t_g with t_g <= t_r < t_g + dt (round down) is then the latest safe grid time: it is
<= t_r (safe) and t_g + dt > t_r (unsafe).

As printed (with "maintaining V = 1" at every sample read before the regeneration lands) the
theorem is true: `thm-4.8.as-printed`.
"""

from __future__ import annotations

import z3

from .base import NegatedStatement, Theorem, theorem
from .encoding import Interval, Modulus, clean, ite, num, real_fn, zabs

_NOTE = """
Thm 4.8 corrected (E1, E6), 1-D, any modulus, open loop from a reset point x in A: let
tau* = tau*(x) (w(tau*) <= sd(x), and w(s) > sd(x) for s > tau*) and L_reg <= tau*. Then
(safe) every admissible trajectory from x stays in A until a regeneration initiated at any
t <= t_r = tau* - L_reg lands; (optimal) for any t > t_r the worst-case trajectory x -+ w(s) is
admissible and leaves A before t + L_reg; (realizable) t_r >= 0. Rounding t_r down to the sampling
grid keeps safety and is optimal among grid times (both facts are instances of the first two).
Proof idea: |c(s) - x| <= w(s) <= w(tau*) <= sd(x) for s <= tau*; the worst case is admissible by
subadditivity and is outside A at s = (tau* + t + L_reg) / 2 > tau*.
Solver: A a closed interval with a boundary, w uninterpreted (w(0) = 0, monotone, subadditive at the
arguments used, the sup property of tau* at one point), c uninterpreted. unsat.
"""

_NOTE_AS_PRINTED = """
Thm 4.8 as printed: with tau_dt the first sample where V = 0 and "maintaining V = 1" meaning every
sample read on the old object (strictly before the regeneration lands: E2 reads after applying)
has V = 1, the latest initiation is t_r = tau_dt - L_reg, and t_r >= 0 when L_reg <= tau_dt. True.
Solver: V an uninterpreted predicate of the sample time, false at tau_dt and true before it. unsat.
The paper's error lies elsewhere: a closed-loop engine learns tau_dt only at tau_dt (E1, alg-2).
"""

_NOTE_NO_LEAD = """
Mutation of thm-4.8: initiate at tau* instead of tau* - L_reg (no latency lead). Satisfiable: the
regeneration lands at tau* + L_reg and the trajectory may leave A in between.
"""

_NOTE_NO_SUBADD = """
Mutation of thm-4.8: drop subadditivity of the modulus. Satisfiable: the worst-case trajectory
x - w(s) need not be admissible, so the optimality witness fails.
"""

_NOTE_LATE = """
Mutation of thm-4.8: drop the hypothesis L_reg <= tau*(x) (E6: an obligation of its own, not a
consequence of Axiom 1). Satisfiable: t_r = tau* - L_reg < 0, the regeneration cannot be initiated
in time.
"""


def _query(*, lead: bool = True, subadditive: bool = True, latency_fits: bool = True) -> NegatedStatement:
    A = Interval.symbolic()
    w = Modulus("w")
    c = real_fn("c")
    x, tau, lreg = z3.Reals("x tau_star L_reg")
    t, s, t2, s1, s2 = z3.Reals("t s t_late s1 s2")
    d = A.sd(x)
    t_r = tau - lreg if lead else tau
    down = A.nearer_lo(x)

    def wc(time: z3.ArithRef) -> z3.ArithRef:  # the worst-case trajectory from x
        return ite(down, x - w(time), x + w(time))

    s_out = (tau + t2 + lreg) / 2  # a time after tau*, before the late regeneration lands
    hyps = [
        A.wellformed(),
        A.proper(),
        A.contains(x),
        tau >= 0,
        lreg >= 0,
        lreg <= tau if latency_fits else True,
        w(tau) <= d,  # tau* is the worst-case horizon: attained ...
        z3.Implies(s_out > tau, w(s_out) > d),  # ... and the supremum
        # safety: any admissible c from x, read at s
        c(num(0)) == x,
        w.drift(zabs(c(s) - c(num(0))), num(0), s),
        w.nonneg(s),
        w.mono(s, tau),
        # admissibility of the worst case at (s1, s2)
        w.nonneg(s1),
        w.mono(s1, s2),
        w.subadd(s1, s2 - s1, s2) if subadditive else True,
    ]
    unsafe = z3.And(0 <= t, t <= t_r, 0 <= s, s <= t + lreg, z3.Not(A.contains(c(s))))
    not_admissible = z3.And(0 <= s1, s1 <= s2, zabs(wc(s2) - wc(s1)) > w(s2 - s1))
    late_is_safe = z3.And(t2 > t_r, z3.Or(A.contains(wc(s_out)), not_admissible))
    goal = z3.Or(unsafe, late_is_safe, t_r < 0)
    return NegatedStatement(hypotheses=clean(hyps), goal=goal)


def _query_as_printed() -> NegatedStatement:
    V = z3.Function("V", z3.RealSort(), z3.BoolSort())
    tau_dt, lreg, s, t = z3.Reals("tau_dt L_reg s t")
    t_r = tau_dt - lreg
    hyps = (
        tau_dt >= 0,
        lreg > 0,
        lreg <= tau_dt,
        z3.Not(V(tau_dt)),  # tau_dt is a first sample with V = 0 ...
        z3.Implies(z3.And(0 <= s, s < tau_dt), V(s)),  # ... every sample before it has V = 1
    )
    goal = z3.Or(
        z3.And(0 <= s, s < t_r + lreg, z3.Not(V(s))),  # initiating at t_r: a stale V = 0 read
        z3.And(t > t_r, z3.Not(tau_dt < t + lreg)),  # a later initiation lands after tau_dt? no
        t_r < 0,
    )
    return NegatedStatement(hypotheses=hyps, goal=goal)


THEOREMS: tuple[Theorem, ...] = (
    theorem(
        id="thm-4.8",
        paper="Thm 4.8",
        erratum="E6",
        form="corrected",
        expect="proved",
        scope="1-D, every closed interval with a boundary, any modulus",
        note=_NOTE,
        query=_query,
    ),
    theorem(
        id="thm-4.8.as-printed",
        paper="Thm 4.8",
        erratum=None,
        form="published",
        expect="proved",
        scope="any certificate space (only the sample times matter)",
        note=_NOTE_AS_PRINTED,
        query=_query_as_printed,
    ),
    theorem(
        id="thm-4.8.mutation-no-latency-lead",
        paper="Thm 4.8",
        erratum="E1",
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_NO_LEAD,
        query=lambda: _query(lead=False),
    ),
    theorem(
        id="thm-4.8.mutation-no-subadditive",
        paper="Thm 4.8",
        erratum="E3",
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_NO_SUBADD,
        query=lambda: _query(subadditive=False),
    ),
    theorem(
        id="thm-4.8.mutation-latency-exceeds-horizon",
        paper="Thm 4.8",
        erratum="E6",
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_LATE,
        query=lambda: _query(latency_fits=False),
    ),
)
