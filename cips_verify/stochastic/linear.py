"""A stochastic model -> the law of its exit from A (`laws`), for the class that is bounded:
a reset point, a deterministic part with w(h) = L h, a Brownian part sigma W, and A either a
polyhedron (every constraint a linear inequality) or a single euclidean ball (`laws.Ball`).

For a constraint k.x + b >= 0 and the reset x0 the certificate's value along it is
k.c(s) + b = g0 + k.d(s) + sigma k.W_s, where d is the deterministic drift. Whatever the
adversary does (it may even see the noise), |d'| <= L in the space's norm gives
k.d(s) >= -L |k|_* s, and k.W is a Brownian motion of scale |k|_2 (W has independent standard
coordinates). So, pathwise,

    k.c(s) + b >= g0 - mu s - sigma_k B_s,   mu = L |k|_*,  sigma_k = sigma |k|_2,

with B standard, and the constraint is left by t only if sup_{s<=t} (mu s + sigma_k B_s) >= g0
(B and -B have one law): `passage.exit_by` with level g0. For A the intersection of several
constraints the union bound sums these (exact for one constraint, the 1-D halfspace). The
bound is attained by d(s) = -L s u for u a unit vector with k.u = -|k|_*, so for one
constraint the probability is exact, and for several the largest term is a lower bound.
"""

from __future__ import annotations

from fractions import Fraction

import sympy

from ..model import Model, Piece
from ..model.shapes import Ellipsoid, Halfspace
from ..spec.types import H
from .laws import Ball, Line, Polyhedron


class OutsideClass(Exception):
    """The spec is outside the class the exact law decides; the message says which part."""


def lipschitz(model: Model) -> sympy.Rational:
    """L of the deterministic part: its modulus must be L h (0 when there is none)."""
    drift = model.spec.drift
    if drift is None:
        raise OutsideClass("no global drift bound: only a drift of the whole state beside Brownian noise is decided")
    modulus = sympy.expand(drift.modulus)
    rate = sympy.simplify(modulus / H) if modulus != 0 else sympy.Integer(0)
    if not (isinstance(rate, sympy.Rational) and rate >= 0):
        raise OutsideClass(
            f"the deterministic part w(h) = {modulus} is not L*h; only a Lipschitz bound beside Brownian noise is decided"
        )
    return rate


def law(model: Model, sigma: Fraction) -> Polyhedron | Ball:
    """The law of the exit from A: a polyhedron's faces as `Line`s, or a euclidean ball; or
    OutsideClass with the reason."""
    spec = model.spec
    if model.domain:
        raise OutsideClass("a space with a domain: the reflected noise at the domain's boundary is not decided")
    if spec.space.norm.kind == "weighted":
        raise OutsideClass("a weighted norm: the noise's scale along a constraint is not derived for it")
    if any(entry.drift is not None for entry in spec.admissible):
        raise OutsideClass("a drift of its own on an admissible entry beside Brownian noise")
    rate = lipschitz(model)
    noise = sympy.Rational(sigma.numerator, sigma.denominator)
    out = []
    reset = model.reset_point
    if reset is None:
        raise OutsideClass("a reset set: the horizon from its worst point is not decided under noise")
    if len(model.pieces) == 1 and isinstance(shape := model.pieces[0].shape, Ellipsoid):
        return _ball(model, model.pieces[0], shape, reset, rate, noise)
    for piece in model.pieces:
        if not isinstance(piece.shape, Halfspace):
            raise OutsideClass(
                f"'{piece.constraint.text}' is neither a linear inequality nor the only constraint, a "
                "euclidean ball: no bound on its exit probability is implemented"
            )
        normal = tuple(sympy.Rational(v) for v in piece.shape.normal)
        dual = sympy.radsimp(model.norm.dual(normal))
        scale = sympy.sqrt(sum(v * v for v in normal))
        start = sympy.Rational(piece.expr.xreplace(dict(zip(model.symbols, reset))))
        out.append(Line(piece.index, piece.constraint.text, rate * dual, noise * scale, dual, start))
    return Polyhedron(tuple(out))


def _ball(
    model: Model, piece: Piece, shape: Ellipsoid, reset: tuple[sympy.Rational, ...], rate: sympy.Rational, noise: sympy.Rational
) -> Ball:
    """|x - c| <= R in the euclidean norm (the matrix of the quadric a multiple of I); `shape`
    is the piece's, already known to be an ellipsoid."""
    n = len(model.symbols)
    if (
        not shape.inside
        or model.spec.space.norm.kind != "euclidean"
        or shape.matrix != shape.matrix[0, 0] * sympy.eye(n)
        or not shape.matrix[0, 0] > 0
    ):
        kind = model.spec.space.norm.kind
        raise OutsideClass(
            f"'{piece.constraint.text}' under the {kind} norm: the chance law of a quadric is decided for a "
            "ball of the euclidean norm only (a polyhedral A under any norm)"
            if kind != "euclidean"
            else f"'{piece.constraint.text}' is not a ball of the euclidean norm (an ellipsoid or a complement)"
        )
    radius = sympy.sqrt(sympy.Rational(shape.radius_squared / shape.matrix[0, 0]))
    distance = sympy.sqrt(sum((p - c) ** 2 for p, c in zip(reset, shape.center)))
    return Ball(rate, noise, sympy.radsimp(radius), sympy.radsimp(radius - distance), n, piece.index, piece.constraint.text)
