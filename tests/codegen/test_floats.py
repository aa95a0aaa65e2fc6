"""Directed rounding into binary64/binary32 and hex literals, against independent references:
Python's float (correctly rounded binary64), numpy.float32, and C's own parsing of the literal."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.foundation.errors import ExportError
from cips_verify.codegen.algebraic import compare, round_exact
from cips_verify.codegen.floats import DOUBLE, FLOAT, hex_literal, round_to

from .conftest import STRICT, run

rationals = st.fractions(min_value=-(10**12), max_value=10**12, max_denominator=10**9).filter(lambda q: q != 0)
tiny = st.fractions(min_value=Fraction(-1, 10**300), max_value=Fraction(1, 10**300), max_denominator=10**400)


def _float32(q: Fraction) -> Fraction:
    return Fraction(float(np.float32(float(q))))


@given(st.one_of(rationals, tiny))
def test_double_rounding_brackets_the_value_tightly(q):
    down, up, nearest = (round_to(q, DOUBLE, d) for d in ("down", "up", "nearest"))
    assert down <= q <= up
    assert nearest == Fraction(float(q))  # Python converts Fractions correctly rounded
    if down != up:  # q is not a double: down and up are neighbours
        assert Fraction(math.nextafter(float(down), math.inf)) == up


@given(rationals)
def test_float_rounding_brackets_the_value(q):
    down, up = round_to(q, FLOAT, "down"), round_to(q, FLOAT, "up")
    assert down <= q <= up
    assert _float32(down) == down and _float32(up) == up
    if down != up:
        assert Fraction(float(np.nextafter(np.float32(float(down)), np.float32(np.inf)))) == up


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_hex_literal_is_pythons_for_doubles(x):
    text = hex_literal(Fraction(x), DOUBLE)
    assert float.fromhex(text) == x
    if x != 0 and abs(x) >= 2.0**-1022:  # normal: float.hex's form, without its trailing zeros
        mantissa, exponent = x.hex().split("p")
        assert text == f"{mantissa.rstrip('0').rstrip('.')}p{exponent}"


def test_threshold_6_4_rounds_up_and_5_55_would_have_rounded_down():
    # Rounded toward the safe side: the double nearest 5.55 is below it; nearest 6.4 happens to be above
    assert Fraction(5.55) < Fraction(111, 20) and Fraction(6.4) > Fraction(32, 5)
    assert round_to(Fraction(111, 20), DOUBLE, "up") == Fraction(math.nextafter(5.55, math.inf))
    assert hex_literal(round_to(Fraction(32, 5), DOUBLE, "up"), DOUBLE) == "0x1.999999999999ap+2"


def test_irrational_threshold_rounds_by_exact_comparison():
    tau = sympy.Rational(3, 2) - 57 * sympy.sqrt(5) / 200
    down, up = round_exact(tau, DOUBLE, "down"), round_exact(tau, DOUBLE, "up")
    assert Fraction(math.nextafter(float(down), math.inf)) == up
    # exact: down < tau < up, decided by squaring (tau > 0): tau < q iff 57 sqrt 5/200 > 3/2 - q
    for q, below in ((down, True), (up, False)):
        rest = Fraction(3, 2) - q
        assert (Fraction(57**2 * 5, 200**2) < rest**2) is below
        assert compare(tau, q) == (1 if below else -1)


def test_a_rational_in_disguise_is_decided_exactly():
    assert round_exact((1 + sympy.sqrt(2)) ** 2 - 2 * sympy.sqrt(2), DOUBLE, "down") == 3


def test_constants_outside_the_supported_class_are_refused():
    with pytest.raises(ExportError, match="only rationals and square roots"):
        round_exact(sympy.pi, DOUBLE, "down")


def test_c_reads_every_literal_as_the_value_it_stands_for(gcc, tmp_path):
    values = [
        Fraction(32, 5),
        Fraction(3, 40),
        Fraction(-19, 20),
        Fraction(1, 3),
        Fraction(10**6),
        Fraction(1, 2**1074),
        Fraction(2**1023) * (2 - Fraction(1, 2**52)),
    ]
    lines = []
    for fmt, cast in ((DOUBLE, "double"), (FLOAT, "float")):
        for q in values:
            for direction in ("down", "up"):
                try:
                    f = round_to(q, fmt, direction)
                except OverflowError:
                    continue
                lines.append(f'    printf("%a\\n", (double)({cast})({hex_literal(f, fmt)}));')
                lines.append(f"    /* expect {f} */")
    source = tmp_path / "literals.c"
    source.write_text("#include <stdio.h>\nint main(void)\n{\n" + "\n".join(lines) + "\n    return 0;\n}\n")
    run([gcc, *STRICT, str(source), "-o", str(tmp_path / "literals")])
    printed = run([str(tmp_path / "literals")]).stdout.split()
    expected = [Fraction(line.split()[2]) for line in lines if line.strip().startswith("/* expect")]
    assert [Fraction(float.fromhex(p)) for p in printed] == expected
