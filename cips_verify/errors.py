"""One exception root for the project, and the documented exit codes.

Every error a user can cause by what they wrote is a `SpecError` carrying the file, line and
column, so the command line prints one line and exits with `ExitCode.INVALID` instead of a
traceback. Any other exception that escapes the pipeline is a bug of ours: one line and
`ExitCode.INTERNAL` (the traceback only with `--debug`), never 1, which means "refuted".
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
    INTERNAL = 4  # an unexpected exception inside cips-verify (a bug of ours): never "refuted"
    INTERRUPTED = 130  # Ctrl-C (SIGINT): 128 + 2, as shells report it
    OUTPUT_CLOSED = 141  # the reader of the report went away (`... | head`): 128 + 13, SIGPIPE's
    TERMINATED = 143  # SIGTERM: 128 + 15


# Of several specs' codes, the run's is the first of these that occurs (all proved: 0).
WORST_FIRST = (ExitCode.INTERNAL, ExitCode.INVALID, ExitCode.REFUTED, ExitCode.UNKNOWN)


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
    """A backend failed in a way that is not an answer (crash, missing module); escaping the
    pipeline, it is an internal error, not the spec's fault."""


class ExportError(CipsError):
    """A spec cannot be exported (not fully proved, unsupported shape)."""


def one_line(exc: BaseException) -> str:
    """`TypeError: the message`, on one line, for an exception nobody raised on purpose."""
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


class InternalError(Exception):
    """An unexpected exception (a bug of ours) while working on `source`.

    Deliberately not a `CipsError`: it is not the input's fault, so the command line reports it
    with `ExitCode.INTERNAL`, one line naming the input and the failure (the traceback of the
    cause only with `--debug`), never as "refuted" or "invalid".
    """

    def __init__(self, source: str, cause: BaseException) -> None:
        self.source = source
        self.cause = cause
        super().__init__(f"{source}: internal error: {one_line(cause)} (a bug in cips-verify; --debug shows the traceback)")
