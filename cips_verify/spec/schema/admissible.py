"""`admissible`: the closed constraints of the admissible region A, each with an optional drift."""

from __future__ import annotations

from collections.abc import Mapping

import sympy

from ...foundation.errors import SpecError
from ..types import AdmissibleEntry
from ..yaml_nodes import YMap, YNode
from .drift import _drift
from .nodes import _check_keys, _Context, _optional, _sequence
from .values import _constraint


def _admissible(node: YNode, variables: Mapping[str, sympy.Symbol], ctx: _Context) -> tuple[AdmissibleEntry, ...]:
    first = next(iter(variables))
    items = _sequence(node, "admissible", f"admissible: [{first} >= 0]").items
    if not items:
        raise SpecError(
            "the admissible region has no constraints",
            node.location,
            "admissible",
            f"Write e.g. 'admissible: [{first} >= 0]'.",
        )
    entries = []
    for i, item in enumerate(items):
        path = f"admissible[{i}]"
        if not isinstance(item, YMap):
            entries.append(AdmissibleEntry(_constraint(item, path, variables, ctx)))
            continue
        ctx.visit(path, item)
        _check_keys(item, path, ("constraint", "drift"), {"constraint": f"constraint: {first} >= 0"})
        constraint_node = item.get("constraint")
        assert constraint_node is not None
        constraint = _constraint(constraint_node, f"{path}.constraint", variables, ctx)
        drift_node = _optional(item, "drift")
        drift = None
        if drift_node is not None:
            ctx.visit(f"{path}.drift", drift_node)
            drift = _drift(drift_node, f"{path}.drift", ctx)
        entries.append(AdmissibleEntry(constraint, drift))
    return tuple(entries)
