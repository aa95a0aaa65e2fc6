"""A YAML value read as an exact number, an expression or a closed constraint.

The text goes to the whitelisting parser in `spec.expr`; here it is only located (the column of
the text inside the file, when YAML kept it verbatim) and refused if YAML already read it as
something else (a date).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from fractions import Fraction

import sympy

from ...foundation.errors import SpecError
from ..expr import parse_constraint, parse_expression
from ..types import Constraint
from ..yaml_nodes import TIMESTAMP_TAG, YNode, YScalar, quoted
from .nodes import _Context, _scalar, _sequence


def _expression_scalar(node: YNode, path: str, example: str) -> YScalar:
    scalar = _scalar(node, path, example)
    if scalar.tag == TIMESTAMP_TAG:
        raise SpecError(
            f"YAML reads {quoted(scalar.text)} as a date",
            scalar.location,
            path,
            f'Quote it if you mean the arithmetic, e.g. "{scalar.text}".',
        )
    return scalar


def _expression(node: YNode, path: str, variables: Mapping[str, sympy.Symbol], example: str) -> tuple[sympy.Expr, str]:
    scalar = _expression_scalar(node, path, example)
    location = scalar.text_location or scalar.location
    expr = parse_expression(
        scalar.text,
        variables,
        location=location,
        path=path,
        polynomial=False,
        exact_columns=scalar.text_location is not None,
    )
    return expr, scalar.text.strip()


def _number(node: YNode, path: str, example: str) -> tuple[Fraction, str]:
    """An exact rational: a literal (`0.3`) or a constant expression (`1/30`)."""
    expr, text = _expression(node, path, {}, example)
    if not expr.is_Rational:
        raise SpecError(
            f"{quoted(text)} is not a rational number; this value must be exact",
            node.location,
            path,
            f"Write a decimal or a fraction, e.g. '{example}'.",
        )
    return Fraction(int(expr.p), int(expr.q)), text


_LITERAL = re.compile(r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")


def _shown(text: str, value: Fraction) -> str:
    """The value as written, with its exact value when it was a formula: `2 - 2 (= 0)`."""
    return text if _LITERAL.fullmatch(text) or text == str(value) else f"{text} (= {value})"


def _constraint(node: YNode, path: str, variables: Mapping[str, sympy.Symbol], ctx: _Context) -> Constraint:
    first = next(iter(variables), "x")
    scalar = _expression_scalar(node, path, f"{first} >= 0")
    ctx.visit(path, scalar)
    return parse_constraint(
        scalar.text,
        variables,
        location=scalar.text_location or scalar.location,
        path=path,
        exact_columns=scalar.text_location is not None,
    )


def _constraints(
    node: YNode, path: str, variables: Mapping[str, sympy.Symbol], ctx: _Context, *, empty: bool
) -> tuple[Constraint, ...]:
    first = next(iter(variables), "x")
    items = _sequence(node, path, f"[{first} >= 0]").items
    if not items and not empty:
        raise SpecError("the list of constraints is empty", node.location, path, f"Write e.g. '[{first} >= 0]'.")
    return tuple(_constraint(item, f"{path}[{i}]", variables, ctx) for i, item in enumerate(items))
