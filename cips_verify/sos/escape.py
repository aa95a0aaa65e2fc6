"""A sample and a drift that leave A, looked for in floats and kept only when exact.

A claimed region is unsound when some sample p in it and some drift u with |u| <= r have
g(p + u) < 0 for a constraint g >= 0 of A. The search tries each candidate sample (rational
points of the claim) against a fixed set of directions, refines the most promising pair by
small turns of the direction, and then writes u as a short rational vector scaled just inside
the radius. Only a pair that passes the exact checks (`within`: |u| <= r, `outside`: g(p + u)
< 0, both decided by the caller's exact arithmetic) is returned: the floats only choose
where to look, so a search that finds nothing refutes nothing.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from fractions import Fraction

import sympy

from ..model.norms import Norm, Quadratic
from .certificate import Terms
from .containment import grid

Point = tuple[sympy.Rational, ...]
TURNS = 60  # refinement steps of the best direction
KEPT = 4  # sample-direction pairs refined


def _directions(n: int):
    import numpy as np

    return np.array(grid(n), dtype=float)


def _sizes(norm: Norm):
    """|v| in floats for a stack of vectors (coordinates along axis 0), the norm's matrix read once."""
    import numpy as np

    if not isinstance(norm, Quadratic):
        return norm.magnitudes
    matrix = np.array(norm.matrix.evalf(20).tolist(), dtype=float)
    return lambda vectors: norm.numeric(np.asarray(vectors, dtype=float), matrix)


def _floats(g: Terms):
    import numpy as np

    monomials = np.array([m for m, _ in g], dtype=float)
    coefficients = np.array([float(c) for _, c in g])

    def value(points):
        return (np.prod(points[:, None, :] ** monomials[None, :, :], axis=2) * coefficients).sum(axis=1)

    return value


def search(
    g: Terms,
    starts: tuple[Point, ...],
    norm: Norm,
    radius: sympy.Expr,
    within: Callable[[Point, sympy.Expr], bool],
    outside: Callable[[Point], bool],
) -> tuple[Point, Point] | None:
    """(p, u): p one of `starts`, `within(u, radius)` and `outside(p + u)` both exactly true."""
    import numpy as np

    if not starts or not g:
        return None
    n = len(starts[0])
    value = _floats(g)
    r = float(radius)
    size = _sizes(norm)
    directions = _directions(n)
    directions /= size(directions.T)[:, None]
    pairs = []
    for p in starts:
        base = np.array([float(v) for v in p])
        scores = value(base + r * directions)
        best = int(np.argmin(scores))
        pairs.append((float(scores[best]), p, directions[best]))
    pairs.sort(key=lambda t: t[0])
    for _, p, d in pairs[:KEPT]:
        d = _refine(value, np.array([float(v) for v in p]), d, r, size)
        found = _exact(p, d, radius, norm, within, outside)
        if found is not None:
            return found
    return None


def _refine(value, base, d, r: float, size):
    """Small turns of d that lower g(base + r d), halving the step when none does."""
    step, n = 0.25, len(d)
    best = float(value((base + r * d)[None, :])[0])
    for _ in range(TURNS):
        improved = False
        for i, s in itertools.product(range(n), (1.0, -1.0)):
            trial = d.copy()
            trial[i] += s * step
            length = float(size(trial[:, None])[0])
            if length == 0:
                continue
            trial /= length
            score = float(value((base + r * trial)[None, :])[0])
            if score < best:
                best, d, improved = score, trial, True
        if not improved:
            step /= 2
    return d


def _exact(p: Point, d, radius: sympy.Expr, norm: Norm, within, outside) -> tuple[Point, Point] | None:
    """u = a short rational copy of d, scaled to the largest rational of a few digits that keeps
    |u| <= radius exactly; the fewest digits that still leave A first."""
    for digits in (2, 3, 4, 6, 9, 12):
        v = tuple(sympy.Rational(Fraction(round(float(c), digits)).limit_denominator(10**digits)) for c in d)
        size = norm.value(v)
        if size == 0:
            continue
        scale = sympy.Rational(sympy.floor(radius / size * 10**digits), 10**digits)
        u = tuple(sympy.expand(scale * c) for c in v)
        if within(u, radius) and outside(tuple(a + b for a, b in zip(p, u))):
            return p, u
    return None
