"""tau_dt = 0 in the kernel as in check (obligations/horizons.py `_at_reset`): the sample at the
reset instant already requests, refuted by a drift within r of the reset that leaves A.

By hand (tests/corpus/empty_interior_erosion.yaml): A = [0, 1], r = 1.5 * (0.3 + 0.1) = 0.6, the
reset 0.5 is 0.5 < 0.6 from outside A, so tau_dt = 0 and horizon.sampled is refuted. The kernel
derived it proved ("tau_dt = 0") and failed the true certificate; the certificate flipped to
proved must be refused."""

from __future__ import annotations

import copy
import json

import pytest

from cips_kernel.judge import judge

from .conftest import ROOT, check_here, obligation, resign

EMPTY = ROOT / "tests" / "corpus" / "empty_interior_erosion.yaml"


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = tmp_path_factory.mktemp("at_reset")
    run = check_here("check", str(EMPTY), "--certificate", str(out / "e.json"))
    assert run.returncode == 1, run.stdout + run.stderr  # refuted
    return json.loads((out / "e.json").read_text())


def test_the_reset_within_r_of_outside_refutes_tau_dt_and_a_flip_is_refused(written):
    assert obligation(written, "horizon.sampled")["verdict"] == "refuted"
    verdict = judge(written, EMPTY.read_text())
    assert not verdict.refused and "horizon.sampled" in verdict.rederived, verdict
    forged = copy.deepcopy(written)
    obligation(forged, "horizon.sampled")["verdict"] = "proved"
    refused = {s for s, _ in judge(resign(forged), EMPTY.read_text()).refused}
    assert "horizon.sampled" in refused, refused
