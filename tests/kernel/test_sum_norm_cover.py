"""The SOS erosion under the sum norm: a query writes |u|_1 <= r with `ite` terms, and the
kernel reads it as the 2^n halfspaces s.u <= r (s in {-1, 1}^n), which it implies (s_i u_i <=
|u_i|) and which together are the same diamond. The certificate's claim is about the euclidean
ball of radius r, which holds the diamond (|u|_2 <= |u|_1): a genuine certificate re-verifies,
one whose query's diamond is larger than the claim's ball is refused."""

from __future__ import annotations

import json
from fractions import Fraction as F

from cips_kernel import format as fmt
from cips_kernel import recheck, smtlib, sos

from .conftest import check_here, resign

ABS = "(ite (>= {v} 0.0) {v} (- {v}))"
DIAMOND = f"(<= (+ {ABS.format(v='u_x')} {ABS.format(v='u_y')}) (/ 1.0 10.0))"


def _atoms(assertion: str) -> list:
    script = smtlib.parse(f"(declare-fun u_x () Real)\n(declare-fun u_y () Real)\n(assert {assertion})\n")
    return [a for t in script.assertions for a in sos.as_atoms(t, {}, {"u_x": 0, "u_y": 1}, 2)]


def test_the_diamond_is_read_as_its_four_faces():
    """|u_x| + |u_y| <= 1/10 gives 1/10 - s_x u_x - s_y u_y >= 0 for the four sign vectors."""
    faces = {(p.get((1, 0), F(0)), p.get((0, 1), F(0)), p.get((0, 0), F(0)), rel) for p, rel in _atoms(DIAMOND)}
    assert faces == {(-sx, -sy, F(1, 10), ">=") for sx in (1, -1) for sy in (1, -1)}


def test_the_diamond_written_the_other_way_round_is_the_same():
    """1/10 >= |u_x| + |u_y| is the same statement; a strict < gives strict faces."""
    flipped = DIAMOND.replace("(<= (+", "(>= (/ 1.0 10.0) (+").replace(") (/ 1.0 10.0))", "))")
    assert sorted(map(str, _atoms(flipped))) == sorted(map(str, _atoms(DIAMOND)))
    assert {rel for _, rel in _atoms(DIAMOND.replace("(<=", "(<", 1))} == {">"}


def test_what_is_not_an_absolute_value_below_a_bound_asserts_nothing():
    """|u_x| >= 1/10 is no conjunction of polynomial atoms; an ite that is not |v| (its else
    branch v, not -v) is not read as one: both assert no atom (weaker, so sound)."""
    assert _atoms(f"(>= {ABS.format(v='u_x')} (/ 1.0 10.0))") == []
    assert _atoms("(<= (ite (>= u_x 0.0) u_x u_x) (/ 1.0 10.0))") == []
    assert _atoms("(<= (ite (>= u_x 1.0) u_x (- u_x)) (/ 1.0 10.0))") == []


PEANUT = """cips: 1
name: peanut-sum
space: {coordinates: [x, y], norm: sum}
admissible: ['((x - 1)**2 + y**2)*((x + 1)**2 + y**2) <= 1.21']
drift: {lipschitz: 0.4}
timing: {sample_period: 1/10, latency: 3/20}
regeneration: {reset: {x: 1, y: 0}}
window: 60
sos: {degree: 4, box: {x: [-1.5, 1.5], y: [-0.6, 0.6]}}
"""


def test_a_sum_norm_sos_certificate_re_verifies_and_a_wider_diamond_is_refused(pair, tmp_path):
    """r = 0.4 (0.1 + 0.15) = 1/10. check's certificate re-verifies; the same certificate whose
    erosion query allows |u|_1 <= 1/5 (a diamond wider than the claim's ball of radius 1/10:
    u = (1/5, 0) is in it) is refused, since the query no longer implies the claim's premise."""
    (tmp_path / "peanut-sum.yaml").write_text(PEANUT)
    assert check_here("check", "--certificates", "certs", "peanut-sum.yaml", cwd=tmp_path).returncode == 0
    path = tmp_path / "certs" / "peanut-sum.json"
    assert recheck.recheck(path, tmp_path, 20.0, pair).code == recheck.OK
    certificate = json.loads(path.read_text())
    query = next(o for o in certificate["obligations"] if o["id"] == "erosion.sos")["queries"][0]
    assert DIAMOND.split(") (/")[0] in query["smt2"]
    query["smt2"] = query["smt2"].replace(") (/ 1.0 10.0))", ") (/ 1.0 5.0))", 1)
    forged = tmp_path / "forged.json"
    forged.write_text(fmt.dumps(resign(certificate)))
    outcome = recheck.recheck(forged, tmp_path, 20.0, pair)
    assert outcome.code == recheck.REFUTED
    assert any("another claim" in f.message for f in outcome.findings)
