"""Random 1-D specs (gap >= d_min, Lipschitz L, dt, L_reg, reset): z3's verdicts and the
reported quantities agree with exact rational arithmetic, and an exact simulation of the
closed-loop engine (the semantics of docs/theory.md) is safe exactly when check proves.

Hand-derived exact answers (docs/theory.md, "What cips-verify proves"):
  effective latency  l = L_reg, or ceil(L_reg/dt) dt when regenerations take effect on the next tick
  robust boundary    theta* = d_min + L (dt + l)
  tau*               (reset - d_min) / L;  trigger sample = dt floor(trigger/dt)
  trigger            the latest t_r whose regeneration takes effect by tau*: tau* - L_reg, or
                     dt floor(tau*/dt) - L_reg when it takes effect at the first tick at or after
                     completion
  tau_dt             the first sample strictly after (reset - theta*)/L
  verdict            proved iff l <= tau_dt (the reset is drawn strictly inside the robust region)
"""

from __future__ import annotations

import math
import random
import re
from dataclasses import dataclass
from fractions import Fraction

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.obligations import Verdict

pytestmark = pytest.mark.slow  # hypothesis over whole `check` runs and engine simulations: 10-30 s per test

F = Fraction


def fr(lo, hi, den):
    return st.fractions(min_value=lo, max_value=hi, max_denominator=den)


@dataclass(frozen=True)
class Params:
    d_min: Fraction
    L: Fraction
    dt: Fraction
    lreg: Fraction
    reset: Fraction
    next_sample: bool

    @property
    def latency(self) -> Fraction:
        """The effective latency."""
        if self.next_sample:
            return self.dt * math.ceil(self.lreg / self.dt)
        return self.lreg

    @property
    def theta(self) -> Fraction:
        return self.d_min + self.L * (self.dt + self.latency)

    @property
    def tau_star(self) -> Fraction:
        return (self.reset - self.d_min) / self.L

    @property
    def trigger(self) -> Fraction:
        if self.next_sample:
            return self.dt * math.floor(self.tau_star / self.dt) - self.lreg
        return self.tau_star - self.lreg

    def takes_effect(self, request: Fraction) -> Fraction:
        if self.next_sample:
            return self.dt * math.ceil((request + self.lreg) / self.dt)
        return request + self.lreg

    @property
    def tau_dt(self) -> Fraction:
        return self.dt * (math.floor((self.reset - self.theta) / self.L / self.dt) + 1)

    def spec(self, spec_text, **extra) -> str:
        return spec_text(
            admissible=[f"gap >= {self.d_min}"],
            lipschitz=self.L,
            sample_period=self.dt,
            latency=self.lreg,
            takes_effect="next_sample" if self.next_sample else None,
            reset={"gap": self.reset},
            **extra,
        )


TIMINGS = st.booleans()  # with next_sample, or on completion


@st.composite
def params(draw, next_sample=TIMINGS):
    d_min = draw(fr(-50, 50, 20))
    L = draw(fr(F(1, 20), 20, 20).filter(lambda v: v > 0))
    dt = draw(fr(F(1, 100), 1, 100).filter(lambda v: v > 0))
    lreg = draw(fr(0, 1, 100))
    ns = draw(next_sample)
    p = Params(d_min, L, dt, lreg, d_min, ns)
    # the reset lies strictly inside the robust region, m samples' worth of drift beyond it
    m = draw(fr(F(1, 50), 40, 50).filter(lambda v: v > 0))
    return Params(d_min, L, dt, lreg, p.theta + L * dt * m, ns)


def boundary(report) -> sympy.Expr:
    (e,) = report.quantities.robust_region
    (g,) = report.model.symbols
    slope = sympy.diff(e, g)
    assert slope.is_Rational and slope > 0 and sympy.diff(e, g, 2) == 0
    return -e.subs(g, 0) / slope


def q(v: Fraction) -> sympy.Rational:
    return sympy.Rational(v.numerator, v.denominator)


# -- the closed-loop engine, exactly ---------------------------------------------------------------


def simulate(
    p: Params, threshold: Fraction, adversary: str, rng: random.Random | None = None, cycles: int = 3, substeps: int = 3
) -> Fraction:
    """Minimum of the certificate over a run of the engine, in exact rationals.

    Samples every dt (tick k at k*dt); a sample below `threshold` with no regeneration in
    flight requests one (pending flag, correction E2); it takes effect L_reg later, or at the first
    tick at or after that with `next_sample`; a completed regeneration is applied before the
    sample of the same instant is read. Between events the adversary moves the gap at a rate
    in [-L, L]: "full" closes at L, "exploit" slows down just enough to read exactly
    `threshold` at a tick (no request) and then closes at L (once per regeneration cycle), "random" picks rates in [-L, L]
    on every sub-step. The gap is piecewise linear, so its minimum is at a breakpoint.
    """
    t, c, low = F(0), p.reset, p.reset
    tick, pending, resets, exploited = 0, None, 0, False
    end = cycles * 4 * (p.tau_star + p.dt + p.latency)  # the random adversary may never come close
    while resets < cycles and t <= end:
        sample_at = tick * p.dt
        event = sample_at if pending is None else min(sample_at, pending)
        span = event - t
        if span > 0:
            if (
                adversary == "exploit"
                and not exploited
                and pending is None
                and event == sample_at
                and c - p.L * span < threshold <= c
            ):
                rates, exploited = [(c - threshold) / span] * substeps, True
            elif adversary == "random":
                rates = [p.L * F(rng.randint(-10, 10), 10) for _ in range(substeps)]
            else:
                rates = [p.L] * substeps
            for rate in rates:
                assert abs(rate) <= p.L
                c -= rate * span / substeps
                low = min(low, c)
        t = event
        if pending is not None and t == pending:
            c, pending, resets, exploited = p.reset, None, resets + 1, False
        if t == sample_at:
            tick += 1
            if c < threshold and pending is None:
                lands = t + p.lreg
                if p.next_sample:
                    lands = p.dt * math.ceil(lands / p.dt)
                if lands == t:
                    c, resets, exploited = p.reset, resets + 1, False
                else:
                    pending = lands
    return low


# -- properties ----------------------------------------------------------------------------------


@given(p=params(), seed=st.integers(0, 2**32 - 1))
def test_quantities_verdict_and_a_safe_engine(p, seed, run_check, spec_text):
    report = run_check(p.spec(spec_text))
    quantities = report.quantities
    assert boundary(report) == q(p.theta)
    assert quantities.tau_star.crossing.exact == q(p.tau_star)
    assert quantities.trigger_time == q(p.trigger)
    assert quantities.trigger_sample == q(p.dt * math.floor(p.trigger / p.dt))
    assert quantities.tau_dt == q(p.tau_dt)
    failing = {r.id for r in report.results if r.verdict is not Verdict.PROVED}
    if p.latency <= p.tau_dt:
        assert failing == set()
        # the engine with the proved robust region as its trigger never leaves A
        rng = random.Random(seed)
        assert simulate(p, p.theta, "exploit") >= p.d_min
        assert simulate(p, p.theta, "full") >= p.d_min
        assert simulate(p, p.theta, "random", rng, cycles=2) >= p.d_min
    else:
        assert failing == {"regeneration.latency"}


WITNESS_Y = re.compile(r"reached gap = ([-0-9./]+)")


@given(p=params(), extra=fr(0, 5, 10))
def test_claims_at_the_bound_are_proved_and_just_below_refuted(p, extra, run_check, spec_text, exact):
    # at (or beyond) the sound values, both claims are proved
    sound = run_check(
        p.spec(spec_text, claims={"robust_region": [f"gap >= {p.theta + extra}"], "trigger_time": max(p.trigger - extra, F(0))})
    )
    assert {r.id: r.verdict for r in sound.results if r.id.startswith("claims.")} == {
        "claims.robust_region": Verdict.PROVED,
        "claims.trigger_time": Verdict.PROVED,
    }
    # one part in 10^6 on the unsafe side, both are refuted
    theta_c = p.theta - max(abs(p.theta), F(1)) / 10**6
    late = p.trigger + max(p.trigger, F(1)) / 10**6
    report = run_check(p.spec(spec_text, claims={"robust_region": [f"gap >= {theta_c}"], "trigger_time": late}))
    claims = {r.id: r for r in report.results if r.id.startswith("claims.")}
    assert claims["claims.robust_region"].verdict is Verdict.REFUTED
    assert claims["claims.trigger_time"].verdict is Verdict.REFUTED
    # the threshold's witness, re-checked exactly: a non-triggering sample, an admissible
    # drift over at most the blind time, and a point outside A
    w = {k: sympy.Rational(v) for k, v in claims["claims.robust_region"].witness}
    assert w["c!gap"] >= q(theta_c)
    assert 0 <= w["delta"] <= q(p.dt + p.latency)
    assert abs(w["u_gap"]) <= q(p.L) * w["delta"]
    assert w["c!gap"] + w["u_gap"] < q(p.d_min)
    # the trigger's counterexample: where the full drift can be when the request lands
    (reached,) = WITNESS_Y.findall(claims["claims.trigger_time"].counterexample)
    y = sympy.Rational(reached)
    assert y < q(p.d_min)
    assert abs(y - q(p.reset)) <= q(p.L) * q(p.takes_effect(late))
    # the engine using the refuted threshold as its trigger does leave A
    assert simulate(p, theta_c, "exploit", cycles=1) < p.d_min


@given(p=params(next_sample=st.just(False)))
def test_the_published_heuristic_erodes_by_l_dt_only_and_fails(p, run_check, spec_text):
    """Alg 2's Phase 1 erodes by L*dt (correction E1): with any latency it is refuted, and the
    engine using it leaves A; with zero latency it is exactly the sound region."""
    heuristic = p.d_min + p.L * p.dt
    report = run_check(p.spec(spec_text, claims={"robust_region": [f"gap >= {heuristic}"]}))
    (claim,) = [r for r in report.results if r.id == "claims.robust_region"]
    if p.lreg == 0:
        assert claim.verdict is Verdict.PROVED
        assert simulate(p, heuristic, "exploit", cycles=1) >= p.d_min
    else:
        assert claim.verdict is Verdict.REFUTED
        assert simulate(p, heuristic, "exploit", cycles=1) < p.d_min
