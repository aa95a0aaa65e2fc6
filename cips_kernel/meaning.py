"""What a certificate states, apart from the evidence it carries: freshness by meaning.

Two certificates of one spec state the same thing when they agree on the spec (path, name,
sha256), the tool (name and version, and the z3 version that printed the queries), the
verdict, the quantities derived from the spec, and per obligation its id, paper result,
erratum, verdict and the list of its queries by name, expected and recorded answer.

Left out, because it is evidence and may differ between machines with the same versions:
the SMT-LIB2 text (it embeds SOS inner sets and is a solver's rendering), exact SOS and
identity certificates (Gram matrices come from a floating-point SDP whose last bits depend on
the CPU and BLAS), counterexample values (a solver's choice among equally good points), the
engine that answered, and the coefficients of an SOS inner set in the robust region (the
writer marks such constraints with `"inner"`; they stay in the statement as that mark).

`check --certificates` keeps an existing certificate whose `statement` equals the new one's
and that is still intact (`intact`): so committed certificates do not churn between machines,
and the stale test (tests/certificates/test_stale.py) compares meanings, not bytes.

This module imports nothing from cips_verify outside this package's format and exact modules.
"""

from __future__ import annotations

from typing import Any

from . import sos as exact
from .format import digest


def _quantities(quantities: dict[str, Any]) -> dict[str, Any]:
    out = dict(quantities)
    region = out.get("robust_region")
    if isinstance(region, dict) and isinstance(region.get("constraints"), list):
        out["robust_region"] = {
            **region,
            "constraints": [{"inner": c["inner"]} if isinstance(c, dict) and "inner" in c else c for c in region["constraints"]],
        }
    return out


def _obligation(ob: dict[str, Any]) -> dict[str, Any]:
    return {
        "id": ob.get("id"),
        "paper": ob.get("paper"),
        "erratum": ob.get("erratum"),
        "verdict": ob.get("verdict"),
        "refuted_by_counterexample": ob.get("counterexample") is not None,
        "queries": [
            {
                "name": q.get("name"),
                "expect": q.get("expect"),
                "status": q.get("status"),
                "exact_certificate": bool(q.get("certificate")),
            }
            for q in ob.get("queries", [])
        ],
    }


def statement(certificate: dict[str, Any]) -> dict[str, Any]:
    """The spec-derived content of a certificate (evidence excluded)."""
    body = certificate.get("body", {})
    return {
        "format": certificate.get("format"),
        "version": certificate.get("version"),
        "spec": body.get("spec"),
        "tool": body.get("tool"),
        "verdict": body.get("verdict"),
        "quantities": _quantities(body.get("quantities", {})),
        "obligations": [_obligation(ob) for ob in certificate.get("obligations", [])],
    }


def statement_digest(certificate: dict[str, Any]) -> str:
    """sha256 of the canonical statement: equal digests, equal meaning."""
    return digest(statement(certificate))


def intact(certificate: dict[str, Any]) -> bool:
    """The digests match and every embedded exact certificate proves its claim (exactly).

    This is the cheap part of re-verification that `check` can afford on every run; the full
    re-check (the kernel and the solvers) is `cips-verify recheck`.
    """
    try:
        body = certificate["body"]
        obligations = certificate["obligations"]
        if digest(body) != certificate["digest"]:
            return False
        listed = [(e["id"], e["digest"]) for e in body["manifest"]["obligations"]]
        if listed != [(o["id"], digest(o)) for o in obligations] or body["manifest"]["count"] != len(obligations):
            return False
        for ob in obligations:
            for q in ob["queries"]:
                if q.get("certificate") and exact.failure(exact.read(q["certificate"])) is not None:
                    return False
    except (KeyError, TypeError, exact.ExactError):
        return False
    return True


def still_fresh(existing: dict[str, Any], new: dict[str, Any]) -> bool:
    """Keep `existing` instead of writing `new`: same meaning, and still intact."""
    return statement_digest(existing) == statement_digest(new) and intact(existing)
