"""A progress bar on stderr for long sweeps (many seeds): one line, redrawn in place.

Drawn only on a terminal unless forced, so logs and pipes stay clean; it never writes to stdout,
where tables and JSON go.
"""

from __future__ import annotations

import sys
import time
from typing import TextIO


class Progress:
    def __init__(self, total: int, what: str, stream: TextIO | None = None, force: bool = False) -> None:
        self.total, self.what, self.done = total, what, 0
        self.stream = stream or sys.stderr
        self.enabled = force or self.stream.isatty()
        self.began = time.monotonic()

    def advance(self, steps: int = 1) -> None:
        self.done += steps
        if self.enabled:
            width = 30
            filled = width * self.done // max(self.total, 1)
            elapsed = time.monotonic() - self.began
            self.stream.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} {self.what} {elapsed:.1f} s")
            self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()
