"""The exact oracle of the differential tests: does the exact point satisfy `g(x) >= 0`?

Independent of the export's own arithmetic (forms, margins, enclosures): the constraint is read
from the model as proved, its polynomial part is evaluated in Fractions, and a constant with a
square root (the UAV's 1.5 - 57*sqrt(5)/200) is decided by squaring, exactly. Fast enough to
ask for thousands of boundary points.
"""

from __future__ import annotations

from fractions import Fraction

import sympy


def _fraction(q: sympy.Rational) -> Fraction:
    return Fraction(int(q.p), int(q.q))


class ExactConstraint:
    def __init__(self, expr: sympy.Expr, symbols: tuple[sympy.Symbol, ...]) -> None:
        poly = sympy.Poly(sympy.expand(expr), *symbols)
        self.terms = [(monom, _fraction(c)) for monom, c in poly.terms() if sum(monom) > 0]
        constant = sympy.expand(expr.subs({s: 0 for s in symbols}))
        rational, rest = constant.as_coeff_Add()
        self.rational = _fraction(rational)
        self.root = None  # (q, d): the constant's irrational part q*sqrt(d)
        if rest != 0:
            q, radical = rest.as_coeff_Mul()
            assert isinstance(radical, sympy.Pow) and radical.exp == sympy.Rational(1, 2), constant
            self.root = (_fraction(q), _fraction(radical.base))

    def polynomial(self, point: tuple[Fraction, ...]) -> Fraction:
        total = self.rational
        for monom, c in self.terms:
            value = c
            for x, power in zip(point, monom):
                value *= x**power
            total += value
        return total

    def sign(self, point: tuple[Fraction, ...]) -> int:
        """The exact sign of g(point)."""
        a = self.polynomial(point)
        if self.root is None:
            return (a > 0) - (a < 0)
        q, d = self.root  # the sign of a + q sqrt(d), d > 0
        sa, sb = (a > 0) - (a < 0), (q > 0) - (q < 0)
        if sa == 0 or sb == 0 or sa == sb:
            return sa or sb
        excess = a * a - q * q * d  # opposite signs: the larger magnitude wins
        return sa if excess > 0 else sb if excess < 0 else 0

    def holds(self, point: tuple[Fraction, ...]) -> bool:
        return self.sign(point) >= 0
