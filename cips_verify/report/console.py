"""The terminal report: one line per obligation as it is decided, counterexamples under their
failure, then the key quantities with units and the verdict.

Lines are streamed (a long run shows progress as it goes); colour only on a terminal that
wants it (NO_COLOR unset). A spec that could not be checked gets its error line and an
INVALID or INTERNAL-ERROR verdict, so a saved report lists every spec of the run.
"""

from __future__ import annotations

import os
import sys
from typing import TextIO

from ..check import Report
from ..obligations import Result, Verdict
from .quantities import readable
from .unchecked import Unchecked

COLOURS = {Verdict.PROVED: "32", Verdict.REFUTED: "31", Verdict.UNKNOWN: "33", Verdict.ERROR: "35"}


class Console:
    def __init__(self, stream: TextIO = sys.stdout, timings: bool = True) -> None:
        self.stream = stream
        self.timings = timings
        self.colour = stream.isatty() and "NO_COLOR" not in os.environ

    def _verdict(self, v: Verdict) -> str:
        text = f"{v.upper():8}"
        return f"\033[{COLOURS[v]}m{text}\033[0m" if self.colour else text

    def header(self, source: str, name: str) -> None:
        self.stream.write(f"{source}: {name}\n")
        self.stream.flush()

    def obligation(self, r: Result) -> None:
        label = r.paper + (f"; correction {r.erratum}" if r.erratum else "")
        secs = f" {r.seconds:6.3f}s" if self.timings else ""
        self.stream.write(f"  {self._verdict(r.verdict)} {r.id:24}{secs}  {r.summary}  [{label}]\n")
        if r.counterexample and r.verdict is not Verdict.PROVED:
            if r.counterexample != r.summary:
                self.stream.write(f"{'':13}counterexample: {r.counterexample}\n")
            if r.location:
                self.stream.write(f"{'':13}at {r.location}\n")
        elif r.verdict is not Verdict.PROVED:
            reasons = sorted({s.reason for s in r.sent if s.reason})
            if reasons:
                self.stream.write(f"{'':13}reason: {'; '.join(reasons)}\n")
        self.stream.flush()

    def footer(self, report: Report) -> None:
        rows = readable(report)
        width = max(len(label) for label, _ in rows)
        self.stream.write("  quantities (exact):\n")
        for label, text in rows:
            self.stream.write(f"    {label:{width}}  {text}\n")
        counts = {v: sum(1 for r in report.results if r.verdict is v) for v in Verdict}
        tally = ", ".join(f"{n} {v}" for v, n in counts.items() if n)
        secs = f" in {report.seconds:.2f} s" if self.timings else ""
        self.stream.write(f"  verdict: {self._verdict(report.verdict).strip()} ({tally}){secs}\n\n")
        self.stream.flush()

    def unchecked(self, u: Unchecked) -> None:
        self.stream.write(f"{u.message}\n  verdict: {u.verdict.upper()} (not checked)\n\n")
        self.stream.flush()
