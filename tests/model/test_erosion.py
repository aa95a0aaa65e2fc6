"""model.shapes.classify and model.erosion.erode, checked independently of the solver.

Soundness: for a point x of the eroded set and displacements u of norm <= r (the vertices of
a polyhedral ball, rational points of a Euclidean sphere), x + u stays in A, exactly.
Tightness: at a point of the eroded boundary some u with |u| = r lands on the boundary of A
(the ball touches it), and just outside the eroded set some u with |u| = r leaves A.
"""

from __future__ import annotations

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.model.erosion import Erosion, NotExact, erode
from cips_verify.model.model import R
from cips_verify.model.norms import Norm
from cips_verify.model.shapes import Ellipsoid, Halfspace, Other, classify

Q = sympy.Rational
x, y = sympy.symbols("x y", real=True)
XY = (x, y)


def holds_all(constraints, point) -> bool:
    subs = dict(zip(XY, point))
    return all(sympy.expand(c.subs(subs)) >= 0 for c in constraints)


def rational_circle(t: sympy.Rational) -> tuple[sympy.Rational, sympy.Rational]:
    """A rational point of the unit circle: ((1 - t^2)/(1 + t^2), 2t/(1 + t^2))."""
    return ((1 - t**2) / (1 + t**2), 2 * t / (1 + t**2))


def unit_directions(norm: Norm) -> list[tuple]:
    """Points of the unit sphere: all vertices for polyhedral norms, rational circle points else."""
    if norm.kind in ("max", "sum"):
        vertices = list(norm.unit_ball_vertices())
        edges = [tuple((a + b) / 2 for a, b in zip(v, w)) for v in vertices for w in vertices]
        return vertices + [e for e in edges if norm.value(e) == 1]
    return [rational_circle(Q(k, 3)) for k in range(-6, 7)] + [(-1, 0)]


# -- classify ---------------------------------------------------------------------------------


def test_classify_halfspace():
    shape = classify(x + 2 * y - 3, XY)
    assert shape == Halfspace((1, 2), -3)


def test_classify_ball_and_complement():
    inside = classify(100 - x**2 - y**2, XY)
    assert isinstance(inside, Ellipsoid) and inside.inside
    assert inside.center == (0, 0) and inside.radius_squared == 100
    outside = classify((x - 4) ** 2 + y**2 - 4, XY)
    assert isinstance(outside, Ellipsoid) and not outside.inside
    assert outside.center == (4, 0) and outside.radius_squared == 4


def test_classify_ellipse_normalises_the_matrix():
    shape = classify(4 - 2 * (x - 1) ** 2 - y**2, XY)
    assert isinstance(shape, Ellipsoid) and shape.inside
    assert shape.center == (1, 0)
    # 2 (x-1)^2 + y^2 <= 4  <=>  (x-1)^2 + y^2/2 <= 2
    assert shape.matrix == sympy.ImmutableMatrix([[1, 0], [0, Q(1, 2)]]) and shape.radius_squared == 2


@pytest.mark.parametrize(
    "expr",
    [x**2 - y**2 - 1, x * y - 1, x**4 + y**4 - 1, sympy.Integer(2), (x - y) ** 2 + 1],
    ids=["saddle", "hyperbola", "quartic", "constant", "degenerate"],
)  # (x - y)**2 - 1 is a slab
def test_classify_other(expr):
    assert isinstance(classify(expr, XY), Other)


@pytest.mark.parametrize("expr", [x**2 + y**2 + 1, -(x**2) - y**2 - 1, -(x**2) - y**2], ids=["everything", "empty", "a-point"])
def test_quadrics_without_a_real_ellipsoid_are_not_ellipsoids(expr):
    # x^2 + y^2 + 1 >= 0 is the whole plane and -x^2 - y^2 - 1 >= 0 is empty: calling them
    # ellipsoids gives an imaginary radius (a crash later); they are left to the SOS path
    shape = classify(expr, XY)
    assert isinstance(shape, Other)
    assert isinstance(erode(shape, Norm("euclidean", 2), XY, R), NotExact)


# -- halfspaces ---------------------------------------------------------------------------------


@pytest.mark.parametrize(("kind", "dual"), [("euclidean", 5), ("max", 7), ("sum", 4)])
def test_halfspace_face_moves_by_the_dual_norm(kind, dual):
    norm = Norm(kind, 2)
    erosion = erode(classify(24 - 3 * x - 4 * y, XY), norm, XY, R)
    assert isinstance(erosion, Erosion)
    (c,) = erosion.constraints
    assert sympy.expand(c - (24 - 3 * x - 4 * y - dual * R)) == 0


normals = st.tuples(st.integers(-5, 5), st.integers(-5, 5)).filter(lambda a: a != (0, 0))
radii = st.fractions(min_value=0, max_value=3, max_denominator=20).map(lambda f: Q(f.numerator, f.denominator))
offsets = st.fractions(min_value=-10, max_value=10, max_denominator=20).map(lambda f: Q(f.numerator, f.denominator))


@pytest.mark.parametrize("kind", [pytest.param("euclidean", marks=pytest.mark.slow), "max", "sum"])
@given(a=normals, b=offsets, r=radii, t=st.fractions(min_value=-10, max_value=10, max_denominator=10))
def test_halfspace_erosion_is_sound_and_tight(kind, a, b, r, t, exact):
    norm = Norm(kind, 2)
    g = a[0] * x + a[1] * y + b  # A = {g >= 0}
    erosion = erode(classify(g, XY), norm, XY, R)
    (c,) = [e.subs(R, r) for e in erosion.constraints]
    dual = norm.dual(a)
    # a point of the eroded boundary: g(p) = r |a|_*, moved along the face by t
    foot = sympy.Matrix(a) * (r * dual - b) / (a[0] ** 2 + a[1] ** 2)
    p = (foot[0] - t * a[1], foot[1] + t * a[0])
    assert exact.eq(c.subs(dict(zip(XY, p))), 0)
    # sound: every displacement of norm r from p (and from deeper points) stays in A
    for u in unit_directions(norm):
        for depth in (0, 1):
            q = (p[0] + depth * a[0] + r * u[0], p[1] + depth * a[1] + r * u[1])
            assert exact.le(0, g.subs(dict(zip(XY, q))))
    # tight: the maximiser of a.u over the unit ball, reversed, lands on the boundary of A
    if kind == "max":
        best = tuple(-sympy.sign(v) for v in a)
    elif kind == "sum":
        i = 0 if abs(a[0]) >= abs(a[1]) else 1
        best = tuple(-sympy.sign(a[i]) if k == i else 0 for k in range(2))
    else:
        best = tuple(-v / dual for v in a)
    assert exact.eq(norm.value(best), 1)
    touch = (p[0] + r * best[0], p[1] + r * best[1])
    assert exact.eq(g.subs(dict(zip(XY, touch))), 0)
    # and a point just outside the eroded set is not in it: the same move leaves A
    if r > 0:
        eps = Q(1, 10**6)
        out = (p[0] - eps * a[0] + r * best[0], p[1] - eps * a[1] + r * best[1])
        assert exact.lt(g.subs(dict(zip(XY, out))), 0)


# -- balls ---------------------------------------------------------------------------------------


@given(
    rho=st.integers(1, 12),
    r=radii,
    t=st.fractions(min_value=-3, max_value=3, max_denominator=9),
    cx=st.integers(-5, 5),
    cy=st.integers(-5, 5),
)
def test_euclidean_ball_erodes_to_the_concentric_ball(rho, r, t, cx, cy, exact):
    norm = Norm("euclidean", 2)
    g = rho**2 - (x - cx) ** 2 - (y - cy) ** 2
    erosion = erode(classify(g, XY), norm, XY, R)
    constraints = [e.subs(R, r) for e in erosion.constraints]
    d = rational_circle(Q(t.numerator, t.denominator))
    if r > rho:
        # nothing is left: some constraint is a false constant (correction E6)
        assert any(not c.free_symbols and c < 0 for c in constraints)
        return
    # a point of the eroded boundary, in a rational direction d from the centre
    p = (cx + (rho - r) * d[0], cy + (rho - r) * d[1])
    assert holds_all(constraints, p)
    for u in unit_directions(norm):
        q = (p[0] + r * u[0], p[1] + r * u[1])
        assert exact.le(0, g.subs(dict(zip(XY, q))))  # sound
    touch = (p[0] + r * d[0], p[1] + r * d[1])
    assert exact.eq(g.subs(dict(zip(XY, touch))), 0)  # tight
    beyond = (cx + (rho - r + Q(1, 10**6)) * d[0], cy + (rho - r + Q(1, 10**6)) * d[1])
    assert not holds_all(constraints, beyond)


@given(rho=st.integers(1, 6), r=radii, t=st.fractions(min_value=-3, max_value=3, max_denominator=9))
def test_ball_complement_erodes_to_the_grown_ball(rho, r, t, exact):
    norm = Norm("euclidean", 2)
    g = (x - 4) ** 2 + y**2 - rho**2  # outside the obstacle
    erosion = erode(classify(g, XY), norm, XY, R)
    constraints = [e.subs(R, r) for e in erosion.constraints]
    d = rational_circle(Q(t.numerator, t.denominator))
    p = (4 + (rho + r) * d[0], (rho + r) * d[1])  # on the eroded boundary
    assert holds_all(constraints, p)
    for u in unit_directions(norm):
        assert exact.le(0, g.subs({x: p[0] + r * u[0], y: p[1] + r * u[1]}))
    assert exact.eq(g.subs({x: p[0] - r * d[0], y: p[1] - r * d[1]}), 0)
    closer = (4 + (rho + r - Q(1, 10**6)) * d[0], (rho + r - Q(1, 10**6)) * d[1])
    assert not holds_all(constraints, closer)


def test_weighted_norm_ball_shrinks_in_its_own_norm(exact):
    w = sympy.ImmutableMatrix([[2, 0], [0, 1]])
    norm = Norm("weighted", 2, w)
    g = 4 - 2 * x**2 - y**2  # |(x, y)|_W <= 2
    erosion = erode(classify(g, XY), norm, XY, R)
    assert isinstance(erosion, Erosion)
    constraints = [e.subs(R, Q(1, 2)) for e in erosion.constraints]
    # eroded by 1/2: |p|_W <= 3/2; (0, 3/2) is on its boundary, (0, 3/2 + 1e-6) outside
    assert holds_all(constraints, (0, Q(3, 2)))
    assert not holds_all(constraints, (0, Q(3, 2) + Q(1, 10**6)))
    assert holds_all(constraints, (Q(3, 2) / sympy.sqrt(2), 0))


@pytest.mark.parametrize("kind", ["max", "sum"])
@given(
    rho=st.integers(2, 10),
    r=st.fractions(min_value=0, max_value=1, max_denominator=10),
    p=st.tuples(
        st.fractions(min_value=-8, max_value=8, max_denominator=4), st.fractions(min_value=-8, max_value=8, max_denominator=4)
    ),
)
def test_euclidean_ball_under_polyhedral_norms_keeps_every_vertex_inside(kind, rho, r, p, exact):
    norm = Norm(kind, 2)
    r = Q(r.numerator, r.denominator)
    p = tuple(Q(v.numerator, v.denominator) for v in p)
    g = rho**2 - x**2 - y**2
    erosion = erode(classify(g, XY), norm, XY, R)
    assert isinstance(erosion, Erosion) and "vertex" in erosion.method
    eroded = holds_all([e.subs(R, r) for e in erosion.constraints], p)
    # independent: the polyhedral ball B_r(p) is in the disk iff its farthest point is; the
    # farthest point of a polytope from the centre is a vertex, so test points of its boundary
    ball_inside = all(exact.le(sum((pc + r * uc) ** 2 for pc, uc in zip(p, u)), rho**2) for u in unit_directions(norm))
    assert eroded == ball_inside


@pytest.mark.parametrize(
    ("norm", "expr"),
    [
        (Norm("max", 2), 4 - 2 * x**2 - y**2),  # an ellipse under the max norm
        (Norm("max", 2), x**2 + y**2 - 4),  # a ball complement under the max norm
        (Norm("sum", 2), x**2 + y**2 - 4),
        (Norm("weighted", 2, sympy.ImmutableMatrix([[2, 0], [0, 1]])), 4 - x**2 - y**2),  # a disk, not the norm's ball
        (Norm("euclidean", 2), x**4 + y**4 - 1),
    ],
)
def test_no_exact_rule_is_not_exact(norm, expr):
    result = erode(classify(expr, XY), norm, XY, R)
    assert isinstance(result, NotExact)
    assert "SOS" in result.reason
