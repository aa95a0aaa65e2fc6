"""Refuted means a concrete counterexample of the true semantics (correction E6).

A solver's answer about something *we* computed proves nothing false about the spec: an SOS
inner set is an under-approximation of A (-) r, so a reset outside it, or an inner set with no
interior, refutes nothing. Every REFUTED verdict therefore rests on one of two kinds of evidence,
and this module is the one place that decides whether it does:

  - a witness (`decide`): exact values (a point, a displacement, a time) that satisfy the
    obligation's true-semantics predicate, a formula built from the spec's own A, norm and drift
    (`outside`, `reaches`), never from a robust region we derived. The solver only proposes the
    values; they are re-checked here in exact rational arithmetic, and if the re-check fails
    (a model rounded from algebraic numbers, a boundary point where A has no outside nearby)
    the verdict is UNKNOWN with that reason;
  - an absence (`absence`): an UNSAT answer to a query that is itself the spec's own definition
    (A is empty, A is the whole space, the reset set is empty, an exact erosion rule leaves no
    interior). A universal failure has no single witness point; its evidence is the query.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import sympy

from ..model import Model, Piece
from ..model.logic import conjunction, disjunction
from ..model.model import above, below
from ..foundation.names import smt_name
from ..foundation.numbers import show
from .base import Meta, Outcome, Result, Verdict, result
from .witness import nicer

ROUNDING_DIGITS = range(1, 31)  # decimal places tried when the solver's values fail as given


@dataclass(frozen=True, slots=True)
class Witness:
    """Exact rational values that satisfy a true-semantics predicate (checked by `decide`)."""

    values: tuple[tuple[sympy.Symbol, sympy.Rational], ...]

    def __getitem__(self, symbol: sympy.Symbol) -> sympy.Rational:
        return dict(self.values)[symbol]

    def point(self, symbols: tuple[sympy.Symbol, ...]) -> tuple[sympy.Rational, ...]:
        return tuple(self[s] for s in symbols)

    def pairs(self) -> tuple[tuple[str, str], ...]:
        """The values under the solver's names, as certificates record them (recheck reads them)."""
        return tuple((smt_name(s), str(v)) for s, v in self.values)


@dataclass(frozen=True, slots=True)
class Decision:
    """A candidate counterexample after the exact re-check: a witness, or why there is none."""

    witness: Witness | None
    reason: str = ""


def truth(formula: sympy.Boolean) -> bool | None:
    """The truth of a ground formula, decided exactly: each comparison by the exact sign of
    lhs - rhs (`sign`). None when some part cannot be decided exactly."""
    if formula is sympy.true or formula is True:
        return True
    if formula is sympy.false or formula is False:
        return False
    if isinstance(formula, sympy.Not):
        inner = truth(formula.args[0])
        return None if inner is None else not inner
    if isinstance(formula, (sympy.And, sympy.Or)):
        parts = [truth(a) for a in formula.args]
        want = isinstance(formula, sympy.Or)  # the value that decides the connective
        if want in parts:
            return want
        return None if None in parts else not want
    if isinstance(formula, sympy.core.relational.Relational):
        s = sign(formula.lhs - formula.rhs)
        if s is None:
            return None
        return {"<": s < 0, "<=": s <= 0, ">": s > 0, ">=": s >= 0, "==": s == 0, "!=": s != 0}[formula.rel_op]
    return None


def sign(value: sympy.Expr) -> int | None:
    """-1, 0 or 1 for a real number given as a ground expression; None if not decided exactly.

    Rationals (the usual case: rational values in polynomial constraints) are compared exactly.
    A sum of products of rationals and square roots is signed by an outward-rounded interval
    enclosure that excludes 0 (a proof); one whose enclosure holds 0 is zero exactly when its
    minimal polynomial is x, and otherwise, being non-zero, is enclosed again at more digits
    until the enclosure excludes 0. Only a form the enclosure has no rule for (a CRootOf, a cube
    root) is signed by sympy's strict evaluation, after the minimal polynomial has shown it
    non-zero."""
    v = sympy.expand(value.doit())
    if v.is_Rational:
        return int(v.p > 0) - int(v.p < 0)
    if not v.is_number:
        return None
    enclosed = _enclosed_sign(v, 40)
    if enclosed is not None:
        return enclosed
    try:
        poly = sympy.minimal_polynomial(v, polys=True)
        if poly.degree() == 1 and poly.nth(0) == 0:
            return 0
        for digits in (80, 160, 320, 640):
            enclosed = _enclosed_sign(v, digits)
            if enclosed is not None:
                return enclosed
        approx = v.evalf(30, strict=True)
    except (NotImplementedError, ValueError, ArithmeticError, sympy.polys.polyerrors.BasePolynomialError):  # no minimal
        return None  # polynomial or no certified digits: no witness, so the verdict is unknown, never refuted
    if not approx.is_Float:
        return None
    return 1 if approx > 0 else -1


def _enclosed_sign(v: sympy.Expr, digits: int) -> int | None:
    """The sign of a sum of products of rationals and square roots from an interval enclosure at
    `digits` digits (`stochastic.laws.interval`, outward-rounded) that excludes 0: a proof, and a
    cheap one (a 1024-facet polygon's irrational face shifts spent 36-40 ms a facet in the
    minimal polynomial). None when the enclosure holds 0 or the expression has another form."""
    from mpmath import iv

    from ..stochastic.gauss import ends
    from ..stochastic.laws import interval

    saved = iv.dps
    iv.dps = digits
    try:
        lo, hi = ends(interval(v))
    except ValueError:
        return None
    finally:
        iv.dps = saved
    return 1 if lo > 0 else -1 if hi < 0 else None


def satisfied(predicate: sympy.Boolean, values: Mapping[sympy.Symbol, sympy.Expr]) -> bool:
    """Does `predicate` hold at `values`, decided exactly (undecided counts as no)?"""
    with sympy.evaluate(False):
        ground = predicate.xreplace(dict(values))
    return not ground.free_symbols and truth(ground) is True


def decide(predicate: sympy.Boolean, candidate: Mapping[sympy.Symbol, sympy.Expr], *, simplify: bool = True) -> Decision:
    """Is `candidate` (typically a solver model) a counterexample, i.e. does the true-semantics
    `predicate` hold at it, exactly? Values that fail as given (a model rounded from algebraic
    numbers) are retried rounded to fewer decimal places, toward zero and to nearest; with
    `simplify` the witness is then shortened to short decimals while the predicate still holds
    (without, a model that passes as given is kept: the solver was asked for the clearest one)."""
    missing = sorted(s.name for s in predicate.free_symbols if s not in candidate)
    if missing:
        return Decision(None, f"the solver's model gives no value for {', '.join(missing)}")
    start = {s: sympy.Rational(v) for s, v in candidate.items()}
    found = next((c for c in _roundings(start) if satisfied(predicate, c)), None)
    if found is None:
        shown = ", ".join(f"{s.name} = {show(v)}" for s, v in start.items())
        return Decision(
            None,
            f"the solver's model ({shown}) fails the exact re-check against the spec, "
            "also when rounded (algebraic values or a boundary point); not a counterexample",
        )
    simple = nicer(found, lambda v: satisfied(predicate, v)) if simplify else found
    return Decision(Witness(tuple(sorted(simple.items(), key=lambda kv: kv[0].name))))


def _roundings(values: dict[sympy.Symbol, sympy.Rational]):
    yield values
    for digits in ROUNDING_DIGITS:
        scale = 10**digits
        yield {s: sympy.Rational(int(v * scale), scale) for s, v in values.items()}  # toward zero
        yield {s: sympy.Rational(round(v * scale), scale) for s, v in values.items()}


# -- the true semantics, from the spec's own A, norm and drift ----------------------------------


def outside(model: Model, piece: Piece, point: tuple[sympy.Expr, ...]) -> sympy.Boolean:
    """`point` lies in the closure of the part of the space outside `piece`.

    Either strictly outside (g(point) < 0, in the domain), or on the constraint's boundary with
    a non-zero gradient and strictly inside the domain: then g(point - t grad g) < 0 for small
    t > 0, so points outside A (and in the space) come arbitrarily close. Either way the point
    is at distance 0 from the space's part outside A, which is all a refutation of 'x lies in
    the interior of A (-) r' needs (that interior is {x : dist(x, outside A) > r}).
    """
    to = dict(zip(model.symbols, point))  # queries.moved's replacement (queries imports this module)
    g = piece.expr.xreplace(to)
    gradient = [sympy.diff(piece.expr, s).xreplace(to) for s in model.symbols]
    boundary = conjunction(
        sympy.Eq(g, 0), disjunction(*[sympy.Ne(d, 0) for d in gradient]), *[above(d.xreplace(to)) for d in model.domain]
    )
    return disjunction(conjunction(model.in_domain(point), below(g)), boundary)


def reaches(
    model: Model, piece: Piece, start: tuple[sympy.Expr, ...], u: tuple[sympy.Symbol, ...], radius: sympy.Expr
) -> sympy.Boolean:
    """A drift u with |u| <= radius takes `start` outside `piece` (or to its outside's closure)."""
    return conjunction(model.norm.within(u, radius), outside(model, piece, tuple(a + b for a, b in zip(start, u))))


# -- verdicts ---------------------------------------------------------------------------------


def refuted(
    meta: Meta, outcome: Outcome | None, decision: Decision, text: Callable[[Witness], str], undecided: str, **extra
) -> Result:
    """REFUTED with the printed, exactly checked witness; UNKNOWN (with the reason) without one."""
    if decision.witness is None:
        return result(meta, outcome, Verdict.UNKNOWN, f"{undecided}: {decision.reason}", **extra)
    shown = text(decision.witness)
    return result(
        meta,
        outcome,
        Verdict.REFUTED,
        shown,
        counterexample=shown + " (witness checked in exact arithmetic)",
        witness=decision.witness.pairs(),
        **extra,
    )


def absence(meta: Meta, outcome: Outcome, text: str, **extra) -> Result:
    """REFUTED by an UNSAT answer to a query that is the spec's own definition (never a set we
    under-approximated): the evidence of a universal failure, which has no single witness."""
    return result(meta, outcome, Verdict.REFUTED, text, counterexample=text, **extra)
