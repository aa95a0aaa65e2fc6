"""Thm 4.10 (fundamental properties): composition (1), hierarchical bound (2), monotonicity (3).

(1) Corrected by E5/E7: erosion distributes over intersection exactly (over union it only
    under-approximates), and the first exit from A1 n A2 is the min of the two first exits; so
    tau_comp = min(tau_1, tau_2) when each constraint is eroded with its own drift bound. When two
    errors ADD (UAV: bias + noise), their moduli add: 0.55 t + 0.95 sqrt(t) = 1.5 gives tau = 1 s,
    not min(30/11, 900/361) = 900/361 s.
(2) Corrected by E12: true for continuous horizons, and for sampled horizons when the dependence
    holds between the robust regions; false for sampled horizons with one shared L
    (c1 = 10 - s, c2 = 1 - s/10, L = dt = 1: tau_dt is 10 for I1, 1 for I2).
(3) Not among the corrections: true (erosion is monotone, so both horizons are).
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction

import z3

from .base import NegatedStatement, Theorem, theorem
from .encoding import Infimum, Interval, Metric, clean, num, zabs, zmin

_NOTE_1 = """
Thm 4.10(1) corrected (E5, E7), any metric space, any sets A1, A2: (a) (A1 n A2) (-) r =
(A1 (-) r) n (A2 (-) r) in the ball form, and (A1 (-) r) u (A2 (-) r) is inside (A1 u A2) (-) r;
(b) the first exit time from A1 n A2 is min(tau_1, tau_2), finite or infinite. With (a), the sampled
robust region of the composite is the intersection of the robust regions (each eroded with its own
drift bound), so (b) applies to sampled horizons too.
Proof idea: (a) a ball lies in an intersection iff it lies in both; (b) the exit set of A1 n A2 is
the union of the exit sets, and the infimum of a union is the min of the infima.
Solver: uninterpreted points, distance, sets, trajectory; the ball universals instantiated at the
Skolem points of their negations; the infima by their lower-bound and approximation properties
with flags for infinite horizons. unsat.
"""

_NOTE_SUM = """
Thm 4.10(1) for errors that add (E5): in R^2 with the Euclidean norm, if the bias b and the noise n
have moduli w1 and w2 then e = b + n has modulus w1 + w2: |e(t) - e(s)| <= |b(t) - b(s)| +
|n(t) - n(s)| <= w1(h) + w2(h) (the triangle inequality). So the composite constraint must be eroded
by w1 + w2, not by max(w1, w2).
Solver: norms as nonnegative roots of their squares; nonlinear real arithmetic. unsat.
"""

_NOTE_UAV = """
The UAV case with errors that add (E5): 0.55 t + 0.95 sqrt(t) <= 1.5 holds exactly for t <= 1, so the
worst-case horizon of the sum is tau = 1 s (trigger at 1 - 0.35 = 0.65 s), not 900/361 s.
Solver: sqrt(t) as q >= 0 with q^2 = t; nonlinear real arithmetic. unsat.
"""

_NOTE_PUBLISHED_1 = """
Thm 4.10(1) as applied in the UAV case: "tau_comp = min(tau_det, tau_stoch) = 900/361 s" for an error
bounded by max(0.55 t, 0.95 sqrt(t)). False when bias and noise add (E5).
The solver computes tau_det = 30/11, tau_stoch = 900/361 (from 0.55 tau = 1.5 and 0.95 sqrt(tau) =
1.5), the true horizon of the sum tau = 1 (0.55 tau + 0.95 sqrt(tau) = 1.5), and an error
b + n with |b| <= 0.55 t, |n| <= 0.95 sqrt(t) that leaves the 1.5 m cylinder at t = 9/4 < 900/361.
Witness selection: the violation time 9/4 (rational square root). sat.
"""

_NOTE_UNION = """
Mutation of thm-4.10.1: claim that erosion distributes over UNION exactly. Satisfiable (E7): in 1-D
A1 = [0, 1], A2 = [1, 2], r = 3/4 make A1 (-) r and A2 (-) r empty while (A1 u A2) (-) r = [3/4, 5/4].
"""

_NOTE_2 = """
Thm 4.10(2) corrected (E12), any metric spaces, any sets: (continuous) if C1(t) in A1 implies C2(t)
in A2 at every t, then tau(I1) <= tau(I2); (sampled) if the implication holds between the robust
regions, C1(t_k) in A1 (-) r1 implies C2(t_k) in A2 (-) r2 at every sample, then
tau_dt(I1) <= tau_dt(I2).
Proof idea: contrapositive at a (near-)first exit time of I2.
Solver: uninterpreted points, sets and trajectories (the sampled ones indexed by an integer tick);
the infima by their properties, the first sampled exit by its minimality. unsat.
"""

_NOTE_PUBLISHED_2 = """
Thm 4.10(2) published for sampled horizons with one shared L: false (E12).
Counterexample: A1 = A2 = [0, inf), L = dt = 1, c1(s) = 10 - s, c2(s) = 1 - s/10. c1 >= 0 iff s <= 10
iff c2 >= 0, so the dependence holds at every time (also tau = 10 for both); but with the shared
erosion radius L dt = 1, tau_dt(I1) = 10 and tau_dt(I2) = 1.
Solver: c1 linear with slope >= -L, c2 = kappa c1 with kappa > 0 (so the dependence holds at every
time by construction), first sampled exits K1, K2 as integers (for a linear c the samples before K
are in A (-) 1 iff the first and the last are). Witness selection: c1(0) = 10 with the maximal slope,
c2(0) on the robust boundary. sat with K1 = 10, K2 = 1, kappa = 1/10.
"""

_NOTE_SAMPLED = """
Mutation of thm-4.10.2: for sampled horizons, assume the dependence only between A1 and A2 (not
between the robust regions). Satisfiable: E12.
"""

_NOTE_3 = """
Thm 4.10(3), any metric space, any sets: if A1 is inside A2 then A1 (-) r is inside A2 (-) r, the
continuous first exit from A1 is <= that from A2, and so is the sampled one.
Proof idea: a ball inside A1 is inside A2; exits from A2 are exits from A1.
Solver: uninterpreted points, distance, sets, trajectory; the inclusion and the ball universals used
at the Skolem points. unsat.
"""

_NOTE_NO_INCL = """
Mutation of thm-4.10.3: drop the inclusion A1 inside A2. Satisfiable.
"""


def _query_1(*, union: bool = False) -> NegatedStatement:
    M = Metric()
    A1 = z3.Function("inA1", M.P, z3.BoolSort())
    A2 = z3.Function("inA2", M.P, z3.BoolSort())
    x, y1, y2, y3 = z3.Consts("x y1 y2 y3", M.P)
    r = z3.Real("r")

    def ball(y: z3.ExprRef) -> z3.BoolRef:
        return M.d(x, y) <= r

    if union:
        # mutation: a point whose ball lies in A1 u A2 (the ball universal used at y1 and y2) but in
        # neither A1 nor A2 (Skolem points y1, y2): (A1 u A2) (-) r = (A1 (-) r) u (A2 (-) r) fails
        joint = z3.And(z3.Implies(ball(y1), z3.Or(A1(y1), A2(y1))), z3.Implies(ball(y2), z3.Or(A1(y2), A2(y2))))
        parts_fail = z3.And(ball(y1), z3.Not(A1(y1)), ball(y2), z3.Not(A2(y2)))
        return NegatedStatement(hypotheses=(r >= 0,), goal=z3.And(joint, parts_fail))
    # (a) the ball lies in A1 n A2 iff it lies in A1 and in A2 (x's ball; Skolem points y1, y2, y3)
    joint_holds = z3.And(z3.Implies(ball(y1), z3.And(A1(y1), A2(y1))), z3.Implies(ball(y2), z3.And(A1(y2), A2(y2))))
    split_fails = z3.Or(z3.And(ball(y1), z3.Not(A1(y1))), z3.And(ball(y2), z3.Not(A2(y2))))
    split_holds = z3.And(z3.Implies(ball(y3), A1(y3)), z3.Implies(ball(y3), A2(y3)))
    joint_fails = z3.And(ball(y3), z3.Not(z3.And(A1(y3), A2(y3))))
    # ... over a union, one inclusion: (A1 (-) r) u (A2 (-) r) inside (A1 u A2) (-) r
    union_fails = z3.And(
        z3.Or(z3.Implies(ball(y3), A1(y3)), z3.Implies(ball(y3), A2(y3))),
        ball(y3),
        z3.Not(z3.Or(A1(y3), A2(y3))),
    )
    part_a = z3.Or(z3.And(joint_holds, split_fails), z3.And(split_holds, joint_fails), union_fails)
    # (b) the first exit from A1 n A2 is min(tau_1, tau_2)
    c = M.traj("c")
    eps, t0 = z3.Reals("eps t0")
    T1, T2 = Infimum.named("1"), Infimum.named("2")

    def out1(t: z3.ArithRef) -> z3.BoolRef:
        return z3.Not(A1(c(t)))

    def out2(t: z3.ArithRef) -> z3.BoolRef:
        return z3.Not(A2(c(t)))

    first = z3.And(T1.finite, z3.Or(z3.Not(T2.finite), T1.tau <= T2.tau))
    m = z3.If(first, T1.tau, T2.tau)  # min(tau_1, tau_2) when one is finite
    finite = z3.Or(T1.finite, T2.finite)
    e = z3.If(first, T1.exit_at(eps), T2.exit_at(eps))  # an exit time just after the min

    def inside(t: z3.ArithRef) -> z3.BoolRef:
        return z3.And(A1(c(t)), A2(c(t)))

    early_exit = z3.And(t0 >= 0, z3.Or(z3.Not(finite), t0 < m), z3.Not(inside(t0)))
    # negation of the approximation property: no exit in [m, m + eps) (used at e)
    late_exit = z3.And(finite, eps > 0, z3.Implies(z3.And(m <= e, e < m + eps), inside(e)))
    hyps = [r >= 0, *T1.facts(out1, eps, [t0]), *T2.facts(out2, eps, [t0])]
    return NegatedStatement(hypotheses=clean(hyps), goal=z3.Or(part_a, early_exit, late_exit))


def _sqrt(q: z3.ArithRef, arg: z3.ArithRef) -> z3.BoolRef:
    return z3.And(q >= 0, q * q == arg)


def _query_sum() -> NegatedStatement:
    """|e(t) - e(s)| <= |b(t) - b(s)| + |n(t) - n(s)| <= w1 + w2 in R^2 (the triangle inequality)."""
    u1, u2, v1, v2, nu, nv, nuv = z3.Reals("db1 db2 dn1 dn2 norm_db norm_dn norm_de")
    W1, W2 = z3.Reals("w1_h w2_h")
    hyps = (
        _sqrt(nu, u1 * u1 + u2 * u2),  # |b(t) - b(s)|
        _sqrt(nv, v1 * v1 + v2 * v2),  # |n(t) - n(s)|
        _sqrt(nuv, (u1 + v1) ** 2 + (u2 + v2) ** 2),  # |e(t) - e(s)|
        nu <= W1,  # the moduli at h = |t - s|
        nv <= W2,
    )
    return NegatedStatement(hypotheses=hyps, goal=nuv > W1 + W2)


def _query_uav() -> NegatedStatement:
    """0.55 t + 0.95 sqrt(t) <= 1.5 iff t <= 1."""
    t, q = z3.Reals("t sqrt_t")
    lhs = num(Fraction(11, 20)) * t + num(Fraction(19, 20)) * q
    hyps = (t >= 0, _sqrt(q, t))
    return NegatedStatement(hypotheses=hyps, goal=(lhs <= num(Fraction(3, 2))) != (t <= 1))


def _query_published_1() -> NegatedStatement:
    a, b, d = num(Fraction(11, 20)), num(Fraction(19, 20)), num(Fraction(3, 2))
    tau_det, tau_stoch, s_stoch = z3.Reals("tau_det tau_stoch sqrt_tau_stoch")
    tau_sum, s_sum = z3.Reals("tau_sum sqrt_tau_sum")
    t_v, s_v, bias, noise = z3.Reals("t_violation sqrt_t_violation bias noise")
    tau_comp = zmin(tau_det, tau_stoch)
    hyps = (
        a * tau_det == d,  # 0.55 tau_det = 1.5
        _sqrt(s_stoch, tau_stoch),
        b * s_stoch == d,  # 0.95 sqrt(tau_stoch) = 1.5
        _sqrt(s_sum, tau_sum),
        a * tau_sum + b * s_sum == d,  # the worst case of the SUM reaches 1.5 at tau_sum
        _sqrt(s_v, t_v),
        zabs(bias) <= a * t_v,
        zabs(noise) <= b * s_v,
    )
    # the published claim "the error stays within 1.5 until tau_comp" fails at t_v
    goal = z3.And(tau_sum < tau_comp, 0 <= t_v, t_v <= tau_comp, zabs(bias + noise) > d)
    witness = (t_v == num(Fraction(9, 4)), bias == a * t_v, noise == b * s_v)
    return NegatedStatement(hypotheses=hyps, goal=goal, witness=witness)


def _query_2(*, robust_dependence: bool = True) -> NegatedStatement:
    M1, M2 = Metric("Point1", "inA1"), Metric("Point2", "inA2")
    c1, c2 = M1.traj("c1"), M2.traj("c2")
    # continuous: tau_2 < tau_1 is impossible; the exit of I2 just after tau_2 is used
    T1, T2 = Infimum.named("1"), Infimum.named("2")
    eps = z3.If(T1.finite, T1.tau - T2.tau, num(1))
    e2 = T2.exit_at(eps)
    hyps = [
        *T2.facts(lambda t: z3.Not(M2.inA(c2(t))), eps, []),
        *T1.facts(lambda t: z3.Not(M1.inA(c1(t))), None, [e2]),
        z3.Implies(M1.inA(c1(e2)), M2.inA(c2(e2))),  # the dependence, at e2
    ]
    continuous = T2.before(T1)
    # sampled: trajectories at integer ticks; K_i a first tick outside the robust region R_i
    s1 = z3.Function("c1_tick", z3.IntSort(), M1.P)
    s2 = z3.Function("c2_tick", z3.IntSort(), M2.P)
    R1 = z3.Function("robust1", M1.P, z3.BoolSort())
    R2 = z3.Function("robust2", M2.P, z3.BoolSort())
    K1, K2 = z3.Ints("K1 K2")
    if robust_dependence:
        dep = z3.Implies(R1(s1(K2)), R2(s2(K2)))
    else:  # only between the admissible regions
        dep = z3.Implies(M1.inA(s1(K2)), M2.inA(s2(K2)))
    hyps += [
        K1 >= 0,
        K2 >= 0,
        z3.Not(R2(s2(K2))),  # I2 is outside its robust region at tick K2 ...
        z3.Implies(K2 < K1, R1(s1(K2))),  # ... every tick before K1 is robust for I1
        z3.Implies(R1(s1(K2)), M1.inA(s1(K2))),  # R1 = A1 (-) r1 is inside A1
        dep,
    ]
    return NegatedStatement(hypotheses=clean(hyps), goal=z3.Or(continuous, K2 < K1))


def _query_published_2() -> NegatedStatement:
    L, dt = Fraction(1), Fraction(1)
    A = Interval.half_line(0)
    r = num(L * dt)  # one shared erosion radius
    p, m, kappa = z3.Reals("c1_0 c1_slope kappa")
    K1, K2 = z3.Ints("K1 K2")

    def c1(s: z3.ArithRef) -> z3.ArithRef:
        return p + m * s

    def c2(s: z3.ArithRef) -> z3.ArithRef:
        return kappa * c1(s)

    def first_exit(c: Callable[[z3.ArithRef], z3.ArithRef], K: z3.ArithRef) -> z3.BoolRef:
        k = z3.ToReal(K) * num(dt)
        before = z3.Or(K == 0, z3.And(A.eroded(c(num(0)), r), A.eroded(c(k - num(dt)), r)))
        return z3.And(K >= 0, before, z3.Not(A.eroded(c(k), r)))

    hyps = (
        kappa > 0,  # c1 in A1 iff c2 in A2, at every time
        zabs(m) <= num(L),
        zabs(kappa * m) <= num(L),
        first_exit(c1, K1),
        first_exit(c2, K2),
    )
    witness = (p == 10, m == -num(L), c2(num(0)) == r)
    return NegatedStatement(hypotheses=hyps, goal=K1 > K2, witness=witness)


def _query_3(*, inclusion: bool = True) -> NegatedStatement:
    M = Metric()
    A1 = z3.Function("inA1", M.P, z3.BoolSort())
    A2 = z3.Function("inA2", M.P, z3.BoolSort())
    r = z3.Real("r")

    def incl(p: z3.ExprRef) -> bool | z3.BoolRef:  # A1 inside A2, at the point p
        return z3.Implies(A1(p), A2(p)) if inclusion else True

    # erosion: x in A1 (-) r but not in A2 (-) r (Skolem y: a point of the ball outside A2)
    x, y = z3.Consts("x y", M.P)
    erosion = z3.And(A1(x), z3.Implies(M.d(x, y) <= r, A1(y)), z3.Or(z3.Not(A2(x)), z3.And(M.d(x, y) <= r, z3.Not(A2(y)))))
    # continuous horizons: tau_2 < tau_1 is impossible
    c = M.traj("c")
    T1, T2 = Infimum.named("1"), Infimum.named("2")
    eps = z3.If(T1.finite, T1.tau - T2.tau, num(1))
    e2 = T2.exit_at(eps)
    # sampled horizons: K2 a first tick where c is not in A2 (-) r (Skolem y_k), every tick before
    # K1 in A1 (-) r (the ball property used at y_k)
    ct = z3.Function("c_tick", z3.IntSort(), M.P)
    K1, K2 = z3.Ints("K1 K2")
    yk = z3.Const("y_k", M.P)
    hyps = [
        r >= 0,
        incl(x),
        incl(y),
        incl(c(e2)),
        incl(ct(K2)),
        incl(yk),
        *T2.facts(lambda t: z3.Not(A2(c(t))), eps, []),
        *T1.facts(lambda t: z3.Not(A1(c(t))), None, [e2]),
        K1 >= 0,
        K2 >= 0,
        z3.Or(z3.Not(A2(ct(K2))), z3.And(M.d(ct(K2), yk) <= r, z3.Not(A2(yk)))),
        z3.Implies(K2 < K1, z3.And(A1(ct(K2)), z3.Implies(M.d(ct(K2), yk) <= r, A1(yk)))),
    ]
    return NegatedStatement(hypotheses=clean(hyps), goal=z3.Or(erosion, T2.before(T1), K2 < K1))


THEOREMS: tuple[Theorem, ...] = (
    theorem(
        id="thm-4.10.1",
        paper="Thm 4.10(1)",
        erratum="E5",
        form="corrected",
        expect="proved",
        scope="any metric space, any sets",
        note=_NOTE_1,
        query=_query_1,
    ),
    theorem(
        id="thm-4.10.1.sum",
        paper="Thm 4.10(1)",
        erratum="E5",
        form="corrected",
        expect="proved",
        scope="2-D, Euclidean norm (modulus of a sum)",
        note=_NOTE_SUM,
        query=_query_sum,
    ),
    theorem(
        id="thm-4.10.1.uav",
        paper="Thm 4.10(1)",
        erratum="E5",
        form="corrected",
        expect="proved",
        scope="UAV instance (0.55 t + 0.95 sqrt(t), radius 1.5)",
        note=_NOTE_UAV,
        query=_query_uav,
    ),
    theorem(
        id="thm-4.10.1.published",
        paper="Thm 4.10(1)",
        erratum="E5",
        form="published",
        expect="refuted",
        scope="UAV instance (0.55 t, 0.95 sqrt(t), radius 1.5)",
        note=_NOTE_PUBLISHED_1,
        query=_query_published_1,
    ),
    theorem(
        id="thm-4.10.1.mutation-union",
        paper="Thm 4.10(1)",
        erratum="E7",
        form="mutation",
        expect="refuted",
        scope="any metric space",
        note=_NOTE_UNION,
        query=lambda: _query_1(union=True),
    ),
    theorem(
        id="thm-4.10.2",
        paper="Thm 4.10(2)",
        erratum="E12",
        form="corrected",
        expect="proved",
        scope="any metric spaces, any sets",
        note=_NOTE_2,
        query=_query_2,
    ),
    theorem(
        id="thm-4.10.2.published",
        paper="Thm 4.10(2)",
        erratum="E12",
        form="published",
        expect="refuted",
        scope="1-D instance (A = [0, inf), L = dt = 1)",
        note=_NOTE_PUBLISHED_2,
        query=_query_published_2,
    ),
    theorem(
        id="thm-4.10.2.mutation-sampled",
        paper="Thm 4.10(2)",
        erratum="E12",
        form="mutation",
        expect="refuted",
        scope="any metric spaces",
        note=_NOTE_SAMPLED,
        query=lambda: _query_2(robust_dependence=False),
    ),
    theorem(
        id="thm-4.10.3",
        paper="Thm 4.10(3)",
        erratum=None,
        form="corrected",
        expect="proved",
        scope="any metric space, any sets",
        note=_NOTE_3,
        query=_query_3,
    ),
    theorem(
        id="thm-4.10.3.mutation-no-inclusion",
        paper="Thm 4.10(3)",
        erratum=None,
        form="mutation",
        expect="refuted",
        scope="any metric space",
        note=_NOTE_NO_INCL,
        query=lambda: _query_3(inclusion=False),
    ),
)
