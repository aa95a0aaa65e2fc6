"""A trajectory is C(s) with s the time since the reset, so C(0) must be the reset (a point of
the reset set): one that starts elsewhere is refused with file:line:col and a fix (exit 3),
never checked beside horizons and trigger claims it does not describe."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from cips_verify.foundation.errors import ExitCode, SpecError
from cips_verify.obligations import Verdict

HERE = Path(__file__).parent


def test_the_issue_spec_is_refused_by_the_command_line():
    spec = HERE / "trajectory_elsewhere.yaml"
    done = subprocess.run(
        [sys.executable, "-m", "cips_verify.cli.main", "check", spec.name], cwd=HERE, capture_output=True, text=True, timeout=600
    )
    assert done.returncode == ExitCode.INVALID
    assert "trajectory_elsewhere.yaml:14:3: trajectory: C(0) is gap = 10, not the reset gap = 20" in done.stderr
    assert "Traceback" not in done.stderr


@pytest.mark.parametrize("trajectory", [{"gap": "10 - 8.5*s"}, {"gap": "20.000000001 - 8.5*s"}, {"gap": "sqrt(s + 400) + 1"}])
def test_a_start_off_the_reset_point_is_refused(trajectory, run_check, spec_text):
    with pytest.raises(SpecError) as caught:
        run_check(spec_text(trajectory=trajectory))
    assert caught.value.location is not None and caught.value.path == "trajectory"
    assert "remove 'trajectory'" in caught.value.hint


@pytest.mark.parametrize("trajectory", [{"gap": "20 - 8.5*s"}, {"gap": "sqrt(s + 400)"}, {"gap": "max(20 - 8.5*s, 20 - s)"}])
def test_a_start_at_the_reset_point_is_checked(trajectory, run_check, spec_text):
    report = run_check(spec_text(trajectory=trajectory))
    assert {r.id: r.verdict for r in report.results}["drift.trajectory"] is Verdict.PROVED


RESET_SET = dict(reset=["gap >= 19", "gap <= 21"])


def test_a_reset_set_needs_the_start_inside_it(run_check, spec_text):
    report = run_check(spec_text(**RESET_SET, trajectory={"gap": "21 - 8.5*s"}))  # on the set's boundary
    assert "drift.trajectory" in {r.id for r in report.results}
    with pytest.raises(SpecError):
        run_check(spec_text(**RESET_SET, trajectory={"gap": "21.5 - 8.5*s"}))
