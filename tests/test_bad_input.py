"""The bad-input corpus: every failure is a clear verdict, nothing is lost.

Each class is run as a shell would run it (a subprocess, so the exit code is the process's and
a hang is a failed test, not a hung suite) and must give its exact exit code, one line on
stderr that names the file or the option, and no traceback:

- internal errors (an exception injected into the pipeline): exit 4, never 1;
- several specs with an invalid and a crashing one: the others are checked, every spec is in
  the JSON, JUnit and SARIF reports, the code is the worst (4 > 3 > 1 > 2 > 0);
- outputs that are inputs, missing output directories, atomic replacement;
- special files (FIFO, device, /proc/self/mem), NaN/inf/negative options, huge windows;
- the input limits of the README's table, and the table itself against the code;
- SIGTERM and SIGINT: exit 143 / 130, one line, no process of the run left alive.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.foundation import files
from cips_verify.cli.arguments import MAX_TIMEOUT_S, seconds
from cips_verify.foundation.errors import UsageError
from cips_verify.simulation import harness
from cips_verify.cli import simulate as simulate_cli
from cips_verify.spec import loader, yaml_nodes
from cips_verify.spec.expr import parser, tokens
from cips_verify.spec.schema import drift, space

ROOT = Path(__file__).resolve().parent.parent
CORPUS = Path(__file__).parent / "bad_input"
GOOD = CORPUS / "good.yaml"
INVALID = CORPUS / "invalid_strict.yaml"
TIMEOUT_S = 300  # a hang fails the test instead of blocking the suite
SLOW = pytest.mark.slow  # a run that imports a whole stage (about a second each): one per class stays fast

# Raises inside the pipeline for every spec whose file name contains "crash": a bug of ours.
CRASH = """
import importlib, sys
pipeline = importlib.import_module("cips_verify.pipeline")  # the module the runner takes check from
real = pipeline.check
def check(spec, *args, **kwargs):
    if "crash" in spec.source:
        raise TypeError("injected failure")
    return real(spec, *args, **kwargs)
pipeline.check = check
from cips_verify.cli.main import main
raise SystemExit(main(sys.argv[1:]))
"""


def cli(*args: str, crash: bool = False) -> subprocess.CompletedProcess:
    head = ["-c", CRASH] if crash else ["-m", "cips_verify.cli.main"]
    return subprocess.run([sys.executable, *head, *map(str, args)], cwd=ROOT, capture_output=True, text=True, timeout=TIMEOUT_S)


def one_line(done: subprocess.CompletedProcess, *names: object) -> str:
    """The single stderr line, which must name each of `names`; never a traceback."""
    assert "Traceback" not in done.stderr + done.stdout
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    for name in names:
        assert str(name) in lines[0], lines[0]
    return lines[0]


def crashing_copy(tmp_path: Path, name: str = "crash.yaml") -> Path:
    path = tmp_path / name
    path.write_text(GOOD.read_text())
    return path


# -- internal errors --------------------------------------------------------------------------------


def test_an_internal_error_is_exit_4_with_one_line_naming_the_spec(tmp_path):
    spec = crashing_copy(tmp_path)
    done = cli("check", spec, crash=True)
    assert done.returncode == 4
    line = one_line(done, spec, "internal error", "TypeError: injected failure")
    assert "--debug" in line


@pytest.mark.slow
def test_debug_adds_the_traceback(tmp_path):
    spec = crashing_copy(tmp_path)
    done = cli("--debug", "check", spec, crash=True)
    assert done.returncode == 4
    assert "Traceback (most recent call last)" in done.stderr and "injected failure" in done.stderr


def test_an_internal_error_in_a_delegated_subcommand_names_the_spec(tmp_path, monkeypatch, capsys):
    from cips_verify.cli import main as top

    monkeypatch.setattr(simulate_cli, "prepare", lambda spec: 1 / 0)
    assert top.main(["simulate", str(GOOD)]) == 4
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith(f"cips-verify: {GOOD}: internal error: ZeroDivisionError")


@pytest.mark.slow
def test_a_modulus_undefined_at_zero_is_invalid_or_refuted_never_a_traceback():
    spec = CORPUS / "modulus_undefined_at_zero.yaml"
    done = cli("check", spec, "--format", "json")
    assert done.returncode in (1, 3), done.stderr
    if done.returncode == 3:
        one_line(done, spec, "drift.modulus")
    else:
        refuted = [o["id"] for o in json.loads(done.stdout)["obligations"] if o["verdict"] == "refuted"]
        assert refuted == ["drift.modulus"]


# -- several specs: nothing is lost -------------------------------------------------------------------


@pytest.mark.slow
@pytest.mark.parametrize("jobs", ["1", "2"])
def test_every_spec_is_in_every_report_and_the_code_is_the_worst(jobs, tmp_path):
    crash = crashing_copy(tmp_path)
    specs = [GOOD, INVALID, crash, GOOD.parent / "limit_exponent.yaml"]
    reports = {}
    for fmt in ("json", "junit", "sarif"):
        out = tmp_path / f"report.{fmt}"
        done = cli("check", *specs, "--jobs", jobs, "--format", fmt, "-o", out, crash=True)
        assert done.returncode == 4, done.stderr
        assert "Traceback" not in done.stderr
        errors = done.stderr.strip().splitlines()
        assert [e.split(":")[0] for e in errors] == [str(INVALID), str(crash), str(specs[3])]
        reports[fmt] = out.read_text()
    data = json.loads(reports["json"])
    assert data["exit_code"] == 4
    assert [(r["spec"]["file"], r["verdict"]) for r in data["reports"]] == [
        (str(GOOD), "proved"),
        (str(INVALID), "invalid"),
        (str(crash), "internal-error"),
        (str(specs[3]), "invalid"),
    ]
    assert data["reports"][1]["error"]["location"].startswith(f"{INVALID}:5:")
    suites = ET.fromstring(reports["junit"]).findall("testsuite")
    assert [s.get("file") for s in suites] == [str(s) for s in specs]
    for suite in suites[1:]:
        (case,) = suite.findall("testcase")
        assert suite.get("errors") == "1" and case.find("error") is not None
    assert suites[2].find("testcase/error").get("type") == "internal-error"
    results = json.loads(reports["sarif"])["runs"][0]["results"]
    failed = [
        (r["ruleId"], r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"])
        for r in results
        if r["ruleId"] in ("spec.invalid", "cips-verify.internal-error")
    ]
    assert failed == [("spec.invalid", str(INVALID)), ("cips-verify.internal-error", str(crash)), ("spec.invalid", str(specs[3]))]
    assert all(r["level"] == "error" and r["kind"] == "fail" for r in results if r["ruleId"].endswith(("invalid", "error")))


def test_invalid_specs_fail_junit_even_with_fail_on_refuted(tmp_path):
    out = tmp_path / "gate.xml"
    done = cli("check", INVALID, "--format", "junit", "--fail-on", "refuted", "-o", out)
    assert done.returncode == 3
    root = ET.parse(out).getroot()
    assert root.get("errors") == "1" and root.find("testsuite").get("file") == str(INVALID)


@pytest.mark.slow
def test_reports_of_unchecked_specs_validate_against_their_schemas(tmp_path):
    import jsonschema
    import xmlschema

    schemas = ROOT / "tests" / "certificates" / "schemas"
    specs = (INVALID, CORPUS / "limit_exponent.yaml")
    junit, sarif = tmp_path / "gate.xml", tmp_path / "gate.sarif"
    assert cli("check", *specs, "--format", "junit", "-o", junit).returncode == 3
    assert cli("check", *specs, "--format", "sarif", "-o", sarif).returncode == 3
    xmlschema.XMLSchema(str(schemas / "junit.xsd")).validate(str(junit))
    schema = json.loads((schemas / "sarif-2.1.0-subset.schema.json").read_text())
    log = json.loads(sarif.read_text())
    jsonschema.Draft7Validator(schema, format_checker=jsonschema.FormatChecker()).validate(log)
    regions = [r["locations"][0]["physicalLocation"]["region"]["startLine"] for r in log["runs"][0]["results"]]
    assert regions == [5, 5]  # each at the line of its error


# -- outputs never destroy inputs -----------------------------------------------------------------------


def spec_copy(tmp_path: Path) -> tuple[Path, bytes]:
    path = tmp_path / "v.yaml"
    path.write_bytes(GOOD.read_bytes())
    return path, path.read_bytes()


@pytest.mark.parametrize("option", ["-o", "--output", "--certificate"])
def test_an_output_that_is_the_spec_is_refused_and_the_spec_kept(option, tmp_path):
    spec, before = spec_copy(tmp_path)
    done = cli("check", spec, option, spec)
    assert done.returncode == 3
    one_line(done, spec, option)
    assert spec.read_bytes() == before


def test_a_hard_link_to_the_spec_is_the_spec(tmp_path):
    spec, before = spec_copy(tmp_path)
    link = tmp_path / "report.json"
    os.link(spec, link)
    done = cli("check", spec, "--format", "json", "-o", link)
    assert done.returncode == 3
    one_line(done, link, spec)
    assert spec.read_bytes() == before


def test_a_certificates_target_that_is_an_input_is_refused(tmp_path):
    spec = tmp_path / "v.json"  # a spec named like its own certificate, in the certificates directory
    spec.write_bytes(GOOD.read_bytes())
    done = cli("check", spec, "--certificates", tmp_path)
    assert done.returncode == 3
    one_line(done, "--certificates", spec)
    assert spec.read_bytes() == GOOD.read_bytes()


def test_the_manifest_cannot_be_the_report(tmp_path):
    manifest = tmp_path / "EXPECTED"
    manifest.write_text(f"{os.path.relpath(GOOD, tmp_path)} proved\n")
    done = cli("check", GOOD, "--expect", manifest, "-o", manifest)
    assert done.returncode == 3
    one_line(done, manifest)


@pytest.mark.slow
def test_simulate_and_export_refuse_to_overwrite_their_spec(tmp_path):
    spec, before = spec_copy(tmp_path)
    done = cli("simulate", spec, "-o", spec)
    assert done.returncode == 3
    one_line(done, spec)
    header = tmp_path / "good.h"  # export writes <name>.h and <name>.manifest.json: a spec named good.h
    header.write_bytes(before)
    done = cli("export", header, "-o", tmp_path)
    assert done.returncode == 3
    one_line(done, header)
    assert header.read_bytes() == before and not (tmp_path / "good.c").exists()


@pytest.mark.parametrize(
    "argv",
    [
        ["check", GOOD, "--certificate", "{missing}/c.json"],
        ["check", GOOD, "-o", "{missing}/report.txt"],
        pytest.param(["check", GOOD, "--certificates", "{missing}/certs"], marks=SLOW),
        pytest.param(["simulate", GOOD, "-o", "{missing}/table.txt"], marks=SLOW),
        pytest.param(["export", GOOD, "-o", "{missing}/c"], marks=SLOW),
    ],
)
def test_a_missing_output_directory_is_an_error_and_is_not_created(argv, tmp_path):
    missing = tmp_path / "no"
    done = cli(*(str(a).format(missing=missing) for a in argv))
    assert done.returncode == 3
    one_line(done, missing, "does not exist")
    assert not missing.exists()


def test_an_atomic_write_replaces_the_file_whole(tmp_path):
    target = tmp_path / "report.json"
    target.write_text("old report\n")
    with open(target, encoding="utf-8") as reader:  # a reader that opened the old file
        files.write_text(target, "new report\n")
        assert reader.read() == "old report\n"  # a truncating write would have emptied it
    assert target.read_text() == "new report\n"
    assert [p.name for p in tmp_path.iterdir()] == ["report.json"]


def test_an_interrupted_write_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "report.json"
    target.write_text("old report\n")
    with pytest.raises(KeyboardInterrupt):
        with files.atomic(target) as handle:
            handle.write("half a rep")
            raise KeyboardInterrupt
    assert target.read_text() == "old report\n"
    assert [p.name for p in tmp_path.iterdir()] == ["report.json"]


def test_an_output_device_is_written_in_place():
    files.write_text(Path(os.devnull), "discarded\n")
    assert Path(os.devnull).is_char_device()


# -- special files --------------------------------------------------------------------------------------


@pytest.fixture
def fifo(tmp_path):
    path = tmp_path / "pipe.yaml"
    os.mkfifo(path)
    return path


@pytest.mark.parametrize(
    "argv",
    [
        ["check", "{fifo}"],
        pytest.param(
            ["check", GOOD, "{fifo}"], marks=SLOW
        ),  # with another spec: the FIFO is invalid, the good spec still checked
        pytest.param(["simulate", "{fifo}"], marks=SLOW),
        pytest.param(["simulate", GOOD, "--trace", "{fifo}"], marks=SLOW),
        pytest.param(["export", "{fifo}", "-o", "{dir}"], marks=SLOW),
        ["recheck", "{fifo}"],
    ],
)
def test_a_fifo_is_refused_not_waited_on(argv, fifo):
    done = cli(*(str(a).format(fifo=fifo, dir=fifo.parent) for a in argv))
    assert done.returncode == 3
    one_line(done, fifo, "FIFO" if argv[0] != "recheck" else "not a regular file")


@pytest.mark.parametrize(
    ("path", "what"), [("/proc/self/mem", "cannot read"), pytest.param("/dev/zero", "character device", marks=SLOW)]
)
def test_a_device_or_proc_file_is_one_line(path, what):
    if not Path(path).exists():
        pytest.skip(f"{path} does not exist here")
    done = cli("check", path)
    assert done.returncode == 3
    one_line(done, path, what)


def test_reading_is_refused_before_the_size_is_read(tmp_path):
    big = tmp_path / "big.yaml"
    big.write_bytes(b"#" * (loader.MAX_SPEC_BYTES + 1))
    with pytest.raises(UsageError, match=rf"{loader.MAX_SPEC_BYTES + 1} bytes, larger than"):
        files.read_bytes(big, loader.MAX_SPEC_BYTES, "spec file")


# -- option values ----------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "argv",
    [["check", GOOD, "--timeout", value] for value in ("nan", "inf", "1e999", "-1", "0", "1e9", "soon")]
    + [
        ["recheck", ROOT / "certificates" / "v2v_platoon.json", "--timeout", "nan"],
        pytest.param(["export", GOOD, "-o", "out", "--timeout", "inf"], marks=SLOW),
        ["simulate", GOOD, "--plot-until", "nan"],
        pytest.param(["simulate", GOOD, "--window", "nan"], marks=SLOW),
        pytest.param(["simulate", GOOD, "--window", "-1"], marks=SLOW),
        pytest.param(["simulate", GOOD, "--window", "inf"], marks=SLOW),
    ],
)
def test_nan_infinite_and_negative_options_are_usage_errors(argv):
    done = cli(*argv)
    assert done.returncode == 3
    assert "Traceback" not in done.stderr
    last = done.stderr.strip().splitlines()[-1]
    assert argv[-2] in last and argv[-1] in last, last


@given(st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from([0.0, -0.0, 86400.0, 86400.000001, 5e-324]))
def test_a_timeout_is_accepted_exactly_when_it_is_a_finite_positive_number_of_at_most_a_day(value):
    text = repr(value)
    if math.isfinite(value) and 0 < value <= MAX_TIMEOUT_S:
        assert seconds(text) == value
    else:
        with pytest.raises(argparse.ArgumentTypeError):
            seconds(text)


@pytest.mark.slow  # each example a file written and replaced atomically: about 3 s here
@given(st.text(), st.text())
def test_an_atomic_write_leaves_exactly_the_new_text(tmp_path_factory, old, new):
    target = tmp_path_factory.mktemp("atomic") / "out.txt"
    target.write_text(old, encoding="utf-8", newline="")
    files.write_text(target, new)
    assert target.read_bytes() == new.encode("utf-8").replace(b"\n", os.linesep.encode())
    assert [p.name for p in target.parent.iterdir()] == ["out.txt"]


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["float", "exact"])
def test_a_huge_simulation_window_is_refused_before_it_is_allocated(mode):
    done = cli("simulate", GOOD, "--mode", mode, "--window", "1e12")
    assert done.returncode == 3
    one_line(done, str(harness.MAX_SAMPLES), "--window")


# -- input limits ---------------------------------------------------------------------------------------------

LIMITS = {  # corpus file, the limit its message must quote
    "limit_expression_length.yaml": tokens.MAX_LENGTH,
    "limit_expression_nesting.yaml": parser.MAX_DEPTH,
    "limit_exponent.yaml": parser.MAX_EXPONENT,
    "limit_literal_range.yaml": "1e15",
    "limit_digits.yaml": tokens.MAX_SIGNIFICANT_DIGITS,
    "limit_coordinates.yaml": space.MAX_COORDINATES,
    "limit_yaml_nesting.yaml": yaml_nodes.MAX_DEPTH,
}


@pytest.mark.parametrize(
    "name", [name if name == "limit_exponent.yaml" else pytest.param(name, marks=SLOW) for name in sorted(LIMITS)]
)  # one in the fast set, each a checked spec
def test_each_input_limit_is_one_located_line(name):
    spec = CORPUS / name
    done = cli("check", spec)
    assert done.returncode == 3
    line = one_line(done, spec, LIMITS[name])
    assert re.match(rf"{re.escape(str(spec))}:\d+:\d+: ", line), line


def test_the_readme_table_states_the_limits_the_code_enforces():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    table = text.split("## Input limits", 1)[1].split("\n## ", 1)[0]
    cells = [re.split(r"(?<!\\)\|", row) for row in table.splitlines() if row.startswith("| ") and "---" not in row]
    rows = {cell[1].strip(): cell[2] for cell in cells}

    def number(value: int) -> str:
        return f"{value:,}" if value >= 10_000 else str(value)

    expected = {
        "spec file size": number(loader.MAX_SPEC_BYTES),
        "YAML nesting": number(yaml_nodes.MAX_DEPTH),
        "coordinates": number(space.MAX_COORDINATES),
        "drift sources combined": number(drift.MAX_DRIFT_SOURCES),
        "expression length": number(tokens.MAX_LENGTH),
        "expression nesting (parentheses, calls, signs, powers)": number(parser.MAX_DEPTH),
        "exponent of `**`": number(parser.MAX_EXPONENT),
        "polynomial degree": number(parser.MAX_DEGREE),
        "constant power such as `2**64`": number(parser.MAX_CONSTANT_BITS),
        "terms of one `max`/`min`": number(parser.MAX_MINMAX_ARGS),
        "number literal range": f"1e-{round(-math.log10(tokens.MIN_MAGNITUDE))} to 1e{round(math.log10(tokens.MAX_MAGNITUDE))}",
        "significant digits of a literal": number(tokens.MAX_SIGNIFICANT_DIGITS),
        "simulation window": number(harness.MAX_SAMPLES),
        "recorded trace (`simulate --trace`)": number(simulate_cli.MAX_TRACE_BYTES),
    }
    for what, value in expected.items():
        assert what in rows, f"the README's input limits have no row {what!r}"
        assert value in rows[what], (what, value, rows[what])
    longest = int(re.search(r"\{0,(\d+)\}", space.COORDINATE_PATTERN.pattern).group(1)) + 1
    assert f"at most {longest} characters" in rows["coordinates"]


# -- signals ------------------------------------------------------------------------------------------------------


def descendants(pid: int) -> set[int]:
    """Every process below `pid`, from /proc (or `ps` where /proc does not list children)."""
    found: set[int] = set()
    tasks = list(Path(f"/proc/{pid}/task").glob("*/children"))
    if tasks:
        direct = set()
        for task in tasks:
            try:
                direct.update(int(w) for w in task.read_text().split())
            except OSError:
                pass
    else:
        done = subprocess.run(["ps", "-o", "pid=", "--ppid", str(pid)], capture_output=True, text=True)
        direct = {int(w) for w in done.stdout.split()}
    for child in direct:
        found |= {child} | descendants(child)
    return found


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.slow
@pytest.mark.parametrize(
    ("jobs", "signum", "code"),
    [
        ("2", signal.SIGTERM, 143),
        ("2", signal.SIGINT, 130),
        ("1", signal.SIGTERM, 143),
        ("1", signal.SIGINT, 130),
    ],
)
def test_a_signal_ends_every_worker_and_prints_one_line(jobs, signum, code, tmp_path):
    report = tmp_path / "report.json"
    report.write_text("the previous report\n")
    run = subprocess.Popen(
        [sys.executable, "-m", "cips_verify.cli.main", "check", "specs/", "--jobs", jobs, "--format", "json", "-o", str(report)],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    seen: set[int] = set()
    want = 4 if jobs == "2" else 1
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(seen) < want and run.poll() is None:
        seen |= descendants(run.pid)  # pool workers and their z3 workers (jobs 1: the z3 worker)
        time.sleep(0.05)
    assert run.poll() is None, "the run ended before it could be signalled"
    run.send_signal(signum)
    out, err = run.communicate(timeout=60)
    assert run.returncode == code
    assert err.strip().splitlines() == [err.strip()] and "Traceback" not in err and "worker" in err
    time.sleep(0.5)
    assert seen and not [pid for pid in seen if alive(pid)]
    assert report.read_text() == "the previous report\n"
    assert [p.name for p in tmp_path.iterdir()] == ["report.json"]
