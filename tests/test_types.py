"""mypy finds nothing in the package under pyproject.toml's [tool.mypy]: the default checks, with
only the third-party packages that ship no types read as Any. A None passed where a value is
needed, an attribute of the wrong member of a union or a call with the wrong argument fails
here, not in a spec that reaches that line.

mypy follows the package's imports into cips_kernel; the kernel is typed (strictly) on its own,
so only findings in cips_verify count here; every module of cips_verify is checked in full.
"""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

FINDING = re.compile(r"^(?P<path>[^:\s]+\.py):\d+(?::\d+)?: error: ")


def findings_under(output: str, prefix: str) -> list[str]:
    """The error lines of mypy's output about files under `prefix` (a package's folder)."""
    found = (FINDING.match(line) for line in output.splitlines())
    return [m.string for m in found if m is not None and m.group("path").startswith(prefix)]


def counted_findings(output: str) -> list[str]:
    """The error lines of mypy's output that this test holds against the package: those in cips_verify."""
    return findings_under(output, "cips_verify/")


def mypy_findings(tmp_path: Path, prefix: str, *arguments: str) -> list[str]:
    """mypy run on `arguments` in a cache of its own (nothing written into the checkout, no stale
    cache to trust), and its findings under `prefix`; also the kernel's strict test's runner."""
    if importlib.util.find_spec("mypy") is None:
        pytest.skip("mypy is not installed (the test extra installs it)")
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "mypy",
            *arguments,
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
    return findings_under(done.stdout, prefix)


def test_the_filter_counts_the_package_and_leaves_the_kernel():
    """By hand: a finding in a module of cips_verify counts; one in the kernel does not; a note is
    never a finding."""
    output = "\n".join(
        [
            "cips_verify/model/build.py:12: error: Argument 1 has incompatible type  [arg-type]",
            "cips_verify/model/build.py:12: note: see the overload",
            "cips_verify/quantities/sos.py:3: error: Item None has no attribute  [union-attr]",
            "cips_verify/sos/identity.py:7:5: error: Unsupported operand  [operator]",
            'cips_verify/sos/lagrange.py:1: error: Name "x" is not defined  [name-defined]',
            "cips_kernel/rules.py:9: error: Missing type parameters  [type-arg]",
        ]
    )
    assert counted_findings(output) == [
        "cips_verify/model/build.py:12: error: Argument 1 has incompatible type  [arg-type]",
        "cips_verify/quantities/sos.py:3: error: Item None has no attribute  [union-attr]",
        "cips_verify/sos/identity.py:7:5: error: Unsupported operand  [operator]",
        'cips_verify/sos/lagrange.py:1: error: Name "x" is not defined  [name-defined]',
    ]


@pytest.mark.slow
def test_mypy_finds_nothing_in_the_package(tmp_path):
    findings = mypy_findings(tmp_path, "cips_verify/", "cips_verify")
    assert not findings, f"{len(findings)} mypy finding(s) in cips_verify:\n" + "\n".join(findings)
