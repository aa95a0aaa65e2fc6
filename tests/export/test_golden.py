"""Golden files: the generated C of every spec in specs/ that check fully proves, both formats.

A change in the printer, the rounding or the margins shows up here as a reviewable diff of the
C an engineer would drop into firmware. Regenerate (and read the diff before committing) with

    CIPS_UPDATE_GOLDEN=1 .venv/bin/python -m pytest tests/export/test_golden.py
"""

from __future__ import annotations

import os

import pytest

from cips_verify.export import files
from cips_verify.obligations import Verdict

from .conftest import PER_SPEC, PROVED, ROOT, as_golden

GOLDEN = ROOT / "tests" / "golden" / "c"
REGENERATE = "CIPS_UPDATE_GOLDEN=1 .venv/bin/python -m pytest tests/export/test_golden.py"
REALS = ("double", "float")


@pytest.mark.slow  # checks every spec of specs/: about 30 s here
def test_the_golden_specs_are_exactly_those_that_prove(report_of):
    proved = {path.stem for path in (ROOT / "specs").glob("*.yaml") if report_of(path.stem).verdict is Verdict.PROVED}
    assert proved == set(PROVED), "update PROVED in tests/export/conftest.py, then regenerate: " + REGENERATE


@pytest.mark.parametrize("real", REALS)
@pytest.mark.parametrize("name", PER_SPEC)
def test_generated_code_matches_its_golden_file(name, real, plan_of, report_of):
    for filename, text in files(plan_of(name, real)).items():
        path = GOLDEN / real / filename
        if os.environ.get("CIPS_UPDATE_GOLDEN"):
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
            continue
        assert path.exists(), f"no golden file {path.relative_to(ROOT)}; create it with: {REGENERATE}"
        assert as_golden(report_of(name), path.read_text()) == as_golden(report_of(name), text), (
            f"the generated {filename} ({real}) differs from {path.relative_to(ROOT)}; if the change is intended, "
            f"regenerate with: {REGENERATE} and review the diff")


@pytest.mark.slow  # plans every exporting spec
def test_no_stale_golden_files(plan_of):
    expected = {GOLDEN / real / f for real in REALS for name in PROVED for f in files(plan_of(name, real))}
    present = set(GOLDEN.glob("*/*"))
    assert present <= expected, f"golden files without a spec that proves: {sorted(str(p.relative_to(ROOT)) for p in present - expected)}"
