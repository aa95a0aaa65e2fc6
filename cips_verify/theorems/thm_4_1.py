"""Thm 4.1 (boundary exit), with correction E8.

Corrected statement, two parts:
  (S) sampled: if 0 < tau_dt < inf then C(tau_dt) lies in A but outside A (-) w(dt);
  (C) continuous: if C(0) is in A and tau = inf{t : C(t) not in A} is finite, C(tau) is on the
      boundary of A.
Published and false: the Delta t -> 0 argument (tau_dt -> tau). C = 3 + |t - 1|, L = 1 never
leaves A = [3, inf) (tau = inf), yet tau_dt = 1 for every dt = 1/m.

Encoding of the infimum tau (part C): its two defining properties, each instantiated where the
proof needs it: (lower bound) C(t) in A for 0 <= t < tau; (approximation, Skolemised)
for every eps > 0 a time exit(eps) in [tau, tau + eps) with C(exit(eps)) not in A. Continuity of
the modulus at 0 is Skolemised too: for eps > 0, delta(eps) > 0 and w(delta(eps)) < eps.
"""

from __future__ import annotations

import z3

from .base import NegatedStatement, Theorem, theorem
from .encoding import Interval, Metric, Modulus, clean, conj, disj, num, real_fn, zabs

_NOTE_1D = """
Thm 4.1 corrected (E8), 1-D: (S) if 0 < tau_dt < inf then C(tau_dt) is in A and not in A (-) w(dt);
(C) if C(0) is in A and tau = inf{t : C(t) not in A} is finite, then C(tau) is on the boundary of A.
Proof idea: (S) the sample before tau_dt is in A (-) w(dt) and C moves at most w(dt) in one step
(Lem 4.2). (C) if C(tau) were outside A, times just before tau (or t = 0, where C(0) is in A) would
be within the distance from C(tau) to A, a contradiction; if C(tau) were interior, the exit times
just after tau would be inside A.
Solver: A a closed interval with finite or infinite ends, w a modulus (non-decreasing, w(0) = 0,
continuous at 0: delta(eps) > 0 with w(delta(eps)) < eps), C an uninterpreted trajectory. The
infimum's lower-bound property is used at t = max(0, tau - delta(g)) and its approximation property
at eps = delta(g), g the distance from C(tau) to A or to its complement. unsat.
"""

_NOTE_METRIC = """
Thm 4.1 corrected (E8) in any metric space and for any closed set A: parts (S) and (C) as in 1-D.
Proof idea: as in 1-D, with "distance to A" replaced by the radius rho(x) > 0 of a ball around an
outside point x that misses A (A is closed), and "interior" by a ball of radius eps0 inside A.
Solver: points are an uninterpreted sort with an uninterpreted distance d; A an uninterpreted
predicate; closedness is the Skolem function rho; A (-) r a predicate with only the ball property.
No metric axiom is needed. unsat: the result holds for every metric space and every closed A, in
every dimension.
"""

_NOTE_PUBLISHED = """
Thm 4.1 published, the Delta t -> 0 argument (tau_dt tends to tau): false (E8).
Counterexample found by the solver: C(t) = 3 + |t - 1|, L = 1, A = [3, inf). C never leaves A
(tau = inf), but for every dt = 1/m the sample at t = 1 is 3 < 3 + L dt, outside A (-) L dt, so
tau_dt <= 1 (in fact = 1) for all m: tau_dt does not tend to tau.
Solver: C piecewise linear with a kink at t = 1 (values c0 = C(0), c1 = C(1), slope m2 after 1),
L-Lipschitz; "never leaves A" is exact for such a C (c0, c1 >= 3, m2 >= 0); the claim about every m
is a universally quantified formula over the integers, checked by z3. Witness selection: C touches
the boundary at t = 1 with the maximal slopes. sat with c0 = 4, c1 = 3, m2 = 1.
"""

_NOTE_NO_INITIAL = """
Mutation of thm-4.1: drop the hypothesis C(0) in A from part (C). The formula becomes satisfiable:
tau = 0 with C(0) outside A, so C(tau) is not on the boundary. Shows E8's "needs C(0) in A".
"""

_NOTE_DISCONTINUOUS = """
Mutation of thm-4.1: drop continuity at 0 of the modulus (w(delta(eps)) < eps). The formula
becomes satisfiable: w(h) = const > 0 for h > 0 is non-decreasing, subadditive and w(0) = 0, but it
lets C jump over the boundary, so C(tau) need not be on it. The list of modulus properties in correction E3 (docs/corrections/e3.md)
(non-decreasing, w(0) = 0, subadditive) must include w(h) -> 0 as h -> 0 for part (C).
"""


def _sampled_1d(A: Interval, w: Modulus) -> tuple[list[z3.BoolRef | bool], z3.BoolRef]:
    c = real_fn("cs")
    dt, tK = z3.Reals("dt tK")
    prev = tK - dt
    r = w(dt)
    hyps = [
        dt > 0,
        prev >= 0,  # tau_dt = tK > 0: the sample before it exists
        w.nonneg(dt),
        A.eroded(c(prev), r),  # every sample before tau_dt is in A (-) w(dt); used at prev
        z3.Not(A.eroded(c(tK), r)),  # tK is a first exit from A (-) w(dt)
        zabs(c(tK) - c(prev)) <= w(dt),
    ]
    return hyps, z3.Not(A.contains(c(tK)))


def _continuous_1d(A: Interval, w: Modulus, *, initial: bool, continuous: bool) -> tuple[list[z3.BoolRef | bool], z3.BoolRef]:
    assert w.fn is not None
    c = real_fn("c")
    delta = real_fn("delta")
    exit_ = real_fn("exit")
    tau = z3.Real("tau")
    x = c(tau)
    g1 = A.gap_outside(x)  # dist(C(tau), A) when C(tau) is outside A
    g2 = A.clearance(x)  # dist(C(tau), A^c) when C(tau) is interior
    t1 = z3.If(tau - delta(g1) >= 0, tau - delta(g1), num(0))
    e = exit_(delta(g2))
    hyps: list[z3.BoolRef | bool] = [tau >= 0, w.zero()]
    if initial:
        hyps.append(A.contains(c(num(0))))
    for g in (g1, g2):
        small = w(delta(g)) < g if continuous else True
        hyps.append(z3.Implies(g > 0, conj(delta(g) > 0, small)))
    hyps += [
        # lower bound of the infimum, at t1
        z3.Implies(z3.And(t1 >= 0, t1 < tau), A.contains(c(t1))),
        # approximation of the infimum, at eps = delta(g2)
        z3.Implies(delta(g2) > 0, z3.And(tau <= e, e < tau + delta(g2), z3.Not(A.contains(c(e))))),
        w.drift(zabs(x - c(t1)), t1, tau),
        w.mono(tau - t1, delta(g1)),
        w.drift(zabs(c(e) - x), tau, e),
        w.mono(e - tau, delta(g2)),
    ]
    on_boundary = z3.And(A.contains(x), z3.Not(A.interior(x)))
    return hyps, z3.Not(on_boundary)


def _query_1d(*, initial: bool = True, continuous: bool = True) -> NegatedStatement:
    A = Interval.symbolic()
    w = Modulus("w")
    hs, gs = _sampled_1d(A, w)
    hc, gc = _continuous_1d(A, w, initial=initial, continuous=continuous)
    return NegatedStatement(hypotheses=clean([A.wellformed(), *hs, *hc]), goal=disj(gs, gc))


def _query_metric() -> NegatedStatement:
    M = Metric()
    w = Modulus("w")
    assert w.fn is not None
    # (S) sampled
    cs = M.traj("cs")
    dt, tK = z3.Reals("dt tK")
    prev, r = tK - dt, w(dt)
    hyps: list[z3.BoolRef | bool] = [
        dt > 0,
        tK - dt >= 0,
        M.E(cs(prev), r),
        z3.Not(M.E(cs(tK), r)),
        M.d(cs(prev), cs(tK)) <= w(dt),
        M.ball(cs(prev), cs(tK), r),
    ]
    goal_s = z3.Not(M.inA(cs(tK)))
    # (C) continuous, A closed: rho(x) > 0 is the radius of a ball around x not in A missing A
    c = M.traj("c")
    rho = z3.Function("rho", M.P, z3.RealSort())
    delta, exit_ = real_fn("delta"), real_fn("exit")
    tau, eps0 = z3.Reals("tau eps0")
    x = c(tau)
    g1 = rho(x)
    t1 = z3.If(tau - delta(g1) >= 0, tau - delta(g1), num(0))
    e = exit_(delta(eps0))
    hyps += [
        tau >= 0,
        w.zero(),
        M.inA(c(num(0))),
        z3.Implies(z3.Not(M.inA(x)), z3.And(g1 > 0, z3.Implies(M.d(x, c(t1)) < g1, z3.Not(M.inA(c(t1)))))),
        z3.Implies(g1 > 0, z3.And(delta(g1) > 0, w(delta(g1)) < g1)),
        z3.Implies(eps0 > 0, z3.And(delta(eps0) > 0, w(delta(eps0)) < eps0)),
        z3.Implies(z3.And(t1 >= 0, t1 < tau), M.inA(c(t1))),
        z3.Implies(delta(eps0) > 0, z3.And(tau <= e, e < tau + delta(eps0), z3.Not(M.inA(c(e))))),
        w.drift(M.d(x, c(t1)), t1, tau),
        w.mono(tau - t1, delta(g1)),
        w.drift(M.d(x, c(e)), tau, e),
        w.mono(e - tau, delta(eps0)),
    ]
    # negation of "x on the boundary": x not in A, or a ball of radius eps0 around x inside A
    # (that universal is used at the one point c(e))
    interior = z3.And(eps0 > 0, z3.Implies(M.d(x, c(e)) < eps0, M.inA(c(e))))
    goal_c = z3.Or(z3.Not(M.inA(x)), interior)
    return NegatedStatement(hypotheses=clean(hyps), goal=z3.Or(goal_s, goal_c))


def _query_published() -> NegatedStatement:
    lo, L = num(3), num(1)
    c0, c1, m2 = z3.Reals("c0 c1 m2")  # C(0), C(1), slope of C after t = 1
    m = z3.Int("m")
    hyps = (
        zabs(c1 - c0) <= L,  # L-Lipschitz on [0, 1]
        zabs(m2) <= L,  # and after 1
        c0 >= lo,
        c1 >= lo,
        m2 >= 0,  # with the two lines above: C(t) in A for every t >= 0, so tau = inf
    )
    # for every m >= 1 the sample at t = m * (1/m) = 1 lies outside A (-) L/m = [lo + L/m, inf),
    # so tau_{1/m} <= 1 (multiplied by m > 0 to stay polynomial)
    goal = z3.ForAll([m], z3.Implies(m >= 1, z3.ToReal(m) * c1 < z3.ToReal(m) * lo + L))
    witness = (c1 == lo, c0 == c1 + L, m2 == L)
    return NegatedStatement(hypotheses=hyps, goal=goal, witness=witness)


THEOREMS: tuple[Theorem, ...] = (
    theorem(
        id="thm-4.1",
        paper="Thm 4.1",
        erratum="E8",
        form="corrected",
        expect="proved",
        scope="1-D, every closed interval, any modulus continuous at 0",
        note=_NOTE_1D,
        query=_query_1d,
    ),
    theorem(
        id="thm-4.1.metric",
        paper="Thm 4.1",
        erratum="E8",
        form="corrected",
        expect="proved",
        scope="any metric space, any closed set, any modulus continuous at 0",
        note=_NOTE_METRIC,
        query=_query_metric,
    ),
    theorem(
        id="thm-4.1.published",
        paper="Thm 4.1",
        erratum="E8",
        form="published",
        expect="refuted",
        scope="1-D instance (A = [3, inf), L = 1)",
        note=_NOTE_PUBLISHED,
        query=_query_published,
    ),
    theorem(
        id="thm-4.1.mutation-no-initial",
        paper="Thm 4.1",
        erratum="E8",
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_NO_INITIAL,
        query=lambda: _query_1d(initial=False),
    ),
    theorem(
        id="thm-4.1.mutation-discontinuous-modulus",
        paper="Thm 4.1",
        erratum="E8",
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_DISCONTINUOUS,
        query=lambda: _query_1d(continuous=False),
    ),
)
