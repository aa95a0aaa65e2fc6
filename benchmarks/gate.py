"""Wall time of the CI gate: `check specs/ --jobs 2` and `recheck` of its certificates, paired.

Each round runs both commands one after the other, alternating which goes first, so load on
a shared machine hits both alike; it prints both medians and the median ratio, with the exit
codes seen (check expects 1: two specs are refuted on purpose; recheck expects 0, every
certificate re-verified by the kernel, see specs/EXPECTED). recheck reads the certificates
the round's check just wrote (into a temporary directory), so the figures hold for the
current code even while the committed certificates/ await regeneration.

    .venv/bin/python benchmarks/gate.py [--runs N]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CLI = [sys.executable, "-m", "cips_verify.cli.main"]


def timed(argv: list[str]) -> tuple[float, int]:
    start = time.perf_counter()
    code = subprocess.run(argv, cwd=ROOT, check=False, capture_output=True).returncode
    return time.perf_counter() - start, code


def main() -> None:
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--runs", type=int, default=5, help="paired rounds (default 5)")
    runs = args.parse_args().runs
    with tempfile.TemporaryDirectory() as scratch:
        out = Path(scratch) / "certificates"
        check = CLI + ["check", "specs/", "--jobs", "2", "--format", "json", "--certificates", str(out)]
        timed(check)  # the certificates recheck reads; not timed
        files = sorted(str(p) for p in out.glob("*.json"))
        recheck = CLI + ["recheck", *files, "--root", str(ROOT)]
        times: dict[str, list[float]] = {"check": [], "recheck": []}
        codes: dict[str, set[int]] = {"check": set(), "recheck": set()}
        for i in range(runs):
            order = [("check", check), ("recheck", recheck)]
            for name, argv in order if i % 2 == 0 else order[::-1]:
                seconds, code = timed(argv)
                times[name].append(seconds)
                codes[name].add(code)
    for name, label in (("check", "check specs/ --jobs 2"), ("recheck", f"recheck ({len(files)} certificates)")):
        print(
            f"{label:32} median {statistics.median(times[name]):7.2f} s over {runs} paired runs "
            f"(exit codes {sorted(codes[name])})"
        )
    ratios = [r / c for r, c in zip(times["recheck"], times["check"])]
    print(f"{'recheck / check':32} median {statistics.median(ratios):7.3f}")


if __name__ == "__main__":
    main()
