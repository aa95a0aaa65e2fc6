"""Shape checks shared by every section: a node is a mapping, a list or a single value; a mapping
has only allowed keys and all required ones; and the `_Context` that records where each key was.
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping

from ...foundation.errors import Location, SpecError
from ..yaml_nodes import YMap, YNode, YScalar, YSeq, kind_of, quoted


class _Context:
    """What the builder accumulates while it walks the tree: the source and every place seen."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.locations: list[tuple[str, Location]] = []

    def visit(self, path: str, node: YNode) -> None:
        self.locations.append((path, node.location))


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


def _check_keys(node: YMap, path: str, allowed: tuple[str, ...], required: Mapping[str, str]) -> None:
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
    for name, example in required.items():
        value = node.get(name)
        if value is None:
            where = f" in {path}" if path else ""
            raise SpecError(
                f"missing required key {name!r}{where}",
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


def _present(node: YMap, key: str) -> YNode:
    """The value of a required key, unvisited (for a reader that records its own location)."""
    value = node.get(key)
    assert value is not None  # _check_keys has named missing required keys
    return value


def _required(node: YMap, key: str, path: str, ctx: _Context) -> YNode:
    value = _present(node, key)
    ctx.visit(path, value)
    return value
