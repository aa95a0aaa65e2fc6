"""Def 3.2 (erosion): the ball form equals the closed form used by the 1-D and box encodings.

Every other 1-D theorem writes A (-) r for an interval A as "shrink each finite end by r". This
module proves that form equal to the paper's ball form {x in A : B_r(x) inside A}, so the other
proofs are about Def 3.2 itself (correction E7: the forms agree in normed spaces).
"""

from __future__ import annotations

import z3

from .base import NegatedStatement, Theorem, theorem
from .encoding import Interval, conj, zabs, zmax

_NOTE_1D = """
Def 3.2 in 1-D: for a closed interval A (finite or infinite ends) and r >= 0, x is in the ball form
{x in A : [x - r, x + r] inside A} iff it satisfies the closed form (x >= lo + r if lo is finite,
x <= hi - r if hi is finite).
Proof idea: ball form -> closed form by looking at the two ball points x - r and x + r; closed form
-> ball form because every y with |y - x| <= r then lies between the ends.
Solver: the negation is split into both directions; the universally quantified ball is
instantiated at x - r and x + r in one direction and Skolemised (a point y of the ball outside A)
in the other. unsat, for every interval and every r >= 0.
"""

_NOTE_2D = """
Def 3.2 in 2-D with the max norm: for a box A = I1 x I2 (each side a closed interval with finite or
infinite ends) and r >= 0, the ball form of A (-) r equals the box shrunk by r on every finite side.
Proof idea: the max-norm ball is the square [x1 - r, x1 + r] x [x2 - r, x2 + r]; its four edge
midpoints decide membership.
Solver: as in 1-D, with the ball instantiated at the four points x +- r e_i and Skolemised in the
other direction. unsat.
"""


def _query_1d() -> NegatedStatement:
    A = Interval.symbolic()
    x, r, y = z3.Reals("x r y")
    ball_instances = conj(
        A.contains(x),
        z3.Implies(zabs((x - r) - x) <= r, A.contains(x - r)),
        z3.Implies(zabs((x + r) - x) <= r, A.contains(x + r)),
    )
    closed = conj(A.contains(x), A.eroded(x, r))
    not_ball = z3.Or(z3.Not(A.contains(x)), z3.And(zabs(y - x) <= r, z3.Not(A.contains(y))))
    goal = z3.Or(
        z3.And(ball_instances, z3.Not(closed)),  # ball form holds, closed form fails
        z3.And(closed, not_ball),  # closed form holds, ball form fails (y: Skolem point)
    )
    return NegatedStatement(hypotheses=(conj(A.wellformed()), r >= 0), goal=goal)


def _query_2d_max() -> NegatedStatement:
    A1, A2 = Interval.symbolic("a1_"), Interval.symbolic("a2_")
    x1, x2, r, y1, y2 = z3.Reals("x1 x2 r y1 y2")

    def in_box(p1: z3.ArithRef, p2: z3.ArithRef) -> z3.BoolRef:
        return conj(A1.contains(p1), A2.contains(p2))

    def in_ball(p1: z3.ArithRef, p2: z3.ArithRef) -> z3.BoolRef:
        return zmax(zabs(p1 - x1), zabs(p2 - x2)) <= r

    points = [(x1 - r, x2), (x1 + r, x2), (x1, x2 - r), (x1, x2 + r)]
    ball_instances = conj(in_box(x1, x2), *[z3.Implies(in_ball(p, q), in_box(p, q)) for p, q in points])
    closed = conj(in_box(x1, x2), A1.eroded(x1, r), A2.eroded(x2, r))
    not_ball = z3.Or(z3.Not(in_box(x1, x2)), z3.And(in_ball(y1, y2), z3.Not(in_box(y1, y2))))
    goal = z3.Or(z3.And(ball_instances, z3.Not(closed)), z3.And(closed, not_ball))
    return NegatedStatement(hypotheses=(conj(A1.wellformed()), conj(A2.wellformed()), r >= 0), goal=goal)


THEOREMS: tuple[Theorem, ...] = (
    theorem(
        id="def-3.2",
        paper="Def 3.2",
        erratum="E7",
        form="corrected",
        expect="proved",
        scope="1-D, every closed interval",
        note=_NOTE_1D,
        query=_query_1d,
    ),
    theorem(
        id="def-3.2.2d-max",
        paper="Def 3.2",
        erratum="E7",
        form="corrected",
        expect="proved",
        scope="2-D, max norm, every closed box",
        note=_NOTE_2D,
        query=_query_2d_max,
    ),
)
