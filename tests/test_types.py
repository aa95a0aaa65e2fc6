"""mypy finds nothing in the package under pyproject.toml's [tool.mypy]: the default checks, with
only the third-party packages that ship no types read as Any. A None passed where a value is
needed, an attribute of the wrong member of a union or a call with the wrong argument fails
here, not in a spec that reaches that line.

mypy follows the package's imports into cips_kernel; the kernel is typed (strictly) on its own,
so only findings in cips_verify count here. The modules in NOT_YET_TYPED are
still to be typed: their findings are left to their owners, and an entry in which mypy finds
nothing fails the test until it is removed. Every other module of cips_verify is checked in full.
"""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

# Still to be typed: mypy has findings in each. Their owners type them and take them out of this
# tuple; it is to end empty.
NOT_YET_TYPED = ("cips_verify/sos/sdp.py",)

FINDING = re.compile(r"^(?P<path>[^:\s]+\.py):\d+(?::\d+)?: error: ")


def counted_findings(output: str, untyped: tuple[str, ...] = NOT_YET_TYPED) -> list[str]:
    """The error lines of mypy's output that this test holds against the package: those in
    cips_verify outside the `untyped` modules."""
    found = (FINDING.match(line) for line in output.splitlines())
    return [
        m.string for m in found if m is not None and m.group("path").startswith("cips_verify/") and m.group("path") not in untyped
    ]


def test_the_filter_counts_a_typed_module_and_leaves_the_rest():
    """By hand: a finding in a module outside NOT_YET_TYPED counts, also beside listed modules of
    the same package; one in a listed module or in the kernel does not; a note is never a finding."""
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
    listed = ("cips_verify/quantities/sos.py", "cips_verify/sos/identity.py")  # a stand-in tuple: the real one empties
    assert counted_findings(output, listed) == [
        "cips_verify/model/build.py:12: error: Argument 1 has incompatible type  [arg-type]",
        'cips_verify/sos/lagrange.py:1: error: Name "x" is not defined  [name-defined]',
    ]


@pytest.mark.slow
def test_mypy_finds_nothing_in_the_typed_modules(tmp_path):
    if importlib.util.find_spec("mypy") is None:
        pytest.skip("mypy is not installed (the test extra installs it)")
    # a cache of its own: nothing written into the checkout, and no stale cache to trust
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "mypy",
            "cips_verify",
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
    findings = counted_findings(done.stdout)
    assert not findings, f"{len(findings)} mypy finding(s) in typed modules:\n" + "\n".join(findings)
    # an entry outlives its reason no more than a `# type: ignore` does (warn_unused_ignores)
    untyped = {m.group("path") for m in map(FINDING.match, done.stdout.splitlines()) if m is not None}
    clean = [path for path in NOT_YET_TYPED if path not in untyped]
    assert not clean, f"mypy finds nothing in {', '.join(clean)}: take it out of NOT_YET_TYPED"
