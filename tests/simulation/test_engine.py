"""The engine core `requests` (Alg 2 with correction E2 applied) and the closed loop built on it."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.simulation.arith import EXACT
from cips_verify.simulation.clock import Clock
from cips_verify.simulation.engine import requests, run
from cips_verify.simulation.harness import SCENARIOS, clock_for, policies
from cips_verify.simulation.policies import ClosedLoop, SelfTriggered, heuristic

from .conftest import example, load_text, one_dim

outside = lambda x: x < 5  # noqa: E731 - a region "x >= 5" for hand-made traces


def test_requests_at_samples_outside_the_region():
    assert requests([9, 7, 4, 9, 9], lambda x: x >= 5, dt_ticks=3, latency_ticks=1) == [6]


def test_pending_flag_stops_a_request_every_tick_when_the_latency_exceeds_dt():
    # L_reg = 2.5 dt: without the pending flag samples 3, 4 and 5 would request again (E2)
    stale = [9, 9, 4, 4, 4, 4, 4, 4]
    assert requests(stale, lambda x: x >= 5, dt_ticks=2, latency_ticks=5) == [4, 10]


def test_a_completion_at_a_sample_instant_is_applied_before_that_sample_is_read():
    # latency = dt: the request at tick 0 completes at tick 2, so sample 1 is read fresh and may
    # request again; a "read, then apply" engine would still count it as pending
    assert requests([4, 4, 4], lambda x: x >= 5, dt_ticks=2, latency_ticks=2) == [0, 2, 4]


def test_zero_latency_completes_at_once():
    assert requests([4, 4], lambda x: x >= 5, dt_ticks=1, latency_ticks=0) == [0, 1]


def test_integer_ticks_keep_every_sample():
    # Alg 2 advances t <- t + dt; in doubles the third sample is at 0.8999999999999999, so its
    # test (t - t_last) >= dt against the request at 0.6 fails and the sample is skipped (E2)
    t = 0.0
    for _ in range(3):
        t += 0.3
    assert t - 0.6 < 0.3
    clock = Clock.build(Fraction(3, 10), Fraction(1, 10), Fraction(9, 10))
    assert (clock.quantum, clock.sample, clock.latency, clock.window, clock.samples) == (Fraction(1, 10), 3, 1, 9, 3)


@pytest.mark.parametrize("name", ["v2v_platoon", "v2v_alg2_as_printed", "box_max_norm", "polytope_corridor", "composition"])
@pytest.mark.parametrize("scenario", ["adversary", "worst-case", "random"])
def test_the_closed_loop_makes_exactly_the_core_decisions_on_what_it_read(name, scenario):
    setup = example(name)
    chosen = [p for p in policies(setup, Fraction(1)) if isinstance(p, ClosedLoop)]
    clock = clock_for(setup, chosen, Fraction(30))
    for policy in chosen:
        world = SCENARIOS[scenario][0](setup, clock, policy, 7, Fraction(1))
        r = run(policy, world, setup.admissible, clock, EXACT)
        ticks = np.arange(clock.samples) * clock.sample
        owners = r.starts[np.searchsorted(r.starts, ticks, side="right") - 1]
        values = world.positions(owners, ticks, EXACT)
        read = [tuple(v[i] for v in values) for i in range(len(ticks))]
        core = requests(read, lambda x, policy=policy: bool(policy.region.inside(x, EXACT)), clock.sample, clock.latency)
        assert core == r.requests.tolist()
        assert core or scenario == "random"  # the deterministic ones always drive it out


def test_with_zero_latency_and_a_reset_outside_the_region_every_sample_requests_once():
    setup = load_text(
        one_dim(
            bound="x >= 3", lipschitz=Fraction(1), dt=Fraction(1, 2), latency=Fraction(0), reset=Fraction(10), window=Fraction(5)
        )
    )
    policy = heuristic(setup.model, (setup.model.symbols[0] - 100,))  # the reset itself is outside
    clock = clock_for(setup, [policy])
    world = SCENARIOS["worst-case"][0](setup, clock, policy, 0, Fraction(1))
    r = run(policy, world, setup.admissible, clock, EXACT)
    assert r.requests.tolist() == requests([0] * clock.samples, lambda x: False, clock.sample, 0) == list(range(0, 10, 1))


def test_periodic_packets_are_pipelined_and_counted_on_the_half_open_window():
    setup = example("v2v_platoon")
    periodic = policies(setup, Fraction(1, 25))[0]
    clock = clock_for(setup, [periodic])
    r = run(periodic, SCENARIOS["worst-case"][0](setup, clock, periodic, 0, Fraction(1)), setup.admissible, clock, EXACT)
    assert r.interventions == 2500  # 25 Hz over [0, 100): 2500 packets, not the paper's 2127 (docs/case-studies.md)
    assert r.starts[1] - r.starts[0] == clock.latency  # the first packet lands after L_reg


@given(
    dt=st.sampled_from([Fraction(1, 10), Fraction(3, 10), Fraction(1, 2)]),
    latency=st.fractions(Fraction(0), Fraction(1), max_denominator=20),
    request=st.fractions(Fraction(0), Fraction(5), max_denominator=20),
    next_sample=st.booleans(),
)
def test_a_request_takes_effect_at_completion_or_at_the_first_sample_at_or_after_it(dt, latency, request, next_sample):
    """On or off the sample grid: t + L_reg, or ceil((t + L_reg)/dt)*dt with next_sample (never
    t + ceil(L_reg/dt)*dt, which is later for a request between samples)."""
    clock = Clock.build(dt, latency, Fraction(10), [request], next_sample=next_sample)
    done = request + latency
    expected = dt * -(-done // dt) if next_sample else done
    assert clock.seconds(clock.lands(clock.ticks(request))) == expected
    samples = np.arange(4) * clock.sample  # on the grid, the effective latency
    assert np.array_equal(clock.lands(samples), samples + clock.latency)


def test_the_self_triggered_regeneration_lands_at_the_last_sample_not_after_tau_star():
    # tau* = 0.2/0.5 = 0.4 s; next_sample: trigger floor(0.4/0.1)*0.1 - 0.05 = 0.35 s completes
    # at 0.4 s, a sample, and takes effect there (t + ceil(L_reg/dt)*dt would say 0.45 s > tau*)
    setup = load_text(
        one_dim(
            bound="x >= 0",
            lipschitz=Fraction(1, 2),
            dt=Fraction(1, 10),
            latency=Fraction(1, 20),
            reset=Fraction(1, 5),
            window=Fraction(2),
            next_sample=True,
        )
    )
    opened = [p for p in policies(setup, Fraction(1)) if isinstance(p, SelfTriggered)]
    clock = clock_for(setup, opened)
    r = run(opened[0], SCENARIOS["worst-case"][0](setup, clock, opened[0], 0, Fraction(1)), setup.admissible, clock, EXACT)
    assert [clock.seconds(t) for t in r.requests[:2]] == [Fraction(7, 20), Fraction(15, 20)]
    assert [clock.seconds(t) for t in r.starts[:3]] == [0, Fraction(2, 5), Fraction(4, 5)]
    assert r.safety.violations == 0 and r.safety.clearance == 0
