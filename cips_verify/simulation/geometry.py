"""Where a certificate stands: inside a region or not, and how far from the boundary of A.

- `Region`: closed constraints `expr >= 0` (A itself, the robust region, a policy's threshold),
  decided exactly in `EXACT` and with a tie band in `FLOAT`.
- `Admissible`: A with the signed distance to the boundary of each constraint in the space's
  norm (correction E10: signed, so that depth outside A is measured too). The constraint's own
  expression orders points exactly like its signed distance (it is the distance times a
  positive constant for a halfspace, and a monotone function of it for a ball of the norm or a
  slab: k d (W - d) inside, k d (W + d) outside, d the signed distance, W the width), so
  the exact minimum is found on rational values and only one distance is computed per
  constraint.
- `exit_direction`: the fastest way out of one constraint from the reset point, as a rational
  vector of norm at most 1: the direction the adversary and the worst case drive along.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import numpy as np
import sympy

from ..foundation.errors import SpecError
from ..model import Model, Piece
from ..model.norms import Quadratic
from ..model.shapes import Ellipsoid, Halfspace, Slab
from .arith import Arith, evaluate, exact_sign, rational, number

_DIGITS = 12  # a direction that is not rational is rounded to this many digits, then shortened


@dataclass(frozen=True, slots=True)
class Region:
    symbols: tuple[sympy.Symbol, ...]
    constraints: tuple[sympy.Expr, ...]  # closed: every expression >= 0
    scales: tuple[float, ...]  # 1 + |slack at the reset|: the scale of each float tie band

    def slacks(self, values: tuple[Any, ...], arith: Arith) -> list[Any]:
        env = dict(zip(self.symbols, values))
        return [evaluate(c, env, arith) for c in self.constraints]

    def inside(self, values: tuple[Any, ...], arith: Arith) -> np.ndarray:
        """Membership: exact in EXACT, the plain float comparison in FLOAT."""
        slacks = self.slacks(values, arith)
        if arith.exact:
            return np.logical_and.reduce([arith.sign(s) >= 0 for s in slacks])
        return np.logical_and.reduce([np.asarray(s) >= 0 for s in slacks])

    def near_tie(self, values: tuple[Any, ...], arith: Arith) -> np.ndarray:
        """Float values whose membership a rounding error could flip (none with a zero band)."""
        slacks = self.slacks(values, arith)
        return np.logical_or.reduce([np.abs(s) <= arith.tie_band * scale for s, scale in zip(slacks, self.scales)])


def region(model: Model, constraints: tuple[sympy.Expr, ...]) -> Region:
    reset = model.reset_point or tuple(sympy.Integer(0) for _ in model.symbols)
    subs = dict(zip(model.symbols, reset))
    scales = tuple(1 + abs(float(sympy.N(c.subs(subs), 20))) for c in constraints)
    return Region(model.symbols, tuple(constraints), scales)


@dataclass(frozen=True, slots=True)
class Admissible:
    """A, and the signed distance from a point to the boundary of each of its constraints."""

    region: Region
    distances: tuple[sympy.Expr, ...]
    texts: tuple[str, ...]

    def distance(self, index: int, point: tuple[Any, ...], arith: Arith) -> Any:
        return evaluate(self.distances[index], dict(zip(self.region.symbols, point)), arith)


def admissible(model: Model) -> Admissible:
    distances = tuple(_signed_distance(model, p) for p in model.pieces)
    return Admissible(
        region(model, tuple(p.expr for p in model.pieces)), distances, tuple(p.constraint.text for p in model.pieces)
    )


def reset_of(model: Model) -> tuple[sympy.Rational, ...]:
    """The model's reset point: `harness.prepare` refuses a reset set before any scenario, policy
    or direction asks for it."""
    if model.reset_point is None:
        raise ValueError("the simulation needs a reset point, and this model has a reset set")
    return model.reset_point


def _matches_norm(norm: Quadratic, shape: Ellipsoid) -> sympy.Expr | None:
    """k with shape.matrix = k * the norm's matrix, or None (no closed-form distance then)."""
    k = shape.matrix[0, 0] / norm.matrix[0, 0]
    return k if (shape.matrix - k * norm.matrix).is_zero_matrix else None


def _signed_distance(model: Model, piece: Piece) -> sympy.Expr:
    x = model.symbols
    shape = piece.shape
    quadratic = model.norm if isinstance(model.norm, Quadratic) else None  # only its balls have a closed form
    if isinstance(shape, Halfspace):
        return piece.expr / model.norm.dual(shape.normal)
    if isinstance(shape, Slab):  # parallel faces: the nearer one inside, the farther one's overshoot outside
        faces = [_face(f, x) / model.norm.dual(f.normal) for f in shape.faces]
        return sympy.Min(*faces) if shape.inside else sympy.Max(*[-f for f in faces])
    if isinstance(shape, Ellipsoid) and quadratic is not None and (k := _matches_norm(quadratic, shape)) is not None:
        offset = tuple(s - c for s, c in zip(x, shape.center))
        radius = sympy.sqrt(shape.radius_squared)
        norm = sympy.sqrt(quadratic.quadratic(offset) * k)
        return (radius - norm if shape.inside else norm - radius) / sympy.sqrt(k)
    raise SpecError(
        f"'{piece.constraint.text}' has no closed-form distance to its boundary in the "
        f"{model.norm.kind} norm, so the simulation cannot measure clearance",
        piece.constraint.location,
        f"admissible[{piece.index}]",
        "Simulate specs whose constraints are halfspaces, slabs, or balls of the space's own norm",
    )


def exit_direction(model: Model, piece: Piece) -> tuple[Fraction, ...]:
    """A rational u with |u| <= 1 along which the reset point leaves `piece` fastest."""
    x0 = reset_of(model)
    shape = piece.shape
    norm = model.norm
    if isinstance(shape, Halfspace):
        direction = [-v for v in norm.dual_point(shape.normal)]  # a.u = -|a|_*: straight at the face
    elif isinstance(shape, Slab):
        # the face with the smaller value (normals +-a: one dual norm): inside, the nearer face,
        # driven at; outside, the face violated or met, crossed into the open slab
        subs = dict(zip(model.symbols, x0))
        near = min(shape.faces, key=lambda f: _face(f, model.symbols).subs(subs))
        direction = [(-v if shape.inside else v) for v in norm.dual_point(near.normal)]
    else:
        assert isinstance(shape, Ellipsoid)
        away = [p - c for p, c in zip(x0, shape.center)]
        if all(v == 0 for v in away):
            away = [1] + [0] * (len(away) - 1)
        if not shape.inside:
            away = [-v for v in away]
        length = norm.value(tuple(number(v) for v in away))
        direction = [v / length for v in away]
    return _rational_unit(model, [number(v) for v in direction])


def _face(face: Halfspace, x: tuple[sympy.Symbol, ...]) -> sympy.Expr:
    return sum((a * s for a, s in zip(face.normal, x)), face.offset)


def _rational_unit(model: Model, direction: list[sympy.Expr]) -> tuple[Fraction, ...]:
    """The direction itself when rational; else a rational approximation shortened to norm <= 1,
    so that a drift along it stays admissible (slightly below the full bound)."""
    if all(v.is_Rational for v in direction):
        return tuple(rational(v) for v in direction)
    scale = 10**_DIGITS
    approx = [Fraction(round(float(sympy.N(v, 30)) * scale), scale) for v in direction]
    length = model.norm.value(tuple(sympy.Rational(v.numerator, v.denominator) for v in approx))
    bound = Fraction(int(sympy.ceiling(sympy.N(length, 30) * scale)) + 1, scale)
    assert exact_sign(sympy.Rational(bound.numerator, bound.denominator) - length) >= 0
    return tuple(v / bound for v in approx)
