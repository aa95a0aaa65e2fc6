"""`simulate --monte-carlo`: the sampler against closed-form laws, the worst case against the
package's exact law, and the command line.

Every rate is asserted with a Clopper-Pearson interval, never against a count: the seed makes
each draw deterministic on one numpy version, and a correct sampler fails a 99.9% interval with
probability 1e-3 whatever numpy's stream is, so a new numpy breaks one of these tests only by
that chance. The truths are computed here from the closed forms (scipy's normal distribution),
not from cips_verify.stochastic, except where the test is that the worst case built from a spec
meets the package's own law.
"""

from __future__ import annotations

import dataclasses
import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from scipy.stats import binom, norm

from cips_verify.cli.simulate import main
from cips_verify.model import build
from cips_verify.simulation import binomial, chance, chance_case
from cips_verify.simulation.binomial import Rate
from cips_verify.simulation.bridge import Faces
from cips_verify.simulation.monte_carlo import Loop, Worst, closed_loop, open_loop
from cips_verify.spec import load_spec, load_spec_text
from cips_verify.stochastic.envelope import Boundary, Point

from .conftest import SPECS

PATHS = 20_000
SURE = 0.999  # the tests' confidence: see the module docstring


def passage(mu: float, sigma: float, a: float, t: float) -> float:
    """P(sup_{s<=t} (mu s + sigma B_s) >= a) = Phi((mu t - a)/(sigma sqrt t))
    + e^(2 mu a / sigma^2) Phi((-a - mu t)/(sigma sqrt t)): Girsanov's change of drift and the
    reflection principle (proofs/chance_pathwise.md, Lemma 2)."""
    s = sigma * math.sqrt(t)
    return norm.cdf((mu * t - a) / s) + math.exp(2 * mu * a / sigma**2) * norm.cdf((-a - mu * t) / s)


def line(a: float, mu: float, sigma: float, upward: bool = False) -> Worst:
    """1-D: the face x >= 0 from x = a, drifting down at mu (or, `upward`, the face -x + a >= 0
    from 0, drifting up), so the face's value is a - mu s - sigma B_s either way."""
    if upward:
        return Worst(np.zeros(1), np.array([mu]), sigma, Faces(np.array([[-1.0]]), np.array([a]), np.ones(1)), None, 0)
    return Worst(np.array([a]), np.array([-mu]), sigma, Faces(np.array([[1.0]]), np.zeros(1), np.ones(1)), None, 0)


def rate(exits) -> Rate:
    return Rate(exits.leaves, exits.paths, SURE)


@pytest.mark.parametrize(
    "mu, sigma, a, t, steps, upward, truth",
    [
        # Phi(0) + e^2 Phi(-2) = 0.5 + 7.38906 * 0.0227501 = 0.66810
        (1.0, 1.0, 1.0, 1.0, 4, False, 0.66810),
        # Phi(-0.25) + e^0.75 Phi(-1.25) = 0.401294 + 2.117000 * 0.105650 = 0.624956
        (0.5, 2.0, 3.0, 4.0, 8, True, 0.624956),
        # Phi(-3) + e^8 Phi(-5) = 0.0013499 + 2980.96 * 2.8665e-7 = 0.0022044: a rare exit, about 44 of 2e4
        (1.0, 1.0, 4.0, 1.0, 16, False, 0.0022044),
    ],
)
def test_a_halfspace_exit_rate_agrees_with_the_first_passage_law(mu, sigma, a, t, steps, upward, truth):
    """With the bridge the grid may be coarse (4 steps): the indicator is exact for a halfspace."""
    assert passage(mu, sigma, a, t) == pytest.approx(truth, rel=1e-4)  # the hand figures above
    found = rate(open_loop(line(a, mu, sigma, upward), t, steps, PATHS, np.random.default_rng(1)))
    assert found.contains(truth, truth), (found.value, found.interval, truth)


@pytest.mark.parametrize(
    "a, sigma, t, truth",
    [
        (1.6448536, 1.0, 1.0, 0.1),  # a = z_0.05: 2 * 0.05, the pointwise tube's level crossed twice as often
        (2.0, 0.5, 9.0, 0.182422),  # 2 Q(2 / 1.5) = 2 * 0.0912112
    ],
)
def test_zero_drift_is_the_reflection_principle(a, sigma, t, truth):
    """P(sup_{s<=t} sigma B_s >= a) = 2 P(sigma B_t >= a) = 2 Q(a / (sigma sqrt t))."""
    assert 2 * norm.sf(a / (sigma * math.sqrt(t))) == pytest.approx(truth, rel=1e-5)
    found = rate(open_loop(line(a, 0.0, sigma), t, 10, PATHS, np.random.default_rng(2)))
    assert found.contains(truth, truth), (found.value, found.interval)


def test_without_the_bridge_a_coarse_grid_is_biased_toward_safe():
    """Zero drift, a = 1, sigma = 1, t = 1: P = 2 Q(1) = 0.317311. Reading only the 4 grid
    points misses the excursions between them: by the Broadie-Glasserman shift the grid sees
    about 2 Q(1 + 0.5826 sqrt(1/4)) = 0.197, far below. The bridge's draw restores the law."""
    truth = 2 * norm.sf(1.0)
    worst = line(1.0, 0.0, 1.0)
    corrected = rate(open_loop(worst, 1.0, 4, PATHS, np.random.default_rng(3)))
    plain = rate(open_loop(worst, 1.0, 4, PATHS, np.random.default_rng(3), bridged=False))
    assert corrected.contains(truth, truth)
    assert plain.interval[1] < truth and not plain.contains(truth, truth)


@given(st.floats(0.1, 10), st.floats(0, 10), st.floats(0.1, 5), st.integers(1, 50), st.booleans())
def test_without_noise_a_path_leaves_exactly_when_its_drift_reaches_the_face(a, mu, t, steps, upward):
    """sigma = 1e-9: the path is a - mu s to within 1e-8, so it leaves by t iff mu t >= a (kept
    clear of the tie), at any grid; the bridge adds exp(-2ab/(sigma^2 h)) = 0 between points
    strictly inside."""
    assume(abs(mu * t - a) > 1e-3)
    exits = open_loop(line(a, mu, 1e-9, upward), t, steps, 50, np.random.default_rng(0))
    assert exits.leaves == exits.reference == (50 if mu * t > a else 0)


def test_a_seed_makes_the_draw_reproducible_and_another_seed_differs():
    worst = line(1.0, 0.0, 1.0)
    runs = [open_loop(worst, 1.0, 4, 5000, np.random.default_rng(s)) for s in (7, 7, 8)]
    assert runs[0] == runs[1] and runs[0] != runs[2]


def test_the_closed_loop_ends_each_life_at_its_regeneration():
    """The V2V worst case with almost no noise: gap 20 - 8.5 s, samples every 0.3 s, effect
    0.1 s after a request (grid h = 0.1: 3 steps a sample, 1 of delay). With rho = 2 the first
    sample below 5 is at 1.8 s (gap 4.7), the effect at 1.9 s (3.85 > 3): no life leaves A.
    With rho = 0.5 the first sample below 3.5 is at 2.1 s, gap 2.15: outside A, every life
    leaves. With a window of 1.5 s no sample before it is outside either region: all cut."""
    worst = Worst(np.array([20.0]), np.array([-8.5]), 1e-6, Faces(np.array([[1.0]]), np.array([-3.0]), np.ones(1)), None, 0)
    rng = np.random.default_rng(0)
    steps = (0.1, 0.1, 0.1)
    assert closed_loop(worst, Loop(2.0, steps, 1, 1000), 500, rng).leaves == 0
    assert closed_loop(worst, Loop(0.5, steps, 1, 1000), 500, rng).leaves == 500
    cut = closed_loop(worst, Loop(0.5, steps, 1, 15), 500, rng)
    assert cut.unended == 500 and cut.leaves == 0


@pytest.mark.parametrize(
    "dt, delay, window, fine, period, landing, end",
    [
        # 0.1 s after a sample the effect lands: the period is cut there; 333 periods are 99.9 s, and
        # one more step of 0.1 s ends at 100 s
        ("3/10", "1/10", "100", 1, ("1/10", "1/5"), 1, 667),
        # a latency without a small common divisor with dt is still two pieces
        ("3/10", "1234567/10000000", "3/10", 1, ("1234567/10000000", "1765433/10000000"), 1, 2),
        # next_sample: the effect lands on a sample, 0.3 s after the request
        ("3/10", "3/10", "1", 1, ("3/10",), 1, 3),
        # a ball's grid, 16 steps a period: 0.35 s is 3 periods of 0.1 s and 8 steps of 0.05/8
        ("1/10", "7/20", "1", 16, ("1/160",) * 16, 56, 160),
    ],
)
def test_the_engine_grid_lands_every_sample_and_effect_on_a_step(dt, delay, window, fine, period, landing, end):
    loop = chance.engine_grid(Fraction(dt), Fraction(delay), Fraction(window), 0.0, fine)
    assert loop.period == tuple(float(Fraction(h)) for h in period)
    assert (loop.delay, loop.window) == (landing, end)


def case(name: str) -> chance_case.Case:
    return chance_case.case(build(load_spec(SPECS / f"{name}.yaml")))


def test_the_v2v_open_and_closed_loops_are_within_the_risk_and_the_law_agrees():
    """specs/v2v_platoon_brownian.yaml: the open loop's effect lands at tau* = 1.775861 s, where
    the exact P(leave A) <= 1e-6: at 2e4 paths about 0.02 exits are expected, so a rate shown
    above the risk (its lower bound above 1e-6: one exit already is) would contradict the proof.
    The reference face is 'gap >= 3', and the worst case must meet its exact law where it is 1e-2."""
    c = case("v2v_platoon_brownian")
    opened = chance.check_open(c, PATHS, 64, np.random.default_rng(4), SURE)
    assert opened.rate.lower <= float(c.chance.risk) and opened.agrees
    closed = chance.check_closed(c, PATHS, np.random.default_rng(5), SURE)
    assert closed is not None and closed.rate.lower <= float(c.chance.risk)
    [law] = chance.check_law(c, PATHS, 64, np.random.default_rng(6), SURE)  # one face: its law is the bound
    assert law.agrees, law.against


def test_a_trigger_later_than_the_proof_allows_is_caught():
    """The V2V case with its tau* moved to the time where the exact law is 1e-2 (a wrong proof):
    the open loop's effect lands there, about 200 of 2e4 lives leave A, and a rate whose lower
    bound is far above 1e-6 is shown above the risk: the run disagrees and the report says so."""
    c = case("v2v_platoon_brownian")
    t, p = chance_case.measurable_time(c.reference)
    wrong = dataclasses.replace(c, chance=dataclasses.replace(c.chance, horizon=Boundary(Point(t, p), None)))
    opened = chance.check_open(wrong, PATHS, 16, np.random.default_rng(13), SURE)
    assert not opened.agrees and opened.rate.lower > 1e-3 and "SHOWN ABOVE" in opened.against
    report = chance.MonteCarlo(wrong, PATHS, 13, 16, (opened,))
    assert chance.render(report).splitlines()[-1].startswith("  verdict: NOT consistent with the proof")


def test_a_run_that_disagrees_exits_1_with_one_line(monkeypatch, capsys):
    """The command's exit follows the report: a finding that disagrees (here a forged one, one
    exit in 10 with the lower bound far above the risk) is exit 1 and one line on stderr."""
    forged = chance.Finding("open loop", "forged", Rate(1, 10, 0.95), "SHOWN ABOVE", False, "leave A")
    monkeypatch.setattr(chance, "check_open", lambda *args: forged)
    assert main([str(SPECS / "v2v_platoon_brownian.yaml"), "--monte-carlo", "--paths", "200", "--steps", "4"]) == 1
    captured = capsys.readouterr()
    assert captured.err.startswith("cips-verify simulate: the Monte Carlo runs are not consistent with the chance proof")
    assert len(captured.err.splitlines()) == 1 and "another --seed" in captured.err
    assert "verdict: NOT consistent with the proof" in captured.out


def test_a_diagonal_face_under_the_max_norm_is_driven_at_by_the_dual_point():
    """A = {x + y <= 4} under the max norm, L = 1, sigma = 1, reset 0: the adversary's fastest
    direction is u = (1, 1) (|u|_max = 1, k.u = |k|_1 = 2), so the face's value is
    4 - 2 s - sqrt(2) B_s and crossing it is F(2, sqrt 2, 4, t). A euclidean unit (1, 1)/sqrt 2
    would move it at sqrt 2 only, and the rate would fall short of the exact law."""
    spec = load_spec_text(
        "\n".join(
            [
                "cips: 1",
                "name: diagonal",
                "summary: a diagonal face under the max norm",
                "space: {coordinates: [x, y], norm: max}",
                "admissible: ['x + y <= 4']",
                "drift: {combine: sum, sources: [{lipschitz: 1}, {brownian: 1}]}",
                "risk: 0.01",
                "timing: {sample_period: 0.1, latency: 0.1}",
                "regeneration: {reset: {x: 0, y: 0}}",
                "window: 100",
                "",
            ]
        ),
        "<monte-carlo-test>",
    )
    c = chance_case.case(build(spec))
    assert list(c.worst.velocity) == [1.0, 1.0]
    t, p = chance_case.measurable_time(c.reference)
    assert float(p.hi) == pytest.approx(passage(2.0, math.sqrt(2), 4.0, float(t)), rel=1e-6)
    [law] = chance.check_law(c, PATHS, 16, np.random.default_rng(7), SURE)
    assert law.agrees, law.against


def test_the_box_under_the_max_norm_meets_its_binding_face_law():
    """specs/box_max_norm_brownian.yaml: four faces at 5 from the reset, each F(1, 1, 5, t);
    the adversary drives at one of them, and that face's crossings meet the exact law. The
    same lives' exits from the box are at least that face's (pathwise) and not shown above the
    union bound the proof uses, 4 F(1, 1, 5, t) <= 0.04."""
    c = case("box_max_norm_brownian")
    law, bound = chance.check_law(c, PATHS, 16, np.random.default_rng(8), SURE)
    assert law.agrees, law.against
    assert bound.name == "proved bound" and "P(leave A) <= 0.04 (the union bound over the 4" in bound.setting
    assert bound.agrees and bound.rate.k >= law.rate.k


def test_the_ball_confirms_the_refuted_trigger_and_meets_its_tangent_law():
    """specs/uav_slam_brownian.yaml: tau* = 0.146 s is shorter than the 0.35 s latency, so the
    open loop's earliest effect is at 0.35 s, where the tangent face alone is crossed with the
    exact P = F(0.55, 0.95, 1.5, 0.35) >= 0.018 > risk 0.01 (`check` refutes the trigger);
    leaving that halfspace leaves the disk, so the rate is at least that, and 2e4 paths show it
    above the risk. The tangent face's crossings meet its exact law, and the disk's exits are not
    shown above Doob's bound."""
    c = case("uav_slam_brownian")
    assert passage(0.55, 0.95, 1.5, 0.35) > 0.018
    opened = chance.check_open(c, PATHS, 32, np.random.default_rng(9), SURE)
    assert opened.rate.lower > float(c.chance.risk) and opened.agrees
    law, bound = chance.check_law(c, PATHS, 32, np.random.default_rng(10), SURE)
    assert law.agrees and bound.agrees and "Doob" in bound.setting, (law.against, bound.against)


def test_a_disk_with_the_reset_inside_its_region_runs_the_closed_loop_and_leaves_with_its_tangent():
    """A disk of radius 3 (euclidean), L = 1, sigma = 0.2, reset at distance 1 from the centre,
    dt = 0.1, latency 0.05: `check` proves it and the reset lies in A (-) rho, so the closed loop
    runs, on 16 steps a period with the effect landing half way (0.05 s). Leaving the tangent
    halfspace leaves the disk, so pathwise every path that crosses the reference face leaves A:
    leaves >= reference in every run, whatever the draw."""
    spec = load_spec_text(
        "\n".join(
            [
                "cips: 1",
                "name: disk",
                "summary: a disk with noise",
                "space: {coordinates: [y, z], norm: euclidean}",
                "admissible: ['y**2 + z**2 <= 9']",
                "drift: {combine: sum, sources: [{lipschitz: 1}, {brownian: 0.2}]}",
                "risk: 0.01",
                "timing: {sample_period: 0.1, latency: 0.05}",
                "regeneration: {reset: {y: 1, z: 0}}",
                "window: 100",
                "",
            ]
        ),
        "<monte-carlo-test>",
    )
    c = chance_case.case(build(spec))
    assert list(c.worst.velocity) == [1.0, 0.0]  # radially out through the reset
    closed = chance.check_closed(c, 5000, np.random.default_rng(11), SURE)
    assert closed is not None and closed.agrees
    t, _ = chance_case.measurable_time(c.reference)
    exits = open_loop(c.worst, float(t), 16, 5000, np.random.default_rng(12))
    assert exits.leaves >= exits.reference > 0


@given(st.integers(1, 10**6), st.sampled_from([0.9, 0.95, 0.999]))
def test_no_event_in_n_bounds_the_rate_by_one_minus_the_nth_root(n, confidence):
    """k = 0: P(Bin(n, p) = 0) = (1 - p)^n = 1 - c at p = 1 - (1 - c)^(1/n), the exact upper bound."""
    assert binomial.upper(0, n, confidence) == pytest.approx(1 - (1 - confidence) ** (1 / n), rel=1e-6)
    assert binomial.lower(0, n, confidence) == 0


@given(st.integers(1, 10**5).flatmap(lambda n: st.tuples(st.just(n), st.integers(1, n - 1) if n > 1 else st.just(0))))
def test_the_bounds_are_where_the_binomial_tails_are_the_confidence(case_):
    """By definition the upper bound p_u has P(Bin(n, p_u) <= k) = 1 - c and the lower bound p_l
    has P(Bin(n, p_l) >= k) = 1 - c; read with scipy's binomial, not the beta quantiles used."""
    n, k = case_
    c = 0.95
    hi, lo = binomial.upper(k, n, c), binomial.lower(k, n, c)
    assert binom.cdf(k, n, hi) == pytest.approx(1 - c, abs=1e-6)
    if k > 0:
        assert binom.sf(k - 1, n, lo) == pytest.approx(1 - c, abs=1e-6)
    assert lo <= k / n <= hi


def test_a_deterministic_spec_is_refused_with_exit_3(capsys):
    assert main([str(SPECS / "v2v_platoon.yaml"), "--monte-carlo"]) == 3
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and "has none (no 'brownian' drift source" in err and "Traceback" not in err


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--window", "3"], "not --window"),
        (["--format", "json"], "not --format"),  # the engine's table formats: not silently text
        (["--paths", "0"], "--paths 0: give at least 1"),
        (["--plot", "figure.pdf"], "ending in .png or .svg"),
    ],
)
def test_bad_monte_carlo_options_are_one_line_and_exit_3(capsys, argv, message):
    assert main([str(SPECS / "v2v_platoon_brownian.yaml"), "--monte-carlo", *argv]) == 3
    err = capsys.readouterr().err
    assert message in err and len(err.splitlines()) == 1


@pytest.mark.parametrize("extra", [["--monte-carlo"], ["--scenario", "random", "--mode", "float", "--window", "5"]])
def test_a_negative_seed_is_a_usage_error_not_an_internal_one(capsys, extra):
    """numpy's generators refuse a negative seed with a ValueError, which would be exit 4."""
    spec = "v2v_platoon_brownian.yaml" if extra == ["--monte-carlo"] else "v2v_platoon.yaml"
    with pytest.raises(SystemExit) as exit_:
        main([str(SPECS / spec), *extra, "--seed", "-1"])
    assert exit_.value.code == 3 and "a seed is a non-negative integer" in capsys.readouterr().err


def test_monte_carlo_options_without_it_are_refused_not_ignored(capsys):
    assert main([str(SPECS / "v2v_platoon.yaml"), "--paths", "10"]) == 3
    assert "--paths: an option of --monte-carlo, which was not given" in capsys.readouterr().err


def test_the_command_prints_the_three_checks_and_exits_0(capsys):
    assert main([str(SPECS / "v2v_platoon_brownian.yaml"), "--monte-carlo", "--paths", "2000", "--steps", "8"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[2] == "  open loop:    request at the trigger 1.675861 s, effect at 1.775861 s <= tau* = 1.775861 s"
    assert out[4].startswith("  closed loop:  request at the first sample outside A (-) rho, rho = 4.5080689")
    assert out[6].startswith("  exact law:    lives of ") and "P(cross gap >= 3) = 0.0099" in out[6]
    assert out[-1] == "  verdict: consistent with the proof"


@pytest.mark.slow
def test_the_figure_is_written_in_the_format_its_suffix_names(tmp_path, capsys):
    for name in ("mc.svg", "mc.png"):
        assert (
            main(
                [
                    str(SPECS / "v2v_platoon_brownian.yaml"),
                    "--monte-carlo",
                    "--paths",
                    "500",
                    "--steps",
                    "8",
                    "--plot",
                    str(tmp_path / name),
                ]
            )
            == 0
        )
    assert (tmp_path / "mc.svg").read_text(encoding="utf-8").lstrip().startswith("<?xml")
    assert (tmp_path / "mc.png").read_bytes()[:4] == b"\x89PNG"
