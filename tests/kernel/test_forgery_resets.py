"""Forgeries of the certificates the new rules re-verify are refused, each by the statement that
does not follow: the reset triangle (0,0), (2,0), (0,2) against x + 2y <= 10 under the max norm
has tau* = (10 - 4) / 3 = 2 exactly (its worst vertex (0, 2)), so a certificate raised to tau* =
2.1 with its trigger is refused; an empty A (x >= 1, x <= 0: their sum is -1) is refuted, so a
certificate that flips wellformed.region to proved is refused."""

from __future__ import annotations

import json

from cips_kernel import format as fmt
from cips_kernel import recheck

from .conftest import check_here, resign

TRIANGLE = """cips: 1
name: triangle
space: {coordinates: [x, y], norm: max}
admissible: [x + 2*y <= 10]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration: {reset: [x >= 0, y >= 0, x + y <= 2]}
window: 10
"""
EMPTY = """cips: 1
name: empty
space: {coordinates: [x]}
admissible: [x >= 1, x <= 0]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration: {reset: {x: 0}}
window: 10
"""


def _written(tmp_path, name: str, text: str, code: int) -> dict:
    (tmp_path / f"{name}.yaml").write_text(text)
    run = check_here("check", "--certificates", "certs", f"{name}.yaml", cwd=tmp_path)
    assert run.returncode == code, run.stdout + run.stderr
    return json.loads((tmp_path / "certs" / f"{name}.json").read_text())


def _outcome(pair, tmp_path, certificate: dict) -> recheck.RecheckReport:
    path = tmp_path / "forged.json"
    path.write_text(fmt.dumps(resign(certificate)))
    return recheck.recheck(path, tmp_path, 20.0, pair)


def test_a_reset_triangle_s_horizon_raised_is_refused(pair, tmp_path):
    certificate = _written(tmp_path, "triangle", TRIANGLE, 0)
    assert certificate["body"]["quantities"]["tau_star"]["exact"] == "2"
    assert recheck.recheck(tmp_path / "certs" / "triangle.json", tmp_path, 20.0, pair).code == recheck.OK
    certificate["body"]["quantities"]["tau_star"]["exact"] = "21/10"
    certificate["body"]["quantities"]["trigger_time"]["exact"] = "2"
    outcome = _outcome(pair, tmp_path, certificate)
    assert outcome.code == recheck.REFUTED
    assert any(f.where == "quantities.tau_star" and "tau_star = 2" in f.message for f in outcome.findings)


def test_an_empty_a_flipped_to_well_formed_is_refused(pair, tmp_path):
    certificate = _written(tmp_path, "empty", EMPTY, 1)
    assert recheck.recheck(tmp_path / "certs" / "empty.json", tmp_path, 20.0, pair).code == recheck.OK
    region = next(o for o in certificate["obligations"] if o["id"] == "wellformed.region")
    assert region["verdict"] == "refuted"
    region["verdict"] = "proved"
    outcome = _outcome(pair, tmp_path, certificate)
    assert outcome.code == recheck.REFUTED
    assert any(f.where == "wellformed.region" and "Farkas" in f.message for f in outcome.findings)
