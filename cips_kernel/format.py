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
        "quantities": {...},                 # exact strings only: radii, robust region, horizons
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

This module imports nothing from cips_verify: the re-checker depends on it.
"""

from __future__ import annotations

import hashlib
import json

FORMAT = "cips-verify/certificate"
VERSION = 1
VERDICTS = ("proved", "refuted", "unknown", "error")
STATUSES = ("sat", "unsat", "unknown", "error")


def canonical(data: object) -> bytes:
    """The bytes a digest is taken over: sorted keys, no whitespace, ASCII only."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=True).encode("ascii")


def digest(data: object) -> str:
    return hashlib.sha256(canonical(data)).hexdigest()


def dumps(certificate: dict) -> str:
    """The file's text: the canonical content, indented for people and diffs."""
    return json.dumps(certificate, sort_keys=True, indent=1, ensure_ascii=True) + "\n"


def spec_sha256(raw: bytes) -> str:
    """sha256 of the spec text normalised to LF line endings without a BOM, so a checkout with
    CRLF line endings (git autocrlf on Windows) has the same hash."""
    text = raw.removeprefix(b"\xef\xbb\xbf").replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    return hashlib.sha256(text).hexdigest()
