"""The certified lower end of an SOS distance, and what a report says it is.

`distance.backed_off` backs off from the numeric estimate until a certificate verifies; where
the relaxation is not tight, the step from 5e-2 to 0.2 or 0.5 below the estimate used to leave
the lower end at half the distance (a trigger 50 % early, reported as "the latest sound
request"). The tests drive it with a certifier whose truth is known by construction: it
proves exactly the radii up to t * d (as an SOS relaxation that holds up to there would).
"""

from __future__ import annotations

from fractions import Fraction

import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.model import build
from cips_verify.obligations import Context, Verdict, claims
from cips_verify.quantities.derive import derive
from cips_verify.sos.distance import BISECTIONS, Inside, backed_off
from cips_verify.spec import load_spec_text
from tests.conftest import quartic_text
from tests.nonconvex.test_trigger_on_grid import bracketed


def certifier(limit: Fraction, calls: list):
    def certify(rho: Fraction) -> Inside | None:
        calls.append(rho)
        return Inside(rho, None) if rho <= limit else None  # a stand-in: no certificate is read here

    return certify


def test_a_relaxation_that_holds_to_0_7_d_gives_a_lower_end_near_0_7_d():
    # back-off: 0.95 d fails, 0.8 d fails, 0.5 d holds; bisection of [0.5 d, 0.8 d] in 8 halvings
    # leaves at most 0.3 d / 2^8 < 0.0012 d below the limit 0.7 d
    calls: list = []
    found = backed_off(2.0, certifier(Fraction(14, 10), calls))
    assert Fraction(14, 10) - Fraction(24, 10000) <= found.radius <= Fraction(14, 10)
    assert len(calls) <= 10 + BISECTIONS


def test_a_tight_relaxation_costs_no_extra_solve():
    calls: list = []
    found = backed_off(2.0, certifier(Fraction(2), calls))
    assert len(calls) == 1 and found.radius < 2


@settings(max_examples=40, deadline=None)
@given(t=st.fractions(Fraction(1, 100), Fraction(1)))
def test_the_lower_end_is_always_a_certified_radius_and_never_far_below_one(t):
    """Whatever the limit: the radius returned is one the certifier proved (<= t d), and unless
    the limit is below the last back-off (0.5 d) it is within 0.3 d / 2^8 of it."""
    calls: list = []
    found = backed_off(1.0, certifier(t, calls))
    if t < Fraction(1, 2):
        assert found is None
        return
    assert found is not None and found.radius <= t
    assert t - found.radius <= Fraction(3, 10) / 2**BISECTIONS + Fraction(1, 10**12)


def test_a_claimed_trigger_past_the_bracket_lower_end_is_not_contradicted_by_the_text(backend):
    """The quartic A = [-2, -1] u [1, 2] from 1.5, L = 0.1, L_reg = 0.1: tau* = 0.5 / 0.1 = 5 s.
    With the lower end made loose (2.5 s, half), the trigger from it is 2.4 s; the claim 4.8 s
    lands at 4.9 s, when the worst case 1.5 -+ 0.49 is in A: proved by its own query. The text
    must not call 2.4 s "the latest sound request": the latest lies in [2.4, hi - 0.1]."""
    text = quartic_text("1.5") + "claims: {trigger_time: 4.8}\n"
    model = build(load_spec_text(text, "<quartic>"))
    q = bracketed(model, derive(model), lo=sympy.Rational(5, 2))
    (result,) = claims.check(Context(model, q, backend, 60.0))
    assert result.verdict is Verdict.PROVED, result.summary
    assert "the latest sound request is" not in result.summary
    assert "lies in [2.4, 4.9" in result.summary and "proved sound from its lower end" in result.summary
