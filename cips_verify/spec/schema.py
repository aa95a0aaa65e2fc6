"""The located YAML tree -> a validated `Spec`: keys, types, ranges, exact numbers.

Each check says what is wrong, where (file:line:col and the dotted key path), why, and what to
write instead, because the person reading the message is an engineer with the file open, not a
developer with a traceback. Unknown keys get a "did you mean" since a misspelt optional key
(`takes_efect`) would otherwise be silently ignored and change the meaning of the spec.

Only the shape is checked here; properties that need the model (the weighted norm is positive
definite, the reset point is admissible, a modulus is a modulus) are checked by `model`.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Mapping
from fractions import Fraction

import sympy

from ..errors import Location, SpecError
from .expr import parse_constraint, parse_expression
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
    SosSpec,
    SpaceSpec,
    Spec,
    TimingSpec,
    TrajectorySpec,
)
from .yaml_nodes import TIMESTAMP_TAG, YMap, YNode, YScalar, YSeq, kind_of, quoted

NAME_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9_-]{0,63}")
COORDINATE_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,31}")
MAX_COORDINATES = 16
MAX_DRIFT_SOURCES = 16
NORMS = ("euclidean", "max", "sum")
COMBINES = ("sum", "max", "orthogonal")
TAKES_EFFECT = ("on_completion", "next_sample")
SOS_DEGREES = (2, 4, 6, 8)  # beyond 8 the Gram matrices outgrow a 2-core machine

_TOP_KEYS = (
    "cips", "name", "summary", "space", "admissible", "drift", "timing", "regeneration",
    "trajectory", "window", "claims", "sos",
)  # fmt: skip
_TOP_REQUIRED = {
    "cips": f"cips: {FORMAT_VERSION}",
    "name": "name: my-system",
    "space": "space: {coordinates: [gap]}",
    "admissible": "admissible: [gap >= 3]",
    "timing": "timing: {sample_period: 0.3, latency: 0.1}",
    "regeneration": "regeneration: {reset: {gap: 20}}",
    "window": "window: 100",
}


class _Context:
    """What the builder accumulates while it walks the tree: the source and every place seen."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.locations: list[tuple[str, Location]] = []

    def visit(self, path: str, node: YNode) -> None:
        self.locations.append((path, node.location))


# -- generic shape checks ------------------------------------------------------------------------


def _mapping(node: YNode, path: str, example: str) -> YMap:
    if not isinstance(node, YMap):
        raise SpecError(
            f"expected a mapping of keys, found {kind_of(node)}",
            node.location,
            path,
            f"Write e.g. '{example}'.",
        )
    return node


def _sequence(node: YNode, path: str, example: str) -> YSeq:
    if not isinstance(node, YSeq):
        raise SpecError(
            f"expected a list, found {kind_of(node)}",
            node.location,
            path,
            f"Write e.g. '{example}'.",
        )
    return node


def _scalar(node: YNode, path: str, example: str) -> YScalar:
    if not isinstance(node, YScalar):
        raise SpecError(
            f"expected a single value, found {kind_of(node)}",
            node.location,
            path,
            f"Write e.g. '{example}'.",
        )
    if node.is_null:
        raise SpecError("has no value", node.location, path, f"Write e.g. '{example}'.")
    return node


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _check_keys(
    node: YMap, path: str, allowed: tuple[str, ...], required: Mapping[str, str]
) -> None:
    """Refuse unknown keys (with a suggestion) and name the first missing required key."""
    for key, _ in node.items:
        if key.text in allowed:
            continue
        matches = difflib.get_close_matches(key.text, allowed, n=1, cutoff=0.6)
        hint = f"Did you mean {matches[0]!r}? " if matches else ""
        if "(" in key.text or ")" in key.text:
            hint = (
                "This looks like the rest of an expression that YAML split at a comma inside "
                '{...} or [...]; quote the expression, e.g. "max(a, b)". '
            )
        where = f" in {path}" if path else ""
        raise SpecError(
            f"unknown key {quoted(key.text)}{where}",
            key.location,
            _join(path, key.text),
            f"{hint}Allowed keys: {', '.join(allowed)}.",
        )
    for key, example in required.items():
        value = node.get(key)
        if value is None:
            where = f" in {path}" if path else ""
            raise SpecError(
                f"missing required key {key!r}{where}",
                node.location,
                path or None,
                f"Add e.g. '{example}'.",
            )


def _optional(node: YMap, key: str) -> YNode | None:
    """The value of an optional key; an empty value (`key:`) counts as absent."""
    value = node.get(key)
    if isinstance(value, YScalar) and value.is_null:
        return None
    return value


def _required(node: YMap, key: str, path: str, ctx: _Context) -> YNode:
    value = node.get(key)
    assert value is not None  # _check_keys has named missing required keys
    ctx.visit(path, value)
    return value


# -- numbers, expressions, constraints -----------------------------------------------------------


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


def _expression(
    node: YNode, path: str, variables: Mapping[str, sympy.Symbol], example: str
) -> tuple[sympy.Expr, str]:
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


def _constraint(
    node: YNode, path: str, variables: Mapping[str, sympy.Symbol], ctx: _Context
) -> Constraint:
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
        raise SpecError(
            "the list of constraints is empty", node.location, path, f"Write e.g. '[{first} >= 0]'."
        )
    return tuple(_constraint(item, f"{path}[{i}]", variables, ctx) for i, item in enumerate(items))


# -- sections ------------------------------------------------------------------------------------


def _version(node: YNode, ctx: _Context) -> int:
    ctx.visit("cips", node)
    value, text = _number(node, "cips", str(FORMAT_VERSION))
    if value.denominator != 1 or value < 1:
        raise SpecError(
            f"{quoted(text)} is not a format version",
            node.location,
            "cips",
            f"Write 'cips: {FORMAT_VERSION}'.",
        )
    if value != FORMAT_VERSION:
        raise SpecError(
            f"this file uses format version {value}, but this tool reads version {FORMAT_VERSION}",
            node.location,
            "cips",
            "Upgrade cips-verify, or rewrite the spec in version 1.",
        )
    return FORMAT_VERSION


def _name(node: YNode, ctx: _Context) -> str:
    ctx.visit("name", node)
    text = _scalar(node, "name", "name: my-system").text.strip()
    if not NAME_PATTERN.fullmatch(text):
        raise SpecError(
            f"{quoted(text)} is not a valid name: it must start with a letter and use only "
            "letters, digits, '_' and '-' (at most 64 characters), because it prefixes generated "
            "C names",
            node.location,
            "name",
            "Write e.g. 'name: v2v-platoon'.",
        )
    return text


def _summary(top: YMap, ctx: _Context) -> str:
    node = _optional(top, "summary")
    if node is None:
        return ""
    ctx.visit("summary", node)
    return _scalar(node, "summary", "summary: what this system is").text.strip()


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
                f"{name!r} is reserved (s: time since reset, h: elapsed time, and the functions "
                "sqrt, abs, max, min)",
                item.location,
                item_path,
                f"Rename the coordinate, e.g. '{name}_'.",
            )
        if name in names:
            raise SpecError(
                f"coordinate {name!r} is listed twice", item.location, item_path, "List it once."
            )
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
    identity = (
        "["
        + ", ".join(
            "[" + ", ".join("1" if i == j else "0" for j in range(n)) + "]" for i in range(n)
        )
        + "]"
    )
    if isinstance(node, YScalar):
        kind = node.text.strip()
        if kind in NORMS:
            return NormSpec(kind)  # type: ignore[arg-type]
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
    return NormSpec(
        "weighted", _matrix(_required(norm, "weighted", f"{path}.weighted", ctx), n, identity, ctx)
    )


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
                    f"the matrix is not symmetric: entry [{i}][{j}] is {matrix[i][j]} but "
                    f"[{j}][{i}] is {matrix[j][i]}",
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
    symbols = tuple(sympy.Symbol(name, real=True) for name in coordinates)
    variables = dict(zip(coordinates, symbols))
    units = _units(space, coordinates, ctx)
    norm = _norm(space, coordinates, ctx)
    domain: tuple[Constraint, ...] = ()
    domain_node = _optional(space, "domain")
    if domain_node is not None:
        ctx.visit("space.domain", domain_node)
        domain = _constraints(domain_node, "space.domain", variables, ctx, empty=True)
    return SpaceSpec(coordinates, symbols, norm, units, domain)


def _drift(node: YNode, path: str, ctx: _Context) -> Drift:
    """A modulus of continuity w(h): `lipschitz`, `modulus` or a `combine` of sources."""
    drift = _mapping(node, path, "drift: {lipschitz: 8.5}")
    _check_keys(drift, path, ("lipschitz", "modulus", "combine", "sources"), {})
    forms = [key for key in ("lipschitz", "modulus", "combine") if drift.get(key) is not None]
    if len(forms) != 1:
        found = "none of them" if not forms else " and ".join(repr(f) for f in forms)
        raise SpecError(
            "a drift bound gives exactly one of 'lipschitz', 'modulus' or 'combine', found "
            f"{found}",
            drift.location,
            path,
            "Write e.g. '{lipschitz: 8.5}' or '{modulus: \"max(0.55*h, 0.95*sqrt(h))\"}'.",
        )
    form = forms[0]
    if form != "combine" and drift.get("sources") is not None:
        raise SpecError(
            "'sources' belongs to a combined drift",
            drift.location,
            f"{path}.sources",
            "Write '{combine: sum, sources: [...]}' or remove 'sources'.",
        )
    value = _required(drift, form, f"{path}.{form}", ctx)
    if form == "lipschitz":
        constant, text = _number(value, f"{path}.lipschitz", "8.5")
        if constant <= 0:
            raise SpecError(
                f"{_shown(text, constant)} is not a positive Lipschitz constant",
                value.location,
                f"{path}.lipschitz",
                "Write the largest rate of change in the space's norm per second, e.g. 8.5.",
            )
        return Drift(sympy.Rational(constant.numerator, constant.denominator) * H, constant,
                     f"lipschitz {text}", drift.location)  # fmt: skip
    if form == "modulus":
        modulus, text = _expression(value, f"{path}.modulus", {"h": H}, "max(0.55*h, 0.95*sqrt(h))")
        if H not in modulus.free_symbols:
            raise SpecError(
                f"the modulus {quoted(text)} does not depend on h",
                value.location,
                f"{path}.modulus",
                f"A modulus w(h) bounds the change over a time h; for a constant rate write "
                f"'{{lipschitz: {text}}}'.",
            )
        return Drift(modulus, None, text, drift.location)
    return _combined(drift, value, path, ctx)


def _combined(drift: YMap, kind_node: YNode, path: str, ctx: _Context) -> Drift:
    kind = _scalar(kind_node, f"{path}.combine", "sum").text.strip()
    if kind not in COMBINES:
        matches = difflib.get_close_matches(kind, COMBINES, n=1, cutoff=0.6)
        guess = f"Did you mean {matches[0]!r}? " if matches else ""
        raise SpecError(
            f"unknown way to combine drifts {quoted(kind)}",
            kind_node.location,
            f"{path}.combine",
            f"{guess}Write sum, max or orthogonal.",
        )
    sources_node = drift.get("sources")
    if sources_node is None:
        raise SpecError(
            "a combined drift needs 'sources'",
            drift.location,
            path,
            "Write e.g. '{combine: sum, sources: [{lipschitz: 1}, {lipschitz: 2}]}'.",
        )
    ctx.visit(f"{path}.sources", sources_node)
    items = _sequence(sources_node, f"{path}.sources", "[{lipschitz: 1}, {lipschitz: 2}]").items
    if not items or len(items) > MAX_DRIFT_SOURCES:
        raise SpecError(
            f"a combined drift needs 1 to {MAX_DRIFT_SOURCES} sources, found {len(items)}",
            sources_node.location,
            f"{path}.sources",
            "Write e.g. 'sources: [{lipschitz: 1}, {lipschitz: 2}]'.",
        )
    sources = []
    for i, item in enumerate(items):
        item_path = f"{path}.sources[{i}]"
        ctx.visit(item_path, item)
        sources.append(_drift(item, item_path, ctx))
    moduli = [source.modulus for source in sources]
    if kind == "sum":
        modulus = sympy.Add(*moduli)
    elif kind == "max":
        modulus = sympy.Max(*moduli)
    else:
        modulus = sympy.sqrt(sympy.Add(*(w**2 for w in moduli)))
    text = f"{kind}({', '.join(source.text for source in sources)})"
    return Drift(modulus, None, text, drift.location)


def _admissible(
    node: YNode, variables: Mapping[str, sympy.Symbol], ctx: _Context
) -> tuple[AdmissibleEntry, ...]:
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
        _check_keys(
            item, path, ("constraint", "drift"), {"constraint": f"constraint: {first} >= 0"}
        )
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


def _timing(node: YNode, ctx: _Context) -> TimingSpec:
    timing = _mapping(node, "timing", "timing: {sample_period: 0.3, latency: 0.1}")
    _check_keys(
        timing, "timing", ("sample_period", "latency", "takes_effect"),
        {"sample_period": "sample_period: 0.3", "latency": "latency: 0.1"},
    )  # fmt: skip
    period_node = _required(timing, "sample_period", "timing.sample_period", ctx)
    period, text = _number(period_node, "timing.sample_period", "0.3")
    if period <= 0:
        raise SpecError(
            f"{_shown(text, period)} is not a positive duration",
            period_node.location,
            "timing.sample_period",
            "Write the sampling period in seconds, e.g. 0.3.",
        )
    latency_node = _required(timing, "latency", "timing.latency", ctx)
    latency, text = _number(latency_node, "timing.latency", "0.1")
    if latency < 0:
        raise SpecError(
            f"{_shown(text, latency)} is a negative latency",
            latency_node.location,
            "timing.latency",
            "Write the time from a regeneration request to its effect in seconds (0 or more), "
            "e.g. 0.1.",
        )
    takes_effect = "on_completion"
    effect_node = _optional(timing, "takes_effect")
    if effect_node is not None:
        ctx.visit("timing.takes_effect", effect_node)
        takes_effect = _scalar(effect_node, "timing.takes_effect", "on_completion").text.strip()
        if takes_effect not in TAKES_EFFECT:
            matches = difflib.get_close_matches(takes_effect, TAKES_EFFECT, n=1, cutoff=0.6)
            guess = f"Did you mean {matches[0]!r}? " if matches else ""
            raise SpecError(
                f"unknown value {quoted(takes_effect)}",
                effect_node.location,
                "timing.takes_effect",
                f"{guess}Write on_completion (the default) or next_sample.",
            )
    return TimingSpec(period, latency, takes_effect)  # type: ignore[arg-type]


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
    _check_keys(
        trajectory, "trajectory", coordinates, {c: f'{c}: "20 - 8.5*s"' for c in coordinates}
    )
    components, texts = [], []
    for coordinate in coordinates:
        path = f"trajectory.{coordinate}"
        value = _required(trajectory, coordinate, path, ctx)
        expr, text = _expression(value, path, {"s": S}, "20 - 8.5*s")
        components.append(expr)
        texts.append(text)
    return TrajectorySpec(tuple(components), tuple(texts), trajectory.location)


def _window(node: YNode, ctx: _Context) -> Fraction:
    ctx.visit("window", node)
    window, text = _number(node, "window", "100")
    if window <= 0:
        raise SpecError(
            f"{_shown(text, window)} is not a positive duration",
            node.location,
            "window",
            "Write the length T of the operational window [0, T] in seconds, e.g. 100.",
        )
    return window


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


def build_spec(top: YMap, source: str) -> Spec:
    """Validate the located tree of one spec file and build the `Spec`."""
    ctx = _Context(source)
    # A newer version may have new keys: say so before calling them unknown. Without `cips`,
    # the key check comes first so that a misspelt `cps:` gets its "did you mean".
    version_node = top.get("cips")
    if version_node is not None:
        _version(version_node, ctx)
    _check_keys(top, "", _TOP_KEYS, _TOP_REQUIRED)
    version = FORMAT_VERSION
    name = _name(top.get("name"), ctx)  # type: ignore[arg-type]
    summary = _summary(top, ctx)
    space = _space(_required(top, "space", "space", ctx), ctx)
    variables = dict(zip(space.coordinates, space.symbols))
    admissible = _admissible(_required(top, "admissible", "admissible", ctx), variables, ctx)
    drift = None
    drift_node = _optional(top, "drift")
    if drift_node is not None:
        ctx.visit("drift", drift_node)
        drift = _drift(drift_node, "drift", ctx)
    else:
        for i, entry in enumerate(admissible):
            if entry.drift is None:
                raise SpecError(
                    f"no drift bound for admissible[{i}] ({quoted(entry.constraint.text)})",
                    entry.constraint.location,
                    "drift",
                    "Add a top-level 'drift: {lipschitz: 8.5}', or give every admissible entry "
                    "its own: '- {constraint: ..., drift: {lipschitz: 8.5}}'.",
                )
    timing = _timing(_required(top, "timing", "timing", ctx), ctx)
    reset = _reset(_required(top, "regeneration", "regeneration", ctx), variables, ctx)
    trajectory = None
    trajectory_node = _optional(top, "trajectory")
    if trajectory_node is not None:
        ctx.visit("trajectory", trajectory_node)
        trajectory = _trajectory(trajectory_node, space.coordinates, ctx)
    window = _window(top.get("window"), ctx)  # type: ignore[arg-type]
    claims: tuple[Claim, ...] = ()
    claims_node = _optional(top, "claims")
    if claims_node is not None:
        ctx.visit("claims", claims_node)
        claims = _claims(claims_node, variables, ctx)
    sos = None
    sos_node = _optional(top, "sos")
    if sos_node is not None:
        ctx.visit("sos", sos_node)
        sos = _sos(sos_node, space.coordinates, ctx)
    return Spec(
        version=version,
        name=name,
        summary=summary,
        space=space,
        admissible=admissible,
        drift=drift,
        timing=timing,
        reset=reset,
        window=window,
        trajectory=trajectory,
        claims=claims,
        sos=sos,
        source=source,
        locations=tuple(ctx.locations),
    )
