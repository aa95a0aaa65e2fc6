"""The Python API (docs/reference/api.md): the same verdicts and exact numbers as the command
line, a cheap `import cips_verify`, the spec given as a path or as text, and errors raised
instead of exit codes."""

from __future__ import annotations

import doctest
import json
import subprocess
import sys
from pathlib import Path

import pytest
import sympy

import cips_verify
from cips_verify.cli import main as cli
from cips_verify.foundation.errors import CipsError, SpecError, UsageError
from cips_verify.codegen.plan import NotProved

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"


@pytest.mark.slow
def test_docstring_examples_run(monkeypatch: pytest.MonkeyPatch) -> None:
    """The examples in cips_verify.api's docstrings are doctests (paths relative to the root)."""
    import cips_verify.api

    monkeypatch.chdir(ROOT)
    result = doctest.testmod(cips_verify.api, optionflags=doctest.ELLIPSIS, report=True)
    assert result.attempted >= 15
    assert result.failed == 0


def test_import_is_cheap_and_names_are_the_api() -> None:
    """`import cips_verify` loads neither sympy nor z3 (the command line's start-up); the API's
    names stay functions after the pipeline's submodules of the same names are imported."""
    code = (
        "import sys, cips_verify; print(sorted(m for m in ('sympy', 'z3', 'cips_verify.api') if m in sys.modules)); "
        "import cips_verify.pipeline, cips_verify.codegen, cips_verify.simulation, cips_verify.cli.export; "
        "print(callable(cips_verify.check), callable(cips_verify.export), callable(cips_verify.simulate))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT).stdout
    assert out.splitlines() == ["[]", "True True True"]


def _cli_json(tmp_path: Path, spec: Path) -> dict:
    target = tmp_path / "report.json"
    cli.main(["check", str(spec), "--format", "json", "--output", str(target), "--timeout", "60"])
    return json.loads(target.read_text())


@pytest.mark.parametrize("name", ["v2v_platoon_published.yaml", "uav_slam.yaml"])
def test_report_says_what_the_json_report_says(tmp_path: Path, name: str) -> None:
    report = cips_verify.check(SPECS / name, timeout=60)
    data = _cli_json(tmp_path, SPECS / name)
    assert report.verdict == data["verdict"] and report.exit_code == data["exit_code"]
    assert [(r.id, str(r.verdict)) for r in report.obligations] == [(o["id"], o["verdict"]) for o in data["obligations"]]
    scalar = {k: v for k, v in data["quantities"].items() if isinstance(v, dict) and "exact" in v}
    assert set(report.quantities) == set(scalar)
    for key, q in report.quantities.items():
        assert ("oo" if q.exact == sympy.oo else sympy.sstr(q.exact)) == scalar[key]["exact"], key
        assert q.value == scalar[key]["value"] and q.unit == scalar[key].get("unit")
    assert report.robust_region == tuple(c["text"] for c in data["quantities"]["robust_region"]["constraints"])
    refuted = {o["id"]: o["counterexample"] for o in data["obligations"] if o["verdict"] == "refuted" and o["counterexample"]}
    assert report.counterexamples == refuted
    mine = json.loads(report.to_json())
    for key in ("schema", "spec", "tool", "verdict", "exit_code", "quantities"):
        assert mine[key] == data[key], key


def test_text_and_path_give_the_same_report(tmp_path: Path) -> None:
    text = (SPECS / "v2v_platoon_published.yaml").read_text()
    from_text, from_path = (
        cips_verify.check(text, timeout=60),
        cips_verify.check(str(SPECS / "v2v_platoon_published.yaml"), timeout=60),
    )
    assert [(r.id, r.verdict, r.counterexample) for r in from_text.obligations] == [
        (r.id, r.verdict, r.counterexample) for r in from_path.obligations
    ]
    assert from_text.quantities == from_path.quantities


def test_bad_input_raises_with_the_place() -> None:
    with pytest.raises(SpecError) as err:
        cips_verify.check("cips: 1\nname: x\nadmissible: [gap > 3]\n", source="inline.yaml")
    assert str(err.value).startswith("inline.yaml:")
    with pytest.raises(SpecError, match="no-such-spec.yaml"):
        cips_verify.check("no-such-spec.yaml")
    for bad in (0, -1, float("nan"), float("inf"), 86401):
        with pytest.raises(UsageError, match="timeout"):
            cips_verify.check(SPECS / "v2v_platoon.yaml", timeout=bad)


def test_notebook_views_list_every_obligation() -> None:
    report = cips_verify.check(SPECS / "v2v_platoon_published.yaml", timeout=60)
    md, html = report._repr_markdown_(), report._repr_html_()
    for r in report.obligations:
        assert f"| {r.verdict} | `{r.id}` |" in md
        assert f"<code>{r.id}</code>" in html
    assert report.counterexamples["claims.robust_region"].split(";")[0] in md
    assert "refuted" in repr(report) and report.name in repr(report)
    with pytest.raises(KeyError, match="horizon.trigger"):
        report.obligation("no.such")


def test_export_writes_what_it_returns_and_refuses_a_refuted_spec(tmp_path: Path) -> None:
    files = cips_verify.export(SPECS / "v2v_platoon.yaml", tmp_path / "out", timeout=60)
    assert {p.name: p.read_text() for p in (tmp_path / "out").iterdir()} == files
    with pytest.raises(NotProved) as err:
        cips_verify.export(SPECS / "v2v_platoon_published.yaml", tmp_path / "none", timeout=60)
    assert err.value.exit_code == 1 and not (tmp_path / "none").exists()
    with pytest.raises(CipsError, match="exactly"):
        cips_verify.export(SPECS / "v2v_platoon.yaml", input_bound=1e6)


def test_simulate_gives_the_command_lines_table(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = SPECS / "v2v_platoon.yaml"
    run = cips_verify.simulate(spec, rate="25", threshold=["gap >= 6.2"], window="20")
    code = cli.main(["simulate", str(spec), "--rate", "25", "--threshold", "gap >= 6.2", "--window", "20", "--format", "json"])
    assert code == 0
    assert json.loads(run.to_json()) == json.loads(capsys.readouterr().out)
    assert run.violations["canonical"] == 0 and run.violations["heuristic"] > 0
    with pytest.raises(UsageError, match="scenario"):
        cips_verify.simulate(spec, scenario="nope")


def test_the_notebook_reproduces_the_readme(tmp_path: Path) -> None:
    """docs/notebook_v2v.py, with `import cips_verify` only, prints the README's V2V numbers,
    which are the command line's."""
    out = subprocess.run(
        [sys.executable, str(ROOT / "docs" / "notebook_v2v.py")], capture_output=True, text=True, check=True, cwd=tmp_path
    ).stdout
    lines = dict(line.split(": ", 1) for line in out.splitlines() if ": " in line)
    data = _cli_json(tmp_path, SPECS / "v2v_platoon.yaml")["quantities"]
    assert lines["verdict"] == "proved" and lines["published verdict"] == "refuted"
    assert lines["robust region"] == "gap >= 6.4" == data["robust_region"]["constraints"][0]["text"]
    assert lines["tau_star"].startswith("2 s (exact 2,") and data["tau_star"]["exact"] == "2"
    assert lines["trigger_time"].startswith("1.9 s (exact 19/10,") and data["trigger_time"]["exact"] == "19/10"
    assert "gap = 2.15 m at t = 0.7" in lines["claims.robust_region"]
    assert "the sound region is gap >= 6.4" in (ROOT / "README.md").read_text()
