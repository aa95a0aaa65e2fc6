"""2-D pictures of an SOS result: A, the exact eroded set, and the certified inner set.

For reading, not for proving: the eroded set's boundary is drawn from g(x + u) minimised over
a fixed ring and disk of displacements (|u| <= r), so it can sit a hair outside the true one.
matplotlib is imported inside the function (it is an optional extra, `plots`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..foundation.errors import optional
from .certificate import Certificate
from .volume import evaluator

RING = 96  # displacement directions sampled for the eroded set's picture


def plot_2d(certificate: Certificate, path: str | Path, resolution: int = 240, title: str = "") -> Path:
    optional("matplotlib", "an SOS picture").use("Agg")
    plt = optional("matplotlib.pyplot", "an SOS picture")

    claim = certificate.claim
    if len(claim.coordinates) != 2:
        raise ValueError(f"plot_2d draws 2-D sets; this one has {len(claim.coordinates)} coordinates")
    (cx, cy), (hx, hy) = ([float(c) for c in certificate.center], [float(h) for h in certificate.halfwidth])
    xs, ys = np.meshgrid(np.linspace(cx - hx, cx + hx, resolution), np.linspace(cy - hy, cy + hy, resolution))
    grid = np.column_stack([xs.ravel(), ys.ravel()])
    g = evaluator(claim.constraint)
    r = float(claim.radius)
    angles = np.linspace(0, 2 * np.pi, RING, endpoint=False)
    ring = np.column_stack([np.cos(angles), np.sin(angles)])
    if claim.norm == "max":
        ring = ring / np.abs(ring).max(axis=1, keepdims=True)
    shifts = r * np.vstack([ring, 0.5 * ring, [[0.0, 0.0]]])
    eroded = np.min([g(grid + s) for s in shifts], axis=0)
    inner = np.min([evaluator(t)(grid) for t in claim.region], axis=0)
    fig, ax = plt.subplots(figsize=(7, 7 * hy / hx if hx else 7))
    shape = xs.shape
    ax.contourf(xs, ys, inner.reshape(shape), levels=[0, np.inf], colors=["#8fd18f"], alpha=0.8)
    ax.contour(xs, ys, g(grid).reshape(shape), levels=[0], colors=["black"], linewidths=1.5)
    ax.contour(xs, ys, eroded.reshape(shape), levels=[0], colors=["#c03030"], linewidths=1.2, linestyles="--")
    ax.set_xlabel(claim.coordinates[0])
    ax.set_ylabel(claim.coordinates[1])
    ax.set_aspect("equal")
    ax.set_title(title or f"A (black), A (-) {r:g} (red, dashed), certified inner set (green)")
    out = Path(path)
    fig.savefig(out, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return out
