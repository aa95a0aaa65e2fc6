"""Session summary of the oracle suite: how many generated specs ran and what they found."""

from __future__ import annotations

from .record import summary


def pytest_terminal_summary(terminalreporter) -> None:
    for line in summary():
        terminalreporter.write_line(line)
