"""A solver worker ends with its parent, even a parent killed by SIGKILL in the middle of a long
z3 query (before, the worker ran the query to its end, minutes of a core, as an orphan).

The query: a 3-D ball of radius 4 inside the ball of radius 5 eroded by 1, at the boundary
(radius 4 + 1 = 5 exactly), which z3's nonlinear tactics do not decide within a minute. A parent
process starts a `Worker`, asks it this query with a 120 s budget and is killed while the worker
solves; the worker must be gone within a few seconds. The parent of `check --jobs 2` is a pool
worker, which is given the same lifetime (`runner`).
"""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

QUERY = """(declare-fun x () Real)
(declare-fun y () Real)
(declare-fun z () Real)
(declare-fun u () Real)
(declare-fun v () Real)
(declare-fun w () Real)
(assert (and (<= (+ (* u u) (* v v) (* w w)) 1.0) (>= (+ 16.0 (* (- 1.0) (* x x)) (* (- 1.0) (* y y)) (* (- 1.0) (* z z))) 0.0)
  (< (+ 25.0 (* (- 1.0) (* (+ u x) (+ u x))) (* (- 1.0) (* (+ v y) (+ v y))) (* (- 1.0) (* (+ w z) (+ w z)))) 0.0)))
"""
PARENT = textwrap.dedent("""
    import sys
    from cips_verify.backends.z3_worker import Worker
    worker = Worker()
    print(worker.process.pid, flush=True)
    worker.ask(("solve", sys.stdin.read(), 120000, True, ()), 120.0)
""")


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().split()[2]
    except FileNotFoundError:
        return False
    return state != "Z"


def _cpu_ticks(pid: int) -> int:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return int(fields[11]) + int(fields[12])  # utime + stime


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc and relies on PR_SET_PDEATHSIG")
def test_the_worker_ends_when_its_parent_is_killed_mid_query():
    parent = subprocess.Popen([sys.executable, "-c", PARENT], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        worker = int(parent.stdout.readline())
        parent.stdin.write(QUERY)
        parent.stdin.close()
        before = _cpu_ticks(worker)
        time.sleep(2)
        assert _cpu_ticks(worker) > before, "the worker is not solving"  # the premise: it is busy
        parent.send_signal(signal.SIGKILL)
        parent.wait()
        deadline = time.monotonic() + 5
        while time.monotonic() < deadline and _alive(worker):
            time.sleep(0.1)
        assert not _alive(worker), "the worker outlived its killed parent"
    finally:
        if parent.poll() is None:
            parent.kill()
        parent.wait()
        parent.stdout.close()
        subprocess.run(["pkill", "-KILL", "-P", str(parent.pid)], check=False)
