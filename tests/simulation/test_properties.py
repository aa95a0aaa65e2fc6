"""Property tests: what the theory promises, checked on runs of the engine.

- the canonical policy never leaves A, under the adversary, the worst case and random
  Lipschitz traces, for every spec that `check` proves (small random 1-D specs, and the
  example specs);
- the published L*dt region is caught leaving A on specs/v2v_platoon.yaml (correction E1);
- the float engine agrees with the exact one (it re-decides ties exactly), and doubles alone
  agree with it wherever no reading is near a tie;
- correction E11 in the engine's terms. Under a scenario whose evolution after every reset is the
  same (the worst case x0 + w(s) u), the canonical engine requests first at tau_dt (derive's
  first sample at which the worst case can have left the robust region) and then every
  tau_R = dt * (floor((L_eff + tau_robust) / dt) + 1) (derive's min_inter_request: the latency
  rounded up to the sample grid plus the samples after the landing until the first outside
  the robust region). Requests are counted on [0, T), so the count is the minimal count of E11,
  max(0, ceil((T - tau_dt) / tau_R)). The self-triggered policy has t_1 = the trigger time,
  tau* - L_reg, and tau_R = tau* (each regeneration lands exactly at tau*); under
  `takes_effect: next_sample` t_1 = floor(tau*/dt)*dt - L_reg and tau_R = floor(tau*/dt)*dt (a
  request between samples takes effect at the first sample at or after its completion).
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from cips_verify.pipeline import check
from cips_verify.obligations import Verdict
from cips_verify.simulation.arith import EXACT, FLOAT, Arith
from cips_verify.simulation.harness import simulate
from cips_verify.simulation.policies import canonical, published, self_triggered
from cips_verify.spec import load_spec_text

from .conftest import SPECS, example, load_text, one_dim

F = Fraction
RUN = settings(deadline=None, max_examples=12, derandomize=True, database=None, suppress_health_check=[HealthCheck.too_slow])


@st.composite
def small_specs(draw: st.DrawFn) -> dict:
    """1-D specs whose reset lies strictly inside the robust region (so check can prove them)."""
    lipschitz = draw(st.fractions(F(1, 2), F(10), max_denominator=4))
    dt = draw(st.sampled_from([F(1, 10), F(1, 5), F(3, 10), F(1, 2)]))
    latency = draw(st.sampled_from([F(0), F(1, 20), F(1, 10), F(1, 5), F(2, 5)]))
    next_sample = draw(st.booleans())
    effective = dt * math.ceil(latency / dt) if next_sample else latency
    radius = lipschitz * (dt + effective)
    margin = radius + draw(st.fractions(F(1, 10), F(20), max_denominator=10))
    edge = draw(st.fractions(F(-5), F(5), max_denominator=4))
    upper = draw(st.booleans())
    reset = edge - margin if upper else edge + margin
    return dict(
        bound=f"x {'<=' if upper else '>='} {edge}",
        lipschitz=lipschitz,
        dt=dt,
        latency=latency,
        reset=reset,
        window=draw(st.sampled_from([F(10), F(25)])),
        next_sample=next_sample,
    )


def _proved(z3, text: str) -> bool:
    return check(load_spec_text(text, "<simulate-test>"), z3, 10.0).verdict is Verdict.PROVED


@pytest.mark.slow
@RUN
@given(small_specs(), st.integers(0, 2**16))
def test_the_canonical_policy_never_leaves_a_for_specs_check_proves(z3, params, seed):
    text = one_dim(**params)
    assume(_proved(z3, text))
    setup = load_text(text)
    policy = canonical(setup.model, setup.quantities)
    for scenario in ("adversary", "worst-case", "random"):
        run = simulate(setup, [policy], scenario, EXACT, seed=seed)[0]
        assert run.safety.violations == 0, (scenario, run.safety)
        assert run.safety.clearance >= 0
    tight = simulate(setup, [policy], "adversary", EXACT)[0]
    assert tight.interventions == 0 or tight.safety.clearance == 0  # E1 is tight in 1-D


@pytest.mark.parametrize(
    "name",
    [
        "v2v_platoon",
        *(
            pytest.param(name, marks=pytest.mark.slow)
            for name in ("v2v_alg2_as_printed", "box_max_norm", "polytope_corridor", "disk_obstacle", "composition", "uav_slam")
        ),
    ],
)
def test_the_canonical_policy_never_leaves_a_on_the_proved_example_specs(z3, name):
    # a generous budget: the obstacle's erosion takes seconds, and longer on a loaded machine
    assert check(load_spec_text((SPECS / f"{name}.yaml").read_text(), name), z3, 60.0).verdict is Verdict.PROVED
    setup = example(name)
    policy = canonical(setup.model, setup.quantities)
    window = F(20) if name == "uav_slam" else F(60)
    runs = [
        simulate(setup, [policy], s, EXACT, seed=seed, window=window)[0]
        for s, seed in [("adversary", 0), ("worst-case", 0), ("random", 1), ("random", 2)]
    ]
    assert all(r.safety.violations == 0 for r in runs)
    assert runs[0].interventions > 0


def test_the_published_region_is_caught_leaving_a_on_the_v2v_spec():
    setup = example("v2v_platoon")
    run = simulate(setup, [published(setup.model)], "adversary", EXACT)[0]
    assert run.safety.violations == run.interventions == 47  # every life ends 0.85 m inside the car ahead
    assert run.safety.depth == F(17, 20)  # 5.55 - 8.5 * (0.3 + 0.1) = 2.15 = 3 - 0.85 (correction E1)


PURE = Arith(exact=False, tie_band=0.0)  # doubles alone: no tie is re-decided


@pytest.mark.slow
@RUN
@given(
    st.sampled_from(["v2v_platoon", "box_max_norm", "disk_obstacle", "polytope_corridor", "composition"]), st.integers(0, 2**16)
)
def test_float_agrees_with_exact_and_doubles_alone_agree_away_from_ties(name, seed):
    setup = example(name)
    policies = [canonical(setup.model, setup.quantities), published(setup.model)]
    exact = simulate(setup, policies, "random", EXACT, seed=seed, window=F(40))
    fast = simulate(setup, policies, "random", FLOAT, seed=seed, window=F(40))
    pure = simulate(setup, policies, "random", PURE, seed=seed, window=F(40))
    for e, f, p in zip(exact, fast, pure):
        assert np.array_equal(e.requests, f.requests)
        assert e.safety.violations == f.safety.violations
        assert float(e.safety.clearance) == pytest.approx(f.safety.clearance, abs=1e-9)
        if f.ties.near == 0:  # no reading within the tie band: doubles alone decide the same
            assert np.array_equal(e.requests, p.requests) and e.safety.violations == p.safety.violations


def test_doubles_alone_differ_at_exact_ties_and_float_mode_says_where():
    setup = example("box_max_norm")  # the worst case reaches 0.99 = 1 - 0.2 * 0.05 exactly at a sample
    policy = published(setup.model)
    exact, fast, pure = (simulate(setup, [policy], "worst-case", a, window=F(60))[0] for a in (EXACT, FLOAT, PURE))
    assert np.array_equal(exact.requests, fast.requests)
    assert fast.ties.differing  # doubles alone would decide these readings otherwise
    assert not np.array_equal(exact.requests, pure.requests) or exact.safety.violations != pure.safety.violations


def _e11(window: Fraction, first, period) -> int:
    return max(0, math.ceil((window - first) / period))


@RUN
@given(small_specs())
def test_counts_are_the_minimal_counts_of_errata_e11_in_the_engine_terms(params):
    setup = load_text(one_dim(**params))
    q, model = setup.quantities, setup.model
    tau_dt, tau_r = F(str(q.tau_dt)), F(str(q.min_inter_request))
    assert tau_r == model.sample_period * (
        math.floor((model.effective_latency + q.tau_robust.crossing.exact) / model.sample_period) + 1
    )
    closed, opened = simulate(setup, [canonical(model, q), self_triggered(model, q)], "worst-case", EXACT)
    window = F(str(model.window))
    seconds = [F(int(t)) * closed.clock.quantum for t in closed.requests]
    if seconds:
        assert seconds[0] == tau_dt
        assert {b - a for a, b in zip(seconds, seconds[1:])} <= {tau_r}
    assert closed.interventions == _e11(window, tau_dt, tau_r)
    tau_star, dt, latency = F(str(q.tau_star.crossing.exact)), F(str(model.sample_period)), F(str(model.latency))
    lands = dt * math.floor(tau_star / dt) if params["next_sample"] else tau_star  # the latest effect by tau*
    assert F(str(q.trigger_time)) == lands - latency
    assert opened.interventions == _e11(window, lands - latency, lands)
    if opened.interventions:  # the worst case touches the boundary exactly when it lands at tau*
        assert (opened.safety.clearance == 0) == (lands == tau_star)


def test_e11_holds_for_the_uav_envelope_with_its_sqrt_modulus():
    setup = example("uav_slam")  # tau_dt = 0.9 s, tau_R = 1.2 s; tau* = 900/361 s
    closed, opened = simulate(
        setup, [canonical(setup.model, setup.quantities), self_triggered(setup.model, setup.quantities)], "trajectory", FLOAT
    )
    assert closed.interventions == _e11(F(100), F(9, 10), F(6, 5)) == 83
    assert opened.interventions == _e11(F(100), F(15473, 7220), F(900, 361)) == 40  # the 40 wake-ups of docs/case-studies.md
