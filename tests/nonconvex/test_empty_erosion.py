"""An empty A (-) r shown by an exact cover (`sos.cover`), and never where A (-) r has a point.

The peanut (x^2 + y^2)^2 - 2 (x^2 - y^2) <= 1 is the Cassini oval d1 d2 <= sqrt 2 (beacons at
(-1, 0) and (1, 0)). Its point farthest from the complement is near (+-0.73, 0), at about 0.71
(a 0.01 grid search, for orientation only; the tests below do not rest on it): at r = 0.8 the
erosion is empty, at r = 0.7 it is not, and no cover may be found there. For a disk of radius R
the erosion by r is empty iff r > R (at r = R the centre remains), exactly.
"""

from __future__ import annotations

from fractions import Fraction as F

import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.model.norms import Norm
from cips_verify.model.shapes import bounding_box
from cips_verify.obligations import Verdict
from cips_verify.obligations.refutation import truth
from cips_verify.sos.cover import cover
from cips_verify.sos.distance import value
from cips_verify.sos.polys import to_terms
from cips_verify.spec.types import NormSpec

X, Y = sympy.symbols("x y")
PEANUT = 1 - (X**2 + Y**2) ** 2 + 2 * (X**2 - Y**2)
EUCLIDEAN = Norm.from_spec(NormSpec("euclidean"), 2)

SPEC = """cips: 1
name: peanut-empty
space: {coordinates: [x, y]}
admissible: ["(x**2+y**2)**2 - 2*(x**2-y**2) <= 1"]
drift: {lipschitz: 1.6}
timing: {sample_period: 0.5, latency: 0}
regeneration: {reset: {x: 1, y: 0}}
window: 10
"""


def within(v, r) -> bool:
    return (
        truth(
            EUCLIDEAN.within(
                tuple(sympy.Rational(c.numerator, c.denominator) for c in v), sympy.Rational(r.numerator, r.denominator)
            )
        )
        is True
    )


def box_of(g):
    return tuple((F(int(a.p), int(a.q)), F(int(b.p), int(b.q))) for a, b in bounding_box(g, (X, Y)))


def recheck(found, g, r: F) -> bool:
    """The cover's own claim, checked here again: the cells fill the box (areas add up, each
    inside it: the cells do not overlap by construction), and each has every corner within r of
    its point, where g < 0."""
    terms = to_terms(g, (X, Y))
    (x0, x1), (y0, y1) = found.box
    area = sum((c[0][1] - c[0][0]) * (c[1][1] - c[1][0]) for c, _ in found.cells)
    inside = all(x0 <= c[0][0] and c[0][1] <= x1 and y0 <= c[1][0] and c[1][1] <= y1 for c, _ in found.cells)
    served = all(
        value(terms, y) < 0 and all((a - y[0]) ** 2 + (b - y[1]) ** 2 <= r * r for a in c[0] for b in c[1])
        for c, y in found.cells
    )
    return area == (x1 - x0) * (y1 - y0) and inside and served


def test_the_peanut_eroded_by_0_8_is_covered_and_the_cover_rechecks():
    found = cover(to_terms(PEANUT, (X, Y)), box_of(PEANUT), EUCLIDEAN, F(4, 5), within)
    assert found is not None and recheck(found, PEANUT, F(4, 5))


def test_the_peanut_eroded_by_0_7_has_points_and_no_cover_is_claimed():
    assert cover(to_terms(PEANUT, (X, Y)), box_of(PEANUT), EUCLIDEAN, F(7, 10), within) is None


def test_check_refutes_erosion_interior_of_the_peanut_at_0_8(run_check):
    report = run_check(SPEC)
    result = next(r for r in report.results if r.id == "erosion.interior")
    assert result.verdict is Verdict.REFUTED, result.summary
    assert "is empty" in result.summary and "cells cover the box" in result.summary


@settings(max_examples=8, deadline=None)
@given(radius=st.integers(2, 12), r=st.integers(1, 14))
def test_a_disk_is_covered_only_when_its_erosion_is_empty(radius, r):
    """Disk of radius R = radius/10 eroded by r/10: empty iff r > radius. A cover for r <= radius
    would be a false proof; for r > radius the cover is found and rechecks."""
    g = sympy.Rational(radius * radius, 100) - X**2 - Y**2
    box = ((F(-radius, 10), F(radius, 10)),) * 2
    found = cover(to_terms(g, (X, Y)), box, EUCLIDEAN, F(r, 10), within)
    if r <= radius:
        assert found is None
    else:
        assert found is not None and recheck(found, g, F(r, 10))
