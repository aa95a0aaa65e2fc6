"""Claimed robust regions above 1-D, decided by exact rules instead of the escape query.

Every truth below is derived by hand. The 3-D ball: A = |x| <= 5 (euclidean), L = 2,
dt = L_reg = 1/4, so r = w(1/2) = 1 and A (-) r = |x| <= 4. A claim C lies in it iff every point
of C is within 4 of 0: a ball |x - c| <= rho iff |c| + rho <= 4 (the farthest point of C is
|c| + rho away), a box iff its farthest corner is. Refuted claims must come with a sample of C
and a drift of norm at most r that leaves A, checked exactly: the test reads the witness back
and checks it again itself.
"""

from __future__ import annotations

import pytest
import sympy
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from cips_verify.obligations import Verdict

BALL = """cips: 1
name: ball3-claim
space: {{coordinates: [x, y, z]}}
admissible: [x**2 + y**2 + z**2 <= 25]
drift: {{lipschitz: 2}}
timing: {{sample_period: 0.25, latency: 0.25}}
regeneration: {{reset: {{x: 0, y: 0, z: 0}}}}
window: 10
claims: {{robust_region: [{claim}]}}
"""

PEANUT = """cips: 1
name: peanut-claim
space: {{coordinates: [x, y]}}
admissible: ["((x - 1)**2 + y**2)*((x + 1)**2 + y**2) <= 1.21"]
drift: {{lipschitz: 0.4}}
timing: {{sample_period: 0.1, latency: 0.15}}
regeneration: {{reset: {{x: 1, y: 0}}}}
window: 60
sos: {{degree: 4, box: {{x: [-1.5, 1.5], y: [-0.6, 0.6]}}}}
claims: {{robust_region: [{claim}]}}
"""


def claim_result(run_check, text: str):
    report = run_check(text, timeout_s=10.0)
    return next(r for r in report.results if r.id == "claims.robust_region")


def witness_escapes(result, admissible, radius) -> tuple[bool, list]:
    """The refutation's own numbers (the sample x, the drift u, delta, in that order), checked
    here in rationals: |u| <= r (euclidean) and x + u outside A; the sample is returned for the
    caller to place in the claim."""
    values = [sympy.Rational(v) for _, v in result.witness]
    n = (len(values) - 1) // 2
    x, u = values[:n], values[n : 2 * n]
    symbols = sorted(admissible.free_symbols, key=lambda s: "xyz".index(s.name))
    y = dict(zip(symbols, (a + b for a, b in zip(x, u))))
    return bool(sum(v * v for v in u) <= radius**2 and admissible.subs(y) < 0), x


def test_the_3d_ball_claim_of_radius_4_is_proved_exactly(run_check):
    # |0| + 4 = 4 <= 4: the claim is A (-) r itself; today's escape query timed out at 10 s
    result = claim_result(run_check, BALL.format(claim="x**2 + y**2 + z**2 <= 16"))
    assert result.verdict is Verdict.PROVED, result.summary
    assert all(not s.engine.startswith("z3") for s in result.sent)  # exact rules, no solver


def test_a_3d_ball_claim_a_little_too_large_is_refuted_with_a_checked_drift(run_check):
    # sqrt(16.5) = 4.062 > 4: some sample of C is within 1 of the sphere |x| = 5
    result = claim_result(run_check, BALL.format(claim="x**2 + y**2 + z**2 <= 16.5"))
    assert result.verdict is Verdict.REFUTED, result.summary
    x, y, z = sympy.symbols("x y z")
    ok, sample = witness_escapes(result, 25 - x**2 - y**2 - z**2, 1)
    assert ok and sum(v * v for v in sample) <= sympy.Rational(33, 2)


@pytest.mark.parametrize(
    "top, verdict",
    [
        ("2.4", Verdict.PROVED),  # corner 2^2 + 2^2 + 2.4^2 = 13.76 <= 16
        ("2.9", Verdict.REFUTED),  # corner 4 + 4 + 8.41 = 16.41 > 16
    ],
)
def test_a_3d_box_claim_is_decided_by_its_farthest_corner(run_check, top, verdict):
    claim = f"x >= -2, x <= 2, y >= -2, y <= 2, z >= -{top}, z <= {top}"
    result = claim_result(run_check, BALL.format(claim=claim))
    assert result.verdict is verdict, result.summary
    if verdict is Verdict.REFUTED:
        x, y, z = sympy.symbols("x y z")
        ok, sample = witness_escapes(result, 25 - x**2 - y**2 - z**2, 1)
        assert ok and all(abs(v) <= b for v, b in zip(sample, (2, 2, sympy.Rational(top))))


HALFPLANE = """cips: 1
name: halfplane-claim
space: {{coordinates: [x, y]}}
admissible: [x + y <= {c}]
drift: {{lipschitz: 2}}
timing: {{sample_period: 0.25, latency: 0.25}}
regeneration: {{reset: {{x: 0, y: 0}}}}
window: 10
claims: {{robust_region: [x**2 + y**2 <= 1]}}
"""


@pytest.mark.parametrize(
    "c, verdict",
    [
        ("3", Verdict.PROVED),  # max of x + y on the unit disk is sqrt 2, and sqrt 2 + r sqrt 2 = 2.83 <= 3
        ("2.8", Verdict.REFUTED),  # 2 sqrt 2 = 2.828 > 2.8: the sample near (0.707, 0.707), drift along (1, 1)
    ],
)
def test_a_disk_claim_against_a_halfplane_uses_the_least_value_on_the_face(run_check, c, verdict):
    # r = 1 and the dual norm of (1, 1) is sqrt 2: the share is x + y <= c - sqrt 2
    result = claim_result(run_check, HALFPLANE.format(c=c))
    assert result.verdict is verdict, result.summary
    if verdict is Verdict.REFUTED:
        x, y = sympy.symbols("x y")
        ok, sample = witness_escapes(result, sympy.Rational(c) - x - y, 1)
        assert ok and sum(v * v for v in sample) <= 1


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(c=st.integers(-20, 20), rho=st.integers(1, 45))
def test_ball_claims_along_an_axis_are_never_misjudged(run_check, c, rho):
    """C = |x - (c/10, 0, 0)| <= rho/10 lies in |x| <= 4 iff |c| + rho <= 40 (tenths)."""
    claim = f"(x - {c}/10)**2 + y**2 + z**2 <= {rho * rho}/100"
    result = claim_result(run_check, BALL.format(claim=claim))
    truth = abs(c) + rho <= 40
    assert result.verdict is (Verdict.PROVED if truth else Verdict.REFUTED), (claim, result.summary)


def test_a_box_at_the_peanut_reset_is_proved_inside_the_sos_inner_set(run_check):
    """Every point of [0.9, 1.1] x [-0.05, 0.05] is within sqrt(0.1^2 + 0.05^2) < 0.112 of the
    beacon (1, 0), so a drift of r = w(0.25) = 0.1 keeps it within 0.212 of (1, 0) and within
    2.212 of (-1, 0): the range product is at most 0.212 * 2.212 = 0.469 <= 1.1, inside A (the
    constraint is (d1 d2)^2 <= 1.21). The SOS inner set holds that box with room to spare (the
    reset's own certified distance to its boundary is about 0.34), so a perturbed SDP answer
    decides the same."""
    result = claim_result(run_check, PEANUT.format(claim="x >= 0.9, x <= 1.1, y >= -0.05, y <= 0.05"))
    assert result.verdict is Verdict.PROVED, result.summary
    assert "SOS inner set" in result.summary


def test_the_waist_box_is_refuted_exactly(run_check):
    """Not a question about the SOS inner set: (0, 0.25) is in the claim, and u = (0, 0.1)
    (|u| = r) reaches (0, 0.35), where both ranges are sqrt(1 + 0.1225) and their product
    1.1225 > 1.1. The witness is checked here again in rationals."""
    result = claim_result(run_check, PEANUT.format(claim="x >= -0.05, x <= 0.05, y >= -0.25, y <= 0.25"))
    assert result.verdict is Verdict.REFUTED, result.summary
    x, y = sympy.symbols("x y")
    g = sympy.Rational(121, 100) - ((x - 1) ** 2 + y**2) * ((x + 1) ** 2 + y**2)
    ok, (px, py) = witness_escapes(result, g, sympy.Rational(1, 10))
    assert ok and abs(px) <= sympy.Rational(1, 20) and abs(py) <= sympy.Rational(1, 4)


def test_no_candidate_drift_means_no_refutation_either(run_check):
    """A claim that is sound but not inside the SOS inner set is never refuted: the exact search
    finds no escape from it (there is none). [0.9, 1.1] x [-0.05, 0.05] widened to y in
    [-0.1, 0.1]: within 0.142 of (1, 0), drift 0.1: 0.242 * 2.242 = 0.543 <= 1.1, sound."""
    result = claim_result(run_check, PEANUT.format(claim="x >= 0.9, x <= 1.1, y >= -0.1, y <= 0.1"))
    assert result.verdict in (Verdict.PROVED, Verdict.UNKNOWN), result.summary


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(a=st.integers(1, 30), b=st.integers(1, 30), c=st.integers(1, 30))
@example(a=20, b=20, c=28)  # 1584 <= 1600, a corner 0.126 inside the sphere of radius 4
@example(a=20, b=20, c=29)  # 1641 > 1600
def test_box_claims_are_never_misjudged(run_check, a, b, c):
    """The box [-a, a] x [-b, b] x [-c, c] (tenths) lies in |x| <= 4 iff its farthest corner
    does: a^2 + b^2 + c^2 <= 1600 (hundredths)."""
    claim = f"x >= -{a}/10, x <= {a}/10, y >= -{b}/10, y <= {b}/10, z >= -{c}/10, z <= {c}/10"
    result = claim_result(run_check, BALL.format(claim=claim))
    truth = a * a + b * b + c * c <= 1600
    assert result.verdict is (Verdict.PROVED if truth else Verdict.REFUTED), (claim, result.summary)


def test_when_the_solver_does_not_answer_the_exact_search_refutes():
    """The 3-D claim of radius sqrt(16.5) > 4 (see above) with a solver that answers no escape
    query: the float search's sample and drift, checked exactly, still refute it; with nothing
    found it would be unknown, never proved."""
    from cips_verify.backends.base import Answer
    from cips_verify.backends.z3_backend import Z3Backend
    from cips_verify.pipeline import check
    from cips_verify.spec import load_spec_text

    class Silent(Z3Backend):
        def solve(self, query, timeout_s):
            if query.name.startswith("admissible[0]") and "u_x" in {s.name for s in query.variables}:
                return Answer("unknown", 0.0, "", "none", (), "timeout")
            return super().solve(query, timeout_s)

    backend = Silent()
    try:
        report = check(load_spec_text(BALL.format(claim="x**2 + y**2 + z**2 <= 16.5"), "<ball>"), backend, 10.0)
    finally:
        backend.close()
    result = next(r for r in report.results if r.id == "claims.robust_region")
    assert result.verdict is Verdict.REFUTED, result.summary
    x, y, z = sympy.symbols("x y z")
    ok, sample = witness_escapes(result, 25 - x**2 - y**2 - z**2, 1)
    assert ok and sum(v * v for v in sample) <= sympy.Rational(33, 2)
    assert result.sent and result.sent[-1].engine == "exact witness (rational arithmetic)"
