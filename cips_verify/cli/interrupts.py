"""Ctrl-C and SIGTERM end the whole run: every worker process, one line, exit 130 or 143.

A run has children: the z3 worker of each backend (forked, reused across queries), the pool
workers of `check --jobs N` and their own z3 workers, the solver workers of `recheck`. Left to
Python's defaults, SIGTERM kills only the main process and leaves the pool workers (about 200
MB each) alive as orphans, and Ctrl-C, which the terminal sends to the whole foreground process
group, makes every process print its own KeyboardInterrupt traceback.

So, while `fenced()` is active, every process forked directly by this one moves into a process
group of its own (its descendants follow it there) and ignores SIGINT; the main process turns
SIGINT and SIGTERM into `Stopped`, after killing each child's group with SIGKILL: the children
hold nothing that needs a clean exit (reports and certificates are written by the main
process, atomically), and a z3 call in C would not see a Python-level signal handler anyway.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import select
import signal
import sys
import threading
from collections.abc import Iterator
from pathlib import Path
from types import FrameType
from typing import TextIO

from ..foundation.errors import ExitCode

_owner: int | None = None  # the process whose direct children are fenced


class Stopped(KeyboardInterrupt):
    """The run was stopped by a signal; a KeyboardInterrupt, so code that cleans up on Ctrl-C
    cleans up on SIGTERM too."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum

    @property
    def exit_code(self) -> ExitCode:
        """The shell's convention, 128 + the signal's number: 130 for SIGINT, 143 for SIGTERM,
        141 for SIGPIPE (the report's reader closed the pipe, `PipedOutput`)."""
        codes: dict[int, ExitCode] = {signal.SIGINT: ExitCode.INTERRUPTED, signal.SIGPIPE: ExitCode.OUTPUT_CLOSED}
        return codes.get(self.signum, ExitCode.TERMINATED)

    @property
    def message(self) -> str:
        if self.signum == signal.SIGPIPE:
            return "the report's output was closed (broken pipe)"
        return "interrupted" if self.signum == signal.SIGINT else f"stopped by {signal.Signals(self.signum).name}"


def reader_gone() -> bool:
    """Whether stdout is a pipe whose reader has closed it (poll reports an error on it): a
    BrokenPipeError is then the reader's doing, not a bug of ours."""
    try:
        poller = select.poll()
        poller.register(sys.stdout.fileno(), select.POLLOUT)
        return any(events & select.POLLERR for _, events in poller.poll(0))
    except (OSError, ValueError, AttributeError):  # no stdout, or not a file
        return False


class PipedOutput:
    """A text stream whose writes raise `Stopped(SIGPIPE)` once its reader is gone, as the
    signal would stop a C program: `cips-verify check specs/ | head` is no bug of ours, and
    the run ends its workers and says so instead of reporting an internal error."""

    def __init__(self, stream: TextIO) -> None:
        self._stream = stream

    def write(self, text: str) -> int:
        try:
            return self._stream.write(text)
        except BrokenPipeError:
            raise _closed() from None

    def flush(self) -> None:
        try:
            self._stream.flush()
        except BrokenPipeError:
            raise _closed() from None

    def isatty(self) -> bool:
        return self._stream.isatty()


def _closed() -> Stopped:
    """What a closed output pipe raises, after ending every child as a signal does (`_stop`):
    a `--jobs` pool would otherwise finish every spec before the run could stop."""
    end_children()
    return Stopped(signal.SIGPIPE)


def _after_fork_in_child() -> None:
    if _owner is None or os.getppid() != _owner:
        return  # a grandchild stays in its parent's group, with its parent's dispositions
    with contextlib.suppress(OSError, ValueError):
        os.setpgid(0, 0)
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)


os.register_at_fork(after_in_child=_after_fork_in_child)


def children(pid: int) -> set[int]:
    """The direct children of `pid`, from /proc (Linux); empty where /proc does not list them."""
    found: set[int] = set()
    for task in Path(f"/proc/{pid}/task").glob("*/children"):
        with contextlib.suppress(OSError, ValueError):
            found.update(int(word) for word in task.read_text().split())
    return found


def end_children() -> None:
    """SIGKILL every child's process group (the child and everything it forked), then reap."""
    known = multiprocessing.active_children()
    for pid in {p.pid for p in known if p.pid is not None} | children(os.getpid()):
        try:
            os.killpg(pid, signal.SIGKILL)
        except OSError:  # not (yet) a group leader, or already gone
            with contextlib.suppress(OSError):
                os.kill(pid, signal.SIGKILL)
    for process in known:
        process.join(timeout=5)


def _stop(signum: int, frame: FrameType | None) -> None:
    end_children()
    raise Stopped(signum)


@contextlib.contextmanager
def fenced() -> Iterator[None]:
    """Run the block with the signal handling described above; restore the old one after."""
    global _owner
    if threading.current_thread() is not threading.main_thread():  # signals reach the main thread only
        yield
        return
    previous_owner = _owner
    handlers = {s: signal.signal(s, _stop) for s in (signal.SIGINT, signal.SIGTERM)}
    _owner = os.getpid()
    try:
        yield
    finally:
        _owner = previous_owner
        for s, handler in handlers.items():
            signal.signal(s, handler)
