"""The README is the landing page: short, the two documented commands exactly, links that resolve.

Two tables stand in both the README and a docs page, because tests of other parts read them from
the README (tests/test_bad_input.py the input limits, tests/codegen/test_misra.py the MISRA
deviations): here both copies must be the same rows, so neither can drift from the one the code
is held to.
"""

from __future__ import annotations

import re

from .examples import ROOT

README = (ROOT / "README.md").read_text(encoding="utf-8")
INSTALL = "python3 -m venv .venv && .venv/bin/pip install -e . && .venv/bin/cips-verify check specs/v2v_platoon.yaml"
TESTS = "python3 -m venv .venv && .venv/bin/pip install -e '.[test]' && .venv/bin/python -m pytest"


def test_the_readme_is_a_landing_page_with_the_two_commands():
    assert len(README.splitlines()) <= 150
    blocks = re.findall(r"^```sh\n(.*?)^```$", README, re.MULTILINE | re.DOTALL)
    assert INSTALL + "\n" in blocks and TESTS + "\n" in blocks


def test_every_link_of_the_readme_reaches_a_file():
    links = re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", README)
    missing = [link for link in links if not re.match(r"^[a-z]+:", link) and not (ROOT / link).exists()]
    assert len(links) >= 20
    assert not missing, missing


def _rows(text: str, first: str) -> list[str]:
    """The rows of the table whose header row starts with `first` (the header and the rule included)."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(first))
    rows = []
    for line in lines[start:]:
        if not line.startswith("|"):
            break
        rows.append(line)
    return rows


def _page(path: str) -> str:
    return (ROOT / path).read_text(encoding="utf-8")


def test_the_readme_limits_are_the_limits_page():
    rows = _rows(README, "| what | limit | where |")
    assert len(rows) == 17  # header, rule, 15 limits
    assert rows == _rows(_page("docs/reference/limits.md"), "| what | limit | where |")


def test_the_readme_misra_deviations_are_the_export_page():
    rows = _rows(README, "| Rule | Where | Why it is deviated |")
    assert [r.split("|")[1].strip() for r in rows[2:]] == ["Rule 2.5 (Advisory)", "Rule 10.5 (Advisory)"]
    assert rows == _rows(_page("docs/how-to/export-c.md"), "| Rule | Where | Why it is deviated |")


def test_the_readme_example_is_one_the_examples_test_runs():
    # tests/api/test_api.py reads this sentence of the example's output from the README
    assert "$ cips-verify check specs/v2v_platoon_published.yaml   # exits 1" in README
    assert "the sound region is gap >= 6.4" in README
