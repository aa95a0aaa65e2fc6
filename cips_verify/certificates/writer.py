"""A `check.Report` -> its certificate file (format in `format.py`).

Everything is taken from the report as it stands, projected onto what the kernel derives
(`format.project`; where the kernel only brackets tau*, tau* and the trigger are restated from
the certified lower end, `judge.restated`); nothing that varies between runs (seconds,
timestamps, the machine's paths) goes in, so the same spec gives the same bytes. The one-line
summaries stay out too: they are for people (the text and JSON reports have them), and some
quote timings or a solver's choice among equally good witness points.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import z3

from .. import __version__
from ..pipeline import Report
from ..foundation.errors import CipsError
from ..foundation.files import read_bytes, write_text
from ..obligations import Result
from ..report.quantities import quantities
from .evidence import exact_checks
from cips_kernel.format import FORMAT, VERSION, digest, dumps, project, spec_sha256
from cips_kernel.judge import restated
from cips_kernel.meaning import still_fresh


class CertificateError(CipsError):
    """A certificate cannot be written (no spec file to hash, two specs with one file name)."""


def spec_path(source: str) -> str:
    """The spec's path as stored: as given, normalised, relative to the current directory when
    it lies under it (so no machine path ends up in a certificate checked in with the repo)."""
    path = Path(os.path.normpath(source))
    if path.is_absolute():
        try:
            path = path.relative_to(Path.cwd())
        except ValueError:
            pass
    return path.as_posix()


def _exact(data):
    """The report's quantities without their nearest doubles: exact strings only."""
    if isinstance(data, dict):
        return {k: _exact(v) for k, v in data.items() if k != "value"}
    if isinstance(data, list):
        return [_exact(v) for v in data]
    return data


def _witness(r: Result) -> dict | None:
    """The recorded values and the query they satisfy: the one whose answer refuted."""
    if not r.witness:
        return None
    refuting = [i for i, s in enumerate(r.sent) if s.status in ("sat", "unsat") and s.status != s.expect]
    return {"query": refuting[0] if refuting and r.sent[refuting[0]].status == "sat" else None, "values": dict(r.witness)}


def _quantities(report: Report) -> dict:
    """The exact quantities the kernel derives (`format.project`: no units, display texts or
    figures it does not derive); a robust-region constraint that is an SOS inner set (numeric
    evidence: its coefficients come from an SDP) is marked `"inner": "admissible[k]"`, so the
    certificate's meaning (`meaning.statement`) does not depend on its last bits."""
    out = _exact(quantities(report))
    inner = {s.constraints[0]: s.index for s in report.quantities.sos if s.constraints}
    region = report.quantities.robust_region or ()
    for entry, expr in zip(out.get("robust_region", {}).get("constraints", []), region):
        if expr in inner:
            entry["inner"] = f"admissible[{inner[expr]}]"
    return project(out)


def obligation(r: Result, report: Report) -> dict:
    queries = [
        {
            "name": s.name,
            "expect": s.expect,
            "status": s.status,
            "engine": s.engine,
            "reason": s.reason,
            "smt2": s.smt2,
            **({"certificate": json.loads(s.certificate)} if s.certificate else {}),
            **(
                {"exit": {"u": list(s.exit_witness[0]), "from": None if s.exit_witness[1] is None else list(s.exit_witness[1])}}
                if s.exit_witness
                else {}
            ),
        }
        for s in r.sent
    ]
    return {
        "id": r.id,
        "title": r.title,
        "paper": r.paper,
        "erratum": r.erratum,
        "proof": r.proof,
        "verdict": str(r.verdict),
        "counterexample": r.counterexample,
        "location": {"line": r.location.line, "column": r.location.column} if r.location else None,
        "witness": _witness(r),
        "queries": queries or exact_checks(r, report),
    }


def certificate(report: Report) -> dict:
    try:
        raw = Path(report.spec.source).read_bytes()
    except OSError as exc:
        raise CertificateError(f"{report.spec.source}: cannot read the spec to hash it ({exc.strerror})") from None
    obligations = [obligation(r, report) for r in report.results]
    ids = [o["id"] for o in obligations]
    if len(set(ids)) != len(ids):
        raise CertificateError(f"{report.spec.source}: two obligations share an id; a certificate names each once")
    body = {
        "spec": {"file": spec_path(report.spec.source), "name": report.spec.name, "sha256": spec_sha256(raw)},
        "tool": {"name": "cips-verify", "version": __version__, "z3": z3.get_version_string()},
        "verdict": str(report.verdict),
        "quantities": restated({"body": {"quantities": _quantities(report)}, "obligations": obligations}, raw.decode("utf-8")),
        "manifest": {"count": len(obligations), "obligations": [{"id": o["id"], "digest": digest(o)} for o in obligations]},
    }
    return {"format": FORMAT, "version": VERSION, "digest": digest(body), "body": body, "obligations": obligations}


OLD_CERTIFICATE_LIMIT = 64 * 2**20  # bytes: a larger file at the target is not one of ours


def content(report: Report, path: Path) -> str:
    """The file's text: the existing file's when it states the same and is still intact
    (`meaning.still_fresh`: only evidence such as SOS Gram entries may differ between machines),
    so `check --certificates` does not rewrite fresh certificates; else the new certificate."""
    new = certificate(report)
    try:  # a FIFO or device at the target is never opened: it is replaced by the new file
        text = read_bytes(path, OLD_CERTIFICATE_LIMIT, "certificate").decode("utf-8")
        existing = json.loads(text)
    except (CipsError, UnicodeDecodeError, ValueError, RecursionError):
        existing = None
    if isinstance(existing, dict) and still_fresh(existing, new):
        return text
    return dumps(new)


def write(report: Report, path: Path) -> None:
    """Write atomically (a temporary file renamed over `path`): a concurrent reader, such as a
    `recheck` running beside a regenerating `check`, sees the old certificate or the new one,
    never an empty file. The directory must exist: a typo does not create directories."""
    write_text(path, content(report, path), "--certificate")


def default_path(source: str, directory: Path) -> Path:
    """certificates/<spec file stem>.json"""
    return directory / f"{Path(source).stem}.json"
