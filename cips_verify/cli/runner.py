"""Check many specs, one after another or in parallel processes, reporting in input order.

`--jobs N` runs each spec in a worker process (forked) with its own z3 backend; reports come
back (they pickle) and are shown in the order the specs were given, so the output of
`--jobs 2` is the output of `--jobs 1` but for timings.

A spec that cannot be checked never stops the others: invalid input becomes an `Unchecked`
with exit code 3, any other exception that escapes the pipeline (a bug of ours) one with exit
code 4 and its traceback kept for `--debug`, in the worker that hit it, so a crash in one
process is reported like a crash in the main one.
"""

from __future__ import annotations

import os
import traceback
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING
from pathlib import Path

from ..backends.lifetime import die_with_parent
from ..backends.z3_backend import Z3Backend
from ..backends.z3_worker import Worker
from ..foundation.errors import CipsError, ExitCode, InternalError, SolverError, SpecError
from ..obligations import Result
from ..report.unchecked import Unchecked
from ..spec import load_spec

if TYPE_CHECKING:
    from ..pipeline import Report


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
    return Checked(path, None, Unchecked(str(path), message, ExitCode.INTERNAL), traceback.format_exc())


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


def run(
    files: list[Path], timeout_s: float, jobs: int, listener: Listener, *, volume: bool = False, worker: Worker | None = None
) -> Iterator[Checked]:
    """Each spec's `Checked`, in input order; `volume` as `check.check`'s (`check --volume`);
    `worker`, a z3 worker forked earlier, solves a sequential run's queries (and is closed)."""
    if jobs == 1:
        backend = Z3Backend(worker)
        try:
            for path in files:
                yield _one(path, backend, timeout_s, listener, volume)
        finally:
            backend.close()
        return
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor  # only for --jobs N (start-up cost)

    workers = min(jobs, len(files))
    with ProcessPoolExecutor(
        max_workers=workers, mp_context=mp.get_context("fork"), initializer=die_with_parent, initargs=(os.getpid(),)
    ) as pool:
        futures = [pool.submit(_isolated, path, timeout_s, volume) for path in files]
        for path, future in zip(files, futures):
            try:
                done = future.result()
            except Exception as exc:  # noqa: BLE001 - a worker that died (killed, out of memory)
                done = internal(path, exc)
            if done.report is not None:  # replay, in input order, what a sequential run streams
                listener.started(done.path, done.report.spec.name)
                for result in done.report.results:
                    listener.obligation(result)
            yield done
