"""`cips-verify export SPEC [--lang c|rust] -o DIR [--real double|float] [--input-bound M] [--timeout S]`.

Checks the spec first, exactly as `cips-verify check` does, and writes nothing unless every
obligation is proved: the exit code is then the check's (1 refuted, 2 unknown), with the
obligations that failed on stderr. Invalid input or usage is 3 with one line, no traceback;
an internal error is 4, one line naming the spec (the traceback with `cips-verify --debug`).
On success it writes DIR/<name>.h (C) or the crate DIR/Cargo.toml and DIR/src/lib.rs (Rust),
and DIR/<name>.manifest.json, and exits 0, each file atomically; DIR is created if missing (its parent must exist), and a generated
file that would be the spec itself is refused before anything is written.
"""

from __future__ import annotations

import argparse
import sys
from fractions import Fraction
from pathlib import Path

from ..foundation import files as io
from .arguments import Parser, seconds
from ..foundation.errors import CipsError, ExitCode, InternalError, UsageError
from ..codegen import c_printer, rust_printer
from ..codegen.floats import FORMATS
from ..codegen.manifest import manifest
from ..codegen.plan import DEFAULT_INPUT_BOUND, NotProved, plan


PRINTERS = {"c": c_printer.files, "rust": rust_printer.files}


def _parser() -> argparse.ArgumentParser:
    parser = Parser(prog="cips-verify export", description="Export a fully proved spec as C or Rust for embedded targets.")
    parser.add_argument("spec", help="the spec file")
    parser.add_argument(
        "--lang",
        choices=tuple(PRINTERS),
        default="c",
        help="c: one header <name>.h; rust: a no_std crate (Cargo.toml, src/lib.rs)",
    )
    parser.add_argument("-o", "--output", required=True, help="directory to write the code and <name>.manifest.json to")
    parser.add_argument("--real", choices=tuple(FORMATS), default="double", help="floating-point type of the inputs")
    parser.add_argument(
        "--input-bound",
        default=str(DEFAULT_INPUT_BOUND),
        help="|x| bound for coordinates the region leaves unbounded, as a decimal "
        f"(default {DEFAULT_INPUT_BOUND}); inputs beyond it are reported outside",
    )
    parser.add_argument("--timeout", type=seconds, default=10.0, help="seconds per obligation's solver queries (default 10)")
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
    from ..pipeline import check
    from ..spec import load_spec

    bound = _bound(args.input_bound)
    out = Path(args.output)
    io.require_parent(out, "-o/--output")  # before the proofs: a typo should not cost a check
    spec = load_spec(args.spec)
    backend = Z3Backend()
    try:
        report = check(spec, backend, args.timeout)
    finally:
        backend.close()
    exported = plan(report, FORMATS[args.real], bound)
    generated = PRINTERS[args.lang](exported)
    generated[f"{exported.names.prefix}.manifest.json"] = manifest(exported, generated)
    io.ensure_directory(out, "-o/--output")
    io.refuse_inputs([("-o/--output", out / name) for name in generated], [Path(args.spec)])
    for directory in sorted({(out / name).parent for name in generated}):
        io.ensure_directory(directory, "-o/--output")
    for name, text in generated.items():
        io.write_text(out / name, text, "-o/--output")
    print(f"exported {spec.name} ({args.lang}, {args.real}): " + ", ".join(str(out / name) for name in generated))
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
    except Exception as exc:  # noqa: BLE001 - a bug of ours: one line naming the spec, exit 4
        raise InternalError(args.spec, exc) from exc
