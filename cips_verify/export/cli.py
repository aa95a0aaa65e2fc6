"""`cips-verify export SPEC --lang c -o DIR [--real double|float] [--input-bound M] [--timeout S]`.

Checks the spec first, exactly as `cips-verify check` does, and writes nothing unless every
obligation is proved: the exit code is then the check's (1 refuted, 2 unknown), with the
obligations that failed on stderr. Invalid input or usage is 3 with one line, no traceback.
On success it writes DIR/<name>.h, DIR/<name>.c and DIR/<name>.manifest.json and exits 0.
"""

from __future__ import annotations

import argparse
import sys
from fractions import Fraction
from pathlib import Path

from ..cli import Parser
from ..errors import CipsError, ExitCode, UsageError
from .c_printer import files
from .floats import FORMATS
from .manifest import manifest
from .plan import DEFAULT_INPUT_BOUND, NotProved, plan


def _parser() -> argparse.ArgumentParser:
    parser = Parser(prog="cips-verify export", description="Export a fully proved spec as C for embedded targets.")
    parser.add_argument("spec", help="the spec file")
    parser.add_argument("--lang", choices=("c",), default="c", help="target language (only c)")
    parser.add_argument("-o", "--output", required=True, help="directory to write <name>.h, <name>.c and the manifest to")
    parser.add_argument("--real", choices=tuple(FORMATS), default="double", help="floating-point type of the inputs")
    parser.add_argument("--input-bound", default=str(DEFAULT_INPUT_BOUND),
                        help="|x| bound for coordinates the region leaves unbounded, as a decimal "
                             f"(default {DEFAULT_INPUT_BOUND}); inputs beyond it are reported outside")
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds per solver query (default 10)")
    return parser


def _bound(text: str) -> Fraction:
    try:
        value = Fraction(text)
    except (ValueError, ZeroDivisionError):
        raise UsageError(f"--input-bound {text!r}: give a positive decimal number such as 1e6") from None
    if value <= 0:
        raise UsageError(f"--input-bound {text!r}: give a positive decimal number such as 1e6")
    return value


def _export(args: argparse.Namespace) -> int:
    from ..backends.z3_backend import Z3Backend
    from ..check import check
    from ..spec import load_spec

    if args.timeout <= 0 or args.timeout > 86400:
        raise UsageError(f"--timeout {args.timeout:g}: give seconds per query between 0 and 86400")
    bound = _bound(args.input_bound)
    if not Path(args.spec).is_file():
        raise UsageError(f"{args.spec}: no such file")
    spec = load_spec(args.spec)
    backend = Z3Backend()
    try:
        report = check(spec, backend, args.timeout)
    finally:
        backend.close()
    exported = plan(report, FORMATS[args.real], bound)
    generated = files(exported)
    generated[f"{exported.names.prefix}.manifest.json"] = manifest(exported, generated)
    out = Path(args.output)
    try:
        out.mkdir(parents=True, exist_ok=True)
        for name, text in generated.items():
            (out / name).write_text(text, encoding="utf-8")
    except OSError as exc:
        raise UsageError(f"{out}: cannot write the export there: {exc.strerror}") from None
    print(f"exported {spec.name} ({args.real}): " + ", ".join(str(out / name) for name in generated))
    return int(ExitCode.PROVED)


def main(argv: list[str]) -> int:
    try:
        args = _parser().parse_args(argv)
    except SystemExit as exc:  # usage errors (3, from the shared parser) and --help (0)
        return int(exc.code or 0)
    try:
        return _export(args)
    except NotProved as exc:
        sys.stderr.write(f"cips-verify export: {exc}\n")
        return int(exc.exit_code)
    except CipsError as exc:
        sys.stderr.write(f"cips-verify export: {exc}\n")
        return int(ExitCode.INVALID)
