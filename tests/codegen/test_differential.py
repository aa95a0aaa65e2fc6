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
The judgement is boundary.Judge, shared with the ARM (qemu) and Rust builds.
"""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from .boundary import Judge
from .conftest import PER_SPEC, a_reset
from .points import boundary_points

FLAGS = {"strict": ("-O2", "-ffp-contract=off"), "fma": ("-O3", "-march=native", "-ffp-contract=fast")}


@pytest.mark.parametrize("flags", FLAGS)
@pytest.mark.parametrize("real", ["double", "float"])
@pytest.mark.parametrize("name", PER_SPEC)
def test_membership_is_sound_and_tight_at_every_boundary(name, real, flags, report_of, plan_of, compile_library, exact):
    report, p = report_of(name), plan_of(name, real)
    library = compile_library(p, FLAGS[flags])
    judge = Judge(report, p, exact)

    @given(st.data())
    def check_points(data):
        test = data.draw(st.sampled_from(sorted(judge.tests)))
        for point in boundary_points(data, judge.tests[test][0], report.model.symbols, a_reset(report), real):
            error = judge.error(test, point, library.test(test, point))
            assert error is None, f"{name} {real} {flags}: C {error}"

    check_points()
