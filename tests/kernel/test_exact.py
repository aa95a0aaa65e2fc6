"""The re-checker's own exact checker of SOS and identity certificates (`certificates/exact.py`)."""

from __future__ import annotations

import copy
from fractions import Fraction
from pathlib import Path

import pytest

from cips_kernel import recheck
from cips_kernel import smtlib
from cips_kernel import sos as exact
from cips_kernel import format as fmt

from .conftest import ROOT, load, obligation, resign


def _run(pair, certificate: dict, tmp_path: Path) -> recheck.RecheckReport:
    path = tmp_path / "edited.json"
    path.write_text(fmt.dumps(certificate))
    return recheck.recheck(path, ROOT, 20.0, pair)


def _findings(outcome: recheck.RecheckReport, code: int) -> list[recheck.Finding]:
    return [f for f in outcome.findings if f.code == code]


def _embedded(certificate: dict, oid: str) -> dict:
    return next(q for q in obligation(certificate, oid)["queries"] if q.get("certificate"))


@pytest.mark.parametrize("name", ["ball_6d.json", "cassini_peanut.json"])
def test_exact_certificates_re_verify(pair, tmp_path, name):
    certificate = load(name)
    outcome = _run(pair, certificate, tmp_path)
    assert outcome.code == recheck.OK, outcome.findings
    embedded = [q for o in certificate["obligations"] for q in o["queries"] if q.get("certificate")]
    assert len(embedded) >= 2  # erosion and latency safety at least (the SOS horizons add balls)
    assert outcome.certified == len(embedded)  # each re-verified by its own exact check


@pytest.mark.slow
def test_every_committed_exact_certificate_passes_the_exact_check_and_covers_its_query():
    seen = 0
    for path in sorted((ROOT / "certificates").glob("*.json")):
        for ob in load(path.name)["obligations"]:
            for q in ob["queries"]:
                if q.get("certificate"):
                    claim = exact.read(q["certificate"])
                    assert exact.failure(claim) is None, (path.name, ob["id"])
                    script = smtlib.parse(q["smt2"])
                    assert exact.cover(claim, script.constants, script.assertions).mismatch is None
                    seen += 1
    assert seen >= 10


@pytest.mark.slow
def test_a_perturbed_gram_entry_is_rejected_naming_the_obligation(pair, tmp_path):
    certificate = load("cassini_peanut.json")
    gram = _embedded(certificate, "erosion.sos")["certificate"]["sigma"][0]["gram"]
    gram[0][0] = str(Fraction(gram[0][0]) + Fraction(1, 10**9))
    outcome = _run(pair, resign(certificate), tmp_path)
    assert outcome.code == recheck.REFUTED
    refuted = _findings(outcome, recheck.REFUTED)
    assert [f.where.split(":")[0] for f in refuted] == ["erosion.sos"], refuted
    assert "identity fails" in refuted[0].message


def test_a_gram_matrix_that_is_not_psd_is_rejected():
    claim = exact.read(_embedded(load("cassini_peanut.json"), "erosion.sos")["certificate"])
    assert exact.psd(((Fraction(1), Fraction(2)), (Fraction(2), Fraction(1)))) is False
    assert exact.psd(((Fraction(0), Fraction(1)), (Fraction(1), Fraction(0)))) is False
    assert exact.psd(((Fraction(1), Fraction(1)), (Fraction(1), Fraction(1)))) is True
    assert all(exact.psd(b.matrix) for b in claim.sigma)


@pytest.mark.slow
def test_an_exact_certificate_swapped_from_another_claim_is_rejected(pair, tmp_path):
    # the cassini peanut's certificate is valid on its own (same coordinates x, y), but it is
    # about another constraint than annulus_max_norm's admissible[1]
    donor = _embedded(load("cassini_peanut.json"), "erosion.sos")["certificate"]
    certificate = load("annulus_max_norm.json")
    _embedded(certificate, "erosion.sos")["certificate"] = copy.deepcopy(donor)
    outcome = _run(pair, resign(certificate), tmp_path)
    assert outcome.code == recheck.REFUTED
    refuted = _findings(outcome, recheck.REFUTED)
    assert any(f.where.startswith("erosion.sos") and "another constraint" in f.message for f in refuted), refuted


@pytest.mark.slow
def test_a_certificate_from_another_space_is_rejected(pair, tmp_path):
    donor = _embedded(load("peanut_3d.json"), "erosion.sos")["certificate"]
    certificate = load("cassini_peanut.json")
    _embedded(certificate, "erosion.sos")["certificate"] = copy.deepcopy(donor)
    outcome = _run(pair, resign(certificate), tmp_path)
    refuted = _findings(outcome, recheck.REFUTED)
    assert any(f.where.startswith("erosion.sos") and "no constant" in f.message for f in refuted), refuted


def test_a_query_with_a_larger_radius_than_the_certificate_is_rejected(pair, tmp_path):
    # the recorded query asks about |u| <= 1/4 while the certificate proves |u| <= 1/5
    certificate = load("ball_6d.json")
    query = _embedded(certificate, "erosion.soundness")
    bound = "(* u_pz u_pz)) (/ 1.0 25.0))"  # |u|^2 <= 1/25, as the SMT-LIB2 writer prints it
    assert bound in query["smt2"]
    query["smt2"] = query["smt2"].replace(bound, "(* u_pz u_pz)) (/ 1.0 16.0))", 1)
    outcome = _run(pair, resign(certificate), tmp_path)
    refuted = _findings(outcome, recheck.REFUTED)
    assert any(
        f.where.startswith("erosion.soundness") and "does not imply the claim's |u| <= 1/5" in f.message for f in refuted
    ), refuted


@pytest.mark.parametrize(
    "atoms, rho2, implied",
    [
        ([("d", ">="), ("2/5 - d", ">="), ("d**2/16 - u**2 - v**2", ">=")], "1/100", True),  # |u|^2 <= d^2/16 <= 1/100
        ([("d", ">="), ("1/2 - d", ">="), ("d**2/16 - u**2 - v**2", ">=")], "1/100", False),  # d/4 up to 1/8 > 1/10
        ([("2/5 - d", ">="), ("d**2/16 - u**2 - v**2", ">=")], "1/100", False),  # d unbounded below: d^2 unbounded
        ([("1/25 - u**2 - v**2", ">")], "1/25", True),
        ([("1/16 - u**2 - v**2", ">=")], "1/25", False),  # a larger ball than the claim's
    ],
)
def test_a_ball_premise_follows_from_one_atom_and_a_variables_bounds_exactly(atoms, rho2, implied):
    """The exact shortcut before a residual query (`sos._implied`): sound both ways on the
    shapes the writer emits (a ball of radius delta/k with delta in [0, rho'])."""
    from cips_kernel import expressions, sos

    names = ("u", "v", "d")
    polys = [(expressions.polynomial(p, names), rel) for p, rel in atoms]
    premise = expressions.polynomial(f"{rho2} - u**2 - v**2", names)
    assert sos._implied(premise, polys, len(names)) is implied
