"""`sos`: the degree and the bounding box of the sum-of-squares path."""

from __future__ import annotations

from ...foundation.errors import SpecError
from ..types import SosSpec
from ..yaml_nodes import YNode
from .nodes import _check_keys, _Context, _mapping, _optional, _required, _sequence
from .values import _number, _shown

SOS_DEGREES = (2, 4, 6, 8)  # beyond 8 the Gram matrices outgrow a 2-core machine


def _sos(node: YNode, coordinates: tuple[str, ...], ctx: _Context) -> SosSpec:
    """`sos: {degree: 4, box: {x: [-3, 3], y: [-2, 2]}}`: the SOS path's degree and box X."""
    box_example = "{" + ", ".join(f"{c}: [-1, 1]" for c in coordinates) + "}"
    sos = _mapping(node, "sos", f"sos: {{degree: 4, box: {box_example}}}")
    _check_keys(sos, "sos", ("degree", "box"), {"box": f"box: {box_example}"})
    degree = 4
    degree_node = _optional(sos, "degree")
    if degree_node is not None:
        ctx.visit("sos.degree", degree_node)
        value, text = _number(degree_node, "sos.degree", "4")
        if value not in SOS_DEGREES:
            raise SpecError(
                f"{_shown(text, value)} is not a supported SOS degree",
                degree_node.location,
                "sos.degree",
                f"Write one of {', '.join(map(str, SOS_DEGREES))}; 4 is the usual choice, 6 is tighter and slower.",
            )
        degree = int(value)
    box_node = _required(sos, "box", "sos.box", ctx)
    box = _mapping(box_node, "sos.box", f"box: {box_example}")
    _check_keys(box, "sos.box", coordinates, {c: f"{c}: [-1, 1]" for c in coordinates})
    bounds = []
    for coordinate in coordinates:
        path = f"sos.box.{coordinate}"
        pair = _sequence(_required(box, coordinate, path, ctx), path, "[-1, 1]")
        if len(pair.items) != 2:
            raise SpecError(
                f"expected [lo, hi], found {len(pair.items)} values",
                pair.location,
                path,
                "Write the interval of this coordinate as two numbers, e.g. [-1, 1].",
            )
        lo, lo_text = _number(pair.items[0], f"{path}[0]", "-1")
        hi, hi_text = _number(pair.items[1], f"{path}[1]", "1")
        if lo >= hi:
            raise SpecError(
                f"the interval [{_shown(lo_text, lo)}, {_shown(hi_text, hi)}] is empty or a point",
                pair.location,
                path,
                "Write lo < hi; the box should contain the part of A you care about.",
            )
        bounds.append((lo, hi))
    return SosSpec(degree, tuple(bounds), node.location)
