"""The exact SMT-LIB2 evaluator: the fragment cips-verify writes, exactly, and nothing else."""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st

from cips_kernel import smtlib

from .conftest import CERTIFICATES, load


def _holds(text: str, **values) -> bool:
    return smtlib.holds(smtlib.parse(text), {k: Fraction(v) for k, v in values.items()})


def test_decimals_are_exact_rationals():
    assert _holds("(declare-fun x () Real)(assert (= x (/ 111.0 20.0)))", x="5.55")
    assert not _holds("(declare-fun x () Real)(assert (= x (/ 111.0 20.0)))", x="5.5500000000000001")


def test_let_binds_in_parallel_and_ite_chooses():
    text = "(declare-fun x () Real)(assert (let ((?a x) (?b 1.0)) (let ((?a ?b) (?b ?a)) (= (ite (> ?b ?a) ?b ?a) x))))"
    assert _holds(text, x=3) and not _holds(text, x="1/2")


def test_unary_minus_subtraction_and_chains():
    assert _holds("(declare-fun x () Real)(assert (and (= (- x) (- 0.0 x)) (<= 0.0 x 2.0) (=> (> x 1.0) (< x 2.0))))", x="3/2")


def test_outside_the_fragment_is_an_error_not_a_pass():
    with pytest.raises(smtlib.SmtError, match="outside the fragment"):
        _holds("(declare-fun x () Real)(assert (= (exp x) 1.0))", x=0)
    with pytest.raises(smtlib.SmtError, match="outside the fragment"):
        smtlib.parse("(declare-fun f (Real) Real)(assert true)")
    with pytest.raises(smtlib.SmtError, match="division by zero"):
        _holds("(declare-fun x () Real)(assert (= (/ 1.0 x) 1.0))", x=0)
    with pytest.raises(smtlib.SmtError, match="no value"):
        _holds("(declare-fun x () Real)(declare-fun y () Real)(assert (= x y))", x=0)


@given(st.fractions(max_denominator=10**6))
def test_literal_round_trips(value):
    assert _holds(f"(declare-fun x () Real)(assert (= x {smtlib.literal(value)}))", x=value)


def test_every_committed_query_is_inside_the_fragment():
    for path in CERTIFICATES.glob("*.json"):
        for ob in load(path.name)["obligations"]:
            for q in ob["queries"]:
                smtlib.parse(q["smt2"])
