"""The `cips-verify` command line.

    cips-verify check SPEC_OR_DIR... [--format text|json|junit|sarif] [--output FILE]
                      [--timeout S] [--jobs N] [--progress] [--certificate FILE | --certificates [DIR]]
                      [--fail-on unknown|refuted | --expect MANIFEST]
    cips-verify recheck CERTIFICATE... [--timeout S] [--root DIR] [--expect MANIFEST]
    cips-verify prove [--timeout S] [--write-smt2 DIR] [--only ID]
    cips-verify simulate SPEC ...      cips-verify export SPEC --lang c -o DIR ...

Exit codes (README): 0 every obligation proved; 1 something refuted; 2 unknown, timeout or
internal error (never a pass); 3 invalid spec or usage. `recheck`: 0 re-verified, 1 refuted,
tampered or stale, 2 a solver could not decide or the solvers disagreed, 3 not a certificate.
Bad input prints one line, never a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import time
from pathlib import Path

from typing import TYPE_CHECKING

from . import __version__
from .errors import CipsError, ExitCode, UsageError

if TYPE_CHECKING:  # the pipeline is imported only by the subcommand that runs it
    from .check import Report
    from .gate import Manifest


class Parser(argparse.ArgumentParser):
    """argparse with this tool's exit code for usage errors; every subcommand uses it."""

    def error(self, message: str) -> None:  # argparse would exit 2, which means "unknown" here
        self.print_usage(sys.stderr)
        sys.stderr.write(f"{self.prog}: error: {message}\n")
        raise SystemExit(ExitCode.INVALID)


def _parser() -> argparse.ArgumentParser:
    parser = Parser(prog="cips-verify", description="Prove the safety obligations of a CIPS spec.")
    parser.add_argument("--version", action="version", version=f"cips-verify {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    check = sub.add_parser("check", help="prove every obligation of one or more specs")
    check.add_argument("paths", nargs="+", help="spec files, or directories of *.yaml specs")
    check.add_argument("--format", choices=("text", "json", "junit", "sarif"), default="text")
    check.add_argument("--output", "-o", help="write the report to this file instead of stdout")
    check.add_argument("--timeout", type=float, default=10.0, help="seconds per solver query (default 10)")
    check.add_argument("--no-timings", action="store_true", help="omit seconds from the text report")
    check.add_argument("--jobs", "-j", type=int, default=1, help="check specs in N parallel processes (default 1)")
    check.add_argument("--progress", action="store_true", help="show progress on stderr (default: when it is a terminal)")
    where = check.add_mutually_exclusive_group()
    where.add_argument("--certificate", metavar="FILE", help="write the certificate of the (one) spec to FILE")
    where.add_argument("--certificates", metavar="DIR", nargs="?", const="certificates",
                       help="write one certificate per spec to DIR/<spec stem>.json (default DIR: certificates)")
    gate = check.add_mutually_exclusive_group()
    gate.add_argument("--fail-on", choices=("unknown", "refuted"), default="unknown",
                      help="unknown (default, strict): anything not proved fails; refuted: only refutations fail")
    gate.add_argument("--expect", metavar="MANIFEST", help="pass when every verdict is the one MANIFEST lists (unlisted: proved)")
    recheck = sub.add_parser("recheck", help="re-verify certificates with z3 and cvc5, without the code that wrote them")
    recheck.add_argument("files", nargs="+", help="certificate files (e.g. certificates/*.json)")
    recheck.add_argument("--timeout", type=float, default=20.0, help="seconds per solver per query (default 20)")
    recheck.add_argument("--root", default=".", help="the directory spec paths are relative to (default: the current one)")
    recheck.add_argument("--expect", metavar="MANIFEST", help="pass when every outcome is the one MANIFEST lists (unlisted: re-verified)")
    for name, text in DELEGATED.items():
        sub.add_parser(name, help=text[2], add_help=False)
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


def combined(codes: list[ExitCode]) -> ExitCode:
    """Invalid input outranks a refutation, which outranks unknown; all proved is 0."""
    for code in (ExitCode.INVALID, ExitCode.REFUTED, ExitCode.UNKNOWN):
        if code in codes:
            return code
    return ExitCode.PROVED


def _certificate_paths(args: argparse.Namespace, files: list[Path]) -> dict[Path, Path]:
    from .certificates.writer import default_path

    if args.certificate:
        if len(files) != 1:
            raise UsageError(f"--certificate FILE takes one spec, got {len(files)}: use --certificates DIR for several")
        return {files[0]: Path(args.certificate)}
    if args.certificates is None:
        return {}
    targets = {path: default_path(str(path), Path(args.certificates)) for path in files}
    seen: dict[Path, Path] = {}
    for spec, target in targets.items():
        if target in seen:
            raise UsageError(f"{seen[target]} and {spec} would both be certified in {target}: rename one")
        seen[target] = spec
    return targets


def _spec_code(report: "Report | None", args: argparse.Namespace, manifest: "Manifest | None", path: Path) -> ExitCode:
    """The exit code one spec contributes, under --fail-on or --expect."""
    if report is None:
        return ExitCode.INVALID
    if manifest is not None:
        expected = manifest.expected(path)
        if str(report.verdict) == expected.check:
            return ExitCode.PROVED
        sys.stderr.write(f"cips-verify: {path}: expected {expected.check} ({expected.where}), got {report.verdict}; "
                         "fix the spec, or update the manifest if the change is intended\n")
        return report.exit_code if report.exit_code != ExitCode.PROVED else ExitCode.REFUTED
    if args.fail_on == "refuted" and report.exit_code == ExitCode.UNKNOWN:
        return ExitCode.PROVED
    return report.exit_code


def _check(args: argparse.Namespace) -> int:
    from . import gate, runner
    from .report import console

    if args.timeout <= 0 or args.timeout > 86400:
        raise UsageError(f"--timeout {args.timeout:g}: give seconds per query between 0 and 86400")
    if args.jobs < 1:
        raise UsageError(f"--jobs {args.jobs}: give a number of processes, 1 or more")
    files = spec_files(args.paths)
    certificates = _certificate_paths(args, files)
    manifest = gate.load(args.expect) if args.expect else None
    out = open(args.output, "w", encoding="utf-8") if args.output else sys.stdout
    screen = console.Console(out, timings=not args.no_timings) if args.format == "text" else None
    listener = runner.Listener(lambda path, name: screen.header(str(path), name), screen.obligation) if screen else runner.Listener()
    progress = args.progress or sys.stderr.isatty()
    reports, codes, start = [], [], time.monotonic()
    try:
        for n, done in enumerate(runner.run(files, args.timeout, args.jobs, listener), 1):
            if done.report is None:
                sys.stderr.write(f"{done.error}\n")
            else:
                if screen:
                    screen.footer(done.report)
                reports.append(done.report)
                if done.path in certificates:
                    from .certificates.writer import write

                    write(done.report, certificates[done.path])
            codes.append(_spec_code(done.report, args, manifest, done.path))
            if progress:
                state = done.report.verdict if done.report else "invalid"
                sys.stderr.write(f"cips-verify: [{n}/{len(files)}] {done.path}: {state} ({time.monotonic() - start:.1f} s)\n")
        if reports and not screen:
            several = len(files) > 1
            out.write(_render(args.format, reports, args.fail_on == "unknown", combined(codes), several))
    finally:
        if out is not sys.stdout:
            out.close()
    return int(combined(codes))


def _render(fmt: str, reports: list, strict: bool, code: ExitCode, several: bool) -> str:
    if fmt == "json":
        from .report import json_report

        return json_report.render(reports, int(code), several)
    module = importlib.import_module(f".report.{fmt}", __package__)
    return module.render(reports, strict)


def _recheck(args: argparse.Namespace) -> int:
    from . import gate
    from .certificates import recheck

    if not 0 < args.timeout <= 86400:
        raise UsageError(f"--timeout {args.timeout:g}: give seconds per query between 0 and 86400")
    if not args.expect:
        return recheck.run(args.files, args.root, args.timeout)
    manifest = gate.load(args.expect)
    names = {recheck.OK: "re-verified", recheck.REFUTED: "failed", recheck.UNDECIDED: "undecided"}

    def judge(outcome: recheck.Outcome) -> int:
        if outcome.code == recheck.INVALID:
            return recheck.INVALID
        expected, got = manifest.expected(Path(args.root) / outcome.spec), names[outcome.code]
        if got == expected.recheck:
            return recheck.OK
        sys.stderr.write(f"cips-verify: {outcome.path}: expected {expected.recheck} ({expected.where}), got {got}\n")
        return outcome.code or recheck.REFUTED

    return recheck.run(args.files, args.root, args.timeout, judge=judge)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        if argv and argv[0] in DELEGATED:
            # handed over before argparse sees them: REMAINDER refuses options such as --only
            module, function, _ = DELEGATED[argv[0]]
            return int(getattr(importlib.import_module(module), function)(argv[1:]))
        args = _parser().parse_args(argv)
        return _recheck(args) if args.command == "recheck" else _check(args)
    except CipsError as exc:
        sys.stderr.write(f"cips-verify: {exc}\n")
        return int(ExitCode.INVALID)
    except KeyboardInterrupt:
        sys.stderr.write("cips-verify: interrupted\n")
        return int(ExitCode.UNKNOWN)


if __name__ == "__main__":
    raise SystemExit(main())
