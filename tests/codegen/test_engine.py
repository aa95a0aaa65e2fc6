"""The generated runtime engine (Alg 2 with correction E2 applied) against the Python engine.

`cips_verify.simulation.engine.requests` is the simulation's reference for the engine's decisions
(integer ticks, pending flag, a completed regeneration applied before the sample is read). On
the same trace the C step function must request at exactly the same samples:
  - always, when both use the same membership answers (the engine mechanics are the same);
  - with the Python engine on its own exact region, whenever the two membership tests agree on
    every sample of the trace (they can only differ within the proven margin of a boundary).
"""

from __future__ import annotations

import dataclasses
from fractions import Fraction

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.codegen import FORMATS, files, plan
from cips_verify.obligations import Verdict
from cips_verify.simulation.arith import EXACT
from cips_verify.simulation.clock import Clock
from cips_verify.simulation.engine import requests as python_requests
from cips_verify.simulation.geometry import region as exact_region

from .conftest import PER_SPEC, STRICT, a_reset, run, write_shim
from .points import boundary_points, to_format


def python_samples(trace, in_region, model) -> list[int]:
    """The sample indices at which the Python engine requests, on the same trace."""
    clock = Clock.for_model(model)
    return [tick // clock.sample for tick in python_requests(trace, in_region, clock.sample, clock.latency)]


def draw_trace(data, report, p, real: str) -> list[tuple[float, ...]]:
    model = report.model
    reset = tuple(float(x) for x in a_reset(report))
    scale = 2 * (1 + max(abs(float(c.threshold)) for c in p.robust_region.conjuncts))
    trace = []
    for _ in range(data.draw(st.integers(1, 25), label="length")):
        kind = data.draw(st.sampled_from(["reset", "far", "boundary"]), label="kind")
        if kind == "boundary":
            near = boundary_points(data, p.robust_region, model.symbols, a_reset(report), real)
            trace.append(data.draw(st.sampled_from(near), label="point"))
            continue
        point = reset
        if kind == "far":
            point = tuple(data.draw(st.floats(r - scale, r + scale)) for r in reset)
        trace.append(tuple(to_format(Fraction(x), real) for x in point))
    return trace


@pytest.mark.parametrize("real", ["double", "float"])
@pytest.mark.parametrize("name", PER_SPEC)
def test_c_step_and_python_engine_request_the_same_samples(name, real, report_of, plan_of, compile_library):
    report, p = report_of(name), plan_of(name, real)
    library = compile_library(p)
    region = exact_region(report.model, report.quantities.robust_region)  # the canonical policy's region
    compared = []

    def exact(x) -> bool:
        return bool(region.inside(tuple(Fraction(v) for v in x), EXACT))

    @given(st.data())
    def check(data):
        trace = draw_trace(data, report, p, real)
        ours = library.requests(trace)
        c_test = [library.test("robust_region", x) for x in trace]
        assert python_samples(trace, dict(zip(trace, c_test)).__getitem__, report.model) == ours
        if c_test == [exact(x) for x in trace]:
            compared.append(len(trace))
            assert python_samples(trace, exact, report.model) == ours

    check()
    assert compared, "no trace was compared with the Python engine's exact region"


@pytest.fixture(scope="module")
def slow_packets(run_check, spec_text, compile_library):
    """V2V with L_reg = 0.7 s > dt = 0.3 s: a request takes effect three samples later."""
    report = run_check(spec_text(name="slow-packets", latency="0.7"))
    return report, compile_library(plan(report, FORMATS["double"]))


def test_no_second_request_while_one_is_in_flight_and_completion_is_applied_before_the_read(slow_packets):
    report, library = slow_packets
    assert {c.name: c.value for c in library.plan.constants}["LATENCY_TICKS"] == 3
    trace = [(4.0,)] * 10  # outside the robust region (gap >= 11.5) at every sample
    # without a pending flag: every sample; testing before applying the completion: [0, 4, 8]
    assert library.requests(trace) == [0, 3, 6, 9]
    assert python_samples(trace, lambda x: x[0] >= 11.5, report.model) == [0, 3, 6, 9]
    # a sample that sees the regeneration applied does not request
    assert library.requests([(4.0,), (4.0,), (4.0,), (20.0,), (4.0,)]) == [0, 4]


@pytest.mark.parametrize("name", PER_SPEC)
def test_open_loop_schedule_is_the_proved_trigger_sample(name, report_of, plan_of, compile_library):
    report, p = report_of(name), plan_of(name)
    library = compile_library(p)
    model, q = report.model, report.quantities
    ticks = {c.name: c.value for c in p.constants}
    trigger = ticks["TRIGGER_TICKS"]
    assert trigger * model.sample_period == q.trigger_sample  # horizon.trigger proved this one lands in time
    for reset_tick in (0, 1, 12345, 2**32 - 1):
        assert library.next_request_tick(reset_tick) == (reset_tick + trigger) % 2**32
    # from a request at sample 0 to the next: the reset takes effect at L_eff, after sample
    # RESET_DELAY_TICKS; the next request is then no later after the reset than the proved one
    nxt = library.next_request_tick(ticks["RESET_DELAY_TICKS"])
    assert nxt * model.sample_period - model.effective_latency <= q.trigger_sample
    assert sympy.Rational(nxt) * model.sample_period <= q.tau_star.crossing.exact  # it lands by tau* after the reset


def test_an_infinite_horizon_exports_no_open_loop_schedule(run_check, spec_text, gcc, tmp_path):
    # the drift saturates at 1 m: from 20 m the worst case never reaches 3 m, tau* = inf. check
    # reports regeneration.latency unknown there (L_reg <= tau_dt = inf is not decided yet), so
    # the report is taken as it will be once that obligation proves
    report = run_check(spec_text(name="bounded-drift", drift={"modulus": "min(8.5*h, 1)"}))
    assert report.quantities.tau_star.crossing.infinite
    proved = tuple(dataclasses.replace(r, verdict=Verdict.PROVED) for r in report.results)
    p = plan(dataclasses.replace(report, results=proved), FORMATS["double"])
    assert {c.name for c in p.constants} >= {"DT_S", "L_REG_S", "LATENCY_TICKS"}
    assert not {"TAU_STAR_S", "TRIGGER_TIME_S", "TRIGGER_TICKS"} & {c.name for c in p.constants}
    header = files(p)["bounded_drift.h"]
    assert "next_request_tick" not in header and "no request is ever needed" in header
    run([gcc, *STRICT, "-c", str(write_shim(p, tmp_path)), "-o", str(tmp_path / "bounded_drift.o")])


def test_zero_latency_takes_effect_at_once(run_check, spec_text, compile_library):
    # L_reg = 0: the regeneration is applied by the next sample, which may request again
    report = run_check(spec_text(name="instant", latency=0))
    library = compile_library(plan(report, FORMATS["double"]))
    assert {c.name: c.value for c in library.plan.constants}["LATENCY_TICKS"] == 1
    trace = [(4.0,), (4.0,), (20.0,), (4.0,)]  # the robust region is gap >= 5.55
    assert library.requests(trace) == python_samples(trace, lambda x: x[0] >= 5.55, report.model) == [0, 1, 3]
