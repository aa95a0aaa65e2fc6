"""ruff finds nothing in the package, the kernel, the tests and the benchmarks, under the rules
pyproject.toml selects (each ignored rule says why there), and every file is laid out as
`ruff format` lays it out. A new unused import, an undefined name or a closure over a loop
variable fails here, not in a reviewer's reading; `ruff format .` fixes the layout."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


PATHS = ("cips_verify", "cips_kernel", "tests", "benchmarks", "docs/hooks.py")


def _ruff() -> str:
    ruff = shutil.which("ruff", path=str(Path(sys.executable).parent)) or shutil.which("ruff")
    if ruff is None:
        pytest.skip("ruff is not installed (the test extra installs it)")
    return ruff


def test_every_file_is_formatted():
    done = subprocess.run(
        [_ruff(), "format", "--check", "--no-cache", *PATHS], cwd=ROOT, capture_output=True, text=True, check=False
    )
    assert done.returncode == 0, done.stdout + done.stderr


def test_ruff_finds_nothing():
    done = subprocess.run(
        [_ruff(), "check", "--no-cache", *PATHS],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stdout + done.stderr
