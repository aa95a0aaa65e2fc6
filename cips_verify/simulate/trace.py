"""A recorded certificate trace: what an engine read at each sample, one sample per line.

    # gap (m), one line per sample period
    gap
    20
    17.45

Commas or whitespace separate the coordinates; `#` starts a comment; an optional first line
names the coordinates (in any order). Numbers are read exactly (`17.45` is 349/20), so a replay
decides ties as the mathematics does.
"""

from __future__ import annotations

import re
from fractions import Fraction
from pathlib import Path

from ..errors import UsageError
from ..model import Model


def read_trace(path: Path, model: Model) -> list[tuple[Fraction, ...]]:
    names = [s.name for s in model.symbols]
    order = list(range(len(names)))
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
        if not header_seen and not samples and all(f in names for f in fields):
            if sorted(fields) != sorted(names):
                raise UsageError(f"{path}:{number}: the header names {fields}, the spec's coordinates are {names}")
            order = [fields.index(n) for n in names]
            header_seen = True
            continue
        if len(fields) != len(names):
            raise UsageError(f"{path}:{number}: {len(fields)} values, the spec has {len(names)} coordinates ({', '.join(names)})")
        try:
            values = [Fraction(f) for f in fields]
        except (ValueError, ZeroDivisionError):
            raise UsageError(f"{path}:{number}: {line.strip()!r} is not a list of numbers") from None
        samples.append(tuple(values[i] for i in order))
    if not samples:
        raise UsageError(f"{path}: the trace has no samples")
    return samples
