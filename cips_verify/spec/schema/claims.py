"""`claims`: a trigger threshold (robust region) and a trigger time that the spec says are sound;
`obligations.claims` checks them.
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy

from ...foundation.errors import SpecError
from ..types import Claim
from ..yaml_nodes import YNode
from .nodes import _check_keys, _Context, _mapping
from .values import _constraints, _number, _shown


def _claims(node: YNode, variables: Mapping[str, sympy.Symbol], ctx: _Context) -> tuple[Claim, ...]:
    first = next(iter(variables))
    claims = _mapping(node, "claims", f"claims: {{robust_region: [{first} >= 0], trigger_time: 1}}")
    _check_keys(claims, "claims", ("robust_region", "trigger_time"), {})
    result = []
    for key, value in claims.items:
        path = f"claims.{key.text}"
        ctx.visit(path, value)
        if key.text == "robust_region":
            constraints = _constraints(value, path, variables, ctx, empty=False)
            result.append(Claim("robust_region", constraints=constraints, location=value.location))
            continue
        time, text = _number(value, path, "1.9")
        if time < 0:
            raise SpecError(
                f"{_shown(text, time)} is a negative time",
                value.location,
                path,
                "Write the time after each reset at which regeneration is requested, e.g. 1.9.",
            )
        result.append(Claim("trigger_time", value=time, location=value.location))
    return tuple(result)
