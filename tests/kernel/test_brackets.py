"""A held query as a distance bracket's lower end (cips_kernel/brackets.py `_held`).

The spec: the off-axis Cassini oval ((x-1)^2 + (y-1)^2)((x+1)^2 + (y+1)^2) <= 9, i.e.
(x^2 + y^2 + 2)^2 - 4 (x + y)^2 <= 9, from the reset (0, 0) under the euclidean norm, L = 1/2.
On the circle |p| = t the product is largest where x + y = 0, so the distance to the outside is
the t with (t^2 + 2)^2 = 9: t = 1, and tau* = t / L = 2 s. check proves the lower end with the
query "no u with u.u <= 1 takes the reset outside A" (unsat); the kernel reads that query as a
ball of radius 1 inside A once z3 and cvc5 both find it unsat again, so tau* = 2 s and the
trigger 1.9 s re-verify. A query that asks for less (an extra conjunct), claims a bigger ball,
or was never unsat, is no such evidence.
"""

from __future__ import annotations

import copy
import json

import pytest

from cips_kernel import format as fmt
from cips_kernel import recheck

from .conftest import check_here, obligation, resign

OVAL = """cips: 1
name: cassini-off-euclidean
space: {coordinates: [x, y], norm: euclidean}
admissible: ['((x - 1)**2 + (y - 1)**2)*((x + 1)**2 + (y + 1)**2) <= 9']
drift: {lipschitz: 1/2}
timing: {sample_period: 1/10, latency: 1/10}
regeneration: {reset: {x: 0, y: 0}}
window: 100
sos: {degree: 4, box: {x: [-2.5, 2.5], y: [-2.5, 2.5]}}
"""
HELD = "admissible[0] holds up to 2 s"


@pytest.fixture(scope="module")
def oval(tmp_path_factory):
    where = tmp_path_factory.mktemp("oval")
    (where / "s.yaml").write_text(OVAL)
    run = check_here("check", str(where / "s.yaml"), "--certificate", str(where / "c.json"))
    assert run.returncode == 0, run.stdout + run.stderr
    return where, json.loads((where / "c.json").read_text())


def _outcome(pair, where, certificate: dict) -> recheck.RecheckReport:
    (where / "f.json").write_text(fmt.dumps(resign(copy.deepcopy(certificate))))
    return recheck.recheck(where / "f.json", where, 30.0, pair, spec=where / "s.yaml")


def _held(certificate: dict) -> list[dict]:
    """The held query and its twins (horizon.trigger asks the same text for the request at 1.9 s)."""
    text = next(q for q in obligation(certificate, "horizon.continuous")["queries"] if q["name"] == HELD)["smt2"]
    return [q for ob in certificate["obligations"] for q in ob["queries"] if q["smt2"] == text]


def test_the_held_query_lifts_the_lower_end_to_the_truth(pair, oval):
    where, certificate = oval
    q = certificate["body"]["quantities"]
    assert (q["tau_star"]["exact"], q["trigger_time"]["exact"]) == ("2", "19/10")
    outcome = _outcome(pair, where, certificate)
    assert outcome.code == recheck.OK, outcome.findings


def test_a_bigger_ball_in_the_held_query_is_refused_by_the_solvers(pair, oval):
    """u.u <= 1.21 (radius 1.1, tau* 2.2 s): on the circle of radius 1.1 > 1 the point with
    x + y = 0 is outside the oval, so both solvers find the edited query sat."""
    where, certificate = oval
    forged = copy.deepcopy(certificate)
    for held in _held(forged):
        assert held["smt2"].count("(* u_y u_y)) 1.0)") == 1
        held["smt2"] = held["smt2"].replace("(* u_y u_y)) 1.0)", "(* u_y u_y)) (/ 121.0 100.0))")
    findings = [f for f in _outcome(pair, where, forged).findings if f.code == recheck.REFUTED]
    assert any("held query" in f.where for f in findings), findings


def test_a_held_query_that_asks_for_less_is_no_evidence(pair, oval):
    """An extra conjunct u_x >= 0 leaves half the ball unasked: unsat then proves nothing about
    the other half, so the lower end falls back to the SOS share's ball and the stated tau* = 2 s
    is above what the evidence certifies."""
    where, certificate = oval
    forged = copy.deepcopy(certificate)
    for held in _held(forged):
        held["smt2"] = held["smt2"].replace("(assert\n (and ", "(assert\n (and (>= u_x 0.0) ", 1)
    outcome = _outcome(pair, where, forged)
    assert outcome.code == recheck.REFUTED
    assert any(f.where == "quantities.tau_star" and "lower end" in f.message for f in outcome.findings), outcome.findings
