"""backends.z3_backend: answers, exact models, and the guarantee that a query that is killed,
crashes or cannot be translated is unknown or error, never unsat (which would prove)."""

from __future__ import annotations

import os
import re
import time

import pytest
import sympy

import cips_verify.backends.z3_worker as z3_worker
from cips_verify.backends.base import Query
from cips_verify.backends.z3_backend import GRACE_S, Z3Backend, to_smt2
from cips_verify.foundation.numbers import from_model

x, y = sympy.symbols("x y", real=True)
Q = sympy.Rational
RATIONAL = re.compile(r"-?\d+(/\d+)?")


def test_sat_model_is_an_exact_rational_string(backend):
    answer = backend.solve(Query("third", sympy.Eq(3 * x, 1), "sat", (x,)), 5)
    assert answer.status == "sat"
    text = answer.value("x")
    assert RATIONAL.fullmatch(text), text
    assert from_model(text) == Q(1, 3)


def test_decimal_constants_reach_z3_exactly(backend):
    # 111/20 is 5.55 exactly; as a double it would not satisfy 20 x = 111
    answer = backend.solve(Query("gap", sympy.Eq(x, Q(111, 20)), "sat", (x,)), 5)
    assert answer.status == "sat"
    assert from_model(answer.value("x")) == Q(111, 20)
    unsat = backend.solve(Query("not-5.55", sympy.And(sympy.Eq(x, Q(111, 20)), sympy.Ne(20 * x, 111)), "unsat", (x,)), 5)
    assert unsat.status == "unsat"


def test_unsat(backend):
    answer = backend.solve(Query("empty", sympy.And(x > 1, x < 0), "unsat", (x,)), 5)
    assert answer.status == "unsat"
    assert answer.model == ()


def test_nonlinear_model_is_an_algebraic_approximation(backend):
    answer = backend.solve(Query("root two", sympy.And(sympy.Eq(x**2, 2), x > 0), "sat", (x,)), 5)
    assert answer.status == "sat"
    assert "nlsat" in answer.engine
    text = answer.value("x")
    assert text.startswith("~")  # marked as an approximation of an algebraic number
    assert abs(from_model(text) - sympy.sqrt(2)) < Q(1, 10**30)


def test_sqrt_is_encoded_exactly(backend):
    # sqrt(2) * x = 2 has the single solution x = sqrt(2); x = 1.41421356 is not one
    formula = sympy.Eq(sympy.sqrt(2) * x, 2)
    assert backend.solve(Query("sqrt", sympy.And(formula, sympy.Ne(x**2, 2)), "unsat"), 5).status == "unsat"
    assert backend.solve(Query("sqrt", sympy.And(formula, sympy.Eq(x, Q(141421356, 10**8))), "unsat"), 5).status == "unsat"


def test_smt2_text_is_deterministic_and_exact():
    query = Query("q", sympy.And(x >= Q(111, 20), y <= x + Q(1, 3)), "sat", (x, y))
    first = to_smt2(query)
    to_smt2(Query("other", sympy.And(x * y > 1, sympy.Max(x, y) < 7), "sat"))
    assert to_smt2(query) == first  # independent of what was built before
    assert "111.0" in first and "20.0" in first and "5.55" not in first


def _slow(*args):
    time.sleep(60)
    return ("unsat", "z3 default", (), "")  # the answer that would prove, if it were ever read


def test_a_query_killed_after_its_timeout_is_unknown_never_unsat(monkeypatch):
    monkeypatch.setattr(z3_worker, "_solve", _slow)  # the forked worker inherits it
    solver = Z3Backend()
    try:
        start = time.monotonic()
        answer = solver.solve(Query("hard", x > 0, "unsat", (x,)), 0.2)
        elapsed = time.monotonic() - start
        assert answer.status == "unknown"
        assert "killed" in answer.reason
        assert elapsed < 0.2 + GRACE_S + 2
        # the next query gets a fresh worker, which answers normally again
        monkeypatch.undo()
        assert solver.solve(Query("easy", sympy.And(x > 0, x < 0), "unsat", (x,)), 5).status == "unsat"
    finally:
        solver.close()


def test_z3_unknown_is_reported_unknown(monkeypatch):
    monkeypatch.setattr(z3_worker, "_solve", lambda *a: ("unknown", "z3 default", (), "z3 default: timeout"))
    solver = Z3Backend()
    try:
        answer = solver.solve(Query("q", x > 0, "unsat", (x,)), 1)
        assert answer.status == "unknown" and "timeout" in answer.reason
    finally:
        solver.close()


def test_a_worker_that_dies_gives_an_error_answer_not_an_exception(monkeypatch):
    monkeypatch.setattr(z3_worker, "_solve", lambda *a: os._exit(3))
    solver = Z3Backend()
    try:
        answer = solver.solve(Query("crash", x > 0, "unsat", (x,)), 2)
        assert answer.status == "error"
        assert "died" in answer.reason
        monkeypatch.undo()
        assert solver.solve(Query("after", sympy.And(x > 0, x < 0), "unsat", (x,)), 5).status == "unsat"
    finally:
        solver.close()


def test_an_untranslatable_formula_is_an_error_answer(backend):
    # exp has no exact encoding here: the answer is error, the obligation never passes
    answer = backend.solve(Query("exp", x > sympy.exp(x), "unsat", (x,)), 2)
    assert answer.status == "error"
    assert "cannot translate" in answer.reason


def test_a_cube_root_is_encoded_exactly(backend):
    # 2^(1/3) as k >= 0 with k^3 = 2: x > k and x^3 < 2 has no real solution (x^3 is increasing)
    both = sympy.And(x > sympy.Integer(2) ** Q(1, 3), x**3 < 2)
    assert backend.solve(Query("cbrt", both, "unsat", (x,)), 5).status == "unsat"
    assert backend.solve(Query("cbrt", sympy.And(x > sympy.Integer(2) ** Q(1, 3), x**3 < 3), "sat", (x,)), 5).status == "sat"


def test_close_stops_the_worker_and_is_idempotent():
    solver = Z3Backend()
    assert solver.solve(Query("q", x > 0, "sat", (x,)), 5).status == "sat"
    process = solver._worker.process
    assert process is not None and process.is_alive()
    solver.close()
    assert not process.is_alive()
    solver.close()


@pytest.mark.parametrize("timeout", [0.001, 0.01])
def test_a_tiny_timeout_never_proves(backend, timeout):
    # a satisfiable nonlinear query: whatever the timing, the answer is sat or unknown
    formula = sympy.And(x**3 - 2 * x * y + y**2 > 3, x * y < 1, x > 0)
    answer = backend.solve(Query("tiny", formula, "unsat", (x, y)), timeout)
    assert answer.status in ("sat", "unknown")
