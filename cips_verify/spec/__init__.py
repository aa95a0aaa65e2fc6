"""YAML spec -> `Spec`: validated, located, exact numbers, expressions parsed without eval.

    load_spec(path)              read and validate a spec file
    load_spec_text(text, source) the same from a string
    parse_expression(...)        one expression -> sympy (whitelisting parser)
    parse_constraint(...)        one closed polynomial constraint -> `Constraint`

Every invalid input raises `SpecError` with file:line:col, the dotted key path and a fix.
"""

from .expr import parse_constraint, parse_expression
from .loader import load_spec, load_spec_text
from .types import (
    FORMAT_VERSION,
    RESERVED_NAMES,
    AdmissibleEntry,
    Claim,
    Constraint,
    Drift,
    H,
    NormSpec,
    ResetSpec,
    S,
    SpaceSpec,
    Spec,
    TimingSpec,
    TrajectorySpec,
)

__all__ = [
    "FORMAT_VERSION",
    "RESERVED_NAMES",
    "AdmissibleEntry",
    "Claim",
    "Constraint",
    "Drift",
    "H",
    "NormSpec",
    "ResetSpec",
    "S",
    "SpaceSpec",
    "Spec",
    "TimingSpec",
    "TrajectorySpec",
    "load_spec",
    "load_spec_text",
    "parse_constraint",
    "parse_expression",
]
