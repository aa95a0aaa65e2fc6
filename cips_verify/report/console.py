"""The terminal report: one line per obligation as it is decided, counterexamples under their
failure, then the key quantities with units and the verdict.

Lines are streamed (a long run shows progress as it goes); colour only on a terminal that
wants it (NO_COLOR unset). A spec that could not be checked gets its error line and an
INVALID or INTERNAL-ERROR verdict, so a saved report lists every spec of the run.
"""

from __future__ import annotations

import os
import sys
from typing import Protocol

from ..pipeline import Report
from ..obligations import Result, Verdict
from .quantities import readable
from .summary import verdict_line
from .unchecked import Unchecked

COLOURS = {Verdict.PROVED: "32", Verdict.REFUTED: "31", Verdict.UNKNOWN: "33", Verdict.ERROR: "35"}


class TextOut(Protocol):
    """Where a report is written: a terminal, the --output file, or stdout behind the guard that
    turns a closed pipe into a clean stop (`cli.interrupts.PipedOutput`)."""

    def write(self, text: str, /) -> int: ...

    def flush(self) -> None: ...

    def isatty(self) -> bool: ...


class Console:
    """`quiet`: one verdict line per spec instead of the whole report; `repeat_errors`: an
    unchecked spec's error line is written here too (a report saved with -o lists it; on the
    terminal it is already on stderr, once)."""

    def __init__(
        self,
        stream: TextOut = sys.stdout,
        timings: bool = True,
        quiet: bool = False,
        repeat_errors: bool = True,
        timeout: float | None = None,
    ) -> None:
        self.stream = stream
        self.timeout = timeout
        self.timings = timings
        self.quiet = quiet
        self.repeat_errors = repeat_errors
        self.colour = stream.isatty() and "NO_COLOR" not in os.environ
        self.source = ""

    def _verdict(self, v: Verdict) -> str:
        text = f"{v.upper():8}"
        return f"\033[{COLOURS[v]}m{text}\033[0m" if self.colour else text

    def header(self, source: str, name: str) -> None:
        self.source = source
        if self.quiet:
            return
        self.stream.write(f"{source}: {name}\n")
        self.stream.flush()

    def obligation(self, r: Result) -> None:
        if self.quiet:
            return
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
                self.stream.write(f"{'':13}reason: {'; '.join(reasons)}{self._hint(reasons)}\n")
        self.stream.flush()

    def _hint(self, reasons: list[str]) -> str:
        """What to do about an unknown that is only out of time."""
        if self.timeout is None or not any(w in r for r in reasons for w in ("timeout", "ran out", "canceled")):
            return ""
        if any("ran out" in r for r in reasons):
            return " (raise --timeout to give it longer)"
        return f" (out of the budget of {self.timeout:g} s per obligation: raise --timeout to give it longer)"

    def footer(self, report: Report) -> None:
        if self.quiet:
            self.stream.write(verdict_line(self.source, report, self.timings) + "\n")
            self.stream.flush()
            return
        rows = readable(report)
        if rows:  # none when nothing could be derived (a noisy spec outside the decided class)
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
        if self.quiet:
            self.stream.write(verdict_line(u.source, u) + "\n")
        else:
            said = u.message if self.repeat_errors else f"{u.source}: the error is on stderr"
            self.stream.write(f"{said}\n  verdict: {u.verdict.upper()} (not checked)\n\n")
        self.stream.flush()
