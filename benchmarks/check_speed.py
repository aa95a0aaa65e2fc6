"""End-to-end speed of `cips-verify check` and `prove`, against the import floor (issue 13).

The floor is `python -c "import z3, sympy"`: no run of the command can be faster. Each round
runs the floor and every command once, in an order that rotates from round to round, and
divides each command's time by the floor's time of the same round; the ratios' median over the
rounds is printed with their range. Pairing and alternating make the ratios hold under the load
of a shared machine, where unpaired medians of runs in a fixed order do not (a slow minute lands
on one side only). Goals: v2v `check` at most 1.3x the floor, `uav_slam` 1.5x, `prove` 1.5x.

Bytecode: with PYTHONDONTWRITEBYTECODE set, every run compiles the package from source (about
0.3 s here), which an installed package never does. The runs therefore cache bytecode in a
temporary directory (PYTHONPYCACHEPREFIX), filled by one unmeasured warm-up round; `--as-is`
keeps the caller's environment instead. The script also says whether cvxpy, casadi or numpy
were imported on the v2v check path (a 1-D spec needs none of them, README "Install and run").

    .venv/bin/python benchmarks/check_speed.py [--rounds 9] [--as-is]

Measured on the shared 2-core machine, 7 rounds in one run (floor 0.367 s): v2v 1.68x, uav_slam
2.15x, prove 2.70x the floor (the stop before: 1.66x, 2.48x, 3.05x). sympy.physics is no longer
imported (uav_slam's horizons solve their linear and quadratic factors by the formula, not by
sympy.roots, whose simplify imported it). Where the rest goes (best of 7 runs each, seconds):
`import z3, sympy` 0.332; with sympy.tensor.tensor, which sympy's own Add imports at its first
use and every spec needs, 0.366; the modules a check imports 0.448 (1.35x the floor before any
work); v2v check 0.68. So v2v's goal of 1.3x is below what the imports alone take. prove's z3
calls take 0.5-0.9 s by themselves (62 theorems, `Solver.check`), more than 1.5x the floor
before the first theorem is built: neither goal can be met by this pipeline as it is; caching
verdicts would not be a proof.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FLOOR = ("import z3, sympy", [sys.executable, "-c", "import z3, sympy"])
COMMANDS = {
    "check v2v_platoon": [sys.executable, "-m", "cips_verify.cli", "check", "specs/v2v_platoon.yaml"],
    "check uav_slam": [sys.executable, "-m", "cips_verify.cli", "check", "specs/uav_slam.yaml"],
    "prove": [sys.executable, "-m", "cips_verify.cli", "prove"],
}
GOALS = {"check v2v_platoon": 1.3, "check uav_slam": 1.5, "prove": 1.5}
HEAVY = ("cvxpy", "casadi", "numpy")


def seconds(argv: list[str], env: dict[str, str]) -> float:
    start = time.perf_counter()
    subprocess.run(argv, cwd=ROOT, env=env, check=False, capture_output=True)
    return time.perf_counter() - start


def rounds(n: int, env: dict[str, str]) -> dict[str, list[float]]:
    """Seconds per command (the floor included), one per round; the order rotates by one each round."""
    runs = [FLOOR, *COMMANDS.items()]
    took: dict[str, list[float]] = {name: [] for name, _ in runs}
    for k in range(n):
        order = runs[k % len(runs):] + runs[:k % len(runs)]
        for name, argv in order:
            took[name].append(seconds(argv, env))
    return took


def heavy_imports(env: dict[str, str]) -> list[str]:
    code = (
        "import sys; from cips_verify.cli import main; main(['check', 'specs/v2v_platoon.yaml']);"
        f"print(' '.join(m for m in {HEAVY!r} if m in sys.modules), file=sys.stderr)"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True, text=True)
    return out.stderr.split()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=9)
    parser.add_argument("--as-is", action="store_true", help="keep the environment's bytecode settings")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ)
        if not args.as_is:
            env.pop("PYTHONDONTWRITEBYTECODE", None)
            env["PYTHONPYCACHEPREFIX"] = cache
            rounds(1, env)  # warm-up: fills the bytecode cache, not measured
        took = rounds(args.rounds, env)
        heavy = heavy_imports(env)
    floor = took.pop(FLOOR[0])
    print(f"{args.rounds} rounds, order rotating, bytecode {'as the environment says' if args.as_is else 'cached'}")
    print(f"{'python -c ' + repr(FLOOR[0]):<34} median {statistics.median(floor):.3f} s "
          f"(range {min(floor):.3f}-{max(floor):.3f} s)")
    for name, values in took.items():
        ratios = [v / f for v, f in zip(values, floor)]
        median = statistics.median(ratios)
        print(f"{name:<34} median {median:.2f}x the floor (range {min(ratios):.2f}-{max(ratios):.2f}x; "
              f"goal <= {GOALS[name]}x: {'met' if median <= GOALS[name] else 'NOT met'}); "
              f"best {min(values):.3f} s = {min(values) / min(floor):.2f}x the floor's best")
    none = "none of " + ", ".join(HEAVY)
    print(f"imported by check v2v_platoon: {', '.join(heavy) if heavy else none}")


if __name__ == "__main__":
    main()
