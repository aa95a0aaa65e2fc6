"""Engine steps per second of `cips-verify simulate` (one step = one sample period of Alg 2).

    .venv/bin/python benchmarks/simulate_speed.py [--repeat 5] [--steps 1000000]

Two runs of the canonical closed loop on specs/v2v_platoon.yaml (dt = 0.3 s), in exact and in
float mode: the paper's 100 s (334 steps, the V2V braking scenario) and a long adversarial run
(10^6 steps: 300000 s). "engine" times the schedule of requests alone (`engine.schedule`);
"run" adds the safety readings (clearance and violations at every sample and regeneration).
Medians of --repeat runs; the machine's load shows in them.
"""

from __future__ import annotations

import argparse
import statistics
import time
from fractions import Fraction
from pathlib import Path

import numpy as np

from cips_verify.simulation.arith import EXACT, FLOAT, Arith
from cips_verify.simulation.engine import schedule
from cips_verify.simulation.harness import SCENARIOS, clock_for, prepare
from cips_verify.simulation.policies import canonical
from cips_verify.simulation.safety import assess
from cips_verify.spec import load_spec

SPEC = Path(__file__).resolve().parent.parent / "specs" / "v2v_platoon.yaml"


def measure(scenario: str, window: Fraction, arith: Arith, repeat: int) -> tuple[int, int, float, float]:
    setup = prepare(load_spec(SPEC))
    policy = canonical(setup.model, setup.quantities)
    clock = clock_for(setup, [policy], window)
    world = SCENARIOS[scenario][0](setup, clock, policy, 0, Fraction(1))
    engine, total, count = [], [], 0
    for _ in range(repeat):
        began = time.perf_counter()
        found, _ = schedule(policy, world, clock, arith)
        middle = time.perf_counter()
        assess(world, setup.admissible, clock, np.concatenate([[0], found + clock.latency]), arith)
        engine.append(middle - began)
        total.append(time.perf_counter() - began)
        count = len(found)
    return clock.samples, count, statistics.median(engine), statistics.median(total)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--steps", type=int, default=10**6, help="steps of the adversarial run")
    args = parser.parse_args()
    runs = [
        ("V2V braking, 100 s", "v2v", Fraction(100)),
        (f"adversary, {args.steps} steps", "adversary", Fraction(3, 10) * args.steps),
    ]
    print(
        f"{'run':<28} {'mode':<6} {'steps':>8} {'requests':>8} {'engine s':>9} {'engine steps/s':>15} {'run s':>8} {'run steps/s':>12}"
    )
    for label, scenario, window in runs:
        for arith in (EXACT, FLOAT):
            repeat = args.repeat if scenario == "v2v" else max(1, args.repeat // 2)
            steps, count, engine, total = measure(scenario, window, arith, repeat)
            print(
                f"{label:<28} {arith.name:<6} {steps:>8} {count:>8} {engine:>9.4f} {steps / engine:>15,.0f} {total:>8.4f} {steps / total:>12,.0f}"
            )


if __name__ == "__main__":
    main()
