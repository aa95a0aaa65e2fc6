"""The `--format json` report: a documented, stable schema (docs/reference/outputs.md).

Keys are sorted and numbers exact, so two runs differ only in the `seconds` fields.
"""

from __future__ import annotations

import json

import z3

from ..version import __version__
from ..pipeline import Report
from ..obligations import Result
from ..obligations.trace import result_steps
from .quantities import exact, quantities
from .unchecked import Unchecked

SCHEMA = "cips-verify/check/1"


def trace(report: Report, r: Result) -> list[dict]:
    """An escape counterexample as data: each instant's time, state and what the engine does
    there, rebuilt from the witness (`trace.result_steps`); `simulate --replay` reads it."""
    steps = result_steps(report.model, report.quantities.robust_region, r)
    return [
        {
            "t": exact(s.t, "s"),
            "state": {x.name: exact(v) for x, v in zip(report.model.symbols, s.point)},
            "note": s.note.strip(" ,()"),
            "outside_A": s.outside,
        }
        for s in steps
    ]


def obligation(r: Result, with_formulas: bool, report: Report | None = None) -> dict:
    out = {
        "id": r.id,
        "title": r.title,
        "verdict": str(r.verdict),
        "paper": r.paper,
        "erratum": r.erratum,
        "proof": r.proof,
        "seconds": round(r.seconds, 6),
        "summary": r.summary,
        "counterexample": r.counterexample,
        "witness": dict(r.witness),
        "location": str(r.location) if r.location else None,
        "queries": [
            {
                "name": s.name,
                "expect": s.expect,
                "status": s.status,
                "engine": s.engine,
                "seconds": round(s.seconds, 6),
                "reason": s.reason,
                **({"smt2": s.smt2} if with_formulas else {}),
                **({"certificate": json.loads(s.certificate)} if s.certificate else {}),
            }
            for s in r.sent
        ],
    }
    steps = trace(report, r) if report is not None and r.verdict == "refuted" else []
    if steps:
        out["trace"] = steps
    return out


def _tool() -> dict:
    return {"name": "cips-verify", "version": __version__, "z3": z3.get_version_string()}


def unchecked_dict(u: Unchecked) -> dict:
    """The keys of a report, with verdict `invalid` or `internal-error`, no obligations and no
    quantities, and `error` saying why."""
    return {
        "schema": SCHEMA,
        "tool": _tool(),
        "spec": {"file": u.source, "name": None},
        "verdict": u.verdict,
        "exit_code": int(u.exit_code),
        "seconds": 0.0,
        "obligations": [],
        "quantities": {},
        "error": {"message": u.message, "location": str(u.location) if u.location else None},
    }


def report_dict(report: Report, with_formulas: bool = True) -> dict:
    return {
        "schema": SCHEMA,
        "tool": _tool(),
        "spec": {"file": report.spec.source, "name": report.spec.name},
        "verdict": str(report.verdict),
        "exit_code": int(report.exit_code),
        "seconds": round(report.seconds, 6),
        "stages": {name: round(seconds, 6) for name, seconds in report.stages},
        "obligations": [obligation(r, with_formulas, report) for r in report.results],
        "quantities": quantities(report),
    }


def _dict(outcome: Report | Unchecked) -> dict:
    return unchecked_dict(outcome) if isinstance(outcome, Unchecked) else report_dict(outcome)


def render(reports: list[Report | Unchecked], exit_code: int, several: bool) -> str:
    """One spec: its report object. Several paths (or a directory): `{exit_code, reports}`,
    where exit_code is the process's own; an invalid or crashed spec is listed too."""
    if len(reports) == 1 and not several:
        data = _dict(reports[0])
    else:
        data = {"schema": SCHEMA, "exit_code": int(exit_code), "reports": [_dict(r) for r in reports]}
    return json.dumps(data, indent=2, sort_keys=True) + "\n"
