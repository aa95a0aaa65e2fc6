"""Thm 4.9 (minimal regeneration sequence with latency), with correction E11 (and E6).

Regeneration k lands at l_k (initiated at l_k - L_reg); the object it creates expires at
e(l_k) = l_k + h(l_k), h(l) = tau_dt(R(I(l))) the post-reset horizon. A valid sequence has
l_1 <= tau_0 = tau_dt(I_0) and l_{k+1} <= e(l_k); it covers [0, T] with M regenerations if
e(l_M) >= T (or tau_0 >= T for M = 0). Greedy: l_1 = tau_0, l_{k+1} = e(l_k), i.e. initiations
t_1 = tau_0 - L_reg, t_{k+1} = t_k + h(l_k): the period is tau, not tau - L_reg.

Corrected: greedy is minimal when e is non-decreasing; for a constant post-reset horizon tau_R the
minimal count is max(0, ceil((T - tau_0) / tau_R)); with tau_R >= L_reg and tau_0 >= L_reg (E6) each
request is made at or after t = 0 and after the previous regeneration took effect.
Published and false: greedy is not minimal when e decreases somewhere.
"""

from __future__ import annotations

from fractions import Fraction

import z3

from .base import NegatedStatement, Theorem, theorem
from .encoding import clean, num, real_fn

_NOTE = """
Thm 4.9 corrected (E11, E6). (a) If the expiry e(l) = l + h(l) is non-decreasing, the greedy sequence
needs no more regenerations than any valid sequence: by induction l'_k <= l_k (base: l'_1 <= tau_0
= l_1; step: l'_{k+1} <= e(l'_k) <= e(l_k) = l_{k+1}), hence e(l'_M) <= e(l_M). (b) For a constant
post-reset horizon tau_R > 0 the minimal count is N = max(0, ceil((T - tau_0) / tau_R)): the
greedy M-step expiry is tau_0 + M tau_R, which reaches T iff M >= N. (c) The greedy initiations
satisfy t_{k+1} - t_k = h(l_k) (the period is tau), and with tau_0 >= L_reg and tau_R >= L_reg every
initiation is >= 0 and not before the previous regeneration took effect (E6).
Solver: h uninterpreted (monotone expiry as an instance at the pair compared), base, step and
conclusion of the induction as three disjuncts (the induction itself is the meta-argument); N
written with correction E11's formula via to_int (floor) and division; nonlinear integer/real arithmetic.
unsat.
"""

_NOTE_PUBLISHED = """
Thm 4.9 published (greedy minimal for every post-reset horizon): false (E11).
The solver finds a post-reset horizon h for which regenerating early pays: with tau_0 = 2, T = 10,
L_reg = 1/2, a sequence of two regenerations covers [0, 10] while the greedy sequence's two
regenerations expire before T, so greedy needs more. In every such model the expiry l + h(l) is not
monotone (a later landing expires earlier: E11's condition fails). Realizability is asserted:
landings after L_reg, h >= L_reg (E6), each request after the previous regeneration took effect.
Correction E11 gives no numbers here, so no witness is selected; the tests re-check whatever model the
solver returns with exact arithmetic.
"""

_NOTE_NO_MONO = """
Mutation of thm-4.9: drop the monotonicity of the expiry l + h(l). Satisfiable: the induction step
l'_{k+1} <= l_{k+1} fails (the published counterexample).
"""

_NOTE_LATE = """
Mutation of thm-4.9: drop tau_R >= L_reg (E6). Satisfiable: the greedy request for regeneration
k + 1 would have to be made before regeneration k has taken effect (two requests in flight).
"""


def _query(*, monotone: bool = True, latency_fits: bool = True) -> NegatedStatement:
    h = real_fn("h")
    tau0, T, lreg = z3.Reals("tau_0 T L_reg")
    a_alt, a, b_alt = z3.Reals("l_alt_k l_k l_alt_k1")
    hyps: list[z3.BoolRef | bool] = [
        tau0 >= 0,
        lreg >= 0,
        z3.Implies(a_alt <= a, a_alt + h(a_alt) <= a + h(a)) if monotone else True,
    ]

    def e(landing: z3.ArithRef) -> z3.ArithRef:  # the expiry of the object created at `landing`
        return landing + h(landing)

    base = z3.And(a_alt <= tau0, a == tau0, a_alt > a)
    step = z3.And(a_alt <= a, b_alt <= e(a_alt), b_alt > e(a))
    final = z3.And(a_alt <= a, e(a_alt) >= T, e(a) < T)
    # (b) constant tau_R
    tau_R = z3.Real("tau_R")
    M = z3.Int("M")
    ratio = (T - tau0) / tau_R
    ceil = -z3.ToInt(-ratio)
    N = z3.If(ceil >= 0, ceil, z3.IntVal(0))
    hyps += [tau_R > 0]
    count_low = tau0 + z3.ToReal(N) * tau_R < T  # the greedy N-step expiry misses T
    count_high = z3.And(M >= 0, tau0 + z3.ToReal(M) * tau_R >= T, M < N)  # fewer would do
    # (c) initiation times
    hyps += [tau0 >= lreg, tau_R >= lreg if latency_fits else True]
    lk = z3.Real("l_greedy")
    t_k, t_k1 = lk - lreg, (lk + h(lk)) - lreg
    period = t_k1 - t_k != h(lk)
    first_negative = tau0 - lreg < 0
    overlap = z3.And(lk >= 0, (lk + tau_R) - lreg < lk)  # request k + 1 before l_k (constant tau_R)
    goal = z3.Or(base, step, final, count_low, count_high, period, first_negative, overlap)
    return NegatedStatement(hypotheses=clean(hyps), goal=goal)


def _query_published() -> NegatedStatement:
    h = real_fn("h")
    tau0, T, lreg = num(2), num(10), num(Fraction(1, 2))
    l1, l2 = z3.Reals("alt_l1 alt_l2")  # the cheaper sequence: two regenerations
    g1 = tau0
    g2 = g1 + h(g1)  # greedy landings
    hyps = (
        h(l1) >= lreg,
        h(l2) >= lreg,
        h(g1) >= lreg,
        h(g2) >= lreg,
        l1 >= lreg,  # initiated at l1 - L_reg >= 0
        l1 <= tau0,
        l2 - lreg >= l1,  # one request in flight at a time
        l2 <= l1 + h(l1),
        l2 + h(l2) >= T,  # covers [0, T]
    )
    goal = g2 + h(g2) < T  # greedy's two regenerations do not
    return NegatedStatement(hypotheses=hyps, goal=goal)


THEOREMS: tuple[Theorem, ...] = (
    theorem(
        id="thm-4.9",
        paper="Thm 4.9",
        erratum="E11",
        form="corrected",
        expect="proved",
        scope="any certificate space (horizons only)",
        note=_NOTE,
        query=_query,
    ),
    theorem(
        id="thm-4.9.published",
        paper="Thm 4.9",
        erratum="E11",
        form="published",
        expect="refuted",
        scope="instance (tau_0 = 2, T = 10, L_reg = 1/2)",
        note=_NOTE_PUBLISHED,
        query=_query_published,
    ),
    theorem(
        id="thm-4.9.mutation-no-monotone-expiry",
        paper="Thm 4.9",
        erratum="E11",
        form="mutation",
        expect="refuted",
        scope="horizons only",
        note=_NOTE_NO_MONO,
        query=lambda: _query(monotone=False),
    ),
    theorem(
        id="thm-4.9.mutation-latency-exceeds-horizon",
        paper="Thm 4.9",
        erratum="E6",
        form="mutation",
        expect="refuted",
        scope="horizons only",
        note=_NOTE_LATE,
        query=lambda: _query(latency_fits=False),
    ),
)
