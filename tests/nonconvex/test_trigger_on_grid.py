"""The trigger when tau* falls exactly on the sample grid, and feasibility from an SOS bracket.

A = [-2, -1] u [1, 2] as the one quartic x^4 - 5x^2 + 4 <= 0: no exact erosion rule, so a bounded
A takes the SOS path without an `sos:` key. L = 0.1, dt = L_reg = 0.1, on completion. From a reset
x0 in (1, 2) the worst case is the interval x0 -+ 0.1 s, which leaves A when 0.1 s = min(x0 - 1,
2 - x0): tau* = 10 min(x0 - 1, 2 - x0) exactly, the trigger tau* - 0.1 and its latest sample
floor(10 trigger) / 10. Every expected number below is worked out that way, by hand.

The SOS evidence alone brackets tau* (a ball certificate below, an exact witness above); the
`bracketed` quantities are what the tool had before the exact 1-D distance, kept so that the
bracket-only road stays tested: on the grid it must say unknown, never proved and never error.
"""

from __future__ import annotations

import dataclasses
import functools
from fractions import Fraction

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.pipeline import require_feasible
from cips_verify.foundation.errors import SpecError
from cips_verify.model import build
from cips_verify.obligations import Context, Verdict, horizons, regeneration
from cips_verify.quantities.derive import Binding, Quantities, derive, latest_request
from cips_verify.spec import load_spec_text
from tests.conftest import quartic_text

Q = sympy.Rational


def g(x: sympy.Expr) -> sympy.Expr:
    return x**4 - 5 * x**2 + 4  # A = {g <= 0}


def worst_case_in_a(x0: sympy.Rational, at: sympy.Rational) -> bool:
    """Whether every point within w(at) = at/10 of x0 is in A: the interval's ends, since A's
    part [1, 2] is an interval (by hand, not by the tool)."""
    return all(g(x0 + d) <= 0 for d in (-at / 10, at / 10))


@functools.cache
def model_and_quantities(x: str):
    model = build(load_spec_text(quartic_text(x), "<quartic>"))
    return model, derive(model)


def bracketed(model, q: Quantities, lo: sympy.Rational | None = None, hi: sympy.Rational | None = None) -> Quantities:
    """The quantities with tau* known only as the SOS bracket (its ends replaced if given)."""
    (h,) = q.sos_horizons
    ends = {"tau_lo": lo, "tau_hi": hi}
    found = dataclasses.replace(h.admissible, exact=None, **{k: v for k, v in ends.items() if v is not None})
    tau = Binding(found.crossing, h.index)
    trigger = latest_request(model, tau.crossing.exact)
    return dataclasses.replace(
        q,
        sos_horizons=(dataclasses.replace(h, admissible=found),),
        tau_star=tau,
        tau_pieces=(found.crossing,),
        trigger_time=trigger,
        trigger_sample=model.sample_period * sympy.floor(trigger / model.sample_period),
    )


@pytest.mark.parametrize(
    ("x", "tau", "trigger", "sample"),
    [
        ("1.5", Q(5), Q(49, 10), Q(49, 10)),  # both ends 0.5 away; tau* on the grid
        ("1.3", Q(3), Q(29, 10), Q(29, 10)),  # the lower end binds; on the grid
        ("1.73", Q(27, 10), Q(26, 10), Q(26, 10)),  # the upper end binds; on the grid
        ("1.234", Q(234, 100), Q(224, 100), Q(22, 10)),  # off the grid: the latest sample is below the trigger
    ],
)
def test_the_trigger_is_the_one_derived_by_hand(run_check, x, tau, trigger, sample):
    report = run_check(quartic_text(x), timeout_s=60.0)
    q, v = report.quantities, {r.id: r for r in report.results}
    assert (q.tau_star.crossing.exact, q.trigger_time, q.trigger_sample) == (tau, trigger, sample)
    assert v["horizon.trigger"].verdict is Verdict.PROVED, v["horizon.trigger"].summary
    assert v["horizon.continuous"].verdict is Verdict.PROVED, v["horizon.continuous"].summary
    x0, dt = Q(x), Q(1, 10)
    assert worst_case_in_a(x0, sample + dt)  # the request at the latest sample lands in time ...
    assert not worst_case_in_a(x0, sample + 2 * dt)  # ... and the next sample's lands too late


def test_next_sample_on_the_grid_is_the_one_derived_by_hand(run_check):
    # takes_effect next_sample, L_reg = 0.15: trigger = floor(5 / 0.1) * 0.1 - 0.15 = 4.85 s; the
    # request at 4.8 s completes at 4.95 s and takes effect at the sample 5 s = tau* (in A); one
    # at 4.9 s completes at 5.05 s and takes effect at 5.1 s, when 1.5 - 0.51 = 0.99 is outside
    text = quartic_text("1.5").replace("latency: 0.1}", "latency: 0.15, takes_effect: next_sample}")
    report = run_check(text, timeout_s=60.0)
    trigger = {r.id: r for r in report.results}["horizon.trigger"]
    assert (report.quantities.trigger_time, report.quantities.trigger_sample) == (Q(485, 100), Q(48, 10))
    assert trigger.verdict is Verdict.PROVED, trigger.summary
    assert worst_case_in_a(Q(3, 2), Q(5)) and not worst_case_in_a(Q(3, 2), Q(51, 10))


def test_on_the_grid_the_bracket_alone_gives_unknown_never_proved_or_error(backend):
    model, q = model_and_quantities("1.5")
    q = bracketed(model, q)
    assert q.trigger_sample == Q(48, 10)  # from the lower end 4.999999: 4.9 s is not known to be in time
    ctx = Context(model, q, backend, 60.0)
    result = horizons.check_trigger(ctx)
    assert result.verdict is Verdict.UNKNOWN, result.summary
    # the request at 4.9 s lands at tau* = 5 s exactly: still in the closed A, so "too late" is unsat
    late = [s for s in result.sent if "can fail" in s.name and "4.9 s" in s.name]
    assert late and late[0].status == "unsat" and "inside the certified bracket" in late[0].reason
    assert horizons.check_continuous(ctx).verdict is Verdict.PROVED  # the bracket itself is true


DISK = """\
cips: 1
name: disk-quartic
space: {coordinates: [x, y]}
admissible: ["(x**2 + y**2)**2 <= 1"]
drift: {lipschitz: 0.1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration: {reset: {x: 0, y: 0}}
window: 20
"""


def test_a_circle_around_the_reset_on_the_grid_is_unknown_end_to_end(run_check):
    # the unit disk as a quartic: tau* = 1 / 0.1 = 10 s on the grid, the right trigger 9.9 s. The
    # nearest-point system is degenerate around the centre (no exact 2-D distance), so only the
    # bracket is known; the request at 9.9 s lands at tau* exactly, in the closed A
    report = run_check(DISK, timeout_s=60.0)
    v = {r.id: r for r in report.results}
    assert report.quantities.tau_star.crossing.lo < 10 <= report.quantities.tau_star.crossing.hi
    assert v["horizon.continuous"].verdict is Verdict.PROVED, v["horizon.continuous"].summary
    trigger = v["horizon.trigger"]
    assert trigger.verdict is Verdict.UNKNOWN, trigger.summary
    assert "inside the certified bracket" in trigger.summary


def test_off_the_grid_the_bracket_alone_still_proves_the_trigger(backend):
    model, q = model_and_quantities("1.234")
    q = bracketed(model, q)
    assert q.trigger_sample == Q(22, 10)
    result = horizons.check_trigger(Context(model, q, backend, 60.0))
    assert result.verdict is Verdict.PROVED, result.summary


def test_an_upper_end_below_the_latency_is_refused(run_check):
    # x0 = 1.005: tau* = 0.05 < L_reg = 0.1, exactly and on the bracket's upper end alike
    with pytest.raises(SpecError, match=r"tau\* = 0.05 s"):
        run_check(quartic_text("1.005"))
    model, q = model_and_quantities("1.005")
    with pytest.raises(SpecError, match=r"tau\* <= 0.05"):
        require_feasible(model, bracketed(model, q))


def test_only_a_lower_end_below_the_latency_is_not_refused(run_check, backend):
    # x0 = 1.01: tau* = 0.1 = L_reg exactly, so a request at the reset instant lands at tau*
    report = run_check(quartic_text("1.01"), timeout_s=60.0)
    v = {r.id: r for r in report.results}
    assert (report.quantities.tau_star.crossing.exact, report.quantities.trigger_time) == (Q(1, 10), 0)
    assert v["horizon.trigger"].verdict is Verdict.PROVED, v["horizon.trigger"].summary
    assert v["regeneration.axiom"].verdict is Verdict.REFUTED  # r = 0.02 reaches 0.99
    assert v["regeneration.latency"].verdict is not Verdict.PROVED
    model, q = model_and_quantities("1.01")
    q = bracketed(model, q)
    assert q.trigger_time < 0 <= latest_request(model, q.sos_horizons[0].admissible.tau_hi)
    require_feasible(model, q)  # the lower end alone proves nothing infeasible
    ctx = Context(model, q, backend, 60.0)
    trigger = horizons.check_trigger(ctx)
    assert trigger.verdict is Verdict.UNKNOWN and "lower end is below L_reg" in trigger.summary
    assert regeneration.check_latency(ctx).verdict is not Verdict.PROVED


@given(st.fractions(Fraction(1, 20), Fraction(3, 20)), st.fractions(Fraction(0), Fraction(1, 20)))
def test_refused_exactly_when_the_upper_end_is_below_the_latency(lo, width):
    model, q = model_and_quantities("1.01")
    lo, hi = Q(lo.numerator, lo.denominator), Q((lo + width).numerator, (lo + width).denominator)
    try:
        require_feasible(model, bracketed(model, q, lo, hi))
        refused = False
    except SpecError:
        refused = True
    assert refused == (hi < model.latency)
