"""Claimed robust regions above 1-D (`claims._polytope`, `claims._ball`): a bounded box against a
convex share by its vertices, a ball against a ball or halfspace share by the triangle
inequality, under each norm; check's own certificates re-verify and a flipped verdict is refused.

Every spec has L = 2, dt = L_reg = 1/4, so r = L (dt + L_reg) = 1."""

from __future__ import annotations

import json
from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st

from cips_kernel import recheck
from cips_kernel.reader import read
from cips_kernel.statements import derive

from .conftest import check_here, obligation, resign

SPEC = """cips: 1
name: claimed
space: {{coordinates: [{coordinates}], norm: {norm}}}
admissible: [{admissible}]
drift: {{lipschitz: 2}}
timing: {{sample_period: 0.25, latency: 0.25}}
regeneration: {{reset: {{{reset}}}}}
window: 10
claims: {{robust_region: [{claim}]}}
"""
DISK, SQUARE = "x**2 + y**2 <= 25", "x <= 5, x >= -5, y <= 5, y >= -5"


def text(admissible: str, claim: str, norm: str = "euclidean", n: int = 2) -> str:
    names = ("x", "y", "z")[:n]
    return SPEC.format(
        coordinates=", ".join(names), norm=norm, admissible=admissible, claim=claim, reset=", ".join(f"{c}: 0" for c in names)
    )


def box(a: object, n: int = 2) -> str:
    return ", ".join(f"{c} >= -{a}, {c} <= {a}" for c in ("x", "y", "z")[:n])


def verdict(admissible: str, claim: str, norm: str = "euclidean", n: int = 2):
    return derive(read(text(admissible, claim, norm, n)), {}).decisions["claims.robust_region"]


# (admissible, claim, norm, n, truth), each derived by hand:
CASES = [
    # euclidean: the disk of radius 5 erodes to radius 4 (triangle inequality)
    (DISK, "x**2 + y**2 <= 16", "euclidean", 2, "proved"),
    (DISK, "x**2 + y**2 <= 16.0001", "euclidean", 2, "refuted"),
    (DISK, box("2.8"), "euclidean", 2, "proved"),  # corner 2.8 sqrt(2) = 3.96 <= 4
    (DISK, box("2.83"), "euclidean", 2, "refuted"),  # corner 2.83 sqrt(2) = 4.002 > 4
    # max norm: the share is the disks of radius 5 around (+-1, +-1), met: a ball of radius rho
    # around 0 fits iff sqrt(2) + rho <= 5 (rho^2 <= (5 - sqrt 2)^2 = 12.86); the box corner (a, a)
    # fits iff sqrt(2) (a + 1) <= 5, a <= 2.5355
    (DISK, "x**2 + y**2 <= 12.8", "max", 2, "proved"),
    (DISK, "x**2 + y**2 <= 12.9", "max", 2, "refuted"),
    (DISK, box("2.53"), "max", 2, "proved"),
    (DISK, box("2.54"), "max", 2, "refuted"),
    # sum norm: the disks of radius 5 around (+-1, 0), (0, +-1); the corner (3, 3) is at distance
    # sqrt(16 + 9) = 5 from (-1, 0): [-3, 3]^2 fits exactly, 3.01 does not
    (DISK, box("3"), "sum", 2, "proved"),
    (DISK, box("3.01"), "sum", 2, "refuted"),
    (DISK, "x**2 + y**2 <= 16", "sum", 2, "proved"),  # 1 + 4 <= 5
    # the square |x|, |y| <= 5: each face moves by r ||e_i||_* = 1 under every norm
    (SQUARE, box("4"), "max", 2, "proved"),
    (SQUARE, "x >= -4.01, x <= 4, y >= -4, y <= 4", "max", 2, "refuted"),
    (SQUARE, "x**2 + y**2 <= 16", "euclidean", 2, "proved"),  # the least of x + 4 on the disk is 0
    (SQUARE, "x**2 + y**2 <= 16.01", "euclidean", 2, "refuted"),
    (SQUARE, "(x - 0.5)**2 + y**2 <= 12.25", "sum", 2, "proved"),  # 0.5 + 3.5 = 4
    # 3-D: the ball of radius 5 erodes to radius 4; the cube corner a sqrt(3) <= 4 iff a <= 2.3094
    ("x**2 + y**2 + z**2 <= 25", box("2.3", 3), "euclidean", 3, "proved"),
    ("x**2 + y**2 + z**2 <= 25", box("2.31", 3), "euclidean", 3, "refuted"),
    ("x**2 + y**2 + z**2 <= 25", "x**2 + y**2 + z**2 <= 16", "euclidean", 3, "proved"),
]


@pytest.mark.parametrize("admissible, claim, norm, n, truth", CASES)
def test_a_claim_above_one_dimension_gets_its_hand_derived_verdict(admissible, claim, norm, n, truth):
    assert verdict(admissible, claim, norm, n).verdict == truth


@given(st.fractions(Fraction(1, 10), 4, max_denominator=100))
def test_a_square_claim_in_the_eroded_disk_is_proved_iff_its_corner_is_inside(a):
    """The share of the disk of radius 5 is the disk of radius 4 (euclidean, r = 1); the square
    [-a, a]^2 lies in it iff its corner does: 2 a^2 <= 16."""
    got = verdict(DISK, box(a))
    assert got.verdict == ("proved" if 2 * a * a <= 16 else "refuted")


@given(st.fractions(-2, 2, max_denominator=20), st.fractions(Fraction(1, 10), 5, max_denominator=20))
def test_a_ball_claim_in_the_eroded_disk_is_proved_iff_the_triangle_inequality_holds(cx, rho):
    """B((cx, 0), rho) lies in the disk of radius 4 around 0 iff |cx| + rho <= 4."""
    got = verdict(DISK, f"(x - {cx})**2 + y**2 <= {rho * rho}")
    assert got.verdict == ("proved" if abs(cx) + rho <= 4 else "refuted")


def test_no_rule_no_verdict():
    """An unbounded claim (no lower end for y) and a claim against an annulus's outer share (the
    ball complement is not convex) are left undecided, never guessed."""
    assert verdict(DISK, "x >= -1, x <= 1, y <= 1").verdict is None
    assert verdict("x**2 + y**2 <= 25, x**2 + y**2 >= 1", box("1")).verdict is None


@pytest.mark.parametrize("admissible, claim, norm, n, truth", [CASES[1], CASES[3], CASES[6], CASES[8], CASES[12]])
def test_checks_certificate_of_a_claim_re_verifies_and_a_flipped_verdict_is_refused(
    tmp_path, pair, admissible, claim, norm, n, truth
):
    spec = tmp_path / "claimed.yaml"
    spec.write_text(text(admissible, claim, norm, n))
    run = check_here("check", str(spec), "--certificate", str(tmp_path / "c.json"))
    assert run.returncode == (0 if truth == "proved" else 1), run.stdout + run.stderr
    outcome = recheck.recheck(tmp_path / "c.json", tmp_path, 60.0, pair, spec=spec)
    assert outcome.code == recheck.OK, outcome.findings
    certificate = json.loads((tmp_path / "c.json").read_text())
    ob = obligation(certificate, "claims.robust_region")
    ob["verdict"] = {"proved": "refuted", "refuted": "proved"}[ob["verdict"]]
    (tmp_path / "f.json").write_text(json.dumps(resign(certificate)))
    assert recheck.recheck(tmp_path / "f.json", tmp_path, 60.0, pair, spec=spec).code != recheck.OK
