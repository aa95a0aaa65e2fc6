"""The kernel's decision of a claimed 1-D robust region (`claims.decide`): inside every share
is proved, outside refuted at the end that sticks out, and a share that is not one halfspace (a
ball's, quadratic) is not read from its linear terms: there the claim is not decided at all."""

from __future__ import annotations

from fractions import Fraction

from hypothesis import given
from hypothesis import strategies as st

from cips_kernel import recheck
from cips_kernel.reader import read
from cips_kernel.statements import derive

from .conftest import check_here

SPEC = """cips: 1
name: interval
space: {{coordinates: [x]}}
admissible: [{admissible}]
drift: {{lipschitz: 2}}
timing: {{sample_period: 0.1, latency: 0.1}}
regeneration: {{reset: {{x: 1}}}}
window: 10
claims: {{robust_region: [{claim}]}}
"""
R = Fraction(2) * Fraction(2, 10)  # r = L (dt + L_reg) = 0.4: the share of [-5, 5] is [-4.6, 4.6]
end = st.fractions(-6, 6, max_denominator=20)


def decision(admissible: str, claim: str):
    return derive(read(SPEC.format(admissible=admissible, claim=claim)), {}).decisions["claims.robust_region"]


@given(end, end)
def test_a_claimed_interval_is_proved_exactly_when_it_lies_in_the_share(a, b):
    lo, hi = min(a, b), max(a, b)
    got = decision("x <= 5, x >= -5", f"x >= {lo}, x <= {hi}")
    inside = lo >= -5 + R and hi <= 5 - R
    assert got.verdict == ("proved" if inside else "refuted")
    if hi > 5 - R:  # the first constraint's share, x <= 5 - r, is the one named
        assert f"x = {hi} is claimed" in got.reason and "[-oo, 23/5]" in got.reason
    elif lo < -5 + R:
        assert f"x = {lo} is claimed" in got.reason and "[-23/5, oo]" in got.reason


def test_an_unbounded_claim_is_refuted_at_its_finite_end_or_past_the_share():
    unbounded = decision("x <= 5, x >= -5", "x <= 4")
    assert unbounded.verdict == "refuted" and "x = -oo is claimed" in unbounded.reason
    assert "x = 47/10 is claimed" in decision("x <= 5", "x <= 4.7").reason


def test_a_ball_share_is_not_read_as_an_interval():
    """x^2 <= 25 erodes to x^2 <= 21.16, a quadratic with no linear term: reading only its linear
    terms would find no bound and prove 'x <= 100', which is false (x = 100 is outside A)."""
    got = decision("x**2 <= 25", "x <= 100")
    assert got.verdict is None and "halfspace shares only" in got.reason


def test_a_one_sided_claim_is_refuted_by_a_sample_outside_a_and_its_certificate_re_verifies(tmp_path, pair):
    """By hand: A = [-10, 10], r = 0.2; the claim x <= 9.8 forgets the lower face, so x = -11 is
    in it and already outside A. The witness is filed under the query with delta pinned to the
    blind time: it was shortened to delta = 0, failed its own query, and recheck failed the true
    certificate; the text said "with drift at the full bound" for a drift of 0."""
    spec = tmp_path / "one_sided.yaml"
    spec.write_text(SPEC.format(admissible="x <= 10, x >= -10", claim="x <= 9.8").replace("lipschitz: 2", "lipschitz: 1"))
    run = check_here("check", str(spec), "--certificate", str(tmp_path / "c.json"))
    assert run.returncode == 1, run.stdout + run.stderr
    assert "is inside 'x <= 9.8' but outside A ('x >= -10' fails)" in run.stdout
    assert "full bound" not in run.stdout.split("claims.robust_region")[1].split("\n  ")[1]
    outcome = recheck.recheck(tmp_path / "c.json", tmp_path, 60.0, pair, spec=spec)
    assert outcome.code == recheck.OK, outcome.findings
