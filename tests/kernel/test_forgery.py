"""Forgeries rebuilt from the committed certificates and re-signed with the documented digests
(as a forger who knows the format would) are refused by the kernel, each with one line naming
the statement that does not follow from the spec ("a certificate cannot change what is
being proved")."""

from __future__ import annotations

import json
import re

from cips_kernel import format as fmt
from cips_kernel import recheck

from .conftest import ROOT, load, obligation, resign


def _refused(pair, certificate: dict, tmp_path, spec=None) -> list[recheck.Finding]:
    path = tmp_path / "forged.json"
    path.write_text(fmt.dumps(resign(certificate)))
    outcome = recheck.recheck(path, ROOT, 20.0, pair, spec=spec)
    assert outcome.code == recheck.REFUTED, outcome.findings
    refused = [f for f in outcome.findings if f.code == recheck.REFUTED]
    assert all("\n" not in f.message for f in refused)
    return refused


def _named(findings: list[recheck.Finding], where: str) -> bool:
    return any(f.where.startswith(where) and "does not follow from the spec" in f.message for f in findings)


def test_a_robust_region_edited_to_the_published_threshold(pair, tmp_path):
    certificate = load("v2v_platoon.json")
    certificate["body"]["quantities"]["robust_region"]["constraints"][0] = {"exact": "gap - 111/20 >= 0", "text": "gap >= 5.55"}
    for q in obligation(certificate, "sampling.latency_safety")["queries"]:
        q["smt2"] = q["smt2"].replace("(/ 32.0 5.0)", "(/ 111.0 20.0)")
    assert _named(_refused(pair, certificate, tmp_path), "quantities.robust_region")


def test_a_horizon_and_a_trigger_written_into_the_body(pair, tmp_path):
    certificate = load("v2v_platoon.json")
    certificate["body"]["quantities"]["tau_star"]["exact"] = "3"
    certificate["body"]["quantities"]["trigger_time"]["exact"] = "5/2"
    refused = _refused(pair, certificate, tmp_path)
    assert _named(refused, "quantities.tau_star") and _named(refused, "quantities.trigger_time")


def test_the_published_refutation_flipped_to_proved_with_trivial_queries(pair, tmp_path):
    certificate = load("v2v_platoon_published.json")
    claim = obligation(certificate, "claims.robust_region")
    claim["verdict"], claim["counterexample"], claim["witness"] = "proved", None, None
    for q in claim["queries"]:
        q["status"] = "unsat"
        q["smt2"] = "(declare-fun gap () Real)\n(assert (and (> gap 1.0) (< gap 0.0)))\n(check-sat)\n"
    certificate["body"]["verdict"] = "proved"
    assert _named(_refused(pair, certificate, tmp_path), "claims.robust_region")


def test_a_certificate_re_pointed_at_another_spec(pair, tmp_path):
    certificate = load("v2v_platoon_published.json")
    other = ROOT / "specs" / "v2v_platoon.yaml"
    certificate["body"]["spec"]["file"] = "specs/v2v_platoon.yaml"
    certificate["body"]["spec"]["sha256"] = fmt.spec_sha256(other.read_bytes())
    refused = _refused(pair, certificate, tmp_path)
    assert _named(refused, "spec.name") and _named(refused, "claims.robust_region")


def test_obligations_dropped_from_the_manifest(pair, tmp_path):
    certificate = load("v2v_platoon_published.json")
    certificate["obligations"] = [o for o in certificate["obligations"] if not o["id"].startswith("claims.")]
    certificate["body"]["verdict"] = "proved"
    refused = _refused(pair, certificate, tmp_path)
    assert _named(refused, "claims.robust_region") and any("dropped" in f.message for f in refused)


def test_every_unsat_query_replaced_by_a_contradiction(pair, tmp_path):
    certificate = load("disk_obstacle.json")
    for ob in certificate["obligations"]:
        for q in ob["queries"]:
            if q["status"] == "unsat":
                declared = "".join(re.findall(r"\(declare-fun [^\n]*\n", q["smt2"]))
                q["smt2"] = declared + "(assert (< 1.0 0.0))\n(check-sat)\n"
                q.pop("certificate", None)
    refused = _refused(pair, certificate, tmp_path)
    assert _named(refused, "erosion.soundness") and _named(refused, "horizon.continuous")


def test_the_committed_certificates_are_not_refused(pair, tmp_path):
    """The forgeries above are refused because they were forged: the originals are not."""
    for name in ("v2v_platoon.json", "v2v_platoon_published.json", "disk_obstacle.json"):
        path = tmp_path / name
        path.write_text(json.dumps(load(name)))
        outcome = recheck.recheck(path, ROOT, 20.0, pair)
        assert not [f for f in outcome.findings if "does not follow from the spec" in f.message], outcome.findings
