"""The `--format sarif` report: SARIF 2.1.0, so code-scanning UIs show verdicts inline.

One rule per obligation id; one result per obligation and spec, located at the spec's
file:line: the obligation's own location when it has one, else the key of the spec it is
about (an erosion result points at `admissible`, a horizon at the reset). A refutation is
kind `fail`, level `error`; an unknown or error is a `fail` too (level `error`, or `warning`
with `--fail-on refuted`); a proof is kind `pass`, level `none` (SARIF 2.1.0 section 3.27.9).
A spec that could not be checked is one `fail` result at level `error` (rule `spec.invalid`
or `cips-verify.internal-error`), at the error's line when it has one, else at the file.
"""

from __future__ import annotations

import json

from ..version import __version__
from ..pipeline import Report
from ..foundation.errors import Location
from ..obligations import Result, Verdict
from . import links
from .unchecked import Unchecked

SCHEMA_URI = "https://json.schemastore.org/sarif-2.1.0.json"

# the spec key an obligation family is about, for results that carry no location of their own
FAMILY_KEY = {
    "wellformed": "space",
    "drift": "drift",
    "erosion": "admissible",
    "sampling": "timing",
    "regeneration": "regeneration",
    "horizon": "regeneration",
    "composition": "admissible",
    "claims": "claims",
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


def _physical(file: str, where: Location | None) -> dict:
    physical: dict = {"artifactLocation": {"uri": file.replace("\\", "/")}}
    if where is not None:
        physical["region"] = {"startLine": where.line, "startColumn": where.column}
    return {"physicalLocation": physical}


def _unchecked(u: Unchecked, index: int) -> dict:
    return {
        "ruleId": u.rule,
        "ruleIndex": index,
        "kind": "fail",
        "level": "error",
        "message": {"text": u.message},
        "properties": {"verdict": u.verdict, "spec": u.source},
        "locations": [_physical(u.location.file if u.location else u.source, u.location)],
    }


UNCHECKED_RULES = {
    "spec.invalid": "The spec could not be read or is not a valid spec (exit code 3)",
    "cips-verify.internal-error": "cips-verify failed with an internal error on this spec (exit code 4)",
}


def _result(r: Result, report: Report, index: int, strict: bool) -> dict:
    kind, level = _level(r, strict)
    out = {
        "ruleId": r.id,
        "ruleIndex": index,
        "kind": kind,
        "level": level,
        "message": {"text": _message(r)},
        "properties": {
            "verdict": str(r.verdict),
            "spec": report.spec.name,
            "paper": r.paper,
            **({"erratum": r.erratum} if r.erratum else {}),
        },
    }
    where = _location(r, report)
    if where is not None:
        out["locations"] = [_physical(where.file, where)]
    return out


def render(reports: list[Report | Unchecked], strict: bool = True, docs: str | None = None) -> str:
    rules: dict[str, dict] = {}
    for report in reports:
        if isinstance(report, Unchecked):
            text = UNCHECKED_RULES[report.rule]
            rules.setdefault(
                report.rule,
                {
                    "id": report.rule,
                    "name": report.rule.replace(".", "_"),
                    "shortDescription": {"text": text},
                    "fullDescription": {"text": text},
                    "defaultConfiguration": {"level": "error"},
                },
            )
            continue
        for r in report.results:
            rules.setdefault(
                r.id,
                {
                    "id": r.id,
                    "name": r.id.replace(".", "_"),
                    "shortDescription": {"text": r.title},
                    "fullDescription": {"text": f"{r.title} ({r.paper}{f'; correction {r.erratum}' if r.erratum else ''})"},
                    "defaultConfiguration": {"level": "error"},
                    **({"helpUri": links.obligation(docs, r.id)} if docs else {}),
                },
            )
    index = {rule_id: i for i, rule_id in enumerate(rules)}
    results = []
    for report in reports:
        if isinstance(report, Unchecked):
            results.append(_unchecked(report, index[report.rule]))
        else:
            results.extend(_result(r, report, index[r.id], strict) for r in report.results)
    log = {
        "$schema": SCHEMA_URI,
        "version": "2.1.0",
        "runs": [
            {
                "tool": {
                    "driver": {
                        "name": "cips-verify",
                        "version": __version__,
                        "semanticVersion": __version__,
                        "rules": list(rules.values()),
                    }
                },
                "results": results,
            }
        ],
    }
    return json.dumps(log, indent=2, sort_keys=True) + "\n"
