"""The `cips-verify` command line.

    cips-verify [--debug] check SPEC_OR_DIR... [--format text|json|junit|sarif|html] [--output FILE]
                      [--timeout S] [--jobs N] [--executor local|dask|dask://HOST:PORT] [--progress] [--volume] [--certificate FILE | --certificates [DIR]]
                      [--fail-on unknown|refuted | --expect MANIFEST]
    cips-verify recheck CERTIFICATE... [--timeout S] [--root DIR] [--expect MANIFEST] [--spec SPEC]
    cips-verify prove [--timeout S] [--write-smt2 DIR] [--only ID]
    cips-verify simulate SPEC ...      cips-verify export SPEC --lang c -o DIR ...

Exit codes (docs/reference/exit-codes.md): 0 every obligation proved; 1 something refuted; 2 unknown,
timeout or an obligation's solver error (never a pass); 3 invalid spec, input file or usage;
4 internal error (an unexpected exception inside cips-verify: one line naming the spec and the
failure, the traceback only with `--debug`); 130 interrupted (Ctrl-C), 143 terminated
(SIGTERM), 141 the report's reader closed the pipe (`... | head`), with every worker process
ended. Several specs: the worst code, 4 over 3 over 1 over 2 over 0; a spec that fails never
stops the others, and every report lists it. `recheck`: 0 re-verified, 1 refuted, tampered or
stale, 2 a solver could not decide or the solvers disagreed, 3 not a certificate. Bad input
prints one line, never a traceback; no output file is ever one of the inputs, and reports and
certificates are written whole or not at all.
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import importlib
import os
import signal
import stat
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from ..foundation import files as io
from ..version import __version__
from ..foundation.errors import WORST_FIRST, CipsError, ExitCode, InternalError, UsageError, missing
from .arguments import Parser, seconds
from .interrupts import PipedOutput, Stopped, children, end_children, fenced, reader_gone
from ..report.unchecked import Unchecked

if TYPE_CHECKING:  # the pipeline is imported only by the subcommand that runs it
    from . import runner
    from .executors import Executor
    from .gate import Manifest
    from ..obligations import Result
    from ..report import console
    from .runner import Checked
    from ..pipeline import Report


def _parser() -> argparse.ArgumentParser:
    parser = Parser(prog="cips-verify", description="Prove the safety obligations of a CIPS spec.")
    parser.add_argument("--version", action="version", version=f"cips-verify {__version__}")
    parser.add_argument("--debug", action="store_true", help="print the traceback of an internal error (exit 4)")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    check = sub.add_parser(
        "check",
        help="prove every obligation of one or more specs",
        description="Prove every obligation of each spec (erosion, sampling and latency safety, the "
        "regeneration axiom, the horizons and the trigger time) with z3 and exact checks, or "
        "print a counterexample; exit 0 only when everything is proved.",
    )
    check.add_argument("paths", nargs="+", help="spec files, or directories of *.yaml specs")
    check.add_argument("--format", choices=("text", "json", "junit", "sarif", "html"), default="text")
    check.add_argument("--output", "-o", help="write the report to this file instead of stdout")
    check.add_argument(
        "--timeout",
        type=seconds,
        default=10.0,
        help="each obligation's budget in seconds, shared by its solver queries (default 10)",
    )
    check.add_argument("--no-timings", action="store_true", help="omit seconds from the text report")
    check.add_argument(
        "--docs-url",
        metavar="URL",
        help="html and sarif: link obligation and correction ids to the docs site built from docs/ at this address",
    )
    check.add_argument(
        "--quiet", "-q", action="store_true", help="text report: one verdict line per spec (and the run's summary)"
    )
    check.add_argument("--jobs", "-j", type=int, default=1, help="check specs in N parallel processes (default 1)")
    check.add_argument(
        "--executor",
        default="local",
        metavar="local|dask|dask://HOST:PORT",
        help="where --jobs runs the specs: forked processes (local, the default), a Dask LocalCluster of --jobs "
        "workers (dask), or the Dask scheduler at HOST:PORT (needs the dask extra)",
    )
    check.add_argument("--progress", action="store_true", help="show progress on stderr (default: when it is a terminal)")
    check.add_argument(
        "--volume",
        action="store_true",
        help="also estimate each SOS inner set's volume ratio (Monte Carlo, seconds; a statistic, not evidence)",
    )
    where = check.add_mutually_exclusive_group()
    where.add_argument("--certificate", metavar="FILE", help="write the certificate of the (one) spec to FILE")
    where.add_argument(
        "--certificates",
        metavar="DIR",
        nargs="?",
        const="certificates",
        help="write one certificate per spec to DIR/<spec stem>.json (default DIR: certificates)",
    )
    gate = check.add_mutually_exclusive_group()
    gate.add_argument(
        "--fail-on",
        choices=("unknown", "refuted"),
        default="unknown",
        help="unknown (default, strict): anything not proved fails; refuted: only refutations fail",
    )
    gate.add_argument("--expect", metavar="MANIFEST", help="pass when every verdict is the one MANIFEST lists (unlisted: proved)")
    recheck = sub.add_parser("recheck", help="re-verify certificates with z3 and cvc5, without the code that wrote them")
    recheck.add_argument("files", nargs="+", help="certificate files (e.g. certificates/*.json)")
    recheck.add_argument("--timeout", type=seconds, default=20.0, help="seconds per solver per query (default 20)")
    recheck.add_argument("--root", default=".", help="the directory spec paths are relative to (default: the current one)")
    recheck.add_argument(
        "--expect", metavar="MANIFEST", help="pass when every outcome is the one MANIFEST lists (unlisted: re-verified)"
    )
    recheck.add_argument("--spec", metavar="SPEC", help="hold the (one) certificate against SPEC instead of its recorded path")
    for name, text in DELEGATED.items():
        sub.add_parser(name, help=text[2], add_help=False)
    return parser


# subcommands whose own argument parsing lives with their stage: (module, function, help)
DELEGATED = {
    "prove": ("cips_verify.cli.theorems", "prove_main", "machine-check the paper's theorems (corrected and published forms)"),
    "simulate": ("cips_verify.cli.simulate", "main", "run the runtime engine and baseline policies on scenarios"),
    "export": ("cips_verify.cli.export", "main", "export a fully proved spec as C or Rust for embedded targets"),
    "synthesize": (
        "cips_verify.cli.synthesize",
        "main",
        "the values of dt, latency, drift or a threshold for which every obligation proves",
    ),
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
    """An internal error outranks invalid input, which outranks a refutation, which outranks
    unknown; all proved is 0."""
    return next((code for code in WORST_FIRST if code in codes), ExitCode.PROVED)


def _certificate_paths(args: argparse.Namespace, files: list[Path]) -> dict[Path, Path]:
    """Where each spec's certificate goes; the writer (and the kernel pieces it records with) is
    imported only when certificates are asked for, not on every `check` (for speed)."""
    if args.certificate:
        if len(files) != 1:
            raise UsageError(f"--certificate FILE takes one spec, got {len(files)}: use --certificates DIR for several")
        target = Path(args.certificate)
        io.require_parent(target, "--certificate")
        return {files[0]: target}
    if args.certificates is None:
        return {}
    from ..certificates.writer import default_path

    targets = {path: default_path(str(path), Path(args.certificates)) for path in files}
    seen: dict[Path, Path] = {}
    for spec, target in targets.items():
        if target in seen:
            raise UsageError(f"{seen[target]} and {spec} would both be certified in {target}: rename one")
        seen[target] = spec
    return targets


def _spec_code(done: "Checked", args: argparse.Namespace, manifest: "Manifest | None") -> ExitCode:
    """The exit code one spec contributes, under --fail-on or --expect."""
    report = done.outcome
    if isinstance(report, Unchecked):
        return report.exit_code
    if manifest is not None:
        expected = manifest.expected(done.path)
        if str(report.verdict) == expected.check:
            return ExitCode.PROVED
        sys.stderr.write(
            f"cips-verify: {done.path}: expected {expected.check} ({expected.where}), got {report.verdict}; "
            "fix the spec, or update the manifest if the change is intended\n"
        )
        return report.exit_code if report.exit_code != ExitCode.PROVED else ExitCode.REFUTED
    if args.fail_on == "refuted" and report.exit_code == ExitCode.UNKNOWN:
        return ExitCode.PROVED
    return report.exit_code


@contextlib.contextmanager
def _report_stream(output: str | None) -> Iterator[console.TextOut]:
    """stdout (a closed pipe stops the run, `PipedOutput`), or the --output file written
    atomically when the run ends (not on Ctrl-C)."""
    if output is None:
        yield PipedOutput(sys.stdout)
        return
    try:
        with io.atomic(Path(output), "--output") as handle:
            yield handle
    except OSError as exc:
        raise UsageError(f"--output {output}: cannot write the report ({exc.strerror or exc})") from None


def _check(args: argparse.Namespace) -> int:
    from . import executors, gate

    if args.jobs < 1:
        raise UsageError(f"--jobs {args.jobs}: give a number of processes, 1 or more")
    executor = executors.parse(args.executor, args.jobs)
    files = spec_files(args.paths)
    certificates = _certificate_paths(args, files)
    manifest = gate.load(args.expect) if args.expect else None
    outputs = [("--output", Path(args.output))] if args.output else []
    option = "--certificate" if args.certificate else "--certificates"
    outputs += [(option, target) for target in certificates.values()]
    io.refuse_inputs(outputs, [*files, *([Path(args.expect)] if args.expect else [])])
    if args.output:
        io.require_parent(Path(args.output), "--output")
    if args.certificates is not None:  # made (one level) only once nothing else is wrong
        io.ensure_directory(Path(args.certificates), "--certificates")
    with _report_stream(args.output) as out:
        return int(_run(args, files, certificates, manifest, out, executor))


def _run(
    args: argparse.Namespace,
    files: list[Path],
    certificates: dict[Path, Path],
    manifest: "Manifest | None",
    out: console.TextOut,
    executor: "Executor | None",
) -> ExitCode:
    from ..backends.z3_worker import Worker

    worker = Worker() if executor is None else None  # forked first: z3 loads while sympy does (for speed)
    from . import runner
    from ..report import console, summary

    importlib.import_module("sympy.tensor.tensor")  # what sympy's first Add imports: here, uncollected
    _imported(keep_off=executor is None)

    screen = (
        console.Console(out, timings=not args.no_timings, quiet=args.quiet, repeat_errors=bool(args.output), timeout=args.timeout)
        if args.format == "text"
        else None
    )
    progress = args.progress or sys.stderr.isatty()
    listener = _listener(screen, progress and not screen)
    # what a person reads besides the report: stdout when the report is in a file or is the
    # text report itself, stderr when stdout carries a machine-readable report
    log = sys.stdout if args.output or screen else sys.stderr
    outcomes, codes, start = [], [], time.monotonic()
    checked = runner.run(files, args.timeout, listener, executor=executor, volume=args.volume, worker=worker)
    # closed however the loop ends, so an interrupt cancels the executor's work at once
    with contextlib.closing(checked):
        for n, done in enumerate(checked, 1):
            outcome = done.outcome
            outcomes.append(outcome)
            codes.append(_spec_code(done, args, manifest))
            if isinstance(outcome, Unchecked):
                sys.stderr.write(f"{outcome.message}\n")
                if args.debug and done.trace:
                    sys.stderr.write(done.trace)
                if screen:
                    screen.unchecked(outcome)
            else:
                if screen:
                    screen.footer(outcome)
                if done.path in certificates:
                    codes.append(_certify(outcome, certificates[done.path]))
            if args.output:
                log.write(summary.verdict_line(str(done.path), done.outcome, not args.no_timings) + "\n")
            if progress:
                own = f" ({done.report.seconds:.1f} s)" if done.report is not None else ""
                sys.stderr.write(f"cips-verify: [{n}/{len(files)}] {done.path}: {done.outcome.verdict}{own}\n")
            if n < len(files) and not gc.isenabled():  # kept off while checking (`_imported`): between specs
                gc.collect()
    if not screen:
        out.write(_render(args.format, outcomes, args.fail_on == "unknown", combined(codes), len(files) > 1, args.docs_url))
    if len(files) > 1:
        log.write(f"{summary.run_line(outcomes, None if args.no_timings else time.monotonic() - start)}\n")
    if manifest is not None and combined(codes) == ExitCode.PROVED:
        log.write(f"cips-verify: every verdict is the one {args.expect} expects ({len(files)} specs)\n")
    return combined(codes)


def _listener(screen: console.Console | None, stream: bool) -> runner.Listener:
    """The text report streams each obligation as it is decided; with `stream` (progress asked
    for a json, junit, sarif or html run) each one is also a line on stderr, so a long spec shows
    how far it is (with --jobs 1: workers report whole specs only)."""
    from . import runner  # at run time, as every stage of the pipeline start-up cost

    def started(path: Path, name: str) -> None:
        if screen:
            screen.header(str(path), name)
        if stream:
            sys.stderr.write(f"cips-verify: {path}: checking {name}\n")

    def obligation(result: Result) -> None:
        if screen:
            screen.obligation(result)
        if stream:
            sys.stderr.write(f"cips-verify:   {result.id}: {result.verdict} ({result.seconds:.1f} s)\n")

    return runner.Listener(started, obligation)


def _certify(report: "Report", target: Path) -> ExitCode:
    """Write one certificate; a failure is reported and counted, and the other specs go on."""
    from ..certificates.writer import write

    try:
        write(report, target)
    except CipsError as exc:
        sys.stderr.write(f"cips-verify: {exc}\n")
        return ExitCode.INVALID
    return ExitCode.PROVED


def _render(fmt: str, reports: list, strict: bool, code: ExitCode, several: bool, docs: str | None = None) -> str:
    """The whole report of a json, junit, sarif or html run; unchecked specs are listed too."""
    if fmt == "json":
        from ..report import json_report

        return json_report.render(reports, int(code), several)
    module = importlib.import_module(f"..report.{fmt}", __package__)
    return module.render(reports, strict, docs) if fmt in ("html", "sarif") else module.render(reports, strict)


def _recheck(args: argparse.Namespace) -> int:
    from . import gate
    from cips_kernel import recheck

    _imported()

    for name in args.files:  # a FIFO would block the re-checker forever, before it says a word
        with contextlib.suppress(FileNotFoundError):  # the re-checker reports a missing file itself
            if not stat.S_ISREG(os.stat(name).st_mode):
                raise UsageError(f"{name}: not a regular file: give the path of a certificate (.json)")
    if not args.expect:
        return recheck.run(args.files, args.root, args.timeout, spec=args.spec)
    manifest = gate.load(args.expect)
    names = {recheck.OK: "re-verified", recheck.REFUTED: "failed", recheck.UNDECIDED: "undecided"}

    def judge(outcome: recheck.RecheckReport) -> int:
        if outcome.code == recheck.INVALID:
            return recheck.INVALID
        expected, got = manifest.expected(Path(args.root) / outcome.spec), names[outcome.code]
        if got == expected.recheck:
            return recheck.OK
        sys.stderr.write(f"cips-verify: {outcome.path}: expected {expected.recheck} ({expected.where}), got {got}\n")
        return outcome.code or recheck.REFUTED

    return recheck.run(args.files, args.root, args.timeout, judge=judge, spec=args.spec)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    debug = bool(argv) and argv[0] == "--debug"
    try:
        with fenced():
            return _dispatch(argv, debug)
    except Stopped as stop:
        sys.stderr.write(f"cips-verify: {stop.message}; every worker process was ended\n")
        return int(stop.exit_code)
    except CipsError as exc:
        sys.stderr.write(f"cips-verify: {exc}\n")
        return int(ExitCode.INVALID)
    except Exception as exc:  # noqa: BLE001 - a bug of ours is one line and exit 4, never "refuted"
        if isinstance(exc, BrokenPipeError) and reader_gone():  # `cips-verify prove | head`
            end_children()
            piped = Stopped(signal.SIGPIPE)
            sys.stderr.write(f"cips-verify: {piped.message}; every worker process was ended\n")
            return int(piped.exit_code)
        if debug:
            import traceback

            traceback.print_exc()
        cause = exc.cause if isinstance(exc, InternalError) else exc
        if (lacking := missing(cause, _command(argv))) is not None:  # an import outside `optional`
            sys.stderr.write(f"cips-verify: {lacking}\n")
            return int(ExitCode.INVALID)
        line = str(exc) if isinstance(exc, InternalError) else str(InternalError(_command(argv), exc))
        sys.stderr.write(f"cips-verify: {line}\n")
        return int(ExitCode.INTERNAL)


def _command(argv: list[str]) -> str:
    return next((word for word in argv if not word.startswith("-")), "cips-verify")


def _dispatch(argv: list[str], debug: bool) -> int:
    command = argv[1:] if debug else argv
    if command and command[0] in DELEGATED:
        # handed over before argparse sees them: REMAINDER refuses options such as --only
        module, function, _ = DELEGATED[command[0]]
        entry = getattr(importlib.import_module(module), function)
        _imported()
        return int(entry(command[1:]))
    args = _parser().parse_args(argv)
    return _recheck(args) if args.command == "recheck" else _check(args)


def _imported(*, keep_off: bool = False) -> None:
    """A command's modules are imported: what they made is exempt from every later collection
    (gc.freeze) and the cyclic collector back on, or, with `keep_off`, left off while a
    sequential check works, with a collection between specs instead.

    `run` turns the collector off for the imports: collecting again and again while sympy
    builds its thousands of classes took a quarter of the import time (for speed). A check makes
    few reference cycles (a 1024-facet polygon and the 4-D peanut peak at the same memory either
    way) while the collector's passes over sympy's live expressions took 9% of uav_slam's check
    and 22% of the polygon's. Run as a library (`main`), nothing changes."""
    if gc.isenabled():
        return
    gc.freeze()
    if not keep_off:
        gc.enable()


def run() -> None:
    """The `cips-verify` command: `main`, then an exit that skips the interpreter's teardown.

    Tearing down a process that has imported sympy (its caches, thousands of classes) takes
    0.1-0.15 s here, a fifth of a 1-D check (for speed), and nothing needs it: every report and
    certificate is written and closed before `main` returns, every worker process ended and
    reaped, and the standard streams are flushed here. If a child process were still there,
    the normal exit runs instead (its handlers end children). A report whose reader closed the
    pipe before it was all written (`... | head`) exits 141, SIGPIPE's code, as `PipedOutput`
    does when the pipe closes earlier."""
    gc.disable()  # for the imports: `_imported`
    code = main()
    try:
        sys.stdout.flush()
    except OSError:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # what is left goes nowhere
        if code != ExitCode.OUTPUT_CLOSED:  # not yet said by `main`
            sys.stderr.write(f"cips-verify: {Stopped(signal.SIGPIPE).message}\n")
        code = int(ExitCode.OUTPUT_CLOSED)
    with contextlib.suppress(OSError):
        sys.stderr.flush()
    if children(os.getpid()):
        raise SystemExit(code)
    os._exit(code)


if __name__ == "__main__":
    run()
