"""Seconds of `cips-verify simulate --monte-carlo` on specs/v2v_platoon_brownian.yaml (1-D).

    .venv/bin/python benchmarks/monte_carlo_speed.py [--paths 100000] [--steps 256] [--repeat 3]

Times each run of the Monte Carlo check apart (the open loop at the proved trigger, the closed
loop on A (-) rho, the exact law where it is about 1e-2) and their sum, after the spec's chance
quantities are derived (they are cached per model, so not timed). The aim: 10^5 paths in under
10 s on two cores. Medians of --repeat runs; the machine's load shows in them.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

from cips_verify.model import build
from cips_verify.simulation import chance, chance_case
from cips_verify.spec import load_spec

SPEC = Path(__file__).resolve().parent.parent / "specs" / "v2v_platoon_brownian.yaml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--paths", type=int, default=100_000)
    parser.add_argument("--steps", type=int, default=256)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    case = chance_case.case(build(load_spec(SPEC)))
    runs = {
        "open loop": lambda rng: chance.check_open(case, args.paths, args.steps, rng, 0.95),
        "closed loop": lambda rng: chance.check_closed(case, args.paths, rng, 0.95),
        "exact law": lambda rng: chance.check_law(case, args.paths, args.steps, rng, 0.95),
    }
    total = 0.0
    print(f"{SPEC.name}: {args.paths} paths, {args.steps} steps a life, median of {args.repeat}")
    for name, run in runs.items():
        seconds = []
        for seed in range(args.repeat):
            began = time.perf_counter()
            run(np.random.default_rng(seed))
            seconds.append(time.perf_counter() - began)
        median = statistics.median(seconds)
        total += median
        print(f"  {name:12} {median:7.2f} s")
    print(f"  {'all three':12} {total:7.2f} s")


if __name__ == "__main__":
    main()
