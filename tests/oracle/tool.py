"""Run `cips-verify check` in-process, as the command line does, and read its JSON report.

This is the only module of the suite that imports cips_verify: it loads the spec text, runs
`check` with the session's z3 backend and renders the report with the `--format json` code, so
the suite judges exactly what a user reads. Exact strings are parsed back with `exact.parse`.
"""

from __future__ import annotations

import traceback
from dataclasses import dataclass, field

import sympy

from .exact import parse

TIMEOUT_S = 10.0  # generous per obligation; a timeout is unknown (never a pass, never a disagreement)


@dataclass(frozen=True)
class ToolResult:
    invalid: str | None = None  # the SpecError message when the spec is refused (exit 3)
    crash: str | None = None  # any other exception: a bug of the checker
    verdict: str | None = None
    verdicts: dict[str, list[str]] = field(default_factory=dict)  # id -> verdicts in report order
    witnesses: dict[str, list[dict[str, str]]] = field(default_factory=dict)
    summaries: dict[str, list[str]] = field(default_factory=dict)
    quantities: dict[str, sympy.Expr | None] = field(default_factory=dict)  # None: "oo"
    robust_region: tuple[sympy.Expr, ...] | None = None  # each >= 0
    region_error: str | None = None  # the reported region could not be read back
    binding: str | None = None
    raw: dict | None = None


def run(text: str, backend, coords: tuple[str, ...]) -> ToolResult:
    from cips_verify.pipeline import check
    from cips_verify.foundation.errors import SpecError
    from cips_verify.report.json_report import report_dict
    from cips_verify.spec import load_spec_text

    try:
        report = check(load_spec_text(text, "<oracle>"), backend, TIMEOUT_S)
    except SpecError as exc:
        return ToolResult(invalid=str(exc))
    except Exception:  # noqa: BLE001 - any other exception is the checker's bug, reported as such
        return ToolResult(crash=traceback.format_exc(limit=6))
    data = report_dict(report, with_formulas=False)
    return read(data, coords)


def read(data: dict, coords: tuple[str, ...]) -> ToolResult:
    names = {c: sympy.Symbol(c, real=True) for c in coords}
    verdicts: dict[str, list[str]] = {}
    witnesses: dict[str, list[dict[str, str]]] = {}
    summaries: dict[str, list[str]] = {}
    for ob in data["obligations"]:
        verdicts.setdefault(ob["id"], []).append(ob["verdict"])
        witnesses.setdefault(ob["id"], []).append(ob["witness"])
        summaries.setdefault(ob["id"], []).append(f"{ob['summary']} | {ob['counterexample']}")
    q = data["quantities"]
    quantities: dict[str, sympy.Expr | None] = {}
    for key in ("tau_star", "tau_dt", "trigger_time", "trigger_sample", "min_inter_request"):
        if key in q:
            quantities[key] = None if q[key]["exact"] == "oo" else parse(q[key]["exact"])
    region, region_error = None, None
    if "robust_region" in q:
        texts = [c["exact"].removesuffix(">= 0").strip() for c in q["robust_region"]["constraints"]]
        try:
            region = tuple(parse(t, names) for t in texts)
        except (ValueError, SyntaxError, TypeError) as exc:  # e.g. a coordinate named like a Python keyword
            region_error = f"{texts}: {exc}"
    return ToolResult(
        verdict=data["verdict"],
        verdicts=verdicts,
        witnesses=witnesses,
        summaries=summaries,
        quantities=quantities,
        robust_region=region,
        region_error=region_error,
        binding=q.get("tau_star", {}).get("binding"),
        raw=data,
    )
