"""Write docs/table1.md: the paper's Table 1 reproduced by `cips-verify simulate` as far as the
paper's stated parameters allow, and where and why the numbers differ (docs/case-studies.md).

    .venv/bin/python benchmarks/make_table1.py [--output docs/table1.md]

Every number in the document comes from a run made here (exact arithmetic unless a table says
float); the paper's numbers are quoted from its Table 1.
"""

from __future__ import annotations

import argparse
import math
from fractions import Fraction
from pathlib import Path

import sympy

from cips_verify.foundation.numbers import show
from cips_verify.simulation.arith import EXACT, FLOAT, exact_sign
from cips_verify.simulation.engine import Run
from cips_verify.simulation.harness import Setup, policies, prepare, simulate
from cips_verify.simulation.policies import SelfTriggered
from cips_verify.simulation.table import markdown, tabulate
from cips_verify.spec import load_spec, load_spec_text

ROOT = Path(__file__).resolve().parent.parent
SPECS = ROOT / "specs"
F = Fraction

PAPER = """| Domain & strategy | Total interventions | Resource reduction | Boundary clearance | Safety violations |
|---|---|---|---|---|
| **Case study 1: V2V platooning** | | | | |
| Static periodic | 2127 packets | baseline (0%) | +4.50 m | 0 |
| Self-triggered CIPS (STC) | 248 packets | 88.34% | +3.85 m | 0 |
| Heuristic ETC | 25 packets | 98.82% | +1.80 m | 0 |
| Canonical CIPS | 15 packets | 99.30% | +1.41 m | 0 |
| **Case study 2: 3D UAV SLAM** | | | | |
| Static periodic | 286 wake-ups | baseline (0%) | +0.94 m | 0 |
| Heuristic ETC | 48 wake-ups | 83.22% | +0.13 m | 0 |
| Self-triggered CIPS (STC) | 47 wake-ups | 83.57% | +0.11 m | 0 |
| Canonical CIPS | 40 wake-ups | 86.01% | +0.00 m | 0 |"""


def exact_text(value: object, digits: int = 4) -> str:
    if isinstance(value, float):
        return f"{value:+.{digits}g}"
    v = sympy.sympify(value)
    return ("+" if exact_sign(v) > 0 else "") + show(v, digits)


def by_name(runs: list[Run]) -> dict[str, Run]:
    return {r.policy.name: r for r in runs}


def table(setup: Setup, runs: list[Run]) -> str:
    return markdown(tabulate(setup.model.name, [[r] for r in runs], setup.admissible.texts))


def uav() -> tuple[str, dict[str, object]]:
    setup = prepare(load_spec(SPECS / "uav_slam.yaml"))
    model, q = setup.model, setup.quantities
    stated = policies(setup, F(1, 10), (sympy.Rational(5, 4) - model.symbols[0],))
    main = simulate(setup, stated, "trajectory", EXACT)
    at_035 = simulate(setup, policies(setup, F(7, 20))[:1], "trajectory", EXACT)[0]
    twice = SelfTriggered(
        "self-triggered-twice",
        "Self-triggered, L_reg counted twice (wake-up at tau* - 2 L_reg)",
        q.trigger_time - model.effective_latency,
        True,
    )
    twice_run = simulate(setup, [twice], "trajectory", EXACT)[0]
    # the paper's heuristic "evaluates continuously": the same threshold sampled at 1 kHz
    text = (SPECS / "uav_slam.yaml").read_text(encoding="utf-8")
    fine_text = text.replace("sample_period: 0.1 ", "sample_period: 0.001 ")
    assert fine_text != text, "uav_slam.yaml no longer states 'sample_period: 0.1'"
    fine = prepare(load_spec_text(fine_text, "uav_slam.yaml (dt = 1 ms)"))
    continuous = simulate(fine, policies(fine, F(1, 10), (sympy.Rational(5, 4) - model.symbols[0],))[2:3], "trajectory", FLOAT)[0]
    adversarial = simulate(setup, stated, "adversary", EXACT)
    runs = by_name(main)
    numbers = dict(
        runs=runs,
        at_035=at_035,
        twice=twice_run,
        continuous=continuous,
        q=q,
        bound=sympy.solve(q.robust_region[0], model.symbols[0])[0],
        e11=max(0, math.ceil((F(100) - F(str(q.tau_dt))) / F(str(q.min_inter_request)))),
    )
    sections = [
        "### Under the paper's envelope, the stated parameters (exact)",
        "",
        "After every reset the cross-track error follows the paper's worst-case envelope "
        "C_upper(s) = max(0.55 s, 0.95 sqrt(s)) (`--scenario trajectory`: the spec's trajectory); "
        "10 Hz sampling, L_reg = 0.35 s, A = {e <= 1.5}, the heuristic threshold r <= 1.25 m.",
        "",
        table(setup, main),
        "### Variants that locate the paper's numbers",
        "",
        "| run | interventions | min clearance |",
        "|---|---|---|",
        f"| static periodic every 0.35 s (not the stated 10 Hz) | {at_035.interventions} | {exact_text(at_035.safety.clearance)} |",
        f"| self-triggered with L_reg counted twice (wake-up tau* - 2 L_reg after each reset) | {twice_run.interventions} | {exact_text(twice_run.safety.clearance)} |",
        f'| heuristic r <= 1.25 m monitored at 1 kHz ("evaluating continuously"; float mode) | {continuous.interventions} | {exact_text(continuous.safety.clearance)} |',
        "",
        "### Under the adversary (exact)",
        "",
        "The envelope is one admissible path; the modulus admits others. The adversary stops on each "
        "closed-loop region's boundary at a sample and then drifts at the full modulus while the engine "
        "cannot see it.",
        "",
        table(setup, adversarial),
    ]
    return "\n".join(sections), numbers


def v2v() -> tuple[str, dict[str, object]]:
    setup = prepare(load_spec(SPECS / "v2v_platoon.yaml"))
    gap = setup.model.symbols[0]
    stated = policies(setup, F(1, 25), (gap - sympy.Rational(31, 5),))
    braking = simulate(setup, stated, "v2v", EXACT)
    adversarial = simulate(setup, stated, "adversary", EXACT)
    seeds = 100
    swept = [simulate(setup, stated, "random", FLOAT, seed=s) for s in range(seeds)]
    sweep = markdown(tabulate(setup.model.name, [list(col) for col in zip(*swept)], setup.admissible.texts))
    printed = prepare(load_spec(SPECS / "v2v_alg2_as_printed.yaml"))
    as_printed = simulate(printed, policies(printed, F(1, 25))[2:], "adversary", EXACT)
    numbers = dict(braking=by_name(braking), adversarial=by_name(adversarial), printed=by_name(as_printed))
    sections = [
        "### The paper's braking event, with the kinematics stated here (exact)",
        "",
        "`--scenario v2v`: leader and follower cruise at 25 m/s; at t = 0.6 s the leader brakes at "
        "8 m/s^2 until it has shed 8.5 m/s (so the closing speed reaches the drift bound L = 8.5 m/s "
        "and never exceeds it), then holds 16.5 m/s. Between packets the follower holds the speed the "
        "leader had when the last packet was sent; a packet that takes effect restores the spec's 20 m "
        "gap (Axiom 1, idealised as instantaneous). The initial gap is 20 m. None of this is in the "
        "paper.",
        "",
        table(setup, braking),
        "### Under the adversary (exact)",
        "",
        table(setup, adversarial),
        f"### {seeds} random admissible drifts, seeds 0-{seeds - 1} (float, ties re-decided exactly)",
        "",
        sweep,
        "### Alg 2 exactly as printed: regenerations take effect at the next sample (specs/v2v_alg2_as_printed.yaml, exact)",
        "",
        table(printed, as_printed),
    ]
    return "\n".join(sections), numbers


def cell(run: Run) -> str:
    violated = f", leaves A by {exact_text(run.safety.depth).lstrip('+')}" if run.safety.violations else ""
    return f"{run.interventions}, {exact_text(run.safety.clearance)}{violated}"


def summary(u: dict[str, object], v: dict[str, object]) -> str:
    runs, b, a = u["runs"], v["braking"], v["adversarial"]
    return "\n".join(
        [
            "## Summary: interventions and minimum clearance, paper against here",
            "",
            "| row of Table 1 | paper | stated parameters | what reproduces the paper's number |",
            "|---|---|---|---|",
            f"| UAV static periodic | 286, +0.94 | 10 Hz: {cell(runs['periodic'])} | a 0.35 s period: {cell(u['at_035'])} |",
            f"| UAV heuristic ETC (1.25 m) | 48, +0.13 | sampled at 10 Hz: {cell(runs['heuristic'])} | monitored at 1 kHz: {cell(u['continuous'])} |",
            f"| UAV self-triggered | 47, +0.11 | tau* - L_reg after each reset: {cell(runs['self-triggered'])} | L_reg counted twice: {cell(u['twice'])}; 47 = ceil(100 / (tau* - L_reg)) |",
            f"| UAV canonical | 40, +0.00 | sound region for the modulus: {cell(runs['canonical'])} | the self-triggered schedule: {cell(runs['self-triggered'])} |",
            f"| V2V static periodic (25 Hz) | 2127, +4.50 m | braking: {cell(b['periodic'])}; adversary: {cell(a['periodic'])} | none: 25 Hz x 100 s is 2500 |",
            f"| V2V self-triggered | 248, +3.85 m | braking: {cell(b['self-triggered'])}; adversary: {cell(a['self-triggered'])} | not stated in the paper |",
            f"| V2V heuristic ETC (6.20 m) | 25, +1.80 m | braking: {cell(b['heuristic'])}; adversary: {cell(a['heuristic'])} | not stated in the paper |",
            f"| V2V canonical (the paper's 5.55 m) | 15, +1.41 m | braking: {cell(b['published'])}; adversary: {cell(a['published'])} | not stated in the paper |",
            f"| V2V canonical, sound 6.4 m (E1) | - | braking: {cell(b['canonical'])}; adversary: {cell(a['canonical'])} | - |",
            "",
        ]
    )


def differences(u: dict[str, object], v: dict[str, object]) -> str:
    runs, q = u["runs"], u["q"]
    b, a = v["braking"], v["adversarial"]
    return "\n".join(
        [
            "## Where and why the numbers differ",
            "",
            "### Case study 2 (UAV): reproducible under stated assumptions",
            "",
            f"- **Canonical 40 wake-ups, 86.01%, +0.00 m** is reproduced exactly by the self-triggered "
            f"schedule: a wake-up tau* - L_reg = {show(q.trigger_time)} s after each reset lands at "
            f"tau* = {show(q.tau_star.crossing.exact)} s, where the envelope reaches 1.5 m: "
            f"{runs['self-triggered'].interventions} wake-ups in [0, 100), clearance "
            f"{exact_text(runs['self-triggered'].safety.clearance)}, and 1 - 40/286 = 86.01%. This is "
            'the recomputed "40 wake-ups in 100 s" of docs/case-studies.md and correction E11\'s minimal count max(0, ceil((T - t_1) / tau*)).',
            f"- **The sound closed loop needs {runs['canonical'].interventions}, not 40.** Its region "
            f"e <= 1.5 - w(0.45) = {show(u['bound'])} must hold against every "
            "path the modulus admits from a sample, including a fresh sqrt burst (w(h) = 0.95 sqrt(h) is "
            "steep for small h); the open loop knows the path started at the reset. So the envelope is "
            f"detected at the first sample after tau_dt's crossing: requests every {show(q.min_inter_request)} s "
            f"from {show(q.tau_dt)} s, {u['e11']} = ceil((100 - 0.9) / 1.2), E11's count for its own horizon. "
            "The remark that closed and open loop give the same 40 (docs/case-studies.md) holds for a closed loop that "
            "knows the trajectory, not for one that is sound for the modulus.",
            f"- **Static periodic 286 wake-ups, +0.94 m** is a 0.35 s period: every 0.35 s gives "
            f"{u['at_035'].interventions} wake-ups and clearance {exact_text(u['at_035'].safety.clearance)}; the "
            f"stated 10 Hz gives {runs['periodic'].interventions}.",
            f"- **STC 47 wake-ups, +0.11 m** counts the latency twice: waking tau* - 2 L_reg after each "
            f"reset lands at tau* - L_reg = {show(q.trigger_time)} s, where the clearance is "
            f"{exact_text(u['twice'].safety.clearance)} (the paper's +0.11); 47 = ceil(100 / (tau* - L_reg)), "
            f"while the schedule makes {u['twice'].interventions} wake-ups in [0, 100).",
            f"- **Heuristic 48 wake-ups, +0.13 m** is the threshold r <= 1.25 m monitored continuously: at "
            f"1 kHz it makes {u['continuous'].interventions} wake-ups with clearance "
            f"{exact_text(u['continuous'].safety.clearance)}; sampled at the stated 10 Hz it makes "
            f"{runs['heuristic'].interventions} with clearance {exact_text(runs['heuristic'].safety.clearance)}. "
            "Under the adversary the 1.25 m threshold leaves A: a static margin of 0.25 m is less than "
            "w(dt + L_reg) = 0.95 sqrt(0.45) = 0.637 m.",
            "- The paper's four UAV counts are consistent with T / period rounded up for two rows and "
            "down for the other two (286 = ceil(100/0.35), 48 = floor(100/2.081), 47 = ceil(100/2.143), "
            "40 = floor(100/2.493)); the engine counts requests in [0, T), which gives 286, 48, 46 and 40.",
            "",
            "### Case study 1 (V2V): the counts depend on a scenario the paper does not give",
            "",
            f"- **Static periodic 2127 packets**: 25 Hz for 100 s is {b['periodic'].interventions} packets "
            "(one every 0.04 s in [0, 100)). No sampling of 100 s at 25 Hz gives 2127.",
            "- **STC 248, heuristic 25, canonical 15 packets** and the clearances +4.50, +3.85, +1.80, "
            "+1.41 m depend on the initial gap, the speeds, the braking profile and what a packet does to "
            "the gap, none of which the paper states. Under the braking event with the kinematics above, "
            f"the self-triggered schedule sends {b['self-triggered'].interventions} packets (tau* = 2 s from "
            f"the 20 m reset: it cannot see that the gap stops closing) and every closed-loop policy "
            f"{b['canonical'].interventions}.",
            f"- **The canonical V2V policy at 5.55 m violates the boundary under the adversary**: the "
            f"published L*dt region (row 'As published') leaves A in every one of its "
            f"{a['published'].interventions} lives, each time by {exact_text(a['published'].safety.depth)} m "
            "(correction E1: 5.55 at a sample, 3.0 at the next, 2.15 when the packet lands 0.1 s later). The "
            f"sound region gap >= 6.4 m makes {a['canonical'].interventions} requests and lands exactly on "
            f"3 m (clearance {exact_text(a['canonical'].safety.clearance)}). The paper's 6.20 m heuristic "
            f"leaves A by {exact_text(a['heuristic'].safety.depth)} m for the same reason.",
            f"- With regenerations taking effect at the next sample (Alg 2 as printed) the sound threshold "
            f"is 8.1 m; it lands exactly on 3 m under the adversary, while 5.55 m misses by "
            f"{exact_text(v['printed']['published'].safety.depth)} m.",
        ]
    )


def document() -> str:
    uav_text, u = uav()
    v2v_text, v = v2v()
    return "\n".join(
        [
            "# Table 1 of the paper, reproduced as far as its stated parameters allow",
            "",
            "Generated by `benchmarks/make_table1.py` with `cips-verify simulate`'s library; regenerate "
            "with `.venv/bin/python benchmarks/make_table1.py` (it writes this file). Exact arithmetic "
            "unless a table says float; window [0, 100) s as in the paper; requests are counted on "
            "[0, T). 'guaranteed' says whether the spec's verified quantities promise the policy never "
            "leaves A (canonical: the sound region A (-) w(dt + L_reg) with the reset inside it; "
            "self-triggered: a wake-up at tau* - L_reg; periodic: no life longer than tau*).",
            "",
            "## The paper's Table 1 (100 s horizon), as published",
            "",
            PAPER,
            "",
            summary(u, v),
            "## Case study 2: UAV SLAM (specs/uav_slam.yaml)",
            "",
            uav_text,
            "## Case study 1: V2V platooning (specs/v2v_platoon.yaml)",
            "",
            v2v_text,
            differences(u, v),
            "",
        ]
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default=str(ROOT / "docs" / "table1.md"))
    args = parser.parse_args()
    Path(args.output).parent.mkdir(parents=True, exist_ok=True)
    Path(args.output).write_text(document(), encoding="utf-8")


if __name__ == "__main__":
    main()
