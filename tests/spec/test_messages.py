"""Messages a new user meets first (issue: "the small things"): `check --help` says what
`--timeout` is (the obligation's budget, shared by its queries) and what `check` does;
`gap => 3` suggests '>='; YAML's `.nan` and `.inf` are named as such, with the place."""

from __future__ import annotations

import argparse

import pytest
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.cli import main as cli
from cips_verify.foundation.errors import Location, SpecError
from cips_verify.spec import load_spec_text, parse_constraint
from cips_verify.foundation.names import Coordinate
from tests.conftest import build_spec_text


def _check_parser() -> argparse.ArgumentParser:
    sub = next(a for a in cli._parser()._actions if isinstance(a, argparse._SubParsersAction))
    return sub.choices["check"]


def test_check_help_describes_the_command_and_the_timeout() -> None:
    check = _check_parser()
    assert check.description and "obligation" in check.description
    timeout = next(a for a in check._actions if "--timeout" in a.option_strings)
    assert "obligation's budget" in timeout.help and "shared by its" in timeout.help
    assert "per solver query" not in check.format_help()


def _refused(text: str) -> SpecError:
    with pytest.raises(SpecError) as err:
        parse_constraint(
            text, {"gap": Coordinate("gap"), "x": Coordinate("x")}, location=Location("f.yaml", 7, 5), path="admissible[0]"
        )
    return err.value


def test_reversed_comparisons_suggest_the_right_one() -> None:
    ge, le = _refused("gap => 3"), _refused("x =< 1")
    assert "'=>'" in ge.message and "chains" not in ge.message and ge.hint == "Did you mean '>='? Write 'gap >= 3'."
    assert le.hint == "Did you mean '<='? Write 'x <= 1'."
    assert ge.location == Location("f.yaml", 7, 5 + 4)  # at the operator
    assert "chains 2 comparisons" in _refused("0 <= gap <= 1").message  # a real chain is still one


@given(st.sampled_from(["gap", "x"]), st.integers(-(10**6), 10**6), st.sampled_from(["=>", "=<"]))
def test_every_reversed_comparison_is_fixed_in_place(name: str, bound: int, written: str) -> None:
    error = _refused(f"{name} {written} {bound}")
    fixed = f"{name} {written[::-1]} {bound}"
    assert error.hint.endswith(f"Write '{fixed}'.")
    parse_constraint(fixed, {"gap": Coordinate("gap"), "x": Coordinate("x")}, location=None, path="p")  # and it parses


SPECIAL = [".nan", ".NaN", ".inf", "-.inf", "+.Inf", ".INF"]
FIELDS = {
    "drift.lipschitz": ("lipschitz: 17/2", "lipschitz: {}"),
    "timing.latency": ("latency: 1/10", "latency: {}"),
    "window": ("window: 100", "window: {}"),
    "regeneration.reset.gap": ("gap: 20", "gap: {}"),
}


@pytest.mark.parametrize("value", SPECIAL)
@pytest.mark.parametrize("field", FIELDS)
def test_yaml_nan_and_inf_are_named(field: str, value: str) -> None:
    before, after = FIELDS[field]
    text = build_spec_text()
    assert before in text
    with pytest.raises(SpecError) as err:
        load_spec_text(text.replace(before, after.format(value)), "s.yaml")
    message = str(err.value)
    what = "infinity" if "inf" in value.lower() else "not-a-number"
    assert f"is YAML's {what}" in message and "finite and exact" in message and field in message
    assert "Attribute access" not in message
    line = next(i for i, row in enumerate(text.replace(before, after.format(value)).splitlines(), 1) if value in row)
    assert err.value.location is not None and err.value.location.line == line


def test_a_dot_that_is_not_a_yaml_special_keeps_its_message() -> None:
    assert "Attribute access" in _refused("gap.x >= 3").hint
