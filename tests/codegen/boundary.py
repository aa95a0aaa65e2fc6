"""The boundary differential check shared by every build of an export: host C, ARM under qemu, Rust.

`Judge` holds one spec's exact oracle and one plan's margins and decides whether a build's
answer at a point is right:
  sound  it says inside => the exact point satisfies every exact constraint (the oracle);
  tight  it says outside and the point is inside => some conjunct's exact slack is within
         2E + ulp(threshold) of its boundary, E that conjunct's proven margin.
`sample(...)` draws a fixed, reproducible batch of such points (points.boundary_points) for the
builds that are run once on a whole batch (a qemu process, a cargo test) rather than per point.
"""

from __future__ import annotations

from fractions import Fraction

import sympy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cips_verify.codegen.membership import Conjunct

from .oracle import ExactConstraint
from .conftest import a_reset
from .points import boundary_points, ulp


def exprs_of(report, test: str) -> list[sympy.Expr]:
    """The exact constraints of a test, as the model and the check have them."""
    model, q = report.model, report.quantities
    return {"space": list(model.domain), "admissible": [p.expr for p in model.pieces], "robust_region": list(q.robust_region)}[
        test
    ]


def slack(c: Conjunct, point: tuple[Fraction, ...]) -> sympy.Expr:
    """V(x - z) - tau on the inside direction: >= 0 iff the conjunct's exact constraint holds."""
    t = [sympy.Rational(x) - z for x, z in zip(point, c.form.centers)]
    value = sum((term.coefficient * sympy.Mul(*[t[v] for v in term.variables]) for term in c.form.terms), sympy.Integer(0))
    return (value - c.form.threshold) * (1 if c.form.relation == ">=" else -1)


class Judge:
    def __init__(self, report, p, exact) -> None:
        self.report, self.plan, self.exact = report, p, exact
        symbols = report.model.symbols
        self.tests = {m.name: (m, [ExactConstraint(e, symbols) for e in exprs_of(report, m.name)]) for m in p.tests}

    def inside(self, test: str, point: tuple[float, ...]) -> bool:
        return all(o.holds(tuple(Fraction(x) for x in point)) for o in self.tests[test][1])

    def near(self, test: str, point: tuple[float, ...]) -> bool:
        """Some conjunct's exact slack is within 2E + ulp(threshold): the test may answer outside."""
        membership, real = self.tests[test][0], self.plan.fmt.c_type
        exact_point = tuple(Fraction(x) for x in point)
        bounds = [2 * (c.margin.error if c.margin else 0) + ulp(c.threshold, real) for c in membership.conjuncts]
        return any(self.exact.le(slack(c, exact_point), b) for c, b in zip(membership.conjuncts, bounds))

    def error(self, test: str, point: tuple[float, ...], says: bool) -> str | None:
        """Why the answer `says` at `point` is wrong, or None when it is right."""
        inside = self.inside(test, point)
        if says and not inside:
            return f"says {point} is in {test}; exactly it is not"
        if inside and not says and not self.near(test, point):
            return f"rejects {point} in {test}, which is inside by more than its margins"
        return None

    def expected(self, test: str, point: tuple[float, ...]) -> bool | None:
        """The answer a sound and tight build must give: False outside, True inside and not near, else None."""
        if not self.inside(test, point):
            return False
        return None if self.near(test, point) else True


def sample(judge: Judge, examples: int) -> list[tuple[str, tuple[float, ...]]]:
    """(test, point) pairs near the boundaries, the same on every run (derandomised)."""
    model, real = judge.report.model, judge.plan.fmt.c_type
    out: list[tuple[str, tuple[float, ...]]] = []

    @settings(max_examples=examples, derandomize=True, database=None, deadline=None, suppress_health_check=list(HealthCheck))
    @given(st.data())
    def draw(data):
        test = data.draw(st.sampled_from(sorted(judge.tests)))
        for point in boundary_points(data, judge.tests[test][0], model.symbols, a_reset(judge.report), real):
            out.append((test, point))

    draw()
    return out
