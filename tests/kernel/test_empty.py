"""An empty A, or a robust region with no interior, decided by a Farkas combination (rules.infeasible).

By hand: x >= 1 and x <= 0 give 1 (x - 1) + 1 (-x) = -1 < 0, so no x satisfies both: A is empty
(wellformed.region refuted). With r = 1/5 the shares x >= 6/5 and x <= -1/5 combine to -7/5: no
interior (erosion.interior refuted). 0 <= x <= 1/5 is not empty, but its share, x >= 1/5 and
x <= 0, has none: 1 (x - 1/5) + 1 (-x) = -1/5. The unit square's faces combine to nothing
constant without a positive remainder: not empty."""

from __future__ import annotations

from fractions import Fraction as F

from cips_kernel.expressions import constraint
from cips_kernel.reader import read
from cips_kernel.rules import infeasible
from cips_kernel.statements import derive


def _spec(admissible: list[str], reset: str = "{x: 0}"):
    return read(
        "\n".join(
            [
                "cips: 1",
                "name: e",
                "space: {coordinates: [x]}",
                "admissible: [" + ", ".join(f"'{a}'" for a in admissible) + "]",
                "drift: {lipschitz: 1}",
                "timing: {sample_period: 1/10, latency: 1/10}",
                f"regeneration: {{reset: {reset}}}",
                "window: 100",
            ]
        )
        + "\n"
    )


def _polys(texts: list[str], names=("x", "y")):
    return [constraint(t, names) for t in texts]


def test_two_opposite_faces_are_empty():
    assert infeasible(_polys(["x >= 1", "x <= 0"]), 2, strict=False) == [F(1), F(1)]


def test_faces_that_meet_in_a_point_are_not_empty_but_have_no_interior():
    """x >= 1 and x <= 1: the combination is 0, so not empty, but no point is strictly inside."""
    faces = _polys(["x >= 1", "x <= 1"])
    assert infeasible(faces, 2, strict=False) is None
    assert infeasible(faces, 2, strict=True) == [F(1), F(1)]


def test_a_square_is_neither():
    square = _polys(["x >= 0", "x <= 1", "y >= 0", "y <= 1"])
    assert infeasible(square, 2, strict=False) is None and infeasible(square, 2, strict=True) is None


def test_three_faces_of_an_empty_triangle():
    """x >= 0, y >= 0 and x + y <= -1: 1 x + 1 y + 1 (-1 - x - y) = -1."""
    assert infeasible(_polys(["x >= 0", "y >= 0", "x + y <= -1"]), 2, strict=False) == [F(1), F(1), F(1)]


def test_an_empty_a_is_refuted_and_so_is_its_interior():
    derived = derive(_spec(["x >= 1", "x <= 0"]), {})
    assert derived.decisions["wellformed.region"].verdict == "refuted"
    assert derived.decisions["erosion.interior"].verdict == "refuted"


def test_a_thin_a_has_a_share_without_interior():
    derived = derive(_spec(["x >= 0", "x <= 1/5"], "{x: 1/10}"), {})
    assert derived.decisions["wellformed.region"].verdict == "proved"
    assert derived.decisions["erosion.interior"].verdict == "refuted"
