"""Exits (the upper end of an SOS horizon's bracket, `brackets`) read from a query's structured
`exit` field only: its values give the exit point and its size exactly, a reason text is never
read (a query without the field is no evidence), and no exit from a start that is not a reset (a
point given for a spec with a reset point, or a point outside the reset set)."""

from __future__ import annotations

from fractions import Fraction

from hypothesis import given
from hypothesis import strategies as st

from cips_kernel import brackets
from cips_kernel.reader import read

from .conftest import SPECS

PEANUT = read((SPECS / "cassini_peanut.yaml").read_text())  # reset (1, 0), euclidean
RESET_SET = read((SPECS / "peanut_3d_reset_set.yaml").read_text())
value = st.fractions(-2, 2, max_denominator=50)


def exit_of(query: dict, spec=PEANUT):
    return brackets._exit({"status": "sat", "reason": "", **query}, spec)


@given(value, value)
def test_the_exit_field_gives_the_point_and_its_size_and_a_reason_text_gives_nothing(a, b):
    structured = exit_of({"exit": {"u": [str(a), str(b)], "from": None}})
    assert structured.point == (1 + a, b) and structured.size**2 == a * a + b * b
    assert exit_of({"reason": f"u = ({a}, {b}), |u| <= 3: -1 < 0 at the reset + u"}) is None


def test_an_exit_must_start_at_a_reset():
    assert exit_of({"exit": {"u": ["1", "0"], "from": ["0", "0"]}}) is None  # the spec's reset is a point
    assert exit_of({"exit": {"u": ["1"], "from": None}}) is None  # one value for two coordinates
    assert exit_of({"exit": {"u": ["1", "x"], "from": None}}) is None
    inside = next(
        p
        for p in ((Fraction(k, 10), Fraction(0), Fraction(0)) for k in range(-20, 21))
        if all(brackets.evaluate(q, p) >= 0 for q in RESET_SET.reset_set)
    )
    assert exit_of({"exit": {"u": ["0", "0", "1"], "from": [str(v) for v in inside]}}, RESET_SET) is not None
    far = ["100", "0", "0"]  # outside the reset set: no evidence
    assert exit_of({"exit": {"u": ["0", "0", "1"], "from": far}}, RESET_SET) is None
    assert exit_of({"exit": {"u": ["0", "0", "1"], "from": None}}, RESET_SET) is None
