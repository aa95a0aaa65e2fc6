"""The documentation's examples run and print what the pages show (the convention: tests/docs/examples.py).

A page that shows `cips-verify check` proving a spec, or a number, states what the tool does only if
running that command today prints it; these tests run every shown command in a directory that
holds the page's named specs and `specs/`, and compare. The matcher itself is tested first, so a
pattern that matched anything could not make every page pass.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from . import examples
from .examples import PAGES, ROOT, commands, matches, spec_blocks, where

BIN = Path(sys.executable).parent
PAGES_WITH_EXAMPLES = [p for p in PAGES if commands(p) or spec_blocks(p)]


def test_the_matcher_compares_every_shown_number():
    # A changed number, a missing line or an extra line must each fail; '...' and timings may vary.
    output = "a: b\n  PROVED   x   0.003s  tau* = 2 s\n  verdict: PROVED (1 proved) in 0.05 s\n\n"
    assert matches(("a: b", "  PROVED x 0.500s tau* = 2 s", "  verdict: PROVED (1 proved) in 1.2 s"), output)
    assert matches(("a: b", "...", "  verdict: PROVED (1 proved) in 1 s"), output)
    assert matches(("a: b", "  PROVED x ... tau* = 2 s", "..."), output)
    assert not matches(("a: b", "  PROVED x 0.003s tau* = 3 s", "..."), output)  # another number
    assert not matches(("a: b", "  verdict: PROVED (1 proved) in 0.05 s"), output)  # a line left out
    assert not matches(("a: b", "...", "  verdict: PROVED (2 proved) in 0.05 s"), output)
    assert not matches(("...", "extra"), output)
    assert not matches(("a: b", "...", "  verdict: REFUTED ... s"), output)
    # a time is only an obligation's seconds or the verdict's closing one, never a quantity
    assert not matches(("a: b", "  PROVED x 0.003s tau* = 9 s", "..."), output)


def test_a_spec_block_must_be_named_and_a_command_must_be_cips_verify(tmp_path):
    page = tmp_path / "page.md"
    page.write_text("```yaml\ncips: 1\nname: x\n```\n\n<!-- spec: y.yaml -->\n```yaml\ncips: 1\n```\n")
    assert [(b.name, b.line) for b in spec_blocks(page)] == [(None, 1), ("y.yaml", 7)]
    page.write_text("```console\n$ rm -rf specs\n```\n")
    with pytest.raises(ValueError, match="only plain `cips-verify"):
        commands(page)
    page.write_text("```console\n$ cips-verify check a.yaml > out\n```\n")
    with pytest.raises(ValueError, match="only plain"):
        commands(page)
    page.write_text("```console\n$ cips-verify check a.yaml   # exits 1\nline\n$ cips-verify prove\n```\n")
    assert [(c.argv, c.shown, c.exit_code) for c in commands(page)] == [
        (("cips-verify", "check", "a.yaml"), ("line",), 1),
        (("cips-verify", "prove"), (), 0),
    ]


def test_the_pages_have_examples_to_run():
    # The README's example and the tutorial's must be among them, else a renamed fence would skip them.
    shown = {where(p) for p in PAGES_WITH_EXAMPLES}
    assert {"README.md", "docs/tutorial.md", "docs/index.md", "docs/reference/spec.md"} <= shown


@pytest.mark.parametrize("page", PAGES_WITH_EXAMPLES, ids=where)
def test_every_example_prints_what_its_page_shows(page, tmp_path):
    blocks = spec_blocks(page)
    unnamed = [b.line for b in blocks if b.name is None]
    assert not unnamed, f"{where(page)}: full specs without a <!-- spec: NAME.yaml --> marker at lines {unnamed}"
    for block in blocks:
        (tmp_path / block.name).write_text(block.text, encoding="utf-8")
    (tmp_path / "specs").symlink_to(ROOT / "specs")
    ran = commands(page)
    unread = [b.name for b in blocks if not any(b.name in c.argv for c in ran)]
    assert not unread, f"{where(page)}: specs shown but never checked by a console example: {unread}"
    env = {**os.environ, "PATH": f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}", "COLUMNS": "100"}
    for command in ran:
        done = subprocess.run(command.argv, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)
        place = f"{where(page)}:{command.line}: {' '.join(command.argv)}"
        assert done.returncode == command.exit_code, f"{place} exited {done.returncode}\n{done.stdout}{done.stderr}"
        printed = done.stdout + done.stderr
        assert matches(command.shown, printed), f"{place} printed\n{printed}\nwhere the page shows\n" + "\n".join(command.shown)


def test_the_convention_is_documented_where_developers_look():
    text = (ROOT / "docs" / "reference" / "development.md").read_text(encoding="utf-8")
    assert "<!-- spec: NAME.yaml -->" in text and "# exits N" in text and examples.__name__.split(".")[-1] in text
