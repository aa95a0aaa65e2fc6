"""cips_kernel.chance on its own: rational bounds of exp, pi, sqrt and the first-passage law,
held against mpmath at 80 digits (an independent reference, not a proof) and against the
quantities check derives (the kernel must re-derive them with its own arithmetic)."""

from __future__ import annotations

from fractions import Fraction

import mpmath
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_kernel import chance
from cips_kernel.chance import Interval, Line

mpmath.mp.dps = 80


def _mp(q: Fraction) -> mpmath.mpf:
    return mpmath.mpf(q.numerator) / q.denominator


def _inside(interval: Interval, value: mpmath.mpf) -> bool:
    return _mp(interval.lo) <= value <= _mp(interval.hi)


@settings(max_examples=50)
@given(st.fractions(min_value=-300, max_value=60, max_denominator=10**6))
def test_exp_encloses(x: Fraction) -> None:
    e = chance.exp(Interval.of(x))
    assert _inside(e, mpmath.exp(_mp(x)))
    assert e.hi - e.lo <= e.hi * Fraction(1, 10**40)


@settings(max_examples=50)
@given(st.fractions(min_value=0, max_value=10**6, max_denominator=10**6))
def test_sqrt_encloses(x: Fraction) -> None:
    assert _inside(chance.sqrt(Interval.of(x)), mpmath.sqrt(_mp(x)))


def test_pi_is_bracketed() -> None:
    assert _inside(chance.PI, mpmath.pi)
    assert chance.PI.hi - chance.PI.lo < Fraction(1, 10**50)


@settings(max_examples=30)
@given(st.fractions(min_value=-6, max_value=30, max_denominator=1000))
def test_the_tail_encloses(z: Fraction) -> None:
    assert _inside(chance.tail(Interval.of(z)), mpmath.ncdf(-_mp(z)))


def test_the_tightness_target_is_decided_both_ways() -> None:
    """10 - s + W_s from x = 10 to 0, risk 0.01: the quantile is 4.6922720..., so the kernel
    proves 4.692272 and refutes 4.6922721 (its lower end is above the risk there)."""
    one, risk = Interval.of(1), Fraction(1, 100)
    exact = lambda t: chance.passage(one, one, Interval.of(10), Fraction(t))  # noqa: E731
    assert exact("4.692272").hi <= risk < exact("4.6922721").lo


def test_the_kernel_re_derives_the_v2v_chance_quantities(run_check, specs_dir) -> None:
    """The tau* and rho check proves for specs/v2v_platoon_brownian.yaml hold in the kernel's
    arithmetic, with the kernel's own N = floor(100/0.3) + 2 = 335; one grid step further
    (1e-7 s later, 1e-7 m closer) the kernel refutes the horizon and fails the radius."""
    report = run_check((specs_dir / "v2v_platoon_brownian.yaml").read_text())
    horizon = dict(next(r for r in report.results if r.id == "chance.horizon").witness)
    region = dict(next(r for r in report.results if r.id == "chance.robust_region").witness)
    line = (Line(Interval.of(Fraction(17, 2)), Interval.of(Fraction(3, 10))),)
    risk, n = Fraction(1, 10**6), 335
    assert region["windows"] == str(n)
    tau, rho = Fraction(horizon["tau_star"]), Fraction(region["rho"])
    at = lambda level, t: chance.union(line, (Interval.of(level),), t)  # noqa: E731
    assert at(17, tau).hi <= risk < at(17, Fraction(horizon["tau_star.beyond"])).lo
    assert at(rho, Fraction(2, 5)).hi <= risk / n < at(Fraction(region["rho.beyond"]), Fraction(2, 5)).hi


def test_the_union_bound_of_the_box() -> None:
    """Four faces, each 5 from the reset (drift 1, noise 1): 4 F(t) <= 0.01 at t = 1.4477329
    (check's tau* for specs/box_max_norm_brownian.yaml) and not at 1.447733."""
    faces = tuple(Line(Interval.of(1), Interval.of(1)) for _ in range(4))
    at = lambda t: chance.union(faces, (Interval.of(5),) * 4, Fraction(t)).hi  # noqa: E731
    assert at("1.4477329") <= Fraction(1, 100) < at("1.447733")


def test_the_kernel_re_derives_the_uav_ball_horizon(run_check, specs_dir) -> None:
    """check's tau* for the disk (specs/uav_slam_brownian.yaml) is proved by the kernel's own
    Doob bound (margin 1.5, L 0.55, sigma 0.95, n = 2): at tau* the bound is <= 0.01; one grid
    step later (1e-7 s) it is not (the search stops where the bound meets the risk)."""
    report = run_check((specs_dir / "uav_slam_brownian.yaml").read_text())
    tau = Fraction(dict(next(r for r in report.results if r.id == "chance.horizon").witness)["tau_star"])
    args = (Interval.of(Fraction(11, 20)), Interval.of(Fraction(19, 20)), Interval.of(Fraction(3, 2)))
    assert chance.ball(*args, tau, 2) <= Fraction(1, 100)
    assert chance.ball(*args, tau + Fraction(1, 10**7), 2) > Fraction(1, 100)


@settings(max_examples=30)
@given(
    st.fractions(min_value=Fraction(1, 10), max_value=5, max_denominator=100),
    st.fractions(min_value=Fraction(1, 100), max_value=2, max_denominator=100),
)
def test_the_ball_bound_is_above_the_tangent_face(a: Fraction, t: Fraction) -> None:
    """Leaving the tangent halfspace leaves the ball, so Doob's upper bound can never be below
    the tangent face's exact law (with L 0.55, sigma 0.95, n = 2 and 3)."""
    rate, noise = Interval.of(Fraction(11, 20)), Interval.of(Fraction(19, 20))
    face = chance.passage(rate, noise, Interval.of(a), t)
    for n in (2, 3):
        assert chance.ball(rate, noise, Interval.of(a), t, n) >= face.lo
