"""Sample points for the tests of the generated C: within a few ulps of an exact boundary.

A point is drawn on the exact boundary of one conjunct of a membership test (one coordinate
solved for exactly, the others random where the boundary has points), rounded to the format,
then moved ULPS ulps either way in that coordinate and one ulp in each other one.
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np
import sympy
from hypothesis import assume
from hypothesis import strategies as st

from cips_verify.codegen.membership import Conjunct, Membership

ULPS = 6


def to_format(x: Fraction, real: str) -> float:
    return float(x) if real == "double" else float(np.float32(float(x)))


def step(x: float, k: int, real: str) -> float:
    """x moved k ulps of the format."""
    for _ in range(abs(k)):
        if real == "double":
            x = math.nextafter(x, math.copysign(math.inf, k))
        else:
            x = float(np.nextafter(np.float32(x), np.float32(math.copysign(np.inf, k))))
    return x


def ulp(f: Fraction, real: str) -> Fraction:
    return abs(Fraction(step(float(f), 1, real)) - f)


def spread(c: Conjunct, i: int, reset: tuple) -> tuple[float, float]:
    """Where to draw coordinate i so that the boundary of c has a point with those values.

    Where the conjunct's margin slab (every point of its box near the boundary, margin.py)
    bounds coordinate i without the input-bound filter, the slab itself: an SOS inner set's
    quartic has its boundary there, inside the box faces tested before it. Otherwise around the
    centre of a sum of squares, or around the reset within the threshold's scale.
    """
    slab = c.margin.slab if c.margin is not None else None
    if slab is not None and i not in c.filters and slab[i].bounded:
        return float(slab[i].lo), float(slab[i].hi)
    degree = max(len(t.variables) for t in c.form.terms)
    z = float(c.form.centers[i])
    if degree == 2 and any(len(t.variables) == 2 for t in c.form.terms):  # leave room for the solved one
        radius = math.sqrt(abs(float(c.form.threshold)) / len(c.form.variables))
        return z - radius, z + radius
    width = 1 + abs(float(c.form.threshold)) ** (1 / degree)
    return float(reset[i]) - width, float(reset[i]) + width


def _real_roots(poly: sympy.Poly) -> list[Fraction]:
    """The real roots to 40 digits (mpmath: sympy's exact solver chokes on 60-digit rationals)."""
    with mpmath.workdps(60):
        coefficients = [mpmath.mpf(sympy.N(c, 60)) for c in poly.all_coeffs()]
        if len(coefficients) < 2:
            return []
        roots = mpmath.polyroots(coefficients, maxsteps=200, extraprec=200)
        return [Fraction(mpmath.nstr(mpmath.re(r), 40)) for r in roots if abs(mpmath.im(r)) < mpmath.mpf(10) ** -30]


def boundary_points(data, membership: Membership, symbols, reset, real: str) -> list[tuple[float, ...]]:
    """Points within ULPS ulps of the exact boundary of one conjunct, drawn with `data` (st.data())."""
    draw = data.draw
    c = draw(st.sampled_from(membership.conjuncts))
    j = draw(st.sampled_from(c.form.variables))
    point = {}
    for i in range(len(symbols)):
        if i != j:
            lo, hi = spread(c, i, reset)
            point[i] = to_format(Fraction(draw(st.floats(lo, hi))), real)
    g = c.source.expr.subs({symbols[i]: sympy.Rational(Fraction(x)) for i, x in point.items()})
    roots = _real_roots(sympy.Poly(sympy.expand(g), symbols[j]))
    assume(roots)
    point[j] = to_format(draw(st.sampled_from(roots)), real)
    base = tuple(point[i] for i in range(len(symbols)))
    out = [base[:j] + (step(base[j], k, real),) + base[j + 1 :] for k in range(-ULPS, ULPS + 1)]
    for i in range(len(symbols)):
        if i != j:
            for k in (-1, 1):
                out.append(base[:i] + (step(base[i], k, real),) + base[i + 1 :])
    return out
