"""`space`: the coordinates (names, units), the norm of the paper's metric space, the domain."""

from __future__ import annotations

import difflib
import re
from fractions import Fraction


from ...foundation.errors import SpecError
from ...foundation.names import Coordinate
from ..types import RESERVED_NAMES, Constraint, NormKind, NormSpec, SpaceSpec
from ..yaml_nodes import YMap, YNode, YScalar, quoted
from .nodes import _check_keys, _Context, _mapping, _optional, _required, _scalar, _sequence
from .values import _constraints, _number

COORDINATE_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,31}")
MAX_COORDINATES = 64  # exact shapes (balls, boxes, halfspaces) erode in well under a second each at 64
NORMS: tuple[NormKind, ...] = ("euclidean", "max", "sum")


def _coordinates(node: YNode, ctx: _Context) -> tuple[str, ...]:
    path = "space.coordinates"
    items = _sequence(node, path, "coordinates: [gap]").items
    if not items:
        raise SpecError("no coordinates", node.location, path, "Write e.g. 'coordinates: [gap]'.")
    if len(items) > MAX_COORDINATES:
        raise SpecError(
            f"{len(items)} coordinates, more than the {MAX_COORDINATES} supported",
            node.location,
            path,
            "Model fewer quantities.",
        )
    names: list[str] = []
    for i, item in enumerate(items):
        item_path = f"{path}[{i}]"
        ctx.visit(item_path, item)
        name = _scalar(item, item_path, "gap").text.strip()
        if not COORDINATE_PATTERN.fullmatch(name):
            raise SpecError(
                f"{quoted(name)} is not a valid coordinate name: it must start with a letter and "
                "use only letters, digits and '_' (at most 32 characters)",
                item.location,
                item_path,
                "Write e.g. 'gap' or 'c_1'.",
            )
        if name in RESERVED_NAMES:
            raise SpecError(
                f"{name!r} is reserved (s: time since reset, h: elapsed time, and the functions sqrt, abs, max, min)",
                item.location,
                item_path,
                f"Rename the coordinate, e.g. '{name}_'.",
            )
        if name in names:
            raise SpecError(f"coordinate {name!r} is listed twice", item.location, item_path, "List it once.")
        names.append(name)
    return tuple(names)


def _units(space: YMap, coordinates: tuple[str, ...], ctx: _Context) -> tuple[tuple[str, str], ...]:
    node = _optional(space, "units")
    if node is None:
        return ()
    ctx.visit("space.units", node)
    units = _mapping(node, "space.units", f"units: {{{coordinates[0]}: m}}")
    _check_keys(units, "space.units", coordinates, {})
    result = []
    for coordinate in coordinates:
        value = units.get(coordinate)
        if value is not None:
            path = f"space.units.{coordinate}"
            ctx.visit(path, value)
            result.append((coordinate, _scalar(value, path, "m").text.strip()))
    return tuple(result)


def _norm(space: YMap, coordinates: tuple[str, ...], ctx: _Context) -> NormSpec:
    node = _optional(space, "norm")
    if node is None:
        return NormSpec("euclidean")
    path = "space.norm"
    ctx.visit(path, node)
    n = len(coordinates)
    identity = "[" + ", ".join("[" + ", ".join("1" if i == j else "0" for j in range(n)) + "]" for i in range(n)) + "]"
    if isinstance(node, YScalar):
        kind = node.text.strip()
        named = next((k for k in NORMS if k == kind), None)  # the kind as the NormKind it names
        if named is not None:
            return NormSpec(named)
        if kind == "weighted":
            raise SpecError(
                "a weighted norm needs its matrix", node.location, path,
                f"Write 'norm: {{weighted: {identity}}}'.",
            )  # fmt: skip
        matches = difflib.get_close_matches(kind, NORMS + ("weighted",), n=1, cutoff=0.6)
        guess = f"Did you mean {matches[0]!r}? " if matches else ""
        raise SpecError(
            f"unknown norm {quoted(kind)}",
            node.location,
            path,
            f"{guess}Norms: euclidean, max, sum, or {{weighted: <matrix>}}.",
        )
    norm = _mapping(node, path, f"norm: {{weighted: {identity}}}")
    _check_keys(norm, path, ("weighted",), {"weighted": f"weighted: {identity}"})
    return NormSpec("weighted", _matrix(_required(norm, "weighted", f"{path}.weighted", ctx), n, identity, ctx))


def _matrix(node: YNode, n: int, identity: str, ctx: _Context) -> tuple[tuple[Fraction, ...], ...]:
    path = "space.norm.weighted"
    rows = _sequence(node, path, identity).items
    if len(rows) != n:
        raise SpecError(
            f"the matrix has {len(rows)} rows but the space has {n} coordinates",
            node.location, path, f"Write an {n}x{n} matrix, e.g. {identity}.",
        )  # fmt: skip
    matrix: list[list[Fraction]] = []
    places: list[list[YNode]] = []
    for i, row in enumerate(rows):
        row_path = f"{path}[{i}]"
        ctx.visit(row_path, row)
        entries = _sequence(row, row_path, identity).items
        if len(entries) != n:
            raise SpecError(
                f"row {i} has {len(entries)} entries but the space has {n} coordinates",
                row.location, row_path, f"Write an {n}x{n} matrix, e.g. {identity}.",
            )  # fmt: skip
        values = []
        for j, entry in enumerate(entries):
            ctx.visit(f"{row_path}[{j}]", entry)
            values.append(_number(entry, f"{row_path}[{j}]", "1")[0])
        matrix.append(values)
        places.append(list(entries))
    for i in range(n):
        for j in range(i + 1, n):
            if matrix[i][j] != matrix[j][i]:
                raise SpecError(
                    f"the matrix is not symmetric: entry [{i}][{j}] is {matrix[i][j]} but [{j}][{i}] is {matrix[j][i]}",
                    places[j][i].location,
                    f"{path}[{j}][{i}]",
                    "A weighted norm sqrt(x'Wx) uses a symmetric W; make the two entries equal.",
                )
    return tuple(tuple(row) for row in matrix)


def _space(node: YNode, ctx: _Context) -> SpaceSpec:
    space = _mapping(node, "space", "space: {coordinates: [gap]}")
    _check_keys(
        space,
        "space",
        ("coordinates", "units", "norm", "domain"),
        {"coordinates": "coordinates: [gap]"},
    )
    coordinates = _coordinates(_required(space, "coordinates", "space.coordinates", ctx), ctx)
    symbols = tuple(Coordinate(name) for name in coordinates)
    variables = dict(zip(coordinates, symbols))
    units = _units(space, coordinates, ctx)
    norm = _norm(space, coordinates, ctx)
    domain: tuple[Constraint, ...] = ()
    domain_node = _optional(space, "domain")
    if domain_node is not None:
        ctx.visit("space.domain", domain_node)
        domain = _constraints(domain_node, "space.domain", variables, ctx, empty=True)
    return SpaceSpec(coordinates, symbols, norm, units, domain)
