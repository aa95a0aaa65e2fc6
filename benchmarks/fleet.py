"""A fleet of specs: N variants of specs/v2v_platoon.yaml (other latencies and closing speeds),
checked with `--jobs 2` and with `--executor dask --jobs 2` (a two-worker LocalCluster made for
the run); both walls, their ratio (goal: Dask's at most 1.2x the pool's) and whether the two
reports are the same bytes, as they must be.

    .venv/bin/python benchmarks/fleet.py [--n 200]

Each variant keeps the platoon's shape (gap >= 3 m, dt = 0.3 s, reset to 20 m) with a latency
of 0.05-0.25 s and a closing speed of 6-10.5 m/s, and states no claims (the claimed threshold
and trigger time are the platoon's own), so every variant proves.

Measured at N = 200 on the shared 2-core machine (load average 2.4-5.7 from other work): --jobs 2
22.3 s, dask 24.3 s (1.09x); again 24.1 s both (1.00x); the reports the same bytes each time.
Before the local cluster's profiler was turned off and its timers slowed
(`executors.LOCAL_CONFIG`): 11.6 s and 14.7 s (1.27x).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BASE = ROOT / "specs" / "v2v_platoon.yaml"
GOAL = 1.2
LATENCIES = ("0.05", "0.1", "0.15", "0.2", "0.25")
DRIFTS = ("6", "6.5", "7", "7.5", "8", "8.5", "9", "9.5", "10", "10.5")


def variant(index: int) -> str:
    """The platoon with the index's latency and closing speed (every pair, then again)."""
    text = BASE.read_text().split("\nclaims:")[0] + "\n"
    latency, drift = LATENCIES[index % len(LATENCIES)], DRIFTS[index // len(LATENCIES) % len(DRIFTS)]
    text = text.replace("name: v2v-platoon", f"name: v2v-platoon-{index:04d}")
    text = text.replace("lipschitz: 8.5 ", f"lipschitz: {drift} ")
    return text.replace("latency: 0.1 ", f"latency: {latency} ")


def check(folder: Path, *options: str) -> tuple[float, int, str]:
    """Wall seconds, exit code and stdout of one `check` of the folder's specs."""
    argv = [sys.executable, "-m", "cips_verify.cli.main", "check", str(folder), "--jobs", "2", "-q", "--no-timings", *options]
    start = time.perf_counter()
    done = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, check=False)
    return time.perf_counter() - start, done.returncode, done.stdout


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=200, help="how many variants (default 200)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as where:
        folder = Path(where)
        for index in range(args.n):
            (folder / f"platoon_{index:04d}.yaml").write_text(variant(index))
        pool = check(folder)
        dask = check(folder, "--executor", "dask")
    for name, (took, code, _) in (("--jobs 2", pool), ("--executor dask --jobs 2", dask)):
        print(f"{name:26} {took:7.1f} s  exit {code}  ({args.n / took:.1f} specs/s)")
    ratio = dask[0] / pool[0]
    print(f"dask / pool: {ratio:.2f}x (goal at most {GOAL}x: {'met' if ratio <= GOAL else 'missed'})")
    print(f"reports identical: {'yes' if pool[1:] == dask[1:] else 'NO'}; last line: {pool[2].strip().splitlines()[-1]}")


if __name__ == "__main__":
    main()
