"""Membership tests `<name>_in_admissible` and `<name>_in_robust_region` as proved conjunctions.

A test is the conjunction of a region's constraints (or of the space's domain), in a fixed
order: comparisons of a bare input first (they are exact), then the others. The C code
evaluates every conjunct and ands the answers, so a conjunct's answer only counts when every
earlier one held: its margin may assume that, which bounds the inputs it reads (a corridor's
`y <= 3.7`, a disk's radius). An input still unbounded there is compared with the input bound
first (a filter), because a rounding error is only bounded over a bounded box. A point outside
the filter is reported outside: conservative, never unsafe.

Thresholds: an exact conjunct rounds tau itself toward the safe side; any other one rounds
tau moved by its proven margin E (margin.py). So "C returns 1" implies that the exact point
satisfies every exact constraint.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy

from .algebraic import compare, enclose, round_exact
from .floats import FloatFormat
from .forms import Form, form_of
from .intervals import Interval
from .margin import BITS, Box, Margin, analyse, contract, margin
from .tree import Node, build


@dataclass(frozen=True, slots=True)
class Source:
    """One exact constraint `expr >= 0` to test, with where it comes from and what proved it."""

    label: str  # 'space.domain[0]', 'admissible[1]', 'robust_region[0]'
    proof: str  # the obligations that proved it, or the spec key it was given by
    expr: sympy.Expr


@dataclass(frozen=True, slots=True)
class Conjunct:
    source: Source
    form: Form
    tree: Node
    threshold: Fraction  # the float the C code compares with
    filters: tuple[int, ...]  # coordinates checked against the input bound just before this one
    margin: Margin | None  # None: an exact comparison of an input, nothing rounds


@dataclass(frozen=True, slots=True)
class Membership:
    name: str  # 'space' | 'admissible' | 'robust_region'
    conjuncts: tuple[Conjunct, ...]


def build_membership(
    name: str, sources: list[Source], symbols: tuple[sympy.Symbol, ...], fmt: FloatFormat, input_bound: Fraction
) -> Membership:
    forms = [(source, form_of(source.expr, symbols)) for source in sources]
    ordered = [f for f in forms if f[1].exact] + [f for f in forms if not f[1].exact]
    box: Box = tuple(Interval(None, None) for _ in symbols)
    conjuncts = []
    for source, form in ordered:
        conjunct = _conjunct(source, form, box, fmt, input_bound)
        conjuncts.append(conjunct)
        box = _implied(conjunct, box if conjunct.margin is None else conjunct.margin.box)
    return Membership(name, tuple(conjuncts))


def _conjunct(source: Source, form: Form, box: Box, fmt: FloatFormat, input_bound: Fraction) -> Conjunct:
    tree = build(form, fmt)
    up = form.relation == ">="
    if form.exact:
        return Conjunct(source, form, tree, round_exact(form.threshold, fmt, "up" if up else "down"), (), None)
    filters = tuple(i for i in form.variables if not box[i].bounded)
    limit = Interval(-input_bound, input_bound)
    box = tuple(b.intersect(limit) if i in filters else b for i, b in enumerate(box))
    m = margin(form, tree, box, fmt)
    moved = form.threshold + m.error if up else form.threshold - m.error
    return Conjunct(source, form, tree, round_exact(moved, fmt, "up" if up else "down"), filters, m)


def _implied(conjunct: Conjunct, box: Box) -> Box:
    """The box the following conjuncts may assume: this one held (its exact constraint)."""
    form = conjunct.form
    if form.exact:
        i = form.variables[0]
        bound = Interval(conjunct.threshold, None) if form.relation == ">=" else Interval(None, conjunct.threshold)
        return tuple(b.intersect(bound) if k == i else b for k, b in enumerate(box))
    tau = enclose(form.threshold, BITS)
    holds = Interval(tau.lo, None) if form.relation == ">=" else Interval(None, tau.hi)
    return contract(form, box, holds) or box


def accepts(membership: Membership, point: tuple[sympy.Rational, ...], fmt: FloatFormat) -> bool:
    """Whether the C test certainly returns 1 at `point` (a sufficient condition, exact).

    Used on the reset: a float margin so wide that it pushes the reset outside would make the
    engine request a regeneration at every sample.
    """
    values = tuple(_rational(x) for x in point)
    exact = tuple(Interval.point(x) for x in values)
    for c in membership.conjuncts:
        value = _value(c.form, point)
        error = Fraction(0)
        if c.margin is not None:
            if not all(b.lo <= x <= b.hi for b, x in zip(c.margin.box, values) if b.lo is not None and b.hi is not None):
                return False
            error = analyse(c.tree, exact, fmt).error
        slack = value - sympy.Rational(c.threshold.numerator, c.threshold.denominator)
        if compare(slack if c.form.relation == ">=" else -slack, error) < 0:
            return False
    return True


def _value(form: Form, point: tuple[sympy.Rational, ...]) -> sympy.Expr:
    t = [x - z for x, z in zip(point, form.centers)]
    return sympy.expand(
        sum((term.coefficient * sympy.Mul(*[t[v] for v in term.variables]) for term in form.terms), sympy.Integer(0))
    )


def _rational(x: sympy.Rational) -> Fraction:
    return Fraction(int(x.p), int(x.q))
