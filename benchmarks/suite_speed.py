"""The test suite's wall time: the inner loop (`pytest -m "not slow"`, goal under 60 s on the
shared 2-core machine) and, with --full, the whole suite that CI runs.

Each round times the import floor (`python -c "import z3, sympy"`, as check_speed.py) and then
the inner loop, so that a slow host shows as a slow floor in the same round: the suite's time
is printed with the floor beside it and their ratio, the median over the rounds last.

    .venv/bin/python benchmarks/suite_speed.py [--rounds 3] [--full]

Measured on the shared 2-core machine: the inner loop (1,493 tests) in 48.4 / 49.5 / 50.1 s with
floors of 0.43-0.55 s; later, busier (floors 0.54-0.63 s, 1,499 tests), 54.2 / 53.8 / 60.1 s
(median 54.2 s, 96x the floor). At the start of the stop it took 68-76 s (floors 0.39-0.82 s);
the whole suite on a clean clone (`.ci/run`) 2,407 tests in 9 min 20 s, 10 min 15 s in all. What did it, in the tests alone (no test was dropped or moved to `slow`):
- the schema tests built their validator, checked against the metaschema, on every call (35 ms,
  5 s of the suite): once a session now;
- certificate and gate tests that need only a check's files, exit code and text run it in the
  test's process (`check_here`, 0.1-0.2 s) instead of a fresh interpreter (half a second);
- the corpus's refutations are re-checked on the run test_corpus makes, not on a second check
  of the same specs; the peanut of the under-approximation tests is derived once;
- cppcheck runs its MISRA addon on the tests' interpreter, not a version manager's `python3`
  shim (0.63 -> 0.29 s a run);
- each test process freezes its heap as the session ends (the exit's collections took about a
  second); the nonlinear theorems are picked from the committed SMT-LIB2 files at collection.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time

from check_speed import FLOOR, ROOT, seconds

GOAL_S = 60.0


def suite(marks: str | None) -> tuple[float, str]:
    """Wall seconds of one run and its pytest summary line (what passed, failed, skipped)."""
    argv = [sys.executable, "-m", "pytest", "-p", "no:cacheprovider", *(["-m", marks] if marks else [])]
    start = time.perf_counter()
    done = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, check=False)
    took = time.perf_counter() - start
    last = done.stdout.strip().splitlines()[-1] if done.stdout.strip() else f"exit {done.returncode}"
    return took, last.strip("= ")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--full", action="store_true", help="also time the whole suite once, as CI runs it")
    args = parser.parse_args()
    env = dict(os.environ)
    ratios, times = [], []
    for k in range(1, args.rounds + 1):
        floor = seconds(FLOOR[1], env)
        took, summary = suite("not slow")
        times.append(took)
        ratios.append(took / floor)
        print(f"round {k}: floor {floor:.2f} s, inner loop {took:.1f} s ({took / floor:.0f}x the floor): {summary}")
    median = statistics.median(times)
    print(
        f"inner loop: median {median:.1f} s over {args.rounds} rounds (goal under {GOAL_S:.0f} s: "
        f"{'met' if median < GOAL_S else 'NOT met'}), median {statistics.median(ratios):.0f}x the floor"
    )
    if args.full:
        took, summary = suite(None)
        print(f"whole suite: {took / 60:.1f} min: {summary}")


if __name__ == "__main__":
    main()
