"""Thm 4.5 (maximal safety bound and sub-level construction), with correction E9.

(1) Every safe policy intervenes by tau: true as published, for every metric space.
(2) Constructive equivalence: the sub-level set A_pi = {x in A* : dist(x, dA*) >= dist(c_pi, dA*)}
    reproduces the policy's intervention time. False as published (C = 4 + |t - 1|, safe action at
    t = 2: A_pi = [5, inf) is exited at 0, not 2); true against the worst case, where the signed
    distance decreases strictly.
"""

from __future__ import annotations

from fractions import Fraction

import z3

from .base import NegatedStatement, Theorem, theorem
from .encoding import Interval, Metric, Modulus, clean, ite, lipschitz_pairs, num, real_fn

_NOTE = """
Thm 4.5 corrected (E9). (1) In any metric space: if a policy intervening at T is safe (C(t) in A for
all t in [0, T]) then T <= tau = inf{t : C(t) not in A}. (2) 1-D, against the worst case: from a
reset point x in A, the worst-case trajectory c(s) = x -+ w(s) (toward the nearest end of A, w
strictly increasing) and a worst-case-safe action time t_pi (w(t_pi) <= sd(x)), the sub-level set
A_pi = {y in A : sd(y) >= sd(c(t_pi))} contains c(s) exactly for s <= t_pi: its first exit time is
t_pi, as Thm 4.5(2) claims.
Proof idea: (1) if T > tau, the infimum's approximation property gives an exit time in [tau, T).
(2) sd(c(s)) = sd(x) - w(s), so c(s) is in A_pi iff w(s) <= w(t_pi) iff s <= t_pi.
Solver: (1) uninterpreted points, distance and set, the infimum used at eps = T - tau; (2) A a
closed interval with a boundary, w uninterpreted, monotone and strictly increasing at the
arguments used. unsat.
"""

_NOTE_PUBLISHED = """
Thm 4.5(2) published: false (E9). C(t) = 4 + |t - 1| with A* = [3, inf), L = 1, and the safe action
at t_pi = 2 (C >= 4 > 3 throughout): c_pi = C(2) = 5 and A_pi = [5, inf). C(0) = 5 lies on the boundary
of A_pi and C decreases right after 0, so the first exit from A_pi is at 0, not at t_pi = 2.
Solver: C at t = 0, 1, 2, L-Lipschitz (extended linearly), safe at those points (A* is an interval,
so between them too); the negated claim: some t < t_pi with C(t) not in A_pi. Witness selection:
minimum C(1) = 4 with the maximal slopes. sat: C(0) = 5, C(1) = 4, C(2) = 5.
"""

_NOTE_FLAT = """
Mutation of thm-4.5: drop the strict increase of the modulus from part (2). Satisfiable: if w is
flat after t_pi the worst case stalls inside A_pi and its first exit comes after t_pi.
"""


def _query(*, strict: bool = True) -> NegatedStatement:
    # (1) any metric space
    M = Metric()
    c = M.traj("c")
    exit_ = real_fn("exit")
    tau, T = z3.Reals("tau T")
    e = exit_(T - tau)
    hyps: list[z3.BoolRef | bool] = [
        tau >= 0,
        z3.Implies(T - tau > 0, z3.And(tau <= e, e < T, z3.Not(M.inA(c(e))))),
        z3.Implies(z3.And(0 <= e, e <= T), M.inA(c(e))),  # safety of the policy, used at e
    ]
    goal1 = T > tau
    # (2) 1-D worst case
    A = Interval.symbolic()
    w = Modulus("w")
    assert w.fn is not None
    x, t_pi, s = z3.Reals("x t_pi s")
    down = A.nearer_lo(x)

    def wc(t: z3.ArithRef) -> z3.ArithRef:
        return ite(down, x - w(t), x + w(t))

    def in_pi(y: z3.ArithRef) -> z3.BoolRef:
        return z3.And(A.contains(y), A.sd(y) >= A.sd(wc(t_pi)))

    hyps += [
        A.wellformed(),
        A.proper(),
        A.contains(x),
        t_pi >= 0,
        s >= 0,
        w(t_pi) <= A.sd(x),  # the action time is safe against the worst case
        w.nonneg(s),
        w.nonneg(t_pi),
        w.mono(s, t_pi),
        z3.Implies(s > t_pi, w(s) > w(t_pi)) if strict else True,
    ]
    goal2 = z3.Or(z3.And(s <= t_pi, z3.Not(in_pi(wc(s)))), z3.And(s > t_pi, in_pi(wc(s))))
    return NegatedStatement(hypotheses=clean(hyps), goal=z3.Or(goal1, goal2))


def _query_published() -> NegatedStatement:
    lo, L, t_pi = Fraction(3), Fraction(1), Fraction(2)
    A = Interval.half_line(lo)
    c = real_fn("c")
    times = [Fraction(0), Fraction(1), t_pi]
    hyps = [*lipschitz_pairs(c, times, L), *[A.contains(c(num(t))) for t in times]]
    threshold = A.sd(c(num(t_pi)))  # dist(c_pi, dA*)
    goal = z3.Or(*[A.sd(c(num(t))) < threshold for t in times[:-1]])
    witness = (c(num(1)) == 4, c(num(0)) == c(num(1)) + num(L), c(num(2)) == c(num(1)) + num(L))
    return NegatedStatement(hypotheses=tuple(hyps), goal=goal, witness=witness)


THEOREMS: tuple[Theorem, ...] = (
    theorem(
        id="thm-4.5",
        paper="Thm 4.5",
        erratum="E9",
        form="corrected",
        expect="proved",
        scope="(1) any metric space; (2) 1-D, every closed interval with a boundary, any modulus",
        note=_NOTE,
        query=_query,
    ),
    theorem(
        id="thm-4.5.2.published",
        paper="Thm 4.5(2)",
        erratum="E9",
        form="published",
        expect="refuted",
        scope="1-D instance (A* = [3, inf), L = 1)",
        note=_NOTE_PUBLISHED,
        query=_query_published,
    ),
    theorem(
        id="thm-4.5.mutation-flat-modulus",
        paper="Thm 4.5(2)",
        erratum="E9",
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_FLAT,
        query=lambda: _query(strict=False),
    ),
)
