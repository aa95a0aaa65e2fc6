"""The `--format sarif` report: SARIF 2.1.0, so code-scanning UIs show verdicts inline.

One rule per obligation id; one result per obligation and spec, located at the spec's
file:line: the obligation's own location when it has one, else the key of the spec it is
about (an erosion result points at `admissible`, a horizon at the reset). A refutation is
kind `fail`, level `error`; an unknown or error is a `fail` too (level `error`, or `warning`
with `--fail-on refuted`); a proof is kind `pass`, level `none` (SARIF 2.1.0 section 3.27.9).
"""

from __future__ import annotations

import json

from .. import __version__
from ..check import Report
from ..errors import Location
from ..obligations import Result, Verdict

SCHEMA_URI = "https://json.schemastore.org/sarif-2.1.0.json"

# the spec key an obligation family is about, for results that carry no location of their own
FAMILY_KEY = {
    "wellformed": "space", "drift": "drift", "erosion": "admissible", "sampling": "timing",
    "regeneration": "regeneration", "horizon": "regeneration", "composition": "admissible", "claims": "claims",
}


def _location(r: Result, report: Report) -> Location | None:
    return r.location or report.spec.location_of(FAMILY_KEY.get(r.id.split(".")[0], "")) or report.spec.location_of("name")


def _level(r: Result, strict: bool) -> tuple[str, str]:
    if r.verdict is Verdict.PROVED:
        return "pass", "none"
    if r.verdict is Verdict.REFUTED or strict:
        return "fail", "error"
    return "fail", "warning"


def _message(r: Result) -> str:
    text = f"{r.verdict}: {r.summary}"
    if r.counterexample and r.counterexample != r.summary:
        text += f"\ncounterexample: {r.counterexample}"
    return text


def _result(r: Result, report: Report, index: int, strict: bool) -> dict:
    kind, level = _level(r, strict)
    out = {
        "ruleId": r.id, "ruleIndex": index, "kind": kind, "level": level,
        "message": {"text": _message(r)},
        "properties": {"verdict": str(r.verdict), "spec": report.spec.name, "paper": r.paper,
                       **({"erratum": r.erratum} if r.erratum else {})},
    }
    where = _location(r, report)
    if where is not None:
        out["locations"] = [{"physicalLocation": {
            "artifactLocation": {"uri": where.file.replace("\\", "/")},
            "region": {"startLine": where.line, "startColumn": where.column},
        }}]
    return out


def render(reports: list[Report], strict: bool = True) -> str:
    rules: dict[str, dict] = {}
    for report in reports:
        for r in report.results:
            rules.setdefault(r.id, {
                "id": r.id, "name": r.id.replace(".", "_"),
                "shortDescription": {"text": r.title},
                "fullDescription": {"text": f"{r.title} ({r.paper}{f'; ERRATA {r.erratum}' if r.erratum else ''})"},
                "defaultConfiguration": {"level": "error"},
            })
    index = {rule_id: i for i, rule_id in enumerate(rules)}
    results = [_result(r, report, index[r.id], strict) for report in reports for r in report.results]
    log = {
        "$schema": SCHEMA_URI,
        "version": "2.1.0",
        "runs": [{
            "tool": {"driver": {"name": "cips-verify", "version": __version__, "semanticVersion": __version__,
                                "rules": list(rules.values())}},
            "results": results,
        }],
    }
    return json.dumps(log, indent=2, sort_keys=True) + "\n"
