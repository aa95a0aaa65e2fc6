"""Lem 4.3 (maximality), with correction E9: it holds only against the worst case.

Corrected statement: if C(t_k) is in A but not in A (-) w(h), some admissible trajectory through
C(t_k) at t_k leaves A by t_k + h. With h = dt this is E9; with h = dt + L_reg it is the tightness
of the closed-loop robust region of E1. An existence claim: the solver checks an explicit witness,
the trajectory that moves toward the nearest boundary point as fast as the modulus allows,
c(t_k + s) = x - w(s), and proves it admissible (this is where subadditivity is needed) and outside
A at t_k + h.

Published and false: C = 4 (constant), A = [3, inf), L = 8.5, dt = 0.3: tau_dt = 0 since
4 < 5.55, yet C never leaves A, so deferring the regeneration beyond tau_dt is safe.
"""

from __future__ import annotations

from fractions import Fraction

import z3

from .base import NegatedStatement, Theorem, theorem
from .encoding import Interval, Modulus, clean, conj, num, real_fn, zabs

_NOTE = """
Lem 4.3 corrected (E9), 1-D, any modulus: if x = C(t_k) is in A but not in A (-) w(h) (h > 0), then
the trajectory c equal to x up to t_k, then x - w(s - t_k) toward the violated end (capped at
s - t_k = h), is admissible (|c(s2) - c(s1)| <= w(s2 - s1) for all s1 <= s2) and is outside A at
t_k + h. With h = dt + L_reg: the robust region A (-) w(dt + L_reg) of E1 cannot be enlarged.
Proof idea: |w(m2) - w(m1)| <= w(m2 - m1) <= w(s2 - s1) by subadditivity and monotonicity, where
m = clamp(s - t_k, 0, h) moves no faster than s.
Solver: A a closed interval with finite or infinite ends, w uninterpreted with w(0) = 0,
monotonicity and subadditivity at the arguments used, s1, s2, t_k, h symbolic. unsat.
"""

_NOTE_LIPSCHITZ = """
Lem 4.3 corrected (E9) exactly as correction E9 states it, 1-D, Lipschitz: after ANY L-Lipschitz history
p on [0, t_k], if x = p(t_k) is not in A (-) L h, the continuation x - L min(s - t_k, h) (toward the
violated end) keeps the whole trajectory L-Lipschitz and leaves A by t_k + h.
Proof idea: across t_k, |c(s2) - p(s1)| <= L (s2 - t_k) + L (t_k - s1) = L (s2 - s1): linear bounds
add up exactly. (They do not for a concave modulus: lem-4.3.history-sqrt.)
Solver: A a closed interval, L > 0, p uninterpreted with its Lipschitz bound at the pairs used.
unsat (nonlinear: L times the times).
"""

_NOTE_ND = """
Lem 4.3 corrected (E9) in R^{n} with the Euclidean norm, for ANY set A (no shape assumed): if x is in
A but not in A (-) r with r = w(h), there is y with |y - x| <= r outside A (the negation of the ball
form, Skolemised); the trajectory x + (y - x) w(clamp(s - t_k, 0, h)) / r is admissible and reaches y
at t_k + h.
Proof idea: |c(s2) - c(s1)| = |y - x| |w(m2) - w(m1)| / r <= w(m2) - w(m1) <= w(s2 - s1).
Solver: A does not appear: once y (outside A) is chosen, the claim is that the trajectory starts at
x, is admissible and reaches y. The modulus is represented by its values at the seven arguments
used, related by the axiom instances; squared norms; nonlinear real arithmetic. unsat for n = {n}.
The proof is the same for every n and every norm (only homogeneity is used); the solver checks the
fixed dimensions 2 and 3.
"""

_NOTE_HISTORY = """
Limit of E9 for non-linear moduli (a finding, not among the corrections): with w(h) = sqrt(h), A = [0, inf),
h = 1, the history p(s) = 0.9 + sqrt(1 - s) on [0, 1] is sqrt-admissible, x = p(1) = 0.9 is not in
A (-) w(1) = [1, inf), and yet NO sqrt-admissible continuation leaves A within h: the bound against
the past point p(0) = 1.9 alone forces c(1 + b) >= 1.9 - sqrt(1 + b) >= 1.9 - sqrt(2) > 0.
So "some admissible continuation leaves A within dt" depends on the history unless w is linear;
the region is still tight over histories (lem-4.3 uses a constant history).
Solver: three universal claims (history admissible; no exit; x outside A (-) 1), negated and
disjoined, square roots as q >= 0 with q^2 = argument. unsat (nonlinear real arithmetic).
"""

_NOTE_PUBLISHED = """
Lem 4.3 published ("no policy can safely defer R beyond tau_dt"): false (E9).
Counterexample: the constant trajectory C = 4 with A = [3, inf), L = 8.5, dt = 0.3. C(0) = 4 is
not in A (-) L dt = [5.55, inf), so tau_dt = 0, but C stays in A for ever (tau = inf): a policy
that defers the regeneration to T = 1 (or for ever) is safe.
Solver: C at t = 0 and t = T, L-Lipschitz, extended linearly between and constantly after T (A is
an interval, so the segment stays in A). Witness selection: C(0) = 4, C constant. sat.
"""

_NOTE_NO_SUBADD = """
Mutation of lem-4.3: drop the subadditivity of the modulus. Satisfiable: the witness x - w(s) is
then not admissible (w(m2) - w(m1) may exceed w(m2 - m1), e.g. w(h) = h^2). Without subadditivity
the lemma itself fails: for w(h) = h^2 only constant trajectories satisfy the bound (an argument
over infinitely many points, not checked by the solver).
"""


def _clamp(s: z3.ArithRef, tk: z3.ArithRef, h: z3.ArithRef) -> z3.ArithRef:
    return z3.If(s <= tk, num(0), z3.If(s - tk >= h, h, s - tk))


def _query_1d(*, subadditive: bool = True) -> NegatedStatement:
    A = Interval.symbolic()
    w = Modulus("w")
    x, tk, h, s1, s2 = z3.Reals("x t_k h s1 s2")
    r = w(h)
    low = conj(A.has_lo, x < A.lo + r)  # the violated end is the lower one

    def c(s: z3.ArithRef) -> z3.ArithRef:
        m = _clamp(s, tk, h)
        return z3.If(low, x - w(m), x + w(m))

    m1, m2 = _clamp(s1, tk, h), _clamp(s2, tk, h)
    hyps = [
        A.wellformed(),
        tk >= 0,
        h > 0,
        A.contains(x),
        z3.Not(A.eroded(x, r)),
        w.nonneg(h),
        w.nonneg(m1),
        w.mono(m1, m2),
        w.subadd(m1, m2 - m1, m2) if subadditive else True,
        w.mono(m2 - m1, s2 - s1),
    ]
    not_admissible = z3.And(0 <= s1, s1 <= s2, zabs(c(s2) - c(s1)) > w(s2 - s1))
    goal = z3.Or(A.contains(c(tk + h)), not_admissible, c(tk) != x)
    return NegatedStatement(hypotheses=clean(hyps), goal=goal)


def _query_lipschitz() -> NegatedStatement:
    A = Interval.symbolic()
    p = real_fn("p")  # the history on [0, t_k]
    L, tk, h, s1, s2 = z3.Reals("L t_k h s1 s2")
    x = p(tk)
    low = conj(A.has_lo, x < A.lo + L * h)

    def c(s: z3.ArithRef) -> z3.ArithRef:
        step = L * _clamp(s, tk, h)
        return z3.If(s <= tk, p(s), z3.If(low, x - step, x + step))

    hyps = [
        A.wellformed(),
        L > 0,
        tk >= 0,
        h > 0,
        A.contains(x),
        z3.Not(A.eroded(x, L * h)),
        # the history is L-Lipschitz (used at the pairs (s1, s2) and (s1, t_k))
        z3.Implies(z3.And(0 <= s1, s1 <= s2, s2 <= tk), zabs(p(s2) - p(s1)) <= L * (s2 - s1)),
        z3.Implies(z3.And(0 <= s1, s1 <= tk), zabs(x - p(s1)) <= L * (tk - s1)),
    ]
    not_admissible = z3.And(0 <= s1, s1 <= s2, zabs(c(s2) - c(s1)) > L * (s2 - s1))
    goal = z3.Or(A.contains(c(tk + h)), not_admissible)
    return NegatedStatement(hypotheses=clean(hyps), goal=goal)


def _query_nd(n: int) -> NegatedStatement:
    """Pure nonlinear real arithmetic: the modulus is represented by its values at the seven
    arguments the proof uses, related by the axiom instances (and by functional consistency where
    two arguments coincide). Dropping the other congruences only weakens the hypotheses."""
    xs = [z3.Real(f"x{i + 1}") for i in range(n)]
    ys = [z3.Real(f"y{i + 1}") for i in range(n)]  # Skolem: a point of the r-ball outside A
    tk, h, s1, s2 = z3.Reals("t_k h s1 s2")
    # values of w: R = w(h), W1 = w(m1), W2 = w(m2), W12 = w(m2 - m1), Ws = w(s2 - s1),
    # Wstart = w(clamp(t_k)), Wend = w(clamp(t_k + h))
    R, W1, W2, W12, Ws, Wstart, Wend = z3.Reals("R W1 W2 W12 Ws Wstart Wend")
    m1, m2 = _clamp(s1, tk, h), _clamp(s2, tk, h)

    def c(W: z3.ArithRef) -> list[z3.ArithRef]:
        lam = z3.If(R > 0, W / R, num(0))
        return [xi + (yi - xi) * lam for xi, yi in zip(xs, ys)]

    def sq(v: list[z3.ArithRef]) -> z3.ArithRef:
        return z3.Sum([vi * vi for vi in v])

    hyps = [
        tk >= 0,
        h > 0,
        sq([yi - xi for xi, yi in zip(xs, ys)]) <= R * R,  # |y - x| <= r = w(h)
        z3.Implies(_clamp(tk, tk, h) == 0, Wstart == 0),  # w(0) = 0
        z3.Implies(_clamp(tk + h, tk, h) == h, Wend == R),  # w is a function
        R >= 0,  # 0 <= h, w(0) = 0, monotone
        W1 >= 0,  # 0 <= m1, likewise
        z3.Implies(m1 <= m2, W1 <= W2),  # monotone
        W2 <= W1 + W12,  # subadditive: m2 = m1 + (m2 - m1)
        z3.Implies(m2 - m1 <= s2 - s1, W12 <= Ws),  # monotone
        Ws >= 0,
    ]
    step = [a - b for a, b in zip(c(W2), c(W1))]
    not_admissible = z3.And(0 <= s1, s1 <= s2, sq(step) > Ws * Ws)
    misses_y = z3.Or(*[ci != yi for ci, yi in zip(c(Wend), ys)])
    misses_x = z3.Or(*[ci != xi for ci, xi in zip(c(Wstart), xs)])
    return NegatedStatement(hypotheses=clean(hyps), goal=z3.Or(misses_y, not_admissible, misses_x))


def _sqrt(q: z3.ArithRef, arg: z3.ArithRef) -> z3.BoolRef:
    """q = sqrt(arg), polynomially."""
    return z3.And(q >= 0, q * q == arg)


def _query_history_sqrt() -> NegatedStatement:
    x, lo = num(Fraction(9, 10)), num(0)
    # (A) p(s) = 0.9 + sqrt(1 - s) is sqrt-admissible on [0, 1]: negation
    s1, s2, a1, a2, q = z3.Reals("s1 s2 a1 a2 q")
    history_bad = z3.And(
        0 <= s1,
        s1 <= s2,
        s2 <= 1,
        _sqrt(a1, 1 - s1),
        _sqrt(a2, 1 - s2),
        _sqrt(q, s2 - s1),
        zabs(a2 - a1) > q,
    )
    # (B) no continuation exits within h = 1: negation (a value y < 0 at time 1 + b within
    # sqrt(1 + b) of the past point p(0) = 0.9 + 1)
    b, y, qb = z3.Reals("b y qb")
    exits = z3.And(0 < b, b <= 1, _sqrt(qb, 1 + b), zabs(y - (x + 1)) <= qb, y < lo)
    # (C) x is in A but not in A (-) w(1) = [0 + sqrt(1), inf): negation
    not_outside = z3.Not(z3.And(x >= lo, x < lo + 1))
    return NegatedStatement(hypotheses=(), goal=z3.Or(history_bad, exits, not_outside))


def _query_published() -> NegatedStatement:
    lo, L, dt, T = Fraction(3), Fraction(17, 2), Fraction(3, 10), Fraction(1)
    A = Interval.half_line(lo)
    c = real_fn("c")
    c0, cT = c(num(0)), c(num(T))
    hyps = (zabs(cT - c0) <= num(L * T),)
    # tau_dt = 0 (the first sample is outside A (-) L dt) and C stays in A on [0, T]
    goal = z3.And(z3.Not(A.eroded(c0, num(L * dt))), A.contains(c0), A.contains(cT))
    witness = (c0 == 4, cT == c0)
    return NegatedStatement(hypotheses=hyps, goal=goal, witness=witness)


THEOREMS: tuple[Theorem, ...] = (
    theorem(
        id="lem-4.3",
        paper="Lem 4.3",
        erratum="E9",
        form="corrected",
        expect="proved",
        scope="1-D, every closed interval, any modulus",
        note=_NOTE,
        query=_query_1d,
    ),
    theorem(
        id="lem-4.3.lipschitz",
        paper="Lem 4.3",
        erratum="E9",
        form="corrected",
        expect="proved",
        scope="1-D, every closed interval, Lipschitz, any history",
        note=_NOTE_LIPSCHITZ,
        query=_query_lipschitz,
    ),
    theorem(
        id="lem-4.3.2d-euclid",
        paper="Lem 4.3",
        erratum="E9",
        form="corrected",
        expect="proved",
        scope="2-D, Euclidean norm, any set, any modulus",
        note=_NOTE_ND.replace("{n}", "2"),
        query=lambda: _query_nd(2),
    ),
    theorem(
        id="lem-4.3.3d-euclid",
        paper="Lem 4.3",
        erratum="E9",
        form="corrected",
        expect="proved",
        scope="3-D, Euclidean norm, any set, any modulus",
        note=_NOTE_ND.replace("{n}", "3"),
        query=lambda: _query_nd(3),
    ),
    theorem(
        id="lem-4.3.history-sqrt",
        paper="Lem 4.3",
        erratum="E9",
        form="corrected",
        expect="proved",
        scope="1-D instance (A = [0, inf), w = sqrt, h = 1)",
        note=_NOTE_HISTORY,
        query=_query_history_sqrt,
    ),
    theorem(
        id="lem-4.3.published",
        paper="Lem 4.3",
        erratum="E9",
        form="published",
        expect="refuted",
        scope="1-D instance (A = [3, inf), L = 8.5, dt = 0.3)",
        note=_NOTE_PUBLISHED,
        query=_query_published,
    ),
    theorem(
        id="lem-4.3.mutation-no-subadditive",
        paper="Lem 4.3",
        erratum="E9",
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_NO_SUBADD,
        query=lambda: _query_1d(subadditive=False),
    ),
)
