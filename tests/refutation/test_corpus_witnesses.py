"""Every REFUTED of specs/*.yaml is re-checked against the spec's true semantics (witnesses.py),
never by the query that found it (refutations only from checked witnesses). The corpus's (tests/corpus/*.yaml) are
re-checked by tests/test_corpus.py, on the same run that holds each to its expected verdict.
A spec with stochastic drift (a `risk:`) is refuted by a probability, not a point: its witnesses
(a lower bound of P(leave A) above the risk) are re-derived in tests/stochastic.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from cips_verify.cli import gate
from cips_verify.cli.main import main

from .witnesses import assert_witnessed

ROOT = Path(__file__).resolve().parents[2]
SPECS = sorted((ROOT / "specs").glob("*.yaml"))
EXPECTED = gate.load(str(ROOT / "specs" / "EXPECTED"))

# specs whose check takes seconds here (measured 2-9 s): the SOS path
SLOW = {"peanut_3d_reset_set", "peanut_6d", "peanut_4d", "peanut_3d", "cassini_peanut", "cassini_two_lobes", "annulus_max_norm"}


def _marks(path: Path):
    slow = path.stem in SLOW or re.search(r"^sos:", path.read_text(encoding="utf-8"), re.M)
    return [pytest.mark.slow] if slow else []


def _pointwise(path: Path) -> bool:
    return not re.search(r"^risk:", path.read_text(encoding="utf-8"), re.M)


@pytest.mark.parametrize(
    "path",
    [pytest.param(p, marks=_marks(p), id=p.stem) for p in SPECS if EXPECTED.expected(p).check == "refuted" and _pointwise(p)],
)  # the others have no REFUTED
def test_every_refutation_has_an_exactly_checked_witness(path, tmp_path, capsys, exact):
    out = tmp_path / "report.json"
    main(["check", "--format", "json", "--output", str(out), "--timeout", "30", str(path)])
    capsys.readouterr()
    assert_witnessed(json.loads(out.read_text(encoding="utf-8")), path, exact)
