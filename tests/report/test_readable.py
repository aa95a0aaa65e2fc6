"""The text report's quantity rows say what the numbers are.

Truth by hand: specs/v2v_platoon_brownian.yaml's radius is a chance radius (the noise makes the
region gap >= 7.5080689, the adversarial radius alone is 3.4), and its tau* is where
P(leave A) reaches the risk. specs/uav_slam_brownian.yaml: tau* 0.146 s is shorter than the
0.35 s latency, so tau* - L_reg is before the reset, and the chance radius 3.77 m is wider than
the 1.5 m cylinder, so no point is that far inside.
"""

from __future__ import annotations

from pathlib import Path

from cips_verify.cli.main import main

SPECS = Path(__file__).resolve().parents[2] / "specs"


def _rows(capsys, name: str) -> str:
    main(["check", str(SPECS / name)])
    out = capsys.readouterr().out
    return out[out.index("quantities (exact):") :]


def test_a_noisy_spec_labels_its_radius_and_horizon_as_chance_constrained(capsys):
    rows = _rows(capsys, "v2v_platoon_brownian.yaml")
    assert "chance radius rho" in rows and "tau* (P(leave A) <= risk)" in rows
    assert "erosion radius r = w(dt + L_reg)" not in rows and "worst case from reset" not in rows


def test_a_trigger_before_the_reset_and_an_empty_region_are_said_in_words(capsys):
    rows = _rows(capsys, "uav_slam_brownian.yaml")
    assert "robust region" in rows and "empty: no point of A is that far inside" in rows
    assert "none: -0.20382975 s is before the reset, so no request lands in time" in rows
    assert "latest sample -" not in rows and "0 >= 1" not in rows


def test_a_deterministic_spec_keeps_its_labels(capsys):
    rows = _rows(capsys, "v2v_platoon.yaml")
    assert "erosion radius r = w(dt + L_reg)  3.4 m" in rows and "tau* (worst case from reset)" in rows


def test_a_noisy_spec_outside_the_decided_class_says_why_and_states_no_empty_number(tmp_path, capsys):
    """The UAV disk under the max norm: the chance law of a quadric is decided for a euclidean
    ball only, so chance.class is unknown with that reason, and no quantity row is printed
    (none was derived), rather than an empty radius or a crash."""
    spec = tmp_path / "disk_max.yaml"
    spec.write_text((SPECS / "uav_slam_brownian.yaml").read_text().replace("norm: euclidean", "norm: max"))
    assert main(["check", str(spec)]) == 2
    out = capsys.readouterr().out
    assert "under the max norm: the chance law of a quadric is decided for a ball of the euclidean norm only" in out
    assert "quantities (exact)" not in out and "nan" not in out
