"""The proof that a float test implies the real one: a forward error bound checked in rationals.

Model (IEEE 754, round to nearest, each operation rounded once to the C type): for floats a, b
    fl(a +- b) = (a +- b)(1 + d),          |d| <= u
    fl(a * b)  = (a * b)(1 + d) + e,       |d| <= u, |e| <= eta (underflow)
with u = 2^-p and eta half the smallest subnormal; sums need no eta (they are exact when
subnormal). For every node of the evaluation tree `analyse` returns the range of its exact
value over an input box and a rational E with |computed - exact| <= E, by induction:
    +-: E = Ea + Eb + u (|exact|max + Ea + Eb)
    * : E = E0 + u (|exact|max + E0) + eta,  E0 = |a|max Eb + |b|max Ea + Ea Eb
A fused multiply-add rounds once where these rules round twice, so its error is below the
bound for the unfused pair: the margin also holds when the compiler contracts a*b + c.

Then, for a test `V >= T` (the `<=` case is symmetric): with T >= tau + E, "the float V is
>= T" implies V_exact >= tau. E only has to hold where the answer could be wrong, i.e. for
points with V_exact in [tau - E_box, tau) (any point further out is rejected by E_box alone),
so E is computed over that boundary slab, contracted from the box by interval propagation.
That keeps the margin of `3*x + 4*y <= 22.5` tiny even when x may range over +-10^6.

The slab can be narrowed further: with E* the error over the slab of width W0, a point at
distance d in (a, 2a] of the boundary (a >= W0) is still rejected when the error over its shell
is <= a + E*. `margin` narrows W0 by iteration, checks the doubling shells out to E_box, and
falls back to the one-slab argument when a shell fails. Every shell is recorded.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..foundation.errors import ExportError
from .algebraic import enclose
from .floats import FloatFormat
from .forms import Form, Term
from .intervals import Interval, sqrt_up
from .tree import Input, Literal, Node, Op, Shifted

BITS = 128  # enclosure precision of irrational constants inside the analysis
NARROWING_STEPS = 8  # slab narrowing converges in two or three steps; more buys nothing

Box = tuple[Interval, ...]


@dataclass(frozen=True, slots=True)
class Bound:
    value: Interval  # range of the exact value over the box
    error: Fraction  # |computed - exact| <= error


@dataclass(frozen=True, slots=True)
class Margin:
    """The rounding argument of one inexact conjunct, as stated in the comment and manifest.

    For `V >= tau` (mirrored for `<=`): every point of `box` with V in [tau - width, tau) lies in
    `slab`, where |computed - V| <= error; for each shell (a, b, e), every point with V in
    [tau - b, tau - a] has |computed - V| <= e < a + error; beyond the last shell, box_error
    covers the rest. Hence "computed >= tau + error" implies "V >= tau" on the whole box.
    """

    box: Box  # the inputs the argument covers (implied by earlier conjuncts and the filters)
    box_error: Fraction  # E over the whole box
    width: Fraction  # W0: the width of the innermost slab
    slab: Box | None  # the innermost slab; None when no point of the box is there
    error: Fraction  # E*: what the threshold is moved by
    shells: tuple[tuple[Fraction, Fraction, Fraction], ...]  # (a, b, e), covering [width, box_error]


def analyse(node: Node, box: Box, fmt: FloatFormat) -> Bound:
    u = fmt.unit_roundoff
    if isinstance(node, Input):
        return Bound(box[node.index], Fraction(0))
    if isinstance(node, Literal):
        exact = enclose(node.exact, BITS)
        lo, hi = exact.ends()
        return Bound(exact, max(abs(node.value - lo), abs(node.value - hi)))
    if isinstance(node, Shifted):
        return analyse(Op("-", Input(node.index), node.center), box, fmt)
    a, b = analyse(node.left, box, fmt), analyse(node.right, box, fmt)
    if node.op == "*":
        value = a.value.square() if node.left == node.right else a.value * b.value
        inherited = a.value.magnitude() * b.error + b.value.magnitude() * a.error + a.error * b.error
        error = inherited + u * (value.magnitude() + inherited) + fmt.underflow
    else:
        value = a.value + b.value if node.op == "+" else a.value - b.value
        inherited = a.error + b.error
        error = inherited + u * (value.magnitude() + inherited)
    if value.magnitude() + error > fmt.max_finite / 2:
        raise ExportError(f"a {fmt.c_type} evaluation over the input box can overflow; give a smaller --input-bound")
    return Bound(value, error)


def _shifted_range(form: Form, box: Box, i: int) -> Interval:
    return box[i] - enclose(form.centers[i], BITS)


def _term_range(term: Term, t: dict[int, Interval]) -> Interval:
    c = Fraction(term.coefficient)
    factors = [t[v] for v in term.variables]
    even_power = len(set(term.variables)) == 1 and len(factors) % 2 == 0
    if not all(f.bounded for f in factors):
        return (Interval(Fraction(0), None) if even_power else Interval(None, None)).scale(c)
    if len(factors) == 2 and even_power:
        return factors[0].square().scale(c)
    value = factors[0]
    for f in factors[1:]:
        value = value * f
    if even_power:  # x^4 and up: the product of intervals forgets the sign
        value = value.intersect(Interval(Fraction(0), None))
    return value.scale(c)


def contract(form: Form, box: Box, target: Interval) -> Box | None:
    """A box containing every point of `box` with V in `target`; None if there is none.

    One pass of interval constraint propagation over V = sum of terms: each term must lie in
    target minus the others; a linear term then bounds its t_i, a square bounds |t_i|; cross
    terms are left alone. Every step only widens, so the result contains the true set.
    """
    t = {i: _shifted_range(form, box, i) for i in form.variables}
    ranges = [_term_range(term, t) for term in form.terms]
    out = list(box)
    for k, term in enumerate(form.terms):
        rest = Interval(Fraction(0), Fraction(0))
        for j, r in enumerate(ranges):
            if j != k:
                rest = rest + r
        allowed = (target - rest).intersect(ranges[k]).scale(Fraction(1, term.coefficient))
        if allowed.empty:
            return None
        i = term.variables[0]
        if len(term.variables) == 1:
            narrowed = allowed
        elif term.variables == (i, i) and allowed.hi is not None:
            if allowed.hi < 0:
                return None
            root = sqrt_up(allowed.hi, BITS)
            narrowed = Interval(-root, root)
        else:
            continue
        out[i] = out[i].intersect(narrowed + enclose(form.centers[i], BITS))
        if out[i].empty:
            return None
    return tuple(out)


def margin(form: Form, tree: Node, box: Box, fmt: FloatFormat) -> Margin:
    """The error bound that moves the threshold of one conjunct (see the module docstring)."""
    box_error = analyse(tree, box, fmt).error
    tau_lo, tau_hi = enclose(form.threshold, BITS).ends()

    def near(a: Fraction, b: Fraction) -> tuple[Box | None, Fraction]:
        """The points at distance [a, b] of the boundary on the wrong side, and their error."""
        band = Interval(tau_lo - b, tau_hi - a) if form.relation == ">=" else Interval(tau_lo + a, tau_hi + b)
        region = contract(form, box, band)
        return region, Fraction(0) if region is None else analyse(tree, region, fmt).error

    width = box_error
    for _ in range(NARROWING_STEPS):
        narrower = 2 * near(Fraction(0), width)[1]
        if narrower == 0 or narrower >= width:
            break
        width = narrower
    slab, error = near(Fraction(0), width)
    shells = []
    a = width
    while a < box_error:
        b = min(2 * a, box_error)
        e = near(a, b)[1]
        if e >= a + error:  # this shell's error is not absorbed: use the one-slab argument
            slab, error = near(Fraction(0), box_error)
            return Margin(box, box_error, box_error, slab, error, ())
        shells.append((a, b, e))
        a = b
    return Margin(box, box_error, width, slab, error, tuple(shells))
