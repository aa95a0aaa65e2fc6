"""model.norms: dual norms, ball membership and spheres, checked against the definitions with
exact substitution (the formulas are ground once the vector is concrete)."""

from __future__ import annotations

from fractions import Fraction

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.model.norms import MAX_VERTEX_DIMENSION, Norm, is_positive_definite

Q = sympy.Rational
W = sympy.ImmutableMatrix([[2, 1], [1, 3]])  # symmetric positive definite
NORMS = [Norm("euclidean", 2), Norm("max", 2), Norm("sum", 2), Norm("weighted", 2, W)]
rationals = st.fractions(min_value=-20, max_value=20, max_denominator=50).map(lambda f: Q(f.numerator, f.denominator))


def reference(norm: Norm, v: tuple) -> sympy.Expr:
    """|v| from the definition, independently of Norm.value."""
    if norm.kind == "max":
        return max(abs(c) for c in v)
    if norm.kind == "sum":
        return sum(abs(c) for c in v)
    m = norm.matrix
    return sympy.sqrt(sum(m[i, j] * v[i] * v[j] for i in range(len(v)) for j in range(len(v))))


def truth(formula) -> bool:
    assert formula in (sympy.true, sympy.false), f"not ground: {formula}"
    return formula is sympy.true


@pytest.mark.parametrize(
    ("norm", "a", "dual"),
    [
        (Norm("max", 3), (3, -4, 1), 8),  # the dual of max is the sum norm
        (Norm("sum", 3), (3, -4, 1), 4),  # the dual of sum is the max norm
        (Norm("euclidean", 2), (3, -4), 5),
        (Norm("weighted", 2, sympy.ImmutableMatrix([[4, 0], [0, 1]])), (2, 3), sympy.sqrt(10)),  # sqrt(a' W^-1 a) = sqrt(1 + 9)
    ],
)
def test_dual_norm_values(norm, a, dual, exact):
    assert exact.eq(norm.dual(tuple(map(sympy.Integer, a))), dual)


@pytest.mark.parametrize("norm", NORMS, ids=lambda n: n.kind)
@given(a=st.tuples(rationals, rationals).filter(lambda a: any(a)), u=st.tuples(rationals, rationals))
def test_dual_norm_is_the_support_function_of_the_unit_ball(norm, a, u, exact):
    """a.u <= |a|_* |u| for every u, and equality is attained on the unit sphere."""
    dual = norm.dual(a)
    dot = sum(x * y for x, y in zip(a, u))
    assert exact.le(dot, dual * reference(norm, u))
    # the maximiser: sign pattern (max), the largest coordinate (sum), W^-1 a / |a|_* (quadratic)
    if norm.kind == "max":
        best = tuple(sympy.sign(x) for x in a)
    elif norm.kind == "sum":
        i = max(range(2), key=lambda k: abs(a[k]))
        best = tuple(sympy.sign(a[i]) if k == i else 0 for k in range(2))
    else:
        best = tuple(norm.matrix.inv() * sympy.Matrix(a) / dual)
    assert exact.eq(reference(norm, best), 1)
    assert exact.eq(sum(x * y for x, y in zip(a, best)), dual)


@pytest.mark.parametrize("norm", NORMS, ids=lambda n: n.kind)
@given(v=st.tuples(rationals, rationals), bound=rationals)
def test_within_is_the_closed_ball(norm, v, bound, exact):
    inside = truth(norm.within(v, bound))
    assert inside == exact.le(reference(norm, v), bound)


@pytest.mark.parametrize("norm", NORMS, ids=lambda n: n.kind)
@given(v=st.tuples(rationals, rationals), radius=rationals)
def test_on_sphere_is_the_sphere(norm, v, radius, exact):
    on = truth(sympy.simplify(norm.on_sphere(v, radius)))
    assert on == exact.eq(reference(norm, v), radius)


@pytest.mark.parametrize("norm", NORMS, ids=lambda n: n.kind)
def test_no_vector_has_a_negative_norm(norm):
    # (3, 4) has euclidean norm 5; no vector has norm -5, so neither formula may hold
    v = (Q(3), Q(4))
    r = reference(norm, v)
    assert not truth(norm.within(v, -r))
    assert not truth(sympy.simplify(norm.on_sphere(v, -r)))
    assert truth(sympy.simplify(norm.on_sphere(v, r)))
    assert truth(norm.within((0, 0), 0))


@pytest.mark.parametrize("norm", NORMS, ids=lambda n: n.kind)
def test_value_matches_the_definition(norm, exact):
    v = (Q(-3, 2), Q(5, 7))
    assert exact.eq(norm.value(v), reference(norm, v))


def test_unit_ball_vertices():
    corners = Norm("max", 2).unit_ball_vertices()
    assert sorted(corners) == [(-1, -1), (-1, 1), (1, -1), (1, 1)]
    assert sorted(Norm("sum", 2).unit_ball_vertices()) == [(-1, 0), (0, -1), (0, 1), (1, 0)]
    for norm in (Norm("max", 3), Norm("sum", 3)):
        for vertex in norm.unit_ball_vertices():
            assert reference(norm, vertex) == 1
    assert len(Norm("max", 3).unit_ball_vertices()) == 8
    assert Norm("euclidean", 2).unit_ball_vertices() is None
    assert Norm("max", MAX_VERTEX_DIMENSION + 1).unit_ball_vertices() is None


@pytest.mark.parametrize(
    ("matrix", "definite"),
    [
        ([[2, 0], [0, 1]], True),
        ([[2, 1], [1, 3]], True),
        ([[1, 2], [2, 1]], False),
        ([[0, 0], [0, 1]], False),
        ([[1, 0], [0, -1]], False),
        ([[Fraction(1, 3)]], True),
    ],
)
def test_positive_definite_by_sylvester(matrix, definite):
    m = sympy.ImmutableMatrix(
        [[sympy.Rational(x.numerator, x.denominator) if isinstance(x, Fraction) else x for x in row] for row in matrix]
    )
    assert is_positive_definite(m) is definite
    # cross-check with the eigenvalues (exact for 2x2 symmetric matrices)
    assert all(ev > 0 for ev in m.eigenvals()) is definite
