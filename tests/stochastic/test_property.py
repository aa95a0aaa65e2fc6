"""Properties of the chance quantities over random 1-D lines: check's tau* and rho are proved
again by the kernel's rational arithmetic (an independent implementation), sit on the safe side
of mpmath's float closed form, and the exact quantile is pinned to one grid step."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_kernel import chance as kernel
from cips_kernel.envelopes import point
from cips_verify.stochastic.envelope import derive
from cips_verify.stochastic.laws import Line, Polyhedron

from .test_chance import passage

risks = st.sampled_from([Fraction(1, 100), Fraction(1, 10**4), Fraction(1, 10**6)])
rates = st.fractions(min_value=0, max_value=10, max_denominator=20)
noises = st.fractions(min_value=Fraction(1, 20), max_value=3, max_denominator=20)
levels = st.fractions(min_value=Fraction(1, 2), max_value=30, max_denominator=10)


@settings(max_examples=12, deadline=None)
@given(rates, noises, levels, risks)
def test_tau_and_rho_are_proved_twice_and_tight(rate, noise, level, risk) -> None:
    line = Line(0, "x >= 0", sympy.Rational(rate), sympy.Rational(noise), sympy.Integer(1), sympy.Rational(level))
    chance = derive(Polyhedron((line,)), risk, Fraction(10), Fraction(1, 10), Fraction(1, 5))
    tau, beyond = chance.horizon.proved.at, chance.horizon.beyond
    k = (kernel.Line(kernel.Interval.of(rate), kernel.Interval.of(noise)),)
    from_reset = lambda t: kernel.union(k, (kernel.Interval.of(level),), t).hi  # noqa: E731
    assert point(tau, "tau*", from_reset, risk, grows=True) is None  # the kernel accepts check's grid point
    assert passage(rate, noise, level, tau) <= mpmath.mpf(risk.numerator) / risk.denominator
    assert beyond is not None and kernel.passage(k[0].rate, k[0].scale, kernel.Interval.of(level), beyond.at).lo > risk
    assert beyond.at - tau <= tau * Fraction(1, 10**6)  # one step of the 7-digit grid
    rho = chance.radius.proved.at
    window = lambda r: kernel.union(k, (kernel.Interval.of(r),), Fraction(1, 5)).hi  # noqa: E731
    assert point(rho, "rho", window, chance.window_risk, grows=False) is None
