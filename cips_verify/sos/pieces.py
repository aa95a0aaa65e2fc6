"""The SOS path as a pipeline stage: model piece -> certified inner set of its erosion.

For an admissible constraint without an exact erosion rule, and a spec with `sos:`, the robust
region's share of that constraint becomes {x in box : q(x) >= 0}. The SOS program needs a
rational radius: an irrational r_i = w_i(dt + L_reg) is replaced by a rational upper bound
(eroding by more is conservative), which `erosion.sos` proves to be one and reports.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import sympy

from ..model import Model, Piece
from .inner import InnerSet, inner_set
from .polys import rational, to_expr, to_terms
from .problem import ErosionProblem

BOUND_BITS = 20  # an irrational radius is rounded up to a multiple of 2^-20


@dataclass(frozen=True, slots=True)
class SosPiece:
    index: int  # into model.pieces
    radius: sympy.Expr  # r_i, exact
    bound: Fraction  # the rational radius the certificate uses, >= r_i
    inner: InnerSet | None  # None when the constraint's coefficients are not rational
    constraints: tuple[sympy.Expr, ...]  # q >= 0 and the box, over the model's symbols; () without a certificate
    reason: str = ""  # why there is no inner set


def radius_bound(radius: sympy.Expr) -> Fraction:
    """r itself when rational, else a dyadic rational above it (the margin dwarfs evalf's error)."""
    exact = rational(radius)
    if exact is not None:
        return exact
    value = Fraction(str(sympy.N(radius, 50)))
    scale = 2**BOUND_BITS
    return Fraction(math.floor(value * scale) + 2, scale)


def under_approximate(model: Model, piece: Piece, radius: sympy.Expr) -> SosPiece:
    sos = model.spec.sos
    assert sos is not None
    bound = radius_bound(radius)
    g = to_terms(piece.expr, model.symbols)
    if g is None:
        return SosPiece(piece.index, radius, bound, None, (), "the constraint has irrational coefficients")
    problem = ErosionProblem(
        tuple(s.name for s in model.symbols),
        g,
        model.norm.kind,
        bound,
        tuple(lo for lo, _ in sos.box),
        tuple(hi for _, hi in sos.box),
        sos.degree,
        model.norm.sos_weights(),
    )
    inner = inner_set(problem)
    if inner.certificate is None:
        return SosPiece(piece.index, radius, bound, inner, (), f"no certified inner set: {inner.reason}")
    constraints = tuple(to_expr(t, model.symbols) for t in inner.certificate.claim.region)
    return SosPiece(piece.index, radius, bound, inner, constraints)
