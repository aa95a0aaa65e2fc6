"""Start-up cost of `cips-verify check` (for speed): what the command imports is what it needs.

A text report of a 1-D spec needs neither the certificate writer (imported only with
`--certificate` / `--certificates`) nor z3 in the command's own process (the solver worker
imports it after the fork, while the command reads the spec); the SOS stack, numpy included, is never imported.
The command line forks the worker before it imports sympy (backends/z3_worker.py imports
neither), so z3 loads on the other core meanwhile and is ready before the first query is built.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import sympy
from sympy import Rational as Q

from cips_verify.backends.base import Query
from cips_verify.backends.z3_backend import Z3Backend

ROOT = Path(__file__).resolve().parents[2]
NOT_ON_THE_CHECK_PATH = ("cips_verify.certificates.writer", "z3", "cvxpy", "casadi", "clarabel", "numpy")


def _imported_by(argv: list[str]) -> tuple[int, list[str]]:
    """Exit code of `cips-verify ARGV` run in a fresh interpreter, and which of the modules above
    it imported (the last line it prints)."""
    code = (
        f"import sys; from cips_verify.cli.main import main; code = main({argv!r}); "
        f"print('imported:', *[m for m in {NOT_ON_THE_CHECK_PATH!r} if m in sys.modules]); raise SystemExit(code)"
    )
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=300)
    last = done.stdout.strip().splitlines()[-1].split()
    assert last[0] == "imported:", done.stdout + done.stderr
    return done.returncode, last[1:]


def test_check_imports_neither_the_writer_nor_z3_in_its_own_process():
    code, imported = _imported_by(["check", "specs/v2v_platoon.yaml"])
    assert code == 0
    assert imported == []


def test_the_worker_is_running_before_the_first_query_and_answers_it():
    backend = Z3Backend()
    try:
        assert backend._worker.process is not None and backend._worker.process.is_alive()
        x = sympy.Symbol("x", real=True)
        assert backend.solve(Query("q", sympy.And(x > 1, x < 0), "unsat", (x,)), 30).status == "unsat"
        assert backend.solve(Query("q", sympy.And(x > 1, x < 2), "sat", (x,)), 30).status == "sat"
    finally:
        backend.close()


def test_the_worker_module_imports_neither_z3_nor_sympy():
    # the command line forks the worker before it imports sympy, so that z3 loads in the worker
    # meanwhile: that holds only while importing the worker imports neither of them
    code = (
        "import sys; from cips_verify.backends.z3_worker import Worker; print(*[m for m in ('sympy', 'z3') if m in sys.modules])"
    )
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == []


def test_a_spec_begun_after_others_gets_the_answers_it_gets_alone():
    # one z3 context per spec: what was asked for the specs before cannot change a model
    x, y = sympy.symbols("x y", real=True)
    query = Query("q", sympy.And(x + y >= 3, x - y <= 1, x * y >= Q(1, 2)), "sat", (x, y))
    alone, after = Z3Backend(), Z3Backend()
    try:
        alone.begin()
        expected = alone.solve(query, 30)
        for k in range(5):
            after.begin()
            after.solve(Query("other", sympy.And(y**2 > x + 7 + k, x > 100 - k), "sat", (y, x)), 30)
        after.begin()
        got = after.solve(query, 30)
        assert expected.status == got.status == "sat"
        assert got.model == expected.model
    finally:
        alone.close()
        after.close()


@pytest.mark.slow  # commands in fresh interpreters
def test_the_collector_off_for_the_imports_is_on_again_or_collects_between_specs():
    # cli.run turns the cyclic collector off while the command imports (a quarter of sympy's
    # import time) and every subcommand freezes what the imports made; prove and recheck turn it
    # back on, a sequential check keeps it off and collects between specs (none after the last);
    # as a library (main alone) the collector is left as it was
    probe = (
        "import gc; from cips_verify.cli import main as cli; {off}before = gc.get_stats()[2]['collections']; cli.main({argv!r}); "
        "print(gc.isenabled(), gc.get_freeze_count() > 0, gc.get_stats()[2]['collections'] - before)"
    )
    two = ["specs/v2v_platoon.yaml", "specs/box_max_norm.yaml"]
    cases = [
        (["prove", "--only", "lem-4.2"], "gc.disable(); ", "True True"),
        (["recheck", "certificates/v2v_platoon.json"], "gc.disable(); ", "True True"),
        (["check", *two], "gc.disable(); ", "False True 1"),
        (["check", "--jobs", "2", *two], "gc.disable(); ", "True True"),
        (["check", *two], "", "True False"),
    ]
    for argv, off, expected in cases:
        done = subprocess.run(
            [sys.executable, "-c", probe.format(off=off, argv=argv)], cwd=ROOT, capture_output=True, text=True, timeout=300
        )
        assert done.returncode == 0, done.stderr
        got = done.stdout.splitlines()[-1].split()
        assert got[: len(expected.split())] == expected.split(), (argv, off, done.stdout)
