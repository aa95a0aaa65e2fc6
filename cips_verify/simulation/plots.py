"""Figures like the paper's Figs 2 and 3 (which it left empty): one per policy, the certificate
against time with A's boundary, the sound robust region, the policy's own region, the samples
read, the requests and the regeneration instants (diamonds, as the paper's caption has them).

For a 1-D space the certificate itself is drawn; in more dimensions, its signed distance to the
boundary of A. matplotlib is imported only here, and only when a figure is asked for (the
`plots` extra); the engine never needs it.
"""

from __future__ import annotations

import re
from pathlib import Path
import numpy as np
import sympy

from ..foundation.errors import UsageError, optional
from ..model import Model
from .arith import FLOAT
from .engine import Run
from .geometry import Admissible, Region
from .policies import ClosedLoop

_POINTS = 2000  # curve resolution per figure


def _levels(model: Model, constraints: tuple[sympy.Expr, ...]) -> list[float]:
    """Where 1-D constraints change sign: the thresholds to draw."""
    x = model.symbols[0]
    return sorted(float(sympy.N(r, 20)) for c in constraints for r in sympy.solve(c, x) if r.is_real)


def _curve(run: Run, a: Admissible, until: int, one_d: bool) -> tuple[np.ndarray, np.ndarray]:
    step = max(1, until // _POINTS)
    ts: list[np.ndarray | list[float]] = []
    ys: list[np.ndarray | list[float]] = []
    starts = run.starts[run.starts < until]
    ends = np.append(run.starts[1:], run.clock.window)[: len(starts)]
    for start, end in zip(starts, np.minimum(ends, until)):
        ticks = np.append(np.arange(start, end, step), end)
        ys.append(_height(run, a, np.full(len(ticks), start), ticks, one_d))
        ts.append(ticks * float(run.clock.quantum))
        ts.append([np.nan])
        ys.append([np.nan])
    return np.concatenate(ts), np.concatenate(ys)


def _height(run: Run, a: Admissible, owners: np.ndarray, ticks: np.ndarray, one_d: bool) -> np.ndarray:
    values = run.scenario.positions(owners, ticks, FLOAT)
    if one_d:
        return np.broadcast_to(np.asarray(values[0], dtype=float), ticks.shape)
    return np.min([np.broadcast_to(a.distance(j, values, FLOAT), ticks.shape) for j in range(len(a.distances))], axis=0)


def _slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


def figure(run: Run, model: Model, a: Admissible, sound: Region | None, margin: float | None, until_s: float, path: Path) -> None:
    """Write one figure; the format follows the file's suffix (.png or .svg)."""
    optional("matplotlib", "simulate --plot").use("Agg")
    pyplot = optional("matplotlib.pyplot", "simulate --plot")

    until = min(run.clock.window, int(until_s / float(run.clock.quantum)))
    one_d = len(model.symbols) == 1
    fig, ax = pyplot.subplots(figsize=(10.5, 4.2))
    t, y = _curve(run, a, until, one_d)
    ax.plot(t, y, color="black", linewidth=1.2, label="certificate" if one_d else "distance to the boundary of A")
    q = float(run.clock.quantum)
    if one_d:
        for i, level in enumerate(_levels(model, tuple(p.expr for p in model.pieces))):
            ax.axhline(level, color="tab:red", linewidth=1.5, label="boundary of A" if i == 0 else None)
        if sound is not None:
            for i, level in enumerate(_levels(model, sound.constraints)):
                ax.axhline(level, color="tab:blue", linestyle=":", label="sound robust region" if i == 0 else None)
        if isinstance(run.policy, ClosedLoop) and (sound is None or run.policy.region.constraints != sound.constraints):
            for i, level in enumerate(_levels(model, run.policy.region.constraints)):
                ax.axhline(level, color="tab:orange", linestyle="--", label="policy's region" if i == 0 else None)
    else:
        ax.axhline(0, color="tab:red", linewidth=1.5, label="boundary of A")
        if margin is not None:
            ax.axhline(margin, color="tab:blue", linestyle=":", label="sound robust region (distance r)")
    if isinstance(run.policy, ClosedLoop):
        ticks = np.arange(0, until, run.clock.sample)
        owners = run.starts[np.searchsorted(run.starts, ticks, side="right") - 1]
        ax.plot(ticks * q, _height(run, a, owners, ticks, one_d), ".", color="tab:gray", markersize=4, label="samples")
    shown = run.requests[run.requests < until]
    for i, tick in enumerate(shown):
        ax.axvline(tick * q, color="tab:purple", linestyle="--", linewidth=0.7, label="requests" if i == 0 else None)
    lands = run.starts[1:][(run.starts[1:] <= until)]
    if len(lands):
        before = run.starts[:-1][(run.starts[1:] <= until)]
        ax.plot(lands * q, _height(run, a, before, lands, one_d), "D", color="tab:green", markersize=5, label="regenerations")
    unit = dict(model.spec.space.units).get(model.symbols[0].name, "") if one_d else ""
    ax.set_xlabel("t (s)")
    ax.set_ylabel(f"{model.symbols[0].name}{f' ({unit})' if unit else ''}" if one_d else "signed distance to the boundary of A")
    ax.set_title(
        f"{model.name}: {run.policy.label}\n{run.scenario.name}, {run.interventions} interventions over the run", fontsize=10
    )
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    pyplot.close(fig)


def figures(
    runs: list[Run],
    model: Model,
    a: Admissible,
    sound: Region | None,
    margin: float | None,
    directory: Path,
    formats: tuple[str, ...],
    until_s: float,
) -> list[Path]:
    """One figure per run and format. `margin`: the erosion radius r, drawn as the robust region's
    distance from the boundary of A when every constraint shares it (more than one dimension)."""
    optional("matplotlib", "simulate --plot")  # before the directory is made
    directory.mkdir(exist_ok=True)  # the command line has checked that its parent exists
    out: list[Path] = []
    for run in runs:
        stem = f"{_slug(model.name)}-{_slug(run.scenario.name)}-{run.policy.name}"
        for fmt in formats:
            figure(run, model, a, sound, margin, until_s, directory / f"{stem}.{fmt}")
            out.append(directory / f"{stem}.{fmt}")
    return out


def formats(text: str) -> tuple[str, ...]:
    chosen = tuple(f.strip().lower() for f in text.split(",") if f.strip())
    bad = [f for f in chosen if f not in ("png", "svg")]
    if bad or not chosen:
        raise UsageError(f"--plot-format {text!r}: choose png, svg or png,svg")
    return chosen
