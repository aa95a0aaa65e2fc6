"""An empty erosion shown by an exact cover: every point of S = {g >= 0} is within r of a point
outside S, so no r-ball lies in S and S (-) r is empty (then so is A (-) r, which lies in it).

The argument is finite and exact. A rational box B holds S (`model.shapes.bounding_box`). B is
cut into cells; each cell K gets one rational point y with g(y) < 0 such that every corner of K
is within r of y. A norm is convex, so |x - y| is largest over the box K at a corner: every
x in K is then within r of y, outside S. The floats of the search only pick which y to try for
which cell (the nearest outside grid point); each accepted pair is checked exactly, and a cell
no y serves is cut in halves, down to `DEPTH` times, after which the cover fails (None).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

from ..model.norms import Norm
from .certificate import Terms
from .distance import value

Point = tuple[Fraction, ...]
Box = tuple[tuple[Fraction, Fraction], ...]
DEPTH = 5  # halvings of a cell before the cover gives up
MOST_POINTS = 200_000  # the grid of outside candidates is coarsened until it has at most this many points
MOST_CELLS = 4096  # cells kept before the cover gives up (the cost of the exact checks)
TRIED = 8  # outside points tried per cell, nearest first


@dataclass(frozen=True, slots=True)
class Cover:
    """The exact cover found: each cell with its outside point."""

    box: Box
    cells: tuple[tuple[Box, Point], ...]

    def describe(self, names: tuple[str, ...]) -> str:
        box = " x ".join(f"[{lo}, {hi}]" for lo, hi in self.box)
        _, y = self.cells[0]
        return (
            f"{len(self.cells)} cells cover the box {box} that holds it, each within r (every corner) of a "
            f"rational point outside it (e.g. ({', '.join(names)}) = ({', '.join(str(v) for v in y)}))"
        )


def _corners(cell: Box) -> list[Point]:
    return [tuple(c) for c in itertools.product(*cell)]


def _halves(cell: Box) -> list[Box]:
    mids = [(lo + hi) / 2 for lo, hi in cell]
    return [
        tuple((lo, m) if s == 0 else (m, hi) for (lo, hi), m, s in zip(cell, mids, side))
        for side in itertools.product((0, 1), repeat=len(cell))
    ]


def cover(
    g: Terms, box: Box, norm: Norm, radius: Fraction, within: Callable[[tuple[Fraction, ...], Fraction], bool]
) -> Cover | None:
    """An exact cover of `box` by cells each within `radius` of a point where g < 0; None when
    none is found. `within(v, radius)` decides |v| <= radius exactly."""
    import numpy as np

    n = len(box)
    step = radius / 16
    while True:  # the finest grid of at most MOST_POINTS points
        counts = [int((hi - lo + 2 * radius) / step) + 2 for lo, hi in box]
        if np.prod(np.array(counts, dtype=float)) <= MOST_POINTS:
            break
        step *= 2
    axes = [[lo - radius + k * step for k in range(count)] for (lo, _), count in zip(box, counts)]
    grid = list(itertools.product(*axes))
    floats = np.array(grid, dtype=float)
    monomials = np.array([m for m, _ in g], dtype=float)
    coefficients = np.array([float(c) for _, c in g])
    values = (np.prod(floats[:, None, :] ** monomials[None, :, :], axis=2) * coefficients).sum(axis=1)
    keep = values < 0
    outside, points = floats[keep], [p for p, k in zip(grid, keep) if k]
    if not points:
        return None
    side = max(hi - lo for lo, hi in box)
    parts = max(1, int(side / (radius / 2)) + 1)
    cells = [
        tuple((lo + (hi - lo) * Fraction(i, parts), lo + (hi - lo) * Fraction(i + 1, parts)) for (lo, hi), i in zip(box, index))
        for index in itertools.product(range(parts), repeat=n)
    ]
    found: list[tuple[Box, Point]] = []
    pending = [(c, 0) for c in cells]
    while pending:
        cell, depth = pending.pop()
        corners = _corners(cell)
        far = np.max(np.stack([norm.magnitudes((outside - np.array([float(v) for v in c])).T) for c in corners]), axis=0)
        served = None
        for k in np.argsort(far)[:TRIED]:
            y = points[int(k)]
            if far[k] > float(radius) * (1 + 1e-9):
                break
            if value(g, y) < 0 and all(within(tuple(a - b for a, b in zip(c, y)), radius) for c in corners):
                served = y
                break
        if served is not None:
            found.append((cell, served))
        elif depth >= DEPTH or len(found) + len(pending) + 2**n > MOST_CELLS:
            return None
        else:
            pending += [(h, depth + 1) for h in _halves(cell)]
    return Cover(box, tuple(found))
