"""mypy in strict mode finds nothing in the trusted kernel: every function typed, no implicit Any
from an untyped call, generic types with their parameters, no None reaching a value's place.

The kernel's numbers are `Fraction` or `surd.Surd` (`surd.Exact` with nested radicals), its
polynomials `poly.Poly`, its SMT-LIB2 terms `smtlib.Term`; a wrong member of a union there fails
here, not in a certificate that reaches that line. The project's [tool.mypy] (third-party
packages without types read as Any) is used as it is; --strict is passed on the command line.
Every module of cips_kernel is checked in full.
"""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

FINDING = re.compile(r"^(?P<path>[^:\s]+\.py):\d+(?::\d+)?: error: ")


def kernel_findings(output: str) -> list[str]:
    """The error lines of mypy's output that are about the kernel."""
    found = (FINDING.match(line) for line in output.splitlines())
    return [m.string for m in found if m is not None and m.group("path").startswith("cips_kernel/")]


def test_the_filter_keeps_the_kernel_s_errors_only():
    """By hand: an error in a kernel module counts (with or without a column); a note, an error
    outside the kernel and the summary line do not."""
    output = "\n".join(
        [
            "cips_kernel/poly.py:12: error: Argument 1 has incompatible type  [arg-type]",
            "cips_kernel/poly.py:12: note: see the overload",
            "cips_kernel/surd.py:7:5: error: Returning Any  [no-any-return]",
            "cips_verify/sos/identity.py:7:5: error: Unsupported operand  [operator]",
            "Found 3 errors in 3 files (checked 27 source files)",
        ]
    )
    assert kernel_findings(output) == [
        "cips_kernel/poly.py:12: error: Argument 1 has incompatible type  [arg-type]",
        "cips_kernel/surd.py:7:5: error: Returning Any  [no-any-return]",
    ]


@pytest.mark.slow  # a mypy run of its own, without a cache: about 2 s of CPU, 6 s on a shared machine
def test_mypy_strict_finds_nothing_in_the_kernel(tmp_path):
    if importlib.util.find_spec("mypy") is None:
        pytest.skip("mypy is not installed (the test extra installs it)")
    # a cache of its own: nothing written into the checkout, and no stale cache to trust
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "mypy",
            "--strict",
            "cips_kernel",
            "--cache-dir",
            str(tmp_path / "mypy"),
            "--no-color-output",
            "--no-error-summary",
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode in (0, 1), done.stdout + done.stderr  # 2: mypy could not run (a bad config, a syntax error)
    reported = [line for line in done.stdout.splitlines() if FINDING.match(line)]
    assert done.returncode == 0 or reported, done.stdout + done.stderr  # a failure it printed in no form read here
    findings = kernel_findings(done.stdout)
    assert not findings, f"{len(findings)} mypy --strict finding(s) in the kernel:\n" + "\n".join(findings)
