"""The worst reset of a reset set (cips_kernel.resets), against values derived by hand.

L = 1, dt = L_reg = 1/10, so r = 1/5 and tau* = d, the least distance from a reset of the set
to the complement of A."""

from __future__ import annotations

from fractions import Fraction as F

from cips_kernel import resets
from cips_kernel.reader import read
from cips_kernel.statements import derive
from cips_kernel.surd import Surd


def _spec(admissible: list[str], reset: str, norm: str = "euclidean", domain: str = ""):
    return read(
        "\n".join(
            [
                "cips: 1",
                "name: r",
                f"space: {{coordinates: [x, y], norm: {norm}{domain}}}",
                "admissible: [" + ", ".join(f"'{a}'" for a in admissible) + "]",
                "drift: {lipschitz: 1}",
                "timing: {sample_period: 1/10, latency: 1/10}",
                f"regeneration: {{reset: {reset}}}",
                "window: 100",
            ]
        )
        + "\n"
    )


TRIANGLE = "['x >= 0', 'y >= 0', 'x + y <= 2']"


def test_the_corners_of_a_triangle_a_segment_and_a_point():
    """x, y >= 0, x + y <= 2 has the vertices (0,0), (2,0), (0,2); y = 0 with -1 <= x <= 2 is the
    segment from (-1,0) to (2,0); four faces pinning (1,1) have the one vertex (1,1)."""
    assert resets.corners(_spec(["x <= 9"], TRIANGLE)) == [(0, 0), (0, 2), (2, 0)]
    assert resets.corners(_spec(["x <= 9"], "['x >= -1', 'x <= 2', 'y >= 0', 'y <= 0']")) == [(-1, 0), (2, 0)]
    assert resets.corners(_spec(["x <= 9"], "['x >= 1', 'x <= 1', 'y >= 1', 'y <= 1']")) == [(1, 1)]


def test_an_unbounded_or_empty_polytope_has_no_corners():
    """The quadrant x, y >= 0 has the vertex (0,0) but the rays (1,0), (0,1): not bounded. The strip
    0 <= x <= 1 has no vertex. x >= 1, x <= 0 (with y pinned) is empty."""
    assert resets.corners(_spec(["x <= 9"], "['x >= 0', 'y >= 0']")) is None
    assert resets.corners(_spec(["x <= 9"], "['x >= 0', 'x <= 1']")) is None
    assert resets.corners(_spec(["x <= 9"], "['x >= 1', 'x <= 0', 'y >= 0', 'y <= 0']")) is None


def test_the_worst_vertex_of_a_triangle_under_each_norm():
    """x + 2y <= 10 from the triangle: x + 2y is largest at (0, 2), 4, so d = 6 / ||(1, 2)||_*:
    6/sqrt(5) (euclidean), 6/3 = 2 (max: the dual is the sum), 6/2 = 3 (sum)."""
    for norm, tau in (("euclidean", Surd(F(0), F(6, 5), F(5))), ("max", F(2)), ("sum", F(3))):
        derived = derive(_spec(["x + 2*y <= 10"], TRIANGLE, norm), {})
        assert derived.quantities["tau_star"] == tau
        assert derived.decisions["regeneration.axiom"].verdict == "proved"


def test_a_box_of_resets_in_a_disk_is_worst_at_its_corner():
    """[-1, 1]^2 in x^2 + y^2 <= 25: the distance to the circle, 5 - |x|, is least at a corner,
    5 - sqrt(2)."""
    derived = derive(_spec(["x**2 + y**2 <= 25"], "['x >= -1', 'x <= 1', 'y >= -1', 'y <= 1']"), {})
    assert derived.quantities["tau_star"] == Surd(F(5), F(-1), F(2))


def test_a_disk_of_resets_of_the_norm():
    """The reset disk x^2 + y^2 <= 1 against x + 2y <= 10 (euclidean): the centre is 10/sqrt(5) =
    2 sqrt(5) from the face, the worst reset 1 nearer: 2 sqrt(5) - 1."""
    derived = derive(_spec(["x + 2*y <= 10"], "['x**2 + y**2 <= 1']"), {})
    assert derived.quantities["tau_star"] == Surd(F(-1), F(2), F(5))


def test_no_vertex_rule_for_a_constraint_that_is_not_convex():
    """Outside the unit disk (x^2 + y^2 >= 1) from the segment (-2, 2)..(2, 2): the nearest reset
    is the segment's middle (0, 2), d = 1, but its ends are sqrt(8) - 1 = 1.83 away: a vertex rule
    would overstate tau*. The kernel derives no tau* here."""
    derived = derive(_spec(["x**2 + y**2 >= 1"], "['x >= -2', 'x <= 2', 'y >= 2', 'y <= 2']"), {})
    assert "tau_star" not in derived.quantities
    assert derived.decisions["horizon.continuous"].verdict is None


def test_a_vertex_outside_the_robust_region_refutes_the_axiom():
    """The triangle against x <= 19/10: its vertex (2, 0) is outside A (-) r = {x <= 17/10}."""
    derived = derive(_spec(["x <= 19/10"], TRIANGLE), {})
    assert derived.decisions["regeneration.axiom"].verdict == "refuted"
    assert "(2, 0)" in derived.decisions["regeneration.axiom"].reason


def test_a_reset_on_the_boundary_of_a_has_no_horizon():
    """x >= 0 from the reset (0, 0): check says the horizons are not applicable (the reset is
    not inside A), and the kernel derives no tau* = 0 to hold a certificate to."""
    derived = derive(_spec(["x >= 0"], "{x: 0, y: 0}"), {})
    assert "tau_star" not in derived.quantities
    assert "not applicable" in derived.decisions["horizon.continuous"].reason
    assert derived.decisions["regeneration.axiom"].verdict == "refuted"


def test_a_strip_unbounded_along_a_diagonal_has_no_corners():
    """x <= y <= x + 1 with x <= -1 has the vertices (-1, -1), (-1, 0) but recedes along (-1, -1):
    every face's normal u has a.u >= 0 there ((-1, 1), (1, -1): 0; (-1, 0): 1). Not bounded."""
    assert resets.corners(_spec(["x + y >= -100"], "['y >= x', 'y <= x + 1', 'x <= -1']")) is None


def test_a_ball_of_a_weighted_norm():
    """W = diag(4, 1): the reset set 4x^2 + y^2 <= 1 is the W-ball of radius 1 about 0; x <= 5 is
    5 / sqrt((1, 0) W^-1 (1, 0)) = 5 / (1/2) = 10 from the centre, so 9 from the worst reset."""
    text = _spec(["x <= 5"], "['4*x**2 + y**2 <= 1']", "{weighted: [[4, 0], [0, 1]]}")
    assert derive(text, {}).quantities["tau_star"] == 9
