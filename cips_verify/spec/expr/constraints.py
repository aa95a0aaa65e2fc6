"""Constraints (`parse_constraint`) are closed and polynomial: `<=`, `>=`, `==` only, normalised to
`expr >= 0` or `expr == 0`, because the regions of the paper (A, its erosion, the reset set)
are closed sets and the backends decide polynomial arithmetic.
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy

from ...foundation.errors import Location, SpecError
from ..types import Constraint, Relation
from .parser import _Parser
from .tokens import RELATIONS, Token, _Origin, _origin, _quote, tokenize


def parse_constraint(
    text: str,
    variables: Mapping[str, sympy.Symbol],
    *,
    location: Location | None,
    path: str,
    exact_columns: bool = True,
) -> Constraint:
    """Parse a closed polynomial constraint `a <= b`, `a >= b` or `a == b`.

    Normalised to `b - a >= 0`, `a - b >= 0` and `a - b == 0`. Strict comparisons and `!=` are
    refused: the regions they describe are open, and the theory needs closed ones.
    """
    origin = _origin(text, location, path, exact_columns)
    tokens = tokenize(text, origin)
    relations = [i for i, t in enumerate(tokens) if t.kind == "op" and t.text in RELATIONS]
    whole = location  # messages about the whole constraint point at its start
    if not relations:
        raise SpecError(
            f"{_quote(text)} is not a constraint: it has no '>=', '<=' or '=='",
            whole,
            path or None,
            "Write a comparison such as 'gap >= 3'.",
        )
    _refuse_reversed(text, tokens, relations, origin, path)
    if len(relations) > 1:
        raise SpecError(
            f"{_quote(text)} chains {len(relations)} comparisons; a constraint has exactly one",
            origin.at(tokens[relations[1]].offset),
            path or None,
            "Write one list item per comparison, e.g. '0 <= x' and 'x <= 1'.",
        )
    index = relations[0]
    op = tokens[index]
    _check_relation(text, op, whole, path)
    left_tokens = tokens[:index] + [Token("end", "", op.offset)]
    right_tokens = tokens[index + 1 :]
    left = _Parser(left_tokens, text, variables, True, origin).parse_all(side="left", op=op.text)
    right = _Parser(right_tokens, text, variables, True, origin).parse_all(side="right", op=op.text)
    relation: Relation
    if op.text == "<=":
        expr, relation = right.expr - left.expr, ">="
    else:
        expr, relation = left.expr - right.expr, (">=" if op.text == ">=" else "==")
    if not expr.free_symbols:
        allowed = ", ".join(sorted(variables)) or "(none)"
        raise SpecError(
            f"{_quote(text)} does not depend on any coordinate; it is always true or always false",
            whole,
            path or None,
            f"A constraint restricts the coordinates ({allowed}); remove it or fix the names.",
        )
    return Constraint(text=text.strip(), expr=expr, relation=relation, location=whole)


# two comparison characters written the wrong way round, and what was meant
REVERSED = {"=>": ">=", "=<": "<="}


def _refuse_reversed(text: str, tokens: list[Token], relations: list[int], origin: _Origin, path: str) -> None:
    """`gap => 3` tokenizes as '=' then '>', which reads as two comparisons; say what was meant."""
    for first, second in zip(relations, relations[1:]):
        a, b = tokens[first], tokens[second]
        written = a.text + b.text
        if second == first + 1 and b.offset == a.offset + len(a.text) and written in REVERSED:
            fixed = (text[: a.offset] + REVERSED[written] + text[b.offset + len(b.text) :]).strip()
            raise SpecError(
                f"{_quote(text)} uses '{written}', which is not a comparison",
                origin.at(a.offset),
                path or None,
                f"Did you mean '{REVERSED[written]}'? Write {_quote(fixed)}.",
            )


def _region_name(path: str) -> str:
    if path.startswith("admissible"):
        return "the admissible region"
    if path.startswith("space.domain"):
        return "the domain of the space"
    if path.startswith("claims.robust_region"):
        return "the robust region"
    if path.startswith("regeneration"):
        return "the reset set"
    return "a region given by constraints"


def _check_relation(text: str, op: Token, where: Location | None, path: str) -> None:
    """Refuse `<`, `>`, `!=` and `=` with a message that says why and what to write."""
    written = text.strip()
    region = _region_name(path)
    if op.text in ("<", ">"):
        fixed = (text[: op.offset] + op.text + "=" + text[op.offset + 1 :]).strip()
        raise SpecError(
            f"{_quote(written)} is a strict inequality; {region} must be closed",
            where,
            path or None,
            f"Write {_quote(fixed)}.",
        )
    if op.text == "!=":
        raise SpecError(
            f"{_quote(written)} uses '!=', which describes an open set; {region} must be closed",
            where,
            path or None,
            "Use '<=', '>=' or '==' (a closed region cannot leave out a single point).",
        )
    if op.text == "=":
        fixed = (text[: op.offset] + "==" + text[op.offset + 1 :]).strip()
        raise SpecError(
            f"{_quote(written)} uses '=', which is not a comparison",
            where,
            path or None,
            f"For equality write {_quote(fixed)}; for a bound write '<=' or '>='.",
        )
