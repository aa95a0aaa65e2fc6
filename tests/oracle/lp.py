"""Exact linear programs over the rationals: a small two-phase simplex with Bland's rule.

Written here rather than taken from sympy: `sympy.solvers.simplex.lpmin` (1.14) answers the
sum-norm distance from (0, 0) to {x >= 2, y >= 1} with 0 (the truth is 3) and calls a
feasible max-norm one infeasible, and an oracle must not inherit a solver's bugs. Problems here
have a handful of variables and rows, so a dense Fraction tableau is plenty.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy


@dataclass(frozen=True, slots=True)
class LP:
    status: str  # optimal | unbounded | infeasible
    value: sympy.Rational | None = None


def _fraction(v: sympy.Expr) -> Fraction:
    v = sympy.Rational(v)
    return Fraction(int(v.p), int(v.q))


def _pivot(table: list[list[Fraction]], row: int, col: int) -> None:
    p = table[row][col]
    table[row] = [v / p for v in table[row]]
    for i, other in enumerate(table):
        if i != row and other[col] != 0:
            k = other[col]
            table[i] = [a - k * b for a, b in zip(other, table[row])]


def _run(table: list[list[Fraction]], basis: list[int], cost: list[Fraction], allowed: set[int]) -> bool:
    """Minimise cost over the tableau (last column: right-hand side); False if unbounded."""
    while True:
        reduced = [cost[j] - sum(cost[basis[i]] * table[i][j] for i in range(len(table))) for j in range(len(cost))]
        entering = next((j for j in sorted(allowed) if reduced[j] < 0), None)
        if entering is None:
            return True
        rows = [(table[i][-1] / table[i][entering], basis[i], i) for i in range(len(table)) if table[i][entering] > 0]
        if not rows:
            return False
        _, _, leave = min(rows)
        _pivot(table, leave, entering)
        basis[leave] = entering


def solve(c: list[Fraction], a: list[list[Fraction]], b: list[Fraction]) -> tuple[str, Fraction | None]:
    """min c.z subject to a z <= b, z free."""
    m, n = len(a), len(c)
    table, basis = [], []  # columns: p, q (z = p - q), slacks, artificials; last: right-hand side
    for i, (row, rhs) in enumerate(zip(a, b)):
        line = [*row, *(-v for v in row)] + [Fraction(int(j == i)) for j in range(m)] + [Fraction(0)] * m
        if rhs < 0:
            line = [-v for v in line]
            line[2 * n + m + i] = Fraction(1)
            basis.append(2 * n + m + i)
        else:
            basis.append(2 * n + i)
        table.append(line + [abs(rhs)])
    real = set(range(2 * n + m))
    phase1 = [Fraction(0)] * (2 * n + m) + [Fraction(1)] * m
    _run(table, basis, phase1, real)
    if sum(phase1[basis[i]] * table[i][-1] for i in range(m)) > 0:
        return "infeasible", None
    for i in range(m):  # drive zero-level artificials out where a real column allows it
        if basis[i] not in real:
            col = next((j for j in sorted(real) if table[i][j] != 0), None)
            if col is not None:
                _pivot(table, i, col)
                basis[i] = col
    cost = [*c, *(-v for v in c)] + [Fraction(0)] * (2 * m)
    if not _run(table, basis, cost, real):
        return "unbounded", None
    return "optimal", sum(cost[basis[i]] * table[i][-1] for i in range(m))


def minimum(objective: sympy.Expr, constraints: list[sympy.Basic]) -> LP:
    """min objective subject to linear relations (<=, >=) of sympy expressions; variables free."""
    live = [c for c in constraints if c is not sympy.true]
    if any(c is sympy.false for c in live):
        return LP("infeasible")
    variables = sorted(set().union(objective.free_symbols, *(c.free_symbols for c in live)), key=lambda s: s.name)
    rows, rhs = [], []
    for rel in live:
        expr = sympy.expand(rel.lhs - rel.rhs if isinstance(rel, sympy.core.relational.LessThan) else rel.rhs - rel.lhs)
        if not isinstance(rel, (sympy.core.relational.LessThan, sympy.core.relational.GreaterThan)):
            raise TypeError(f"only closed linear inequalities: {rel}")
        rows.append([_fraction(expr.coeff(v)) for v in variables])  # expr <= 0
        rhs.append(-_fraction(expr.subs({v: 0 for v in variables})))
    cost = [_fraction(sympy.expand(objective).coeff(v)) for v in variables]
    status, value = solve(cost, rows, rhs)
    if status != "optimal":
        return LP(status)
    constant = _fraction(sympy.expand(objective).subs({v: 0 for v in variables}))
    return LP("optimal", sympy.Rational(value + constant))
