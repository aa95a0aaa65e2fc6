"""A large SDP's solve runs in a child process (cips_verify/sos/isolated.py): the same answer, an
abort of the child is a `Crashed` failure with its signal, an interrupt of the parent ends the
child at once, and a small one stays in-process."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import numpy as np
import pytest

from cips_verify.sos import isolated

BIG = isolated.IN_PROCESS


def _where_and_sum(values: np.ndarray) -> tuple[int, float]:
    return os.getpid(), float(values.sum())


def _abort() -> None:
    os.abort()


def _sleep(path: str) -> None:
    with open(path, "w") as handle:
        handle.write(str(os.getpid()))
    time.sleep(30)


def test_a_large_solve_answers_from_a_child():
    pid, total = isolated.run(_where_and_sum, np.arange(10.0), estimate=BIG)
    assert pid != os.getpid() and total == 45.0


def test_a_small_solve_stays_in_process():
    assert isolated.run(_where_and_sum, np.arange(3.0), estimate=BIG - 1) == (os.getpid(), 3.0)


def test_an_abort_of_the_child_is_a_crash_with_its_signal():
    with pytest.raises(isolated.Crashed, match="SIGABRT"):
        isolated.run(_abort, estimate=BIG)


class _Stop(Exception):
    pass


def test_an_interrupt_ends_the_child_at_once(tmp_path):
    """The parent's signal handler runs within one poll (0.1 s), and the child is killed before
    the exception leaves `run`: no orphan keeps the core."""

    def stop(signum, frame):
        raise _Stop

    old = signal.signal(signal.SIGALRM, stop)
    signal.setitimer(signal.ITIMER_REAL, 0.5)
    start = time.monotonic()
    try:
        with pytest.raises(_Stop):
            isolated.run(_sleep, str(tmp_path / "pid"), estimate=BIG)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    assert time.monotonic() - start < 5
    child = int((tmp_path / "pid").read_text())
    with pytest.raises(ProcessLookupError):
        os.kill(child, 0)


def test_a_spec_solved_in_children_gets_the_same_verdict_and_numbers(monkeypatch):
    """Every SDP of specs/cassini_peanut.yaml forced into a child: the same verdict and the same
    exact quantities as in-process (the child runs the very same code on the same floats)."""
    import cips_verify

    spec = Path(__file__).resolve().parents[2] / "specs" / "cassini_peanut.yaml"
    inside = cips_verify.check(spec)
    monkeypatch.setattr(isolated, "IN_PROCESS", 0)
    apart = cips_verify.check(spec)
    assert inside.verdict == apart.verdict == "proved"
    assert {k: str(v) for k, v in inside.quantities.items()} == {k: str(v) for k, v in apart.quantities.items()}
