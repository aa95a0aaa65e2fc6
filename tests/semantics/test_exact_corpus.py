"""An adversarial corpus of exact horizons: reset points and reset sets, inside domains, for
the exact shapes, each truth derived by hand (below, per case), none read from the tool.

Unless a case says otherwise: L = 1 (so a horizon is a distance), dt = L_reg = 0.1 (r = 0.2),
the request takes effect on completion: tau_dt is the first multiple of 0.1 strictly after the
exit from the robust region (tau_r), the trigger tau* - 0.1. The robust region of a curved
constraint inside a domain is its R^n erosion (the disk of radius R - 0.2, the obstacle's of
R + 0.2), so tau_r is measured to that region's own boundary inside the domain.

Each case is one of:
  - EXACT: (tau*, tau_dt, trigger) equal to the hand values, every horizon obligation PROVED;
  - OUTSIDE: the reset (or a point of the set) is outside A, on its boundary, or A is empty:
    regeneration.axiom REFUTED (or the check refuted), every horizon 'not applicable';
  - UNKNOWN: no exact rule, horizon.continuous UNKNOWN with the reason named, nothing refuted.
Everywhere: no obligation is ERROR and no horizon obligation is REFUTED.
"""

from __future__ import annotations

from dataclasses import dataclass

import pytest
import sympy
from sympy import Rational as Q
from sympy import sqrt

from cips_verify.obligations import Verdict

HORIZONS = ("horizon.continuous", "horizon.sampled", "regeneration.latency", "horizon.trigger")
INF = None  # an infinite horizon: no exit, no trigger needed


@dataclass(frozen=True)
class Case:
    name: str
    spec: dict
    kind: str  # "exact", "outside", "unknown"
    tau: object = None  # tau* (INF for infinite)
    tau_dt: object = None
    trigger: object = None
    reason: str = ""  # a word the unknown or not-applicable reason must contain


def plane(**extra) -> dict:
    return dict(coordinates=["x", "y"], lipschitz=1, sample_period="0.1", latency="0.1", **extra)


def line(**extra) -> dict:
    return dict(coordinates=["x"], lipschitz=1, sample_period="0.1", latency="0.1", **extra)


def space3(**extra) -> dict:
    return dict(coordinates=["x", "y", "z"], lipschitz=1, sample_period="0.1", latency="0.1", **extra)


def exact(name, spec, tau, tau_dt, trigger):
    return Case(name, spec, "exact", tau, tau_dt, trigger)


CASES = [
    # -- a ball of the norm inside a domain, from a reset point (Euclidean) ---------------------
    # unit disk in x >= 0 from the origin (on the face): every circle point is at 1 and the domain
    # holds some; the robust disk (0.8) is left at 0.8, tau_dt 0.9
    exact(
        "disk-on-face", plane(domain=["x >= 0"], admissible=["x**2 + y**2 <= 1"], reset={"x": 0, "y": 0}), 1, Q(9, 10), Q(9, 10)
    ),
    # x^2 + (y-1)^2 <= 4 in y >= 0 from (0, 0): on the circle x^2 + y^2 = 3 + 2y, least at y = 0:
    # sqrt(3); the robust circle (1.8): x^2 + y^2 = 3.24 - 1 + 2y, least sqrt(2.24) ~ 1.497: 1.5
    exact(
        "disk-cut-below",
        plane(domain=["y >= 0"], admissible=["x**2 + (y-1)**2 <= 4"], reset={"x": 0, "y": 0}),
        sqrt(3),
        Q(3, 2),
        sqrt(3) - Q(1, 10),
    ),
    # radius 5 in x >= 0 from (0.5, 0), L = 2, dt = L_reg = 1/4 (r = 1): (5, 0) at 4.5, tau* 2.25;
    # the robust disk (4) at (4, 0), 3.5 away: 1.75 s, tau_dt 2; trigger 2
    exact(
        "disk-five",
        dict(
            coordinates=["x", "y"],
            lipschitz=2,
            sample_period="0.25",
            latency="0.25",
            domain=["x >= 0"],
            admissible=["x**2 + y**2 <= 25"],
            reset={"x": "0.5", "y": 0},
        ),
        Q(9, 4),
        2,
        2,
    ),
    # radius 2 in x >= 0 from (1, 0): (2, 0) at 1; robust (1.8, 0) at 0.8
    exact(
        "disk-two-off-centre",
        plane(domain=["x >= 0"], admissible=["x**2 + y**2 <= 4"], reset={"x": 1, "y": 0}),
        1,
        Q(9, 10),
        Q(9, 10),
    ),
    # radius 2 in the quadrant from (1, 1): along the diagonal, (sqrt2, sqrt2) at 2 - sqrt2 ~ 0.586,
    # in the quadrant; robust 1.8 - sqrt2 ~ 0.386: 0.4
    exact(
        "disk-quadrant",
        plane(domain=["x >= 0", "y >= 0"], admissible=["x**2 + y**2 <= 4"], reset={"x": 1, "y": 1}),
        2 - sqrt(2),
        Q(2, 5),
        Q(19, 10) - sqrt(2),
    ),
    # radius 2 in y >= 1 from (0, 1.5): (0, 2) at 0.5; robust (0, 1.8) at 0.3
    exact(
        "disk-strip-top",
        plane(domain=["y >= 1"], admissible=["x**2 + y**2 <= 4"], reset={"x": 0, "y": "1.5"}),
        Q(1, 2),
        Q(2, 5),
        Q(2, 5),
    ),
    # radius 3 in y >= -1 from (0, -1): (0, -3) is outside the domain; on the face y = -1 the circle's
    # points (+-2 sqrt2, -1) are at 2 sqrt2 ~ 2.83 (the far point (0, 3) at 4); robust radius 2.8:
    # sqrt(7.84 - 1) = sqrt(6.84) ~ 2.615: 2.7
    exact(
        "disk-face-forced",
        plane(domain=["y >= -1"], admissible=["x**2 + y**2 <= 9"], reset={"x": 0, "y": -1}),
        2 * sqrt(2),
        Q(27, 10),
        2 * sqrt(2) - Q(1, 10),
    ),
    # the unit disk in the strip 0 <= x <= 0.5 from (0.25, 0): on the circle |y - x0|^2 = 1 - x/2 + 1/16,
    # least at x = 0.5: sqrt(13)/4 ~ 0.901; robust (0.8): 0.64 - 0.25 + 0.0625 = 0.4525, ~ 0.673: 0.7
    exact(
        "disk-in-strip",
        plane(domain=["x >= 0", "x <= 0.5"], admissible=["x**2 + y**2 <= 1"], reset={"x": "0.25", "y": 0}),
        sqrt(13) / 4,
        Q(7, 10),
        sqrt(13) / 4 - Q(1, 10),
    ),
    # the wedge |y| <= 1 - x has its apex (1, 0) on the unit circle, but near the apex the wedge is
    # inside the disk (1 - 2e + 2e^2 < 1), so the apex is no exit: the nearest exit is (0, 1) (the
    # arc x <= 0 has |y - (0.5, 0)|^2 = 1.25 - x, least at x = 0): sqrt(5)/2 ~ 1.118. The robust
    # disk (0.8) is left near the apex, at (0.8, 0): 0.3, tau_dt 0.4
    exact(
        "disk-wedge-apex",
        plane(domain=["1 - x - y >= 0", "1 - x + y >= 0"], admissible=["x**2 + y**2 <= 1"], reset={"x": "0.5", "y": 0}),
        sqrt(5) / 2,
        Q(2, 5),
        sqrt(5) / 2 - Q(1, 10),
    ),
    # the circle of radius 2 sqrt2 about (2, 2) passes through the quadrant's corner (0, 0), where
    # the quadrant is inside the disk (no exit); from (0.5, 0.5) the exits are (4, 0) and (0, 4), at
    # sqrt(3.5^2 + 0.5^2) = sqrt(12.5); the robust disk (2 sqrt2 - 0.2) no longer reaches the
    # corner and is left along the diagonal at 0.5 sqrt2 - 0.2 ~ 0.507: 0.6
    exact(
        "disk-through-corner",
        plane(domain=["x >= 0", "y >= 0"], admissible=["(x-2)**2 + (y-2)**2 <= 8"], reset={"x": "0.5", "y": "0.5"}),
        5 * sqrt(2) / 2,
        Q(3, 5),
        5 * sqrt(2) / 2 - Q(1, 10),
    ),
    # the circle about (1, 1) through the corner (0, 0), from its centre: every circle point is at
    # sqrt2 and the quadrant holds some ((1 + sqrt2, 1)); robust sqrt2 - 0.2 ~ 1.214: 1.3
    exact(
        "disk-centre-corner",
        plane(domain=["x >= 0", "y >= 0"], admissible=["(x-1)**2 + (y-1)**2 <= 2"], reset={"x": 1, "y": 1}),
        sqrt(2),
        Q(13, 10),
        sqrt(2) - Q(1, 10),
    ),
    # unit disk in y >= 0 from (0, 0.5): (0, 1) at 0.5; robust (0, 0.8) at 0.3
    exact(
        "disk-half-plane-up",
        plane(domain=["y >= 0"], admissible=["x**2 + y**2 <= 1"], reset={"x": 0, "y": "0.5"}),
        Q(1, 2),
        Q(2, 5),
        Q(2, 5),
    ),
    # the ball of radius 2 in z >= 0 from the origin (3-D): every sphere point at 2, (2, 0, 0) in the
    # domain; robust 1.8
    exact(
        "ball-3d-half-space",
        space3(domain=["z >= 0"], admissible=["x**2 + y**2 + z**2 <= 4"], reset={"x": 0, "y": 0, "z": 0}),
        2,
        Q(19, 10),
        Q(19, 10),
    ),
    # -- a cylinder: a ball in the coordinates it reads (the quotient norm's ball there) ---------
    # x^2 + y^2 <= 9 in R^3 from the origin: the nearest boundary point is 3 away in (x, y), z free
    exact("cylinder", space3(admissible=["x**2 + y**2 <= 9"], reset={"x": 0, "y": 0, "z": 0}), 3, Q(29, 10), Q(29, 10)),
    # from (1, 0, 5): 3 - 1 = 2; robust 2.8 - 1 = 1.8
    exact("cylinder-off-axis", space3(admissible=["x**2 + y**2 <= 9"], reset={"x": 1, "y": 0, "z": 5}), 2, Q(19, 10), Q(19, 10)),
    # under the max norm the ball's shadow on (x, y) is the square of half-side rho, inside the
    # disk iff 2 rho^2 <= 9: tau* = 3/sqrt2; robust 2 (rho + 0.2)^2 <= 9: 3/sqrt2 - 0.2 ~ 1.92: 2
    exact(
        "cylinder-max-norm",
        space3(norm="max", admissible=["x**2 + y**2 <= 9"], reset={"x": 0, "y": 0, "z": 0}),
        3 * sqrt(2) / 2,
        2,
        3 * sqrt(2) / 2 - Q(1, 10),
    ),
    # outside the cylinder x^2 + y^2 >= 1 from (3, 0, 0): 3 - 1 = 2; grown to 1.2: 1.8
    exact(
        "cylinder-complement", space3(admissible=["x**2 + y**2 >= 1"], reset={"x": 3, "y": 0, "z": 0}), 2, Q(19, 10), Q(19, 10)
    ),
    # the box [-1, 1]^3 against the cylinder of radius 3: the worst vertex (1, 1, z), 3 - sqrt2;
    # robust 2.8 - sqrt2 ~ 1.386: 1.4
    exact(
        "box-in-cylinder",
        space3(admissible=["x**2 + y**2 <= 9"], reset=["x >= -1", "x <= 1", "y >= -1", "y <= 1", "z >= -1", "z <= 1"]),
        3 - sqrt(2),
        Q(7, 5),
        Q(29, 10) - sqrt(2),
    ),
    # -- a ball complement (an obstacle) inside a domain --------------------------------------
    # x^2 + y^2 >= 1 in y >= 0 from (3, 0): the obstacle's nearest point (1, 0) at 2; grown to 1.2:
    # (1.2, 0) at 1.8
    exact(
        "obstacle-half-plane",
        plane(domain=["y >= 0"], admissible=["x**2 + y**2 >= 1"], reset={"x": 3, "y": 0}),
        2,
        Q(19, 10),
        Q(19, 10),
    ),
    # x^2 + y^2 >= 4 in y >= 1 from (3, 1): the disk's nearest point in R^2 has y < 1; in the domain
    # the disk's chord y = 1 ends at (sqrt3, 1): 3 - sqrt3 ~ 1.268; grown to 2.2: 3 - sqrt(3.84)
    # ~ 1.040: 1.1
    exact(
        "obstacle-face-forced",
        plane(domain=["y >= 1"], admissible=["x**2 + y**2 >= 4"], reset={"x": 3, "y": 1}),
        3 - sqrt(3),
        Q(11, 10),
        Q(29, 10) - sqrt(3),
    ),
    # x^2 + y^2 >= 1 in y >= 2: the domain misses even the grown obstacle: never left
    exact("obstacle-missed", plane(domain=["y >= 2"], admissible=["x**2 + y**2 >= 1"], reset={"x": 0, "y": 3}), INF, INF, INF),
    # -- slabs inside a domain -------------------------------------------------------------
    # x^2 <= 1 in 2-D inside x >= 0.5 from (0.75, 0): the face x >= -1 is never met in the domain,
    # x <= 1 at 0.25; its erosion is exact (the nearest direction (1, 0) stays in the domain):
    # robust exit 0.05, tau_dt 0.1
    exact(
        "slab-in-domain",
        plane(domain=["x >= 0.5"], admissible=["x**2 <= 1"], reset={"x": "0.75", "y": 0}),
        Q(1, 4),
        Q(1, 10),
        Q(3, 20),
    ),
    # 1-D: e^2 <= 4 inside e >= 0 from 1: only the face e <= 2, at 1
    exact(
        "slab-line-domain",
        dict(
            coordinates=["e"],
            lipschitz=1,
            sample_period="0.1",
            latency="0.1",
            domain=["e >= 0"],
            admissible=["e**2 <= 4"],
            reset={"e": 1},
        ),
        1,
        Q(9, 10),
        Q(9, 10),
    ),
    # -- reset sets on the line with non-linear constraints -------------------------------
    # [gap >= 19, gap^3 <= 8000] = [19, 20] for gap >= 3, L 8.5, dt 0.3, L_reg 0.1: the end 19:
    # 16/8.5 = 32/17; r = 3.4, robust exit 12.6/8.5 = 126/85 ~ 1.482: 1.5; trigger 303/170
    exact(
        "cubic-reset",
        dict(
            coordinates=["gap"],
            admissible=["gap >= 3"],
            lipschitz="8.5",
            sample_period="0.3",
            latency="0.1",
            reset=["gap >= 19", "gap**3 <= 8000"],
        ),
        Q(32, 17),
        Q(3, 2),
        Q(303, 170),
    ),
    # x^2 <= 1 ([-1, 1]) against x^2 <= 9 ([-3, 3]): the ends +-1 are 2 from the faces; robust 1.8
    exact("square-reset-in-slab", line(admissible=["x**2 <= 9"], reset=["x**2 <= 1"]), 2, Q(19, 10), Q(19, 10)),
    # [x^2 >= 1, x^2 <= 4] = [-2, -1] u [1, 2] against x >= -3 (worst -2: 1) and x <= 2.5 (worst 2:
    # 0.5): tau* 0.5, robust 0.3
    exact(
        "two-interval-reset",
        line(admissible=["x >= -3", "x <= 2.5"], reset=["x**2 >= 1", "x**2 <= 4"]),
        Q(1, 2),
        Q(2, 5),
        Q(2, 5),
    ),
    # [-3, -2] u [2, 3] against x^2 >= 1 (outside the open slab (-1, 1)): the ends +-2 at 1
    exact("two-intervals-outside-slab", line(admissible=["x**2 >= 1"], reset=["x**2 >= 4", "x**2 <= 9"]), 1, Q(9, 10), Q(9, 10)),
    # [0, cbrt 2] (x >= 0, x^3 <= 2) against -1 <= x <= 2: worst the end cbrt 2 ~ 1.26 (0.740 from
    # 2), the end 0 at 1; robust 0.540: 0.6
    exact(
        "cube-root-end",
        line(admissible=["x >= -1", "x <= 2"], reset=["x >= 0", "x**3 <= 2"]),
        2 - sympy.cbrt(2),
        Q(3, 5),
        Q(19, 10) - sympy.cbrt(2),
    ),
    # x^2 <= 0 is the single point 0, against -1 <= x <= 1: 1
    exact("point-reset-set", line(admissible=["x >= -1", "x <= 1"], reset=["x**2 <= 0"]), 1, Q(9, 10), Q(9, 10)),
    # x^2 == 4 and x >= 0 is the point 2, against x <= 3: 1
    exact("equality-reset-set", line(admissible=["x <= 3"], reset=["x**2 == 4", "x >= 0"]), 1, Q(9, 10), Q(9, 10)),
    # [1, 2] (x^3 >= 1, x <= 2) inside the domain x >= 0, against x <= 5: the end 2 at 3
    exact(
        "cubic-reset-in-domain",
        line(domain=["x >= 0"], admissible=["x <= 5"], reset=["x**3 >= 1", "x <= 2"]),
        3,
        Q(29, 10),
        Q(29, 10),
    ),
    # a quartic with two intervals [-2, -1] u [1, 2] ((x^2 - 1)(x^2 - 4) <= 0) against -4 <= x <= 3:
    # the end 2 at 1, the end -2 at 2
    exact(
        "quartic-two-intervals",
        line(admissible=["x >= -4", "x <= 3"], reset=["(x**2 - 1)*(x**2 - 4) <= 0"]),
        1,
        Q(9, 10),
        Q(9, 10),
    ),
    # -- polyhedral reset sets inside a domain ---------------------------------------------
    # the box [0, 1] x [0, 0.5] in x >= 0 against y - x <= 1, max norm: from the box to (t, t + 1),
    # t >= 0, at least t + 1 - y >= 0.5, equal at (0, 0.5)-(0, 1); the R^n robust face y - x <= 0.6
    # (|(1, -1)|_1 = 2) is reached from (0, 0.5) at 0.1: tau_dt 0.2
    exact(
        "box-in-domain-max",
        plane(norm="max", domain=["x >= 0"], admissible=["y - x <= 1"], reset=["x >= 0", "x <= 1", "y >= 0", "y <= 0.5"]),
        Q(1, 2),
        Q(1, 5),
        Q(2, 5),
    ),
    # the same under the sum norm: |t - x| + |s - y| >= s - y >= t + 0.5 >= 0.5; the face's erosion
    # y - x <= 0.8 (|(1, -1)|_inf = 1) is exact in the domain (it recedes along (0, 1)): 0.3, 0.4
    exact(
        "box-in-domain-sum",
        plane(norm="sum", domain=["x >= 0"], admissible=["y - x <= 1"], reset=["x >= 0", "x <= 1", "y >= 0", "y <= 0.5"]),
        Q(1, 2),
        Q(2, 5),
        Q(2, 5),
    ),
    # the triangle x, y >= 0, x + y <= 1 inside y >= 0 against y^2 <= 4 (Euclidean): the face y >= -2
    # never meets the domain's outside, y <= 2 is 1 from the vertex (0, 1); exact erosion: 0.8
    exact(
        "triangle-slab-in-domain",
        plane(domain=["y >= 0"], admissible=["y**2 <= 4"], reset=["x >= 0", "y >= 0", "x + y <= 1"]),
        1,
        Q(9, 10),
        Q(9, 10),
    ),
    # -- reset sets without a domain, the existing rules (held against regression) --------
    # the box [-1, 1]^2 against the disk of radius 2: the worst vertex (1, 1), 2 - sqrt2
    exact(
        "box-in-disk",
        plane(admissible=["x**2 + y**2 <= 4"], reset=["x >= -1", "x <= 1", "y >= -1", "y <= 1"]),
        2 - sqrt(2),
        Q(2, 5),
        Q(19, 10) - sqrt(2),
    ),
    # the disk of radius 1/2 against the disk of radius 2: farthest reset 1/2 from the centre: 1.5;
    # robust 1.8 - 0.5 = 1.3: tau_dt 1.4
    exact("ball-in-disk", plane(admissible=["x**2 + y**2 <= 4"], reset=["x**2 + y**2 <= 0.25"]), Q(3, 2), Q(7, 5), Q(7, 5)),
    # the box [2, 3] x [0, 1] against x^2 + y^2 >= 1: the reset nearest the centre (2, 0) at 2 - 1
    exact(
        "box-outside-obstacle",
        plane(admissible=["x**2 + y**2 >= 1"], reset=["x >= 2", "x <= 3", "y >= 0", "y <= 1"]),
        1,
        Q(9, 10),
        Q(9, 10),
    ),
    # -- resets outside A, on its boundary, empty A: one refutation, horizons not applicable -----
    Case(
        "disk-domain-reset-outside",
        plane(domain=["x >= 0"], admissible=["x**2 + y**2 <= 1"], reset={"x": 2, "y": 0}),
        "outside",
        reason="outside A",
    ),
    Case(
        "disk-domain-reset-on-boundary",
        plane(domain=["x >= 0"], admissible=["x**2 + y**2 <= 1"], reset={"x": 1, "y": 0}),
        "outside",
        reason="boundary",
    ),
    Case(
        "disk-reset-outside-domain",
        plane(domain=["x >= 0"], admissible=["x**2 + y**2 <= 4"], reset={"x": -1, "y": 0}),
        "outside",
        reason="domain",
    ),
    Case("empty-a-line", line(admissible=["x >= 1", "x <= 0"], reset={"x": "0.5"}), "outside", reason="empty"),
    # [-2, 2] against x^2 >= 1: the resets in (-1, 1) are outside A
    Case("interval-straddles-slab", line(admissible=["x**2 >= 1"], reset=["x**2 <= 4"]), "outside", reason="reset set"),
    # [2, 3] (x^3 >= 8, x <= 3) against x >= 2: the end 2 is on the boundary
    Case("cubic-reset-on-boundary", line(admissible=["x >= 2"], reset=["x**3 >= 8", "x <= 3"]), "outside", reason="reset set"),
    # [0, 2] (x^3 <= 8, x >= 0) against x <= 1.5: the resets beyond 1.5 are outside
    Case(
        "cubic-reset-partly-outside", line(admissible=["x <= 1.5"], reset=["x**3 <= 8", "x >= 0"]), "outside", reason="reset set"
    ),
    # -- no exact rule: unknown, with the reason --------------------------------------------
    # a disk under the max norm is not the norm's ball, and x >= 0 cuts its reachable box
    Case(
        "max-disk-cut",
        plane(norm="max", domain=["x >= 0"], admissible=["x**2 + y**2 <= 4"], reset={"x": 0, "y": 0}),
        "unknown",
        reason="domain",
    ),
    # a polyhedral reset set inside a domain against a disk: the worst reset is not computed exactly
    Case(
        "box-in-domain-disk",
        plane(domain=["x >= 0"], admissible=["x**2 + y**2 <= 4"], reset=["x >= 0", "x <= 1", "y >= 0", "y <= 1"]),
        "unknown",
        reason="not linear",
    ),
    # under the weights diag(4, 1, 1) the shadow on (x, y) is the ellipse of diag(4, 1), not a
    # multiple of the disk x^2 + y^2 <= 9: no exact erosion rule (and A is unbounded: no SOS box)
    Case(
        "cylinder-weighted",
        space3(
            norm={"weighted": [[4, 0, 0], [0, 1, 0], [0, 0, 1]]}, admissible=["x**2 + y**2 <= 9"], reset={"x": 0, "y": 0, "z": 0}
        ),
        "unknown",
        reason="no exact erosion rule",
    ),
    # a quartic reset set in 2-D (by hand tau* = 4, from (1, 0)): no exact worst reset above 1-D
    Case("quartic-reset-2d", plane(admissible=["x <= 5"], reset=["x**4 + y**4 <= 1"]), "unknown", reason="not linear"),
]


def _equal(found, want) -> bool:
    return (
        sympy.simplify(sympy.nsimplify(found) - want) == 0
        if not isinstance(found, sympy.Expr) or found.is_Float
        else sympy.simplify(found - want) == 0
    )


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_exact_corpus(case, run_check, spec_text):
    report = run_check(spec_text(**case.spec), timeout_s=20)
    results = {r.id: r for r in report.results}
    assert not [r.id for r in report.results if r.verdict is Verdict.ERROR], [r.summary for r in report.results]
    assert not [k for k in HORIZONS if results[k].verdict is Verdict.REFUTED]
    q = report.quantities
    if case.kind == "exact":
        assert all(results[k].verdict is Verdict.PROVED for k in HORIZONS), [(k, results[k].summary) for k in HORIZONS]
        if case.tau is INF:
            assert q.tau_star.crossing.infinite and q.trigger_time is None
            return
        assert _equal(q.tau_star.crossing.exact, case.tau), q.tau_star.crossing.exact
        assert q.tau_dt == case.tau_dt, q.tau_dt
        assert _equal(q.trigger_time, case.trigger), q.trigger_time
    elif case.kind == "outside":
        assert report.verdict is Verdict.REFUTED
        for k in HORIZONS:
            assert results[k].verdict is Verdict.UNKNOWN and results[k].summary.startswith("not applicable: "), results[k].summary
        summaries = " ".join(results[k].summary for k in HORIZONS)
        assert case.reason in summaries, summaries
        assert q.tau_star is None and q.trigger_time is None
    else:
        assert results["horizon.continuous"].verdict is Verdict.UNKNOWN
        assert case.reason in results["horizon.continuous"].summary, results["horizon.continuous"].summary
        assert q.tau_star is None


def test_the_corpus_is_large_and_varied():
    kinds = [c.kind for c in CASES]
    assert len(CASES) >= 40 and {"exact", "outside", "unknown"} == set(kinds)
    assert len({c.name for c in CASES}) == len(CASES)


def test_a_fourth_root_modulus_has_exact_horizons(run_check, spec_text):
    """w(h) = h^(1/4) from x = 5 above x >= 0 (dt = L_reg = 0.1): 5 - s^(1/4) < 0 iff s > 5^4, so
    tau* = 625 and the trigger 624.9; r = 0.2^(1/4) ~ 0.6687, the robust region x >= r is left
    when s^(1/4) > 5 - r, s = (5 - r)^4 ~ 351.93: tau_dt = 352. Each horizon is proved (the
    queries write s^(1/4) as k >= 0 with k^4 = s), and so is drift.modulus (the solver's
    translation writes the fourth root the same way)."""
    report = run_check(
        spec_text(
            coordinates=["x"],
            admissible=["x >= 0"],
            drift={"modulus": "sqrt(sqrt(h))"},
            sample_period="0.1",
            latency="0.1",
            reset={"x": 5},
        )
    )
    q, results = report.quantities, {r.id: r for r in report.results}
    assert q.tau_star.crossing.exact == 625 and q.trigger_time == Q(6249, 10) and q.tau_dt == 352
    r = Q(1, 5) ** Q(1, 4)
    assert sympy.simplify(q.tau_robust.crossing.exact - (5 - r) ** 4) == 0
    assert all(results[k].verdict is Verdict.PROVED for k in HORIZONS), [results[k].summary for k in HORIZONS]
    assert results["drift.modulus"].verdict is Verdict.PROVED
