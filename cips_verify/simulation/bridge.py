"""The crossings of a Brownian bridge: where a path on a grid left A between two grid points.

Time is a grid of steps h. Between two grid points the path is a Brownian bridge: a Brownian
motion with constant drift, pinned at both ends, has the driftless bridge's law. A halfspace
k.x + b >= 0 whose value is a > 0 and b > 0 at the two ends is crossed by that bridge with
probability exp(-2ab / (sigma_k^2 h)), sigma_k = sigma |k|_2 (the reflection principle for the
bridge), and a uniform draw below it counts the crossing. So for one halfspace the per-path exit
indicator has exactly the law of the continuous path's: the rate is unbiased at any step, however
coarse (only the figures need a fine grid). Other shapes:

- a polyhedron: each face's crossing is drawn as above, independently of the others, so a step
  crosses some face with probability 1 - prod(1 - p_i). That is exact when the faces' crossings
  are independent given the ends (orthogonal normals, e.g. a box's x- and y-faces: the bridge's
  coordinates along orthogonal directions are independent); otherwise a pair of faces is off by
  |P(both) - p_i p_j| <= min(p_i, p_j) in one step, which only faces meeting at an acute corner
  near the path make matter.
- a euclidean ball |x - c| <= R: no closed form. The probability drawn is the largest of three
  tangent halfspaces e.(x - c) <= R: e the direction from c to either end, and the reference
  face's (`monte_carlo.Worst.reference`), with one uniform draw for all three (`monte_carlo`).
  Leaving such a halfspace leaves the ball, so this is a lower bound, and a ball's rate may be biased low by the sphere's curvature within
  one step (the bias vanishes as h -> 0, which is why a ball's closed loop gets a finer grid).
  The reference face's own crossing, the same draw below its probability, is exact.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, slots=True, eq=False)
class Faces:
    """Halfspaces k_i.x + b_i >= 0 in doubles; `duals` |k_i|_*, how far a radius rho moves each
    face in (the chance robust region is k_i.x + b_i >= rho |k_i|_*)."""

    normals: np.ndarray  # (m, n)
    offsets: np.ndarray  # (m,)
    duals: np.ndarray  # (m,)

    def values(self, x: np.ndarray) -> np.ndarray:
        """k_i.x + b_i for each state (paths, m), as a sum over the coordinates: a BLAS product
        of a tall (paths, n) matrix with n, m of a few is several times slower."""
        out = self.offsets + x[:, :1] * self.normals[:, 0]
        for i in range(1, x.shape[1]):
            out += x[:, i : i + 1] * self.normals[:, i]
        return out

    def crossing(self, a: np.ndarray, b: np.ndarray, sigma: float, h: float) -> np.ndarray:
        return bridge_crossing(a, b, sigma**2 * self.squares, h)

    @property
    def squares(self) -> np.ndarray:
        """|k_i|_2^2: the noise's variance along each face is sigma^2 |k_i|_2^2 per unit time."""
        return np.einsum("ij,ij->i", self.normals, self.normals)


@dataclass(frozen=True, slots=True, eq=False)
class Ball:
    """|x - c|_2 <= R."""

    center: np.ndarray  # (n,)
    radius: float

    def margin(self, x: np.ndarray) -> np.ndarray:
        return self.radius - np.linalg.norm(x - self.center, axis=1)

    def crossing(self, xa: np.ndarray, xb: np.ndarray, sigma: float, h: float) -> np.ndarray:
        """The larger tangent-halfspace bridge probability (a lower bound: see the module)."""
        ra, rb = xa - self.center, xb - self.center
        best = np.zeros(len(xa))
        for r in (ra, rb):
            size = np.linalg.norm(r, axis=1, keepdims=True)
            e = np.divide(r, size, out=np.zeros_like(r), where=size > 0)  # e = 0: a fixed tangent's value R
            p = bridge_crossing(self.radius - np.sum(e * ra, axis=1), self.radius - np.sum(e * rb, axis=1), sigma**2, h)
            best = np.maximum(best, p)
        return best


def bridge_crossing(a: np.ndarray, b: np.ndarray, variance: np.ndarray | float, h: float) -> np.ndarray:
    """P(a Brownian bridge from margin a to margin b over h, of `variance` per unit time,
    reaches margin 0): exp(-2ab/(variance h)), and 1 where an end is at or past 0."""
    return np.exp(-2.0 * np.maximum(a, 0.0) * np.maximum(b, 0.0) / (variance * h))
