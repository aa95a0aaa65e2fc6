"""The last stage of the pipeline: a fully proved spec -> C or Rust for embedded targets.

    plan(report, fmt, input_bound)  gate on the check, decide every number exactly (plan.py)
    files(plan)                     the C99 header (c_printer.py); rust_printer.files: the crate
    manifest(plan, files)           the exact margin argument and file hashes (manifest.py)

The modules, in pipeline order: floats (IEEE formats, directed rounding, hex literals),
intervals and algebraic (exact decisions about rationals and radicals), forms (a constraint
in the form its C test evaluates), tree (the fixed evaluation order), margin (the proof that
the float test implies the real one), membership (the tests as proved conjunctions),
constants (times and integer tick counts), naming, plan, c_printer, rust_printer, manifest, cli.
"""

from .c_printer import files
from .floats import DOUBLE, FLOAT, FORMATS, FloatFormat
from .manifest import manifest
from .plan import DEFAULT_INPUT_BOUND, NotProved, Plan, plan

__all__ = ["DEFAULT_INPUT_BOUND", "DOUBLE", "FLOAT", "FORMATS", "FloatFormat", "NotProved", "Plan", "files", "manifest", "plan"]
