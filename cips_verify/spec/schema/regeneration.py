"""What a regeneration does: `regeneration.reset` (a point or a closed set) and the
`trajectory` followed from it, in s, the time since the last reset.
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy

from ...foundation.errors import SpecError
from ..types import ResetSpec, S, TrajectorySpec
from ..yaml_nodes import YMap, YNode, YSeq, kind_of
from .nodes import _check_keys, _Context, _mapping, _required
from .values import _constraints, _expression, _number


def _reset(node: YNode, variables: Mapping[str, sympy.Symbol], ctx: _Context) -> ResetSpec:
    coordinates = tuple(variables)
    point_example = "{" + ", ".join(f"{c}: 0" for c in coordinates) + "}"
    regeneration = _mapping(node, "regeneration", f"regeneration: {{reset: {point_example}}}")
    _check_keys(regeneration, "regeneration", ("reset",), {"reset": f"reset: {point_example}"})
    reset = _required(regeneration, "reset", "regeneration.reset", ctx)
    if isinstance(reset, YSeq):
        constraints = _constraints(reset, "regeneration.reset", variables, ctx, empty=False)
        return ResetSpec(None, constraints, reset.location)
    if not isinstance(reset, YMap):
        raise SpecError(
            f"a reset is a point or a list of constraints, found {kind_of(reset)}",
            reset.location,
            "regeneration.reset",
            f"Write e.g. 'reset: {point_example}' or 'reset: [{coordinates[0]} >= 0]'.",
        )
    _check_keys(reset, "regeneration.reset", coordinates, {c: f"{c}: 0" for c in coordinates})
    point = []
    for coordinate in coordinates:
        path = f"regeneration.reset.{coordinate}"
        point.append(_number(_required(reset, coordinate, path, ctx), path, "0")[0])
    return ResetSpec(tuple(point), (), reset.location)


def _trajectory(node: YNode, coordinates: tuple[str, ...], ctx: _Context) -> TrajectorySpec:
    example = "{" + ", ".join(f'{c}: "20 - 8.5*s"' for c in coordinates) + "}"
    trajectory = _mapping(node, "trajectory", f"trajectory: {example}")
    _check_keys(trajectory, "trajectory", coordinates, {c: f'{c}: "20 - 8.5*s"' for c in coordinates})
    components, texts = [], []
    for coordinate in coordinates:
        path = f"trajectory.{coordinate}"
        value = _required(trajectory, coordinate, path, ctx)
        expr, text = _expression(value, path, {"s": S}, "20 - 8.5*s")
        components.append(expr)
        texts.append(text)
    return TrajectorySpec(tuple(components), tuple(texts), trajectory.location)
