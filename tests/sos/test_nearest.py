"""The hint's evaluator computes the very floats of a term-by-term loop.

The nearest-point search is chaotic: one ulp of difference in a bisection once moved the 10-D
peanut's inner-set hint 5 % farther out (rho_hi 0.3678 instead of 0.3498, and tau_dt unknown).
So the vectorised evaluator must do the same IEEE operations in the same order as the plain
loop below (multiply the coefficient by each power, variables in order; add the terms in
order), on any number of points: equality, not closeness. Both sides run on the same machine,
so this compares no solver output.
"""

from __future__ import annotations

from fractions import Fraction as F

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.sos.nearest import evaluator


def loop(p, points: np.ndarray) -> np.ndarray:
    out = np.zeros(len(points))
    for m, c in p:
        term = float(c)
        for i, e in enumerate(m):
            if e:
                power = np.ones(len(points))
                for _ in range(e):
                    power = power * points[:, i]
                term = term * power
        out += term
    return out


monomial = st.tuples(st.integers(0, 3), st.integers(0, 3), st.integers(0, 2))
polynomials = st.dictionaries(monomial, st.fractions(-5, 5, max_denominator=7), min_size=1, max_size=12)


@settings(max_examples=60, deadline=None)
@given(polynomials, st.integers(1, 3000), st.integers(0, 2**32 - 1))
def test_the_evaluator_is_the_term_loop_bit_for_bit(poly, count, seed):
    p = tuple(sorted((m, F(c)) for m, c in poly.items()))
    points = np.random.default_rng(seed).normal(size=(count, 3)) * 3
    assert np.array_equal(evaluator(p)(points), loop(p, points))
