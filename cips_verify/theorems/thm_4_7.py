"""Thm 4.7 (converse: reduction to a 1-D CIPS by the signed distance). Not among the corrections: true.

Statement: for a closed S with non-empty interior and a trajectory x(t) starting in int(S), the
1-D CIPS with C_pi(t) = sdist(x(t), S) and A = [0, inf) has tau = t_pi, the first exit time of x
from S. Checked here: (a) C_pi(t) < 0 iff x(t) is not in S, hence (a') the two first-exit times
(infima) coincide, finite or not; (b) C_pi inherits the drift bound of x (sdist is 1-Lipschitz), so
the 1-D tuple is a CIPS in the sense of Def 3.1 with the same modulus; (c) C_pi(0) > 0.
"""

from __future__ import annotations

from collections.abc import Callable

import z3

from .base import NegatedStatement, Theorem, theorem
from .encoding import Interval, Metric, Modulus, clean, num, real_fn, zabs, zmax, zmin

_NOTE_1D = """
Thm 4.7 in 1-D (S any closed interval with a boundary): (a) sd(x(t)) < 0 iff x(t) is not in S;
(a') tau = inf{t : C_pi(t) < 0} equals t_pi = inf{t : x(t) not in S}, both finite or both
infinite; (b) if |x(t) - x(s)| <= w(|t - s|) then |C_pi(t) - C_pi(s)| <= w(|t - s|); (c) x(0) in
int(S) implies C_pi(0) > 0.
Proof idea: sd = min(x - lo, hi - x) is negative exactly outside S and is 1-Lipschitz; two infima
of the same set are equal (each infimum's approximation property at eps = the difference).
Solver: all parameters symbolic, x an uninterpreted trajectory, the infima by their lower-bound and
(Skolemised) approximation properties, with flags for infinite horizons. unsat.
"""

_NOTE_2D_MAX = """
Thm 4.7 in 2-D with the max norm, S a closed box (sides with finite or infinite ends, not the whole
plane): the signed distance is min over the finite sides of the 1-D signed distances; (a) it is
negative exactly outside S, (b) it is 1-Lipschitz for the max norm, (c) positive in int(S).
Solver: linear arithmetic, all parameters symbolic. unsat. (The horizon equality (a') then follows
from (a) exactly as in 1-D.)
"""

_NOTE_2D_EUCLID = """
Thm 4.7 in 2-D with the Euclidean norm, S a closed disc of radius R > 0: sd(x) = R - |x - p|;
(a) negative exactly outside S, (b) 1-Lipschitz (the reverse triangle inequality
| |a - p| - |b - p| | <= |a - b|), (c) positive in int(S).
Solver: norms as n >= 0 with n^2 = sum of squares; nonlinear real arithmetic. unsat.
"""

_NOTE_METRIC = """
Thm 4.7 in any metric space, S any closed set with non-empty complement: sdist(x) = dist(x, S^c)
on S and -dist(x, S) off S, with dist given by its infimum properties. (a) sdist(x(t)) < 0 iff
x(t) is not in S (closedness: dist(x, S) > 0 off S); (a') the 1-D horizon equals t_pi; (c) sdist > 0
on int(S).
Solver: uninterpreted points, distance, set; closedness as a Skolem radius rho(x); the infima of
distances by Skolem near points. unsat. Not claimed: (b) with the same modulus. sdist is 1-Lipschitz
in normed (length) spaces (checked in 1-D and 2-D above) but in a general metric space only
2-Lipschitz (dist(x, S^c) + dist(y, S) <= 2 d(x, y)), so the 1-D CIPS may need twice the drift bound.
"""

_NOTE_OPEN = """
Mutation of thm-4.7: S open instead of closed (here S = (lo, hi) with the same sd). Satisfiable: a
boundary point is outside S while sd = 0 >= 0, so the 1-D CIPS does not see the exit.
"""


def _horizons(
    inside: Callable[[z3.ArithRef], z3.BoolRef],
    outside_1d: Callable[[z3.ArithRef], z3.BoolRef],
    prefix: str,
) -> tuple[list[z3.BoolRef], z3.BoolRef, tuple[z3.ArithRef, z3.ArithRef]]:
    """(a') two infima of the same exit set coincide. `inside(t)` is "x(t) in S" and
    `outside_1d(t)` is "C_pi(t) < 0"; both are instantiated at the Skolem exit times."""
    tau, tpi = z3.Reals(f"{prefix}tau {prefix}t_pi")
    fin1, fin2 = z3.Bools(f"{prefix}tau_finite {prefix}t_pi_finite")
    exit1, exit2 = real_fn(f"{prefix}exit_tau"), real_fn(f"{prefix}exit_t_pi")
    gap = z3.If(z3.And(fin1, fin2), zabs(tpi - tau), num(1))
    e1, e2 = exit1(gap), exit2(gap)
    hyps = [
        z3.Implies(fin1, tau >= 0),
        z3.Implies(fin2, tpi >= 0),
        # approximation properties (exit times right after each infimum)
        z3.Implies(z3.And(fin1, gap > 0), z3.And(tau <= e1, e1 < tau + gap, outside_1d(e1))),
        z3.Implies(z3.And(fin2, gap > 0), z3.And(tpi <= e2, e2 < tpi + gap, z3.Not(inside(e2)))),
        # lower-bound properties, used at the other one's exit time
        z3.Implies(z3.And(e1 >= 0, z3.Or(z3.Not(fin2), e1 < tpi)), inside(e1)),
        z3.Implies(z3.And(e2 >= 0, z3.Or(z3.Not(fin1), e2 < tau)), z3.Not(outside_1d(e2))),
    ]
    mismatch = z3.Or(fin1 != fin2, z3.And(fin1, fin2, tau != tpi))
    return hyps, mismatch, (e1, e2)


def _query_1d(*, open_set: bool = False) -> NegatedStatement:
    S = Interval.symbolic()
    w = Modulus("w")
    x = real_fn("x")
    t, s = z3.Reals("t s")

    def inside(p: z3.ArithRef) -> z3.BoolRef:
        return S.interior(p) if open_set else S.contains(p)

    def C(time: z3.ArithRef) -> z3.ArithRef:
        return S.sd(x(time))

    hyps, mismatch, _ = _horizons(lambda q: inside(x(q)), lambda q: C(q) < 0, "")
    hyps = [S.wellformed(), S.proper(), *hyps, zabs(x(t) - x(s)) <= w(zabs(t - s))]
    goal = z3.Or(
        (C(t) < 0) != z3.Not(inside(x(t))),  # (a)
        mismatch,  # (a')
        zabs(C(t) - C(s)) > w(zabs(t - s)),  # (b)
        z3.And(S.interior(x(num(0))), C(num(0)) <= 0),  # (c)
    )
    return NegatedStatement(hypotheses=clean(hyps), goal=goal)


def _query_2d_max() -> NegatedStatement:
    S1, S2 = Interval.symbolic("s1_"), Interval.symbolic("s2_")
    a1, a2, b1, b2 = z3.Reals("a1 a2 b1 b2")

    def sd(p1: z3.ArithRef, p2: z3.ArithRef) -> z3.ArithRef:
        return z3.If(S1.proper(), z3.If(S2.proper(), zmin(S1.sd(p1), S2.sd(p2)), S1.sd(p1)), S2.sd(p2))

    inside = z3.And(S1.contains(a1), S2.contains(a2))
    hyps = [S1.wellformed(), S2.wellformed(), z3.Or(S1.proper(), S2.proper())]
    goal = z3.Or(
        (sd(a1, a2) < 0) != z3.Not(inside),
        zabs(sd(a1, a2) - sd(b1, b2)) > zmax(zabs(a1 - b1), zabs(a2 - b2)),
        z3.And(S1.interior(a1), S2.interior(a2), sd(a1, a2) <= 0),
    )
    return NegatedStatement(hypotheses=clean(hyps), goal=goal)


def _query_2d_euclid() -> NegatedStatement:
    a1, a2, b1, b2, p1, p2, R = z3.Reals("a1 a2 b1 b2 p1 p2 R")
    na, nb, nab = z3.Reals("norm_a_p norm_b_p norm_a_b")
    hyps = (
        R > 0,
        na >= 0,
        na * na == (a1 - p1) ** 2 + (a2 - p2) ** 2,
        nb >= 0,
        nb * nb == (b1 - p1) ** 2 + (b2 - p2) ** 2,
        nab >= 0,
        nab * nab == (a1 - b1) ** 2 + (a2 - b2) ** 2,
    )
    sd_a, sd_b = R - na, R - nb
    goal = z3.Or(
        (sd_a < 0) != (na > R),
        zabs(sd_a - sd_b) > nab,
        z3.And(na < R, sd_a <= 0),
    )
    return NegatedStatement(hypotheses=hyps, goal=goal)


def _query_metric() -> NegatedStatement:
    M = Metric(region="inS")
    inS = M.inA
    x = M.traj("x")
    dS = z3.Function("dist_S", M.P, z3.RealSort())  # dist(p, S)
    dSc = z3.Function("dist_Sc", M.P, z3.RealSort())  # dist(p, S^c)
    near_S = z3.Function("near_S", M.P, z3.RealSort(), M.P)  # a point of S within dist(p, S) + delta
    near_Sc = z3.Function("near_Sc", M.P, z3.RealSort(), M.P)  # likewise in S^c
    rho = z3.Function("rho", M.P, z3.RealSort())  # S closed: B(p, rho(p)) misses S if p not in S
    t, eps0 = z3.Reals("t eps0")

    def sd(p: z3.ExprRef) -> z3.ArithRef:
        return z3.If(inS(p), dSc(p), -dS(p))

    def facts(p: z3.ExprRef, delta_c: z3.ArithRef) -> list[z3.BoolRef]:
        """dist >= 0; the infimum property of dist(p, S) at delta = rho(p) - dist(p, S) and of
        dist(p, S^c) at delta_c (S and S^c are non-empty); closedness of S at the near point."""
        delta = rho(p) - dS(p)
        ys, yc = near_S(p, delta), near_Sc(p, delta_c)
        return [
            dS(p) >= 0,
            dSc(p) >= 0,
            z3.Implies(delta > 0, z3.And(inS(ys), M.d(p, ys) < dS(p) + delta)),
            z3.Implies(delta_c > 0, z3.And(z3.Not(inS(yc)), M.d(p, yc) < dSc(p) + delta_c)),
            z3.Implies(z3.Not(inS(p)), z3.And(rho(p) > 0, z3.Implies(M.d(p, ys) < rho(p), z3.Not(inS(ys))))),
        ]

    h_hyps, mismatch, (e1, e2) = _horizons(lambda q: inS(x(q)), lambda q: sd(x(q)) < 0, "")
    pt, p0 = x(t), x(num(0))
    delta0 = eps0 - dSc(p0)
    y0 = near_Sc(p0, delta0)
    hyps = [*facts(pt, num(1)), *facts(x(e1), num(1)), *facts(x(e2), num(1)), *facts(p0, delta0), *h_hyps]
    # x(0) interior: in S with the ball of radius eps0 inside S (the universal used at y0)
    interior0 = z3.And(inS(p0), eps0 > 0, z3.Implies(M.d(p0, y0) < eps0, inS(y0)))
    goal = z3.Or(
        (sd(pt) < 0) != z3.Not(inS(pt)),  # (a)
        mismatch,  # (a')
        z3.And(interior0, sd(p0) <= 0),  # (c)
    )
    return NegatedStatement(hypotheses=clean(hyps), goal=goal)


THEOREMS: tuple[Theorem, ...] = (
    theorem(
        id="thm-4.7",
        paper="Thm 4.7",
        erratum=None,
        form="corrected",
        expect="proved",
        scope="1-D, every closed interval with a boundary, any modulus",
        note=_NOTE_1D,
        query=_query_1d,
    ),
    theorem(
        id="thm-4.7.2d-max",
        paper="Thm 4.7",
        erratum=None,
        form="corrected",
        expect="proved",
        scope="2-D, max norm, every closed box",
        note=_NOTE_2D_MAX,
        query=_query_2d_max,
    ),
    theorem(
        id="thm-4.7.2d-euclid",
        paper="Thm 4.7",
        erratum=None,
        form="corrected",
        expect="proved",
        scope="2-D, Euclidean norm, every closed disc",
        note=_NOTE_2D_EUCLID,
        query=_query_2d_euclid,
    ),
    theorem(
        id="thm-4.7.metric",
        paper="Thm 4.7",
        erratum=None,
        form="corrected",
        expect="proved",
        scope="any metric space, any closed set (parts a, a', c)",
        note=_NOTE_METRIC,
        query=_query_metric,
    ),
    theorem(
        id="thm-4.7.mutation-open-set",
        paper="Thm 4.7",
        erratum=None,
        form="mutation",
        expect="refuted",
        scope="1-D",
        note=_NOTE_OPEN,
        query=lambda: _query_1d(open_set=True),
    ),
)
