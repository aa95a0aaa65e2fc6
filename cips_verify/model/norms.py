"""Norms of the certificate space (Def 3.1(2)), one immutable type per kind.

Everything the pipeline asks of a norm is answered by the norm itself: membership in a closed
ball and its sphere, the exact value, the dual norm of a covector and the unit vectors that
attain it (the support function of the unit ball, which is how a halfspace erodes, Def 3.2),
the vertices of a polyhedral unit ball and of its dual ball (how a ball erodes under the max or
sum norm, and how a supremum of |g| becomes finitely many polynomials), the quotient norm on
some coordinates (a constraint's own drift, correction E5), the ball as an SOS claim records it,
a float evaluation for figures and hints, and its name for reports.

`Norm(kind, dimension, weights)` is the one constructor: it builds the kind's own type and
refuses a kind it does not know, so no question can fall through to the Euclidean answer.
"""

from __future__ import annotations

import itertools
import math
from abc import ABCMeta, abstractmethod
from dataclasses import dataclass, field
from fractions import Fraction
from typing import TYPE_CHECKING, Any, ClassVar

import sympy

from ..spec.types import NormSpec
from .logic import conjunction, disjunction

if TYPE_CHECKING:
    import numpy as np

MAX_VERTEX_DIMENSION = 10  # 2^10 corners for the max-norm unit ball is still a small formula
UNIT_SIGNS = (-1, 1)  # the order of the unit balls' vertices, and so of their erosion's constraints
DUAL_SIGNS = (1, -1)  # the dual balls': the order in which a supremum's witness is searched

Vector = tuple[sympy.Expr, ...]
Vertex = tuple[int, ...]
RationalMatrix = tuple[tuple[Fraction, ...], ...]


class _OneConstructor(ABCMeta):
    """Calling the abstract `Norm` builds the concrete type of the kind named (`Norm("max", 2)`
    is a `Max`), so code that names a kind by its string, as the spec and SOS claims do, goes
    through the one constructor that refuses an unknown kind."""

    def __call__(cls, *args: Any, **kwargs: Any) -> Any:
        if cls is Norm:
            return _of_kind(*args, **kwargs)
        return super().__call__(*args, **kwargs)


@dataclass(frozen=True, slots=True)
class Norm(metaclass=_OneConstructor):
    """A norm on R^n. `kind` is its name in specs, reports and certificates (read-only)."""

    dimension: int
    kind: ClassVar[str]
    is_quadratic: ClassVar[bool] = False  # |x|^2 = x' M x for the matrix `matrix`

    @staticmethod
    def from_spec(spec: NormSpec, dimension: int) -> Norm:
        weights = (
            None
            if spec.weights is None
            else sympy.ImmutableMatrix([[sympy.Rational(v.numerator, v.denominator) for v in row] for row in spec.weights])
        )
        return _of_kind(spec.kind, dimension, weights)  # what `Norm(...)` calls, typed as the Norm it returns

    @abstractmethod
    def within(self, vector: Vector, bound: sympy.Expr) -> sympy.Boolean:
        """The closed condition |vector| <= bound, as a formula without sqrt."""

    @abstractmethod
    def on_sphere(self, vector: Vector, radius: sympy.Expr) -> sympy.Boolean:
        """|vector| == radius: used to ask the solver for the clearest counterexamples."""

    @abstractmethod
    def value(self, vector: Vector) -> sympy.Expr:
        """|vector| as an exact expression (sqrt for quadratic norms)."""

    @abstractmethod
    def dual(self, normal: Vector) -> sympy.Expr:
        """The dual norm |a|_* = max over |u| <= 1 of a.u (how far a halfspace's face moves)."""

    @abstractmethod
    def dual_points(self, normal: Vector) -> tuple[Vector, ...]:
        """Unit vectors u (|u| = 1) with a.u = |a|_*, for a != 0 (Hölder's equality case): the
        one maximiser W^-1 a / |a|_* of a quadratic norm, sign(a) for max, and sign(a_j) e_j at
        each largest |a_j| for sum (first the lowest j)."""

    def dual_point(self, normal: Vector) -> Vector:
        """One u with |u| = 1 and a.u = |a|_*: the direction that moves a.x fastest."""
        return self.dual_points(normal)[0]

    def unit_ball_vertices(self) -> tuple[Vertex, ...] | None:
        """Vertices of the unit ball when it is a polytope small enough to enumerate, else None."""
        return None

    def dual_ball_vertices(self) -> tuple[Vertex, ...] | None:
        """Vertices v of the dual unit ball when they are integer vectors, so that
        |g| = max over them of v.g for every g (and a supremum of |g| is one of v.g); else None."""
        return None

    @abstractmethod
    def quotient(self, read: tuple[int, ...]) -> Norm:
        """|v|_S = min{|u| : u agrees with v on the coordinates S = read} (correction E5)."""

    def linear_epigraph(self) -> tuple[int, ...] | None:
        """For a polyhedral norm, the tuple e with |z| = min sum_j t_j over |z_i| <= t_(e[i])
        (one bound for every coordinate, or one per coordinate): its distances are linear
        programs. None for a quadratic norm."""
        return None

    def rational_matrix(self) -> RationalMatrix | None:
        """The quadratic form's matrix in exact Fractions; None for a polyhedral norm or when an
        entry is irrational (no exact identity certificate then)."""
        return None

    def sos_weights(self) -> RationalMatrix | None:
        """The weights an SOS claim records beside the kind (only a weighted norm has any: the
        exact checker derives the other balls' premises from the kind alone)."""
        return None

    def is_definite(self) -> bool:
        """Whether this really is a norm (Def 3.1(2)): only a weight matrix can fail."""
        return True

    @abstractmethod
    def cube_bound(self) -> int:
        """An integer d >= |c| for every c with every |c_i| <= 1."""

    @staticmethod
    @abstractmethod
    def numeric(vectors: np.ndarray, matrix: np.ndarray | None = None) -> np.ndarray:
        """|v| in floats, the coordinates along axis 0 (one vector or a stack of them), for
        figures and numeric hints only, never a proof; `matrix` is a quadratic norm's form (None:
        the identity). Static, so a hint that knows the kind and a float matrix can ask it."""

    def magnitudes(self, vectors: Any) -> np.ndarray:
        """`numeric` with this norm's own matrix."""
        import numpy as np

        return self.numeric(np.asarray(vectors, dtype=float), None)

    def describe(self) -> str:
        """Its name for reports (a weighted norm's with its matrix)."""
        return self.kind


@dataclass(frozen=True, slots=True)
class Quadratic(Norm):
    """|x| = sqrt(x' M x) for a symmetric positive definite M."""

    is_quadratic: ClassVar[bool] = True

    @property
    @abstractmethod
    def matrix(self) -> sympy.ImmutableMatrix:
        """The quadratic form whose balls are this norm's balls."""

    def quadratic(self, vector: Vector) -> sympy.Expr:
        """v' M v (the squared norm). A diagonal M keeps the squares unexpanded, so
        '(x - 4)**2 + y**2' reads as written."""
        m = self.matrix
        if m.is_diagonal():
            return sympy.Add(*[m[i, i] * v**2 for i, v in enumerate(vector)])
        v = sympy.Matrix(vector)
        return sympy.expand((v.T * m * v)[0, 0])

    def within(self, vector: Vector, bound: sympy.Expr) -> sympy.Boolean:
        return conjunction(bound >= 0, self.quadratic(vector) <= bound**2)

    def on_sphere(self, vector: Vector, radius: sympy.Expr) -> sympy.Boolean:
        return conjunction(radius >= 0, sympy.Eq(self.quadratic(vector), radius**2))

    def value(self, vector: Vector) -> sympy.Expr:
        return sympy.sqrt(self.quadratic(vector))

    @property
    @abstractmethod
    def inverse(self) -> sympy.ImmutableMatrix:
        """M^-1, the dual norm's form: asked once per normal, so never inverted per call (for speed)."""

    def dual(self, normal: Vector) -> sympy.Expr:
        a = sympy.Matrix(normal)
        return sympy.sqrt((a.T * self.inverse * a)[0, 0])

    def dual_points(self, normal: Vector) -> tuple[Vector, ...]:
        return (tuple(self.inverse * sympy.Matrix(normal) / self.dual(normal)),)

    def quotient(self, read: tuple[int, ...]) -> Norm:
        """The form ((M^-1)_SS)^-1: the minimum of u' M u over the u that agree with v on S."""
        if len(read) == self.dimension:
            return self
        inverse = self.inverse.extract(list(read), list(read))
        return Weighted(len(read), sympy.ImmutableMatrix(inverse.inv()))

    def rational_matrix(self) -> RationalMatrix | None:
        entries = self.matrix.tolist()
        if not all(v.is_Rational for row in entries for v in row):
            return None
        return tuple(tuple(Fraction(int(v.p), int(v.q)) for v in row) for row in entries)

    @staticmethod
    def numeric(vectors: np.ndarray, matrix: np.ndarray | None = None) -> np.ndarray:
        import numpy as np

        m = np.eye(len(vectors)) if matrix is None else matrix
        return np.sqrt(np.maximum(np.einsum("i...,ij,j...->...", vectors, m, vectors), 0.0))

    def magnitudes(self, vectors: Any) -> np.ndarray:
        import numpy as np

        m = np.array(self.matrix.evalf(20).tolist(), dtype=float)
        return self.numeric(np.asarray(vectors, dtype=float), m)


@dataclass(frozen=True, slots=True)
class Euclidean(Quadratic):
    """|x| = sqrt(x . x): its own dual."""

    kind: ClassVar[str] = "euclidean"

    @property
    def matrix(self) -> sympy.ImmutableMatrix:
        return sympy.ImmutableMatrix(sympy.eye(self.dimension))

    @property
    def inverse(self) -> sympy.ImmutableMatrix:
        return self.matrix

    def dual(self, normal: Vector) -> sympy.Expr:
        return sympy.sqrt(sympy.Add(*[a * a for a in normal]))  # (a' I a) without building I

    def dual_ball_vertices(self) -> tuple[Vertex, ...] | None:
        return _cross(1, DUAL_SIGNS) if self.dimension == 1 else None  # on a line the ball is [-1, 1]

    def quotient(self, read: tuple[int, ...]) -> Norm:
        return self if len(read) == self.dimension else Euclidean(len(read))

    def cube_bound(self) -> int:
        root = math.isqrt(self.dimension)
        return root + (0 if root * root == self.dimension else 1)  # ceil(sqrt(n)) = |(1, ..., 1)|


@dataclass(frozen=True, slots=True)
class Weighted(Quadratic):
    """|x|_W = sqrt(x' W x); `is_definite` says whether W makes it a norm (`wellformed.space`)."""

    weights: sympy.ImmutableMatrix
    _inverse: sympy.ImmutableMatrix | None = field(default=None, init=False, repr=False, compare=False)
    kind: ClassVar[str] = "weighted"

    def __post_init__(self) -> None:
        if self.weights.shape != (self.dimension, self.dimension):
            raise ValueError(
                f"a weighted norm on R^{self.dimension} needs a {self.dimension} x {self.dimension} "
                f"matrix, not {self.weights.shape[0]} x {self.weights.shape[1]}"
            )

    @property
    def matrix(self) -> sympy.ImmutableMatrix:
        return self.weights

    @property
    def inverse(self) -> sympy.ImmutableMatrix:
        """W^-1, computed on first use (W may be singular: `wellformed.space` refuses it first)
        and kept on the frozen instance."""
        if self._inverse is None:
            object.__setattr__(self, "_inverse", sympy.ImmutableMatrix(self.weights.inv()))
        return self._inverse

    def sos_weights(self) -> RationalMatrix | None:
        return self.rational_matrix()

    def is_definite(self) -> bool:
        return is_positive_definite(self.weights)

    def cube_bound(self) -> int:
        biggest = max(abs(v) for v in self.weights)  # |c|^2 <= n^2 max|W_ij| when every |c_i| <= 1
        return self.dimension * int(sympy.ceiling(sympy.sqrt(biggest)))

    def describe(self) -> str:
        return f"weighted euclidean, W = {[list(map(str, row)) for row in self.weights.tolist()]}"


@dataclass(frozen=True, slots=True)
class Max(Norm):
    """|x| = max |x_i|: the unit ball is the cube, its dual the sum norm."""

    kind: ClassVar[str] = "max"

    def within(self, vector: Vector, bound: sympy.Expr) -> sympy.Boolean:
        return conjunction(*[conjunction(c <= bound, -bound <= c) for c in vector])

    def on_sphere(self, vector: Vector, radius: sympy.Expr) -> sympy.Boolean:
        return conjunction(self.within(vector, radius), disjunction(*[sympy.Eq(sympy.Abs(c), radius) for c in vector]))

    def value(self, vector: Vector) -> sympy.Expr:
        return sympy.Max(*[sympy.Abs(c) for c in vector])

    def dual(self, normal: Vector) -> sympy.Expr:
        return sympy.Add(*[sympy.Abs(a) for a in normal])

    def dual_points(self, normal: Vector) -> tuple[Vector, ...]:
        return (tuple(sympy.sign(a) for a in normal),)

    def unit_ball_vertices(self) -> tuple[Vertex, ...] | None:
        return _corners(self.dimension, UNIT_SIGNS) if self.dimension <= MAX_VERTEX_DIMENSION else None

    def dual_ball_vertices(self) -> tuple[Vertex, ...] | None:
        return _cross(self.dimension, DUAL_SIGNS)

    def quotient(self, read: tuple[int, ...]) -> Norm:
        return self if len(read) == self.dimension else Max(len(read))

    def linear_epigraph(self) -> tuple[int, ...] | None:
        return (0,) * self.dimension

    def cube_bound(self) -> int:
        return 1

    @staticmethod
    def numeric(vectors: np.ndarray, matrix: np.ndarray | None = None) -> np.ndarray:
        import numpy as np

        return np.max(np.abs(vectors), axis=0)


@dataclass(frozen=True, slots=True)
class Sum(Norm):
    """|x| = sum |x_i|: the unit ball is the cross-polytope, its dual the max norm."""

    kind: ClassVar[str] = "sum"

    def within(self, vector: Vector, bound: sympy.Expr) -> sympy.Boolean:
        return self.value(vector) <= bound

    def on_sphere(self, vector: Vector, radius: sympy.Expr) -> sympy.Boolean:
        return sympy.Eq(self.value(vector), radius)

    def value(self, vector: Vector) -> sympy.Expr:
        return sympy.Add(*[sympy.Abs(c) for c in vector])

    def dual(self, normal: Vector) -> sympy.Expr:
        return sympy.Max(*[sympy.Abs(a) for a in normal])

    def dual_points(self, normal: Vector) -> tuple[Vector, ...]:
        top = max(abs(a) for a in normal)
        n = len(normal)
        return tuple(
            tuple(sympy.sign(normal[i]) if j == i else sympy.Integer(0) for j in range(n))
            for i in range(n)
            if abs(normal[i]) == top
        )

    def unit_ball_vertices(self) -> tuple[Vertex, ...] | None:
        return _cross(self.dimension, UNIT_SIGNS)

    def dual_ball_vertices(self) -> tuple[Vertex, ...] | None:
        return _corners(self.dimension, DUAL_SIGNS)

    def quotient(self, read: tuple[int, ...]) -> Norm:
        return self if len(read) == self.dimension else Sum(len(read))

    def linear_epigraph(self) -> tuple[int, ...] | None:
        return tuple(range(self.dimension))

    def cube_bound(self) -> int:
        return self.dimension

    @staticmethod
    def numeric(vectors: np.ndarray, matrix: np.ndarray | None = None) -> np.ndarray:
        import numpy as np

        return np.sum(np.abs(vectors), axis=0)


KINDS: dict[str, type[Norm]] = {t.kind: t for t in (Euclidean, Max, Sum, Weighted)}


def norm_type(kind: str) -> type[Norm]:
    """The type of the norm named `kind`; an unknown name is refused, never read as Euclidean."""
    found = KINDS.get(kind)
    if found is None:
        raise ValueError(f"unknown norm kind {kind!r}: the norms are {', '.join(sorted(KINDS))}")
    return found


def _of_kind(kind: str, dimension: int, weights: sympy.ImmutableMatrix | None = None) -> Norm:
    """`Norm(kind, dimension, weights)`: weights exactly when the kind is weighted."""
    made = norm_type(kind)
    if made is Weighted:
        if weights is None:
            raise ValueError("a weighted norm needs its weight matrix")
        return Weighted(dimension, sympy.ImmutableMatrix(weights))
    if weights is not None:
        raise ValueError(f"the {kind} norm takes no weights")
    return made(dimension)


def _corners(n: int, signs: tuple[int, int]) -> tuple[Vertex, ...]:
    """The 2^n vertices of the cube [-1, 1]^n."""
    return tuple(itertools.product(signs, repeat=n))


def _cross(n: int, signs: tuple[int, int]) -> tuple[Vertex, ...]:
    """The 2n vertices +-e_i of the cross-polytope."""
    return tuple(tuple(sign if j == i else 0 for j in range(n)) for i in range(n) for sign in signs)


def is_positive_definite(matrix: sympy.ImmutableMatrix) -> bool:
    """Exact test by Sylvester's criterion: every leading principal minor is positive."""
    n = matrix.shape[0]
    return all(matrix[:k, :k].det() > 0 for k in range(1, n + 1))
