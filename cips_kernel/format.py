"""The certificate file format, version 1: one JSON file per spec.

A certificate lets anyone re-check a verdict without the code that produced it: it holds the
exact SMT-LIB2 text of every query, what each solver answered, the exact witness values, and
digests that bind it all to the spec text. The re-checker (`recheck.py`) reads only this file,
the spec file (for its hash), z3 and cvc5.

    {
      "format": "cips-verify/certificate",
      "version": 1,                          # a newer version is refused, never half-read
      "digest": "<sha256 of canonical(body)>",
      "body": {
        "spec": {"file": "specs/x.yaml", "name": "...", "sha256": "<of the normalised spec>"},
        "tool": {"name": "cips-verify", "version": "...", "z3": "<z3 version that answered>"},
        "verdict": "proved" | "refuted" | "unknown" | "error",
        "quantities": {...},                 # exact strings only, the fields of QUANTITIES below
        "manifest": {"count": N, "obligations": [{"id": "...", "digest": "<sha256>"}, ...]}
      },
      "obligations": [                       # in the order check ran them
        {"id", "title", "paper", "erratum", "proof", "verdict", "counterexample",
         "location": {"line", "column"} | null,
         "witness": {"query": i, "values": {"x": "111/20", ...}} | null,
         "queries": [{"name", "expect", "status", "engine", "reason", "smt2",
                      "certificate": {...} (exact SOS certificate, when one decided it),
                      "exit": {"u": ["1/2", ...], "from": [...] | null} (an exact exit witness, SOS horizons)}]}
      ]
    }

Each obligation's digest is the sha256 of its canonical JSON; the body lists every id with its
digest, so a deleted or edited obligation is named, and the top digest covers the body. The
digests detect edits; they are not signatures (there is no key): what ties the formulas to
the spec is `check`, and the stale-certificate test that regenerates every file and compares
bytes.

Determinism: keys sorted, every number an exact string (or an integer: counts, line numbers),
no timestamps, no timings, no machine paths (the spec path is stored as given, relative).
The same spec and tool versions give byte-identical files on every run and machine.

What is signed as verified. Every field of the body is either derived by the kernel from the
spec and compared (a difference is refused, a field the kernel cannot derive for this spec
leaves the certificate undecided), or it is the certificate's own bookkeeping, which no
report may present as a property of the spec. The inventory, field by field:

    spec.file            where the spec is; bookkeeping, bound by spec.sha256
    spec.sha256          compared with the file on disk (stale otherwise)
    spec.name            compared with the name the kernel reads
    tool.*               provenance (who wrote the file, which z3 printed the queries): never
                         verified and never shown as a property of the spec; freshness only
    verdict              compared with the verdicts of the obligations
    manifest             compared with the obligations' digests
    quantities           only the fields of QUANTITIES, each derived by the kernel:
      erosion_radii[k]     constraint: the k-th admissible constraint's text as the kernel reads it;
                           exact: r_k = w_k(dt + L_eff)
      robust_region        constraints[i].exact: the shares of A (-) r (the same set, by the
                           exact rules or a verified SOS inner set); inner: "admissible[k]" marks
                           an SOS inner set, which must be the one the SOS certificate of
                           admissible[k] claims
      tau_star             exact: tau*, or where it is only bracketed the bracket's certified
                           lower end; binding: the text of the constraint that attains it
      tau_dt, trigger_time, trigger_sample, trajectory_exit
                           exact: derived by the grid rules (the trigger from tau* as stated
                           above, so from the lower end of a bracket)
      drift_bound          exact: sup |DC f| of `dynamics:`, proved by the kernel's cover
                           from above and reached at the recorded witness

Left out of the body because the kernel does not derive them (reports from `check` still show
them): units (the spec has them), display texts (a robust region's `text`: the exact form is
the statement), a single `erosion_radius` (erosion_radii has it), the closed loop's shortest
time between requests, and a drift bound's bracket, witness and operating set (the witness is
evidence and sits in the drift.dynamics obligation). A field outside QUANTITIES is refused.

Outside the body, each obligation is covered by its manifest digest: id and verdict are
compared with the kernel's; queries, witness and exact certificates are evidence, re-checked;
title, paper, erratum, proof, counterexample and location are labels of the id for people.

This module imports nothing from cips_verify: the re-checker depends on it.
"""

from __future__ import annotations

import hashlib
import json
from typing import Any

FORMAT = "cips-verify/certificate"
VERSION = 1
VERDICTS = ("proved", "refuted", "unknown", "error")
STATUSES = ("sat", "unsat", "unknown", "error")
# the quantities a certificate may state, and the fields of each (the inventory above)
TIMES = ("tau_dt", "trigger_time", "trigger_sample", "trajectory_exit")
QUANTITIES = {
    "erosion_radii": ("constraint", "exact"),
    "robust_region": ("constraints",),
    "tau_star": ("exact", "binding"),
    "drift_bound": ("exact",),
    **{t: ("exact",) for t in TIMES},
}
REGION = ("exact", "inner")  # the fields of a robust region's constraint


def project(quantities: dict[str, Any]) -> dict[str, Any]:
    """The quantities a certificate states: those of QUANTITIES, with their fields only."""

    def keep(value: dict[str, Any], fields: tuple[str, ...]) -> dict[str, Any]:
        return {k: v for k, v in value.items() if k in fields}

    out: dict[str, Any] = {}
    for key, fields in QUANTITIES.items():
        value = quantities.get(key)
        if key == "erosion_radii" and value is not None:
            out[key] = [keep(r, fields) for r in value]
        elif key == "robust_region" and value is not None:
            out[key] = {"constraints": [keep(c, REGION) for c in value["constraints"]]}
        elif value is not None:
            out[key] = keep(value, fields)
    return out


def canonical(data: object) -> bytes:
    """The bytes a digest is taken over: sorted keys, no whitespace, ASCII only."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=True).encode("ascii")


def digest(data: object) -> str:
    return hashlib.sha256(canonical(data)).hexdigest()


def dumps(certificate: dict[str, Any]) -> str:
    """The file's text: the canonical content, indented for people and diffs."""
    return json.dumps(certificate, sort_keys=True, indent=1, ensure_ascii=True) + "\n"


def spec_sha256(raw: bytes) -> str:
    """sha256 of the spec text normalised to LF line endings without a BOM, so a checkout with
    CRLF line endings (git autocrlf on Windows) has the same hash."""
    text = raw.removeprefix(b"\xef\xbb\xbf").replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    return hashlib.sha256(text).hexdigest()
