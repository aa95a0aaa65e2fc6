"""`simulate SPEC --replay REPORT.json`: a refutation's trace run through the runtime engine.

The JSON report of `check` (or its certificate's obligation) records each escape counterexample
as a trace: the state at instants of the sample grid, and the state when the regeneration lands
(`obligations.trace.escape_steps`). Replaying it answers what a reviewer asks of a
counterexample: does the engine really behave so on it? The states at the sample instants are
handed to the engine's own decision function (`engine.requests`, the same code `simulate` and
the C export are held to) with the region the escape starts in as its policy; the replay then
reads the state at each request's landing and says where the trace leaves A. Everything is
exact: the trace's numbers are the report's exact strings.
"""

from __future__ import annotations

import functools
import json
import math
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import sympy

from ..foundation.errors import UsageError
from ..model import Model
from .engine import requests

ESCAPES = ("claims.robust_region", "sampling.latency_safety")


@dataclass(frozen=True, slots=True)
class Row:
    t: Fraction
    state: tuple[Fraction, ...]
    in_region: bool | None  # None: not a sample instant
    event: str  # what the engine did there
    in_a: bool


@dataclass(frozen=True, slots=True)
class Replay:
    obligation: str
    rows: tuple[Row, ...]
    leaves_at: Fraction | None  # the first instant outside A before a regeneration lands
    landing: Fraction | None  # when the engine's first regeneration lands


def _traces(path: Path) -> list[tuple[str, list[dict]]]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise UsageError(f"{path}: not a JSON report of cips-verify check ({exc})") from None
    reports = data.get("reports", [data]) if isinstance(data, dict) else []
    found = [
        (o["id"], o["trace"])
        for r in reports
        if isinstance(r, dict)
        for o in r.get("obligations", [])
        if isinstance(o, dict) and o.get("id") in ESCAPES and isinstance(o.get("trace"), list)
    ]
    if not found:
        raise UsageError(
            f"{path}: no counterexample trace to replay (a JSON report of `check --format json` whose "
            "claims.robust_region or sampling.latency_safety is refuted has one)"
        )
    return found


def _exact(text: object, where: str) -> Fraction:
    try:
        return Fraction(str(text))
    except (ValueError, ZeroDivisionError):
        raise UsageError(f"{where}: {text!r} is not an exact number") from None


def _region(model: Model, obligation: str, robust: tuple[sympy.Expr, ...] | None) -> tuple[sympy.Expr, ...]:
    if obligation == "claims.robust_region":
        claim = next((c for c in model.spec.claims if c.kind == "robust_region"), None)
        if claim is None:
            raise UsageError("the report's counterexample is of a claimed region, and this spec claims none")
        return tuple(c.expr for c in claim.constraints)
    return robust or ()


def _holds(exprs, model: Model, state: tuple[Fraction, ...]) -> bool:
    subs = {s: sympy.Rational(v.numerator, v.denominator) for s, v in zip(model.symbols, state)}
    return all(bool(e.subs(subs) >= 0) for e in exprs)


def replay(model: Model, robust: tuple[sympy.Expr, ...] | None, path: Path) -> list[Replay]:
    """Each trace of the report, through `engine.requests`, with the state at each landing."""
    out = []
    names = [s.name for s in model.symbols]
    dt, latency = Fraction(str(model.sample_period)), Fraction(str(model.effective_latency))
    unit = Fraction(1, math.lcm(dt.denominator, latency.denominator))
    for obligation, steps in _traces(path):
        try:
            times = [_exact(s["t"]["exact"], f"{path}: {obligation} trace time") for s in steps]
            states = [tuple(_exact(s["state"][n]["exact"], f"{path}: {obligation} trace {n}") for n in names) for s in steps]
        except (KeyError, TypeError):
            raise UsageError(
                f"{path}: the {obligation} trace does not name the spec's coordinates "
                f"({', '.join(names)}): a report of another spec?"
            ) from None
        region = _region(model, obligation, robust)
        # the engine reads the samples; the trace's last instant is where the escape ends (outside
        # A, at or before a landing), never a reading
        samples = [(t, x) for t, x in zip(times[:-1], states[:-1]) if (t / dt).denominator == 1]
        asked = requests([x for _, x in samples], functools.partial(_holds, region, model), int(dt / unit), int(latency / unit))
        requested = {samples[0][0] + k * unit for k in asked} if samples else set()
        landing = min(requested) + latency if requested else None
        pieces = tuple(p.expr for p in model.pieces)
        rows = []
        for k, (t, x) in enumerate(zip(times, states)):
            sample = k < len(times) - 1 and (t / dt).denominator == 1
            event = ("request sent" if t in requested else "no request") if sample else "between samples"
            if landing is not None and t == landing:
                event = "the regeneration lands"
            elif landing is not None and t > landing:
                event = "not reached: the regeneration landed before"
            rows.append(Row(t, x, _holds(region, model, x) if sample else None, event, _holds(pieces, model, x)))
        exit_at = next((r.t for r in rows if not r.in_a), None)
        protected = exit_at is not None and landing is not None and landing < exit_at
        out.append(Replay(obligation, tuple(rows), None if protected else exit_at, landing))
    return out


def render(model: Model, replays: list[Replay]) -> str:
    """The replay as a table a person reads, one block per trace."""

    def show(v: Fraction) -> str:
        return str(v.numerator) if v.denominator == 1 else f"{v} (~{float(v):.6g})"

    lines = []
    for rp in replays:
        lines.append(f"{model.name}: the counterexample of {rp.obligation}, replayed through the engine")
        header = ["t (s)", *[s.name for s in model.symbols], "in the region", "engine", "in A"]
        body = [
            [
                show(r.t),
                *[show(v) for v in r.state],
                "-" if r.in_region is None else ("yes" if r.in_region else "no"),
                r.event,
                "yes" if r.in_a else "NO",
            ]
            for r in rp.rows
        ]
        widths = [max(len(row[i]) for row in [header, *body]) for i in range(len(header))]
        for row in [header, *body]:
            lines.append("  " + "  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip())
        if rp.leaves_at is not None:
            lines.append(f"  leaves A at t = {show(rp.leaves_at)} s")
        elif rp.landing is not None:
            lines.append(
                f"  the engine's regeneration lands at t = {show(rp.landing)} s, before the trace leaves A: "
                "from then on the state is the reset, so this trace is no counterexample for this spec"
            )
        else:
            lines.append("  stays in A: the trace is no counterexample for this spec")
        lines.append("")
    return "\n".join(lines)
