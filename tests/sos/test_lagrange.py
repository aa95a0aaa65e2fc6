"""The exact 2-D distance: the one critical value of the distance in the certified bracket."""

from __future__ import annotations

import sympy

from cips_verify.sos.lagrange import exact_distance

X, Y = sympy.symbols("x y", real=True)
Q = sympy.Rational
PEANUT = Q(121, 100) - ((X - 1) ** 2 + Y**2) * ((X + 1) ** 2 + Y**2)


def test_the_published_peanut_from_a_focus():
    d = exact_distance(PEANUT, (X, Y), (Q(1), Q(0)), None, Q(449, 1000), Q(450, 1000))
    assert d is not None and sympy.simplify(d - (sympy.sqrt(Q(21, 10)) - 1)) == 0


def test_the_waist_of_the_two_lobe_oval():
    g = 1 - ((X**2 + Y**2) ** 2 - 2 * (X**2 - Y**2))
    d = exact_distance(g, (X, Y), (Q(0), Q(0)), None, Q(64, 100), Q(65, 100))
    assert d is not None and sympy.simplify(d**2 - (sympy.sqrt(2) - 1)) == 0


def test_a_circle_around_the_point_is_degenerate():
    # every point of the circle is critical: the resultant vanishes, no exact value is claimed
    assert exact_distance(4 - X**2 - Y**2, (X, Y), (Q(0), Q(0)), None, Q(1), Q(3)) is None


def test_two_critical_values_in_the_bracket_give_none():
    # from (1, 0) the distance to the peanut is critical at the axis points sqrt(2.1) - 1 ~ 0.449
    # (nearest) and sqrt(2.1) + 1 ~ 2.449 (farthest): a bracket holding both decides nothing
    assert exact_distance(PEANUT, (X, Y), (Q(1), Q(0)), None, Q(2, 5), Q(5, 2)) is None
    assert exact_distance(PEANUT, (X, Y), (Q(1), Q(0)), None, Q(2, 5), Q(1)) is not None
