"""The class the exact first-passage law decides: a polyhedral A (every constraint a linear
inequality), a reset point, a deterministic part with w(h) = L h, a Brownian part sigma W.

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

from dataclasses import dataclass
from fractions import Fraction

import sympy
from mpmath import iv

from ..model import Model
from ..model.shapes import Halfspace
from ..spec.types import H
from .gauss import exact, precise


@dataclass(frozen=True, slots=True)
class Line:
    """One constraint k.x + b >= 0 seen as a 1-D process: its drift rate mu = L |k|_*, its
    noise scale sigma |k|_2, the dual norm |k|_* (a radius r moves the face by r |k|_*) and
    its value g0 at the reset, all exact."""

    index: int  # the model's piece
    text: str
    rate: sympy.Expr
    scale: sympy.Expr
    dual: sympy.Expr
    start: sympy.Rational | None  # None for a reset set

    def intervals(self) -> tuple[iv.mpf, iv.mpf, iv.mpf]:
        return interval(self.rate), interval(self.scale), interval(self.dual)


def interval(value: sympy.Expr) -> iv.mpf:
    """An exact real expression (rationals, +, *, integer powers, sqrt) as an enclosing interval."""
    with precise():
        if isinstance(value, sympy.Rational):
            return exact(Fraction(int(value.p), int(value.q)))
        if isinstance(value, sympy.Add):
            return sum((interval(a) for a in value.args), iv.mpf(0))
        if isinstance(value, sympy.Mul):
            out = iv.mpf(1)
            for a in value.args:
                out = out * interval(a)
            return out
        if isinstance(value, sympy.Pow) and value.exp == sympy.Rational(1, 2):
            return iv.sqrt(interval(value.base))
        if isinstance(value, sympy.Pow) and value.exp.is_Integer:
            return interval(value.base) ** int(value.exp)
    raise ValueError(f"no interval rule for {value}")


class OutsideClass(Exception):
    """The spec is outside the class the exact law decides; the message says which part."""


def lipschitz(model: Model) -> sympy.Rational:
    """L of the deterministic part: its modulus must be L h (0 when there is none)."""
    modulus = sympy.expand(model.spec.drift.modulus)
    rate = sympy.simplify(modulus / H) if modulus != 0 else sympy.Integer(0)
    if not (isinstance(rate, sympy.Rational) and rate >= 0):
        raise OutsideClass(f"the deterministic part w(h) = {modulus} is not L*h; only a Lipschitz bound "
                           "beside Brownian noise is decided")
    return rate


def lines(model: Model, sigma: Fraction) -> tuple[Line, ...]:
    """Every piece of A as a `Line`, or OutsideClass with the reason."""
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
    for piece in model.pieces:
        if not isinstance(piece.shape, Halfspace):
            raise OutsideClass(f"'{piece.constraint.text}' is not a linear inequality: only a polyhedral A is decided")
        normal = tuple(sympy.Rational(v) for v in piece.shape.normal)
        dual = sympy.radsimp(model.norm.dual(normal))
        scale = sympy.sqrt(sum(v * v for v in normal))
        start = None
        if model.reset_point is not None:
            start = sympy.Rational(piece.expr.xreplace(dict(zip(model.symbols, model.reset_point))))
        out.append(Line(piece.index, piece.constraint.text, rate * dual, noise * scale, dual, start))
    if model.reset_point is None:
        raise OutsideClass("a reset set: the horizon from its worst point is not decided under noise")
    return tuple(out)
