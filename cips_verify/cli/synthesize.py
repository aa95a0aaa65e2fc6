"""`cips-verify synthesize SPEC --for dt|latency|lipschitz|threshold [--format json] [-o SPEC_OUT]
[--sweep N [--plot FILE]]`: the values of one parameter for which every obligation proves.

The proving set is found as exact intervals from the piecewise structure (`proving`); its
supremum (a threshold's infimum) is reported with whether a proving value equals it, and only
then is it called the extreme. Outside the structure's class a proving value is found by
bisection and reported as that: a proving value, not shown to be the extreme. `-o` writes the
spec with the value (an exact fraction) by a round-trip edit that keeps its comments and
layout, and checks that file again from its text. `--sweep N` tabulates N values from the value
down (trigger time and open-loop request count over the window), `--plot FILE` draws the table
with matplotlib (loaded only then).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from fractions import Fraction
from pathlib import Path

import sympy
from ruamel.yaml import YAML

from .arguments import Parser, seconds
from ..foundation.errors import CipsError, ExitCode, optional
from ..foundation.numbers import nearest_double
from ..synthesize.proving import Interval, ProvingSet, proving_set
from ..synthesize.search import PARAMETERS, Trial, a_proving_value, current, trial

NOT_SHOWN = "a proving value; not shown to be the extreme"

KEYS = {"dt": ("timing", "sample_period"), "latency": ("timing", "latency"), "lipschitz": ("drift", "lipschitz")}


def _parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog="cips-verify synthesize",
        description="The values of one parameter for which every "
        "obligation of SPEC proves, as exact intervals, each piece decided by check.",
    )
    parser.add_argument("spec")
    parser.add_argument("--for", dest="parameter", choices=PARAMETERS, required=True)
    parser.add_argument("--format", choices=("text", "json"), default="text")
    parser.add_argument("--output", "-o", help="write the spec with the value to this file (comments kept; then checked)")
    parser.add_argument("--timeout", type=seconds, default=10.0, help="each obligation's budget in seconds (default 10)")
    parser.add_argument("--sweep", type=int, metavar="N", help="tabulate N values from the value down")
    parser.add_argument("--plot", metavar="FILE", help="with --sweep: draw the table with matplotlib")
    return parser


def _exact(value: Fraction) -> dict:
    q = sympy.Rational(value.numerator, value.denominator)
    return {"exact": sympy.sstr(q), "value": nearest_double(q)}


def _failure(t: Trial) -> dict:
    if t.report is None:
        return {"value": _exact(t.value), "verdict": "invalid", "reason": t.error}
    bad = [r for r in t.report.results if r.verdict.value != "proved"]
    return {
        "value": _exact(t.value),
        "verdict": str(t.report.verdict),
        "obligations": [{"id": r.id, "verdict": str(r.verdict), "counterexample": r.counterexample or r.summary} for r in bad],
    }


def written(text: str, parameter: str, value: Fraction) -> str:
    """The spec's text with the parameter's scalar replaced by the exact value (a fraction) and
    nothing else touched: ruamel's round-trip parser locates the scalar (line, column), and only
    that token of that line is rewritten, so comments, quoting and layout stay as written."""
    data = YAML().load(text)
    shown = str(value.numerator) if value.denominator == 1 else str(value)
    if parameter == "threshold":
        claims = data["claims"]["robust_region"]
        line, col = claims.lc.item(0)
        name = re.search(r"[A-Za-z_][A-Za-z_0-9]*", str(claims[0]))  # 'gap >= 6.4' or '6.4 <= gap'
        if name is None:  # never: the spec loaded, so its claim names a coordinate
            raise ValueError(f"the claim {str(claims[0])!r} names no coordinate")
        return _replaced(text, line, col, f"{name.group()} >= {shown}")
    section, key = KEYS[parameter]
    line, col = data[section].lc.value(key)
    return _replaced(text, line, col, shown)


def _replaced(text: str, line: int, col: int, new: str) -> str:
    """`text` with the scalar token at (line, col) replaced: a quoted scalar up to its closing
    quote, a plain one up to a comment, a flow separator or the end of the line."""
    lines = text.splitlines(keepends=True)
    row = lines[line]
    if row[col] in "'\"":
        end = row.index(row[col], col + 1) + 1
        new = row[col] + new + row[col]
    else:
        end = col
        while end < len(row) and row[end] not in ",]}\r\n" and not row.startswith(" #", end):
            end += 1
        while end > col and row[end - 1] == " ":
            end -= 1
    lines[line] = row[:col] + new + row[end:]
    return "".join(lines)


def requests(report) -> int | None:
    """Open-loop requests over the window: at t_r, then every t_r + L_reg (each takes effect and
    restarts the clock), as long as the request is inside the window."""
    q, model = report.quantities, report.model
    if q.trigger_time is None:
        return None
    period = q.trigger_time + model.latency
    return int(sympy.floor((model.window - q.trigger_time) / period)) + 1 if q.trigger_time <= model.window else 0


def sweep(spec, parameter: str, value: Fraction, n: int, backend, timeout: float) -> list[dict]:
    """N values from `value` toward 0 (a threshold: up from it), each checked: the verdict, the
    trigger time and the open-loop request count. The proving set need not be an interval, so a
    row below a proving value can fail."""
    rows = []
    for k in range(n):
        at = value * Fraction(n - k, n) if parameter != "threshold" else value * Fraction(n + k, n)
        t = trial(spec, parameter, at, backend, timeout)
        trigger = t.report.quantities.trigger_time if t.report is not None else None
        rows.append(
            {
                "value": _exact(at),
                "verdict": "invalid" if t.report is None else str(t.report.verdict),
                "trigger_time": None if trigger is None else {"exact": sympy.sstr(trigger), "value": nearest_double(trigger)},
                "requests": None if t.report is None else requests(t.report),
            }
        )
    return rows


def _plot(rows: list[dict], parameter: str, path: str) -> None:
    optional("matplotlib", "synthesize --plot").use("Agg")
    plt = optional("matplotlib.pyplot", "synthesize --plot")

    xs = [r["value"]["value"] for r in rows]
    fig, left = plt.subplots(figsize=(6, 3.5))
    left.plot(
        xs, [r["trigger_time"]["value"] if r["trigger_time"] else float("nan") for r in rows], "o-", label="trigger time (s)"
    )
    left.set_xlabel(parameter)
    left.set_ylabel("trigger time (s)")
    right = left.twinx()
    right.plot(xs, [r["requests"] if r["requests"] is not None else float("nan") for r in rows], "s--", color="tab:red")
    right.set_ylabel("requests over the window")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def _interval(i: Interval) -> dict:
    return {
        "lo": None if i.lo is None else _exact(i.lo),
        "hi": None if i.hi is None else _exact(i.hi),
        "lo_closed": i.lo_closed,
        "hi_closed": i.hi_closed,
    }


def _key(parameter: str) -> str:
    return "infimum" if parameter == "threshold" else "supremum"


def _piecewise(found: ProvingSet, chosen: Trial | None) -> dict:
    """The exact result: the proving set, its supremum (infimum) and whether it is attained."""
    best, attained = found.best()
    key = _key(found.parameter)
    wording = ("the extreme" if attained else f"the {key}, not attained") if best is not None else "no value proves"
    return {
        "method": "piecewise",
        "proving_set": [_interval(i) for i in found.intervals],
        key: None if best is None else _exact(best),
        "attained": attained,
        "wording": wording,
        "value": None if chosen is None else _exact(chosen.value),
    }


def _bisection(spec, parameter: str, backend, timeout: float, reason: str) -> dict:
    """The fallback: a proving value next to a failing one, never called the extreme."""
    out = {
        "method": "bisection",
        "reason": reason,
        "proving_set": None,
        _key(parameter): None,
        "attained": False,
        "wording": NOT_SHOWN,
    }
    found = a_proving_value(spec, parameter, backend, timeout)
    if found is None:
        return {
            **out,
            "value": None,
            "search": f"no change of verdict found from {parameter} = {current(spec, parameter)} by doubling and halving",
        }
    return {
        **out,
        "value": _exact(found.exact),
        "bracket": [_exact(found.bracket[0]), _exact(found.bracket[1])],
        "past": _failure(found.past),
    }


def _decided(found: ProvingSet) -> list[dict]:
    return [
        {
            "piece": d.piece.text(),
            "value": _exact(d.value),
            "predicted": "proved" if d.predicted else "not proved",
            "verdict": "invalid" if d.trial.report is None else str(d.trial.report.verdict),
        }
        for d in found.decided
    ]


def run(args: argparse.Namespace) -> int:
    from ..backends.z3_backend import Z3Backend
    from ..pipeline import check
    from ..spec import load_spec, load_spec_text
    from ..spec.deterministic import require_deterministic

    spec = load_spec(args.spec)
    require_deterministic(spec, "synthesize")
    current(spec, args.parameter)  # the parameter applies to this spec (bad input otherwise, exit 3)
    backend = Z3Backend()
    try:
        found = proving_set(spec, args.parameter, backend, args.timeout)
        chosen = None
        near = found.near_best() if found.exact else None  # None without a proving value to try
        if near is not None:
            chosen = trial(spec, args.parameter, near, backend, args.timeout)
            if not chosen.proved:  # inside a proving piece: check and the pieces disagree
                found = ProvingSet(args.parameter, (), found.decided, f"{chosen.value}, inside a proving piece, does not prove")
        out: dict = {"parameter": args.parameter, "pieces": _decided(found)}
        out.update(
            _piecewise(found, chosen) if found.exact else _bisection(spec, args.parameter, backend, args.timeout, found.inexact)
        )
        value = Fraction(out["value"]["exact"]) if out["value"] is not None else None
        if args.output and value is not None:
            text = written(Path(args.spec).read_text(), args.parameter, value)
            Path(args.output).write_text(text)
            rechecked = check(load_spec_text(text, args.output), backend, args.timeout)
            out["written"] = {"file": args.output, "verdict": str(rechecked.verdict)}
        if args.sweep and value is not None:
            out["sweep"] = sweep(spec, args.parameter, value, args.sweep, backend, args.timeout)
            if args.plot:
                _plot(out["sweep"], args.parameter, args.plot)
    finally:
        backend.close()
    if args.format == "json":
        sys.stdout.write(json.dumps(out, indent=2, sort_keys=True) + "\n")
    else:
        _text(out)
    return int(_exit(out))


def _exit(out: dict) -> ExitCode:
    """0: the proving set is exact and not empty (and a written spec proves again); 1: exact and
    empty, no value proves; 2: only a proving value by bisection, or a written spec that does not
    prove."""
    if out["method"] != "piecewise" or out.get("written", {}).get("verdict", "proved") != "proved":
        return ExitCode.UNKNOWN
    return ExitCode.PROVED if out["proving_set"] else ExitCode.REFUTED


def _text(out: dict) -> None:
    name = out["parameter"]
    if out["method"] == "piecewise":
        union = " u ".join(_shown(i) for i in out["proving_set"])
        found = f"every obligation proves exactly for {name} in {union}" if union else f"no value of {name} proves"
        sys.stdout.write(f"{name}: {found} ({len(out['pieces'])} pieces, each decided by check)\n")
        key = _key(name)
        if out[key] is not None:
            best = out[key]["exact"]
            if out["attained"]:
                sys.stdout.write(f"  {name} = {best}: the extreme (the {key}, attained)\n")
            else:
                sys.stdout.write(f"  the {key} {best} is not attained (no value at it proves); {out['value']['exact']} proves\n")
    else:
        shown = out["value"]["exact"] if out["value"] is not None else "none found"
        sys.stdout.write(f"{name} = {shown}: {NOT_SHOWN} ({out['reason']})\n")
        past = out.get("past")
        if past is not None:
            sys.stdout.write(f"  {past['value']['exact']}: {past['verdict']}\n")
            for o in past.get("obligations", []):
                sys.stdout.write(f"    {o['verdict'].upper()} {o['id']}: {o['counterexample']}\n")
            if "reason" in past:
                sys.stdout.write(f"    {past['reason']}\n")
        if "search" in out:
            sys.stdout.write(f"  {out['search']}\n")
    if "written" in out:
        sys.stdout.write(f"  wrote {out['written']['file']}: check says {out['written']['verdict']}\n")
    for row in out.get("sweep", []):
        trigger = row["trigger_time"]["exact"] if row["trigger_time"] else "-"
        sys.stdout.write(
            f"  {row['value']['exact']:>12}  {row['verdict']:>8}  trigger {trigger:>10}  requests {row['requests']}\n"
        )


def _shown(i: dict) -> str:
    lo = "-inf" if i["lo"] is None else i["lo"]["exact"]
    hi = "inf" if i["hi"] is None else i["hi"]["exact"]
    if lo == hi:
        return "{" + lo + "}"
    return f"{'[' if i['lo_closed'] else '('}{lo}, {hi}{']' if i['hi_closed'] else ')'}"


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
