"""The figure of an HTML report (filled in below)."""

from __future__ import annotations

from ..check import Report


def figure(report: Report) -> str:
    return ""
