"""`cips-verify prove [--timeout S] [--write-smt2 DIR] [--only ID]`: the theorem suite.

Exit codes (errors.ExitCode): 0 every theorem got its expected verdict; 2 some theorem was unknown
or errored (never a pass, and reported even when another verdict contradicts its expectation);
1 some verdict contradicts its expectation; 3 the command line is wrong (e.g. an unknown id).
A leading `--` is ignored, so `cips-verify prove -- --only ID` works through the main parser.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from typing import NoReturn

from ..foundation.errors import ExitCode, UsageError
from ..theorems.base import TheoremResult


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        raise UsageError(message)


def _parser() -> _Parser:
    p = _Parser(
        prog="cips-verify prove",
        description="Machine-check the paper's theorems (corrected forms, published counterexamples, mutations) with z3.",
    )
    p.add_argument("--timeout", type=float, default=10.0, metavar="S", help="per-theorem limit in seconds (default 10)")
    p.add_argument("--write-smt2", metavar="DIR", help="also write one <id>.smt2 per selected theorem into DIR")
    p.add_argument(
        "--only",
        action="append",
        metavar="ID",
        help="check only this theorem, or every theorem whose id starts with ID + '.' (repeatable)",
    )
    return p


def format_table(results: Sequence[TheoremResult]) -> str:
    """A plain-text table: result, statement form, expected, verdict, seconds; then a summary."""
    header = ("result", "statement form", "expected", "verdict", "seconds")
    rows = [
        (
            r.id,
            r.form,
            r.expected,
            r.verdict if r.ok else f"{r.verdict} (!)",
            f"{r.seconds:.3f}",
        )
        for r in results
    ]
    widths = [max(len(h), *(len(row[i]) for row in rows)) if rows else len(h) for i, h in enumerate(header)]

    def line(cells: Sequence[str]) -> str:
        parts = [c.ljust(w) if i < 4 else c.rjust(w) for i, (c, w) in enumerate(zip(cells, widths))]
        return "  ".join(parts).rstrip()

    out = [line(header), line(["-" * w for w in widths]), *[line(r) for r in rows]]
    ok = sum(r.ok for r in results)
    undecided = sum(r.verdict in ("unknown", "error") for r in results)
    wrong = len(results) - ok - undecided
    total = sum(r.seconds for r in results)
    out.append(
        f"{len(results)} theorems: {ok} as expected, {wrong} contradicting expectation, {undecided} unknown/error; {total:.2f} s"
    )
    for r in results:
        if not r.ok:
            out.append(f"  {r.id}: expected {r.expected}, got {r.verdict}: {r.detail}")
    return "\n".join(out)


def exit_code(results: Sequence[TheoremResult]) -> int:
    if any(r.verdict in ("unknown", "error") for r in results):
        return int(ExitCode.UNKNOWN)
    if any(not r.ok for r in results):
        return int(ExitCode.REFUTED)
    return int(ExitCode.PROVED)


def prove_main(argv: list[str]) -> int:
    """Run the `prove` subcommand; print the table; return the exit code."""
    from ..theorems import run_all, select, write_smt2  # the registry imports this module

    if argv[:1] == ["--"]:  # `cips-verify prove -- --only ID`: the separator some parents need
        argv = argv[1:]
    try:
        args = _parser().parse_args(argv)
        if args.timeout <= 0:
            raise UsageError(f"--timeout must be positive, got {args.timeout!r}")
        try:
            theorems = select(args.only) if args.only else None
        except KeyError as exc:
            raise UsageError(f"--only {exc.args[0]!r} names no theorem; `cips-verify prove` lists the ids") from None
    except UsageError as exc:
        print(f"cips-verify prove: {exc}", file=sys.stderr)
        return int(ExitCode.INVALID)
    except SystemExit as exc:  # --help
        return int(exc.code or 0)
    if args.write_smt2:
        paths = write_smt2(args.write_smt2, theorems)
        print(f"wrote {len(paths)} .smt2 file(s) to {args.write_smt2}")
    results = run_all(args.timeout, theorems)
    print(format_table(results))
    return exit_code(results)
