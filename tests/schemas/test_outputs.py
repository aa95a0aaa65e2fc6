"""The check report, the certificate and the simulate table validate against their schemas in
schemas/, for every verdict (proved, refuted, unknown, invalid), one spec and several, exact and
float simulations; and the schemas are not vacuous: a report missing a key or with an unknown
verdict does not validate."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest

from cips_verify.cli import main as cli

ROOT = Path(__file__).resolve().parents[2]
# a proved, a refuted, an unknown (horizons from a quartic reset set in 2-D) and an invalid spec
MIXED = [
    "specs/v2v_platoon.yaml",
    "specs/uav_slam_published.yaml",
    "tests/corpus/reset_set_quartic.yaml",
    "tests/corpus/strict_inequality.yaml",
]


def _run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str]:
    code = cli.main(list(argv))
    return code, capsys.readouterr().out


@pytest.fixture(scope="module")
def several(tmp_path_factory: pytest.TempPathFactory) -> dict:
    out = tmp_path_factory.mktemp("reports") / "several.json"
    cli.main(["check", *(str(ROOT / p) for p in MIXED), "--format", "json", "--output", str(out), "--timeout", "60"])
    return json.loads(out.read_text())


def test_check_reports_of_every_verdict_validate(several: dict, schema_errors) -> None:
    assert sorted(r["verdict"] for r in several["reports"]) == ["invalid", "proved", "refuted", "unknown"]
    assert schema_errors("check", several) == []
    for report in several["reports"]:
        assert schema_errors("check", report) == [], report["spec"]["file"]


def test_a_broken_report_does_not_validate(several: dict, schema_errors) -> None:
    proved = next(r for r in several["reports"] if r["verdict"] == "proved")
    for breaking in (
        lambda r: r.pop("quantities"),
        lambda r: r.update(verdict="passed"),
        lambda r: r["obligations"][0].pop("queries"),
        lambda r: r.update(exit_code=3),
        lambda r: r["quantities"]["tau_star"].pop("exact"),
        lambda r: r.update(extra=1),
    ):
        broken = copy.deepcopy(proved)
        breaking(broken)
        assert schema_errors("check", broken), broken


def test_committed_and_fresh_certificates_validate(tmp_path: Path, schema_errors) -> None:
    committed = sorted((ROOT / "certificates").glob("*.json"))
    assert committed
    for path in committed:
        assert schema_errors("certificate", json.loads(path.read_text())) == [], path.name
    fresh = tmp_path / "fresh.json"
    assert (
        cli.main(
            [
                "check",
                str(ROOT / "specs" / "uav_slam_published.yaml"),
                "--format",
                "json",
                "--output",
                str(tmp_path / "r.json"),
                "--certificate",
                str(fresh),
                "--timeout",
                "60",
            ]
        )
        == 1
    )
    data = json.loads(fresh.read_text())
    assert schema_errors("certificate", data) == []
    data["body"]["quantities"]["tau_star"]["value"] = 2.49  # a certificate carries no doubles
    assert schema_errors("certificate", data)


@pytest.mark.parametrize(
    "options",
    [
        ["--mode", "exact"],
        ["--mode", "float", "--rate", "25", "--threshold", "gap >= 6.2"],
        ["--scenario", "random", "--seeds", "3"],
    ],
    ids=["exact", "float", "sweep"],
)
def test_simulate_tables_validate(options: list[str], capsys: pytest.CaptureFixture[str], schema_errors) -> None:
    code, out = _run(capsys, "simulate", str(ROOT / "specs" / "v2v_platoon.yaml"), "--window", "10", "--format", "json", *options)
    assert code == 0
    data = json.loads(out)
    assert schema_errors("simulate", data) == []
    data["tables"][0]["policies"][0]["policy"] = "mystery"
    assert schema_errors("simulate", data)


def test_a_report_with_a_derived_drift_bound_validates(tmp_path: Path, schema_errors) -> None:
    out = tmp_path / "dynamics.json"
    assert cli.main(["check", str(ROOT / "specs" / "uav_crosstrack.yaml"), "--format", "json", "--output", str(out)]) == 0
    report = json.loads(out.read_text())
    assert report["quantities"]["drift_bound"]["used_as_drift"] is True
    assert schema_errors("check", report) == []
    report["quantities"]["drift_bound"]["bracket"] = [None]  # a bracket has two ends
    assert schema_errors("check", report)
