"""The `cips-verify` command line.

    cips-verify check SPEC_OR_DIR... [--format text|json] [--output FILE] [--timeout S]
    cips-verify prove [--timeout S] [--write-smt2 DIR] [--only ID]
    cips-verify simulate SPEC ...      cips-verify export SPEC --lang c -o DIR ...

Exit codes (README): 0 every obligation proved; 1 something refuted; 2 unknown, timeout or
internal error (never a pass); 3 invalid spec or usage. Bad input prints one line, never a
traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from pathlib import Path

from . import __version__
from .errors import CipsError, ExitCode, SpecError, UsageError


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # argparse would exit 2, which means "unknown" here
        self.print_usage(sys.stderr)
        sys.stderr.write(f"cips-verify: error: {message}\n")
        raise SystemExit(ExitCode.INVALID)


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="cips-verify", description="Prove the safety obligations of a CIPS spec.")
    parser.add_argument("--version", action="version", version=f"cips-verify {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    check = sub.add_parser("check", help="prove every obligation of one or more specs")
    check.add_argument("paths", nargs="+", help="spec files, or directories of *.yaml specs")
    check.add_argument("--format", choices=("text", "json"), default="text")
    check.add_argument("--output", "-o", help="write the report to this file instead of stdout")
    check.add_argument("--timeout", type=float, default=10.0, help="seconds per solver query (default 10)")
    check.add_argument("--no-timings", action="store_true", help="omit seconds from the text report")
    for name, text in DELEGATED.items():
        delegated = sub.add_parser(name, help=text[2], add_help=False)
        delegated.add_argument("rest", nargs=argparse.REMAINDER)
    return parser


# subcommands whose own argument parsing lives with their stage: (module, function, help)
DELEGATED = {
    "prove": ("cips_verify.theorems", "prove_main", "machine-check the paper's theorems (corrected and published forms)"),
    "simulate": ("cips_verify.simulate.cli", "main", "run the runtime engine and baseline policies on scenarios"),
    "export": ("cips_verify.export.cli", "main", "export a fully proved spec as C for embedded targets"),
}


def spec_files(paths: list[str]) -> list[Path]:
    files: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            found = sorted(list(p.glob("*.yaml")) + list(p.glob("*.yml")))
            if not found:
                raise UsageError(f"{p}: no *.yaml specs in this directory")
            files.extend(found)
        elif p.exists():
            files.append(p)
        else:
            raise UsageError(f"{p}: no such file or directory")
    return files


def _check(args: argparse.Namespace) -> int:
    from .backends.z3_backend import Z3Backend
    from .check import check
    from .report import console, json_report
    from .spec import load_spec

    if args.timeout <= 0 or args.timeout > 86400:
        raise UsageError(f"--timeout {args.timeout:g}: give seconds per query between 0 and 86400")
    files = spec_files(args.paths)
    out = open(args.output, "w", encoding="utf-8") if args.output else sys.stdout
    text = args.format == "text"
    screen = console.Console(out, timings=not args.no_timings) if text else None
    reports, codes = [], []
    backend = Z3Backend()
    try:
        for path in files:
            try:
                spec = load_spec(path)
                if screen:
                    screen.header(str(path), spec.name)
                report = check(spec, backend, args.timeout, screen.obligation if screen else None)
            except SpecError as exc:
                sys.stderr.write(f"{exc}\n")
                codes.append(ExitCode.INVALID)
                continue
            if screen:
                screen.footer(report)
            reports.append(report)
            codes.append(report.exit_code)
    finally:
        backend.close()
    if not text and reports:
        out.write(json_report.render(reports))
    if out is not sys.stdout:
        out.close()
    return int(combined(codes))


def combined(codes: list[ExitCode]) -> ExitCode:
    """Invalid input outranks a refutation, which outranks unknown; all proved is 0."""
    for code in (ExitCode.INVALID, ExitCode.REFUTED, ExitCode.UNKNOWN):
        if code in codes:
            return code
    return ExitCode.PROVED


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        if argv and argv[0] in DELEGATED:
            # handed over before argparse sees them: REMAINDER refuses options such as --only
            module, function, _ = DELEGATED[argv[0]]
            return int(getattr(importlib.import_module(module), function)(argv[1:]))
        return _check(_parser().parse_args(argv))
    except CipsError as exc:
        sys.stderr.write(f"cips-verify: {exc}\n")
        return int(ExitCode.INVALID)
    except KeyboardInterrupt:
        sys.stderr.write("cips-verify: interrupted\n")
        return int(ExitCode.UNKNOWN)


if __name__ == "__main__":
    raise SystemExit(main())
