"""The ball-containment program of the distance bracket has the inner-set program's structure:
sign-flip blocks detected from the constraint about the reset, and a pruned S basis.

The blocks are derived by hand. The 3-D peanut ((x - 1)^2 + y^2 + z^2)((x + 1)^2 + y^2 + z^2)
<= 3/2 from (1, 0, 0): p(x0 + v) contains only even powers of v1 and v2 (x appears in every
monomial, y and z only squared), and so does the ball 1 - |w|^2, so the flips of w1 and of w2
fix the program. A monomial's class is the parity of its (w1, w2) exponents: S's basis of
degree <= 2 (10 monomials) splits into (0, 0): 1, w0, w0^2, w1^2, w2^2; (1, 0): w1, w0 w1;
(0, 1): w2, w0 w2; (1, 1): w1 w2. N's basis of degree <= 1: {1, w0}, {w1}, {w2}. The pruning
drops nothing: p(x0 + v) has v_i^4 for each i, so every w_i^2 stays inside the Newton polytope.
"""

from __future__ import annotations

from fractions import Fraction as F

import sympy

from cips_verify.sos.ball import ball_program
from cips_verify.sos.distance import Space, contained
from cips_verify.sos.polys import to_terms
from cips_verify.sos.verify import failure

X = sympy.symbols("x0:3")
EUCLIDEAN = Space(("x0", "x1", "x2"), "euclidean")


def peanut(x_shift: F = F(0)) -> tuple:
    """The 3-D peanut, its foci moved by `x_shift` along x1 (0: the symmetric one)."""
    q = sympy.Rational
    s = q(x_shift.numerator, x_shift.denominator)
    rest = (X[1] - s) ** 2 + X[2] ** 2
    return to_terms(q(3, 2) - ((X[0] - 1) ** 2 + rest) * ((X[0] + 1) ** 2 + rest), X)


def w(*exponents: int) -> tuple[int, ...]:
    """A w-monomial over (y, w), y-degree 0."""
    return (0, 0, 0, *exponents)


def classes(blocks) -> set[frozenset]:
    return {frozenset(b) for b in blocks}


def test_the_symmetric_peanut_splits_by_the_parity_of_w1_and_w2():
    program = ball_program(peanut(), (F(1), F(0), F(0)), EUCLIDEAN, 4)
    assert len(program.group) == 2
    assert classes(program.sigma) == {
        frozenset({w(0, 0, 0), w(1, 0, 0), w(2, 0, 0), w(0, 2, 0), w(0, 0, 2)}),
        frozenset({w(0, 1, 0), w(1, 1, 0)}),
        frozenset({w(0, 0, 1), w(1, 0, 1)}),
        frozenset({w(0, 1, 1)}),
    }
    (multiplier,) = program.multipliers  # one ball premise, 1 - |w|^2
    assert classes(multiplier) == {frozenset({w(0, 0, 0), w(1, 0, 0)}), frozenset({w(0, 1, 0)}), frozenset({w(0, 0, 1)})}


def test_a_reset_off_the_axis_keeps_only_the_flip_of_w2():
    """From (1, 1/4, 0) p(x0 + v) has odd powers of v1 ((1/4 + v1)^2 = 1/16 + v1/2 + v1^2): only
    the flip of w2 is left, and the classes are the parity of the w2 exponent: the 7 monomials
    of degree <= 2 with an even one (1, w0, w1, w0^2, w0 w1, w1^2, w2^2) and the 3 with w2 once
    (w2, w0 w2, w1 w2)."""
    program = ball_program(peanut(), (F(1), F(1, 4), F(0)), EUCLIDEAN, 4)
    assert program.group == ((0, 0, 1),)
    assert classes(program.sigma) == {
        frozenset({w(0, 0, 0), w(1, 0, 0), w(0, 1, 0), w(2, 0, 0), w(1, 1, 0), w(0, 2, 0), w(0, 0, 2)}),
        frozenset({w(0, 0, 1), w(1, 0, 1), w(0, 1, 1)}),
    }


def test_an_asymmetric_peanut_has_no_flip_of_w1_even_from_the_axis():
    """Foci at (+-1, 1/10, 0): from (1, 0, 0) the y-part (v1 - 1/10)^2 is odd in v1."""
    program = ball_program(peanut(F(1, 10)), (F(1), F(0), F(0)), EUCLIDEAN, 4)
    assert program.group == ((0, 0, 1),)


def test_the_certificate_uses_the_blocks_and_is_exact():
    """The distance from (1, 0, 0) is sqrt(1 + sqrt(3/2)) - 1 ~ 0.4916 (the nearest point is on the
    axis, as in specs/peanut_6d.yaml); the ball of radius 0.4 is inside, by a certificate whose
    S blocks are the program's and which the exact checker accepts."""
    point = (F(1), F(0), F(0))
    program = ball_program(peanut(), point, EUCLIDEAN, 4)
    found = contained(peanut(), point, EUCLIDEAN, F(2, 5), 4, program)
    assert found is not None
    assert [b.basis for b in found.certificate.sigma] == list(program.sigma)
    assert failure(found.certificate) is None


def test_the_sizes_are_those_of_the_n_dimensional_peanut():
    """In n-D from (1, 0, ..., 0): S has one block of n + 2, n - 1 pairs and (n - 1)(n - 2)/2
    singletons; N has {1, w0} and n - 1 singletons w_i. At 16-D: 18, fifteen 2s (plus N's pair:
    sixteen), 105 + 15 = 120 singletons, against the one dense S block of 153."""
    n = 16
    xs = sympy.symbols(f"x0:{n}")
    rest = sum(x**2 for x in xs[1:])
    g = to_terms(sympy.Rational(3, 2) - ((xs[0] - 1) ** 2 + rest) * ((xs[0] + 1) ** 2 + rest), xs)
    program = ball_program(g, (F(1),) + (F(0),) * (n - 1), Space(tuple(x.name for x in xs), "euclidean"), 4)
    sizes = sorted(program.sizes, reverse=True)
    assert sizes == [18] + [2] * 16 + [1] * 120
