"""One exception root for the project, and the documented exit codes.

Every error a user can cause by what they wrote is a `SpecError` carrying the file, line and
column, so the command line prints one line and exits with `ExitCode.INVALID` instead of a
traceback. Any other exception that escapes the pipeline is a bug of ours: one line and
`ExitCode.INTERNAL` (the traceback only with `--debug`), never 1, which means "refuted".
"""

from __future__ import annotations

import importlib
import re
from dataclasses import dataclass
from enum import IntEnum
from types import ModuleType


class ExitCode(IntEnum):
    """Exit codes of `cips-verify`, as documented in docs/reference/exit-codes.md."""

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


class MissingModule(CipsError):
    """A module cips-verify imports only when a feature is asked for is not installed.

    Neither the spec's fault nor a bug of ours: the install lacks a package. One line saying what
    needs it and the exact `pip install` command (the requirement as the package's metadata
    declares it, so the version is the one pyproject.toml asks for), exit 3 (`ExitCode.INVALID`),
    never a traceback or exit 4."""

    def __init__(self, module: str, purpose: str) -> None:
        self.module = module
        self.purpose = purpose
        package = DISTRIBUTIONS.get(module, module)
        super().__init__(f"{purpose} needs {module}, which is not installed: pip install '{requirement(package)}'")


DISTRIBUTIONS = {"yaml": "pyyaml", "z3": "z3-solver", "distributed": "dask"}  # import name -> pip's name, where they differ


def requirement(distribution: str) -> str:
    """What cips-verify's metadata requires of `distribution` (`cvc5==1.4.2`), core or extra;
    the bare name for a package it does not declare or when it is not installed (a source tree)."""
    from importlib import metadata  # here, not at start-up: 40 ms of imports

    wanted = _canonical(distribution)
    try:
        declared = metadata.requires("cips-verify") or []
    except metadata.PackageNotFoundError:
        declared = []
    for line in declared:
        spec = line.split(";")[0].strip()
        name = re.match(r"[A-Za-z0-9._-]+", spec)
        if name and _canonical(name.group()) == wanted:
            return spec.replace(" ", "")
    return distribution


def _canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def missing(exc: BaseException, purpose: str) -> MissingModule | None:
    """`exc` as a `MissingModule` when it is a ModuleNotFoundError of a package outside
    cips-verify (a missing module of cips-verify itself is a bug of ours: None)."""
    if not isinstance(exc, ModuleNotFoundError) or not exc.name:
        return None
    package = exc.name.split(".")[0]
    return None if package in ("cips_verify", "cips_kernel") else MissingModule(package, purpose)


def optional(module: str, purpose: str) -> ModuleType:
    """`import module` for `purpose` (what the user asked for that needs it), or `MissingModule`.

    Every import of a package that a plain install may lack goes through here, at the point of
    use, so a missing one is one line and exit 3 whichever path reaches it; a package the wanted
    one cannot import (its own dependency) is named instead."""
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as exc:
        if (found := missing(exc, purpose)) is None:
            raise
        raise found from None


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
