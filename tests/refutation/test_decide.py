"""The exact decision behind every REFUTED (`obligations.refutation`), and the tests' own
checker of witnesses: each must reject what is not a counterexample."""

from __future__ import annotations

from fractions import Fraction

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.obligations.refutation import decide, sign, truth

from .semantics import Semantics
from .test_corpus_witnesses import ROOT
from .witnesses import axiom, claimed_region

X, U = sympy.symbols("x u", real=True)
small = st.fractions(min_value=-10, max_value=10, max_denominator=50)


def own(a: Fraction, b: Fraction, c: Fraction, x: Fraction, u: Fraction) -> bool:
    """|u| <= c and a*(x + u) + b < 0, in Fractions."""
    return abs(u) <= c and a * (x + u) + b < 0


def predicate(a, b, c):
    q = lambda f: sympy.Rational(f.numerator, f.denominator)  # noqa: E731
    return sympy.And(U**2 <= q(c) ** 2, q(c) >= 0, q(a) * (X + U) + q(b) < 0)


@pytest.mark.slow
@given(small, small, st.fractions(min_value=0, max_value=5, max_denominator=50), small, small)
def test_a_witness_is_returned_exactly_when_one_is_near(a, b, c, x, u):
    decision = decide(
        predicate(a, b, c), {X: sympy.Rational(x.numerator, x.denominator), U: sympy.Rational(u.numerator, u.denominator)}
    )
    if own(a, b, c, x, u):
        assert decision.witness is not None  # the candidate itself is one
    if decision.witness is not None:  # whatever was returned, rounded or simplified, is one
        w = dict(decision.witness.values)
        assert own(a, b, c, Fraction(str(w[X])), Fraction(str(w[U])))
    else:
        assert decision.reason


@given(p=st.integers(-50, 50), q=st.integers(-50, 50), c=st.integers(2, 30))
def test_sign_of_algebraic_numbers_is_exact(p, q, c, exact):
    value = sympy.Rational(p, 7) + sympy.Rational(q, 11) * sympy.sqrt(c)
    assert sign(value) == exact.sign(value)


def test_truth_decides_equalities_of_radicals_and_leaves_the_undecidable_open():
    assert truth(sympy.Eq(sympy.sqrt(8) - 2 * sympy.sqrt(2), 0, evaluate=False)) is True
    assert truth(sympy.Lt(sympy.Rational(1414, 1000), sympy.sqrt(2), evaluate=False)) is True
    assert truth(sympy.Lt(sympy.pi, 4, evaluate=False)) is None  # not algebraic: undecided, never guessed
    assert truth(sympy.Or(sympy.Lt(sympy.pi, 4, evaluate=False), sympy.Gt(sympy.Integer(1), 0, evaluate=False))) is True
    assert truth(sympy.Symbol("b") > 0) is None


def _sem(name, exact):
    return Semantics.read((ROOT / "tests" / "corpus" / name).read_text(encoding="utf-8"), exact)


@pytest.mark.parametrize("u", ["-17/5", "-3.4"])
def test_the_tests_checker_accepts_the_boundary_witness(u, exact):
    axiom(_sem("reset_on_robust_boundary.yaml", exact), {"u_gap": u}, exact)


@pytest.mark.parametrize("u", ["-3.3", "-3.5", "0"])
def test_the_tests_checker_rejects_a_wrong_axiom_witness(u, exact):
    # short of the boundary, longer than r = 3.4, or no drift at all: not a counterexample
    with pytest.raises(AssertionError):
        axiom(_sem("reset_on_robust_boundary.yaml", exact), {"u_gap": u}, exact)


@pytest.mark.parametrize(
    "witness",
    [
        {"c!gap": "111/20", "u_gap": "-17/5", "delta": "1/2"},  # delta beyond dt + L_reg
        {"c!gap": "5", "u_gap": "-17/5", "delta": "2/5"},  # x not in the claim
        {"c!gap": "111/20", "u_gap": "-2", "delta": "2/5"},
    ],
)  # stays in A
def test_the_tests_checker_rejects_a_wrong_claim_trace(witness, exact):
    sem = _sem("published_threshold.yaml", exact)
    claimed_region(sem, {"c!gap": "111/20", "u_gap": "-17/5", "delta": "2/5"}, exact)  # the real one passes
    with pytest.raises(AssertionError):
        claimed_region(sem, witness, exact)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 50), st.integers(1, 50), st.integers(2, 60))
def test_the_sign_of_a_surd_difference_is_decided_by_its_square(a: int, b: int, p: int) -> None:
    """sign(a sqrt(p) - b) is sign(a^2 p - b^2) (both sides positive), whether the enclosure or
    the minimal polynomial decides it; a zero (p a square times b^2/a^2) is never given a sign."""
    expected = (a * a * p > b * b) - (a * a * p < b * b)
    assert sign(a * sympy.sqrt(p) - b) == expected


def test_an_exact_zero_in_surds_is_zero_though_its_enclosure_holds_0(monkeypatch) -> None:
    """sqrt(2) + sqrt(3) - sqrt(5 + 2 sqrt(6)) = 0 (square the sum); sympy does not simplify it, the
    interval straddles 0, and the minimal polynomial says 0. With the minimal polynomial unavailable
    the sign is undecided, never guessed."""
    from cips_verify.obligations import refutation

    zero = sympy.sqrt(2) + sympy.sqrt(3) - sympy.sqrt(5 + 2 * sympy.sqrt(6))
    assert refutation.sign(zero) == 0
    monkeypatch.setattr(sympy, "minimal_polynomial", lambda *a, **k: (_ for _ in ()).throw(NotImplementedError))
    assert refutation.sign(zero) is None
    assert refutation.sign(sympy.sqrt(2) - sympy.Rational(141421356, 10**8)) == 1  # the enclosure alone decides it


def test_a_surd_that_agrees_with_a_rational_to_40_digits_is_signed_at_more_digits() -> None:
    """sqrt(2) - q with q its first 76 digits: the 40-digit enclosure holds 0, the minimal
    polynomial shows it non-zero, and the 80-digit enclosure gives its sign (positive: q is the
    truncation); the negation is negative."""
    q = sympy.Rational(14142135623730950488016887242096980785696718753769480731766797379907324784621, 10**76)
    assert sign(sympy.sqrt(2) - q) == 1
    assert sign(q - sympy.sqrt(2)) == -1
