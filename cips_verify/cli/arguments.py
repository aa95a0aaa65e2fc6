"""What every subcommand's command line shares: this tool's argparse and its option types.

Its own module so that `export` and `simulate`, whose argument parsing lives with their stage,
do not import the top-level command line back.
"""

from __future__ import annotations

import argparse
import math
import sys
from typing import NoReturn

from ..foundation.errors import ExitCode


class Parser(argparse.ArgumentParser):
    """argparse with this tool's exit code for usage errors; every subcommand uses it."""

    def error(self, message: str) -> NoReturn:  # argparse would exit 2, which means "unknown" here
        self.print_usage(sys.stderr)
        sys.stderr.write(f"{self.prog}: error: {message}\n")
        raise SystemExit(ExitCode.INVALID)


MAX_TIMEOUT_S = 86400.0


def seconds(text: str, limit: float = MAX_TIMEOUT_S) -> float:
    """An argparse type: a finite number of seconds in (0, limit]; NaN, inf, 0 and negatives are
    usage errors (exit 3), not a crash in the solver's timeout arithmetic."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not (math.isfinite(value) and 0 < value <= limit):
        raise argparse.ArgumentTypeError(f"{text!r}: give a number of seconds above 0 and at most {limit:g}")
    return value
