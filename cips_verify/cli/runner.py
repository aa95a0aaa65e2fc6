"""Check many specs, one after another or in parallel processes, reporting in input order.

`--jobs N` runs each spec in a worker process (forked, or a Dask worker's: `executors`) with its
own z3 backend; reports come back (they pickle) and are shown in the order the specs were given,
so the output of `--jobs 2` is the output of `--jobs 1` but for timings, wherever it ran.

A spec that cannot be checked never stops the others: invalid input becomes an `Unchecked`
with exit code 3, any other exception that escapes the pipeline (a bug of ours) one with exit
code 4 and its traceback kept for `--debug`, in the worker that hit it, so a crash in one
process is reported like a crash in the main one.
"""

from __future__ import annotations

import hashlib
import traceback
from collections.abc import Callable, Generator
from dataclasses import dataclass
from functools import partial
from typing import TYPE_CHECKING
from pathlib import Path

from ..backends.z3_backend import Z3Backend
from ..backends.z3_worker import Worker
from ..foundation.files import read_bytes
from ..foundation.errors import CipsError, ExitCode, InternalError, SolverError, SpecError
from ..obligations import Result
from ..report.unchecked import Unchecked
from ..spec import load_spec
from ..spec.loader import MAX_SPEC_BYTES

if TYPE_CHECKING:
    from ..pipeline import Report
    from .executors import Executor


@dataclass(frozen=True, slots=True)
class Checked:
    path: Path
    report: Report | None
    failure: Unchecked | None = None  # why the spec has no report
    trace: str | None = None  # an internal error's traceback, shown with --debug

    @property
    def outcome(self) -> Report | Unchecked:
        """The report, else why there is none: `run` gives every spec exactly one of the two."""
        if self.report is not None:
            return self.report
        if self.failure is None:
            raise ValueError(f"{self.path}: checked, with neither a report nor the reason it has none")
        return self.failure


@dataclass(frozen=True, slots=True)
class Listener:
    """Called as results are known: `started` once per spec, then `obligation` per result."""

    started: Callable[[Path, str], None] = lambda path, name: None
    obligation: Callable[[Result], None] = lambda result: None


def _naming(path: Path, message: str) -> str:
    """The message, prefixed with the spec's path unless it already starts with it."""
    line = " ".join(message.split())
    return line if line.startswith(str(path)) else f"{path}: {line}"


def invalid(path: Path, exc: CipsError) -> Checked:
    location = exc.location if isinstance(exc, SpecError) else None
    return Checked(path, None, Unchecked(str(path), _naming(path, str(exc)), ExitCode.INVALID, location))


def internal(path: Path, exc: BaseException) -> Checked:
    message = str(InternalError(str(path), exc))
    return Checked(path, None, Unchecked(str(path), message, ExitCode.INTERNAL), "".join(traceback.format_exception(exc)))


def _one(path: Path, backend: Z3Backend, timeout_s: float, listener: Listener, volume: bool) -> Checked:
    try:
        spec = load_spec(path)
        from ..pipeline import check  # the pipeline sympy, the model: only for a spec that loaded

        listener.started(path, spec.name)
        return Checked(path, check(spec, backend, timeout_s, listener.obligation, volume=volume))
    except SolverError as exc:  # a formula we built that the solver cannot take: ours, not the spec's
        return internal(path, exc)
    except CipsError as exc:
        return invalid(path, exc)
    except Exception as exc:  # noqa: BLE001 - any other failure is reported, and the next spec runs
        return internal(path, exc)


def _isolated(path: Path, timeout_s: float, volume: bool) -> Checked:
    backend = Z3Backend()
    try:
        return _one(path, backend, timeout_s, Listener(), volume)
    finally:
        backend.close()


def _digest(path: Path) -> str | None:
    """The sha256 of the spec file's bytes; None where it cannot be read (the check says why)."""
    try:
        return hashlib.sha256(read_bytes(path, MAX_SPEC_BYTES, "spec file")).hexdigest()
    except CipsError:
        return None


def _same_copy(item: tuple[Path, str | None], timeout_s: float, volume: bool) -> Checked:
    """`_isolated`, where the worker may be another machine's: its copy of the spec must be the
    bytes this process read (`item`: the path and their sha256). The certificate this process
    writes names its own copy's hash, so a worker that read other bytes (a cluster without the
    shared file system, an edit during the run) would certify what it did not check: refused,
    exit 3."""
    path, expected = item
    found = _digest(path)
    if expected is not None and found != expected:
        seen = f"sha256 {found[:12]}" if found else "none it could read"
        message = (
            f"{path}: the worker read other bytes ({seen}) than this run's copy (sha256 {expected[:12]}): "
            "every worker must read the same files (a shared file system, the same directory)"
        )
        return Checked(path, None, Unchecked(str(path), message, ExitCode.INVALID))
    return _isolated(path, timeout_s, volume)


def run(
    files: list[Path],
    timeout_s: float,
    listener: Listener,
    *,
    executor: Executor | None = None,
    volume: bool = False,
    worker: Worker | None = None,
) -> Generator[Checked, None, None]:
    """Each spec's `Checked`, in input order; `volume` as `check.check`'s (`check --volume`).
    Without an `executor`, the specs are checked here one after another and `worker`, a z3
    worker forked earlier, solves their queries (and is closed); with one, each spec is checked
    by `_isolated` where the executor runs it (on the bytes this process sees, `_same_copy`),
    and what a sequential run streams is replayed."""
    if executor is None:
        backend = Z3Backend(worker)
        try:
            for path in files:
                yield _one(path, backend, timeout_s, listener, volume)
        finally:
            backend.close()
        return
    outcomes = executor.map(partial(_same_copy, timeout_s=timeout_s, volume=volume), [(path, _digest(path)) for path in files])
    try:
        for path, outcome in zip(files, outcomes):
            done = internal(path, outcome) if isinstance(outcome, Exception) else outcome
            if done.report is not None:  # replay, in input order, what a sequential run streams
                listener.started(done.path, done.report.spec.name)
                for result in done.report.results:
                    listener.obligation(result)
            yield done
    finally:  # closed early (interrupted): the executor cancels what is left
        outcomes.close()
