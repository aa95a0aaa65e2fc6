"""A recorded certificate trace: what an engine read at each sample, one sample per line.

    # gap (m), one line per sample period
    gap
    20
    17.45

    t,gap
    0,20
    0.3,17.45

Commas or whitespace separate the coordinates; `#` starts a comment; an optional first line
names the coordinates (in any order) and may name a time column, `t` or `time` (unless that is a
coordinate). The engine reads one sample per sample period, so a time column must be that grid:
t_k = t_0 + k dt exactly, each row the next sample (a gap or a jitter is refused with its line;
a log at another rate must be resampled first, which is a modelling decision, not ours). Numbers
are read exactly (`17.45` is 349/20), so a replay decides ties as the mathematics does.
"""

from __future__ import annotations

import re
from fractions import Fraction
from pathlib import Path

from ..foundation.errors import UsageError
from ..model import Model


TIME_NAMES = ("t", "time")


def read_trace(path: Path, model: Model) -> list[tuple[Fraction, ...]]:
    names = [s.name for s in model.symbols]
    order = list(range(len(names)))
    clock: int | None = None  # the time column's index, if the header names one
    times: list[Fraction] = []
    samples: list[tuple[Fraction, ...]] = []
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise UsageError(f"{path}: cannot read the trace ({exc})") from None
    header_seen = False
    for number, line in enumerate(lines, 1):
        fields = [f for f in re.split(r"[,\s]+", line.split("#", 1)[0].strip()) if f]
        if not fields:
            continue
        timed = [f for f in fields if f in TIME_NAMES and f not in names]
        if not header_seen and not samples and all(f in names for f in fields if f not in timed) and len(timed) <= 1:
            columns = [f for f in fields if f not in timed]
            if sorted(columns) != sorted(names):
                raise UsageError(f"{path}:{number}: the header names {columns}, the spec's coordinates are {names}")
            clock = fields.index(timed[0]) if timed else None
            order = [fields.index(n) for n in names]
            header_seen = True
            continue
        width = len(names) + (clock is not None)
        if len(fields) != width:
            raise UsageError(
                f"{path}:{number}: {len(fields)} values, the spec has {len(names)} coordinates "
                f"({', '.join(names)}){' and the time column' if clock is not None else ''}"
            )
        try:
            values = [Fraction(f) for f in fields]
        except (ValueError, ZeroDivisionError):
            raise UsageError(f"{path}:{number}: {line.strip()!r} is not a list of numbers") from None
        if clock is not None:
            _on_grid(path, number, values[clock], times, Fraction(model.sample_period))
        samples.append(tuple(values[i] for i in order))
    if not samples:
        raise UsageError(f"{path}: the trace has no samples")
    return samples


def _on_grid(path: Path, number: int, t: Fraction, times: list[Fraction], dt: Fraction) -> None:
    """A row's time is the next sample's: t_0 + k dt for the k-th row."""
    if times and t != times[0] + len(times) * dt:
        expected = times[0] + len(times) * dt
        raise UsageError(
            f"{path}:{number}: time {t} is not the next sample: the sample period is {dt} s, so this row "
            f"must be at {expected} (resample the log to one row per sample period)"
        )
    times.append(t)
