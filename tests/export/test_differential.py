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

from fractions import Fraction

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.export.membership import Conjunct

from .conftest import PROVED
from .oracle import ExactConstraint
from .points import boundary_points, ulp

FLAGS = {"strict": ("-O2", "-ffp-contract=off"), "fma": ("-O3", "-march=native", "-ffp-contract=fast")}


def exprs_of(report, test: str) -> list[sympy.Expr]:
    """The exact constraints of a test, as the model and the check have them."""
    model, q = report.model, report.quantities
    return {"space": list(model.domain), "admissible": [p.expr for p in model.pieces],
            "robust_region": list(q.robust_region)}[test]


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
    tests = {m.name: (m, [ExactConstraint(e, symbols) for e in exprs_of(report, m.name)]) for m in p.tests}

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
