"""The z3 backend: each query is solved in a worker process that can be killed.

z3 does not always honour its own timeout on hard nonlinear queries, so a `--timeout` that
must hold runs the query in a forked worker; a query that overruns is killed and reported
`unknown`, never a pass. The worker is forked once and reused, so a spec with a dozen small
queries pays for one fork. Nonlinear queries go first to the `qfnra-nlsat` tactic (about 3x
faster than the default on small queries), then to the default solver with the time left.

Start-up (issue 13): the worker is forked when the backend is made, and only the worker imports
z3 (about 0.2 s) and makes its contexts (tens of milliseconds each), so that this work runs
while the caller reads the spec and builds the first queries instead of before or between them.
"""

from __future__ import annotations

import multiprocessing as mp
import time
from multiprocessing.connection import Connection
from typing import TYPE_CHECKING

from ..errors import SolverError
from ..names import smt_name
from .base import Answer, Query
from .z3_translate import is_nonlinear, smt2

if TYPE_CHECKING:
    import z3

GRACE_S = 1.0  # time the worker may take beyond the solver timeout before it is killed


def to_smt2(query: Query) -> str:
    """The query as SMT-LIB2 benchmark text: the exact formula sent to the solver, the same
    text for the same formula whatever was built before it (certificates embed it)."""
    return smt2(query.formula, query.variables)


def _value_text(value: z3.ExprRef) -> str:
    import z3

    if z3.is_rational_value(value):
        return f"{value.numerator_as_long()}/{value.denominator_as_long()}"
    if z3.is_algebraic_value(value):
        return "~" + value.approx(40).as_decimal(40).rstrip("?")
    return "~" + str(value)


class _Contexts:
    """The worker's z3 contexts: one long-lived (`shared`) and one never used (`fresh`), each
    made before it is needed, while the worker would otherwise wait for its next job."""

    def __init__(self) -> None:
        self.shared: z3.Context | None = None
        self.fresh: z3.Context | None = None

    def prepare(self) -> None:
        import z3

        if self.shared is None:
            self.shared = z3.Context()
        if self.fresh is None:
            self.fresh = z3.Context()

    def take_fresh(self) -> z3.Context:
        self.prepare()
        fresh, self.fresh = self.fresh, None
        assert fresh is not None
        return fresh


_CONTEXTS = _Contexts()  # in the worker process only


def _attempt(text: str, ctx: z3.Context, timeout_ms: int, nonlinear: bool, names: tuple[str, ...]) -> tuple:
    import z3

    assertions = z3.parse_smt2_string(text, ctx=ctx)
    attempts = []
    if nonlinear:
        attempts.append(("z3 qfnra-nlsat", lambda: z3.Tactic("qfnra-nlsat", ctx).solver()))
    attempts.append(("z3 default", lambda: z3.Solver(ctx=ctx)))
    start = time.monotonic()
    reason = ""
    for engine, make in attempts:
        left = timeout_ms - int((time.monotonic() - start) * 1000)
        if left <= 0:
            break
        solver = make()
        solver.set("timeout", left)
        solver.add(assertions)
        result = solver.check()
        if result == z3.unsat:
            return ("unsat", engine, (), "")
        if result == z3.sat:
            model = solver.model()
            values = []
            for name in names:
                values.append((name, _value_text(model.eval(z3.Real(name, ctx), model_completion=True))))  # z3, not eval
            return ("sat", engine, tuple(values), "")
        reason = f"{engine}: {solver.reason_unknown()}"
    return ("unknown", attempts[-1][0], (), reason or "timeout")


def _solve_text(text: str, timeout_ms: int, nonlinear: bool, names: tuple[str, ...], expect: str) -> tuple:
    """Solve in the worker's long-lived context first: a fresh z3 context costs milliseconds,
    more than most queries (issue 13), and unsat is unsat whatever the context saw before. Any
    other answer is asked again in a fresh context with the time left, so that models (and the
    counterexamples printed from them) and unknowns do not depend on which queries the worker
    answered before. A query expected to be sat (a witness) goes to a fresh context at once:
    its answer would be asked again there anyway."""
    start = time.monotonic()
    _CONTEXTS.prepare()
    assert _CONTEXTS.shared is not None
    if expect != "sat":
        first = _attempt(text, _CONTEXTS.shared, timeout_ms, nonlinear, names)
        if first[0] == "unsat":
            return first
    left = timeout_ms - int((time.monotonic() - start) * 1000)
    return _attempt(text, _CONTEXTS.take_fresh(), max(1, left), nonlinear, names)


def _worker(conn: Connection) -> None:
    import z3

    _CONTEXTS.prepare()
    while True:
        try:
            job = conn.recv()
        except EOFError:
            return
        if job is None:
            return
        try:
            conn.send(_solve_text(*job))
        except z3.Z3Exception as exc:  # a malformed formula is a bug of ours: report, not crash
            conn.send(("error", "z3", (), str(exc)))
        _CONTEXTS.prepare()  # a fresh context for the next job, while the caller builds it


class Z3Backend:
    """Solve `Query`s with z3 in a killable worker process."""

    name = "z3"

    def __init__(self) -> None:
        self._process: mp.Process | None = None
        self._conn: Connection | None = None
        self._ensure_worker()

    def _ensure_worker(self) -> Connection:
        if self._process is None or not self._process.is_alive():
            parent, child = mp.get_context("fork").Pipe()
            self._process = mp.get_context("fork").Process(target=_worker, args=(child,), daemon=True)
            self._process.start()
            self._conn = parent
        assert self._conn is not None
        return self._conn

    def solve(self, query: Query, timeout_s: float) -> Answer:
        try:
            text = to_smt2(query)
        except SolverError as exc:  # a formula z3 cannot take is an error answer, never a pass
            return Answer("error", 0.0, "", "z3", (), str(exc))
        nonlinear = query.nonlinear_hint if query.nonlinear_hint is not None else is_nonlinear(query.formula)
        names = tuple(smt_name(v) for v in query.variables)
        conn = self._ensure_worker()
        start = time.monotonic()
        try:
            conn.send((text, max(1, int(timeout_s * 1000)), nonlinear, names, query.expect))
            if not conn.poll(timeout_s + GRACE_S):
                self._kill()
                return Answer("unknown", time.monotonic() - start, text, "z3", (), f"timeout after {timeout_s:g} s (query killed)")
            status, engine, model, reason = conn.recv()
        except (EOFError, OSError) as exc:  # the worker died (crash, out of memory): not an answer
            self._kill()
            return Answer("error", time.monotonic() - start, text, "z3", (), f"the solver worker died: {exc!r}")
        return Answer(status, time.monotonic() - start, text, engine, model, reason)

    def _kill(self) -> None:
        if self._process is not None:
            self._process.kill()
            self._process.join()
        self._process = None
        self._conn = None

    def close(self) -> None:
        if self._conn is not None and self._process is not None and self._process.is_alive():
            self._conn.send(None)
            self._process.join(timeout=1)
        self._kill()
