"""The CI gate: --fail-on, --expect manifests, --jobs, certificate options, lazy imports."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from .conftest import ROOT, check_here, cli

SADDLE = """cips: 1
name: saddle
summary: non-convex, no SOS box, so most obligations stay unknown
space: {coordinates: [x, y], norm: euclidean}
admissible: [x*y <= 1]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration: {reset: {x: 0, y: 0}}
window: 10
"""


@pytest.fixture()
def saddle(tmp_path):
    path = tmp_path / "saddle.yaml"
    path.write_text(SADDLE)
    return path


@pytest.mark.slow
def test_fail_on_unknown_is_the_strict_default(saddle):
    assert check_here("check", str(saddle)).returncode == 2
    assert check_here("check", str(saddle), "--fail-on", "unknown").returncode == 2


@pytest.mark.slow
def test_fail_on_refuted_lets_unknown_pass_but_not_refutations(saddle):
    assert check_here("check", str(saddle), "--fail-on", "refuted").returncode == 0
    both = check_here("check", str(saddle), "specs/v2v_platoon_published.yaml", "--fail-on", "refuted")
    assert both.returncode == 1


@pytest.mark.slow
def test_fail_on_refuted_turns_unknown_junit_errors_into_skips(saddle, tmp_path):
    strict, lenient = tmp_path / "strict.xml", tmp_path / "lenient.xml"
    check_here("check", str(saddle), "--format", "junit", "-o", str(strict))
    check_here("check", str(saddle), "--format", "junit", "--fail-on", "refuted", "-o", str(lenient))
    assert "<error" in strict.read_text() and "<skipped" not in strict.read_text()
    assert "<skipped" in lenient.read_text() and "<error" not in lenient.read_text()


def test_invalid_specs_fail_whatever_fail_on_says(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(SADDLE.replace("x*y <= 1", "x*y < 1"))
    done = check_here("check", str(bad), "--fail-on", "refuted")
    assert done.returncode == 3 and len(done.stderr.strip().splitlines()) == 1


@pytest.mark.slow
def test_expect_passes_listed_refutations_and_fails_surprises(tmp_path):
    specs = tmp_path / "specs"
    specs.mkdir()
    for name in ("v2v_platoon_published.yaml", "v2v_platoon.yaml"):
        (specs / name).write_text((ROOT / "specs" / name).read_text())
    manifest = specs / "EXPECTED"
    manifest.write_text("v2v_platoon_published.yaml refuted  # correction E1\n")
    assert check_here("check", str(specs), "--expect", str(manifest)).returncode == 0
    manifest.write_text("v2v_platoon_published.yaml refuted\nv2v_platoon.yaml refuted\n")
    surprise = check_here("check", str(specs), "--expect", str(manifest))
    assert surprise.returncode == 1
    assert "v2v_platoon.yaml: expected refuted" in surprise.stderr and "EXPECTED:2" in surprise.stderr
    manifest.write_text("")
    assert check_here("check", str(specs), "--expect", str(manifest)).returncode == 1  # unlisted must be proved


def test_a_bad_manifest_line_is_one_clear_error(tmp_path):
    manifest = tmp_path / "EXPECTED"
    manifest.write_text("v2v_platoon.yaml maybe\n")
    done = check_here("check", "specs/v2v_platoon.yaml", "--expect", str(manifest))
    assert done.returncode == 3 and "EXPECTED:1" in done.stderr and "Traceback" not in done.stderr
    manifest.write_text("gone.yaml proved\n")
    assert "does not exist" in check_here("check", "specs/v2v_platoon.yaml", "--expect", str(manifest)).stderr


def test_recheck_expect_holds_undecided_certificates_to_their_line(tmp_path):
    manifest = tmp_path / "EXPECTED"
    manifest.write_text(f"{ROOT / 'specs' / 'v2v_platoon_published.yaml'} refuted undecided\n")
    done = cli("recheck", "certificates/v2v_platoon_published.json", "--expect", str(manifest))
    assert done.returncode == 1 and "expected undecided" in done.stderr and "got re-verified" in done.stderr


def _verdicts(report: dict) -> list:
    return [
        (r["spec"]["file"], r["verdict"], [(o["id"], o["verdict"], o["counterexample"], o["witness"]) for o in r["obligations"]])
        for r in report["reports"]
    ]


@pytest.mark.slow
def test_jobs_2_gives_the_results_of_jobs_1(tmp_path):
    specs = ("specs/v2v_platoon_published.yaml", "specs/uav_slam_published.yaml", "specs/composition.yaml")
    one, two = tmp_path / "one", tmp_path / "two"
    first = cli("check", *specs, "--format", "json", "--certificates", str(one))
    second = cli("check", *specs, "--format", "json", "--jobs", "2", "--certificates", str(two))
    assert first.returncode == second.returncode == 1
    assert _verdicts(json.loads(first.stdout)) == _verdicts(json.loads(second.stdout))
    for path in one.iterdir():
        assert path.read_bytes() == (two / path.name).read_bytes()


@pytest.mark.slow
def test_text_output_of_jobs_2_is_in_input_order():
    done = cli("check", "specs/v2v_platoon.yaml", "specs/box_max_norm.yaml", "--jobs", "2", "--no-timings")
    headers = [line for line in done.stdout.splitlines() if line.startswith("specs/")]
    assert headers == ["specs/v2v_platoon.yaml: v2v-platoon", "specs/box_max_norm.yaml: box-max-norm"]


@pytest.mark.slow
def test_progress_goes_to_stderr_only_when_asked():
    quiet = check_here("check", "specs/v2v_platoon.yaml", "--format", "json")
    loud = check_here("check", "specs/v2v_platoon.yaml", "--format", "json", "--progress")
    assert "[1/1]" not in quiet.stderr and "[1/1] specs/v2v_platoon.yaml: proved" in loud.stderr
    assert "checking v2v-platoon" in loud.stderr and "erosion.soundness: proved" in loud.stderr  # per obligation
    assert "erosion.soundness" not in quiet.stderr
    assert json.loads(loud.stdout)["verdict"] == "proved"


def test_certificate_options_refuse_ambiguity(tmp_path):
    many = check_here("check", "specs/v2v_platoon.yaml", "specs/box_max_norm.yaml", "--certificate", str(tmp_path / "x.json"))
    assert many.returncode == 3 and "--certificates DIR" in many.stderr
    (tmp_path / "a").mkdir(), (tmp_path / "b").mkdir()
    for d in ("a", "b"):
        (tmp_path / d / "same.yaml").write_text((ROOT / "specs" / "v2v_platoon.yaml").read_text())
    clash = check_here(
        "check", str(tmp_path / "a" / "same.yaml"), str(tmp_path / "b" / "same.yaml"), "--certificates", str(tmp_path)
    )
    assert clash.returncode == 3 and "rename one" in clash.stderr
    assert check_here("check", "specs/v2v_platoon.yaml", "--jobs", "0").returncode == 3


def test_check_with_a_certificate_does_not_import_cvxpy_or_casadi(tmp_path):
    code = (
        f"import sys; from cips_verify.cli.main import main; "
        f"code = main(['check', 'specs/v2v_platoon.yaml', '--certificate', {str(tmp_path / 'c.json')!r}, '--format', 'sarif', '-o', {str(tmp_path / 'r.sarif')!r}]); "
        "heavy = sorted(m for m in sys.modules if m.split('.')[0] in ('cvxpy', 'casadi', 'clarabel')); "
        "print(heavy); raise SystemExit(code or bool(heavy))"
    )
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
