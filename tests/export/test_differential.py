"""Differential tests at the boundary: the compiled C membership tests against exact arithmetic.

Points are drawn on the exact boundary of one constraint (one coordinate solved for, the others
random) and then moved a few ulps either way, in every coordinate: that is where a float test
can say "inside" for a point that is outside. Two properties, for every proved spec, both
formats, and with FMA contraction off (-ffp-contract=off) and on (-O3 -march=native
-ffp-contract=fast):
  sound  C says inside => the exact point satisfies every exact constraint (the oracle);
  tight  C says outside and the point is inside => some conjunct's exact slack is within
         2E + ulp(threshold) of its boundary, E that conjunct's proven margin (so the export is
         not more conservative than it states).
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import assume, given
from hypothesis import strategies as st

from cips_verify.export.membership import Conjunct, Membership

from .conftest import PROVED
from .oracle import ExactConstraint

FLAGS = {"strict": ("-O2", "-ffp-contract=off"), "fma": ("-O3", "-march=native", "-ffp-contract=fast")}
ULPS = 6


def exprs_of(report, test: str) -> list[sympy.Expr]:
    model, q = report.model, report.quantities
    region = [p.expr for p in model.pieces] if test == "admissible" else list(q.robust_region)
    return list(model.domain) + region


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
    """Where to draw coordinate i so that the boundary of c has a point with those values."""
    z = float(c.form.centers[i])
    if any(len(t.variables) == 2 for t in c.form.terms):
        radius = math.sqrt(abs(float(c.form.threshold))) + 1
        return z - radius, z + radius
    width = 1 + abs(float(c.form.threshold))
    return float(reset[i]) - width, float(reset[i]) + width


def boundary_points(data, membership: Membership, symbols, reset, real: str) -> list[tuple[float, ...]]:
    """Points within ULPS ulps of the exact boundary of one drawn conjunct."""
    draw = data.draw
    c = draw(st.sampled_from(membership.conjuncts))
    j = draw(st.sampled_from(c.form.variables))
    point = {}
    for i in range(len(symbols)):
        if i != j:
            lo, hi = spread(c, i, reset)
            point[i] = to_format(Fraction(draw(st.floats(lo, hi))), real)
    g = c.source.expr.subs({symbols[i]: sympy.Rational(Fraction(x)) for i, x in point.items()})
    roots = [r.evalf(40) for r in sympy.solve(sympy.expand(g), symbols[j])]
    roots = [r for r in roots if r.is_real]
    assume(roots)
    root = draw(st.sampled_from(roots))
    point[j] = to_format(Fraction(str(root)), real)
    base = tuple(point[i] for i in range(len(symbols)))
    out = [base[:j] + (step(base[j], k, real),) + base[j + 1:] for k in range(-ULPS, ULPS + 1)]
    for i in range(len(symbols)):
        if i != j:
            for k in (-1, 1):
                out.append(base[:i] + (step(base[i], k, real),) + base[i + 1:])
    return out


def slack(c: Conjunct, point: tuple[Fraction, ...]) -> sympy.Expr:
    """V(x - z) - tau on the inside direction: >= 0 iff the conjunct's exact constraint holds."""
    t = [sympy.Rational(x) - z for x, z in zip(point, c.form.centers)]
    value = sum((term.coefficient * sympy.Mul(*[t[v] for v in term.variables]) for term in c.form.terms), sympy.Integer(0))
    return (value - c.form.threshold) * (1 if c.form.relation == ">=" else -1)


@pytest.mark.parametrize("flags", FLAGS)
@pytest.mark.parametrize("real", ["double", "float"])
@pytest.mark.parametrize("name", PROVED)
def test_membership_is_sound_and_tight_at_every_boundary(name, real, flags, report_of, plan_of, compile_library, exact):
    report, p = report_of(name), plan_of(name, real)
    library = compile_library(p, FLAGS[flags])
    symbols = report.model.symbols
    tests = {test: (getattr(p, test), [ExactConstraint(e, symbols) for e in exprs_of(report, test)])
             for test in ("admissible", "robust_region")}

    @given(st.data())
    def check_points(data):
        test = data.draw(st.sampled_from(sorted(tests)))
        membership, oracle = tests[test]
        for point in boundary_points(data, membership, symbols, report.model.reset_point, real):
            exact_point = tuple(Fraction(x) for x in point)
            inside = all(o.holds(exact_point) for o in oracle)
            says = library.test(test, point)
            assert inside or not says, f"{name} {real} {flags}: C says {point} is in {test}; exactly it is not"
            if inside and not says:
                bounds = [2 * (c.margin.error if c.margin else 0) + ulp(c.threshold, real) for c in membership.conjuncts]
                assert any(exact.le(slack(c, exact_point), b) for c, b in zip(membership.conjuncts, bounds)), (
                    f"{name} {real} {flags}: C rejects {point} in {test}, which is inside by more than its margins")

    check_points()
