"""Norms of the certificate space, as exact sympy formulas.

Everything the obligations need from a norm lives here: membership in a closed ball, the dual
norm (the support function of the unit ball, which is how a halfspace erodes), and the
vertices of polyhedral unit balls (how a Euclidean ball erodes under the max or sum norm).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import sympy

from ..spec.types import NormSpec

MAX_VERTEX_DIMENSION = 10  # 2^10 corners for the max-norm unit ball is still a small formula


@dataclass(frozen=True, slots=True)
class Norm:
    """A norm on R^n: euclidean, max, sum, or weighted euclidean |x|_W = sqrt(x' W x)."""

    kind: str
    dimension: int
    weights: sympy.ImmutableMatrix | None = None

    @staticmethod
    def from_spec(spec: NormSpec, dimension: int) -> "Norm":
        weights = None
        if spec.kind == "weighted" and spec.weights is not None:
            weights = sympy.ImmutableMatrix(
                [[sympy.Rational(v.numerator, v.denominator) for v in row] for row in spec.weights]
            )
        return Norm(spec.kind, dimension, weights)

    @property
    def matrix(self) -> sympy.ImmutableMatrix:
        """The quadratic form whose balls are this norm's balls (identity for euclidean)."""
        if self.kind == "weighted" and self.weights is not None:
            return self.weights
        return sympy.ImmutableMatrix(sympy.eye(self.dimension))

    @property
    def is_quadratic(self) -> bool:
        return self.kind in ("euclidean", "weighted")

    def quadratic(self, vector: tuple[sympy.Expr, ...]) -> sympy.Expr:
        """v' M v for the norm's matrix M (the squared norm, for quadratic norms).

        A diagonal M keeps the squares unexpanded, so '(x - 4)**2 + y**2' reads as written.
        """
        m = self.matrix
        if m.is_diagonal():
            return sympy.Add(*[m[i, i] * v**2 for i, v in enumerate(vector)])
        v = sympy.Matrix(vector)
        return sympy.expand((v.T * m * v)[0, 0])

    def within(self, vector: tuple[sympy.Expr, ...], bound: sympy.Expr) -> sympy.Boolean:
        """The closed condition |vector| <= bound, as a formula without sqrt."""
        if self.kind == "max":
            return sympy.And(*[sympy.And(c <= bound, -bound <= c) for c in vector])
        if self.kind == "sum":
            return sympy.Add(*[sympy.Abs(c) for c in vector]) <= bound
        return sympy.And(bound >= 0, self.quadratic(vector) <= bound**2)

    def on_sphere(self, vector: tuple[sympy.Expr, ...], radius: sympy.Expr) -> sympy.Boolean:
        """|vector| == radius: used to ask the solver for the clearest counterexamples."""
        if self.kind == "max":
            return sympy.And(
                self.within(vector, radius),
                sympy.Or(*[sympy.Eq(sympy.Abs(c), radius) for c in vector]),
            )
        if self.kind == "sum":
            return sympy.Eq(sympy.Add(*[sympy.Abs(c) for c in vector]), radius)
        return sympy.And(radius >= 0, sympy.Eq(self.quadratic(vector), radius**2))

    def value(self, vector: tuple[sympy.Expr, ...]) -> sympy.Expr:
        """|vector| as an exact expression (sqrt for quadratic norms)."""
        if self.kind == "max":
            return sympy.Max(*[sympy.Abs(c) for c in vector])
        if self.kind == "sum":
            return sympy.Add(*[sympy.Abs(c) for c in vector])
        return sympy.sqrt(self.quadratic(vector))

    def dual(self, normal: tuple[sympy.Expr, ...]) -> sympy.Expr:
        """The dual norm |a|_* = max over |u| <= 1 of a.u (how far a halfspace's face moves)."""
        if self.kind == "max":
            return sympy.Add(*[sympy.Abs(a) for a in normal])
        if self.kind == "sum":
            return sympy.Max(*[sympy.Abs(a) for a in normal])
        a = sympy.Matrix(normal)
        inverse = self.matrix.inv()
        return sympy.sqrt((a.T * inverse * a)[0, 0])

    def unit_ball_vertices(self) -> tuple[tuple[int, ...], ...] | None:
        """Vertices of the unit ball when it is a polytope (max: corners, sum: +-e_i)."""
        n = self.dimension
        if self.kind == "max" and n <= MAX_VERTEX_DIMENSION:
            return tuple(itertools.product((-1, 1), repeat=n))
        if self.kind == "sum":
            vertices = []
            for i in range(n):
                for sign in (-1, 1):
                    vertices.append(tuple(sign if j == i else 0 for j in range(n)))
            return tuple(vertices)
        return None

    def describe(self) -> str:
        if self.kind == "weighted":
            return f"weighted euclidean, W = {[list(map(str, row)) for row in self.matrix.tolist()]}"
        return self.kind


def is_positive_definite(matrix: sympy.ImmutableMatrix) -> bool:
    """Exact test by Sylvester's criterion: every leading principal minor is positive."""
    n = matrix.shape[0]
    return all(matrix[:k, :k].det() > 0 for k in range(1, n + 1))
