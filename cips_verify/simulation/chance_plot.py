"""The figure of `simulate --monte-carlo --plot FILE`: sample paths of the worst case against A's
boundary, the chance robust region and the proved times, in the look of `plots` (the same size,
colours, legend at the right and grid).

The value drawn is the reference face's (`chance.Case`): in 1-D the certificate itself, with the
boundary at the face's level; in more dimensions the distance to the face in the space's norm,
(k.x + b)/|k|_*, or a ball's margin R - |x - c|, with the boundary at 0. The paths run past the
open loop's effect to the time the exact-law check uses (where about 1% of lives cross).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from ..foundation.errors import UsageError, optional
from ..foundation.numbers import show
from ..stochastic.model import rational
from .chance import figure_stream
from .chance_case import Case, measurable_time, open_loop_life
from .monte_carlo import open_loop

PATHS = 50
STEPS = 400
SUFFIXES = (".png", ".svg")


def require_suffix(path: Path) -> None:
    if path.suffix.lower() not in SUFFIXES:
        raise UsageError(f"--plot {path}: with --monte-carlo, a figure file ending in .png or .svg")


def _heights(case: Case, states: np.ndarray) -> tuple[np.ndarray, float, float | None]:
    """The value drawn (steps + 1, paths), A's boundary on that scale, and the chance robust
    region's (None when A (-) rho is empty)."""
    w, rho = case.worst, float(rational(case.chance.radius.proved.at))
    flat = states.reshape(-1, states.shape[-1])
    if w.ball is not None:
        margin = w.ball.margin(flat)
        return margin.reshape(states.shape[:2]), 0.0, rho if rho < w.ball.radius else None
    j = w.reference
    k, b, dual = w.faces.normals[j], w.faces.offsets[j], w.faces.duals[j]
    if len(k) == 1:  # the certificate; the face k x + b >= 0 meets 0 at -b/k and R's at (rho |k| - b)/k
        return states[:, :, 0], -b / k[0], (rho * dual - b) / k[0]
    return (w.faces.values(flat)[:, j] / dual).reshape(states.shape[:2]), 0.0, rho


def figure(case: Case, seed: int, path: Path) -> None:
    """Write the figure; the format follows the file's suffix."""
    optional("matplotlib", "simulate --plot").use("Agg")
    pyplot = optional("matplotlib.pyplot", "simulate --plot")
    model, chance = case.model, case.chance
    request, effect, reaches = open_loop_life(case)
    tau = float(rational(chance.horizon.proved.at))
    measured, p = measurable_time(case.reference)
    until = max(float(measured), float(effect))
    exits = open_loop(case.worst, until, STEPS, PATHS, figure_stream(seed), keep=PATHS)
    assert exits.trace is not None  # kept: keep=PATHS
    heights, boundary, robust = _heights(case, exits.trace)
    t = np.linspace(0.0, until, STEPS + 1)
    one_d = len(model.symbols) == 1
    fig, ax = pyplot.subplots(figsize=(10.5, 4.2))
    for i in range(PATHS):
        ax.plot(t, heights[:, i], color="black", linewidth=0.5, alpha=0.35, label="sample paths" if i == 0 else None)
    drift = _heights(case, (case.worst.start + np.outer(t, case.worst.velocity))[:, None, :])[0][:, 0]
    ax.plot(t, drift, color="black", linestyle="--", linewidth=1.2, label="the adversary's drift without noise")
    ax.axhline(boundary, color="tab:red", linewidth=1.5, label="boundary of A")
    if robust is not None:
        ax.axhline(robust, color="tab:blue", linestyle=":", label="chance robust region (closed loop)")
    ax.axvline(tau, color="tab:red", linestyle="--", linewidth=0.9, label="tau* (P(leave A) <= risk)")
    if reaches:
        ax.axvline(float(request), color="tab:purple", linestyle="--", linewidth=0.7, label="trigger (request)")
    at = min(int(np.searchsorted(t, float(effect))), STEPS)
    ax.plot(
        [float(effect)],
        [drift[at]],
        "D",
        color="tab:green",
        markersize=6,
        label="its effect" if reaches else "effect of a request at the reset",
    )
    ax.axvline(float(measured), color="tab:gray", linestyle="-.", linewidth=0.9, label=f"exact-law check (P = {float(p.hi):.3g})")
    unit = dict(model.spec.space.units).get(model.symbols[0].name, "") if one_d else ""
    ax.set_xlabel("t (s)")
    ax.set_ylabel(
        f"{model.symbols[0].name}{f' ({unit})' if unit else ''}"
        if one_d
        else f"distance to {'the boundary of A' if case.worst.ball is not None else repr(case.reference.text)}"
    )
    sigma = show(rational(case.sigma))
    ax.set_title(
        f"{model.name}: Monte Carlo, {PATHS} of the worst case's paths (seed {seed})\n"
        f"the adversary {case.adversary}, plus {sigma}*W; {exits.leaves} of {PATHS} leave A by {until:.3g} s",
        fontsize=10,
    )
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    pyplot.close(fig)
