"""Shared pieces of the certificate and CI-gate tests: paths, a CLI runner, a solver pair."""

from __future__ import annotations

import contextlib
import io
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from cips_kernel import format as fmt
from cips_kernel.solvers import Pair
from cips_verify.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"
CERTIFICATES = ROOT / "certificates"
SCHEMAS = Path(__file__).resolve().parent / "schemas"
REGENERATE = ".venv/bin/cips-verify check specs/ --certificates"  # the documented command (README)


def cli(*args: str, cwd: Path = ROOT, seed: str = "0") -> subprocess.CompletedProcess:
    """`cips-verify ARGS` in a fresh process, from the repository root by default."""
    env = {**os.environ, "PYTHONHASHSEED": seed}
    return subprocess.run(
        [sys.executable, "-m", "cips_verify.cli.main", *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=600
    )


def check_here(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    """`cips-verify ARGS` in this process (`cli.main`, its streams captured), for a test that needs
    the files, the exit code and the text a run gives: 0.1-0.2 s instead of the half second of a
    fresh interpreter. `cli` stays for what only a fresh process shows (hash seeds, imports)."""
    out, err = io.StringIO(), io.StringIO()
    with pytest.MonkeyPatch.context() as patch, contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        patch.chdir(cwd)
        code = main(list(args))
    return subprocess.CompletedProcess(["cips-verify", *args], code, out.getvalue(), err.getvalue())


def resign(certificate: dict) -> dict:
    """Recompute every digest, as a forger who knows the format would."""
    body = certificate["body"]
    body["manifest"]["obligations"] = [{"id": o["id"], "digest": fmt.digest(o)} for o in certificate["obligations"]]
    body["manifest"]["count"] = len(certificate["obligations"])
    certificate["digest"] = fmt.digest(body)
    return certificate


def load(name: str) -> dict:
    return json.loads((CERTIFICATES / name).read_text())


def obligation(certificate: dict, oid: str) -> dict:
    return next(o for o in certificate["obligations"] if o["id"] == oid)


@pytest.fixture(scope="module")
def pair():
    solvers = Pair()
    yield solvers
    solvers.close()
