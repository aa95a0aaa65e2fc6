"""Hypothesis strategies for small specs the oracle decides exactly.

Three families, each small enough that one example checks in well under a second:
  - `halfspace_specs`: 1-D to 3-D boxes and polytopes (axis faces plus general integer normals)
    under every norm (euclidean, max, sum, weighted), shared or per-constraint drift (E5);
  - `ball_specs`: a Euclidean ball (the weighted norm's own ellipsoid under a weighted norm) or a
    ball complement (euclidean; weighted in 1-D), both in 1-D, or one of them and a halfspace;
  - `domain_specs`: 1-D and 2-D halfspaces in a space cut down by a domain, the reset sometimes
    on its face.
Each draws both `takes_effect` values and claims placed 1e-9 inside or outside the sound value
(`robust_region` from the oracle's thresholds, `trigger_time` from its trigger time); the oracle,
not the strategy, decides whether a claim is sound.
"""

from __future__ import annotations

from dataclasses import replace
from fractions import Fraction

import sympy
from hypothesis import assume
from hypothesis import strategies as st

from . import exact
from .semantics import Truth, dual, quadratic
from .specs import Ball, Entry, Half, Matrix, Norm, OSpec, Vector, identity

F = Fraction
NAMES = ("x", "y", "z")
EPS = F(1, 10**9)
RATES = [F(1, 4), F(1, 2), F(1), F(3, 2), F(2)]
PERIODS = [F(1, 10), F(1, 5), F(1, 4), F(3, 10), F(1, 2)]
LATENCIES = [F(0), F(1, 20), F(1, 10), F(1, 5), F(3, 10), F(1, 2)]
halves = st.integers(-4, 4).map(lambda k: F(k, 2))


@st.composite
def norms(draw, n: int, kinds: tuple[str, ...] = ("euclidean", "max", "sum", "weighted")) -> Norm:
    kind = draw(st.sampled_from(kinds))
    if kind != "weighted":
        return Norm(kind)
    # M = L L^T with L lower triangular, positive diagonal: positive definite, rational
    low = [
        [F(draw(st.integers(1, 2))) if i == j else (F(draw(st.integers(-1, 1))) if j < i else F(0)) for j in range(n)]
        for i in range(n)
    ]
    m = tuple(tuple(sum(low[i][k] * low[j][k] for k in range(n)) for j in range(n)) for i in range(n))
    return Norm("weighted", m)


@st.composite
def timing(draw) -> tuple[Fraction, Fraction, str]:
    return (
        draw(st.sampled_from(PERIODS)),
        draw(st.sampled_from(LATENCIES)),
        draw(st.sampled_from(("on_completion", "next_sample"))),
    )


def _l1(a: Vector) -> Fraction:
    return sum((abs(v) for v in a), F(0))


@st.composite
def halfspace_through(draw, reset: Vector, normal: Vector) -> Half:
    """a.x + b >= 0 with the reset inside, at a slack that is a small multiple of |a|_1."""
    slack = draw(st.sampled_from([F(1, 4), F(1, 2), F(1), F(2), F(3), F(5)])) * _l1(normal)
    return Half(normal, slack - sum(a * x for a, x in zip(normal, reset)))


@st.composite
def normals(draw, n: int) -> Vector:
    a = tuple(F(v) for v in draw(st.lists(st.integers(-3, 3), min_size=n, max_size=n)))
    assume(any(a))
    return a


@st.composite
def polytope(draw, n: int, reset: Vector, general: int = 2) -> list[Half]:
    """Box faces on some axes and up to `general` other faces, all holding the reset."""
    faces: list[Half] = []
    for i in range(n):
        for s in draw(st.sampled_from([(), (1,), (-1,), (1, -1)])):
            e = tuple(F(s if j == i else 0) for j in range(n))
            faces.append(draw(halfspace_through(reset, e)))
    for _ in range(draw(st.integers(0, general))):
        faces.append(draw(halfspace_through(reset, draw(normals(n)))))
    if not faces:
        faces.append(draw(halfspace_through(reset, draw(normals(n)))))
    return faces


@st.composite
def drifts(draw, sets: list) -> tuple[tuple[Entry, ...], Fraction | None]:
    """A shared Lipschitz bound, and for some constraints their own (correction E5)."""
    shared = draw(st.sampled_from(RATES))
    own = draw(st.lists(st.one_of(st.none(), st.sampled_from(RATES)), min_size=len(sets), max_size=len(sets)))
    if not draw(st.booleans()):
        own = [None] * len(sets)
    entries = tuple(Entry(s, o) for s, o in zip(sets, own))
    return entries, None if all(o is not None for o in own) else shared


@st.composite
def claims(draw, spec: OSpec) -> OSpec:
    """A robust_region and/or trigger_time claim 1e-9 inside or outside the oracle's sound value."""
    t = Truth(spec)
    region = None
    if draw(st.booleans()):
        region = draw(_region_claim(spec, t))
    trigger = None
    if draw(st.booleans()) and t.trigger_time is not None:
        if draw(st.booleans()):
            trigger = exact.rational_below(t.trigger_time) - EPS
        else:
            trigger = exact.rational_above(t.trigger_time) + EPS
        trigger = trigger if trigger >= 0 else None
    return replace(spec, claim_region=region, claim_trigger=trigger)


@st.composite
def _region_claim(draw, spec: OSpec, t: Truth):
    inside_balls = [e for e in spec.entries if isinstance(e.set, Ball) and e.set.inside]
    if inside_balls:
        e = draw(st.sampled_from(inside_balls))
        b = e.set
        r = t.radius(e)
        scale = sympy.sqrt(spec.n) if spec.norm.kind == "max" else 1
        target = sympy.sqrt(exact.Q(b.rho2)) - r * scale
        if exact.sign(target) <= 0:
            return None
        square = target**2
        rho2 = exact.rational_below(square) - EPS if draw(st.booleans()) else exact.rational_above(square) + EPS
        return (Ball(b.center, rho2, True, b.shape),) if rho2 > 0 else None
    faces = [e for e in spec.entries if isinstance(e.set, Half)]
    if not faces:
        return None
    loose = draw(st.one_of(st.none(), st.integers(0, len(faces) - 1)))
    out = []
    for i, e in enumerate(faces):
        thr = t.radius(e) * dual(spec.norm, e.set.a)
        q = exact.rational_below(thr) - EPS if i == loose else exact.rational_above(thr) + EPS
        out.append(Half(e.set.a, e.set.b - q))
    return tuple(out)


@st.composite
def _base(draw, n: int, sets: list, norm: Norm, reset: Vector, domain: tuple[Half, ...] = ()) -> OSpec:
    entries, shared = draw(drifts(sets))
    dt, latency, effect = draw(timing())
    spec = OSpec(NAMES[:n], norm, entries, shared, dt, latency, effect, reset, domain)
    return draw(claims(spec))


@st.composite
def halfspace_specs(draw) -> OSpec:
    n = draw(st.integers(1, 3))
    reset = tuple(draw(halves) for _ in range(n))
    return draw(_base(n, draw(polytope(n, reset)), draw(norms(n)), reset))


def _shape(norm: Norm, n: int) -> Matrix:
    return norm.matrix if norm.kind == "weighted" else identity(n)


def _radius2(rho2: Fraction, n: int, up: bool) -> Fraction:
    """Above 1-D, a rational radius near sqrt(rho2) (above it if `up`): with an irrational one z3
    times out on erosion soundness of 2-D balls under the sum norm and of weighted complements,
    and the 3-D identity certificate needs a rational radius (unknown after the full budget:
    never wrong, but slow). 1-D balls keep irrational radii."""
    if n < 2:
        return rho2
    half = exact.ceil(2 * sympy.sqrt(exact.Q(rho2))) if up else exact.floor(2 * sympy.sqrt(exact.Q(rho2))) - 1
    return F(half, 2) ** 2 if half > 0 else F(0)


@st.composite
def ball_specs(draw) -> OSpec:
    n = draw(st.integers(1, 3))
    # z3's nlsat times out (unknown after the whole budget: never wrong, but slow) on erosion
    # soundness of a disk under the sum norm (x^2 + y^2 <= 4, reset (1/2, 0), r = 0.2), on weighted
    # ball complements and on 3-D balls under max and sum: those are drawn in 1-D only
    norm = draw(
        norms(
            n, {1: ("euclidean", "max", "sum", "weighted"), 2: ("euclidean", "max", "weighted")}.get(n, ("euclidean", "weighted"))
        )
    )
    reset = tuple(draw(halves) for _ in range(n))
    shape = _shape(norm, n)
    m = sympy.Matrix([[exact.Q(v) for v in row] for row in shape])
    sets: list = []
    complements = norm.kind == "euclidean" or (norm.kind == "weighted" and n == 1)
    inside = not complements or draw(st.booleans())
    # an arena with an obstacle; in 2-D z3 leaves its latency safety unknown after the budget
    both = complements and n == 1 and draw(st.integers(0, 3)) == 0
    if inside or both:
        center = tuple(x + draw(halves) for x in reset)
        q = quadratic(m, tuple(exact.Q(x - c) for x, c in zip(reset, center)))
        extra = draw(st.sampled_from([F(1, 2), F(1), F(4), F(9), F(25)]))
        sets.append(Ball(center, _radius2(F(str(q)) + extra, n, up=True), True, shape))
    if complements and (not inside or both):
        offset = tuple(draw(halves) for _ in range(n))
        assume(any(offset))
        center = tuple(x + o for x, o in zip(reset, offset))
        q = F(str(quadratic(m, tuple(exact.Q(-o) for o in offset))))
        rho2 = _radius2(q * draw(st.sampled_from([F(1, 9), F(1, 4), F(1, 2)])), n, up=False)
        if rho2 > 0:
            sets.append(Ball(center, rho2, False, shape))
    assume(sets)
    if len(sets) == 1 and draw(st.booleans()):
        sets.append(draw(halfspace_through(reset, draw(normals(n)))))
    return draw(_base(n, sets, norm, reset))


@st.composite
def domain_specs(draw) -> OSpec:
    n = draw(st.integers(1, 2))  # 3-D polyhedral distances take the checker several seconds each
    reset = tuple(draw(halves) for _ in range(n))
    domain = []
    for _ in range(draw(st.integers(1, 2))):
        a = draw(normals(n)) if n > 1 else (F(draw(st.sampled_from([1, -1]))),)
        slack = draw(st.sampled_from([F(0), F(0), F(1, 2), F(1)]))
        domain.append(Half(a, slack - sum(v * x for v, x in zip(a, reset))))
    if len(domain) == 2:  # a domain with interior: not two opposite faces (a2 = -c a1, c > 0) that meet
        (d1, d2) = domain
        k = next(i for i, v in enumerate(d1.a) if v != 0)
        c = -d2.a[k] / d1.a[k]
        opposite = c > 0 and all(q == -c * p for p, q in zip(d1.a, d2.a))
        assume(not (opposite and c * d1.b + d2.b <= 0))  # a1.x + b1 >= 0 and a2.x + b2 >= 0
    return draw(_base(n, draw(polytope(n, reset, general=1)), draw(norms(n)), reset, tuple(domain)))
