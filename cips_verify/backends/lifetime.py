"""A child process ends when its parent does, even when the parent is killed with SIGKILL.

A solver worker blocked in a long query (z3 on a hard nonlinear formula, an SDP) never reads its
pipe, so it would not see its parent go, and an aborted or killed `check` left its worker running
for as long as the query took (minutes, a whole core). On Linux the kernel delivers a signal to
the child when its parent thread exits (prctl PR_SET_PDEATHSIG); elsewhere the child still ends
on EOF of its pipe (`z3_worker._serve`) between queries.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import signal
import sys

PR_SET_PDEATHSIG = 1  # linux/prctl.h


def die_with_parent(parent: int) -> None:
    """In a freshly forked child of `parent`: be sent SIGKILL when the parent exits; exit at once
    if it has already gone (it may die between the fork and this call)."""
    if sys.platform.startswith("linux"):
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    if os.getppid() != parent:
        os._exit(0)
