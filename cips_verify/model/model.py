"""The model: the spec turned into exact sympy objects the obligations reason about.

One `Piece` per admissible constraint carries its shape, its own drift modulus (the global one
unless the entry has its own, correction E5) and its exact erosion with a symbolic radius `R`.
The robust region is the conjunction of the pieces' erosions at r_i = w_i(dt + L_reg)
(correction E1); intersections erode constraint by constraint, exactly (correction E7).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy

from ..foundation.numbers import CACHED
from ..spec.types import Constraint, Drift, Spec
from .erosion import Erosion, NotExact
from .logic import conjunction
from .norms import Norm
from .shapes import Shape

R = sympy.Symbol("r", real=True)  # the symbolic erosion radius


def _open(e: sympy.Expr) -> bool:
    """Does `e` take both signs on the reals for a reason sympy's assumptions see at once?

    True when some real symbol without a sign assumption occurs in `e` in one term only,
    linearly, with a non-zero number as its coefficient (every halfspace, shifted or not). An
    evaluating comparison of such an `e` with 0 cannot be decided, so sympy returns the
    unevaluated comparison itself: building it unevaluated gives the same object without the
    assumptions walk, which was most of a polygon's `check` (for speed).
    """
    terms = e.as_coefficients_dict()
    for term in terms:
        if (
            term.is_Symbol
            and term.is_extended_real
            and term.is_extended_positive is None
            and term.is_extended_negative is None
            and not any(term in other.free_symbols for other in terms if other is not term)
        ):
            return True
    return False


def at_least(e: sympy.Expr) -> sympy.Boolean:
    """`e >= 0`, the same object as sympy's evaluating comparison, built cheaply when `_open`."""
    return sympy.GreaterThan(e, 0, evaluate=False) if _open(e) else e >= 0


def above(e: sympy.Expr) -> sympy.Boolean:
    """`e > 0`, the same object as sympy's evaluating comparison, built cheaply when `_open`."""
    return sympy.StrictGreaterThan(e, 0, evaluate=False) if _open(e) else e > 0


def at_most(e: sympy.Expr) -> sympy.Boolean:
    """`e <= 0`, the same object as sympy's evaluating comparison, built cheaply when `_open`."""
    return sympy.LessThan(e, 0, evaluate=False) if _open(e) else e <= 0


def below(e: sympy.Expr) -> sympy.Boolean:
    """`e < 0`, the same object as sympy's evaluating comparison, built cheaply when `_open`."""
    return sympy.StrictLessThan(e, 0, evaluate=False) if _open(e) else e < 0


@dataclass(frozen=True, slots=True)
class Piece:
    """One admissible constraint `expr >= 0` with everything needed to erode and bound it."""

    index: int
    constraint: Constraint
    shape: Shape
    drift: Drift
    erosion: Erosion | NotExact  # in the symbolic radius R

    @property
    def expr(self) -> sympy.Expr:
        return self.constraint.expr

    def modulus(self, elapsed: sympy.Expr) -> sympy.Expr:
        """w_i(elapsed), exact."""
        from ..spec.types import H

        return self.drift.modulus.subs(H, elapsed)

    def eroded(self, radius: sympy.Expr) -> tuple[sympy.Expr, ...] | None:
        """The eroded constraints at a concrete radius, or None without an exact rule."""
        if isinstance(self.erosion, NotExact):
            return None
        return _at_radius(self.erosion.constraints, radius)

    def eroded_exactly(self, radius: sympy.Expr) -> tuple[sympy.Expr, ...]:
        """`eroded` where the caller has established that the piece has an exact rule; for one
        without it raises (a bug of the caller, never a quietly empty erosion)."""
        if isinstance(self.erosion, NotExact):
            raise ValueError(f"admissible[{self.index}] '{self.constraint.text}' has no exact erosion rule")
        return _at_radius(self.erosion.constraints, radius)


@functools.lru_cache(maxsize=CACHED)
def _at_radius(constraints: tuple[sympy.Expr, ...], radius: sympy.Expr) -> tuple[sympy.Expr, ...]:
    """An erosion at one radius, made once: the obligations and the quantities ask each
    piece's erosion at r_i again and again (a tenth of a 1024-facet polygon's check)."""
    return tuple(e.xreplace({R: radius}) for e in constraints)


@dataclass(frozen=True, slots=True)
class Model:
    spec: Spec
    symbols: tuple[sympy.Symbol, ...]
    norm: Norm
    domain: tuple[sympy.Expr, ...]  # closed constraints expr >= 0 defining the space itself
    pieces: tuple[Piece, ...]  # A's binding constraints: the spec's, less those `implied` lists
    implied: tuple[tuple[Constraint, Constraint], ...]  # (left out, the parallel tighter one implying it)
    sample_period: sympy.Rational
    latency: sympy.Rational  # L_reg as written
    effective_latency: sympy.Rational  # ceil(L_reg/dt)*dt when R takes effect on the next sample
    reset_point: tuple[sympy.Rational, ...] | None
    reset_set: tuple[Constraint, ...]  # closed constraints when the reset is a set
    trajectory: tuple[sympy.Expr, ...] | None  # C(s), in spec.types.S
    window: sympy.Rational

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def blind_time(self) -> sympy.Rational:
        """dt + L_reg: the longest a non-triggering sample's certificate drifts unregenerated."""
        return self.sample_period + self.effective_latency

    def radius(self, piece: Piece) -> sympy.Expr:
        """r_i = w_i(dt + L_reg) (correction E1)."""
        return piece.modulus(self.blind_time)

    @property
    def shared_drift(self) -> bool:
        return len({p.drift.modulus for p in self.pieces}) == 1

    def robust_region(self) -> tuple[sympy.Expr, ...] | None:
        """A (-) w(dt + L_reg) as constraints >= 0, or None if some piece has no exact rule.

        An empty region is the single constraint -1 >= 0, so every later query sees it empty.
        """
        out: list[sympy.Expr] = []
        for piece in self.pieces:
            eroded = piece.eroded(self.radius(piece))
            if eroded is None:
                return None
            if any(not e.free_symbols and e < 0 for e in eroded):
                return (sympy.Integer(-1),)  # a ball smaller than the radius: nothing is left
            out.extend(e for e in eroded if e.free_symbols)
        return tuple(out)

    def in_domain(self, point: tuple[sympy.Expr, ...]) -> sympy.Boolean:
        subs = dict(zip(self.symbols, point))
        return conjunction(*[at_least(d.subs(subs)) for d in self.domain])

    def in_admissible(self, point: tuple[sympy.Expr, ...]) -> sympy.Boolean:
        if point == self.symbols:  # the common case: no substitution to make
            return conjunction(*[at_least(p.expr) for p in self.pieces])
        subs = dict(zip(self.symbols, point))
        return conjunction(*[at_least(p.expr.subs(subs)) for p in self.pieces])
