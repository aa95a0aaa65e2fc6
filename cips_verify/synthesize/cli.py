"""`cips-verify synthesize SPEC --for dt|latency|lipschitz|threshold [--format json] [-o SPEC_OUT]
[--sweep N [--plot FILE]]`: the extreme value for which every obligation still proves.

The value is searched with `check` as the oracle (`search`), then the spec is written with it
(`-o`, the value as an exact fraction) and that file is checked again from its text; the value
1e-9 past it is shown refuted with its counterexample. `--sweep N` tabulates N values from the
extreme down (trigger time and open-loop request count over the window), `--plot FILE` draws the
table with matplotlib (loaded only then).
"""

from __future__ import annotations

import argparse
import json
import sys
from fractions import Fraction
from pathlib import Path

import sympy
import yaml

from ..cli.arguments import Parser, seconds
from ..errors import CipsError, ExitCode, optional
from ..numbers import nearest_double, show
from .search import PARAMETERS, Extreme, Trial, synthesize, trial

KEYS = {"dt": ("timing", "sample_period"), "latency": ("timing", "latency"), "lipschitz": ("drift", "lipschitz")}


def _parser() -> argparse.ArgumentParser:
    parser = Parser(prog="cips-verify synthesize", description="The extreme value of one parameter for which every "
                    "obligation of SPEC still proves, checked at that value and refuted 1e-9 past it.")
    parser.add_argument("spec")
    parser.add_argument("--for", dest="parameter", choices=PARAMETERS, required=True)
    parser.add_argument("--format", choices=("text", "json"), default="text")
    parser.add_argument("--output", "-o", help="write the spec with the extreme value to this file (then checked)")
    parser.add_argument("--timeout", type=seconds, default=10.0, help="each obligation's budget in seconds (default 10)")
    parser.add_argument("--sweep", type=int, metavar="N", help="tabulate N values from the extreme down")
    parser.add_argument("--plot", metavar="FILE", help="with --sweep: draw the table with matplotlib")
    return parser


def _exact(value: Fraction) -> dict:
    q = sympy.Rational(value.numerator, value.denominator)
    return {"exact": sympy.sstr(q), "value": nearest_double(q)}


def _failure(t: Trial) -> dict:
    if t.report is None:
        return {"value": _exact(t.value), "verdict": "invalid", "reason": t.error}
    bad = [r for r in t.report.results if r.verdict.value != "proved"]
    return {"value": _exact(t.value), "verdict": str(t.report.verdict),
            "obligations": [{"id": r.id, "verdict": str(r.verdict), "counterexample": r.counterexample or r.summary} for r in bad]}


def written(text: str, parameter: str, value: Fraction) -> str:
    """The spec's YAML with the parameter set to the exact value (as a fraction string)."""
    data = yaml.safe_load(text)
    shown = str(value) if value.denominator != 1 else str(value.numerator)
    if parameter == "threshold":
        claim = data["claims"]["robust_region"]
        name = claim[0].split(">=")[0].strip()
        data["claims"]["robust_region"] = [f"{name} >= {shown}"]
    else:
        section, key = KEYS[parameter]
        data[section] = data.get(section) or {}
        data[section][key] = shown
    return yaml.safe_dump(data, sort_keys=False)


def requests(report) -> int | None:
    """Open-loop requests over the window: at t_r, then every t_r + L_reg (each takes effect and
    restarts the clock), as long as the request is inside the window."""
    q, model = report.quantities, report.model
    if q.trigger_time is None:
        return None
    period = q.trigger_time + model.latency
    return int(sympy.floor((model.window - q.trigger_time) / period)) + 1 if q.trigger_time <= model.window else 0


def sweep(spec, extreme: Extreme, n: int, backend, timeout: float) -> list[dict]:
    rows = []
    for k in range(n):
        value = extreme.exact * Fraction(n - k, n) if extreme.parameter != "threshold" else extreme.exact * Fraction(n + k, n)
        t = trial(spec, extreme.parameter, value, backend, timeout)
        trigger = t.report.quantities.trigger_time if t.report is not None else None
        rows.append({"value": _exact(value), "verdict": "invalid" if t.report is None else str(t.report.verdict),
                     "trigger_time": None if trigger is None else {"exact": sympy.sstr(trigger), "value": nearest_double(trigger)},
                     "requests": None if t.report is None else requests(t.report)})
    return rows


def _plot(rows: list[dict], parameter: str, path: str) -> None:
    optional("matplotlib", "synthesize --plot").use("Agg")
    plt = optional("matplotlib.pyplot", "synthesize --plot")

    xs = [r["value"]["value"] for r in rows]
    fig, left = plt.subplots(figsize=(6, 3.5))
    left.plot(xs, [r["trigger_time"]["value"] if r["trigger_time"] else float("nan") for r in rows], "o-", label="trigger time (s)")
    left.set_xlabel(parameter)
    left.set_ylabel("trigger time (s)")
    right = left.twinx()
    right.plot(xs, [r["requests"] if r["requests"] is not None else float("nan") for r in rows], "s--", color="tab:red")
    right.set_ylabel("requests over the window")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def run(args: argparse.Namespace) -> int:
    from ..backends.z3_backend import Z3Backend
    from ..check import check
    from ..spec import load_spec, load_spec_text

    spec = load_spec(args.spec)
    backend = Z3Backend()
    try:
        extreme = synthesize(spec, args.parameter, backend, args.timeout)
        out: dict = {"parameter": args.parameter, **_exact(extreme.exact),
                     "bracket": [_exact(extreme.bracket[0]), _exact(extreme.bracket[1])],
                     "checks": extreme.checks, "proved": str(extreme.proved.report.verdict),
                     "past": _failure(extreme.past)}
        if args.output:
            text = written(Path(args.spec).read_text(), args.parameter, extreme.exact)
            Path(args.output).write_text(text)
            rechecked = check(load_spec_text(text, args.output), backend, args.timeout)
            out["written"] = {"file": args.output, "verdict": str(rechecked.verdict)}
        if args.sweep:
            out["sweep"] = sweep(spec, extreme, args.sweep, backend, args.timeout)
            if args.plot:
                _plot(out["sweep"], args.parameter, args.plot)
    finally:
        backend.close()
    if args.format == "json":
        sys.stdout.write(json.dumps(out, indent=2, sort_keys=True) + "\n")
    else:
        _text(out, extreme)
    refuted_past = out["past"]["verdict"] != "proved"
    return int(ExitCode.PROVED if out["proved"] == "proved" and refuted_past else ExitCode.UNKNOWN)


def _text(out: dict, extreme: Extreme) -> None:
    lo, hi = extreme.bracket
    sys.stdout.write(f"{out['parameter']} = {show(sympy.Rational(extreme.exact.numerator, extreme.exact.denominator))} "
                     f"(exact {out['exact']}): every obligation proves; the extreme lies in [{lo}, {hi}] "
                     f"({out['checks']} checks)\n")
    past = out["past"]
    sys.stdout.write(f"  {past['value']['exact']}: {past['verdict']}\n")
    for o in past.get("obligations", []):
        sys.stdout.write(f"    {o['verdict'].upper()} {o['id']}: {o['counterexample']}\n")
    if "reason" in past:
        sys.stdout.write(f"    {past['reason']}\n")
    if "written" in out:
        sys.stdout.write(f"  wrote {out['written']['file']}: check says {out['written']['verdict']}\n")
    for row in out.get("sweep", []):
        trigger = row["trigger_time"]["exact"] if row["trigger_time"] else "-"
        sys.stdout.write(f"  {row['value']['exact']:>12}  {row['verdict']:>8}  trigger {trigger:>10}  requests {row['requests']}\n")


def main(argv: list[str]) -> int:
    try:
        args = _parser().parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    try:
        return run(args)
    except CipsError as exc:
        sys.stderr.write(f"cips-verify synthesize: {exc}\n")
        return int(ExitCode.INVALID)
