"""sympy expressions <-> the certificate's exact polynomial terms.

The model speaks sympy; certificates and the checker speak dictionaries of Fractions. The
conversion refuses irrational coefficients (None), because the checker decides identities
over the rationals only.
"""

from __future__ import annotations

from fractions import Fraction

import sympy

from .certificate import Terms, terms


def rational(value: sympy.Expr) -> Fraction | None:
    """An exact sympy number as a Fraction, or None when it is not rational."""
    value = sympy.expand(value)  # exact: (sqrt(5) - 1)**2 - 6 + 2*sqrt(5) becomes 0, never a guess
    if isinstance(value, sympy.Rational):
        return Fraction(int(value.p), int(value.q))
    return None


def to_terms(expr: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> Terms | None:
    """expr as Terms over `symbols`, or None when a coefficient is not rational."""
    poly = sympy.Poly(sympy.expand(expr), *symbols)
    out = {}
    for mono, coeff in poly.terms():
        if not isinstance(coeff, sympy.Rational):
            return None
        out[tuple(mono)] = Fraction(int(coeff.p), int(coeff.q))
    return terms(out)


def to_expr(t: Terms, symbols: tuple[sympy.Symbol, ...]) -> sympy.Expr:
    return sympy.Add(*[sympy.Rational(c.numerator, c.denominator) * sympy.Mul(*[s**e for s, e in zip(symbols, m)])
                       for m, c in t])
