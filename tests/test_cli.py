"""The `cips-verify check` command line: exit codes, the JSON schema, one-line errors, several
specs and directories, --output. In-process through `cips_verify.cli.main`, and through a
subprocess for the exit codes a shell sees."""

from __future__ import annotations

import ast
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import sympy
from sympy.parsing.sympy_parser import parse_expr  # tests only: the package must never do this

import cips_verify
from cips_verify.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
SPECS = ROOT / "specs"
CORPUS = Path(__file__).parent / "corpus"
Q = sympy.Rational


def run_cli(*args: str, capsys) -> tuple[int, str, str]:
    code = main(list(args))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def json_of(spec: Path, capsys) -> tuple[int, dict]:
    code, out, err = run_cli("check", "--format", "json", str(spec), capsys=capsys)
    assert err == ""
    return code, json.loads(out)


# -- exit codes --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("spec", "code"),
    [
        (SPECS / "v2v_platoon.yaml", 0),
        pytest.param(SPECS / "v2v_platoon_published.yaml", 1, marks=pytest.mark.slow),  # a shell and a whole check each
        pytest.param(CORPUS / "reset_set_quartic.yaml", 2, marks=pytest.mark.slow),
        (CORPUS / "strict_inequality.yaml", 3),
    ],
)
def test_exit_codes_from_a_shell(spec, code):
    done = subprocess.run(
        [sys.executable, "-m", "cips_verify.cli.main", "check", str(spec)], capture_output=True, text=True, timeout=120, cwd=ROOT
    )
    assert done.returncode == code, done.stderr
    assert "Traceback" not in done.stderr


@pytest.mark.slow
def test_the_command_skips_teardown_but_delivers_every_byte(tmp_path):
    # `run` ends the process with os._exit once the streams are flushed: megabytes of JSON on a
    # pipe and the same report in a file arrive whole, with the exit code `main` returned
    # (buffered, as a shell's are: unbuffered streams would hide a missing flush)
    specs = sorted(SPECS.glob("*.yaml"))[:6]
    argv = [sys.executable, "-m", "cips_verify.cli.main", "check", "--format", "json", *map(str, specs)]
    env = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    piped = subprocess.run(argv, capture_output=True, text=True, timeout=600, cwd=ROOT, env=env)
    report = json.loads(piped.stdout)
    assert [r["spec"]["file"] for r in report["reports"]] == [str(p) for p in specs]
    assert piped.returncode == report["exit_code"]
    target = tmp_path / "report.json"
    with target.open("w", encoding="utf-8") as handle:
        into_file = subprocess.run(argv, stdout=handle, stderr=subprocess.PIPE, text=True, timeout=600, cwd=ROOT, env=env)
    assert into_file.returncode == piped.returncode
    assert _outline(json.loads(target.read_text(encoding="utf-8"))) == _outline(report)
    small = subprocess.run(
        [*argv[: -len(specs)], str(CORPUS / "strict_inequality.yaml")],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=ROOT,
        env=env,
    )  # a report smaller than one buffer
    assert small.returncode == 3
    assert json.loads(small.stdout)["verdict"] == "invalid"


@pytest.mark.parametrize(
    "argv",
    [
        pytest.param(["check", "--format", "text", str(SPECS)], marks=pytest.mark.slow),
        pytest.param(["check", "--format", "json", str(SPECS)], marks=pytest.mark.slow),
        pytest.param(["check", "--jobs", "2", str(SPECS)], marks=pytest.mark.slow),
        pytest.param(
            ["recheck", *[str(ROOT / "certificates" / f"{n}.json") for n in ("v2v_platoon", "uav_slam", "box_max_norm")]],
            marks=pytest.mark.slow,
        ),
    ],
    ids=["check-text", "check-json", "check-jobs", "recheck"],
)
def test_a_reader_that_closes_the_pipe_stops_the_run_with_141_not_an_internal_error(argv):
    # `cips-verify check specs/ | head`: as SIGPIPE stops a C program; no "internal error", no
    # traceback, no exit code that reads as a verdict (buffered streams, as a shell's are)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    run = subprocess.Popen(
        [sys.executable, "-m", "cips_verify.cli.main", *argv],
        cwd=ROOT,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    run.stdout.read(100)
    run.stdout.close()
    with run.stderr:
        err = run.stderr.read()
    assert run.wait(timeout=600) == 141
    assert err.splitlines() == ["cips-verify: the report's output was closed (broken pipe); every worker process was ended"]


def _outline(report: dict) -> list:
    """What a run must repeat: each spec's obligations and verdicts (timings differ)."""
    return [(r["spec"]["file"], [(o["id"], o["verdict"]) for o in r["obligations"]]) for r in report["reports"]]


@pytest.mark.parametrize(
    "argv",
    [
        [],
        ["check"],
        ["check", "--format", "xml", str(SPECS / "v2v_platoon.yaml")],
        ["check", "--timeout", "0", str(SPECS / "v2v_platoon.yaml")],
        ["check", "--timeout", "-1", str(SPECS / "v2v_platoon.yaml")],
        ["check", "no/such/spec.yaml"],
        ["frobnicate"],
    ],
)
def test_usage_errors_exit_3_not_2(argv, capsys):
    # argparse's own exit code 2 would read as "unknown"; usage errors are 3
    try:
        code = main(argv)
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err
    assert code == 3
    assert "Traceback" not in err and err.strip()


def test_an_empty_directory_is_a_usage_error(tmp_path, capsys):
    code, _, err = run_cli("check", str(tmp_path), capsys=capsys)
    assert code == 3 and "no *.yaml" in err


# -- one line for bad input ----------------------------------------------------------------------


HEAD = "cips: 1\nname: bad\nspace:\n  coordinates: [gap]\n"
TAIL = "drift: {lipschitz: 8.5}\ntiming: {sample_period: 0.3, latency: 0.1}\nregeneration:\n  reset: {gap: 20}\nwindow: 100\n"
BAD = {  # the spec text, and a word the message must contain
    "strict": (HEAD + "admissible:\n  - gap > 3\n" + TAIL, "strict inequality"),
    "yaml": (HEAD + "admissible: [gap >= 3\n" + TAIL, "YAML"),
    "key": (HEAD + "admissible: [gap >= 3]\n" + TAIL + "rate: 3\n", "unknown key"),
    "code": (HEAD + 'admissible: [\'__import__("os").system("touch pwned")\']\n' + TAIL, "admissible"),
    "tab": (HEAD + "admissible: [gap >= 3]\n\t" + TAIL, "YAML"),
}


@pytest.mark.parametrize("kind", sorted(BAD))
def test_bad_input_is_one_located_line_without_traceback(kind, tmp_path, capsys, monkeypatch):
    text, what = BAD[kind]
    path = tmp_path / f"{kind}.yaml"
    path.write_text(text, encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    code, out, err = run_cli("check", str(path), capsys=capsys)
    assert code == 3
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    match = re.match(rf"{re.escape(str(path))}:(\d+):(\d+): ", lines[0])
    assert match, lines[0]
    assert 1 <= int(match.group(1)) <= text.count("\n") + 1
    assert what.lower() in lines[0].lower()
    assert "Traceback" not in err
    assert not (tmp_path / "pwned").exists()  # nothing the spec says is run as code


def test_a_latency_beyond_the_horizon_is_located_at_the_latency(capsys):
    path = CORPUS / "latency_exceeds_horizon.yaml"
    code, _, err = run_cli("check", str(path), capsys=capsys)
    assert code == 3
    (line,) = err.strip().splitlines()
    where = re.match(rf"{re.escape(str(path))}:(\d+):(\d+): timing.latency", line)
    assert where, line
    row = path.read_text(encoding="utf-8").splitlines()[int(where.group(1)) - 1]
    assert "latency" in row


def test_the_package_never_parses_user_text_with_sympy():
    """sympy's parse_expr and sympify(str) call eval: no module of the package imports the parser."""
    for source in Path(cips_verify.__file__).parent.rglob("*.py"):
        tree = ast.parse(source.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module:
                assert "sympy.parsing" not in node.module, source
            if isinstance(node, ast.Import):
                assert not any("sympy.parsing" in a.name for a in node.names), source
            if isinstance(node, ast.Attribute):
                assert node.attr != "parse_expr", source


# -- the JSON report -------------------------------------------------------------------------------

TOP = {"schema", "tool", "spec", "verdict", "exit_code", "seconds", "obligations", "quantities"}
OBLIGATION = {
    "id",
    "title",
    "verdict",
    "paper",
    "erratum",
    "proof",
    "seconds",
    "summary",
    "counterexample",
    "witness",
    "location",
    "queries",
}


def quantity_objects(node):
    if isinstance(node, dict):
        if "exact" in node and "value" in node:
            yield node
        for value in node.values():
            yield from quantity_objects(value)
    elif isinstance(node, list):
        for value in node:
            yield from quantity_objects(value)


@pytest.mark.parametrize(
    "name",
    ["v2v_platoon", "v2v_platoon_published", "uav_slam", pytest.param("disk_obstacle", marks=pytest.mark.slow), "composition"],
)  # about 3 s
def test_json_schema(name, capsys):
    code, report = json_of(SPECS / f"{name}.yaml", capsys)
    assert TOP <= set(report)
    assert report["schema"] == "cips-verify/check/1"
    assert report["exit_code"] == code
    assert report["verdict"] in ("proved", "refuted", "unknown", "error")
    assert report["spec"]["file"].endswith(f"{name}.yaml")
    ids = [o["id"] for o in report["obligations"]]
    assert len(ids) == len(set(ids))
    for o in report["obligations"]:
        assert OBLIGATION <= set(o), set(OBLIGATION) - set(o)
        assert o["verdict"] in ("proved", "refuted", "unknown", "error")
        assert isinstance(o["seconds"], float) and o["seconds"] >= 0
        assert o["paper"]
        if o["verdict"] == "refuted":
            assert o["counterexample"]
        for query in o["queries"]:
            assert query["status"] in ("sat", "unsat", "unknown", "error")
    verdicts = {o["verdict"] for o in report["obligations"]}
    assert (report["verdict"] == "proved") == (verdicts == {"proved"})
    assert (report["verdict"] == "refuted") == ("refuted" in verdicts)
    objects = list(quantity_objects(report["quantities"]))
    assert objects
    for q in objects:
        if q["exact"] == "oo":
            assert q["value"] is None
            continue
        value = parse_expr(q["exact"])
        assert value.is_real and value.is_number
        assert q["value"] == float(value)


def test_json_quantities_are_the_paper_numbers(capsys):
    _, uav = json_of(SPECS / "uav_slam.yaml", capsys)
    q = uav["quantities"]
    assert parse_expr(q["tau_star"]["exact"]) == Q(900, 361)
    assert parse_expr(q["trigger_time"]["exact"]) == Q(15473, 7220)
    assert parse_expr(q["trajectory_exit"]["exact"]) == Q(900, 361)
    assert q["tau_star"]["unit"] == "s" and q["tau_star"]["binding"] == "e <= 1.5"
    _, v2v = json_of(SPECS / "v2v_platoon.yaml", capsys)
    (constraint,) = v2v["quantities"]["robust_region"]["constraints"]
    relation = parse_expr(constraint["exact"])
    gap = sympy.Symbol("gap")
    assert isinstance(relation, sympy.GreaterThan) and relation.rhs == 0
    assert sympy.solve(relation.lhs, gap) == [Q(32, 5)] and sympy.diff(relation.lhs, gap) > 0
    assert constraint["text"] == "gap >= 6.4"
    assert parse_expr(v2v["quantities"]["tau_dt"]["exact"]) == Q(9, 5)


def test_json_refutation_carries_the_exact_witness(capsys):
    code, report = json_of(SPECS / "v2v_platoon_published.yaml", capsys)
    assert code == 1
    (claim,) = [o for o in report["obligations"] if o["id"] == "claims.robust_region"]
    assert claim["verdict"] == "refuted" and claim["erratum"] and "E1" in claim["erratum"]
    w = {k: Q(v) for k, v in claim["witness"].items()}
    assert w["c!gap"] >= Q(111, 20) and abs(w["u_gap"]) <= Q(17, 2) * w["delta"] and w["c!gap"] + w["u_gap"] < 3
    assert re.match(r".*v2v_platoon_published\.yaml:\d+:\d+$", claim["location"])


def test_infinite_horizons_are_oo_with_a_null_value(tmp_path, capsys):
    path = tmp_path / "bounded.yaml"
    path.write_text(
        HEAD.replace("bad", "bounded") + 'admissible: [gap >= 3]\ndrift: {modulus: "min(h, 1)"}\n'
        "timing: {sample_period: 0.3, latency: 0.1}\nregeneration:\n  reset: {gap: 20}\nwindow: 100\n"
    )
    _, report = json_of(path, capsys)
    assert report["quantities"]["tau_star"] == {"exact": "oo", "value": None, "unit": "s"}


# -- several specs, directories, --output ------------------------------------------------------------


def test_a_directory_of_specs_gives_one_report_each(tmp_path, capsys):
    for name in ("v2v_platoon", "v2v_platoon_published"):
        (tmp_path / f"{name}.yaml").write_text((SPECS / f"{name}.yaml").read_text())
    (tmp_path / "notes.txt").write_text("not a spec")
    code, out, err = run_cli("check", "--format", "json", str(tmp_path), capsys=capsys)
    assert code == 1  # the worst of 0 and 1
    data = json.loads(out)
    assert data["exit_code"] == 1
    files = [Path(r["spec"]["file"]).name for r in data["reports"]]
    assert files == ["v2v_platoon.yaml", "v2v_platoon_published.yaml"]
    assert [r["verdict"] for r in data["reports"]] == ["proved", "refuted"]


def test_text_report_for_several_specs_and_the_worst_exit_code(capsys):
    code, out, _ = run_cli(
        "check", "--no-timings", str(SPECS / "v2v_platoon.yaml"), str(CORPUS / "reset_set_quartic.yaml"), capsys=capsys
    )
    assert code == 2  # 2 (unknown) over 0
    assert "v2v-platoon" in out and "2 specs: 1 proved, 0 refuted, 1 unknown" in out
    assert out.count("verdict: ") == 2


def test_invalid_outranks_refuted(tmp_path, capsys):
    code, out, err = run_cli(
        "check",
        "--format",
        "json",
        str(SPECS / "v2v_platoon_published.yaml"),
        str(CORPUS / "strict_inequality.yaml"),
        capsys=capsys,
    )
    assert code == 3
    lines = err.strip().splitlines()  # the error once, then the run's summary (stdout is the JSON)
    assert len(lines) == 2 and "strict inequality" in lines[0], lines
    assert lines[1].startswith("2 specs: 0 proved, 1 refuted, 0 unknown, 1 invalid in "), lines


def test_json_for_several_specs_always_has_the_combined_exit_code(capsys):
    code, out, _ = run_cli(
        "check",
        "--format",
        "json",
        str(SPECS / "v2v_platoon_published.yaml"),
        str(CORPUS / "strict_inequality.yaml"),
        capsys=capsys,
    )
    data = json.loads(out)
    assert data["exit_code"] == code == 3


@pytest.mark.parametrize("fmt", ["text", "json"])
def test_output_goes_to_the_file(fmt, tmp_path, capsys):
    target = tmp_path / "report.out"
    code, out, err = run_cli(
        "check", "--format", fmt, "--output", str(target), str(SPECS / "v2v_platoon_published.yaml"), capsys=capsys
    )
    assert code == 1
    # the report is in the file; stdout has the spec's verdict line, for the log of a CI job
    assert out.startswith(f"{SPECS / 'v2v_platoon_published.yaml'}: REFUTED (12 proved, 1 refuted) in ") and err == ""
    assert len(out.splitlines()) == 1
    text = target.read_text(encoding="utf-8")
    if fmt == "json":
        assert json.loads(text)["verdict"] == "refuted"
    else:
        assert "REFUTED  claims.robust_region" in text and "gap = 2.15 m at t = 0.7" in text


def test_text_report_streams_counterexample_and_verdict(capsys):
    code, out, _ = run_cli("check", "--no-timings", str(SPECS / "v2v_platoon_published.yaml"), capsys=capsys)
    assert code == 1
    lines = out.splitlines()
    refuted = [i for i, line in enumerate(lines) if line.strip().startswith("REFUTED")]
    assert len(refuted) == 1 and "claims.robust_region" in lines[refuted[0]]
    assert "counterexample: gap = 8.1 m at t = 0" in lines[refuted[0] + 1]
    (verdict,) = [line.strip() for line in lines if line.strip().startswith("verdict:")]
    assert re.fullmatch(r"verdict: REFUTED \(\d+ proved, 1 refuted\)", verdict), verdict  # --no-timings: no seconds
