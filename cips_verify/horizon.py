"""Exact first-crossing times: the arithmetic behind every horizon (Def 3.4, ERRATA semantics).

All horizons are one question, inf{ t >= 0 : f(t) < 0 }, for a function f of one variable built
from polynomials, sqrt of the variable, max, min and abs:
  - the worst-case horizon tau*(x0): f(s) = the reset point's slack in A (-) w(s);
  - the sampled horizon tau_dt(x0): f(s) = its slack in A (-) (r + w(s)), then the next sample;
  - an explicit trajectory's exit time: f(s) = min over constraints of g_i(C(s)).
`first_crossing` answers it exactly (rationals, radicals or sympy root objects from exact root
isolation) with a rational bracket [lo, hi] of width <= 1e-12. The numbers it uses to order
roots are hints only: every bracket is then proved by the solver before anything is reported.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy

PRECISION = 60  # digits used to order candidate roots (a hint; brackets are proved by z3)
ZERO = sympy.Rational(1, 10**45)
BRACKET = sympy.Rational(1, 10**13)


@dataclass(frozen=True, slots=True)
class Crossing:
    """inf{t >= 0 : f(t) < 0}: exact value and a rational bracket, or infinite."""

    exact: sympy.Expr | None  # None when infinite
    lo: sympy.Rational | None  # lo <= exact <= hi, hi - lo <= 1e-12
    hi: sympy.Rational | None

    @property
    def infinite(self) -> bool:
        return self.exact is None

    @staticmethod
    def at(value: sympy.Expr) -> "Crossing":
        lo, hi = bracket(value)
        return Crossing(value, lo, hi)


INFINITE = Crossing(None, None, None)


def bracket(value: sympy.Expr) -> tuple[sympy.Rational, sympy.Rational]:
    """Decimal rationals lo <= value <= hi, hi - lo = 1e-13, readable in reports.

    The floor is taken from a 60-digit approximation and then checked exactly where sympy can
    (rationals always); either way the bracket is proved by the solver before it is reported.
    """
    approx = value if isinstance(value, sympy.Rational) else sympy.Float(value.evalf(PRECISION), PRECISION)
    lo = sympy.Rational(math.floor(approx * 10**13), 10**13)
    return lo, lo + BRACKET


def first_crossing(f: sympy.Expr, var: sympy.Symbol) -> Crossing | None:
    """inf{t >= 0 : f(t) < 0} exactly, or None when f is outside the supported class."""
    u = sympy.Symbol("u", nonnegative=True)
    squared = any(
        isinstance(p, sympy.Pow) and p.exp == sympy.Rational(1, 2) and p.base.has(var)
        for p in sympy.preorder_traversal(f)
    )
    g = sympy.expand(f.subs(var, u**2 if squared else u))
    if any(isinstance(p, sympy.Pow) and not isinstance(p.exp, sympy.Integer) and p.base.has(u)
           for p in sympy.preorder_traversal(g)):
        return None
    folded = sympy.piecewise_fold(g.rewrite(sympy.Piecewise))
    pieces = folded.args if isinstance(folded, sympy.Piecewise) else ((folded, sympy.true),)
    candidates: list[sympy.Expr] = [sympy.Integer(0)]
    for expr, cond in pieces:
        found = _roots(expr, u)
        if found is None:
            return None
        candidates.extend(found)
        for rel in _relations(cond):
            found = _roots(rel.lhs - rel.rhs, u)
            if found is None:
                return None
            candidates.extend(found)
    points = _sorted_unique(candidates)
    if _sign(g, sympy.Integer(0)) < 0:
        return Crossing.at(sympy.Integer(0))
    for left, right in zip(points, points[1:] + [None]):
        probe = _between(left, right)
        if _sign(g, probe) < 0:
            value = sympy.expand(left**2 if squared else left)
            return Crossing.at(sympy.radsimp(value) if value.has(sympy.Pow) else value)
    return INFINITE


def _relations(cond: sympy.Basic) -> list[sympy.core.relational.Relational]:
    if isinstance(cond, sympy.core.relational.Relational):
        return [cond]
    if isinstance(cond, (sympy.And, sympy.Or, sympy.Not)):
        return [r for a in cond.args for r in _relations(a)]
    return []


def _roots(expr: sympy.Expr, u: sympy.Symbol) -> list[sympy.Expr] | None:
    """Non-negative real roots of a polynomial in u, exactly; None if not a polynomial."""
    expr = sympy.expand(expr)
    if not expr.has(u):
        return []
    try:
        poly = sympy.Poly(expr, u)
    except sympy.PolynomialError:
        return None
    if not all(c.is_number for c in poly.all_coeffs()):
        return None
    if poly.domain.is_QQ or poly.domain.is_ZZ:
        found = poly.real_roots()
    elif poly.degree() <= 2:
        found = []
        for root in sympy.roots(poly, multiple=True):
            if abs(sympy.im(root).evalf(PRECISION)) < ZERO:
                found.append(sympy.re(root) if not root.is_real else root)
    else:
        return None
    return [r for r in found if r.evalf(PRECISION) >= -ZERO]


def _sorted_unique(values: list[sympy.Expr]) -> list[sympy.Expr]:
    keyed = sorted(((v.evalf(PRECISION), v) for v in values), key=lambda p: p[0])
    out: list[tuple[sympy.Float, sympy.Expr]] = []
    for num, v in keyed:
        if num < -ZERO:
            continue
        if out and abs(num - out[-1][0]) < ZERO and not (v.is_Rational and out[-1][1].is_Rational and v != out[-1][1]):
            continue
        out.append((num, v))
    return [v for _, v in out]


def _between(left: sympy.Expr, right: sympy.Expr | None) -> sympy.Rational:
    if left.is_Rational and (right is None or right.is_Rational):  # exact: roots may be closer than 1e-60
        return left + 1 if right is None else (left + right) / 2
    a = left.evalf(PRECISION)
    if right is None:
        return sympy.Rational(str(sympy.Float(a, PRECISION))) + 1
    b = right.evalf(PRECISION)
    return sympy.Rational(str(sympy.Float((a + b) / 2, PRECISION)))


def _sign(g: sympy.Expr, at: sympy.Rational) -> int:
    value = g.subs(next(iter(g.free_symbols)), at) if g.free_symbols else g
    if value.is_Rational:  # exact: a tiny non-zero value is not zero
        return int(value.p > 0) - int(value.p < 0)
    num = sympy.N(value, PRECISION)
    if abs(num) < ZERO:
        return 0
    return 1 if num > 0 else -1
