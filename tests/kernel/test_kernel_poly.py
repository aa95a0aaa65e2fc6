"""The kernel's one polynomial arithmetic (`reader`: plus, times, compose, multiple, interval),
which its reader, statement builders, SOS checker, brackets and dynamics all share: each
operation against direct evaluation at exact rational points, and the 1-D interval against a
scan of the line."""

from __future__ import annotations

from fractions import Fraction

from hypothesis import assume, given
from hypothesis import strategies as st

from cips_kernel.poly import compose, evaluate, interval, multiple, plus, times, total, unit

N = 2
small = st.integers(-5, 5).map(Fraction)
mono = st.tuples(*[st.integers(0, 2)] * N)
poly = st.dictionaries(mono, small, max_size=4).map(lambda p: {m: c for m, c in p.items() if c})
point = st.tuples(*[st.fractions(-3, 3, max_denominator=4)] * N)


@given(poly, poly, small, point)
def test_plus_and_times_agree_with_evaluation(p, q, k, x):
    assert evaluate(plus(p, q, k), x) == evaluate(p, x) + k * evaluate(q, x)
    assert evaluate(times(p, q), x) == evaluate(p, x) * evaluate(q, x)
    assert evaluate(total([p, q, p]), x) == 2 * evaluate(p, x) + evaluate(q, x)
    assert all(c for c in plus(p, q, k).values()) and all(c for c in times(p, q).values())  # no zero terms


@given(poly, poly, poly, point)
def test_compose_is_substitution(p, a, b, x):
    assert evaluate(compose(p, [a, b], N), x) == evaluate(p, (evaluate(a, x), evaluate(b, x)))


@given(poly, st.integers(-4, 4))
def test_multiple_is_a_positive_factor(p, k):
    assume(p)
    scaled = {m: c * k for m, c in p.items()}
    assert multiple(scaled, p) == (k > 0)


def test_multiple_needs_the_same_terms():
    x, one = unit(N, 0), (0,) * N
    assert multiple({x: Fraction(2), one: Fraction(4)}, {x: Fraction(1), one: Fraction(2)})
    assert not multiple({x: Fraction(2)}, {x: Fraction(1), one: Fraction(2)})
    assert not multiple({x: Fraction(1)}, {})


@given(st.lists(st.tuples(small, small), max_size=4))
def test_interval_is_the_set_where_every_linear_constraint_holds(pairs):
    polys = [{m: c for m, c in (((0,), a), ((1,), b)) if c} for a, b in pairs]
    lo, hi = interval(polys, 0, 1)
    for t in [Fraction(k, 4) for k in range(-40, 41)]:
        inside = all(evaluate(p, (t,)) >= 0 for p in polys if p.get((1,)))
        assert inside == ((lo is None or t >= lo) and (hi is None or t <= hi))


def test_interval_ignores_constraints_in_other_variables_and_narrows_given_ends():
    x, y, one = unit(2, 0), unit(2, 1), (0, 0)
    polys = [{x: Fraction(1), one: Fraction(-1)}, {y: Fraction(-1), one: Fraction(7)}, {x: Fraction(1), y: Fraction(1)}]
    assert interval(polys, 0, 2, None, Fraction(5)) == (Fraction(1), Fraction(5))
    assert interval(polys, 1, 2) == (None, Fraction(7))
