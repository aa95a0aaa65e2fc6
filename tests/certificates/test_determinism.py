"""Runs in processes with different hash seeds and different company (one spec alone or among
others, sequential or parallel) write byte-identical certificates. (Whether certificates/ is
up to date is test_stale's question.)"""

from __future__ import annotations

import pytest
from .conftest import cli

SPECS = ("specs/uav_slam.yaml", "specs/v2v_platoon_published.yaml", "specs/box_max_norm.yaml")


@pytest.mark.slow
def test_runs_with_other_seeds_order_and_jobs_write_identical_bytes(tmp_path):
    first, second, alone = tmp_path / "first", tmp_path / "second", tmp_path / "alone.json"
    assert cli("check", *SPECS, "--certificates", str(first), "--format", "json", seed="1").returncode == 1
    assert (
        cli("check", *reversed(SPECS), "--certificates", str(second), "--jobs", "2", "--format", "json", seed="987654").returncode
        == 1
    )
    assert cli("check", "specs/box_max_norm.yaml", "--certificate", str(alone), "--format", "json", seed="7").returncode == 0
    for name in ("uav_slam.json", "v2v_platoon_published.json", "box_max_norm.json"):
        assert (first / name).read_bytes() == (second / name).read_bytes(), name
    assert alone.read_bytes() == (first / "box_max_norm.json").read_bytes()
