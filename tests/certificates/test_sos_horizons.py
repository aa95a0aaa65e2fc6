"""The kernel re-derives the SOS horizons (their certified brackets) from certificates written at test
time: tau* in [w^-1(rho_lo), w^-1(rho_hi)] from a ball certificate around the reset (point or
set) or a held query and an exact exit point, tau_dt, the trigger and the latency, with no solver
asked but for the held query; and it
refuses what does not follow (a larger rho_lo, a tau* outside the bracket, an exit moved inside
A, a ball about another point than the reset)."""

from __future__ import annotations

import copy
import json
import re

import pytest

from cips_kernel import format as fmt
from cips_kernel import recheck

from .conftest import ROOT, SPECS, check_here, obligation, resign

SOS_SPECS = ("cassini_peanut", "peanut_3d", "peanut_4d", "annulus_max_norm", "peanut_3d_reset_set", "cassini_two_lobes")
HORIZONS = ("horizon.continuous", "horizon.sampled", "regeneration.latency", "horizon.trigger")

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def fresh(tmp_path_factory) -> dict[str, dict]:
    where = tmp_path_factory.mktemp("sos-certificates")
    out = {}
    for name in SOS_SPECS:
        path = where / f"{name}.json"
        done = check_here("check", str((SPECS / f"{name}.yaml").relative_to(ROOT)), "--certificate", str(path))
        assert done.returncode == 0, done.stdout + done.stderr
        out[name] = json.loads(path.read_text())
    return out


def _recheck(pair, certificate: dict, tmp_path) -> recheck.RecheckReport:
    path = tmp_path / "certificate.json"
    path.write_text(fmt.dumps(resign(certificate)))
    return recheck.recheck(path, ROOT, 20.0, pair)


def _refusals(outcome: recheck.RecheckReport) -> list[str]:
    return [f"{f.where}: {f.message}" for f in outcome.findings if f.code == recheck.REFUTED]


@pytest.mark.parametrize("name", SOS_SPECS)
def test_fresh_sos_certificates_re_verify_by_the_kernel_alone(pair, fresh, tmp_path, name):
    outcome = _recheck(pair, copy.deepcopy(fresh[name]), tmp_path)
    assert outcome.code == recheck.OK, outcome.findings
    ids = {o["id"] for o in fresh[name]["obligations"]}
    assert ids - set(outcome.unchecked) <= set(outcome.rederived)
    assert set(HORIZONS) <= set(outcome.rederived)
    # exact evidence everywhere, but for the 2-D ovals one held query (check proves tau*'s lower end
    # with "no u with u.u <= R^2 leaves A", cips_kernel/brackets.py), which both solvers re-solve
    assert outcome.solved == (1 if name.startswith("cassini") else 0)


def _ball(certificate: dict, oid: str) -> dict:
    return next(q["certificate"] for q in obligation(certificate, oid)["queries"] if q.get("certificate"))


def test_a_larger_rho_lo_is_refused(pair, fresh, tmp_path):
    forged = copy.deepcopy(fresh["peanut_3d"])
    claim = _ball(forged, "horizon.continuous")["claim"]
    claim["radius"] = "1/2"
    outcome = _recheck(pair, forged, tmp_path)
    assert outcome.code == recheck.REFUTED
    assert any("does not prove its claim" in r for r in _refusals(outcome)), outcome.findings


@pytest.mark.parametrize("name", ["peanut_3d", "peanut_3d_reset_set"])
def test_a_tau_star_outside_the_bracket_is_refused(pair, fresh, tmp_path, name):
    forged = copy.deepcopy(fresh[name])
    tau = forged["body"]["quantities"]["tau_star"]
    tau["exact"] = f"({tau['exact']}) + 1/1000"
    outcome = _recheck(pair, forged, tmp_path)
    assert any(
        r.startswith("quantities.tau_star") and "only bracketed in [" in r and "certified lower end" in r
        for r in _refusals(outcome)
    ), outcome.findings


def test_an_exit_moved_inside_a_is_no_evidence(pair, fresh, tmp_path):
    forged = copy.deepcopy(fresh["peanut_3d"])
    for q in (q for o in forged["obligations"] for q in o["queries"]):
        q["reason"] = re.sub(r"u = \((?:[^()]|\([^()]*\))*\)", "u = (0, 0, 0)", q["reason"])
        if "exit" in q:  # the structured exit the kernel reads first
            q["exit"]["u"] = ["0"] * len(q["exit"]["u"])
    outcome = _recheck(pair, forged, tmp_path)
    assert outcome.code != recheck.OK, outcome.findings
    assert "horizon.continuous" not in outcome.rederived


def test_a_ball_about_another_point_than_the_reset_is_refused(pair, fresh, tmp_path):
    forged = copy.deepcopy(fresh["peanut_3d"])
    for oid in ("horizon.continuous", "horizon.trigger"):
        for q in obligation(forged, oid)["queries"]:
            if q.get("certificate"):  # the pin x = -1 moved to x = -1/2 (a point deeper inside A)
                q["certificate"]["claim"]["region"][:2] = [
                    [[[0, 0, 0], "1/2"], [[1, 0, 0], "1"]],
                    [[[0, 0, 0], "-1/2"], [[1, 0, 0], "-1"]],
                ]
    outcome = _recheck(pair, forged, tmp_path)
    assert outcome.code == recheck.REFUTED
    assert any("horizon.continuous" in r for r in _refusals(outcome)), outcome.findings


def test_a_bracketed_trigger_is_derived_from_the_certified_lower_end(pair, fresh, tmp_path):
    """cassini_two_lobes: check finds tau* = sqrt(-51 + 10 sqrt(102))/20 (a nested radical, about
    0.5556), which the kernel only brackets; the certificate states the bracket's lower end, a
    rational at most tau*, and the trigger tau* - L_reg (0.125 s) from it; a trigger off by a part in a
    million is refused."""
    import sympy

    certificate = fresh["cassini_two_lobes"]
    q = certificate["body"]["quantities"]
    lower = sympy.Rational(q["tau_star"]["exact"])
    truth = sympy.sqrt(-51 + 10 * sympy.sqrt(102)) / 20
    assert lower <= truth and truth - lower < sympy.Rational(1, 10**6)
    assert sympy.Rational(q["trigger_time"]["exact"]) == lower - sympy.Rational(1, 8)  # L_reg 0.125 s
    forged = copy.deepcopy(certificate)
    trigger = forged["body"]["quantities"]["trigger_time"]
    trigger["exact"] = f"({trigger['exact']}) + 1/1000000"
    outcome = _recheck(pair, forged, tmp_path)
    assert any(r.startswith("quantities.trigger_time") for r in _refusals(outcome)), outcome.findings
