"""Exact upper bounds of a polynomial over a box: Bernstein coefficients, branch and bound.

On a box, a polynomial is a convex combination of its Bernstein coefficients, so their maximum
bounds it above; the coefficient at a corner is the polynomial's value there, so when the
largest coefficient sits at a corner the bound is the exact maximum over that box (the vertex
condition). Splitting boxes tightens the bound; everything is in `fractions.Fraction`, so the
bound is a proof, not an estimate (an interval/Bernstein bound in exact rationals).

A polynomial is a dict from exponent tuples to Fractions, in a fixed order of variables.
"""

from __future__ import annotations

import heapq
import itertools
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from math import comb

Poly = dict[tuple[int, ...], Fraction]
Box = tuple[tuple[Fraction, Fraction], ...]
Point = tuple[Fraction, ...]

MAX_BOXES = 4000  # boxes examined per polynomial before the bracket is reported as it stands
FREE_LIMIT = 6  # variables a polynomial does not depend on, tried at 3 values each (3^6 points)


def evaluate(poly: Poly, point: Point) -> Fraction:
    total = Fraction(0)
    for exps, c in poly.items():
        term = c
        for x, e in zip(point, exps):
            if e:
                term *= x**e
        total += term
    return total


def degrees(poly: Poly, n: int) -> tuple[int, ...]:
    return tuple(max((e[i] for e in poly), default=0) for i in range(n))


def coefficients(poly: Poly, box: Box, degree: tuple[int, ...]) -> dict[tuple[int, ...], Fraction]:
    """The Bernstein coefficients of `poly` on `box` (degree `degree` per variable)."""
    scaled: Poly = dict(poly)
    for i, (lo, hi) in enumerate(box):  # x_i = lo + (hi - lo) t_i, t_i in [0, 1]
        width = hi - lo
        out: Poly = {}
        for exps, c in scaled.items():
            e = exps[i]
            for k in range(e + 1):
                key = exps[:i] + (k,) + exps[i + 1 :]
                out[key] = out.get(key, Fraction(0)) + c * comb(e, k) * lo ** (e - k) * width**k
        scaled = {k: v for k, v in out.items() if v}
    grid = dict(scaled)
    for i, d in enumerate(degree):  # b_k = sum_{j <= k} C(k, j) / C(d, j) a_j, axis by axis
        out = {}
        for exps, c in grid.items():
            j = exps[i]
            for k in range(j, d + 1):
                key = exps[:i] + (k,) + exps[i + 1 :]
                out[key] = out.get(key, Fraction(0)) + c * Fraction(comb(k, j), comb(d, j))
        grid = out
    full = {k: grid.get(k, Fraction(0)) for k in itertools.product(*(range(d + 1) for d in degree))}
    return full


def corners_of(box: Box, index: tuple[int, ...], degree: tuple[int, ...]) -> list[Point]:
    """The corners a Bernstein index stands for (none if it is not a corner index). A variable
    the polynomial does not depend on may take any value: its ends and midpoint are tried, so
    that a point can meet an invariant on such variables (c^2 + s^2 = 1 at (1, 0))."""
    choices = []
    for (lo, hi), k, d in zip(box, index, degree):
        if d == 0:
            choices.append((lo, (lo + hi) / 2, hi) if sum(1 for e in degree if e == 0) <= FREE_LIMIT else (lo,))
        elif k == 0:
            choices.append((lo,))
        elif k == d:
            choices.append((hi,))
        else:
            return []
    return list(itertools.product(*choices))


def bounds(poly: Poly, box: Box, degree: tuple[int, ...]) -> tuple[Fraction, Fraction]:
    """An enclosure [min, max] of `poly` over `box`."""
    values = coefficients(poly, box, degree).values()
    return min(values), max(values)


@dataclass(frozen=True, slots=True)
class Maximum:
    """sup of a polynomial over the feasible part of a box: `lower` attained at `point` (a
    feasible point, exactly evaluated), `upper` proved by Bernstein coefficients on `leaves`
    boxes that cover the box (or were shown to hold no feasible point)."""

    lower: Fraction | None
    point: Point | None
    upper: Fraction
    leaves: int

    @property
    def exact(self) -> bool:
        return self.lower is not None and self.lower == self.upper


def split(box: Box, degree: tuple[int, ...]) -> tuple[Box, Box]:
    """Halve the widest side among the variables the polynomial depends on."""
    i = max((j for j, d in enumerate(degree) if d > 0), key=lambda j: box[j][1] - box[j][0], default=0)
    lo, hi = box[i]
    mid = (lo + hi) / 2
    return box[:i] + ((lo, mid),) + box[i + 1 :], box[:i] + ((mid, hi),) + box[i + 1 :]


def maximise(
    poly: Poly, box: Box, feasible: Callable[[Point], bool], empty: Callable[[Box], bool], max_boxes: int = MAX_BOXES
) -> Maximum:
    """Branch and bound: the best feasible corner value below, the largest open coefficient above.

    `feasible(point)` decides exactly whether a point lies in the operating set; `empty(box)`
    may prove that a box holds none (then it is dropped). A box is closed when its bound is at
    most the best value found, or when its largest coefficient is at a feasible corner.
    """
    degree = degrees(poly, len(box))
    lower: Fraction | None = None
    point: Point | None = None
    heap: list[tuple[Fraction, int, Box]] = []
    counter = itertools.count()
    leaves = 0

    def visit(b: Box) -> None:
        nonlocal lower, point, leaves
        if empty(b):
            leaves += 1
            return
        coeffs = coefficients(poly, b, degree)
        top = max(coeffs.values())
        corners = [
            (v, c)
            for k, v in coeffs.items()
            if v > (lower if lower is not None else v - 1)
            for c in corners_of(b, k, degree)
            if feasible(c)
        ]
        centre = tuple((lo + hi) / 2 for lo, hi in b)
        if feasible(centre):
            corners.append((evaluate(poly, centre), centre))
        for value, at in corners:
            if lower is None or value > lower:
                lower, point = value, at
        if lower is not None and top <= lower:
            leaves += 1
            return
        heapq.heappush(heap, (-top, next(counter), b))

    visit(box)
    examined = 1
    while heap and examined < max_boxes:
        top = -heap[0][0]
        if lower is not None and top <= lower:
            break
        _, _, b = heapq.heappop(heap)
        for child in split(b, degree):
            visit(child)
            examined += 1
    open_tops = [-t for t, _, _ in heap if lower is None or -t > lower]
    leaves += len(heap)
    upper = max(open_tops) if open_tops else lower
    if upper is None:  # every box was shown to hold no feasible point
        upper = Fraction(0)
    return Maximum(lower, point, upper, leaves)
