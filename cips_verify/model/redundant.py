"""Admissible halfspaces that a parallel, tighter one implies, left out before anything is proved.

a.x + b >= 0 implies c.x + d >= 0 when c = lam a and d >= lam b for some lam > 0, so A is the
same set without the second. When every constraint has the one global drift bound and the
space has no domain, everything the pipeline proves is a property of the set A and that bound:
erosion distributes over intersection exactly (correction E7) and the second constraint's erosion,
c.x + d - r |c|_* >= 0 with |c|_* = lam |a|_*, is implied by the first's, so the robust region,
the horizons and the trigger are the same with or without it. The obligations then ask about
the constraints that remain: 10^4 bounds of a 1-D spec are two (for speed). With a domain, a
constraint's own drift (correction E5) or dynamics, nothing is left out: there the erosions are not
all of this one form. The kernel leaves out the same constraints by its own reading
(cips_kernel/redundant.py), so a certificate is judged against the same list.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from ..spec.types import Spec
from .shapes import Halfspace, Shape


@dataclass(frozen=True, slots=True)
class Implied:
    """Spec entry `index` is implied by spec entry `by` (both halfspaces, `by` the tighter)."""

    index: int
    by: int


def binding(spec: Spec, shapes: tuple[Shape, ...]) -> tuple[tuple[int, ...], tuple[Implied, ...]]:
    """The spec entries to keep (in spec order) and the implied ones left out.

    Per direction a/|a_j| (a_j the first non-zero coefficient) the halfspace with the least
    offset b/|a_j| is kept, the first of equals; every other one of that direction is implied.
    """
    if spec.space.domain or spec.dynamics is not None or any(e.drift is not None for e in spec.admissible):
        return tuple(range(len(shapes))), ()
    tightest: dict[tuple[sympy.Rational, ...], tuple[sympy.Rational, int]] = {}
    for index, shape in enumerate(shapes):
        key = _direction(shape)
        if key is None:
            continue
        direction, offset = key
        if direction not in tightest or offset < tightest[direction][0]:
            tightest[direction] = (offset, index)
    kept, implied = [], []
    for index, shape in enumerate(shapes):
        key = _direction(shape)
        by = index if key is None else tightest[key[0]][1]
        if by == index:
            kept.append(index)
        else:
            implied.append(Implied(index, by))
    return tuple(kept), tuple(implied)


def _direction(shape: Shape) -> tuple[tuple[sympy.Rational, ...], sympy.Rational] | None:
    """(a / |a_j|, b / |a_j|) of a halfspace a.x + b >= 0 with rational coefficients, else None."""
    if not isinstance(shape, Halfspace) or not all(c.is_Rational for c in (*shape.normal, shape.offset)):
        return None
    scale = abs(next(c for c in shape.normal if c != 0))
    return tuple(c / scale for c in shape.normal), shape.offset / scale
