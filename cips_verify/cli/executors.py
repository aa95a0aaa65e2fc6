"""Where `check --jobs N` runs its specs: forked local processes, or a Dask cluster.

One interface, `Executor.map(fn, items)`: `fn` applied to every item elsewhere, the outcomes
yielded in the items' order, each the value `fn` returned or the exception that lost it (its
worker died). Leaving the iteration early (Ctrl-C, SIGTERM, a closed report pipe: the caller
closes the generator) cancels what is not done and releases the workers, so no process or
remote task outlives the run. The per-spec work itself is `runner`'s, the same function for
every executor, so the reports and certificates of a run do not depend on where it ran.

`--executor local` (the default) is a pool of forked processes; `--executor dask` a
`distributed.LocalCluster` of `--jobs` single-threaded worker processes; `--executor
dask://HOST:PORT` the Dask scheduler at that address (its workers must read the specs at the
same paths, the run's directory on a shared file system: `runner._same_copy` refuses a spec
whose worker reads other bytes). Dask is the optional `dask` extra, imported only here and only
when asked for. Each task's key is the run's token and the spec's index, so a task that Dask
reruns after losing its worker still gives exactly one outcome, taken once, by index.
"""

from __future__ import annotations

import logging
import multiprocessing as mp
import os
import uuid
from collections.abc import Callable, Generator, Sequence
from dataclasses import dataclass
from types import ModuleType
from typing import Any, Protocol, TypeVar

from ..backends.lifetime import die_with_parent
from ..foundation.errors import MissingModule, UsageError, one_line, optional, requirement

T = TypeVar("T")
R = TypeVar("R")

SCHEME = "dask://"
CONNECT_S = 10.0  # how long a scheduler address may take to answer before the run is refused
LOCAL_CONFIG = {  # the LocalCluster's (`_local_cluster`); a scheduler at an address keeps its own
    "distributed.worker.daemon": False,
    "distributed.worker.multiprocessing-method": "fork",
    # a fleet of short specs on two cores: what the workers and the in-process scheduler do on a
    # timer besides the specs is CPU the specs lack (for speed; 200 platoons on a loaded machine:
    # 31-39 s of CPU without these, 30-32 s with them, the pool's 24-25 s); none changes a result
    "distributed.worker.profile.enabled": False,  # stack samples every 10 ms
    "distributed.scheduler.work-stealing": False,  # two equal workers, a queue kept full by the scheduler
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.admin.tick.interval": "500ms",
    "distributed.worker.memory.monitor-interval": "1s",
}


class Executor(Protocol):
    def map(self, fn: Callable[[T], R], items: Sequence[T]) -> Generator[R | Exception, None, None]:
        """`fn(item)` for every item, yielded in the items' order (an exception: the item's
        worker was lost); closing the iterator cancels the rest."""
        ...


@dataclass(frozen=True, slots=True)
class Local:
    """`jobs` forked processes; each ends with this one even when it is killed (`lifetime`)."""

    jobs: int

    def map(self, fn: Callable[[T], R], items: Sequence[T]) -> Generator[R | Exception, None, None]:
        from concurrent.futures import ProcessPoolExecutor  # only for --jobs N (start-up cost)

        pool = ProcessPoolExecutor(
            max_workers=max(1, min(self.jobs, len(items))),
            mp_context=mp.get_context("fork"),
            initializer=die_with_parent,
            initargs=(os.getpid(),),
        )
        finished = False
        try:
            futures = [pool.submit(fn, item) for item in items]
            for future in futures:
                try:
                    outcome: R | Exception = future.result()
                except Exception as exc:  # noqa: BLE001 - a worker that died (killed, out of memory)
                    outcome = exc
                yield outcome
            finished = True
        finally:  # stopped early: what has not started never will
            pool.shutdown(wait=finished, cancel_futures=True)


@dataclass(frozen=True, slots=True)
class Dask:
    """A Dask cluster: the scheduler at `address` (tcp://HOST:PORT), or a LocalCluster of
    `workers` processes made for this run and closed with it."""

    address: str | None
    workers: int
    option: str  # as given on the command line, for messages

    def map(self, fn: Callable[[T], R], items: Sequence[T]) -> Generator[R | Exception, None, None]:
        distributed = _distributed(self.option)
        cluster = None
        if self.address is None:
            cluster = _local_cluster(distributed, self.workers)
        try:
            client = self._client(distributed, cluster)
        except BaseException:
            if cluster is not None:
                cluster.close()
            raise
        futures: list[Any] = []
        try:
            run = uuid.uuid4().hex
            keys = [f"cips-verify-{run}-{index}" for index in range(len(items))]
            futures = client.map(fn, list(items), key=keys, pure=False)
            for index in range(len(futures)):
                future, futures[index] = futures[index], None  # taken once; its result released after
                try:
                    outcome: R | Exception = future.result()
                except Exception as exc:  # noqa: BLE001 - lost more often than Dask retries (KilledWorker)
                    outcome = exc
                del future
                yield outcome
        finally:  # stopped early: no remote task goes on for a run that is over
            pending = [future for future in futures if future is not None]
            try:
                if pending:
                    client.cancel(pending, force=True)
            finally:  # a scheduler gone meanwhile: the connection and the local cluster still close
                client.close()
                if cluster is not None:
                    cluster.close()

    def _client(self, distributed: ModuleType, cluster: Any) -> Any:
        if cluster is not None:
            return distributed.Client(cluster, set_as_default=False)
        try:
            return distributed.Client(self.address, timeout=CONNECT_S, set_as_default=False)
        except (OSError, TimeoutError) as exc:
            raise UsageError(
                f"--executor {self.option}: no Dask scheduler answered at {self.address} within {CONNECT_S:g} s ({one_line(exc)})"
            ) from None


def _local_cluster(distributed: ModuleType, workers: int) -> Any:
    """`workers` processes of one thread each (a spec's pipeline is not shared between threads),
    on ports the system picks (two runs at once do not collide). Forked, not spawned: they
    inherit the imports made so far and are fenced like every child of this process
    (`interrupts`: a process group of their own, ended with the run), with no resource tracker
    to outlive them. Not daemonic: each spec forks its own z3 worker (`backends.z3_worker`),
    which a daemonic process may not. Set for this process, not within a `with`: the nannies
    read it when they start their workers, after `LocalCluster` returns."""
    import dask

    dask.config.set(LOCAL_CONFIG)
    return distributed.LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=logging.ERROR
    )


def _distributed(option: str) -> ModuleType:
    """dask.distributed, or one line naming the extra that installs it (exit 3)."""
    try:
        return optional("distributed", f"--executor {option}")
    except MissingModule as exc:
        raise UsageError(
            f"--executor {option} needs {exc.module}, which is not installed: "
            f"pip install 'cips-verify[dask]' (the dask extra: {requirement('dask')})"
        ) from None


def parse(text: str, jobs: int) -> Executor | None:
    """The executor `--executor TEXT` names; None for a sequential run (local, one job)."""
    if text == "local":
        return None if jobs == 1 else Local(jobs)
    if text == "dask":
        return Dask(None, jobs, text)
    if text.startswith(SCHEME):
        host, colon, port = text[len(SCHEME) :].rpartition(":")
        if not (colon and host and port.isascii() and port.isdigit() and 0 < int(port) < 65536):
            raise UsageError(f"--executor {text}: give a scheduler's address as dask://HOST:PORT (e.g. dask://10.0.0.5:8786)")
        return Dask(f"tcp://{host}:{port}", jobs, text)
    raise UsageError(f"--executor {text}: give local, dask, or a scheduler's address dask://HOST:PORT")
