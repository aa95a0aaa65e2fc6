"""A decided answer that is not the expected one is only a candidate counterexample (correction E6):
`check` may record unknown for it, and `recheck` accepts that; never proved.

The Cassini peanut of specs/ with the reset moved to the waist (0, 0) and a drift of 2 m/s
(r = 0.5, more than the waist's half-width 0.32): its SOS inner set has no interior point, which
refutes nothing about A (-) r (erosion.interior: unknown, its one query unsat where sat was
expected), and the reset's r-ball leaves A (regeneration.axiom: refuted by the drift the
certificate records, which the kernel checks exactly, since the SOS share under-approximates).
"""

from __future__ import annotations

import json

import pytest

from cips_kernel import format as fmt
from cips_kernel import recheck

from .conftest import SPECS, check_here, obligation, resign

VERDICTS = ("proved", "refuted", "unknown", "error")


@pytest.mark.parametrize("implied", VERDICTS)
@pytest.mark.parametrize("recorded", VERDICTS)
def test_a_refutation_or_a_proof_may_be_left_unknown_and_nothing_else_changes(recorded, implied):
    undecided = (recorded in ("unknown", "error") and implied == "refuted") or (recorded == "unknown" and implied == "proved")
    assert recheck.follows(recorded, implied) is (recorded == implied or undecided)


@pytest.mark.slow
def test_a_true_certificate_that_records_unknown_over_expected_answers_is_not_failed(pair, tmp_path):
    """disk_in_strip: check erodes the disk inexactly inside the strip, so tau_dt is that of a
    smaller region and horizon.sampled and regeneration.latency say unknown, though every query
    got its expected answer (they were failed as inconsistent). Nothing is re-verified from an
    unknown, and nothing in the certificate is refused."""
    spec = SPECS.parent / "tests" / "corpus" / "disk_in_strip.yaml"
    written = check_here("check", str(spec), "--certificate", str(tmp_path / "strip.json"), "--timeout", "30")
    assert written.returncode == 2, written.stdout + written.stderr  # unknown
    certificate = json.loads((tmp_path / "strip.json").read_text())
    sampled = obligation(certificate, "horizon.sampled")
    assert sampled["verdict"] == "unknown" and recheck.expected_verdict(sampled["queries"]) == "proved"
    outcome = recheck.recheck(tmp_path / "strip.json", spec.parent, 60.0, pair, spec=spec)
    assert outcome.code != recheck.REFUTED and not [f for f in outcome.findings if f.code == recheck.REFUTED], outcome.findings


@pytest.fixture(scope="module")
def waist(tmp_path_factory):
    """(spec path, certificate) of the peanut reset at its waist, written by `check` now."""
    tmp = tmp_path_factory.mktemp("waist")
    text = (SPECS / "cassini_peanut.yaml").read_text()
    assert "reset: {x: 1, y: 0}" in text and "lipschitz: 0.4" in text
    spec = tmp / "waist.yaml"
    spec.write_text(text.replace("reset: {x: 1, y: 0}", "reset: {x: 0, y: 0}").replace("lipschitz: 0.4", "lipschitz: 2"))
    written = check_here("check", str(spec), "--certificate", str(tmp / "waist.json"), "--timeout", "60")
    assert written.returncode == 1, written.stdout + written.stderr  # refuted
    return spec, json.loads((tmp / "waist.json").read_text())


@pytest.mark.slow
def test_an_unknown_verdict_over_a_contrary_answer_re_verifies(waist, pair, tmp_path):
    spec, certificate = waist
    interior = obligation(certificate, "erosion.interior")
    assert interior["verdict"] == "unknown"
    assert recheck.expected_verdict(interior["queries"]) == "refuted"  # an unsat where sat was expected
    path = tmp_path / "waist.json"
    path.write_text(fmt.dumps(certificate))
    outcome = recheck.recheck(path, spec.parent, 60.0, pair, spec=spec)
    # what else is found concerns the horizons (SOS balls around the reset, not re-derived by the kernel yet)
    assert not [f for f in outcome.findings if not f.where.startswith("horizon.")], outcome.findings
    assert "regeneration.axiom" in outcome.rederived  # refuted by the recorded drift, checked exactly


@pytest.mark.slow
def test_proved_over_a_contrary_answer_is_refused(waist, pair, tmp_path):
    spec, certificate = waist
    certificate = json.loads(json.dumps(certificate))
    obligation(certificate, "erosion.interior")["verdict"] = "proved"
    path = tmp_path / "forged.json"
    path.write_text(fmt.dumps(resign(certificate)))
    outcome = recheck.recheck(path, spec.parent, 60.0, pair, spec=spec)
    assert outcome.code == recheck.REFUTED
    assert any(f.where == "erosion.interior" and "queries' answers give refuted" in f.message for f in outcome.findings)


@pytest.mark.slow
def test_a_drift_that_stays_inside_A_refutes_nothing(waist, pair, tmp_path):
    spec, certificate = waist
    certificate = json.loads(json.dumps(certificate))
    axiom = obligation(certificate, "regeneration.axiom")
    axiom["witness"]["values"] = {name: "1/100" if name.endswith("y") else "0" for name in axiom["witness"]["values"]}
    path = tmp_path / "inside.json"
    path.write_text(fmt.dumps(resign(certificate)))
    outcome = recheck.recheck(path, spec.parent, 60.0, pair, spec=spec)
    assert "regeneration.axiom" not in outcome.rederived
    assert any(f.where.startswith("regeneration.axiom") and f.code != recheck.OK for f in outcome.findings)
