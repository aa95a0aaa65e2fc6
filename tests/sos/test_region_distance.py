"""Certified distance from a reset set: the set's constraints are the certificate's
region, the upper end is a pair (a reset of the set, a drift from it).

For a ball R of the norm around x0 the distance from R to the outside is exactly d(x0) - radius
(the distance function is 1-Lipschitz, and the point of R toward x0's nearest exit attains it),
which gives a closed form to hold the bracket against.
"""

from __future__ import annotations

from dataclasses import replace
from fractions import Fraction as F

import pytest
import sympy

from cips_verify.sos.distance import Space, value
from cips_verify.sos.polys import to_terms
from cips_verify.sos.region_distance import bracket
from cips_verify.sos.verify import failure

X = sympy.symbols("x y z")
BOX = ((F(-3, 2), F(3, 2)), (F(-13, 20), F(13, 20)), (F(-13, 20), F(13, 20)))


def peanut() -> sympy.Expr:
    x, y, z = X
    return sympy.Rational(3, 2) - ((x - 1) ** 2 + y**2 + z**2) * ((x + 1) ** 2 + y**2 + z**2)


def ball(radius2: F) -> sympy.Expr:
    x, y, z = X
    return sympy.Rational(radius2.numerator, radius2.denominator) - ((x + 1) ** 2 + y**2 + z**2)


@pytest.fixture(scope="module")
def found():
    return bracket(to_terms(peanut(), X), (to_terms(ball(F(1, 100)), X),), Space(("x", "y", "z"), "euclidean"), BOX, 4, 6.0)


@pytest.mark.slow
def test_the_bracket_contains_the_distance_from_the_set(found):
    d = sympy.sqrt(1 + sympy.sqrt(sympy.Rational(3, 2))) - 1 - sympy.Rational(1, 10)
    lo, hi = (sympy.Rational(r.numerator, r.denominator) for r in (found.inside.radius, found.pair.outside.radius))
    assert lo <= d <= hi
    assert (hi - lo) / lo <= sympy.Rational(1, 10**5)


@pytest.mark.slow
def test_the_pair_is_a_reset_of_the_set_and_an_exit(found):
    g, r = to_terms(peanut(), X), to_terms(ball(F(1, 100)), X)
    reset, u = found.pair.reset, found.pair.outside.displacement
    assert value(r, reset) >= 0
    assert value(g, tuple(a + b for a, b in zip(reset, u))) < 0
    assert Space(("x", "y", "z"), "euclidean").within(u, found.pair.outside.radius)


@pytest.mark.slow
def test_the_certificate_is_about_the_set_it_names(found):
    cert = found.inside.certificate
    assert failure(cert) is None
    assert cert.claim.region == (to_terms(ball(F(1, 100)), X),)
    bigger = replace(cert, claim=replace(cert.claim, region=(to_terms(ball(F(1, 25)), X),)))
    assert failure(bigger) is not None  # the identity is for the 0.1 ball, not the 0.2 one
