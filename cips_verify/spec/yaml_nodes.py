"""YAML text -> a small tree of scalars, sequences and mappings that remember where they were.

Why not `yaml.safe_load`: it turns `5.55` into a float (the number we must keep exact is gone
before we see it) and forgets line numbers. We let PyYAML *compose* nodes (no object is ever
constructed, so `!!python/object/apply:os.system` cannot run anything) and convert them
ourselves, keeping every scalar's raw text and its 1-based line and column.

Refused, each with the place it happens: tags other than YAML's standard ones, anchors and
aliases (a few lines of aliases expand to gigabytes: the "billion laughs"), duplicate keys,
several documents, an empty document, a top level that is not a mapping, keys that are not
text, and nesting deeper than `MAX_DEPTH` (PyYAML's composer recurses; we stop well before
Python's recursion limit).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

import yaml
from yaml.events import AliasEvent, CollectionStartEvent, ScalarEvent, StreamEndEvent
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from ..foundation.errors import Location, SpecError

MAX_DEPTH = 64  # far deeper than any spec; far below Python's recursion limit

_YAML = "tag:yaml.org,2002:"
STR_TAG = _YAML + "str"
NULL_TAG = _YAML + "null"
BOOL_TAG = _YAML + "bool"
TIMESTAMP_TAG = _YAML + "timestamp"
# The tags PyYAML's safe resolver gives plain YAML, and their explicit forms (`!!str 5`).
_STANDARD_TAGS = frozenset(
    _YAML + name for name in ("str", "int", "float", "bool", "null", "timestamp", "value", "merge", "map", "seq")
)


@dataclass(frozen=True, slots=True)
class YScalar:
    """A scalar with its raw text (never converted: `5.55` stays the string '5.55').

    `text_location` is where `text[0]` sits in the file when the text is a verbatim copy of
    the source (a single-line plain or quoted scalar without escapes), so an error inside an
    expression can point at the offending character; otherwise it is None.
    """

    text: str
    tag: str  # the resolved tag: STR_TAG for `abc` and `"5"`, `...:int` for `5`, NULL_TAG for ``
    location: Location
    text_location: Location | None = None

    @property
    def is_null(self) -> bool:
        """True for an empty value (`key:`), `~` or `null` written without quotes."""
        return self.tag == NULL_TAG


@dataclass(frozen=True, slots=True)
class YSeq:
    items: tuple[YNode, ...]
    location: Location


@dataclass(frozen=True, slots=True)
class YMap:
    """A mapping whose keys are distinct texts, in the order written."""

    items: tuple[tuple[YScalar, YNode], ...]
    location: Location

    def keys(self) -> tuple[str, ...]:
        return tuple(key.text for key, _ in self.items)

    def get(self, key: str) -> YNode | None:
        for k, value in self.items:
            if k.text == key:
                return value
        return None

    def key_node(self, key: str) -> YScalar | None:
        for k, _ in self.items:
            if k.text == key:
                return k
        return None


YNode = Union[YScalar, YSeq, YMap]


def quoted(text: str, limit: int = 60) -> str:
    """What the user wrote, quoted for a message, cut if it is very long."""
    text = text.strip()
    return repr(text if len(text) <= limit else text[: limit - 3] + "...")


def kind_of(node: YNode) -> str:
    """What a node is, in words for messages ('a list', 'a mapping', 'the text 'abc'')."""
    if isinstance(node, YMap):
        return "a mapping"
    if isinstance(node, YSeq):
        return "a list"
    if node.is_null:
        return "an empty value"
    return f"the value {quoted(node.text)}"


def _location(source: str, mark: yaml.Mark | None) -> Location | None:
    if mark is None:
        return None
    return Location(source, mark.line + 1, mark.column + 1)


def _show_tag(tag: str) -> str:
    return "!!" + tag[len(_YAML) :] if tag.startswith(_YAML) else tag


class _NodeLoader(yaml.SafeLoader):
    """SafeLoader that refuses anchors, aliases, custom tags and deep nesting while composing.

    Only the composing half of the loader is ever used (`yaml.compose`): no constructor runs.
    """

    def __init__(self, stream: str, source: str) -> None:
        super().__init__(stream)
        self._source = source
        self._depth = 0

    def _refuse(self, message: str, mark: yaml.Mark, hint: str) -> SpecError:
        return SpecError(message, _location(self._source, mark), None, hint)

    def compose_node(self, parent: Node | None, index: object) -> Node:
        event = self.peek_event()
        if isinstance(event, AliasEvent):
            raise self._refuse(
                f"alias '*{event.anchor}' is not allowed",
                event.start_mark,
                "Anchors and aliases can expand a small file enormously; write the value out.",
            )
        if isinstance(event, (ScalarEvent, CollectionStartEvent)):
            if event.anchor is not None:
                raise self._refuse(
                    f"anchor '&{event.anchor}' is not allowed",
                    event.start_mark,
                    "Anchors and aliases can expand a small file enormously; remove the anchor.",
                )
            tag = event.tag
            if tag is not None and tag != "!" and tag not in _STANDARD_TAGS:
                raise self._refuse(
                    f"tag '{_show_tag(tag)}' is not allowed: spec files are plain YAML, and a "
                    "tag can make a YAML loader build objects or run code",
                    event.start_mark,
                    "Remove the tag; write plain numbers, text, lists and mappings.",
                )
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                raise self._refuse(
                    f"the YAML is nested more than {MAX_DEPTH} levels deep",
                    event.start_mark,
                    "A spec needs only a few levels; flatten the structure.",
                )
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def get_single_node(self) -> Node | None:
        """As PyYAML's, but a second document is a SpecError that points at it."""
        self.get_event()  # StreamStartEvent
        document = None
        if not self.check_event(StreamEndEvent):
            document = self.compose_document()
        if not self.check_event(StreamEndEvent):
            event = self.get_event()
            raise self._refuse(
                "the file holds more than one YAML document",
                event.start_mark,
                "A spec file is one document; remove the extra '---' or split the file.",
            )
        self.get_event()
        return document


def _yaml_error(error: yaml.YAMLError, source: str) -> SpecError:
    """A scanner/parser/reader error as one line that says where and what."""
    if isinstance(error, yaml.MarkedYAMLError):
        mark = error.problem_mark or error.context_mark
        problem = error.problem or error.context or "invalid YAML"
        context = f" ({error.context})" if error.context and error.problem else ""
        return SpecError(
            f"invalid YAML: {problem}{context}",
            _location(source, mark),
            None,
            "Check the indentation and the quoting; quote expressions that contain ':', '#', '[', '{' or a comma.",
        )
    if isinstance(error, yaml.reader.ReaderError):
        code = ord(error.character) if isinstance(error.character, str) else error.character
        return SpecError(
            f"invalid YAML: the character U+{code:04X} is not allowed in a YAML file",
            None,
            None,
            "Remove control characters from the file.",
        )
    return SpecError(f"invalid YAML: {error}", None, None, None)


def _reader_location(error: yaml.reader.ReaderError, text: str, source: str) -> Location:
    before = text[: error.position]
    line = before.count("\n") + 1
    column = error.position - (before.rfind("\n") + 1) + 1
    return Location(source, line, column)


def compose(text: str, source: str = "<string>") -> YMap:
    """Parse one YAML document whose top level is a mapping into a located tree."""
    try:
        node = yaml.compose(text, Loader=lambda stream: _NodeLoader(stream, source))
    except yaml.reader.ReaderError as error:
        refusal = _yaml_error(error, source)
        raise SpecError(refusal.message, _reader_location(error, text, source), None, refusal.hint) from None
    except yaml.YAMLError as error:
        raise _yaml_error(error, source) from None
    except RecursionError:  # belt and braces: MAX_DEPTH should make this unreachable
        raise SpecError("the YAML is nested too deeply", Location(source, 1, 1), None, "Flatten it.") from None
    if node is None or (isinstance(node, ScalarNode) and node.tag == NULL_TAG and not node.value):
        raise SpecError(
            "the spec is empty",
            Location(source, 1, 1),
            None,
            "Start with 'cips: 1', 'name: ...', 'space: ...' (see the format description).",
        )
    converter = _Converter(text, source)
    tree = converter.convert(node, "")
    if not isinstance(tree, YMap):
        raise SpecError(
            f"the top level of a spec must be a mapping of keys, not {kind_of(tree)}",
            tree.location,
            None,
            "Start the file with 'cips: 1' followed by the other keys, one per line.",
        )
    return tree


@dataclass(frozen=True, slots=True)
class _Converter:
    text: str
    source: str

    def convert(self, node: Node, path: str) -> YNode:
        location = Location(self.source, node.start_mark.line + 1, node.start_mark.column + 1)
        if isinstance(node, ScalarNode):
            return YScalar(node.value, node.tag, location, self._text_location(node))
        if isinstance(node, SequenceNode):
            items = tuple(self.convert(item, f"{path}[{i}]") for i, item in enumerate(node.value))
            return YSeq(items, location)
        if isinstance(node, MappingNode):
            return self._mapping(node, path, location)
        raise SpecError(  # PyYAML has no other node kind; kept so nothing else can escape
            "unsupported YAML node", location, path or None, None
        )

    def _mapping(self, node: MappingNode, path: str, location: Location) -> YMap:
        items: list[tuple[YScalar, YNode]] = []
        seen: dict[str, YScalar] = {}
        for key_node, value_node in node.value:
            key = self.convert(key_node, path)
            if not isinstance(key, YScalar) or key.tag != STR_TAG:
                raise SpecError(
                    f"a key must be a name, not {kind_of(key)}",
                    key.location,
                    path or None,
                    'Write keys as plain names such as \'latency\'; quote a key like "1" or "true" if you really mean that text.',
                )
            if key.text in seen:
                first = seen[key.text].location
                raise SpecError(
                    f"duplicate key {quoted(key.text)} (first written at line {first.line})",
                    key.location,
                    _join(path, key.text),
                    "Each key may appear once in a mapping; remove or merge the repeated one.",
                )
            seen[key.text] = key
            items.append((key, self.convert(value_node, _join(path, key.text))))
        return YMap(tuple(items), location)

    def _text_location(self, node: ScalarNode) -> Location | None:
        """Where the scalar's text starts, if the source holds it verbatim on one line."""
        start, end = node.start_mark, node.end_mark
        if start.line != end.line or start.index is None or end.index is None:
            return None
        raw = self.text[start.index : end.index]
        if node.style is None:
            verbatim, shift = raw, 0
        elif node.style in ("'", '"') and len(raw) >= 2:
            verbatim, shift = raw[1:-1], 1
        else:
            return None
        if verbatim != node.value:
            return None
        return Location(self.source, start.line + 1, start.column + 1 + shift)


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key
