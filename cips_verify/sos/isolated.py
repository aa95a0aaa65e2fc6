"""A large SDP solved in a child process the run can end at once.

Clarabel runs in native code: while it solves, Python's signal handlers wait, so a SIGTERM was
honoured only when the solve returned (52 s and 97 s late on 12-D and 16-D peanuts), and a failed
allocation inside it aborted the whole `check` (exit 134, no report). Solved in a forked child,
the parent waits in short polls, so an interrupt ends the child at once (and the child ends
itself if the parent is killed: `backends.lifetime`), and a child that dies without an answer (an
abort, a native crash) is a failed solve with its reason: the SOS step is UNKNOWN, never the
user's exit code. Small programs are solved in-process: a fork costs more than their solve, and
they return before an interrupt would wait noticeably.
"""

from __future__ import annotations

import faulthandler
import os
import pickle
import select
import signal
from collections.abc import Callable
from typing import TypeVar

from ..backends.lifetime import die_with_parent

T = TypeVar("T")

IN_PROCESS = 64 * 2**20  # an SDP estimated below this many bytes is solved in this process
POLL = 0.1  # seconds between the parent's looks at the child (an interrupt waits at most this)


class Crashed(Exception):
    """The child ended without an answer: the reason names its signal or exit code."""


def run(work: Callable[..., T], *args: object, estimate: int) -> T:
    """work(*args), in a forked child when `estimate` (the SDP's memory, in bytes) is at least
    IN_PROCESS; raises `Crashed` when the child dies without an answer. A plain fork, not
    multiprocessing: a `--jobs` pool's workers are daemons, which multiprocessing forbids
    children."""
    if estimate < IN_PROCESS:
        return work(*args)
    parent = os.getpid()
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: answer through the pipe, never return into the parent's code
        code = 0
        try:
            os.close(read)
            faulthandler.disable()  # the parent reports the child's end; no second trace on the shared stderr
            die_with_parent(parent)
            data = pickle.dumps(work(*args))
            view = memoryview(data)
            while view:
                view = view[os.write(write, view) :]
        except BaseException:
            code = 70
        finally:
            os._exit(code)
    os.close(write)
    chunks: list[bytes] = []
    try:
        while True:
            ready, _, _ = select.select([read], [], [], POLL)
            if ready:
                chunk = os.read(read, 1 << 20)
                if not chunk:
                    break
                chunks.append(chunk)
        _, status = os.waitpid(pid, 0)
        pid = 0
        if status != 0 or not chunks:
            raise Crashed(_ended(status))
        return pickle.loads(b"".join(chunks))  # the answer of our own forked child, never bytes a user gave
    finally:
        os.close(read)
        if pid:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)


def _ended(status: int) -> str:
    if os.WIFSIGNALED(status):
        name = signal.Signals(os.WTERMSIG(status)).name
        why = " (an abort: the solver could not allocate its memory, or crashed)" if name == "SIGABRT" else ""
        return f"the solver process ended with {name}{why}"
    return f"the solver process ended with exit code {os.WEXITSTATUS(status)} and no answer"
