"""`synthesize --for latency | dt` on the V2V spec, against a hand derivation."""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import pytest

from cips_verify.pipeline import check
from cips_verify.backends.z3_backend import Z3Backend
from cips_verify.spec import load_spec
from cips_verify.cli import synthesize as cli
from cips_verify.synthesize.search import simplest

ROOT = Path(__file__).resolve().parents[2]
V2V = str(ROOT / "specs" / "v2v_platoon.yaml")


def _run(capsys, *args: str) -> tuple[int, dict]:
    code = cli.main([V2V, "--format", "json", *args])
    return code, json.loads(capsys.readouterr().out)


@pytest.mark.slow
def test_v2v_latency(capsys, tmp_path):
    """By hand (gap >= 3, L = 8.5, dt = 0.3, reset 20, on completion; tau* = 17/8.5 = 2 s):
    - claims.trigger_time 1.9 takes effect at 1.9 + L_reg <= tau* = 2 iff L_reg <= 0.1;
    - claims.robust_region gap >= 6.4 is sound iff 6.4 >= 3 + 8.5 (0.3 + L_reg) iff L_reg <= 0.1;
    - the others hold there (tau_dt = 1.8 >= L_reg, the reset 20 > 6.4).
    Every larger latency breaks both claims, so the proving set is [0, 1/10], the supremum 1/10
    attained (the extreme). The written spec differs from the original in that one scalar only
    (its comments kept), and proves."""
    out_spec = tmp_path / "v2v_latency.yaml"
    code, out = _run(capsys, "--for", "latency", "-o", str(out_spec))
    assert code == 0 and out["method"] == "piecewise" and out["attained"] and out["supremum"]["exact"] == "1/10"
    assert [(i["lo"]["exact"], i["hi"]["exact"], i["lo_closed"], i["hi_closed"]) for i in out["proving_set"]] == [
        ("0", "1/10", True, True)
    ]
    assert out["written"]["verdict"] == "proved"
    before, after = Path(V2V).read_text().splitlines(), out_spec.read_text().splitlines()
    changed = [(a, b) for a, b in zip(before, after) if a != b]
    assert len(before) == len(after) and changed == [
        (
            "  latency: 0.1            # s, from request to the packet taking effect",
            "  latency: 1/10            # s, from request to the packet taking effect",
        )
    ]
    backend = Z3Backend()
    try:
        assert check(load_spec(str(out_spec)), backend, 10).verdict.value == "proved"
    finally:
        backend.close()


def test_v2v_sample_period(capsys):
    """By hand: claims.robust_region gap >= 6.4 is sound iff 6.4 >= 3 + 8.5 (dt + 0.1) iff
    dt <= 0.3; the trigger claim (1.9 + 0.1 <= 2) does not depend on dt on completion; tau_dt =
    dt floor(1.9/dt) > 1.9 - dt >= 0.1 for dt <= 0.3. So the proving set is (0, 3/10], its
    supremum attained; the piece just above, decided by check, is refuted."""
    code, out = _run(capsys, "--for", "dt")
    assert code == 0 and out["method"] == "piecewise" and out["attained"] and out["supremum"]["exact"] == "3/10"
    assert [(i["lo"]["exact"], i["hi"]["exact"], i["lo_closed"], i["hi_closed"]) for i in out["proving_set"]] == [
        ("0", "3/10", False, True)
    ]
    above = [p for p in out["pieces"] if p["piece"].startswith("(3/10,")]
    assert len(above) == 1 and above[0]["verdict"] == "refuted"


@pytest.mark.parametrize(
    "lo, hi, want",
    [
        (Fraction(299, 1000), Fraction(301, 1000), Fraction(3, 10)),
        (Fraction(1, 3), Fraction(1, 3), Fraction(1, 3)),
        (Fraction(7, 5), Fraction(3, 2), Fraction(3, 2)),
    ],
)
def test_simplest_rational_in_a_bracket(lo, hi, want):
    assert simplest(lo, hi) == want and lo <= simplest(lo, hi) <= hi


@pytest.mark.slow
def test_v2v_threshold_and_sweep(capsys):
    """By hand: the claimed region gap >= t is sound iff t >= 3 + 8.5 (0.3 + 0.1) = 6.4, so the
    proving set is [32/5, inf), the infimum attained. The sweep's rows go up from
    it; on completion the trigger time is tau* - L_reg = 1.9 s whatever the threshold, and the
    open-loop count over 100 s is floor((100 - 1.9) / 2) + 1 = 50."""
    code, out = _run(capsys, "--for", "threshold", "--sweep", "2")
    assert code == 0 and out["infimum"]["exact"] == "32/5" and out["attained"]
    assert [(i["lo"]["exact"], i["hi"], i["lo_closed"]) for i in out["proving_set"]] == [("32/5", None, True)]
    rows = out["sweep"]
    assert [Fraction(r["value"]["exact"]) for r in rows] == [Fraction(32, 5), Fraction(48, 5)]
    assert all(
        r["verdict"] == "proved" and Fraction(r["trigger_time"]["exact"]) == Fraction(19, 10) and r["requests"] == 50
        for r in rows
    )


def test_lipschitz_suggestion_names_the_specs_drift(capsys):
    """--for lipschitz on uav_slam (drift max(0.55*h, 0.95*sqrt(h))) is bad input, exit 3, and the
    message names that modulus and says why it has no Lipschitz constant (its sqrt part has
    slope 0.95/(2 sqrt(h)), unbounded at 0), not another spec's number (V2V's 8.5)."""
    code = cli.main([str(ROOT / "specs" / "uav_slam.yaml"), "--for", "lipschitz"])
    text = capsys.readouterr().err
    assert code == 3 and "max(0.55*h, 0.95*sqrt(h))" in text and "8.5" not in text and "unbounded slope" in text


def test_written_keeps_comments_and_quotes():
    """Only the scalar changes: a quoted value stays quoted, a comment after it stays, a flow
    list keeps its brackets."""
    text = "timing:\n  sample_period: '0.3'   # s\n  latency: 0.1\nclaims: {robust_region: [x >= 2], trigger_time: 1}\n"
    assert cli.written(text, "dt", Fraction(1, 4)) == text.replace("'0.3'", "'1/4'")
    assert cli.written(text, "threshold", Fraction(3, 2)) == text.replace("x >= 2]", "x >= 3/2]")
    flipped = text.replace("x >= 2", "'2 <= x'")
    assert cli.written(flipped, "threshold", Fraction(3, 2)) == flipped.replace("'2 <= x'", "'x >= 3/2'")
