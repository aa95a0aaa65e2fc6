"""Shared SOS problems: computed once per session, since each is an SDP solve."""

from __future__ import annotations

from fractions import Fraction as F

import pytest
import sympy

from cips_verify.sos.inner import inner_set
from cips_verify.sos.polys import to_terms
from cips_verify.sos.problem import ErosionProblem


def peanut(n: int, b4: F = F(3, 2), r: F = F(1, 10), degree: int = 4, norm: str = "euclidean") -> ErosionProblem:
    """((x0 - 1)^2 + |rest|^2)((x0 + 1)^2 + |rest|^2) <= b4 in a tight box."""
    xs = sympy.symbols(f"x0:{n}")
    rest = sum(x**2 for x in xs[1:])
    g = sympy.Rational(b4.numerator, b4.denominator) - ((xs[0] - 1) ** 2 + rest) * ((xs[0] + 1) ** 2 + rest)
    lo = (F(-3, 2),) + (F(-13, 20),) * (n - 1)
    return ErosionProblem(tuple(x.name for x in xs), to_terms(g, xs), norm, r, lo, tuple(-v for v in lo), degree)


@pytest.fixture(scope="session")
def peanut_2d():
    return inner_set(peanut(2))


@pytest.fixture(scope="session")
def peanut_3d():
    return inner_set(peanut(3))
