"""`cips-verify simulate SPEC [options]`: run the engine and the baseline policies on a scenario.

    cips-verify simulate specs/v2v_platoon.yaml                       # adversary, exact
    cips-verify simulate specs/v2v_platoon.yaml --scenario v2v --rate 25 --threshold "gap >= 6.2"
    cips-verify simulate specs/uav_slam.yaml --scenario trajectory --period 0.35 --plot figures/
    cips-verify simulate specs/v2v_platoon.yaml --scenario random --seeds 200 --mode float
    cips-verify simulate specs/v2v_platoon.yaml --trace recorded.csv
    cips-verify simulate specs/v2v_platoon_published.yaml --replay report.json    # a refutation's trace
    cips-verify simulate specs/v2v_platoon_brownian.yaml --monte-carlo --paths 100000 --plot mc.svg

Exit codes: 0 the run is consistent with the theory; 1 a policy that must not leave A did (with
--replay: a replayed counterexample leaves A) —
by default the policies the spec's quantities guarantee (canonical when the reset lies in the
robust region, self-triggered, periodic when no object outlives tau*; none for a recorded
trace, which does not react to regenerations), or those named with --require-safe; 3 invalid
spec, trace or options (one line on stderr, no traceback: a FIFO or device as the spec or trace,
a window of more than `harness.MAX_SAMPLES` samples, an --output that is an input included);
4 an internal error (one line naming the spec; the traceback with `cips-verify --debug`).
A violation by the heuristic or the as-published policy is a finding, shown in the table, not a
failure, unless --require-safe names it.

--monte-carlo (a spec with a brownian source only): seeded Monte Carlo runs of the worst case the
chance proof assumes (`simulation.chance`): exit 0 when they are consistent with the proof, 1 when
not (a rate shown above the risk the proof keeps it within, or an exact law outside the rate's
interval: at 95% one seed in twenty misses by chance), 3 for a deterministic spec or one outside
the class the chance law decides.
"""

from __future__ import annotations

import argparse
import functools
import sys
from fractions import Fraction
from pathlib import Path

import sympy

from ..foundation import files as io
from ..foundation.errors import CipsError, ExitCode, InternalError, UsageError, optional
from ..spec import load_spec, parse_constraint
from ..simulation.arith import EXACT, FLOAT
from ..simulation.engine import Run
from ..simulation.harness import SCENARIOS, Setup, policies, prepare, replay, simulate
from ..simulation.policies import ClosedLoop
from ..simulation.progress import Progress
from ..simulation.table import markdown, tabulate, text, to_json
from .arguments import Parser, seconds
from ..simulation.trace import read_trace

POLICIES = ("periodic", "self-triggered", "heuristic", "canonical", "published")
MAX_TRACE_BYTES = 10_000_000  # a recorded trace of about a million samples


def _parser() -> argparse.ArgumentParser:
    p = Parser(
        prog="cips-verify simulate",
        description="Run the CIPS runtime engine and the paper's "
        "scheduling policies on a scenario; print a table in the shape of the paper's Table 1.",
    )
    p.add_argument("spec", help="a spec file")
    source = p.add_mutually_exclusive_group()
    source.add_argument(
        "--scenario", choices=tuple(SCENARIOS), default="adversary", help="; ".join(f"{k}: {v[1]}" for k, v in SCENARIOS.items())
    )
    source.add_argument("--trace", help="replay a recorded trace (CSV, one sample per line) on the closed-loop policies")
    source.add_argument(
        "--replay",
        metavar="REPORT",
        help="run the counterexample traces of a `check --format json` report through the engine and show where they leave A",
    )
    p.add_argument(
        "--policies", help=f"comma-separated subset of {','.join(POLICIES)} (default: all; heuristic only with --threshold)"
    )
    rate = p.add_mutually_exclusive_group()
    rate.add_argument("--rate", help="periodic policy: regenerations per second (default: one per sample period)")
    rate.add_argument("--period", help="periodic policy: seconds between regenerations")
    p.add_argument(
        "--threshold",
        action="append",
        default=[],
        metavar="CONSTRAINT",
        help="heuristic ETC region, e.g. 'gap >= 6.2' (repeatable; enables the heuristic policy)",
    )
    p.add_argument("--window", help="simulate [0, WINDOW) seconds instead of the spec's window")
    p.add_argument(
        "--mode",
        choices=("exact", "float"),
        default="exact",
        help="exact rationals (default) or doubles, with ties re-decided exactly and reported",
    )
    p.add_argument(
        "--seed",
        type=_seed,
        default=0,
        help="seed of the random and trajectory scenarios (and of --monte-carlo), a non-negative integer",
    )
    p.add_argument("--seeds", type=int, default=1, help="sweep this many seeds from --seed on")
    p.add_argument("--severity", default="1", help="trajectory: scale each life by a factor drawn in [SEVERITY, 1]")
    p.add_argument("--format", choices=("text", "markdown", "json"), default="text")
    p.add_argument("--output", "-o", help="write the table to this file instead of stdout")
    p.add_argument(
        "--plot",
        metavar="DIR",
        help="write one figure per policy into DIR (needs matplotlib); with --monte-carlo, the figure FILE.png or FILE.svg",
    )
    p.add_argument("--plot-format", default="png,svg", help="png, svg or png,svg")
    p.add_argument(
        "--plot-until", type=functools.partial(seconds, limit=1e9), default=20.0, help="seconds of each run to draw (default 20)"
    )
    p.add_argument("--require-safe", help="comma-separated policies that must not leave A (default: the guaranteed ones; 'none')")
    p.add_argument("--progress", action="store_true", help="draw the sweep's progress bar even when stderr is not a terminal")
    chance = p.add_argument_group("Monte Carlo (a spec with a brownian source)")
    chance.add_argument(
        "--monte-carlo",
        action="store_true",
        help="simulate the worst case of the chance proof: "
        "the open loop at the proved trigger, the closed loop, and the exact law where it is about 1e-2",
    )
    chance.add_argument("--paths", type=int, default=100_000, help="paths a run (default 100000)")
    chance.add_argument(
        "--steps",
        type=int,
        default=256,
        help="grid steps a life (default 256; crossings between them are drawn from the Brownian bridge)",
    )
    return p


# the engine's options, which --monte-carlo refuses when given other than their defaults
ENGINE_ONLY = (
    "scenario",
    "trace",
    "replay",
    "policies",
    "rate",
    "period",
    "threshold",
    "window",
    "mode",
    "seeds",
    "severity",
    "format",
    "output",
    "plot_format",
    "plot_until",
    "require_safe",
    "progress",
)


def _seed(text: str) -> int:
    """An argparse type: numpy's generators take no negative seed (its ValueError would be exit 4)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"{text!r}: a seed is a non-negative integer")
    return value


def _fraction(text: str, what: str, positive: bool = True) -> Fraction:
    try:
        value = Fraction(text)
    except (ValueError, ZeroDivisionError):
        raise UsageError(f"{what} {text!r} is not a number: give a decimal or a fraction such as 0.35 or 1/25") from None
    if positive and value <= 0:
        raise UsageError(f"{what} {text!r} must be positive")
    return value


def _period(args: argparse.Namespace, setup: Setup) -> Fraction:
    if args.rate is not None:
        return 1 / _fraction(args.rate, "--rate")
    if args.period is not None:
        return _fraction(args.period, "--period")
    dt = setup.model.sample_period
    return Fraction(int(dt.p), int(dt.q))


def _thresholds(args: argparse.Namespace, setup: Setup) -> tuple[sympy.Expr, ...]:
    names = {s.name: s for s in setup.model.symbols}
    out = []
    for text_ in args.threshold:
        c = parse_constraint(text_, names, location=None, path="--threshold")
        if c.relation != ">=":
            raise UsageError(f"--threshold {text_!r}: a region is an inequality, not an equation")
        out.append(c.expr)
    return tuple(out)


def _chosen(args: argparse.Namespace, setup: Setup) -> list:
    if args.policies is None:
        wanted = list(POLICIES)
    else:
        wanted = [w.strip() for w in args.policies.split(",") if w.strip()]
        unknown = [w for w in wanted if w not in POLICIES]
        if unknown or not wanted:
            raise UsageError(f"--policies {args.policies!r}: choose from {', '.join(POLICIES)}")
        if "heuristic" in wanted and not args.threshold:
            raise UsageError("the heuristic policy needs its region: add --threshold, e.g. --threshold 'gap >= 6.2'")
    every = policies(setup, _period(args, setup), _thresholds(args, setup))
    return [p for p in every if p.name in wanted]


def _required(args: argparse.Namespace, chosen: list) -> set[str]:
    if args.require_safe is None:  # a recording ignores the engine's regenerations: no guarantee
        return set() if args.trace else {p.name for p in chosen if p.guaranteed}
    named = {w.strip() for w in args.require_safe.split(",") if w.strip()}
    if named == {"none"}:
        return set()
    unknown = named - set(POLICIES)
    if unknown:
        raise UsageError(f"--require-safe {args.require_safe!r}: choose from {', '.join(POLICIES)} or none")
    return named


def _runs(args: argparse.Namespace, setup: Setup, chosen: list) -> list[list[Run]]:
    if args.trace:
        io.require_regular(args.trace, MAX_TRACE_BYTES, "trace")  # a FIFO would block the reader forever
        samples = read_trace(Path(args.trace), setup.model)
        runs = replay(setup, chosen, samples, f"recorded trace {Path(args.trace).name}")
        if not runs:
            raise UsageError(
                "a recorded trace does not react to regenerations, so only closed-loop "
                "policies (heuristic, canonical, published) can be replayed on it"
            )
        return [[r] for r in runs]
    if args.seeds < 1:
        raise UsageError(f"--seeds {args.seeds}: give at least 1")
    window = _fraction(args.window, "--window") if args.window else None
    severity = _fraction(args.severity, "--severity")
    if severity > 1:
        raise UsageError(f"--severity {args.severity}: a factor in (0, 1]")
    arith = FLOAT if args.mode == "float" else EXACT
    by_policy: list[list[Run]] = [[] for _ in chosen]
    bar = Progress(args.seeds, "seeds", force=args.progress) if args.seeds > 1 else None
    for seed in range(args.seed, args.seed + args.seeds):
        for bucket, run in zip(
            by_policy, simulate(setup, chosen, args.scenario, arith, seed=seed, severity=severity, window=window)
        ):
            bucket.append(run)
        if bar:
            bar.advance()
    if bar:
        bar.close()
    return by_policy


def _outputs(args: argparse.Namespace) -> None:
    """Before any work: the table's file is not an input and has a directory; --plot's is made
    (with --monte-carlo, a file: not an input, in a directory that exists)."""
    inputs = [Path(args.spec), *([Path(args.trace)] if args.trace else [])]
    if args.output:
        io.refuse_inputs([("--output", Path(args.output))], inputs)
        io.require_parent(Path(args.output), "--output")
    if args.plot and args.monte_carlo:
        from ..simulation.chance_plot import require_suffix

        require_suffix(Path(args.plot))
        optional("matplotlib", "simulate --plot")  # before the runs, not after them
        io.refuse_inputs([("--plot", Path(args.plot))], inputs)
        io.require_parent(Path(args.plot), "--plot")
    elif args.plot:
        io.ensure_directory(Path(args.plot), "--plot")


def _main(argv: list[str]) -> int:
    args = _parser().parse_args(argv)
    _outputs(args)
    try:
        return _simulate(args)
    except (CipsError, OSError):
        raise
    except Exception as exc:  # noqa: BLE001 - a bug of ours: one line naming the spec, exit 4
        raise InternalError(args.spec, exc) from exc


def _monte_carlo(args: argparse.Namespace) -> int:
    """The chance proof's worst case, simulated (`simulation.chance`)."""
    defaults = _parser()
    given = [f"--{name.replace('_', '-')}" for name in ENGINE_ONLY if getattr(args, name) != defaults.get_default(name)]
    if given:
        raise UsageError(f"--monte-carlo takes --paths, --steps, --seed and --plot, not {', '.join(given)}")
    spec = load_spec(args.spec)
    if spec.risk is None:
        raise UsageError(
            f"{spec.source}: --monte-carlo simulates the brownian source of a stochastic spec, and this "
            "spec has none (no 'brownian' drift source, no 'risk'): run simulate without --monte-carlo"
        )
    from ..model import build
    from ..simulation import chance, chance_case

    case = chance_case.case(build(spec))
    report = chance.run(case, args.paths, args.seed, args.steps)
    sys.stdout.write(chance.render(report))
    if args.plot:
        from ..simulation import chance_plot

        chance_plot.figure(case, args.seed, Path(args.plot))
    if not report.agrees:
        sys.stderr.write(
            "cips-verify simulate: the Monte Carlo runs are not consistent with the chance proof (at 95% a "
            "correct run misses one time in twenty: rerun with another --seed before reading it as a bug)\n"
        )
    return int(ExitCode.PROVED if report.agrees else ExitCode.REFUTED)


def _simulate(args: argparse.Namespace) -> int:
    if args.monte_carlo:
        return _monte_carlo(args)
    defaults = _parser()
    alone = [f"--{name}" for name in ("paths", "steps") if getattr(args, name) != defaults.get_default(name)]
    if alone:
        raise UsageError(f"{', '.join(alone)}: an option of --monte-carlo, which was not given")
    setup = prepare(load_spec(args.spec))
    if args.replay:
        from ..simulation import replay

        io.require_regular(args.replay, MAX_TRACE_BYTES, "report")
        replays = replay.replay(setup.model, setup.quantities.robust_region, Path(args.replay))
        sys.stdout.write(replay.render(setup.model, replays))
        return int(ExitCode.REFUTED if any(r.leaves_at is not None for r in replays) else ExitCode.PROVED)
    chosen = _chosen(args, setup)
    required = _required(args, chosen)
    by_policy = _runs(args, setup, chosen)
    table = tabulate(setup.model.name, by_policy, setup.admissible.texts)
    rendered = {"text": text, "markdown": markdown}.get(args.format, lambda t: to_json([t]))(table)
    if args.output:
        io.write_text(Path(args.output), rendered, "--output")
    else:
        sys.stdout.write(rendered)
    if args.plot:
        from ..simulation import plots

        canonical = next((p.region for p in chosen if p.name == "canonical" and isinstance(p, ClosedLoop)), None)
        radii = set(setup.quantities.radii)
        margin = float(sympy.N(radii.pop(), 20)) if len(radii) == 1 else None
        plots.figures(
            [runs[0] for runs in by_policy],
            setup.model,
            setup.admissible,
            canonical,
            margin,
            Path(args.plot),
            plots.formats(args.plot_format),
            args.plot_until,
        )
    failed = [row.policy for row in table.rows if row.policy in required and row.violations]
    for name in failed:
        sys.stderr.write(f"cips-verify simulate: the {name} policy must not leave A, and it did\n")
    return int(ExitCode.REFUTED if failed else ExitCode.PROVED)


def main(argv: list[str]) -> int:
    try:
        return _main(argv)
    except (CipsError, OSError) as exc:
        sys.stderr.write(f"cips-verify simulate: {exc}\n")
        return int(ExitCode.INVALID)
