"""The corpus: specs in tests/corpus/ with their expected verdicts, run through the CLI.

Each file states what it must give in its header comments:
    # expect: proved|refuted|unknown|invalid
    # expect-obligation: <id>=<verdict>        (any number of lines)
The exit code must be the documented one (0 proved, 1 refuted, 2 unknown, 3 invalid), the
JSON report's top-level verdict must agree, and every listed obligation must have its verdict.
An invalid spec must print one line on stderr that names the file, line and column. Every
REFUTED must come with a counterexample that holds against the spec's own semantics
(tests/refutation/witnesses.py), re-checked on this same run.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from cips_verify.cli.main import main
from tests.refutation.witnesses import assert_witnessed

CORPUS = Path(__file__).parent / "corpus"
EXIT = {"proved": 0, "refuted": 1, "unknown": 2, "invalid": 3}
EXPECT = re.compile(r"^# expect: (proved|refuted|unknown|invalid)\s*$", re.M)
OBLIGATION = re.compile(r"^# expect-obligation: ([a-z_.]+)=(proved|refuted|unknown|error)\s*$", re.M)


def expectations(path: Path) -> tuple[str, dict[str, str]]:
    text = path.read_text(encoding="utf-8")
    (verdict,) = EXPECT.findall(text)
    return verdict, dict(OBLIGATION.findall(text))


SPECS = sorted(CORPUS.glob("*.yaml"))


def test_the_corpus_covers_every_verdict():
    kinds = {expectations(p)[0] for p in SPECS}
    assert kinds == set(EXIT)
    assert len(SPECS) >= 20


@pytest.mark.parametrize(
    "path", [pytest.param(p, id=p.stem, marks=[pytest.mark.slow] if p.stem == "disk_obstacle" else []) for p in SPECS]
)  # the obstacle's erosion takes about 3 s
def test_corpus_spec(path, tmp_path, capsys, exact):
    verdict, obligations = expectations(path)
    out = tmp_path / "report.json"
    code = main(["check", "--format", "json", "--output", str(out), "--timeout", "30", str(path)])
    captured = capsys.readouterr()
    assert code == EXIT[verdict], captured.err
    if verdict == "invalid":
        assert not obligations
        lines = captured.err.strip().splitlines()
        assert len(lines) == 1, captured.err
        assert re.match(rf"{re.escape(str(path))}:\d+:\d+: ", lines[0]), lines[0]
        assert "Traceback" not in captured.err
        report = json.loads(out.read_text(encoding="utf-8"))  # an invalid spec is in the report too
        assert report["verdict"] == "invalid" and report["exit_code"] == code and report["obligations"] == []
        assert report["error"]["message"] in lines[0]
        return
    assert captured.err == ""
    report = json.loads(out.read_text(encoding="utf-8"))
    assert report["exit_code"] == code
    found = {o["id"]: o["verdict"] for o in report["obligations"]}
    if verdict == "proved":
        assert set(found.values()) == {"proved"}
    if verdict == "unknown":
        assert "refuted" not in found.values()
        assert report["verdict"] in ("unknown", "error")
    else:
        assert report["verdict"] == verdict
    for ident, want in obligations.items():
        assert found.get(ident) == want, f"{ident}: {found.get(ident)}, expected {want}"
    if verdict == "refuted":
        assert_witnessed(report, path, exact)
