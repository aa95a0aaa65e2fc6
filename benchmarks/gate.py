"""Wall time of the CI gate: `check specs/ --jobs 2` and `recheck certificates/*.json`.

Prints the median of 5 process runs of each, with the exit codes seen (the gate on specs/
expects 1: two specs are refuted on purpose; recheck expects 2 while some certificates are
undecided by cvc5, see specs/EXPECTED).

    .venv/bin/python benchmarks/gate.py
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RUNS = 5
CLI = [sys.executable, "-m", "cips_verify.cli"]


def median_seconds(argv: list[str]) -> tuple[float, set[int]]:
    times, codes = [], set()
    for _ in range(RUNS):
        start = time.perf_counter()
        codes.add(subprocess.run(argv, cwd=ROOT, check=False, capture_output=True).returncode)
        times.append(time.perf_counter() - start)
    return statistics.median(times), codes


def main() -> None:
    certificates = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "certificates").glob("*.json"))
    runs = {
        "check specs/ --jobs 2": CLI + ["check", "specs/", "--jobs", "2", "--format", "json"],
        f"recheck certificates/*.json ({len(certificates)} files)": CLI + ["recheck", *certificates],
    }
    for label, argv in runs.items():
        seconds, codes = median_seconds(argv)
        print(f"{label:45} median {seconds:7.2f} s over {RUNS} runs (exit codes {sorted(codes)})")


if __name__ == "__main__":
    main()
