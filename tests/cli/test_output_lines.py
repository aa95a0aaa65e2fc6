"""What a person reads besides the report: each error once, one verdict line per spec where the
report is elsewhere, a summary line for several specs, a pass line for --expect, --quiet, the
spec's own time under --progress, and a time written with its unit answered with the number of
seconds meant.

Truth by hand: specs/v2v_platoon.yaml proves (13 obligations), v2v_platoon_published.yaml is
refuted (12 proved, 1 refuted: the paper's 5.55 m region), tests/corpus/strict_inequality.yaml is
invalid ('gap > 3' is not closed).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from cips_verify.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
PROVED, REFUTED = str(ROOT / "specs" / "v2v_platoon.yaml"), str(ROOT / "specs" / "v2v_platoon_published.yaml")
INVALID = str(ROOT / "tests" / "corpus" / "strict_inequality.yaml")


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_a_spec_error_is_one_line_on_stderr_and_not_repeated_on_stdout(capsys):
    code, out, err = run(capsys, "check", INVALID)
    assert code == 3
    assert err.count("strict inequality") == 1 and out.count("strict inequality") == 0
    assert "verdict: INVALID (not checked)" in out


def test_a_saved_text_report_keeps_the_error_line(tmp_path, capsys):
    """The file is read later, without the terminal's stderr: there the error is written out."""
    code, out, err = run(capsys, "check", INVALID, "-o", str(tmp_path / "r.txt"))
    assert code == 3 and err.count("strict inequality") == 1
    assert "strict inequality" in (tmp_path / "r.txt").read_text()
    assert out == f"{INVALID}: INVALID (not checked)\n"


def test_several_specs_end_with_one_summary_line(capsys):
    code, out, _ = run(capsys, "check", PROVED, REFUTED, INVALID)
    assert code == 3
    assert re.search(r"^3 specs: 1 proved, 1 refuted, 0 unknown, 1 invalid in [0-9.]+ s$", out.splitlines()[-1])


def test_one_spec_has_no_summary_line(capsys):
    _, out, _ = run(capsys, "check", PROVED)
    assert "specs:" not in out


def test_quiet_prints_one_verdict_line_per_spec(capsys):
    code, out, _ = run(capsys, "check", "--quiet", "--no-timings", PROVED, REFUTED)
    assert code == 1
    assert out.splitlines() == [
        f"{PROVED}: PROVED (13 proved)",
        f"{REFUTED}: REFUTED (12 proved, 1 refuted)",
        "2 specs: 1 proved, 1 refuted, 0 unknown",
    ]


def test_a_machine_readable_report_on_stdout_sends_the_summary_to_stderr(capsys):
    code, out, err = run(capsys, "check", "--format", "json", PROVED, REFUTED)
    assert code == 1 and out.lstrip().startswith("{")
    assert err.startswith("2 specs: 1 proved, 1 refuted, 0 unknown in ")


def test_expect_says_that_it_passed(tmp_path, capsys):
    manifest = tmp_path / "EXPECTED"
    manifest.write_text(f"{Path(REFUTED).name} refuted\n")
    (tmp_path / Path(REFUTED).name).write_text(Path(REFUTED).read_text())
    (tmp_path / Path(PROVED).name).write_text(Path(PROVED).read_text())
    code, out, _ = run(capsys, "check", "--quiet", str(tmp_path), "--expect", str(manifest))
    assert code == 0
    assert out.splitlines()[-1] == f"cips-verify: every verdict is the one {manifest} expects (2 specs)"


def test_expect_prints_no_pass_line_when_a_verdict_differs(tmp_path, capsys):
    manifest = tmp_path / "EXPECTED"
    manifest.write_text("")  # unlisted: proved, but the published spec is refuted
    (tmp_path / "p.yaml").write_text(Path(REFUTED).read_text())
    code, out, err = run(capsys, "check", "--quiet", str(tmp_path / "p.yaml"), "--expect", str(manifest))
    assert code == 1 and "expects" not in out and "expected proved" in err


def test_progress_shows_each_spec_s_own_time(capsys):
    _, _, err = run(capsys, "check", "--quiet", "--progress", PROVED, REFUTED)
    lines = [line for line in err.splitlines() if line.startswith("cips-verify: [")]
    assert len(lines) == 2
    for line in lines:
        assert re.search(r": (proved|refuted) \([0-9]+\.[0-9] s\)$", line), line


@pytest.mark.parametrize(
    "written, meant", [("500 ms", "0.5"), ("60s", "60"), ("2 min", "120"), ("250 us", "0.00025"), ("1 h", "3600")]
)
def test_a_time_with_its_unit_is_answered_with_the_seconds_meant(tmp_path, capsys, written, meant):
    spec = tmp_path / "unit.yaml"
    spec.write_text(Path(PROVED).read_text().replace("latency: 0.1 ", f"latency: {written} ", 1))
    code, _, err = run(capsys, "check", str(spec))
    assert code == 3
    assert f"write '{meant}' for" in err and "*" not in err.split("Times are")[1], err


def test_a_coordinate_named_like_a_unit_gets_the_product_hint(tmp_path, capsys):
    """`2 ms` where ms is a coordinate is a missing '*', not a duration."""
    spec = tmp_path / "ms.yaml"
    spec.write_text(Path(PROVED).read_text().replace("gap", "ms").replace("ms >= 3\n", "2 ms >= 3\n", 1))
    code, _, err = run(capsys, "check", str(spec))
    assert code == 3 and "write '2*ms'" in err and "seconds" not in err, err


def test_an_unknown_out_of_time_says_how_to_give_it_longer(tmp_path, capsys):
    """A quartic A with no exact erosion rule, a claimed disk decided by a nonlinear solver query,
    and a budget of 10 ms per obligation, which that query cannot meet."""
    spec = tmp_path / "slow.yaml"
    spec.write_text(
        "cips: 1\nname: slow\nspace: {coordinates: [x, y], norm: euclidean}\n"
        "admissible: ['x**4 + y**4 - 3*x**2*y + x*y**3 <= 5']\ndrift: {lipschitz: 0.3}\n"
        "timing: {sample_period: 0.2, latency: 0.1}\nregeneration: {reset: {x: 0.1, y: 0.2}}\n"
        "window: 10\nclaims: {robust_region: ['x**2 + y**2 <= 1.3']}\n"
    )
    code, out, _ = run(capsys, "check", "--timeout", "0.01", str(spec))
    assert code == 2
    lines = [line for line in out.splitlines() if "reason:" in line and ("ran out" in line or "timeout" in line)]
    assert lines and all("raise --timeout" in line for line in lines), out


def test_the_json_report_says_where_the_seconds_went(capsys):
    """The stages (model, quantities, obligations) add up to the spec's seconds, so the SOS
    path's time in the quantities (the SDP solves and their exact checks), which the
    obligations' own seconds never showed, is in the report."""
    import json

    code, out, _ = run(capsys, "check", "--format", "json", str(ROOT / "specs" / "cassini_peanut.yaml"))
    assert code == 0
    report = json.loads(out)
    stages = report["stages"]
    assert set(stages) == {"model", "quantities", "obligations"}
    assert abs(sum(stages.values()) - report["seconds"]) < 1e-5
