"""Check many specs, one after another or in parallel processes, reporting in input order.

`--jobs N` runs each spec in a worker process (forked) with its own z3 backend; reports come
back (they pickle) and are shown in the order the specs were given, so the output of
`--jobs 2` is the output of `--jobs 1` but for timings.
"""

from __future__ import annotations

import multiprocessing as mp
from collections.abc import Callable, Iterator
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from .backends.z3_backend import Z3Backend
from .check import Report, check
from .errors import CipsError
from .obligations import Result
from .spec import load_spec


@dataclass(frozen=True, slots=True)
class Checked:
    path: Path
    report: Report | None
    error: str | None = None  # one line: why the spec could not be checked


@dataclass(frozen=True, slots=True)
class Listener:
    """Called as results are known: `started` once per spec, then `obligation` per result."""

    started: Callable[[Path, str], None] = lambda path, name: None
    obligation: Callable[[Result], None] = lambda result: None


def _one(path: Path, backend: Z3Backend, timeout_s: float, listener: Listener) -> Checked:
    try:
        spec = load_spec(path)
        listener.started(path, spec.name)
        return Checked(path, check(spec, backend, timeout_s, listener.obligation))
    except CipsError as exc:
        return Checked(path, None, str(exc))


def _isolated(path: Path, timeout_s: float) -> Checked:
    backend = Z3Backend()
    try:
        return _one(path, backend, timeout_s, Listener())
    finally:
        backend.close()


def run(files: list[Path], timeout_s: float, jobs: int, listener: Listener) -> Iterator[Checked]:
    if jobs == 1:
        backend = Z3Backend()
        try:
            for path in files:
                yield _one(path, backend, timeout_s, listener)
        finally:
            backend.close()
        return
    with ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("fork")) as pool:
        futures = [pool.submit(_isolated, path, timeout_s) for path in files]
        for future in futures:
            done = future.result()
            if done.report is not None:  # replay, in input order, what a sequential run streams
                listener.started(done.path, done.report.spec.name)
                for result in done.report.results:
                    listener.obligation(result)
            yield done
