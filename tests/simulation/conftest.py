"""Fixtures of the simulation tests: example specs prepared once, small 1-D specs as text, and a
z3 backend of our own (the property tests simulate only specs that `check` proves)."""

from __future__ import annotations

from collections.abc import Iterator
from fractions import Fraction
from pathlib import Path

import pytest

from cips_verify.backends.z3_backend import Z3Backend
from cips_verify.simulation.harness import Setup, prepare
from cips_verify.spec import load_spec, load_spec_text

SPECS = Path(__file__).resolve().parents[2] / "specs"


def example(name: str) -> Setup:
    return prepare(load_spec(SPECS / f"{name}.yaml"))


def one_dim(
    *,
    bound: str,
    lipschitz: Fraction,
    dt: Fraction,
    latency: Fraction,
    reset: Fraction,
    window: Fraction,
    next_sample: bool = False,
) -> str:
    """A small 1-D spec: a certificate x in A = {bound}, reset to a point."""

    def num(v: Fraction) -> str:
        return f"{v.numerator}/{v.denominator}" if v.denominator != 1 else str(v.numerator)

    return "\n".join(
        [
            "cips: 1",
            "name: random-1d",
            "summary: a random 1-D spec of the simulation tests",
            "space: {coordinates: [x]}",
            f"admissible: ['{bound}']",
            f"drift: {{lipschitz: {num(lipschitz)}}}",
            f"timing: {{sample_period: {num(dt)}, latency: {num(latency)}"
            + (", takes_effect: next_sample}" if next_sample else "}"),
            f"regeneration: {{reset: {{x: {num(reset)}}}}}",
            f"window: {num(window)}",
            "",
        ]
    )


def load_text(text: str) -> Setup:
    return prepare(load_spec_text(text, "<simulate-test>"))


@pytest.fixture(scope="session")
def z3() -> Iterator[Z3Backend]:
    backend = Z3Backend()
    yield backend
    backend.close()
