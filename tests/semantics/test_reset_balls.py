"""Horizons from a reset set that is a ball of the norm: the worst reset is exact.

For the ball S = B(c', rho) of the space's quadratic norm the worst reset against each shape
is a closed form (L = 1, dt = L_reg = 0.1, so r = 0.2 and tau* is a distance):
  - A = B(0, 2) (x^2 + y^2 <= 4), S = B(0, 1/2): the farthest reset is at 1/2 from the centre,
    tau* = 2 - 1/2 = 3/2; the robust region B(0, 1.8) is left at 1.8 - 1/2 = 1.3 s, so tau_dt
    is the first sample after it, 1.4 s; the trigger tau* - L_reg = 7/5 s, on the grid;
  - A = (x - 1)^2 + y^2 <= 25, S = B((-2, 0), 1): |c - c'| = 3, tau* = 5 - 3 - 1 = 1;
  - A = {x + 2y <= 6}, S = B((1, 1), 1/2): the least slack over S is 6 - 3 - |(1, 2)|/2 =
    3 - sqrt(5)/2, and the face moves at |(1, 2)|_* = sqrt(5): tau* = 3/sqrt(5) - 1/2;
  - A = {x^2 + y^2 >= 1}, S = B((3, 0), 1): the nearest reset is at 3 - 1 = 2 from the
    centre, tau* = 2 - 1 = 1;
  - the weighted norm |v| = sqrt(4 v_x^2 + v_y^2), A = 4x^2 + y^2 <= 4 (its ball of radius 2),
    S = 4x^2 + y^2 <= 1/4 (radius 1/2): tau* = 2 - 1/2 = 3/2, as in the first case.
A trigger claim 1e-9 past tau* - L_reg is refuted with a (reset, drift) pair re-checked
exactly; the sound one is proved.
"""

from __future__ import annotations

import pytest
import sympy

from cips_verify.obligations import Verdict

SQRT5 = sympy.sqrt(5)
TIMING = dict(coordinates=["x", "y"], lipschitz=1, sample_period="0.1", latency="0.1")
CASES = {
    "ball in ball": (["x**2 + y**2 <= 4"], ["x**2 + y**2 <= 1/4"], "euclidean", sympy.Rational(3, 2)),
    "off centre": (["(x - 1)**2 + y**2 <= 25"], ["(x + 2)**2 + y**2 <= 1"], "euclidean", sympy.Integer(1)),
    "halfspace": (["x + 2*y <= 6"], ["(x - 1)**2 + (y - 1)**2 <= 1/4"], "euclidean", 3 / SQRT5 - sympy.Rational(1, 2)),
    "complement": (["x**2 + y**2 >= 1"], ["(x - 3)**2 + y**2 <= 1"], "euclidean", sympy.Integer(1)),
    "weighted": (["4*x**2 + y**2 <= 4"], ["4*x**2 + y**2 <= 1/4"], {"weighted": [[4, 0], [0, 1]]}, sympy.Rational(3, 2)),
}


@pytest.mark.parametrize("case", list(CASES))
def test_ball_reset_set_horizons(case, run_check, spec_text, exact):
    admissible, reset, norm, tau = CASES[case]
    report = run_check(spec_text(**TIMING, norm=norm, admissible=admissible, reset=reset), timeout_s=60)
    q = report.quantities
    assert exact.eq(q.tau_star.crossing.exact, tau)
    assert exact.eq(q.trigger_time, tau - sympy.Rational(1, 10))
    found = {r.id: r.verdict for r in report.results}
    for key in ("horizon.continuous", "horizon.sampled", "horizon.trigger", "regeneration.axiom"):
        assert found[key] is Verdict.PROVED, (key, [r.summary for r in report.results if r.id == key])


def test_ball_in_ball_numbers(run_check, spec_text):
    """The issue's case in full: tau* 3/2, tau_dt 7/5 (robust exit 13/10), trigger 7/5."""
    admissible, reset, norm, _ = CASES["ball in ball"]
    q = run_check(spec_text(**TIMING, norm=norm, admissible=admissible, reset=reset)).quantities
    assert q.tau_star.crossing.exact == sympy.Rational(3, 2)
    assert q.tau_robust.crossing.exact == sympy.Rational(13, 10)
    assert q.tau_dt == sympy.Rational(7, 5)
    assert q.trigger_time == q.trigger_sample == sympy.Rational(7, 5)


@pytest.mark.parametrize("claim, verdict", [("1.4", Verdict.PROVED), ("1.400000001", Verdict.REFUTED)])
def test_ball_in_ball_trigger_claims(claim, verdict, run_check, spec_text):
    """A request at 1.4 s lands at 1.5 s = tau*: the farthest reset (1/2 from the centre) has
    drifted at most 1.5, so |x| <= 2 still. 1e-9 later it lands after tau*: the reset (1/2, 0)
    drifting along +x by 1.500000001 reaches 2.000000001 > 2. The refutation's pair is
    re-checked here against the spec's own text."""
    admissible, reset, norm, _ = CASES["ball in ball"]
    report = run_check(
        spec_text(**TIMING, norm=norm, admissible=admissible, reset=reset, claims={"trigger_time": claim}), timeout_s=60
    )
    result = next(r for r in report.results if r.id == "claims.trigger_time")
    assert result.verdict is verdict, result.summary
    if verdict is Verdict.REFUTED:
        values = {k: sympy.Rational(v) for k, v in result.witness}
        x, y, ux, uy = values["c!x"], values["c!y"], values["u_x"], values["u_y"]
        assert x**2 + y**2 <= sympy.Rational(1, 4)
        assert ux**2 + uy**2 <= (sympy.Rational(claim) + sympy.Rational(1, 10)) ** 2
        assert (x + ux) ** 2 + (y + uy) ** 2 > 4
