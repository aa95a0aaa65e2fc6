"""The kernel's moduli of continuity (`cips_kernel/modulus.py`, correction E3, E5) against an
independent exact computation in sympy: w(h) of max/sum of L*h and sigma*sqrt(h) terms as the
user writes them, the horizon sup{s : w(s) <= d} by sympy's own root of each term, and the first
unsafe sample by a linear scan of exact values.

A modulus is generated as a tree (terms, max, +, scaling by a number) that is printed both as the
spec's text and as a sympy expression, so the test never parses a user's string with sympy.
"""

from __future__ import annotations

from fractions import Fraction

import pytest
import sympy
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from cips_kernel import modulus
from cips_kernel.poly import Unsupported
from cips_kernel.surd import Surd, compare

H = sympy.Symbol("h", nonnegative=True)
coefficient = st.fractions(min_value=0, max_value=5, max_denominator=8)
squares = st.integers(1, 6).map(lambda k: Fraction(k * k, 4))  # sqrt(c*h) with c a rational square


def exact(x: Fraction | Surd) -> sympy.Expr:
    x = Surd.of(x)
    return rational(x.a) + rational(x.b) * sympy.sqrt(rational(x.m))


def rational(q: Fraction) -> sympy.Rational:
    return sympy.Rational(q.numerator, q.denominator)


def same(x: Fraction | Surd, e: sympy.Expr) -> bool:
    return sympy.expand(exact(x) - e) == 0


def text(q: Fraction) -> str:
    return f"({q.numerator}/{q.denominator})" if q.denominator != 1 else str(q.numerator)


@st.composite
def moduli(draw, depth: int = 2) -> tuple[str, sympy.Expr]:
    """(the spec's text, the same function of h in sympy)."""
    kind = draw(st.sampled_from(["lin", "root", "max", "sum", "scale"] if depth else ["lin", "root"]))
    if kind == "lin":
        k = draw(coefficient.filter(bool))
        return f"{text(k)}*h", rational(k) * H
    if kind == "root":
        k, c = draw(coefficient.filter(bool)), draw(squares)
        return f"{text(k)}*sqrt({text(c)}*h)", rational(k) * sympy.sqrt(rational(c) * H)
    if kind == "scale":
        k = draw(coefficient.filter(bool))
        inner, e = draw(moduli(depth - 1))
        return f"{text(k)}*({inner})", rational(k) * e
    parts = draw(st.lists(moduli(depth - 1), min_size=2, max_size=3))
    if kind == "max":
        return "max(" + ", ".join(t for t, _ in parts) + ")", sympy.Max(*[e for _, e in parts])
    return " + ".join(f"({t})" for t, _ in parts), sympy.Add(*[e for _, e in parts])


times = st.fractions(min_value=0, max_value=50, max_denominator=20)


@given(moduli(), times)
def test_the_value_is_the_modulus_at_h(m, h):
    source, e = m
    assert same(modulus.value(modulus.parse(source), h), e.subs(H, rational(h)))


@given(st.lists(moduli(1), min_size=1, max_size=3), st.sampled_from(["max", "sum"]), times)
def test_combine_is_the_max_or_the_sum_of_the_sources(sources, kind, h):
    forms = [modulus.parse(t) for t, _ in sources]
    values = [e.subs(H, rational(h)) for _, e in sources]
    want = sympy.Max(*values) if kind == "max" else sympy.Add(*values)
    assert same(modulus.value(modulus.combine(kind, forms), h), want)


def horizon(e: sympy.Expr, d: sympy.Rational) -> sympy.Expr | None:
    """sup{s >= 0 : e(s) <= d} in sympy: e is a max of increasing terms, so the least root over
    the terms of w(s) = d, each solved by sympy itself."""
    terms = e.args if isinstance(e, sympy.Max) else (e,)
    roots = []
    for term in terms:
        if term.free_symbols:
            solved = [s for s in sympy.solve(sympy.Eq(term, d), H) if s.is_nonnegative]
            roots.append(min(solved, key=lambda s: sympy.N(s, 50)))
    return min(roots, key=lambda s: sympy.N(s, 50)) if roots else None


@pytest.mark.slow
@settings(max_examples=60, deadline=None)
@given(moduli(1), st.fractions(min_value=0, max_value=20, max_denominator=10))
def test_the_horizon_is_the_least_root_of_w_equal_d(m, d):
    source, e = m
    form = modulus.parse(source)
    got = modulus.inverse(form, d)
    want = horizon(sympy.expand(e), rational(d))
    assert (got is None) == (want is None)
    if got is not None:
        assert sympy.simplify(sympy.radsimp(exact(got) - want)) == 0


@settings(max_examples=60, deadline=None)
@given(
    moduli(),
    st.fractions(min_value=0, max_value=20, max_denominator=10),
    st.fractions(min_value=0, max_value=60, max_denominator=10),
)
def test_w_is_at_most_d_exactly_up_to_the_horizon(m, d, s):
    """Against the definition: for a rational s, w(s) <= d iff s <= sup{s : w(s) <= d}."""
    form = modulus.parse(m[0])
    sup = modulus.inverse(form, d)
    assume(sup is not None)
    assert (compare(modulus.value(form, s), d) <= 0) == (compare(s, sup) <= 0)


@pytest.mark.parametrize(
    "source, d, want",
    [
        ("0.4*h", Fraction(2), Fraction(5)),  # a Lipschitz bound: d / L
        ("max(0.55*h, 0.95*sqrt(h))", Fraction(0), Fraction(0)),  # d = 0: the horizon is 0
        ("2*sqrt(h)", Fraction(3), Fraction(9, 4)),  # (d / sigma)^2
        ("h + sqrt(h)", Fraction(2), Fraction(1)),  # t^2 + t = 2 at t = 1
        ("max(h, 4*h)", Fraction(2), Fraction(1, 2)),  # the steeper term binds
    ],
)
def test_hand_derived_horizons(source, d, want):
    assert modulus.inverse(modulus.parse(source), d) == want


def test_the_horizon_of_h_plus_sqrt_h_is_a_surd():
    got = modulus.inverse(modulus.parse("h + sqrt(h)"), Fraction(1))  # t = (sqrt(5) - 1) / 2, s = t^2
    assert isinstance(got, Surd) and same(got, ((sympy.sqrt(5) - 1) / 2) ** 2)


def brute_first(e: sympy.Expr, dt: Fraction, below: Fraction | Surd) -> int:
    """The least k >= 0 with w(k dt) > below, by sympy's exact values in turn."""
    k = 0
    while not (e.subs(H, rational(k * dt)) - exact(below)).is_positive:
        k += 1
    return k


@settings(max_examples=60, deadline=None)
@given(
    moduli(1),
    st.fractions(min_value=1, max_value=10, max_denominator=1).map(lambda k: 1 / k),
    st.fractions(min_value=-1, max_value=10, max_denominator=10),
)
def test_the_first_unsafe_sample_is_the_least_k_with_w_above(m, dt, below):
    form = modulus.parse(m[0])
    assume(compare(modulus.value(form, 100 * dt), below) > 0)  # the caller's premise, within a short scan
    got = modulus.first_sample(form, dt, below, 100)
    assert got == brute_first(m[1], dt, below)


@pytest.mark.parametrize("k", [1, 3, 7])
def test_a_sample_exactly_at_the_bound_is_still_safe(k):
    form = modulus.parse("max(0.55*h, 0.95*sqrt(h))")
    dt = Fraction(1, 10)
    at = modulus.value(form, k * dt)  # an irrational w(k dt): the bound itself
    e = sympy.Max(sympy.Rational(11, 20) * H, sympy.Rational(19, 20) * sympy.sqrt(H))
    assert modulus.first_sample(form, dt, at, 100) == k + 1 == brute_first(e, dt, at)
    assert modulus.first_sample(form, dt, at - Fraction(1, 10**9), 100) == k


@pytest.mark.parametrize(
    "source",
    [
        "h - 0.1*h",  # a minus sign
        "h + 1",  # w(0) would not be 0
        "h*h",  # a product of two h terms
        "sqrt(h + sqrt(h))",  # sqrt of anything but c*h
        "sqrt(2*h)",  # an irrational coefficient
        "h / h",  # division by something other than a number
        "exp(h)",  # a function the kernel does not read
        "3",  # a constant
        "max(h, 1)",  # max of a constant
    ],
)
def test_moduli_outside_the_normal_form_are_refused(source):
    with pytest.raises(Unsupported):
        modulus.parse(source)


def test_an_unknown_combination_is_refused():
    with pytest.raises(Unsupported, match="orthogonal"):
        modulus.combine("orthogonal", [modulus.parse("h")])


def test_the_first_sample_without_an_exact_inverse():
    """w(h) = 0.55 h + 0.95 sqrt(h) (combine: sum), dt = 1/10, L_reg = 0.35: r = w(0.45) = 0.2475 +
    0.285 sqrt(5) = 0.8848.. and the share of e <= 1.5 ends 1.5 - r = 0.6151.. from the reset 0,
    a number with sqrt(5) whose w^-1 would need a second radicand. w(0.2) = 0.11 + 0.95 sqrt(0.2) =
    0.5349.., w(0.3) = 0.165 + 0.95 sqrt(0.3) = 0.6853..: the first sample past it is k = 3, found
    by doubling and bisection, each comparison exact."""
    w = modulus.combine("sum", [((Fraction(11, 20), Fraction(0)),), ((Fraction(0), Fraction(19, 20)),)])
    below = Fraction(3, 2) - modulus.value(w, Fraction(45, 100))
    assert modulus.first_sample(w, Fraction(1, 10), below) == 3
