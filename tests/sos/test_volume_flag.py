"""The Monte Carlo volume ratio is opt-in: `check --volume` / `check(volume=True)`.

No verdict rests on it, so the default `check` must not sample at all (the sampler is patched
to fail), and with the flag the SOS spec's report carries the ratio beside the same verdicts.
"""

from __future__ import annotations

import json
import re

import pytest

import cips_verify
from cips_verify.cli import main as cli
from cips_verify.backends.base import Answer
from cips_verify.foundation.errors import UsageError
from cips_verify.model import build
from cips_verify.quantities.derive import derive
from cips_verify.sos import volume
from cips_verify.spec import load_spec
from tests.conftest import SPECS

PEANUT = SPECS / "cassini_peanut.yaml"
RATIO = re.compile(r"volume ratio (\d\.\d+) \(95% CI (\d\.\d+)-(\d\.\d+); (\d+)/(\d+) of (\d+) samples")


def _never(*args, **kwargs):
    raise AssertionError("the volume ratio was sampled without being asked for")


def _ratios(report) -> list[str]:
    return [r.summary for r in report.obligations if "volume ratio" in r.summary]


def test_by_default_nothing_is_sampled(monkeypatch):
    monkeypatch.setattr(volume, "volume_ratio", _never)
    report = cips_verify.check(PEANUT)
    assert report.verdict == "proved"
    assert _ratios(report) == []


@pytest.mark.slow
def test_asked_for_the_report_carries_the_ratio_and_the_same_verdicts():
    plain = cips_verify.check(PEANUT)
    measured = cips_verify.check(PEANUT, volume=True)
    assert [(r.id, r.verdict) for r in measured.obligations] == [(r.id, r.verdict) for r in plain.obligations]
    (summary,) = _ratios(measured)
    assert measured.obligation("erosion.sos").summary == summary
    ratio, low, high, inner, eroded, samples = RATIO.search(summary).groups()
    assert 0 <= float(low) <= float(ratio) <= float(high) <= 1
    assert 0 < int(inner) <= int(eroded) <= int(samples)


@pytest.mark.slow
def test_the_command_line_flag_reaches_the_report(tmp_path, monkeypatch):
    out = tmp_path / "report.json"
    assert cli.main(["check", str(PEANUT), "--volume", "--format", "json", "-o", str(out)]) == 0
    assert "volume ratio" in out.read_text()
    both = [str(PEANUT), str(SPECS / "v2v_platoon.yaml")]  # the flag reaches the worker processes too
    assert cli.main(["check", *both, "--volume", "--jobs", "2", "--format", "json", "-o", str(out)]) == 0
    assert out.read_text().count("volume ratio") == 1  # the SOS spec's inner set; the 1-D spec has none
    monkeypatch.setattr(volume, "volume_ratio", _never)
    assert cli.main(["check", str(PEANUT), "--format", "json", "-o", str(out)]) == 0
    assert "volume ratio" not in out.read_text() and json.loads(out.read_text())


def test_the_api_keyword_takes_only_a_bool():
    with pytest.raises(UsageError, match=r"volume='yes'"):
        cips_verify.check(PEANUT, volume="yes")


def test_the_exact_questions_go_to_the_solve_it_is_given(monkeypatch, backend):
    """The sampler starts no solver of its own: with the optimiser's tolerance made huge every
    optimised sample is asked of `solve`, with the per-question timeout; unknown answers are
    counted uncertain, the real backend's answers decide them."""
    (sos,) = derive(build(load_spec(PEANUT))).sos
    monkeypatch.setattr(volume, "TOLERANCE", 1e9)
    asked = []

    def unknown(query, timeout_s):
        asked.append(timeout_s)
        return Answer("unknown", 0.0, "", "test", (), "not asked to decide")

    blind = volume.volume_ratio(sos.inner.certificate, unknown, samples=300, timeout_s=1.5)
    assert blind.optimised > 0 and len(asked) == blind.z3_checked == blind.optimised == blind.uncertain
    assert set(asked) == {1.5}
    decided = volume.volume_ratio(sos.inner.certificate, backend.solve, samples=300, timeout_s=30.0)
    assert decided.z3_checked == blind.z3_checked and decided.uncertain < decided.z3_checked
