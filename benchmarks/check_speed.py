"""End-to-end speed of `cips-verify check` and `prove`, against the import floor.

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

Measured on the shared 2-core machine, 15 rounds in one run (floor median 0.535 s, best 0.391 s;
the host was noisy, single rounds ranged 0.77-1.92x): v2v 1.03x the floor (best of 15: 1.05x),
uav_slam 1.41x (1.44x), prove 1.18x (1.51x); the stop before: 1.68x, 2.15x, 2.70x. What did it:
- the z3 worker is forked before sympy is imported (backends/z3_worker.py imports neither), so z3
  loads on the other core while the command imports sympy: a check never waits for z3's import;
- one z3 context per spec instead of a fresh one for every witness query (10 ms and 20 MB each):
  v2v's 11 queries cost 0.044 s instead of 0.16 s of waiting;
- the imports run with the cyclic garbage collector off (cli.run; what they made is then frozen):
  `import sympy` alone, best of 10, 0.470 s -> 0.342 s; a sequential check keeps it off while it
  works and collects between specs (uav_slam's check 9% faster, a 1024-facet polygon's 22%, at
  the same peak memory); other subcommands turn it back on;
- the command exits with os._exit once its streams are flushed and no child is left: tearing
  down an interpreter that imported sympy took 0.1-0.15 s (cli.run);
- `prove` decides its 62 theorems in two fixed groups of forked processes, and finds a refuted
  theorem's constants through z3's C API (0.116 -> 0.051 s over the 31 refuted ones).
What is left, best of 5 runs each (seconds, collector on): `import sympy` and its sympy.tensor
(imported by the first Add) 0.39 with yaml; the package's own modules 0.07 (about half of it the
generated code of 67 frozen dataclasses); v2v's check itself 0.10 (0.044 of it z3); uav_slam's
0.30, mostly sympy building and comparing max(0.55 h, 0.95 sqrt(h)) the first time (the same work
repeated takes half as long).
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
    "check v2v_platoon": [sys.executable, "-m", "cips_verify.cli.main", "check", "specs/v2v_platoon.yaml"],
    "check uav_slam": [sys.executable, "-m", "cips_verify.cli.main", "check", "specs/uav_slam.yaml"],
    "prove": [sys.executable, "-m", "cips_verify.cli.main", "prove"],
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
        order = runs[k % len(runs) :] + runs[: k % len(runs)]
        for name, argv in order:
            took[name].append(seconds(argv, env))
    return took


def heavy_imports(env: dict[str, str]) -> list[str]:
    code = (
        "import sys; from cips_verify.cli.main import main; main(['check', 'specs/v2v_platoon.yaml']);"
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
    print(
        f"{'python -c ' + repr(FLOOR[0]):<34} median {statistics.median(floor):.3f} s (range {min(floor):.3f}-{max(floor):.3f} s)"
    )
    for name, values in took.items():
        ratios = [v / f for v, f in zip(values, floor)]
        median = statistics.median(ratios)
        print(
            f"{name:<34} median {median:.2f}x the floor (range {min(ratios):.2f}-{max(ratios):.2f}x; "
            f"goal <= {GOALS[name]}x: {'met' if median <= GOALS[name] else 'NOT met'}); "
            f"best {min(values):.3f} s = {min(values) / min(floor):.2f}x the floor's best"
        )
    none = "none of " + ", ".join(HEAVY)
    print(f"imported by check v2v_platoon: {', '.join(heavy) if heavy else none}")


if __name__ == "__main__":
    main()
