"""The located YAML tree: raw scalar text, 1-based places, and every construct refused."""

from __future__ import annotations

from pathlib import Path

import pytest

from cips_verify.foundation.errors import Location, SpecError
from cips_verify.spec.yaml_nodes import MAX_DEPTH, NULL_TAG, STR_TAG, YMap, YScalar, YSeq, compose


def refused(text: str) -> SpecError:
    with pytest.raises(SpecError) as info:
        compose(text, "f.yaml")
    return info.value


def test_scalars_keep_their_raw_text_and_places() -> None:
    tree = compose("a: 5.55\nb:\n  - 1e-3\n  - x\nc: {d: 0.1}\n", "f.yaml")
    assert isinstance(tree, YMap) and tree.keys() == ("a", "b", "c")
    a = tree.get("a")
    assert isinstance(a, YScalar)
    assert a.text == "5.55"  # not 5.55 the float
    assert a.location == Location("f.yaml", 1, 4)
    assert a.text_location == Location("f.yaml", 1, 4)
    b = tree.get("b")
    assert isinstance(b, YSeq)
    assert [item.text for item in b.items] == ["1e-3", "x"]  # type: ignore[union-attr]
    assert b.items[1].location == Location("f.yaml", 4, 5)
    c = tree.get("c")
    assert isinstance(c, YMap) and c.location == Location("f.yaml", 5, 4)
    assert c.get("d").location == Location("f.yaml", 5, 8)  # type: ignore[union-attr]
    assert tree.key_node("c").location == Location("f.yaml", 5, 1)  # type: ignore[union-attr]
    assert tree.get("missing") is None


def test_text_location_only_for_verbatim_single_line_text() -> None:
    tree = compose(
        'q: "gap >= 3"\ns: \'e <= 1\'\nesc: "a\\tb"\nblock: |\n  gap >= 3\nfold: gap\n  >= 3\n',
        "f.yaml",
    )
    assert tree.get("q").text_location == Location("f.yaml", 1, 5)  # type: ignore[union-attr]
    assert tree.get("s").text_location == Location("f.yaml", 2, 5)  # type: ignore[union-attr]
    assert tree.get("esc").text_location is None  # type: ignore[union-attr]
    assert tree.get("block").text_location is None  # type: ignore[union-attr]
    fold = tree.get("fold")
    assert isinstance(fold, YScalar) and fold.text == "gap >= 3" and fold.text_location is None


def test_tags_are_resolved_but_never_constructed() -> None:
    tree = compose("a: 5\nb: '5'\nc:\nd: ~\ne: !!str 7\n", "f.yaml")
    tags = {key: tree.get(key).tag for key in tree.keys()}  # type: ignore[union-attr]
    assert tags["b"] == STR_TAG and tags["e"] == STR_TAG
    assert tags["c"] == NULL_TAG and tags["d"] == NULL_TAG
    assert tree.get("c").is_null and not tree.get("a").is_null  # type: ignore[union-attr]


def test_python_tags_are_refused_without_running_anything(tmp_path: Path) -> None:
    marker = tmp_path / "ran"
    error = refused(f'x: !!python/object/apply:os.system ["touch {marker}"]\n')
    assert not marker.exists()
    assert "tag '!!python/object/apply:os.system' is not allowed" in error.message
    assert error.location == Location("f.yaml", 1, 4)
    assert "!!python/name:os.system" in refused("x: !!python/name:os.system ''\n").message
    assert "!!binary" in refused("x: !!binary aGk=\n").message
    assert "!!set" in refused("x: !!set {a: null}\n").message


def test_custom_tags_are_refused() -> None:
    error = refused("a: 1\nb: !custom 5\n")
    assert "tag '!custom' is not allowed" in error.message
    assert error.location == Location("f.yaml", 2, 4)
    assert "!thing" in refused("a: !thing [1]\n").message
    assert "!thing" in refused("a: !thing {b: 1}\n").message


def test_anchors_and_aliases_are_refused() -> None:
    assert "anchor '&x'" in refused("a: &x 1\nb: 2\n").message
    error = refused("a: 1\nb: *x\n")  # an undefined alias is an alias all the same
    assert "alias '*x'" in error.message and error.location == Location("f.yaml", 2, 4)
    laughs = "a: &a [x, x]\nb: &b [*a, *a]\nc: &c [*b, *b]\n"
    assert "anchor" in refused(laughs).message


def test_duplicate_keys_are_refused_with_both_places() -> None:
    error = refused("a: 1\nb:\n  c: 1\n  c: 2\n")
    assert error.message == "duplicate key 'c' (first written at line 3)"
    assert error.location == Location("f.yaml", 4, 3)
    assert error.path == "b.c"


def test_document_shape() -> None:
    for empty in ("", "\n\n", "# only a comment\n", "---\n", "--- \n...\n"):
        assert "the spec is empty" in refused(empty).message
    error = refused("a: 1\n---\nb: 2\n")
    assert "more than one YAML document" in error.message
    assert error.location == Location("f.yaml", 2, 1)
    assert "not a list" in refused("- a\n- b\n").message
    assert "not the value 'hello'" in refused("hello\n").message
    assert "not an empty value" in refused("~\n").message


@pytest.mark.parametrize(
    ("text", "shown"),
    [("1: a\n", "'1'"), ("true: a\n", "'true'"), ("~: a\n", "an empty value"),
     ("[a, b]: c\n", "a list"), ("? {a: 1}\n: b\n", "a mapping"), ("1.5: a\n", "'1.5'")],
)  # fmt: skip
def test_keys_must_be_text(text: str, shown: str) -> None:
    error = refused(text)
    assert error.message == f"a key must be a name, not {shown}" or shown in error.message
    assert error.location is not None and error.location.line == 1
    assert compose("'1': a\n", "f.yaml").keys() == ("1",)


def test_yaml_syntax_errors_carry_the_problem_place() -> None:
    error = refused("a: 1\nb: [1, 2\nc: 3\n")
    assert error.message.startswith("invalid YAML:")
    assert error.location is not None and error.location.line == 3
    error = refused("a: 'open\n")
    assert error.message.startswith("invalid YAML:")
    error = refused("a:\n  b: 1\n c: 2\n")
    assert error.location == Location("f.yaml", 3, 2)
    tab = refused("a:\n\tb: 1\n")
    assert tab.location is not None and tab.location.line == 2


def test_control_characters_are_refused_with_their_place() -> None:
    error = refused("a: 1\nb: x\x00y\n")
    assert "U+0000" in error.message
    assert error.location == Location("f.yaml", 2, 5)


def test_nesting_is_bounded_so_the_composer_cannot_recurse_too_deep() -> None:
    ok = "a: " + "[" * (MAX_DEPTH - 2) + "]" * (MAX_DEPTH - 2) + "\n"
    assert isinstance(compose(ok, "f.yaml"), YMap)
    for depth in (MAX_DEPTH + 1, 5000):
        error = refused("a: " + "[" * depth + "]" * depth + "\n")
        assert f"nested more than {MAX_DEPTH}" in error.message
    deep_block = "".join("  " * i + f"k{i}:\n" for i in range(200))
    assert f"nested more than {MAX_DEPTH}" in refused(deep_block).message


def test_a_byte_order_mark_is_accepted() -> None:
    tree = compose("\ufeffa: 1\n", "f.yaml")
    assert tree.keys() == ("a",)
