"""Turn a solver model into numbers a person can check by hand, and check them exactly.

z3's models are exact but often ugly (23/4 where 5.55 would do, or algebraic numbers). A
counterexample is first re-evaluated in exact arithmetic; then each value is replaced, one at
a time, by the shortest decimal near it for which the exact re-evaluation still holds.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from ..backends.base import Answer
from ..foundation.names import smt_name
from ..foundation.numbers import from_model


def model_values(answer: Answer, symbols: tuple[sympy.Symbol, ...]) -> dict[sympy.Symbol, sympy.Expr]:
    out = {}
    for s in symbols:
        text = answer.value(smt_name(s))
        if text is not None:
            out[s] = from_model(text)
    return out


def exactly(predicate: sympy.Boolean) -> bool:
    """A ground formula that sympy has evaluated to true (its comparisons of algebraic numbers
    are exact); anything it cannot decide counts as false."""
    return predicate is sympy.true or predicate is True


def nicer(
    values: dict[sympy.Symbol, sympy.Expr],
    holds: Callable[[dict[sympy.Symbol, sympy.Expr]], bool],
) -> dict[sympy.Symbol, sympy.Expr]:
    """Simplify values one by one while `holds` (an exact check) stays true."""
    current = dict(values)
    for symbol, value in values.items():
        for candidate in _simpler(value):
            trial = {**current, symbol: candidate}
            if holds(trial):
                current = trial
                break
    return current


def _simpler(value: sympy.Expr) -> list[sympy.Rational]:
    approx = sympy.N(value, 30)
    out = []
    for digits in range(0, 7):
        q = sympy.Rational(round(approx * 10**digits), 10**digits)
        if q not in out and q != value:
            out.append(q)
    return out
