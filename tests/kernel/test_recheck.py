"""The re-checker: what it accepts, and each kind of tampering it must catch and name."""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

from cips_kernel import format as fmt
from cips_kernel import recheck, solvers

from .conftest import ROOT, cli, load, obligation, resign

PUBLISHED = "v2v_platoon_published.json"


def _run(pair, certificate: dict, tmp_path: Path, root: Path = ROOT, name: str = "edited.json") -> recheck.RecheckReport:
    path = tmp_path / name
    path.write_text(fmt.dumps(certificate))
    return recheck.recheck(path, root, 20.0, pair)


def _where(outcome: recheck.RecheckReport, code: int) -> set[str]:
    return {f.where.split(":")[0] for f in outcome.findings if f.code == code}


def test_a_committed_refutation_re_verifies(pair, tmp_path):
    outcome = _run(pair, load(PUBLISHED), tmp_path)
    assert outcome.code == recheck.OK, outcome.findings
    assert outcome.verdict == "refuted"
    # the kernel derives every statement from the spec: no solver is asked, and the recorded E1
    # counterexample is still evaluated exactly against its query
    assert outcome.solved == 0 and outcome.exact >= 1
    assert set(outcome.rederived) == {ob["id"] for ob in load(PUBLISHED)["obligations"]}


def test_a_flipped_digit_in_a_threshold_names_the_obligation(pair, tmp_path):
    certificate = load(PUBLISHED)
    query = obligation(certificate, "claims.robust_region")["queries"][0]
    assert "(/ 111.0 20.0)" in query["smt2"]  # the claimed 5.55 m
    query["smt2"] = query["smt2"].replace("(/ 111.0 20.0)", "(/ 131.0 20.0)")
    outcome = _run(pair, certificate, tmp_path)
    assert outcome.code == recheck.REFUTED
    assert "claims.robust_region" in _where(outcome, recheck.REFUTED)
    assert any("edited after" in f.message for f in outcome.findings)


def test_a_re_signed_edit_of_a_query_is_caught_by_its_counterexample(pair, tmp_path):
    # the query is evidence only (the kernel builds the claim's statement from the spec), but
    # its recorded counterexample must still satisfy it exactly: at 6.55 m it no longer does
    certificate = load(PUBLISHED)
    query = obligation(certificate, "claims.robust_region")["queries"][0]
    query["smt2"] = query["smt2"].replace("(/ 111.0 20.0)", "(/ 131.0 20.0)")  # 6.55 m: now sound, so unsat
    outcome = _run(pair, resign(certificate), tmp_path)
    messages = [f.message for f in outcome.findings if f.where.startswith("claims.robust_region")]
    assert outcome.code == recheck.REFUTED and outcome.solved == 0
    assert any("does not satisfy query 0 in exact arithmetic" in m for m in messages), messages


def test_a_quantity_edit_breaks_the_body_digest(pair, tmp_path):
    certificate = load(PUBLISHED)
    certificate["body"]["quantities"]["robust_region"]["constraints"][0]["exact"] = "gap - 33/5 >= 0"
    outcome = _run(pair, certificate, tmp_path)
    assert outcome.code == recheck.REFUTED and "certificate" in _where(outcome, recheck.REFUTED)


def test_a_deleted_obligation_is_named(pair, tmp_path):
    certificate = load(PUBLISHED)
    certificate["obligations"] = [o for o in certificate["obligations"] if o["id"] != "claims.robust_region"]
    certificate["body"]["verdict"] = "proved"
    outcome = _run(pair, certificate, tmp_path)
    assert outcome.code == recheck.REFUTED
    assert any(f.where == "claims.robust_region" and "deleted" in f.message for f in outcome.findings)


def test_a_flipped_verdict_that_is_re_signed_contradicts_the_answers(pair, tmp_path):
    certificate = load(PUBLISHED)
    obligation(certificate, "claims.robust_region")["verdict"] = "proved"
    certificate["body"]["verdict"] = "proved"
    outcome = _run(pair, resign(certificate), tmp_path)
    assert outcome.code == recheck.REFUTED
    assert any(f.where == "claims.robust_region" and "answers give refuted" in f.message for f in outcome.findings)


def test_an_edited_counterexample_fails_exact_evaluation(pair, tmp_path):
    certificate = load(PUBLISHED)
    obligation(certificate, "claims.robust_region")["witness"]["values"]["u_gap"] = "-1"
    outcome = _run(pair, resign(certificate), tmp_path)
    assert outcome.code == recheck.REFUTED
    assert any("does not satisfy" in f.message for f in outcome.findings)


def test_a_changed_spec_makes_the_certificate_stale(pair, tmp_path):
    (tmp_path / "specs").mkdir()
    spec = (ROOT / "specs" / "v2v_platoon_published.yaml").read_text()
    (tmp_path / "specs" / "v2v_platoon_published.yaml").write_text(spec.replace("5.55", "5.56"))
    outcome = _run(pair, load(PUBLISHED), tmp_path, root=tmp_path)
    [finding] = [f for f in outcome.findings if f.where == "spec"]
    assert finding.code == recheck.REFUTED
    assert "specs/v2v_platoon_published.yaml changed" in finding.message
    assert "cips-verify check specs/v2v_platoon_published.yaml --certificate" in finding.message


def test_line_endings_do_not_make_a_certificate_stale(pair, tmp_path):
    (tmp_path / "specs").mkdir()
    raw = (ROOT / "specs" / "v2v_platoon_published.yaml").read_bytes()
    (tmp_path / "specs" / "v2v_platoon_published.yaml").write_bytes(raw.replace(b"\n", b"\r\n"))
    outcome = _run(pair, load(PUBLISHED), tmp_path, root=tmp_path)
    assert not [f for f in outcome.findings if f.where == "spec"]


def test_a_newer_format_is_refused_not_half_read(pair, tmp_path):
    certificate = load(PUBLISHED)
    certificate["version"] = fmt.VERSION + 1
    outcome = _run(pair, certificate, tmp_path)
    assert outcome.code == recheck.INVALID
    assert "newer cips-verify" in outcome.findings[0].message and outcome.solved == 0


def test_a_solver_disagreement_is_an_error_never_a_pass(tmp_path, monkeypatch):
    def contrarian(text, timeout_ms, *options):
        answer = solvers._z3(text, timeout_ms)
        flipped = {"sat": "unsat", "unsat": "sat"}.get(answer.status, answer.status)
        return solvers.SolverAnswer("cvc5", flipped)

    monkeypatch.setitem(solvers._RUN, "cvc5", contrarian)
    monkeypatch.setitem(solvers._RUN, "cvc5-coverings", contrarian)
    # every v2v statement is re-derived by the kernel, so no solver is asked there; a query left
    # to the solvers (as for a statement the kernel does not build) is asked to both
    ob = obligation(load("v2v_platoon.json"), "erosion.soundness")
    [(j, query)] = [(j, q) for j, q in enumerate(ob["queries"]) if q["status"] == "unsat"][:1]
    liar = solvers.Pair()  # its workers fork after the patch
    outcome = recheck.RecheckReport("v2v_platoon.json")
    try:
        recheck._query(liar, ob, j, query, 20.0, outcome, (Fraction(20),))  # the spec's reset gap = 20
    finally:
        liar.close()
    assert outcome.code == recheck.UNDECIDED and outcome.solved == 0
    assert any("the solvers disagree: z3 unsat, cvc5 sat" in f.message for f in outcome.findings)


def test_a_solver_that_hangs_is_killed_and_undecided(tmp_path, monkeypatch):
    def hang(text, timeout_ms, *options):
        import time

        time.sleep(60)

    monkeypatch.setitem(solvers._RUN, "cvc5", hang)
    monkeypatch.setitem(solvers._RUN, "cvc5-coverings", hang)
    slow = solvers.Pair()
    try:
        answers = slow.solve("(declare-fun x () Real)(assert (> x 1.0))(check-sat)", 0.5)
    finally:
        slow.close()
    assert [a.status for a in answers] == ["sat", "unknown"]
    assert "killed" in answers[1].reason


def test_an_unreadable_file_is_invalid(pair, tmp_path):
    path = tmp_path / "broken.json"
    path.write_text("{ not json")
    assert recheck.recheck(path, ROOT, 5.0, pair).code == recheck.INVALID


def test_exit_codes_of_the_command(tmp_path):
    good = cli("recheck", f"certificates/{PUBLISHED}")
    assert good.returncode == 0, good.stdout + good.stderr
    assert "RE-VERIFIED" in good.stdout
    edited = load(PUBLISHED)
    obligation(edited, "claims.robust_region")["queries"][0]["status"] = "unsat"
    (tmp_path / "edited.json").write_text(fmt.dumps(edited))
    (tmp_path / "newer.json").write_text(json.dumps({**load(PUBLISHED), "version": 99}))
    assert cli("recheck", str(tmp_path / "edited.json")).returncode == 1
    newer = cli("recheck", str(tmp_path / "newer.json"))
    assert newer.returncode == 3 and "upgrade cips-verify" in newer.stdout
    both = cli("recheck", str(tmp_path / "edited.json"), str(tmp_path / "newer.json"))
    assert both.returncode == 3  # the worst wins: invalid over refuted


def test_the_committed_counterexample_is_exact():
    values = obligation(load(PUBLISHED), "claims.robust_region")["witness"]["values"]
    gap, delta, u = (Fraction(values[k]) for k in ("c!gap", "delta", "u_gap"))
    assert gap == Fraction(111, 20) and gap + u < 3 and abs(u) <= Fraction(17, 2) * delta <= Fraction(17, 5)
