"""The kernel re-derives a noisy spec's chance quantities (cips_kernel/envelopes.py) with its own
rational tail bounds, and refuses every stated number that is not check's grid point.

The truth, by hand, for LINE (x >= 0, reset x = 10, L = 1, sigma = 1, risk 0.01, dt 0.5, L_reg
0.25, window 20): along the one face the worst case is 10 - s - B_s, which leaves A by t with
the first-passage probability of Brownian motion with drift,
    P(t) = Q((10 - t)/sqrt t) + e^20 Q((10 + t)/sqrt t),
and P(t) = 0.01 at t = 4.69227208... (mpmath below, an independent reference), so tau* on the
eight-digit grid is 4.692272 s; the trigger is tau* - L_reg = 4.442272 s. A blind window is
dt + L_reg = 0.75 s, N = floor(20/0.5) + 2 = 42 windows, so rho is the least radius with
P_0.75(rho) <= 0.01/42, 3.8962684 (check's search; the kernel holds it to its tests).
"""

from __future__ import annotations

import copy
import json
from fractions import Fraction

import mpmath
import pytest

from cips_kernel import format as fmt
from cips_kernel import recheck
from cips_kernel.envelopes import point

from .conftest import check_here, load, obligation, resign

LINE = """cips: 1
name: line-noise
space: {coordinates: [x], norm: euclidean}
admissible: ['x >= 0']
drift: {combine: sum, sources: [{lipschitz: 1}, {brownian: 1}]}
risk: 0.01
timing: {sample_period: 0.5, latency: 0.25}
regeneration: {reset: {x: 10}}
window: 20
claims: {trigger_time: 4.4, robust_region: ['x >= 6']}
"""


def _quantile() -> mpmath.mpf:
    q = lambda z: mpmath.ncdf(-z)  # noqa: E731
    p = lambda t: q((10 - t) / mpmath.sqrt(t)) + mpmath.exp(20) * q((10 + t) / mpmath.sqrt(t)) - mpmath.mpf("0.01")  # noqa: E731
    with mpmath.workdps(40):
        return mpmath.findroot(p, 4.69)


def _certificate(where, text: str) -> dict:
    (where / "s.yaml").write_text(text)
    run = check_here("check", str(where / "s.yaml"), "--certificate", str(where / "c.json"))
    assert run.returncode in (0, 1, 2), run.stdout + run.stderr
    return json.loads((where / "c.json").read_text())


@pytest.fixture(scope="module")
def line(tmp_path_factory):
    where = tmp_path_factory.mktemp("line")
    return where, _certificate(where, LINE)


def _outcome(pair, where, certificate: dict) -> recheck.RecheckReport:
    (where / "f.json").write_text(fmt.dumps(resign(copy.deepcopy(certificate))))
    return recheck.recheck(where / "f.json", where, 30.0, pair, spec=where / "s.yaml")


def _refusals(outcome: recheck.RecheckReport) -> dict[str, str]:
    assert outcome.code == recheck.REFUTED, outcome.findings
    return {f.where: f.message for f in outcome.findings if f.code == recheck.REFUTED}


def test_the_genuine_certificate_re_verifies_at_the_hand_derived_numbers(pair, line):
    where, certificate = line
    q = certificate["body"]["quantities"]
    assert abs(Fraction(q["tau_star"]["exact"]) - Fraction(str(_quantile()))) < Fraction(1, 10**6)
    assert Fraction(q["tau_star"]["exact"]) == Fraction("4.692272")
    assert Fraction(q["trigger_time"]["exact"]) == Fraction("4.442272")
    outcome = _outcome(pair, where, certificate)
    assert outcome.code == recheck.OK, outcome.findings
    assert not [f for f in outcome.findings if f.code != recheck.OK]


FORGED = {  # quantity edited -> the statement the kernel refuses, and a word of its reason
    "tau* one grid step up": (lambda q: q["tau_star"].update(exact="4.6922721"), "quantities.tau_star", "not sound"),
    "tau* lowered by 2e-6": (lambda q: q["tau_star"].update(exact="4.69227"), "quantities.tau_star", "not tight"),
    "tau* off the grid": (lambda q: q["tau_star"].update(exact="4.692272000001"), "quantities.tau_star", "grid"),
    "rho one grid step down": (
        lambda q: q["erosion_radii"][0].update(exact="3.8962683"),
        "quantities.erosion_radii",
        "not sound",
    ),
    "rho widened by 3e-6": (lambda q: q["erosion_radii"][0].update(exact="3.8962714"), "quantities.erosion_radii", "not tight"),
    "tau_dt a sample later": (lambda q: q["tau_dt"].update(exact="3"), "quantities.tau_dt", "sample after"),
    "trigger moved": (lambda q: q["trigger_time"].update(exact="4.5"), "quantities.trigger_time", "138821/31250"),
    "binding renamed": (lambda q: q["tau_star"].update(binding="x >= 1"), "quantities.tau_star.binding", "x >= 0"),
}


@pytest.mark.parametrize("name", sorted(FORGED))
def test_a_forged_chance_quantity_is_refused(pair, line, name):
    where, certificate = line
    forged = copy.deepcopy(certificate)
    edit, at, word = FORGED[name]
    edit(forged["body"]["quantities"])
    refused = _refusals(_outcome(pair, where, forged))
    assert at in refused and word in refused[at], refused


def test_a_flipped_chance_verdict_is_refused(pair, line):
    """The claim 'x >= 6' has margin 6 > rho: proved by both; recorded as refuted it is refused."""
    where, certificate = line
    forged = copy.deepcopy(certificate)
    obligation(forged, "chance.claims.robust_region")["verdict"] = "refuted"
    assert "chance.claims.robust_region" in _refusals(_outcome(pair, where, forged))


@pytest.mark.parametrize(
    "claims, verdicts",
    [
        # the request at 4.5 s takes effect at 4.75 s > tau*, where P(4.75) = 0.0109 > 0.01 (exact law)
        ("{trigger_time: 4.5}", {"chance.claims.trigger_time": "refuted"}),
        # x = -1 is a point of the claim outside A: the noise leaves at once
        ("{robust_region: ['x >= -1']}", {"chance.claims.robust_region": "refuted"}),
        # x <= 12 and x >= 5: bounded, margin 5 on the face; P_0.75(5) is far below 0.01/42
        ("{robust_region: ['x >= 5', 'x <= 12']}", {"chance.claims.robust_region": "proved"}),
    ],
)
def test_claims_under_noise_re_verify_with_check_s_verdict(pair, tmp_path, claims, verdicts):
    text = LINE.replace("claims: {trigger_time: 4.4, robust_region: ['x >= 6']}", f"claims: {claims}")
    certificate = _certificate(tmp_path, text)
    for oid, verdict in verdicts.items():
        assert obligation(certificate, oid)["verdict"] == verdict
    outcome = _outcome(pair, tmp_path, certificate)
    assert outcome.code == recheck.OK, outcome.findings


def test_a_reset_inside_the_robust_band_has_no_axiom(pair, tmp_path):
    """Reset x = 3.5 < rho = 3.8962684: check leaves chance.axiom unknown (its union bound is only
    sufficient); the kernel finds the margin at most rho exactly, so a certificate recording it
    proved is refused."""
    text = LINE.replace("reset: {x: 10}", "reset: {x: 3.5}").replace(
        "claims: {trigger_time: 4.4, robust_region: ['x >= 6']}\n", ""
    )
    certificate = _certificate(tmp_path, text)
    assert obligation(certificate, "chance.axiom")["verdict"] == "unknown"
    assert _outcome(pair, tmp_path, certificate).code != recheck.REFUTED
    forged = copy.deepcopy(certificate)
    obligation(forged, "chance.axiom")["verdict"] = "proved"
    assert "chance.axiom" in _refusals(_outcome(pair, tmp_path, forged))


@pytest.mark.parametrize("name", ["v2v_platoon_brownian.json", "box_max_norm_brownian.json", "uav_slam_brownian.json"])
def test_the_committed_noisy_certificates_re_verify_and_a_lowered_horizon_is_refused(pair, tmp_path, name):
    """The 1-D exact law, a max-norm box (the union bound over four faces) and the UAV disk
    (Doob's tail): each re-verifies; tau* lowered by a tenth is refused as not tight."""
    from .conftest import ROOT

    certificate = load(name)
    path = ROOT / "certificates" / name
    assert recheck.recheck(path, ROOT, 30.0, pair).code == recheck.OK
    forged = copy.deepcopy(certificate)
    tau = Fraction(forged["body"]["quantities"]["tau_star"]["exact"])
    forged["body"]["quantities"]["tau_star"]["exact"] = str(Fraction(round(tau * 9 / 10 * 10**5), 10**5))
    (tmp_path / "forged.json").write_text(fmt.dumps(resign(forged)))
    refused = _refusals(recheck.recheck(tmp_path / "forged.json", ROOT, 30.0, pair))
    assert "not tight" in refused["quantities.tau_star"]


def test_point_holds_the_three_tests_by_hand():
    """A growing bound t/10 at budget 1/2: the limit is 5. 5 passes;
    5.0000001 is not sound; 4.99999 is not tight (4.99999 + 2e-6 still passes); 5 + 1e-9 is off
    the grid; a radius (falling bound 1/x at budget 1/4: limit 4) likewise."""
    grows = lambda t: t / 10  # noqa: E731
    assert point(Fraction(5), "t", grows, Fraction(1, 2), True) is None
    assert "not sound" in point(Fraction("5.0000001"), "t", grows, Fraction(1, 2), True)
    assert "not tight" in point(Fraction("4.99999"), "t", grows, Fraction(1, 2), True)
    assert "grid" in point(Fraction(5) + Fraction(1, 10**9), "t", grows, Fraction(1, 2), True)
    falls = lambda r: 1 / r  # noqa: E731
    assert point(Fraction(4), "r", falls, Fraction(1, 4), False) is None
    assert "not sound" in point(Fraction("3.9999999"), "r", falls, Fraction(1, 4), False)
    assert "not tight" in point(Fraction("4.00001"), "r", falls, Fraction(1, 4), False)


NOISY = {  # spec body after `cips: 1` and a name; each check's certificate must re-verify
    # a diagonal face under the euclidean norm: |k|_* = |k|_2 = sqrt 2, an irrational shift
    "diagonal-euclidean": (
        "space: {coordinates: [x, y], norm: euclidean}\nadmissible: ['x + y >= 0', 'x <= 4']\nregeneration: {reset: {x: 1, y: 1}}"
    ),
    # the same faces under the sum norm (|k|_* = max |k_i| = 1) and the max norm (sum |k_i| = 2)
    "diagonal-sum": "space: {coordinates: [x, y], norm: sum}\nadmissible: ['x + y >= 0', 'x <= 4']\n"
    "regeneration: {reset: {x: 1, y: 1}}",
    "diagonal-max": "space: {coordinates: [x, y], norm: max}\nadmissible: ['x + y >= 0', 'x <= 4']\n"
    "regeneration: {reset: {x: 1, y: 1}}",
    # a 3-D ball off its centre: margin 2 - sqrt(1/4 + 1/4) = 2 - sqrt(1/2), irrational
    "ball-3d": "space: {coordinates: [x, y, z], norm: euclidean}\nadmissible: ['x**2 + y**2 + z**2 <= 4']\n"
    "regeneration: {reset: {x: 0.5, y: 0.5, z: 0}}",
}


@pytest.mark.parametrize("name", sorted(NOISY))
def test_noisy_specs_of_every_decided_shape_re_verify(pair, tmp_path, name):
    text = (
        f"cips: 1\nname: {name}\n{NOISY[name]}\ndrift: {{combine: sum, sources: [{{lipschitz: 0.5}}, "
        "{brownian: 0.2}]}\nrisk: 0.001\ntiming: {sample_period: 0.1, latency: 0.2, takes_effect: next_sample}\n"
        "window: 10\n"
    )
    certificate = _certificate(tmp_path, text)
    assert obligation(certificate, "chance.horizon")["verdict"] == "proved"
    outcome = _outcome(pair, tmp_path, certificate)
    assert outcome.code == recheck.OK, outcome.findings
