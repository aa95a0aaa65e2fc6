"""The figure's regions as traced vector paths (not rasters of cells), its axes in the spec's
units, and the slice drawn above 2-D.

Truth by hand:
- an annulus of radii R > r sampled on a grid: the traced loops are two (the outer edge
  counter-clockwise, the hole clockwise) and their signed areas add up to pi (R^2 - r^2);
- specs/disk_obstacle.yaml: the obstacle of radius 2 m at (4, 0) is a hole of area 4 pi m^2 in A,
  centred at x = 4 m;
- a 4-D spec with A = {3c + 4d <= 10} (other faces 20 m away), reset at the origin, Euclidean
  norm: the nearest point outside A is (c, d) = (6/5, 8/5) at distance 2, direction
  (0, 0, 3/5, 4/5), so the slice drawn is the plane of c and d, with a = b = 0;
- specs/peanut_3d.yaml, reset (-1, 0, 0): A ends at x = -sqrt(1 + sqrt(1.5)) = -1.4916 along -x
  (0.49 m away) but at y = 0.5875 along y ((4 + y^2) y^2 = 1.5), so the worst case leaves along x.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.cli import main as cli
from cips_verify.report.figure import Canvas, contours, signed_area

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"
TILTED = """cips: 1
name: tilted-4d
space: {coordinates: [a, b, c, d], norm: euclidean, units: {a: m, b: m, c: m, d: m}}
admissible: [3*c + 4*d <= 10, a <= 20, a >= -20, b <= 20, b >= -20, c >= -20, d >= -20]
drift: {lipschitz: 2}
timing: {sample_period: 0.25, latency: 0.25}
regeneration: {reset: {a: 0, b: 0, c: 0, d: 0}}
window: 10
"""


def _page(tmp_path: Path, spec: Path) -> str:
    target = tmp_path / "r.html"
    cli.main(["check", str(spec), "--format", "html", "-o", str(target), "--timeout", "60"])
    return target.read_text()


def _subpaths(d: str) -> list[list[tuple[float, float]]]:
    """The closed subpaths of an SVG path written as M x,y L x,y ... Z."""
    return [[tuple(map(float, p.split(","))) for p in sub.split("L")] for sub in re.findall(r"M([^MZ]*)Z", d)]


def _centroid_x(loop: list[tuple[float, float]]) -> float:
    """The x of a polygon's centroid: sum of (x_k + x_k+1) times the k-th shoelace term, over 6 A."""
    xs, ys = np.array([p[0] for p in loop]), np.array([p[1] for p in loop])
    cross = xs * np.roll(ys, -1) - np.roll(xs, -1) * ys
    return float(np.sum((xs + np.roll(xs, -1)) * cross) / (3 * np.sum(cross)))


def _region_paths(svg: str, fill: str) -> list[str]:
    return re.findall(rf'<path d="([^"]*)" fill="{fill}" fill-rule="evenodd"/>', svg)


def _annulus(n: int, centre: tuple[float, float], big: float, small: float) -> np.ndarray:
    xs, ys = np.meshgrid(np.linspace(-1, 1, n), np.linspace(-1, 1, n))
    return np.minimum(
        big**2 - (xs - centre[0]) ** 2 - (ys - centre[1]) ** 2, (xs - centre[0]) ** 2 + (ys - centre[1]) ** 2 - small**2
    )


@settings(max_examples=25, deadline=None)
@given(st.floats(-0.15, 0.15), st.floats(-0.15, 0.15), st.floats(0.4, 0.8), st.floats(0.08, 0.3))
def test_an_annulus_traces_to_an_outer_loop_and_a_hole_of_its_area(cx, cy, big, small):
    n = 121
    loops = contours(_annulus(n, (cx, cy), big, small))
    areas = sorted(signed_area(loop) for loop in loops)
    cell = (2 / (n - 1)) ** 2
    assert len(loops) == 2 and areas[0] < 0 < areas[1]  # the hole runs clockwise
    assert abs(areas[1] * cell - math.pi * big**2) < 0.01 * math.pi * big**2
    assert abs(-areas[0] * cell - math.pi * small**2) < 0.02 * math.pi * small**2


def test_the_drawn_path_covers_as_many_pixels_as_the_mask_has_cells():
    """Drawn by the canvas in pixels: the path's area (evenodd: the outer loop less the hole)
    against the mask's count of grid points times the pixels per cell."""
    n = 101
    field = _annulus(n, (0.1, -0.05), 0.7, 0.25)
    canvas = Canvas((-1.0, 1.0), (-1.0, 1.0), ("x", "y"))
    canvas.region(field, (-1.0, 1.0), (-1.0, 1.0), "#000")
    (d,) = _region_paths("".join(canvas.parts), "#000")
    loops = sorted((abs(signed_area(p)) for p in _subpaths(d)), reverse=True)
    (a, b), (c, e) = canvas.px(-1.0, -1.0), canvas.px(1.0, 1.0)
    per_cell = abs(c - a) / (n - 1) * abs(e - b) / (n - 1)
    count = int((field >= 0).sum())
    assert len(loops) == 2
    assert abs((loops[0] - loops[1]) - count * per_cell) < 0.03 * count * per_cell


def test_a_saddle_cell_joins_its_inside_corners_only_when_its_centre_is_inside():
    """Inside corners on one diagonal: the centre's value (the mean of the four) is -1 in the
    first grid (two islands) and +1 in the second (one region across the centre)."""
    apart = contours(np.array([[1.0, -3.0], [-3.0, 1.0]]))
    joined = contours(np.array([[3.0, -1.0], [-1.0, 3.0]]))
    assert len(apart) == 2 and all(signed_area(loop) > 0 for loop in apart)
    assert len(joined) == 1 and signed_area(joined[0]) > 0


def test_a_grid_wholly_inside_is_one_loop_along_the_frame():
    (loop,) = contours(np.ones((4, 5)))
    assert signed_area(loop) > 0
    clamped = [(min(max(x, 0), 4), min(max(y, 0), 3)) for x, y in loop]
    assert signed_area(clamped) == 4 * 3


def test_the_disk_obstacle_is_a_hole_of_its_area_in_a_vector_path(tmp_path):
    page = _page(tmp_path, SPECS / "disk_obstacle.yaml")
    (svg,) = re.findall(r"<svg.*?</svg>", page, re.DOTALL)
    assert 'shape-rendering="crispEdges"' not in svg  # no raster of cells
    (a,) = _region_paths(svg, "#cfe3ff")
    (robust,) = _region_paths(svg, "#8fd19e")
    assert len(_subpaths(a)) == 2 and len(_subpaths(robust)) == 2  # arena and obstacle
    ticks = {
        t: float(x)
        for x, t in re.findall(r'<text x="([-\d.]+)" y="[-\d.]+" font-size="11" text-anchor="middle">(-?\d+)</text>', svg)
    }
    per_metre = (ticks["5"] - ticks["0"]) / 5
    hole = min(_subpaths(a), key=lambda p: abs(signed_area(p)))
    assert abs(abs(signed_area(hole)) / per_metre**2 - 4 * math.pi) < 0.02 * 4 * math.pi
    assert abs((_centroid_x(hole) - ticks["0"]) / per_metre - 4) < 0.05
    assert ">x (m)</text>" in svg and ">y (m)</text>" in svg


def test_without_units_the_axes_are_the_bare_names(tmp_path):
    spec = tmp_path / "box.yaml"
    spec.write_text(TILTED.replace(", units: {a: m, b: m, c: m, d: m}", ""))
    page = _page(tmp_path, spec)
    assert ">c</text>" in page and ">d</text>" in page and "(m)" not in page


def test_a_4d_spec_is_drawn_in_the_slice_the_worst_case_leaves_along(tmp_path):
    spec = tmp_path / "tilted.yaml"
    spec.write_text(TILTED)
    page = _page(tmp_path, spec)
    (svg,) = re.findall(r"<svg.*?</svg>", page, re.DOTALL)
    assert "<title>tilted-4d: the slice of c and d through the reset (a = 0, b = 0)</title>" in svg
    assert ">c (m)</text>" in svg and ">d (m)</text>" in svg
    assert '<table class="figure">' in page  # the numbers stay beside it


def test_the_3d_peanut_slice_contains_x(tmp_path):
    page = _page(tmp_path, SPECS / "peanut_3d.yaml")
    titles = re.findall(r"<svg.*?<title>([^<]*)</title>", page, re.DOTALL)
    assert len(titles) == 1
    assert re.fullmatch(r"peanut-3d: the slice of x and (y|z) through the reset \((y|z) = 0\)", titles[0])


def test_straight_runs_of_a_loop_are_drawn_by_their_ends_and_curves_are_kept():
    """A 10 px square walked a pixel at a time keeps its 4 corners. A circle of radius 100 px in
    1-degree steps: a point 1 degree from both ends of its chord is 100 (1 - cos 1 deg) = 0.015 px
    off it (dropped); after dropping, the next point 1.5 and 2.5 degrees from the ends of a 4-degree
    chord is 100 (cos 1.5 deg - cos 2.5 deg) = 0.061 px off (kept): about every fourth point stays,
    and each chord keeps within a pixel of the circle."""
    from cips_verify.report.figure import _corners

    square = [(float(k), 0.0) for k in range(10)] + [(10.0, float(k)) for k in range(10)]
    square += [(float(10 - k), 10.0) for k in range(10)] + [(0.0, float(10 - k)) for k in range(10)]
    assert sorted(_corners(square)) == [(0.0, 0.0), (0.0, 10.0), (10.0, 0.0), (10.0, 10.0)]
    circle = [(100 * math.cos(math.radians(a)), 100 * math.sin(math.radians(a))) for a in range(360)]
    kept = _corners(circle)
    assert 360 / 5 < len(kept) < 360 / 3
    for (ax, ay), (bx, by) in zip(kept, kept[1:] + kept[:1]):  # each chord's midpoint is near the circle
        assert abs(math.hypot((ax + bx) / 2, (ay + by) / 2) - 100) < 1
