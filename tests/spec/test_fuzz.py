"""Property: whatever the text, loading either succeeds or raises SpecError, nothing else.

Four generators: arbitrary text, small mutations of valid specs (the inputs that get deepest
into the schema), random token soups for the expression parser, and random YAML trees built
from the spec's own key names (so the schema sees every wrong type in every place).
"""

from __future__ import annotations

import pytest
import sympy
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cips_verify.foundation.errors import Location, SpecError
from cips_verify.spec import H, S, load_spec_text, parse_constraint, parse_expression

from .test_schema import FULL, MINIMAL, TWO, UAV

FUZZ = settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
VALID = (FULL, MINIMAL, TWO, UAV)
YAML_ALPHABET = list(" \n\t-:,[]{}#&*!|>'\"%@`?.0123456789eE+/()<>=^_~") + ["gap", "s", "h"]
LOC = Location("fuzz.yaml", 1, 1)
VARS = {"gap": sympy.Symbol("gap", real=True), "e": sympy.Symbol("e", real=True), "s": S, "h": H}


def load_or_refuse(text: str) -> None:
    try:
        spec = load_spec_text(text, "fuzz.yaml")
    except SpecError as error:
        assert error.message  # a message, and str() must not fail either
        assert str(error)
        return
    assert spec.version == 1 and spec.admissible


@pytest.mark.slow
@FUZZ
@given(st.text(max_size=400))
def test_random_text(text: str) -> None:
    load_or_refuse(text)


@FUZZ
@given(st.lists(st.sampled_from(YAML_ALPHABET), max_size=80).map("".join))
def test_random_yaml_punctuation(text: str) -> None:
    load_or_refuse(text)


@st.composite
def mutated_spec(draw: st.DrawFn) -> str:
    text = draw(st.sampled_from(VALID))
    for _ in range(draw(st.integers(1, 3))):
        position = draw(st.integers(0, len(text)))
        operation = draw(st.sampled_from(["delete", "insert", "replace"]))
        char = draw(st.one_of(st.sampled_from(YAML_ALPHABET), st.characters()))
        if operation == "delete":
            text = text[:position] + text[position + 1 :]
        elif operation == "insert":
            text = text[:position] + char + text[position:]
        else:
            text = text[:position] + char + text[position + 1 :]
    return text


@FUZZ
@given(mutated_spec())
def test_mutations_of_valid_specs(text: str) -> None:
    load_or_refuse(text)


TOKENS = [
    "0", "1", "2", "3.5", "5.55", ".5", "5.", "1e-3", "2.5E2", "1e16", "1e-16", "0e0", "1e99999",
    "123456789012345678901234567890123456789012", "gap", "e", "s", "h", "x", "sqrt", "abs", "max",
    "min", "__import__", "lambda", "os", "+", "-", "*", "/", "**", "(", ")", ",", "<=", ">=", "==",
    "<", ">", "!=", "=", "^", ".", "'", '"', "[", "]", ";", " ", "\u2212", "64", "65", "0.5",
]  # fmt: skip


@FUZZ
@given(st.lists(st.sampled_from(TOKENS), max_size=40).map(" ".join), st.booleans())
def test_random_expressions(text: str, polynomial: bool) -> None:
    try:
        result = parse_expression(text, VARS, location=LOC, path="p", polynomial=polynomial)
    except SpecError as error:
        assert str(error)
    else:
        assert isinstance(result, sympy.Basic)
        assert not result.has(sympy.Float)
    try:
        parse_constraint(text, VARS, location=LOC, path="admissible[0]")
    except SpecError as error:
        assert str(error)


@FUZZ
@given(st.lists(st.sampled_from(TOKENS), max_size=60).map("".join))
def test_random_expressions_without_spaces(text: str) -> None:
    try:
        parse_expression(text, VARS, location=LOC, path="p", polynomial=False)
    except SpecError:
        pass


KEYS = [
    "cips", "name", "summary", "space", "coordinates", "units", "norm", "domain", "weighted",
    "admissible", "constraint", "drift", "lipschitz", "modulus", "combine", "sources", "timing",
    "sample_period", "latency", "takes_effect", "regeneration", "reset", "trajectory", "window",
    "claims", "robust_region", "trigger_time", "gap", "e",
]  # fmt: skip
SCALARS = st.one_of(
    st.sampled_from(["1", "0", "-1", "8.5", "gap", "gap >= 3", "e <= 1.5", "20 - 8.5*s", "sum",
                     "max", "euclidean", "weighted", "next_sample", "sqrt(h)", "1/30", "v2v"]),
    st.integers(-5, 5),
    st.booleans(),
    st.none(),
    st.text(max_size=8),
)  # fmt: skip
TREES = st.recursive(
    SCALARS,
    lambda children: st.one_of(
        st.lists(children, max_size=4),
        st.dictionaries(st.sampled_from(KEYS), children, max_size=5),
    ),
    max_leaves=25,
)


@pytest.mark.slow
@FUZZ
@given(st.dictionaries(st.sampled_from(KEYS[:3] + KEYS[9:]), TREES, max_size=10))
def test_random_trees_of_spec_keys(tree: dict) -> None:
    load_or_refuse(yaml.safe_dump({"cips": 1, **tree}, sort_keys=False))


@pytest.mark.slow
@FUZZ
@given(st.sampled_from(KEYS), TREES)
def test_one_section_of_a_valid_spec_replaced(key: str, value: object) -> None:
    base = yaml.safe_load(TWO)
    base[key] = value
    load_or_refuse(yaml.safe_dump(base, sort_keys=False))
