"""One exception root for the project, and the documented exit codes.

Every error a user can cause by what they wrote is a `SpecError` carrying the file, line and
column, so the command line prints one line and exits with `ExitCode.INVALID` instead of a
traceback.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum


class ExitCode(IntEnum):
    """Exit codes of `cips-verify`, as documented in the README."""

    PROVED = 0  # every obligation proved
    REFUTED = 1  # at least one obligation refuted (a counterexample exists)
    UNKNOWN = 2  # some obligation unknown, timed out or errored; never a pass
    INVALID = 3  # invalid spec or usage


@dataclass(frozen=True, slots=True)
class Location:
    """A place in a spec file, 1-based like editors and compilers print it."""

    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


class CipsError(Exception):
    """Root of every error cips-verify raises on purpose."""


class SpecError(CipsError):
    """The spec is invalid: says what, where, why, and how to fix it."""

    def __init__(
        self,
        message: str,
        location: Location | None = None,
        path: str | None = None,
        hint: str | None = None,
    ) -> None:
        self.message = message
        self.location = location
        self.path = path
        self.hint = hint
        super().__init__(str(self))

    def __str__(self) -> str:
        parts = []
        if self.location is not None:
            parts.append(f"{self.location}: ")
        if self.path:
            parts.append(f"{self.path}: ")
        parts.append(self.message)
        text = "".join(parts)
        if self.hint:
            text = f"{text.rstrip('.')}. {self.hint}"
        return text


class UsageError(CipsError):
    """The command line itself is wrong (missing file, bad option value)."""


class SolverError(CipsError):
    """A backend failed in a way that is not an answer (crash, missing module)."""


class ExportError(CipsError):
    """A spec cannot be exported (not fully proved, unsupported shape)."""
