"""Regression cases of the oracle suite: each a spec (cases/NAME.yaml) with the truth derived by
hand (cases/NAME.json: the derivation, the verdicts and the exact quantities).

A case whose `xfail` gives a reason is a disagreement of the checker still open: it is marked
xfail(strict=True), so the test fails as soon as the checker agrees and the mark must go (with
its class in `compare.KNOWN_OPEN`).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from . import exact, tool
from .exact import parse

CASES = Path(__file__).resolve().parent / "cases"


SLOW = {"domain_half_disk", "domain_relative_erosion"}  # 4-6 s each here


def _cases() -> list:
    out = []
    for spec in sorted(CASES.glob("*.yaml")):
        want = json.loads(spec.with_suffix(".json").read_text())
        marks = [pytest.mark.xfail(strict=True, reason=want["xfail"])] if want["xfail"] else []
        marks += [pytest.mark.slow] if spec.stem in SLOW else []
        out.append(pytest.param(spec, want, id=spec.stem, marks=marks))
    return out


def _coordinates(text: str) -> tuple[str, ...]:
    line = next(row for row in text.splitlines() if row.strip().startswith("coordinates:"))
    return tuple(c.strip() for c in line.split("[", 1)[1].rsplit("]", 1)[0].split(","))


@pytest.mark.parametrize(("path", "want"), _cases())
def test_case_gives_the_hand_derived_truth(path: Path, want: dict, backend) -> None:
    text = path.read_text()
    result = tool.run(text, backend, _coordinates(text))
    assert result.invalid is None and result.crash is None, result.invalid or result.crash
    wrong = []
    if want["verdict"] is not None and result.verdict != want["verdict"]:
        wrong.append(f"verdict {result.verdict}, the truth is {want['verdict']}")
    for ob_id, verdict in want["obligations"].items():
        if result.verdicts.get(ob_id) != [verdict]:
            wrong.append(f"{ob_id}: {result.verdicts.get(ob_id)}, the truth is {verdict}: {result.summaries.get(ob_id)}")
    for key, value in want["quantities"].items():
        got = result.quantities.get(key)
        if got is None or not exact.eq(got, parse(value)):
            wrong.append(f"{key} = {got}, the truth is {value}")
    assert not wrong, "\n".join(wrong)
