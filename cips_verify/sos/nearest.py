"""A numeric estimate of the distance from a point to the outside of one constraint: a hint.

dist(x0, {p < 0}) in the space's norm, for a polynomial p with p(x0) > 0: rays from x0 in many
directions give a first sign change of p each (a cheap global screen of a non-convex set), and
the best few are refined by a local search over directions (numpy only: scipy.optimize costs
more to import than the search takes). Nothing
here is evidence: `distance.py` turns the estimate into an exact certificate below it and an
exact witness above it, and either may fail (then the bracket is wider or unknown). Floats only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.norms import norm_type
from .certificate import Terms

RAYS = 768  # directions of the screen (half random, half a fixed lattice where n = 2)
STEPS = 240  # samples along each ray
REFINED = 2  # best rays refined by the local search
CHUNK = 2**16  # term values held at once by `evaluator` (512 KiB: in the cache)


@dataclass(frozen=True, slots=True)
class Estimate:
    """The nearest point found outside {p >= 0}: x0 + u, at norm `distance`."""

    distance: float
    displacement: np.ndarray


def evaluator(p: Terms):
    """p at many points at once (memory: points x degree, and terms x CHUNK).

    Each term's factors are gathered for all terms at once (one fancy index per factor slot,
    at most the degree), then the terms are summed in order: the same floating-point
    operations, in the same order, as a loop over the terms, at a fraction of the numpy calls
    (the ray screen and the bisections call it ~15000 times; at 24-D, 325 terms, that loop
    took 55 s). The same floats matter: the local search is chaotic, and one ulp in a
    bisection once led it to a nearest point 5 % farther (10-D peanut's inner set)."""
    degree = max((max(m) for m, _ in p), default=0)
    factors = [[(i, e) for i, e in enumerate(m) if e] for m, _ in p]
    width = max((len(f) for f in factors), default=0)
    variable = np.zeros((len(p), width), dtype=int)
    exponent = np.zeros((len(p), width), dtype=int)  # exponent 0 picks the ones: an empty slot
    for k, factor in enumerate(factors):
        for slot, (i, e) in enumerate(factor):
            variable[k, slot], exponent[k, slot] = i, e
    coefficients = np.array([float(c) for _, c in p])

    def f(points: np.ndarray) -> np.ndarray:
        out = np.zeros(len(points))
        step = max(1, CHUNK // max(len(p), 1))
        for start in range(0, len(points), step):
            chunk = np.ascontiguousarray(points[start : start + step].T)
            powers = [np.ones_like(chunk)]
            for _ in range(degree):
                powers.append(powers[-1] * chunk)
            table = np.stack(powers)  # (degree + 1, n, points): a factor is one contiguous row
            terms = np.repeat(coefficients[:, None], chunk.shape[1], axis=1)
            for slot in range(width):
                terms *= table[exponent[:, slot], variable[:, slot]]
            total = out[start : start + step]
            for row in terms:  # in order, not numpy's pairwise sum: the very floats of a loop over the terms
                total += row
        return out

    return f


def norm_of(u: np.ndarray, kind: str, weights: np.ndarray | None) -> float:
    """|u| in floats in the norm named `kind` (weights: a quadratic norm's form, None: identity)."""
    return float(norm_type(kind).numeric(u, weights))


def estimate(
    p: Terms, point: tuple[float, ...], kind: str, weights: np.ndarray | None, reach: float, seed: int = 0
) -> Estimate | None:
    """The nearest point of {p < 0} within `reach` of `point`, or None when none was seen."""
    return nearest_negative(evaluator(p), point, kind, weights, reach, seed)


def nearest_negative(
    f, point: tuple[float, ...], kind: str, weights: np.ndarray | None, reach: float, seed: int = 0
) -> Estimate | None:
    """`estimate` for any vectorised function f: the nearest point where f < 0."""
    n = len(point)
    x0 = np.array(point, dtype=float)
    directions = _directions(n, kind, weights, np.random.default_rng(seed))
    steps = np.linspace(0.0, reach, STEPS + 1)[1:]
    samples = x0[None, None, :] + steps[None, :, None] * directions[:, None, :]
    values = f(samples.reshape(-1, n)).reshape(len(directions), STEPS)
    negative = values < 0
    hit = negative.any(axis=1)
    if not hit.any():
        return None
    first = np.where(hit, negative.argmax(axis=1), STEPS)
    order = np.argsort(first)[:REFINED]
    best: Estimate | None = None
    for k in order:
        if not hit[k]:
            continue
        lo = steps[first[k] - 1] if first[k] > 0 else 0.0
        hi = steps[first[k]]
        for _ in range(60):  # bisection on the ray: p(x0 + lo d) >= 0 > p(x0 + hi d)
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if f((x0 + mid * directions[k])[None, :])[0] >= 0 else (lo, mid)
        start = hi * directions[k]
        found = _refine(f, x0, start, kind, weights)
        for u in (start, found):
            if u is not None and f((x0 + u)[None, :])[0] < 0:
                d = norm_of(u, kind, weights)
                if best is None or d < best.distance:
                    best = Estimate(d, u)
    return best


def _directions(n: int, kind: str, weights: np.ndarray | None, rng) -> np.ndarray:
    """Unit vectors of the norm: random ones, plus a fine circle in 2-D and the axes."""
    parts = [rng.normal(size=(RAYS, n))]
    if n == 2:
        angles = np.linspace(0, 2 * np.pi, RAYS, endpoint=False)
        parts.append(np.stack([np.cos(angles), np.sin(angles)], axis=1))
    parts.append(np.vstack([np.eye(n), -np.eye(n)]))
    d = np.vstack(parts)
    scale = np.array([norm_of(v, kind, weights) for v in d])
    return d / scale[:, None]


def local(
    f,
    point: np.ndarray,
    direction: np.ndarray,
    kind: str,
    weights: np.ndarray | None,
    reach: float,
    step: float = 0.01,
    finest: float = 1e-9,
) -> Estimate | None:
    """The nearest point where f < 0 found by the local search alone, from a guessed direction
    (when the previous answer of a nearby question is known); None when that ray never hits."""
    d = direction / norm_of(direction, kind, weights)
    hit = first_hits(f, point, d[None, :], reach)[0]
    if not np.isfinite(hit):
        return None
    u = _refine(f, point, hit * d, kind, weights, step, finest)
    return None if u is None else Estimate(norm_of(u, kind, weights), u)


def _refine(
    f, x0: np.ndarray, start: np.ndarray, kind: str, weights: np.ndarray | None, step: float = 0.1, finest: float = 1e-9
) -> np.ndarray | None:
    """A local search over directions for the nearest first hit, from `start`: perturbed
    directions (renormalised in the norm) replace the best when their ray hits {p < 0} sooner,
    and the step shrinks when none does. Gradient-free, so kinks of the max and sum norms are
    fine; the distance is accurate to about the square of the last step."""
    n = len(x0)
    rng = np.random.default_rng(1)
    best_d = start / norm_of(start, kind, weights)
    best_r = norm_of(start, kind, weights)
    while step > finest:
        trial = best_d[None, :] + step * rng.normal(size=(4 * n, n))
        trial /= np.array([norm_of(v, kind, weights) for v in trial])[:, None]
        hits = first_hits(f, x0, trial, best_r)
        k = int(np.argmin(hits))
        if hits[k] < best_r:
            best_d, best_r = trial[k], hits[k]
        else:
            step /= 4
    return best_r * best_d


def first_hits(f, starts: np.ndarray, directions: np.ndarray, limit: float) -> np.ndarray:
    """Per ray (starts[k] or one start for all, directions[k]), the first t <= limit with
    p(start + t d) < 0 (a scan, then bisection on all rays at once); inf if none."""
    starts = np.broadcast_to(starts, directions.shape)
    ts = np.linspace(0.0, limit, 65)[1:]
    values = f((starts[:, None, :] + ts[None, :, None] * directions[:, None, :]).reshape(-1, directions.shape[1]))
    negative = values.reshape(len(directions), len(ts)) < 0
    out = np.full(len(directions), np.inf)
    found = np.flatnonzero(negative.any(axis=1))
    if not len(found):
        return out
    j = negative[found].argmax(axis=1)
    lo, hi = np.where(j > 0, ts[np.maximum(j - 1, 0)], 0.0), ts[j]
    d, x = directions[found], starts[found]
    for _ in range(55):  # p(x + lo d) >= 0 > p(x + hi d)
        mid = (lo + hi) / 2
        inside = f(x + mid[:, None] * d) >= 0
        lo, hi = np.where(inside, mid, lo), np.where(inside, hi, mid)
    out[found] = hi
    return out
