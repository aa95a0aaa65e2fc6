"""`synthesize --for latency | dt` on the V2V spec, against a hand derivation."""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import pytest

from cips_verify.cli.main import main as cli
from cips_verify.synthesize.search import simplest

ROOT = Path(__file__).resolve().parents[2]
V2V = str(ROOT / "specs" / "v2v_platoon.yaml")


def _run(capsys, *args: str) -> tuple[int, dict]:
    code = cli.main(["synthesize", V2V, "--format", "json", *args])
    return code, json.loads(capsys.readouterr().out)


@pytest.mark.slow
def test_v2v_latency(capsys, tmp_path):
    """By hand (gap >= 3, L = 8.5, dt = 0.3, reset 20, on completion; tau* = 17/8.5 = 2 s):
    - claims.trigger_time 1.9 takes effect at 1.9 + L_reg <= tau* = 2 iff L_reg <= 0.1;
    - claims.robust_region gap >= 6.4 is sound iff 6.4 >= 3 + 8.5 (0.3 + L_reg) iff L_reg <= 0.1;
    - the others hold there (tau_dt = 1.8 >= L_reg, the reset 20 > 6.4).
    So the largest latency is exactly 1/10, and 1/10 + 1e-9 breaks both claims."""
    out_spec = tmp_path / "v2v_latency.yaml"
    code, out = _run(capsys, "--for", "latency", "-o", str(out_spec))
    assert code == 0 and Fraction(out["exact"]) == Fraction(1, 10) and out["proved"] == "proved"
    lo, hi = (Fraction(end["exact"]) for end in out["bracket"])
    assert lo <= Fraction(1, 10) < hi and hi - lo <= Fraction(1, 10**12)
    assert Fraction(out["past"]["value"]["exact"]) == Fraction(1, 10) + Fraction(1, 10**9)
    assert out["past"]["verdict"] == "refuted"
    assert {o["id"] for o in out["past"]["obligations"]} == {"claims.robust_region", "claims.trigger_time"}
    assert out["written"]["verdict"] == "proved"
    assert cli.main(["check", str(out_spec)]) == 0


@pytest.mark.slow
def test_v2v_sample_period(capsys):
    """By hand: claims.robust_region gap >= 6.4 is sound iff 6.4 >= 3 + 8.5 (dt + 0.1) iff
    dt <= 0.3; the trigger claim (1.9 + 0.1 <= 2) does not depend on dt on completion; at
    dt = 0.3 tau_dt = 1.8 >= 0.1. So the largest dt is exactly 3/10, and 3/10 + 1e-9 is refuted
    by claims.robust_region."""
    code, out = _run(capsys, "--for", "dt")
    assert code == 0 and Fraction(out["exact"]) == Fraction(3, 10)
    assert out["past"]["verdict"] == "refuted"
    assert [o["id"] for o in out["past"]["obligations"]] == ["claims.robust_region"]


@pytest.mark.parametrize("lo, hi, want", [(Fraction(299, 1000), Fraction(301, 1000), Fraction(3, 10)),
                                          (Fraction(1, 3), Fraction(1, 3), Fraction(1, 3)),
                                          (Fraction(7, 5), Fraction(3, 2), Fraction(3, 2))])
def test_simplest_rational_in_a_bracket(lo, hi, want):
    assert simplest(lo, hi) == want and lo <= simplest(lo, hi) <= hi


@pytest.mark.slow
def test_v2v_threshold_and_sweep(capsys):
    """By hand: the claimed region gap >= t is sound iff t >= 3 + 8.5 (0.3 + 0.1) = 6.4, so the
    smallest threshold is exactly 32/5 and 32/5 - 1e-9 is refuted. The sweep's rows go up from
    it; on completion the trigger time is tau* - L_reg = 1.9 s whatever the threshold, and the
    open-loop count over 100 s is floor((100 - 1.9) / 2) + 1 = 50."""
    code, out = _run(capsys, "--for", "threshold", "--sweep", "2")
    assert code == 0 and Fraction(out["exact"]) == Fraction(32, 5)
    assert Fraction(out["past"]["value"]["exact"]) == Fraction(32, 5) - Fraction(1, 10**9)
    assert [o["id"] for o in out["past"]["obligations"]] == ["claims.robust_region"]
    rows = out["sweep"]
    assert [Fraction(r["value"]["exact"]) for r in rows] == [Fraction(32, 5), Fraction(48, 5)]
    assert all(r["verdict"] == "proved" and Fraction(r["trigger_time"]["exact"]) == Fraction(19, 10)
               and r["requests"] == 50 for r in rows)
