"""The kernel's own reader of a spec: YAML text -> `Spec`, exact numbers, polynomials (`expressions`).

Independent of `cips_verify.spec` on purpose (a second reading): pyyaml's
BaseLoader gives every scalar as the text the user wrote, so `5.55` becomes Fraction(111, 20)
without a float ever existing; expressions are read by the kernel's small whitelisting parser
(`expressions`: numbers, coordinate names, `+ - * /` with division by numbers, `**` with a
non-negative integer exponent, parentheses, sqrt of a number) into polynomials over the
rationals; a drift is read by `modulus` (L h, sigma sqrt(h), their max and sum) and a flow by
`dynamics`. Anything else (max or sqrt of a coordinate in a constraint, an equality constraint,
an orthogonal combination of drifts) raises `Unsupported`: the kernel then says which statements
it cannot build, never guesses.

A polynomial is {exponents: coefficient}, one exponent per coordinate; the names of the
spec are data here, never identifiers of the kernel.

The YAML is read as `check` reads it, or refused (`Refused`) where `check` refuses it, so that
no certificate can be held against a meaning `check` never gave the text (`document`): pyyaml's
parser gives the events (the same scanner: a leading BOM, CRLF, control characters are treated
alike), and the kernel builds the tree itself, refusing what check refuses: anchors and
aliases, tags other than YAML's standard ones, keys that are not text (`1:`, `true:`, the merge
key `<<`), duplicate keys, several documents, an empty document, a top level that is not a
mapping, nesting deeper than 64, a text of more than a million characters, a key check does not
know in a mapping the kernel reads, a missing required key, a version other than 1. A scalar stays the
text the user wrote; one YAML reads as a date is no number (check refuses it in an expression).
"""

from __future__ import annotations

from typing import Any
from dataclasses import dataclass
from fractions import Fraction

import yaml
from yaml.events import (
    AliasEvent,
    CollectionStartEvent,
    DocumentStartEvent,
    Event,
    MappingEndEvent,
    MappingStartEvent,
    NodeEvent,
    ScalarEvent,
    SequenceEndEvent,
)
from yaml.nodes import ScalarNode

from . import dynamics, modulus
from .expressions import constraint, polynomial
from .poly import Poly, Unsupported, number


class Refused(ValueError):
    """The spec's text is not a document `check` accepts (check exits 3 on it)."""


_YAML = "tag:yaml.org,2002:"
_STANDARD = frozenset(_YAML + n for n in ("str", "int", "float", "bool", "null", "timestamp", "value", "merge", "map", "seq"))
MAX_DEPTH = 64  # check's limit
MAX_CHARACTERS = 1_000_000  # check's limit


@dataclass(frozen=True, slots=True)
class Dated:
    """A scalar YAML resolves as a timestamp (`2024-01-02`): text, but never a number here."""

    text: str


@dataclass(frozen=True, slots=True)
class _Text:
    tag: str  # as check's composer resolves it
    text: str


def _at(event: Event) -> str:
    return f"at line {event.start_mark.line + 1}, column {event.start_mark.column + 1}"


def _value(item: object) -> object:
    """A scalar as the rest of the reader sees it: its text, None for null, `Dated` for a date."""
    if not isinstance(item, _Text):
        return item
    return None if item.tag == _YAML + "null" else Dated(item.text) if item.tag == _YAML + "timestamp" else item.text


@dataclass(slots=True)
class _Open:
    """A mapping or sequence being built; a mapping's key waits for its value."""

    value: dict[str, Any] | list[Any]
    key: str | None = None

    def add(self, item: object, event: Event) -> None:
        if isinstance(self.value, list):
            self.value.append(_value(item))
        elif self.key is not None:  # an empty value stays None until `_nulls` reads it
            self.value[self.key] = _value(item)
            self.key = None
        elif not isinstance(item, _Text) or item.tag != _YAML + "str":
            raise Refused(f"a key that is not a name {_at(event)} (check refuses it; the merge key '<<' too)")
        elif item.text in self.value:
            raise Refused(f"the duplicate key {item.text!r} {_at(event)} (check refuses duplicate keys)")
        else:
            self.key = item.text


def _event(event: Event, depth: int) -> None:
    """Refuse what check's composer refuses at this event."""
    if isinstance(event, AliasEvent):
        raise Refused(f"an alias '*{event.anchor}' {_at(event)} (check refuses anchors and aliases)")
    if event.anchor is not None:
        raise Refused(f"an anchor '&{event.anchor}' {_at(event)} (check refuses anchors and aliases)")
    if event.tag is not None and event.tag != "!" and event.tag not in _STANDARD:
        raise Refused(f"the tag {event.tag!r} {_at(event)} (check refuses tags other than YAML's standard ones)")
    if depth > MAX_DEPTH:
        raise Refused(f"nesting deeper than {MAX_DEPTH} {_at(event)}")


def _dates(node: object, where: str) -> None:
    """Refuse a date where check reads a number or an expression (everywhere but the texts)."""
    if isinstance(node, Dated):
        raise Refused(f"{where}: YAML reads {node.text!r} as a date (check refuses it; quote it for arithmetic)")
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for key, value in items:
        if f"{where}.{key}" not in (".name", ".summary", ".space.units"):
            _dates(value, f"{where}.{key}")


# the keys whose empty value check reads as absent; an empty value anywhere else it refuses
OPTIONAL = (
    ".summary",
    ".drift",
    ".dynamics",
    ".trajectory",
    ".claims",
    ".sos",
    ".space.units",
    ".space.norm",
    ".space.domain",
    ".timing.takes_effect",
    ".admissible[].drift",
    ".sos.degree",
    ".dynamics.inputs",
    ".dynamics.disturbances",
    ".dynamics.certificate",
    ".dynamics.operating",
    ".dynamics.operating.box",
    ".dynamics.operating.invariant",
)


def _nulls(node: object, where: str) -> None:
    """Drop the empty values check reads as absent, refuse every other one (check: 'has no value')."""
    if isinstance(node, dict):
        for key in list(node):
            path = f"{where}.{key}"
            if node[key] is None and path in OPTIONAL:
                del node[key]
            elif node[key] is None:
                raise Refused(f"{path[1:]} has no value (check refuses an empty value there)")
            else:
                _nulls(node[key], path)
    elif isinstance(node, list):
        for item in node:
            if item is None:
                raise Refused(f"{where[1:]} holds an empty item (check refuses it)")
            _nulls(item, f"{where}[]")


def document(text: str) -> dict[str, Any]:
    """The spec's YAML as a tree of dicts, lists, texts and None, read as check reads it."""
    if len(text) > MAX_CHARACTERS:
        raise Refused(f"the text has more than {MAX_CHARACTERS} characters")
    stack: list[_Open] = []
    item: dict[str, Any] | list[Any] | _Text
    resolver, documents, root = yaml.resolver.Resolver(), 0, None
    try:
        for event in yaml.parse(text, Loader=yaml.SafeLoader):
            documents += isinstance(event, DocumentStartEvent)
            if documents > 1:
                raise Refused(f"a second YAML document {_at(event)}")
            if isinstance(event, NodeEvent):
                _event(event, len(stack) + 1)
            if isinstance(event, CollectionStartEvent):
                stack.append(_Open({} if isinstance(event, MappingStartEvent) else []))
                continue
            if isinstance(event, MappingEndEvent | SequenceEndEvent):
                item = stack.pop().value
            elif isinstance(event, ScalarEvent):
                tag = event.tag if event.tag not in (None, "!") else resolver.resolve(ScalarNode, event.value, event.implicit)
                item = _Text(tag, event.value)
            else:
                continue
            if stack:
                stack[-1].add(item, event)
            else:
                root = item
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise Refused(f"invalid YAML{where}: {getattr(exc, 'problem', None) or type(exc).__name__}") from None
    if not isinstance(root, dict):
        raise Refused("the top level is not a mapping of keys, or the document is empty")
    _dates(root, "")
    _nulls(root, "")
    return root


@dataclass(frozen=True, slots=True)
class Constraint:
    text: str
    g: Poly  # the constraint is g >= 0
    drift: modulus.Form | None  # its own drift bound (correction E5) as a `modulus.Form`; None: the spec's, or unread
    own: bool = False  # the entry has a drift of its own (then a None `drift` is one the kernel does not read)


@dataclass(frozen=True, slots=True)
class Spec:
    name: str
    coordinates: tuple[str, ...]
    norm: str  # euclidean | max | sum | weighted
    weights: tuple[tuple[Fraction, ...], ...] | None
    domain: tuple[Poly, ...]
    constraints: tuple[Constraint, ...]
    drift: modulus.Form | None  # None: per constraint (E5) or not read by the kernel
    several_drifts: bool
    dt: Fraction
    latency: Fraction
    next_sample: bool
    reset: tuple[Fraction, ...] | None
    reset_set: tuple[Poly, ...] | None  # a reset set's constraints (each p >= 0), when the reset is not a point
    trajectory: tuple[Poly, ...] | None  # each coordinate as a polynomial in s (one variable)
    trajectory_forms: tuple[modulus.Form, ...] | None  # or each as a `modulus.Form` in s (C(0) = 0)
    has_trajectory: bool
    claimed_region: tuple[str, ...] | None
    claimed_trigger: Fraction | None
    dynamics: dynamics.Dynamics | None = None  # the drift bound is derived from it (check's drift.dynamics)
    noise: Fraction | None = None  # sigma of the top-level drift's brownian source (then `drift` is the rest)
    risk: Fraction | None = None  # the allowed probability that one life leaves A, with noise only
    window: Fraction | None = None  # the operational window T (bounds a closed-loop life's samples under noise)


def _number(text: object) -> Fraction:
    """An exact rational as check reads one: a literal (`2.5e-1`) or a constant expression
    (`17/5`, `2 - 1`)."""
    try:
        return number(text)
    except Unsupported:
        if not isinstance(text, str):
            raise
        value = polynomial(text, ())
        if set(value) - {()}:
            raise
        return value.get((), Fraction(0))


def _drift(drift: object) -> modulus.Form | None:
    """A drift bound as a `modulus.Form` (None: a form the kernel does not read)."""
    if not isinstance(drift, dict) or set(drift) not in ({"lipschitz"}, {"modulus"}, {"combine", "sources"}, {"brownian"}):
        raise Refused(f"the drift {drift!r} (check requires exactly one of lipschitz, modulus, or combine with sources)")
    try:
        if isinstance(drift, dict) and set(drift) == {"brownian"}:
            raise Unsupported("a brownian source below the top-level drift")
        if isinstance(drift, dict) and set(drift) == {"lipschitz"}:
            if _number(drift["lipschitz"]) <= 0:
                raise Refused(f"lipschitz: {drift['lipschitz']} (check requires a positive Lipschitz constant)")
            return ((_number(drift["lipschitz"]), Fraction(0)),)
        if isinstance(drift, dict) and set(drift) == {"modulus"}:
            return modulus.parse(drift["modulus"])
        if isinstance(drift, dict) and set(drift) == {"combine", "sources"} and isinstance(drift["sources"], list):
            sources = [_drift(source) for source in drift["sources"]]
            forms = [form for form in sources if form is not None]
            return None if len(forms) < len(sources) else modulus.combine(_word(drift["combine"]), forms)
    except Unsupported:
        return None
    return None


def _noise(drift: object) -> tuple[modulus.Form | None, Fraction | None]:
    """The top-level drift's deterministic part (a `modulus.Form`) and the scale sigma of its
    brownian source, as check reads them: one source of noise, in a sum, positive."""
    sources = drift.get("sources") if isinstance(drift, dict) and set(drift) == {"combine", "sources"} else None
    noisy = [x for x in sources if isinstance(x, dict) and "brownian" in x] if isinstance(sources, list) else []
    if not noisy or not isinstance(drift, dict) or not isinstance(sources, list):  # noisy: drift is a dict of sources
        return _drift(drift), None
    if _word(drift["combine"]) != "sum" or len(noisy) > 1 or set(noisy[0]) != {"brownian"}:
        raise Refused("a brownian source that is not the one noise of a 'combine: sum' drift (check refuses it)")
    sigma = _number(noisy[0]["brownian"])
    if sigma <= 0:
        raise Refused(f"brownian: {noisy[0]['brownian']} (check requires a positive noise scale)")
    rest = [x for x in sources if x is not noisy[0]]
    return (_drift({"combine": "sum", "sources": rest}) if rest else ((Fraction(0), Fraction(0)),)), sigma


def _risk(data: dict[str, Any], noise: Fraction | None) -> Fraction | None:
    """`risk`, required with noise and refused without it, strictly between 0 and 1 (check's rules)."""
    if "risk" not in data:
        if noise is not None:
            raise Refused("a drift with a brownian source and no 'risk' (check requires one)")
        return None
    if noise is None:
        raise Refused("'risk' without a brownian source (check refuses it)")
    risk = _number(data["risk"])
    if not 0 < risk < 1:
        raise Refused(f"risk: {data['risk']} (check requires 0 < risk < 1)")
    return risk


def _word(value: object, allowed: tuple[str, ...] | None = None) -> str:
    """A name or keyword as check reads it (spec/schema: the scalar's text, stripped): a
    quoted ' next_sample ' is next_sample to check, so it must be to the kernel too (read as
    written, it was on_completion: the kernel derived the statements of the other semantics, a
    true certificate failed and one forged with the smaller radius would have re-verified)."""
    if not isinstance(value, str):
        raise Unsupported(f"{value!r} is not a name")
    text = value.strip()
    if allowed is not None and text not in allowed:
        raise Unsupported(f"{text!r} is none of {', '.join(allowed)}")
    return text


# the keys check allows in the mappings the kernel reads (check refuses any other: `_keys`)
KEYS = {
    "": (
        "cips",
        "name",
        "summary",
        "space",
        "admissible",
        "drift",
        "timing",
        "regeneration",
        "trajectory",
        "window",
        "claims",
        "sos",
        "dynamics",
        "risk",
    ),
    "space": ("coordinates", "units", "norm", "domain"),
    "timing": ("sample_period", "latency", "takes_effect"),
    "regeneration": ("reset",),
    "claims": ("robust_region", "trigger_time"),
    "admissible[]": ("constraint", "drift"),
}


def _keys(mapping: object, where: str, allowed: tuple[str, ...]) -> None:
    if isinstance(mapping, dict) and set(mapping) - set(allowed):
        raise Refused(
            f"the key {sorted(set(mapping) - set(allowed))[0]!r} in {where or 'the top level'} (check allows "
            f"only {', '.join(allowed)})"
        )


def read(text: str) -> Spec:
    """The spec's text as the kernel reads it (raises Unsupported or ValueError on what it cannot)."""
    # no object is constructed: every scalar stays its text, read by the kernel's own exact
    # number and expression parsers
    data = document(text)
    missing = [k for k in ("cips", "name", "space", "admissible", "timing", "regeneration", "window") if k not in data]
    if missing:
        raise Refused(f"check requires the keys {', '.join(missing)}")
    if _number(data["cips"]) != 1:
        raise Refused(f"cips: {data['cips']} (check reads format version 1 only)")
    for where, allowed in KEYS.items():
        if where == "admissible[]":
            for entry in data.get("admissible") or []:
                _keys(entry, where, allowed)
        else:
            _keys(data.get(where) if where else data, where, allowed)
    space = data["space"]
    drift, noise = _noise(data["drift"]) if "drift" in data else (None, None)
    names = tuple(_word(n) for n in space["coordinates"])
    norm, weights = space.get("norm", "euclidean"), None
    norm = _word(norm) if isinstance(norm, str) else norm
    if isinstance(norm, dict) and set(norm) == {"weighted"}:
        weights = tuple(tuple(_number(v) for v in row) for row in norm["weighted"])
        norm = "weighted"
    if norm not in ("euclidean", "max", "sum", "weighted"):
        raise Unsupported(f"the norm {norm!r}")
    constraints = []
    for entry in data["admissible"]:
        if isinstance(entry, dict):
            constraints.append(
                Constraint(
                    entry["constraint"],
                    constraint(entry["constraint"], names),
                    _drift(entry.get("drift")) if "drift" in entry else None,
                    "drift" in entry,
                )
            )
        else:
            constraints.append(Constraint(entry, constraint(entry, names), None))
    timing = data["timing"]
    if _number(timing["sample_period"]) <= 0 or _number(timing["latency"]) < 0:
        raise Refused("check requires sample_period > 0 and latency >= 0")
    reset = data["regeneration"]["reset"]
    _keys(reset, "regeneration.reset", names)
    trajectory, forms, has_trajectory = None, None, "trajectory" in data
    if has_trajectory:
        try:
            trajectory = tuple(polynomial(data["trajectory"][n], ("s",)) for n in names)
        except Unsupported:
            forms = _forms([data["trajectory"][n] for n in names])
    claims = data.get("claims", {}) or {}
    system = None
    if "dynamics" in data:
        system = dynamics.read(data["dynamics"], names, tuple(c.g for c in constraints))
    return Spec(
        name=_word(data["name"]),
        coordinates=names,
        norm=norm,
        weights=weights,
        domain=tuple(constraint(c, names) for c in space.get("domain", []) or []),
        constraints=tuple(constraints),
        drift=drift,
        noise=noise,
        risk=_risk(data, noise),
        several_drifts=any(c.own for c in constraints) or not {"drift", "dynamics"} & set(data),
        dt=_number(timing["sample_period"]),
        latency=_number(timing["latency"]),
        next_sample=_word(timing.get("takes_effect", "on_completion"), ("on_completion", "next_sample")) == "next_sample",
        reset=tuple(_number(reset[n]) for n in names) if isinstance(reset, dict) else None,
        reset_set=tuple(constraint(c, names) for c in reset) if isinstance(reset, list) else None,
        trajectory=trajectory,
        trajectory_forms=forms,
        has_trajectory=has_trajectory,
        claimed_region=tuple(claims["robust_region"]) if "robust_region" in claims else None,
        claimed_trigger=_number(claims["trigger_time"]) if "trigger_time" in claims else None,
        dynamics=system,
        window=_number(data["window"]),
    )


def _forms(texts: list[str]) -> tuple[modulus.Form, ...] | None:
    try:
        return tuple(modulus.parse(t, "s") for t in texts)
    except Unsupported:
        return None
