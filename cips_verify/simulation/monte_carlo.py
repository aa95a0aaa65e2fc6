"""Monte Carlo of a stochastic spec's worst case: seeded, vectorised paths of
x(s) = x0 + v s + sigma W_s (W a standard Brownian motion in R^n, v the adversary's constant
velocity), an empirical check of the chance quantities `check` proves (cips_verify/stochastic),
independent of their enclosures. Evidence, not a proof.

Time is a grid of steps h; between two grid points each path is a Brownian bridge, and its
crossings are drawn there with the probabilities of `bridge.py` (exact for a halfspace at any
step; what a polyhedron and a ball get is said there).

Every worst case carries a reference face whose 1-D law is exact (`chance_case.Reference`): the
face the adversary drives at, or a ball's tangent face at the reset's direction, which the
radial adversary crosses with exactly the first-passage probability.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from .bridge import Ball, Faces

CHUNK = 1 << 16  # paths stepped together: 65536 x n doubles per array


@dataclass(frozen=True, slots=True, eq=False)
class Worst:
    """The worst case in doubles. A is `faces` (a polyhedron), or `ball` with `faces` its
    tangent face at the reset's direction (crossing it leaves the ball too). `reference` is the
    index in `faces` of the face with the exact law."""

    start: np.ndarray  # (n,)
    velocity: np.ndarray  # (n,)
    sigma: float
    faces: Faces
    ball: Ball | None
    reference: int

    def inside(self, x: np.ndarray, rho: float) -> np.ndarray:
        """Whether each state lies in the chance robust region A (-) rho."""
        if self.ball is not None:
            return self.ball.margin(x) >= rho
        return np.all(self.faces.values(x) >= rho * self.faces.duals, axis=1)


@dataclass(frozen=True, slots=True)
class Exits:
    """Of `paths` lives: how many left A, how many crossed the reference face, how many were
    cut at the window's end still unregenerated (closed loop only); `trace`, the first paths'
    states on the grid (steps + 1, kept, n), for figures."""

    paths: int
    leaves: int
    reference: int
    unended: int = 0
    trace: np.ndarray | None = None


def _step(
    worst: Worst, x: np.ndarray, h: float, rng: np.random.Generator, bridged: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One step of every path: the new states, the faces crossed (paths, m), and whether each
    path crossed anything (a face or the ball) within the step."""
    y = x + worst.velocity * h + worst.sigma * np.sqrt(h) * rng.standard_normal(x.shape)
    a, b = worst.faces.values(x), worst.faces.values(y)
    if not bridged:
        crossed = b <= 0
        out = np.asarray(crossed.any(axis=1))
        return y, crossed, out | (worst.ball.margin(y) <= 0) if worst.ball is not None else out
    p = worst.faces.crossing(a, b, worst.sigma, h)
    if worst.ball is None:
        crossed = rng.random(a.shape) < p
        return y, crossed, np.asarray(crossed.any(axis=1))
    # one draw for the ball and its tangent face: the face is crossed below p, the ball below the
    # larger of p and the ball's own tangents, so a crossing of the face is one of the ball and
    # the step's exit probability stays a lower bound of the ball's
    u = rng.random(len(x))
    return y, (u < p[:, 0])[:, None], u < np.maximum(p[:, 0], worst.ball.crossing(x, y, worst.sigma, h))


def _chunks(paths: int) -> Iterator[int]:
    for first in range(0, paths, CHUNK):
        yield min(CHUNK, paths - first)


def open_loop(
    worst: Worst, life: float, steps: int, paths: int, rng: np.random.Generator, *, bridged: bool = True, keep: int = 0
) -> Exits:
    """Lives of one length from the reset (a request whose regeneration takes effect at `life`)."""
    if steps < 1 or paths < 1 or not life > 0:
        raise ValueError("a Monte Carlo run needs a positive life, steps and paths")
    h = life / steps
    leaves = reference = 0
    trace = None
    for size in _chunks(paths):
        x = np.tile(worst.start, (size, 1))
        left = np.zeros(size, dtype=bool)
        ref = np.zeros(size, dtype=bool)
        kept = [x[:keep].copy()] if trace is None and keep else None
        for _ in range(steps):
            x, crossed, out = _step(worst, x, h, rng, bridged)
            left |= out
            ref |= crossed[:, worst.reference]
            if kept is not None:
                kept.append(x[:keep].copy())
        leaves += int(left.sum())
        reference += int(ref.sum())
        if kept is not None:
            trace = np.stack(kept)
    return Exits(paths, leaves, reference, trace=trace)


@dataclass(frozen=True, slots=True)
class Loop:
    """The runtime engine on a step grid that repeats every sample period: `period` holds the
    steps' lengths within one (they sum to dt, and every path shares them: the requests fall on
    samples). The engine samples every len(period) steps since the reset and requests at the
    first sample outside A (-) rho; the regeneration takes effect `delay` steps later (the
    life's end); a life still unregenerated after `window` steps is cut there."""

    rho: float
    period: tuple[float, ...]
    delay: int
    window: int


def closed_loop(worst: Worst, loop: Loop, paths: int, rng: np.random.Generator) -> Exits:
    """Lives under the closed loop: each path is stepped until its regeneration takes effect.
    Only the live paths are stepped (the array shrinks as lives end)."""
    leaves = reference = unended = 0
    sample = len(loop.period)
    for size in _chunks(paths):
        x = np.tile(worst.start, (size, 1))
        left = np.zeros(size, dtype=bool)
        ref = np.zeros(size, dtype=bool)
        end = np.full(size, loop.window)  # the step at which each life ends
        requested = np.zeros(size, dtype=bool)
        live = np.arange(size)
        step = 0
        while len(live) and step < loop.window:
            x, crossed, out = _step(worst, x, loop.period[step % sample], rng, True)
            left[live] |= out
            ref[live] |= crossed[:, worst.reference]
            step += 1
            if step % sample == 0:
                fresh = ~requested[live] & ~worst.inside(x, loop.rho)
                requested[live[fresh]] = True
                end[live[fresh]] = step + loop.delay
            going = end[live] > step
            live, x = live[going], x[going]
        leaves += int(left.sum())
        reference += int(ref.sum())
        unended += int((~requested).sum())
    return Exits(paths, leaves, reference, unended)
