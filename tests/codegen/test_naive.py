"""The point of directed rounding: a boundary point that a naive export gets wrong and ours gets right.

The naive export is what sympy offers: `sympy.ccode` of each robust-region constraint, tested
`>= 0` in double. For composition's `c1 >= 0.075` it prints `c1 - 3.0/40.0`; C rounds 3/40 to the
nearest double, which is *below* 0.075, so the input c1 = that double (an unsafe certificate,
exactly 0.07499999999999999722...) passes. Ours compares with 0.075 rounded up and rejects it.
"""

from __future__ import annotations

from fractions import Fraction

import sympy

from .conftest import STRICT, run, write
from .oracle import ExactConstraint

HARNESS = """#include <stdio.h>
#include "composition.h"

static int naive(double c1, double c2)
{{
    return {naive};
}}

int main(void)
{{
    const double c1 = {c1}, c2 = 0.0;
    printf("%d %d\\n", naive(c1, c2), composition_in_robust_region(c1, c2));
    return 0;
}}
"""


def test_round_to_nearest_accepts_an_unsafe_point_that_the_sound_export_rejects(gcc, tmp_path, report_of, plan_of):
    report = report_of("composition")
    region = report.quantities.robust_region
    naive = " && ".join(f"({sympy.ccode(e)} >= 0)" for e in region)
    assert "c1 - 3.0/40.0" in naive  # what a round-to-nearest printer writes

    c1 = float(Fraction(3, 40))  # the double nearest 0.075
    point = (Fraction(c1), Fraction(0))
    assert Fraction(c1) < Fraction(3, 40)
    assert not ExactConstraint(region[0], report.model.symbols).holds(point)  # exactly outside: unsafe

    directory = write(plan_of("composition"), tmp_path)
    (directory / "main.c").write_text(HARNESS.format(naive=naive, c1=c1.hex()))
    run([gcc, *STRICT, "-O2", str(directory / "main.c"), "-o", str(directory / "main")])
    naive_says, ours_says = run([str(directory / "main")]).stdout.split()
    assert naive_says == "1", "the naive export should accept the unsafe point (that is the bug it has)"
    assert ours_says == "0", "the sound export must reject it"
