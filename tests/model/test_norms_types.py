"""model.norms as one type per kind: an unknown kind is refused, and each kind's answers (ball,
dual norm and its maximisers, vertices, quotient, linear epigraph, bounds, floats) agree with
exact arithmetic on hypothesis-drawn rational vectors (Def 3.1(2), Def 3.2, correction E5)."""

from __future__ import annotations

import itertools
from dataclasses import FrozenInstanceError
from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.model.norms import KINDS, Euclidean, Max, Norm, Sum, Weighted, norm_type
from cips_verify.spec.types import NormSpec

Q = sympy.Rational
rationals = st.fractions(min_value=-6, max_value=6, max_denominator=12).map(lambda f: Q(f.numerator, f.denominator))


@st.composite
def norms(draw) -> Norm:
    """Any kind in 1 to 3 dimensions; a weighted norm's W = L L' + I for a drawn rational L,
    non-zero below its diagonal so that every pair of coordinates is coupled."""
    kind = draw(st.sampled_from(sorted(KINDS)))
    n = draw(st.integers(1, 3))
    if kind != "weighted":
        return Norm(kind, n)
    lower = sympy.Matrix(n, n, lambda i, j: draw(rationals.filter(bool) if j < i else rationals) if j <= i else 0)
    return Norm(kind, n, sympy.ImmutableMatrix(lower * lower.T + sympy.eye(n)))


def vectors(n: int, nonzero: bool = False):
    out = st.tuples(*[rationals] * n)
    return out.filter(any) if nonzero else out


def dot(a, u) -> sympy.Expr:
    return sympy.Add(*[x * y for x, y in zip(a, u)])


def truth(formula) -> bool:
    formula = sympy.simplify(formula)
    assert formula in (sympy.true, sympy.false), f"not ground: {formula}"
    return formula is sympy.true


@pytest.mark.parametrize("kind", ["l3", "Max", "", "manhattan"])
def test_an_unknown_kind_is_refused_not_read_as_euclidean(kind):
    with pytest.raises(ValueError, match="unknown norm kind") as refused:
        Norm(kind, 2)
    assert "euclidean, max, sum, weighted" in str(refused.value)
    with pytest.raises(ValueError, match="unknown norm kind"):
        norm_type(kind)
    with pytest.raises(ValueError, match="unknown norm kind"):
        Norm.from_spec(NormSpec(kind), 2)  # type: ignore[arg-type]


def test_weights_are_given_exactly_when_the_kind_is_weighted():
    w = sympy.ImmutableMatrix([[2, 0], [0, 1]])
    with pytest.raises(ValueError, match="needs its weight matrix"):
        Norm("weighted", 2)
    for kind in ("euclidean", "max", "sum"):
        with pytest.raises(ValueError, match="takes no weights"):
            Norm(kind, 2, w)
    with pytest.raises(ValueError, match="3 x 3"):
        Norm("weighted", 3, w)


@pytest.mark.parametrize(("kind", "made"), [("euclidean", Euclidean), ("max", Max), ("sum", Sum)])
def test_the_constructor_builds_the_kinds_own_immutable_type(kind, made):
    norm = Norm(kind, 2)
    assert type(norm) is made and norm.kind == kind and norm == made(2)
    with pytest.raises((FrozenInstanceError, AttributeError, TypeError)):
        norm.kind = "euclidean"  # type: ignore[misc]
    spec = Norm.from_spec(NormSpec("weighted", ((Fraction(2), Fraction(1)), (Fraction(1), Fraction(3)))), 2)
    assert type(spec) is Weighted and spec.matrix == sympy.ImmutableMatrix([[2, 1], [1, 3]])


@given(data=st.data(), norm=norms())
def test_hoelder_with_equality_at_the_dual_points(data, norm, exact):
    """|a.u| <= |a|_* |u| for every u, attained at each dual point (|u| = 1, a.u = |a|_*)."""
    a = data.draw(vectors(norm.dimension, nonzero=True))
    u = data.draw(vectors(norm.dimension))
    dual = norm.dual(a)
    assert exact.le(abs(dot(a, u)), dual * norm.value(u))
    points = norm.dual_points(a)
    assert points and points[0] == norm.dual_point(a)
    for best in points:
        assert exact.eq(norm.value(best), 1)
        assert exact.eq(dot(a, best), dual)


@given(data=st.data(), norm=norms())
def test_within_and_on_sphere_are_the_closed_ball_and_its_sphere(data, norm, exact):
    u = data.draw(vectors(norm.dimension))
    bound = data.draw(rationals)
    size = norm.value(u)
    assert truth(norm.within(u, bound)) == exact.le(size, bound)
    assert truth(norm.within(u, size))
    assert truth(norm.on_sphere(u, size))
    assert truth(norm.on_sphere(u, bound)) == exact.eq(size, bound)


@given(data=st.data(), norm=norms())
def test_unit_ball_vertices_have_norm_one_and_attain_the_dual_norm(data, norm, exact):
    vertices = norm.unit_ball_vertices()
    if vertices is None:
        assert norm.is_quadratic  # only the polytopes have vertices
        return
    assert len(set(vertices)) == len(vertices)
    a = data.draw(vectors(norm.dimension, nonzero=True))
    for vertex in vertices:
        assert norm.value(vertex) == 1
    assert max(dot(a, v) for v in vertices) == norm.dual(a)  # a linear function peaks at a vertex


@given(data=st.data(), norm=norms())
def test_the_dual_ball_vertices_give_the_norm_as_a_maximum(data, norm):
    """|g| = max over the dual ball's vertices v of v.g: how a supremum of |g| becomes polynomials."""
    vertices = norm.dual_ball_vertices()
    if vertices is None:
        assert norm.is_quadratic and not (isinstance(norm, Euclidean) and norm.dimension == 1)
        return
    g = data.draw(vectors(norm.dimension))
    assert max(dot(v, g) for v in vertices) == norm.value(g)
    for v in vertices:
        assert norm.dual(v) == 1


@given(data=st.data(), norm=norms())
def test_the_linear_epigraph_is_the_norm(data, norm):
    epigraph = norm.linear_epigraph()
    if epigraph is None:
        assert norm.is_quadratic
        return
    z = data.draw(vectors(norm.dimension))
    groups = {j: max(abs(z[i]) for i in range(len(z)) if epigraph[i] == j) for j in set(epigraph)}
    assert sum(groups.values()) == norm.value(z)


@given(data=st.data(), norm=norms())
def test_the_quotient_is_the_smallest_extension(data, norm, exact):
    """|v|_S <= |u| for every u agreeing with v on S, with equality at the minimiser (E5)."""
    n = norm.dimension
    read = tuple(sorted(data.draw(st.sets(st.integers(0, n - 1), min_size=1, max_size=max(1, n - 1)))))
    u = data.draw(vectors(norm.dimension))
    part = tuple(u[i] for i in read)
    quotient = norm.quotient(read)
    assert quotient.dimension == len(read)
    assert exact.le(quotient.value(part), norm.value(u))
    if norm.is_quadratic:  # the minimiser W^-1 P' ((W^-1)_SS)^-1 v
        inverse = norm.matrix.inv()
        best = inverse[:, list(read)] * inverse.extract(list(read), list(read)).inv() * sympy.Matrix(part)
        assert tuple(best[i] for i in read) == part
        assert exact.eq(quotient.value(part), norm.value(tuple(best)))
    else:  # the other coordinates 0
        zeros = tuple(u[i] if i in read else 0 for i in range(norm.dimension))
        assert quotient.value(part) == norm.value(zeros)


def test_the_quotient_of_a_coupled_weighted_norm():
    """|v|_{x} under W = [[2, 1], [1, 3]] is min over y of 2x^2 + 2xy + 3y^2 = 5x^2/3 (y = -x/3)."""
    norm = Norm("weighted", 2, sympy.ImmutableMatrix([[2, 1], [1, 3]]))
    assert norm.quotient((0,)) == Weighted(1, sympy.ImmutableMatrix([[Q(5, 3)]]))
    assert norm.quotient((0, 1)) is norm
    assert norm.quotient((1,)).value((Q(1),)) == sympy.sqrt(Q(5, 2))
    assert Norm("euclidean", 3).quotient((0, 2)) == Euclidean(2) and Norm("sum", 3).quotient((1,)) == Sum(1)


@given(norm=norms())
def test_the_cube_bound_bounds_every_corner(norm, exact):
    """A norm is convex, so its largest value on the cube [-1, 1]^n is at a corner."""
    bound = norm.cube_bound()
    assert isinstance(bound, int) and bound >= 1
    for corner in itertools.product((-1, 1), repeat=norm.dimension):
        assert exact.le(norm.value(corner), bound)


@given(data=st.data(), norm=norms())
def test_floats_agree_with_the_exact_value(data, norm):
    u = data.draw(vectors(norm.dimension))
    assert float(norm.magnitudes(u)) == pytest.approx(float(norm.value(u)), rel=1e-12, abs=1e-12)
    matrix = np.array(norm.matrix.tolist(), dtype=float) if norm.is_quadratic else None
    assert float(norm_type(norm.kind).numeric(np.array(u, dtype=float), matrix)) == pytest.approx(
        float(norm.value(u)), rel=1e-12, abs=1e-12
    )


@given(norm=norms())
def test_only_a_weighted_norm_records_weights_in_an_sos_claim(norm):
    weights = norm.sos_weights()
    if isinstance(norm, Weighted):
        assert weights == norm.rational_matrix()
        assert sympy.ImmutableMatrix([[Q(v.numerator, v.denominator) for v in row] for row in weights]) == norm.matrix
        assert norm.is_definite()  # L L' + I
    else:
        assert weights is None
        assert (norm.rational_matrix() is None) == (not norm.is_quadratic)


def test_an_indefinite_weight_matrix_is_not_a_norm():
    assert not Norm("weighted", 2, sympy.ImmutableMatrix([[1, 2], [2, 1]])).is_definite()
    assert (
        Norm("weighted", 2, sympy.ImmutableMatrix([[2, 1], [1, 3]])).describe()
        == "weighted euclidean, W = [['2', '1'], ['1', '3']]"
    )
    assert [Norm(k, 2).describe() for k in ("euclidean", "max", "sum")] == ["euclidean", "max", "sum"]


@given(norms())
def test_a_quadratic_norms_kept_inverse_is_its_forms_inverse_and_changes_nothing_else(norm):
    """The inverse form is kept on the frozen norm (never inverted per call); it is
    W^-1 exactly, and a norm that has computed it is still equal to, and hashes like, a fresh one."""
    if not norm.is_quadratic:
        return
    fresh = Norm(norm.kind, norm.dimension, norm.matrix if norm.kind == "weighted" else None)
    assert norm.inverse == norm.matrix.inv()
    assert norm == fresh and hash(norm) == hash(fresh) and repr(norm) == repr(fresh)
