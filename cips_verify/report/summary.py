"""One line per spec and one line per run: what a person scanning a long run reads first.

`verdict_line` is the whole text report under `--quiet`, and what stdout shows of each spec when
the report itself goes to a file (`-o`) or is machine-readable; `run_line` closes a run of
several specs ("20 specs: 18 proved, 2 refuted, 0 unknown in 5.9 s"), so a CI log shows the
outcome without opening the report. The words are the report's verdicts, in a fixed order.
"""

from __future__ import annotations

from ..pipeline import Report
from .unchecked import Unchecked

ORDER = ("proved", "refuted", "unknown", "error", "invalid", "internal-error")


def verdict_of(outcome: Report | Unchecked) -> str:
    return outcome.verdict if isinstance(outcome, Unchecked) else str(outcome.verdict)


def verdict_line(path: str, outcome: Report | Unchecked, timings: bool = True) -> str:
    """`specs/x.yaml: PROVED (13 proved) in 0.07 s`; an unchecked spec says so."""
    if isinstance(outcome, Unchecked):
        return f"{path}: {outcome.verdict.upper()} (not checked)"
    counts: dict[str, int] = {}
    for r in outcome.results:
        counts[str(r.verdict)] = counts.get(str(r.verdict), 0) + 1
    tally = ", ".join(f"{counts[v]} {v}" for v in ORDER if v in counts)
    secs = f" in {outcome.seconds:.2f} s" if timings else ""
    return f"{path}: {str(outcome.verdict).upper()} ({tally}){secs}"


def run_line(outcomes: list[Report | Unchecked], seconds: float | None) -> str:
    """`3 specs: 1 proved, 1 refuted, 0 unknown, 1 invalid in 0.4 s`: proved, refuted and
    unknown always, the other outcomes when they occur."""
    verdicts = [verdict_of(o) for o in outcomes]
    shown = [v for v in ORDER if v in ("proved", "refuted", "unknown") or v in verdicts]
    tally = ", ".join(f"{verdicts.count(v)} {v}" for v in shown)
    secs = f" in {seconds:.1f} s" if seconds is not None else ""
    return f"{len(outcomes)} specs: {tally}{secs}"
