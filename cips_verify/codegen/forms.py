"""A constraint `g(x) >= 0` rewritten in the form its C test evaluates: V(x - z) >= tau or <= tau.

Why rewrite: a float evaluation is only as good as its form. A disk `(x - 4)**2 + y**2 >= 4`
expanded to `x**2 - 8*x + y**2 + 12 >= 0` cancels catastrophically near the boundary; centred
at its critical point z it is a sum of squares with small rounding error. The constant goes to
the right-hand side, where it is rounded once, toward the safe side, as the threshold tau.
The coefficients are scaled to coprime integers (exact in any float format), with one term
scaled to coefficient 1, so `gap >= 6.4` compares the input itself and does not round at all.
Polynomials of another degree (the SOS path's inner sets) are kept expanded, as they come.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Literal

import sympy

from ..foundation.errors import ExportError
from ..foundation.numbers import constraint_text

Relation = Literal[">=", "<="]


@dataclass(frozen=True, slots=True)
class Term:
    """coefficient * product of t_v over the sorted multiset `variables`, t = x - z: (i,), (i, i), (i, j)..."""

    coefficient: int
    variables: tuple[int, ...]


@dataclass(frozen=True, slots=True)
class Form:
    expr: sympy.Expr  # the exact constraint g(x) >= 0 as proved
    text: str  # 'gap >= 6.4'
    centers: tuple[sympy.Expr, ...]  # z_i per coordinate; 0 where the form does not shift
    terms: tuple[Term, ...]  # V(t), terms with a positive coefficient first
    relation: Relation
    threshold: sympy.Expr  # tau, exact (rational or radical)

    @property
    def exact(self) -> bool:
        """V is one input compared as it is: no arithmetic, so no rounding at all."""
        if len(self.terms) != 1:
            return False
        term = self.terms[0]
        return term.coefficient == 1 and len(term.variables) == 1 and self.centers[term.variables[0]] == 0

    @property
    def variables(self) -> tuple[int, ...]:
        return tuple(sorted({v for term in self.terms for v in term.variables}))


def form_of(expr: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> Form:
    poly = sympy.Poly(sympy.expand(expr), *symbols)
    centers = _center(poly, symbols)
    shifted = sympy.expand(expr.subs({s: s + z for s, z in zip(symbols, centers)}, simultaneous=True))
    moved = sympy.Poly(shifted, *symbols)
    terms: list[tuple[Fraction, tuple[int, ...]]] = []
    for monomial, coefficient in zip(moved.monoms(), moved.coeffs()):
        if sum(monomial) == 0:
            continue
        if sympy.simplify(coefficient) == 0:  # linear terms cancel at the centre, if only symbolically
            continue
        if not isinstance(coefficient, sympy.Rational):
            raise ExportError(f"'{constraint_text(expr)}' has the irrational coefficient {coefficient} after centring")
        variables = tuple(i for i, power in enumerate(monomial) for _ in range(power))
        terms.append((Fraction(int(coefficient.p), int(coefficient.q)), variables))
    constant = shifted.subs({s: 0 for s in symbols})
    return _normalised(expr, tuple(centers), terms, constant)


def _center(poly: sympy.Poly, symbols: tuple[sympy.Symbol, ...]) -> list[sympy.Expr]:
    """The critical point of a quadratic with an invertible Hessian; the origin otherwise."""
    zero = [sympy.Integer(0)] * len(symbols)
    if poly.total_degree() != 2:
        return zero
    g = poly.as_expr()
    hessian = sympy.hessian(g, symbols)
    if hessian.det() == 0:
        return zero
    gradient_at_zero = sympy.Matrix([sympy.diff(g, s).subs({t: 0 for t in symbols}) for s in symbols])
    z = -hessian.inv() * gradient_at_zero
    # centre only the coordinates the quadratic part involves; keep exact zeros as the Integer 0
    return [sympy.Integer(0) if sympy.simplify(c) == 0 else sympy.radsimp(sympy.expand(c)) for c in z]


def _normalised(
    expr: sympy.Expr, centers: tuple[sympy.Expr, ...], terms: list[tuple[Fraction, tuple[int, ...]]], constant: sympy.Expr
) -> Form:
    """Scale V to coprime integers, most terms positive; the relation flips with the sign."""
    numerators = math.gcd(*[c.numerator for c, _ in terms])
    denominators = math.lcm(*[c.denominator for c, _ in terms])
    scale = Fraction(numerators, denominators)
    negative = sum(1 for c, _ in terms if c < 0)
    relation: Relation = ">="
    if 2 * negative > len(terms):
        scale, relation = -scale, "<="
    scaled = [(int(c / scale), vs) for c, vs in terms]
    ordered = sorted(scaled, key=lambda t: (t[0] < 0, -len(t[1]), t[1]))
    threshold = sympy.radsimp(sympy.expand(-constant / sympy.Rational(scale.numerator, scale.denominator)))
    return Form(expr, constraint_text(expr), centers, tuple(Term(c, vs) for c, vs in ordered), relation, threshold)
