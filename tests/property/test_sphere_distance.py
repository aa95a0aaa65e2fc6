"""The distance inside a polygon to where a disk is left or entered (`horizon.sphere_distance`),
against an independent oracle: the circle sampled at N angles.

The nearest point of the set is on the circle (argued in the function's docstring; the points
of the domain nearer than it are on the reset's side), so with D given by one or two
half-planes (small integer data, so the face meets the circle at few points):
  - every sampled circle point strictly inside D is a point of the set (near it, D holds points
    on both sides of the circle), so the exact distance is at most its distance (up to the
    float error of the sample, 1e-9);
  - the set's nearest point is a limit of such samples (a point of the circle in D that is no
    limit of interior points of D outside the disk is isolated: a vertex of D), so some sample
    is within the sampling step 2 pi R / N of it, and its distance within that of the exact one;
  - the faces of D are sampled too (a step of 40/N along each line, beyond the circle when
    leaving, within it when entering): points of the set, which reach a vertex of D that is a
    point of the set when no arc of the circle near it is inside D.
"""

from __future__ import annotations

import math

import sympy
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from cips_verify.model.norms import Norm
from cips_verify.quantities.horizon import sphere_distance

N = 4000
EUCLIDEAN = Norm("euclidean", 2)

small = st.integers(-3, 3)
rows = st.lists(st.tuples(st.tuples(small, small), st.integers(-4, 4)), min_size=1, max_size=2).filter(
    lambda rs: all(a != (0, 0) for a, _ in rs)
)
points = st.tuples(st.fractions(-3, 3, max_denominator=4), st.fractions(-3, 3, max_denominator=4))


def _inside(rs, p, strict=False):
    return all(a[0] * p[0] + a[1] * p[1] + b > (1e-12 if strict else -1e-12) for a, b in rs)


@settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.filter_too_much]
)  # the cases are drawn, then kept where they meet the premise
@given(rows, points, points, st.integers(1, 4), st.booleans())
def test_sphere_distance_agrees_with_the_sampled_circle(rs, centre, x0, radius, leaving):
    gap = math.dist(centre, x0)
    assume(gap < radius - 0.05 if leaving else gap > radius + 0.05)
    assume(_inside(rs, x0, strict=True))
    found = sphere_distance(
        EUCLIDEAN,
        tuple(sympy.Rational(v) for v in x0),
        tuple(sympy.Rational(v) for v in centre),
        sympy.Integer(radius),
        [(tuple(sympy.Integer(v) for v in a), sympy.Integer(b)) for a, b in rs],
        leaving,
    )
    samples = []
    for k in range(N):
        angle = 2 * math.pi * k / N
        p = (float(centre[0]) + radius * math.cos(angle), float(centre[1]) + radius * math.sin(angle))
        if _inside(rs, p, strict=True):
            samples.append(math.dist(p, (float(x0[0]), float(x0[1]))))
    step = 40 / N
    for a, b in rs:
        size = math.hypot(*a)
        foot = (-b * a[0] / size**2, -b * a[1] / size**2)
        for k in range(-N // 2, N // 2 + 1):
            p = (foot[0] - a[1] / size * k * step, foot[1] + a[0] / size * k * step)
            beyond = math.dist(p, (float(centre[0]), float(centre[1]))) - radius
            if _inside(rs, p) and (beyond > 1e-12 if leaving else beyond < -1e-12):
                samples.append(math.dist(p, (float(x0[0]), float(x0[1]))))
    if found == sympy.oo:
        assert not samples  # a circle point strictly inside D would be a point of the set
        return
    value = float(found)
    assert all(value <= d + 1e-9 for d in samples)
    if samples:
        assert min(samples) <= value + max(2 * math.pi * radius / N, step) + 1e-9
