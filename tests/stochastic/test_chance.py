"""The chance-constrained check end to end: spec -> check -> quantities, verdicts, witnesses.

Truth by hand (each test's docstring), with mpmath's erfc (an independent float oracle, never a
proof) where a closed form has no hand value.
"""

from __future__ import annotations

from fractions import Fraction

import mpmath
import pytest
import sympy

from cips_verify.foundation.errors import SpecError
from cips_verify.obligations import Verdict
from cips_verify.spec import load_spec_text

mpmath.mp.dps = 50

LINE = """cips: 1
name: line-brownian
space: {{coordinates: [x]}}
admissible: [x >= 0]
drift:
  combine: sum
  sources: [{{lipschitz: 1}}, {{brownian: 1}}]
risk: 0.01
timing: {{sample_period: 0.1, latency: {latency}}}
regeneration: {{reset: {{x: 10}}}}
window: 100
{claims}"""


def line(latency: str = "0.1", claims: str = "") -> str:
    return LINE.format(latency=latency, claims=claims)


def passage(mu, sigma, a, t) -> mpmath.mpf:
    """The closed form of P(sup_{s<=t} (mu s + sigma W_s) >= a), in floats: the oracle."""
    mu, sigma, a, t = (mpmath.mpf(str(v)) for v in (mu, sigma, a, t))
    z1 = (a - mu * t) / (sigma * mpmath.sqrt(t))
    z2 = (a + mu * t) / (sigma * mpmath.sqrt(t))
    return mpmath.ncdf(-z1) + mpmath.exp(2 * mu * a / sigma**2) * mpmath.ncdf(-z2)


def by_id(report, ident: str):
    return [r for r in report.results if r.id == ident]


def test_the_tightness_target(run_check) -> None:
    """A = x >= 0, reset 10, L 1, sigma 1, risk 0.01: the worst case is 10 - s + W_s, and the
    exact (1 - risk) first-passage quantile is 4.6922720... (the closed form at 4.692272 is
    0.0099999996, at 4.6922721 it is 0.010000002). tau* must be sound (at or below the
    quantile) and within 10% of it: in [4.22, 4.69227205]."""
    report = run_check(line())
    assert report.verdict is Verdict.PROVED
    tau = report.quantities.tau_star.crossing.exact
    assert sympy.Rational("4.22") <= tau <= sympy.Rational("4.69227205")
    assert passage(1, 1, 10, tau) <= mpmath.mpf("0.01")
    assert tau == sympy.Rational("4.692272")  # the 7-digit grid point just below the quantile
    horizon = by_id(report, "chance.horizon")[0]
    values = dict(horizon.witness)
    assert Fraction(values["tau_star.p_hi"]) <= Fraction(1, 100) < Fraction(values["tau_star.beyond.p_lo"])


def test_a_trigger_landing_past_the_quantile_is_refuted_with_its_probability(run_check) -> None:
    """Trigger 4.6 with L_reg 0.1 lands at 4.7 s, past the quantile 4.69227: the closed form
    there is about 0.01008 > 0.01, so the claim is refuted and the witness is that probability;
    4.59 lands at 4.69 < tau*, proved."""
    report = run_check(line(claims="claims: {trigger_time: 4.6}"))
    claim = by_id(report, "chance.claims.trigger_time")[0]
    assert claim.verdict is Verdict.REFUTED
    p = Fraction(dict(claim.witness)["p_lo"])
    assert Fraction(1, 100) < p <= Fraction(str(passage(1, 1, 10, "4.7")))
    ok = run_check(line(claims="claims: {trigger_time: 4.59}"))
    assert by_id(ok, "chance.claims.trigger_time")[0].verdict is Verdict.PROVED


def test_a_latency_past_the_horizon_is_refuted(run_check) -> None:
    """L_reg 5 > tau* 4.69: a request at the reset itself lands after the risk is spent."""
    report = run_check(line(latency="5"))
    assert by_id(report, "chance.trigger")[0].verdict is Verdict.REFUTED
    assert report.verdict is Verdict.REFUTED


def test_v2v_with_sensor_noise(run_check, specs_dir) -> None:
    """specs/v2v_platoon_brownian.yaml: gap from 20 to 3 (a = 17), mu = 8.5, sigma = 0.3,
    risk 1e-6. By hand with the Gaussian term alone (a lower bound of the probability):
    at t = 1.78, z1 = (17 - 15.13)/(0.3 sqrt 1.78) = 4.672, Q = 1.5e-6 > 1e-6, so tau* < 1.78;
    at t = 1.77 both terms give 4.8e-7 + 3e-8 < 1e-6, so tau* > 1.77 (the sure horizon 17/8.5
    = 2 s is not a chance horizon at all). The radius: B = 0.4, N = floor(100/0.3) + 2 = 335,
    and the Gaussian term Q((rho - 3.4)/(0.3 sqrt 0.4)) = 1e-6/335 needs z ~ 5.8, rho ~ 4.5;
    the deterministic part alone would give 8.5 * 0.4 = 3.4."""
    report = run_check((specs_dir / "v2v_platoon_brownian.yaml").read_text())
    assert report.verdict is Verdict.PROVED
    q = report.quantities
    assert sympy.Rational("1.77") < q.tau_star.crossing.exact < sympy.Rational("1.78")
    rho = q.radii[0]
    assert sympy.Rational("4.5") < rho < sympy.Rational("4.52")
    region = dict(by_id(report, "chance.robust_region")[0].witness)
    assert region["windows"] == "335"
    assert passage("8.5", "0.3", rho, "0.4") <= mpmath.mpf(1) / 335 * mpmath.mpf("1e-6")


def test_the_box_joins_its_faces_by_the_union_bound(run_check, specs_dir) -> None:
    """specs/box_max_norm_brownian.yaml: four faces, each 5 from the reset, drift 1 toward it
    (the dual of the max norm is the 1-norm, 1 for a coordinate face), noise scale 1. The
    union bound makes 4 F(t) <= 0.01, so tau* is sound for it (4 F(tau*) <= 0.01) and below
    the single face's own 0.01 quantile (the bound is conservative)."""
    report = run_check((specs_dir / "box_max_norm_brownian.yaml").read_text())
    assert report.verdict is Verdict.PROVED
    tau = report.quantities.tau_star.crossing.exact
    assert 4 * passage(1, 1, 5, tau) <= mpmath.mpf("0.01")
    assert passage(1, 1, 5, tau) < mpmath.mpf("0.01")
    assert 4 * passage(1, 1, 5, tau + sympy.Rational(1, 10**6)) > mpmath.mpf("0.01")


@pytest.mark.parametrize(
    "text, where",
    [
        # columns by hand on line 7, '  sources: [{lipschitz: 1}, {brownian: 1}]': '[' at 12, the
        # second source's '{' at 29, its value at 40; a third source starts at 44
        (line().replace("risk: 0.01\n", ""), (6, 3)),  # the drift mapping (its first key)
        (line().replace("{brownian: 1}", "{lipschitz: 2}"), (8, 7)),  # risk without noise
        (line().replace("combine: sum", "combine: max"), (7, 29)),  # noise under max: the brownian source
        (line().replace("{brownian: 1}]", "{brownian: 1}, {brownian: 2}]"), (7, 44)),  # two noises: the second
        (line().replace("risk: 0.01", "risk: 1"), (8, 7)),
        (line().replace("risk: 0.01", "risk: 0"), (8, 7)),
        (line().replace("{brownian: 1}", "{brownian: -1}"), (7, 40)),
    ],
)
def test_bad_stochastic_input_names_the_place(text: str, where: tuple[int, int]) -> None:
    with pytest.raises(SpecError) as raised:
        load_spec_text(text, "s.yaml")
    location = raised.value.location
    assert (location.line, location.column) == where, str(raised.value)


def test_the_uav_disk_by_doob(run_check, specs_dir) -> None:
    """specs/uav_slam_brownian.yaml: the disk of radius 1.5 from its centre, L 0.55, sigma 0.95,
    risk 0.01. Doob's bound for n = 2 is e u e^-u with u = r^2/(2t), r = (1.5 - 0.55 t)/0.95;
    e u e^-u = 0.01 at u = 7.65, i.e. 1.5 - 0.55 t = 0.95 sqrt(15.3 t): sqrt t = 0.3822,
    t = 0.146 s, so tau* lies in (0.14, 0.15). The latency 0.35 s is longer: a request at the
    reset lands at 0.35 s, where the adversary drifting straight out crosses the tangent line at
    1.5 with the 1-D law: z1 = (1.5 - 0.1925)/(0.95 sqrt 0.35) = 2.3265, Q(z1) = 0.0100, and
    phi(z1) R(z2) = 0.0266 * 0.30 = 0.008 (z2 = 3.01): 0.018 > 0.01, refuted."""
    report = run_check((specs_dir / "uav_slam_brownian.yaml").read_text())
    assert report.verdict is Verdict.REFUTED
    assert sympy.Rational("0.14") < report.quantities.tau_star.crossing.exact < sympy.Rational("0.15")
    trigger = by_id(report, "chance.trigger")[0]
    assert trigger.verdict is Verdict.REFUTED
    assert Fraction(17, 1000) < Fraction(dict(trigger.witness)["p_lo"]) < Fraction(19, 1000)
    assert report.quantities.robust_region == (sympy.Integer(-1),)  # rho 3.77 > 1.5: nothing is left


PURE = """cips: 1
name: pure
space: {{coordinates: [x]}}
admissible: [x >= 0, x <= 20]
drift:
  combine: sum
  sources: [{{brownian: 1}}]
risk: 0.01
timing: {{sample_period: 0.1, latency: 0.1, takes_effect: next_sample}}
regeneration: {{reset: {{x: {reset}}}}}
window: 100
"""


def test_pure_noise_between_two_walls(run_check) -> None:
    """No deterministic drift, walls 10 away on both sides: the union bound is
    2 * 2 Q(10/sqrt t) (the reflection principle per wall) = 0.01, Q = 0.0025, 10/sqrt t =
    2.8070, t = 12.6915 s. With next_sample the trigger is floor(tau*/0.1)*0.1 - 0.1 = 12.5 s,
    whose regeneration lands on the sample at 12.6 s."""
    report = run_check(PURE.format(reset=10))
    assert report.verdict is Verdict.PROVED
    tau = report.quantities.tau_star.crossing.exact
    assert sympy.Rational("12.691") < tau < sympy.Rational("12.692")
    assert report.quantities.trigger_time == sympy.Rational("12.5")


def test_a_reset_on_the_boundary_is_refuted(run_check) -> None:
    """Brownian noise leaves x >= 0 at once from x = 0 with probability 1 > risk."""
    report = run_check(PURE.format(reset=0))
    assert by_id(report, "chance.class")[0].verdict is Verdict.REFUTED
    assert report.verdict is Verdict.REFUTED
