"""The scenarios do what their docstrings say, exactly."""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from cips_verify.simulation.arith import EXACT, FLOAT
from cips_verify.simulation.harness import clock_for, policies, simulate
from cips_verify.simulation.policies import canonical, published, self_triggered
from cips_verify.simulation.scenarios import adversary, random_drift, trajectory, v2v

from .conftest import example

F = Fraction


def _gap(world, start, ticks):
    return list(world.positions(np.full(len(ticks), start), np.array(ticks), EXACT)[0])


def test_the_adversary_reproduces_errata_e1_against_the_published_threshold():
    setup = example("v2v_platoon")
    policy = published(setup.model)
    clock = clock_for(setup, [policy])
    world = adversary(setup.model, setup.quantities, clock, policy)
    # from the reset (20 m) at full speed it stops on 5.55 m exactly at the sample t = 1.8 s (no
    # request: the region is closed), reaches 3.0 m at the next sample (request) and 2.15 m when
    # the packet lands 0.1 s later: correction E1's trace 5.55, 3.0, 2.15
    assert _gap(world, 0, [15, 18, 21, 22]) == [F(29, 4), F(111, 20), F(3), F(43, 20)]


def test_against_the_sound_region_the_adversary_lands_exactly_on_the_boundary():
    setup = example("v2v_platoon")
    policy = canonical(setup.model, setup.quantities)
    r = simulate(setup, [policy], "adversary", EXACT)[0]
    assert r.safety.clearance == 0 and r.safety.violations == 0
    assert r.interventions == 47  # a request every 2.1 s from 2.1 s on: ceil((100 - 2.1) / 2.1)


def test_the_adversary_drives_open_loop_policies_at_the_full_bound():
    setup = example("v2v_platoon")
    policy = self_triggered(setup.model, setup.quantities)
    clock = clock_for(setup, [policy])
    world = adversary(setup.model, setup.quantities, clock, policy)
    assert _gap(world, 0, [0, 10, 20]) == [20, F(23, 2), 3]  # 20 - 8.5 t: tau* = 2 s


def test_random_drift_is_admissible_and_reproducible():
    setup = example("v2v_platoon")
    clock = clock_for(setup, [], F(30))
    world = random_drift(setup.model, setup.quantities, clock, seed=11)
    ticks = np.arange(0, clock.window, 1)
    x = world.positions(np.zeros(len(ticks), dtype=np.int64), ticks, EXACT)[0]
    # piecewise linear between ticks, so tick-to-tick speeds bound every |x(t) - x(s)| / |t - s|
    speeds = [abs(b - a) / clock.quantum for a, b in zip(x[:-1], x[1:])]
    assert max(speeds) == F(17, 2)  # admissible, and at the full bound (towards the exit) at times
    again = random_drift(setup.model, setup.quantities, clock, seed=11).positions(
        np.zeros(len(ticks), dtype=np.int64), ticks, FLOAT
    )[0]
    assert np.allclose(again, x.floats(), rtol=0, atol=1e-9)


def test_random_drift_stays_in_the_space_domain():
    setup = example("uav_slam")  # domain e >= 0, reset at 0: the drift is clamped to it
    clock = clock_for(setup, [], F(20))
    world = random_drift(setup.model, setup.quantities, clock, seed=3)
    ticks = np.arange(0, clock.window, 7)
    e = world.positions(np.zeros(len(ticks), dtype=np.int64), ticks, EXACT)[0]
    assert min(e.sign()) >= 0 and max(e.sign()) == 1


def test_v2v_kinematics_close_at_most_at_the_drift_bound_and_only_close():
    setup = example("v2v_platoon")
    clock = clock_for(setup, [])
    world = v2v(setup.model, clock)
    ticks = np.arange(0, 60)  # 6 s after a packet that landed at t = 0
    gap = _gap(world, 0, ticks)
    rates = [(a - b) / clock.quantum for a, b in zip(gap[:-1], gap[1:])]
    assert min(rates) == 0 and max(rates) == F(17, 2)  # at most L = 8.5 m/s, never opening
    assert gap[:7] == [20] * 7  # cruise until the leader brakes at 0.6 s
    # a packet sent after the braking ended (send = start - latency) matches the leader's speed
    assert _gap(world, 31, [31, 40, 59]) == [20, 20, 20]


def test_trajectory_severity_scales_each_life_reproducibly_within_the_envelope():
    setup = example("uav_slam")
    clock = clock_for(setup, policies(setup, F(1, 10)))
    envelope = trajectory(setup.model, clock, F(1), 0)
    milder = trajectory(setup.model, clock, F(1, 2), 5)
    starts = np.array([0, 7, 99, 1000])
    at = starts + 3610  # 0.5 s into each life
    full = envelope.positions(starts, at, FLOAT)[0]
    scaled = milder.positions(starts, at, FLOAT)[0]
    assert np.all(scaled <= full) and np.all(scaled >= full / 2)
    assert np.array_equal(scaled, milder.positions(starts, at, FLOAT)[0])
