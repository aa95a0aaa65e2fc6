"""The process z3 runs in: forked, killable, reused across queries, one z3 context per spec.

z3 does not always honour its own timeout on hard nonlinear queries, so a `--timeout` that
must hold runs the query in a forked worker; a query that overruns is killed and reported
`unknown`, never a pass. The worker is forked once and reused, so a spec with a dozen small
queries pays for one fork. Nonlinear queries go first to the `qfnra-nlsat` tactic (about 3x
faster than the default on small queries), then to the default solver with the time left.

Contexts: a spec's queries are all solved in one z3 context, made for that spec alone
(`Worker.begin`), so every model (and the counterexample printed from it) and every unknown
depends only on the spec and never on the specs checked before it in the same run: a spec
checked alone, among others or with `--jobs 2` gets the same answers (tests/certificates/
test_determinism.py). A context costs about 10 ms and 20 MB to make, more than most queries, so
one context per query (as before) was most of a small spec's solving time; the first is made
while the worker would otherwise wait for its first job.

Start-up: this module imports neither z3 nor sympy, so the command line can fork the
worker before it imports sympy; the worker then imports z3 (about 0.1 s) and makes its first
context while the command imports sympy and reads the spec, on the other core.
"""

from __future__ import annotations

import gc
import multiprocessing as mp
import os
import time
from multiprocessing.connection import Connection
from typing import TYPE_CHECKING, Any

from .lifetime import die_with_parent

if TYPE_CHECKING:
    import z3

    from .base import Status  # only for the type: the worker process loads no sympy

GRACE_S = 1.0  # time the worker may take beyond the solver timeout before it is killed
Reply = tuple["Status", str, tuple[tuple[str, str], ...], str]  # status, engine, model, reason


def _value_text(value: z3.ExprRef) -> str:
    import z3

    if z3.is_rational_value(value):
        return f"{value.numerator_as_long()}/{value.denominator_as_long()}"
    if z3.is_algebraic_value(value):
        return "~" + value.approx(40).as_decimal(40).rstrip("?")
    return "~" + str(value)


class _Contexts:
    """The worker's z3 context for the present spec, made when the worker starts (while the
    command imports sympy) and anew when a spec begins after another one used it."""

    def __init__(self) -> None:
        self._current: z3.Context | None = None
        self._used = False

    def prepare(self) -> None:
        import z3

        if self._current is None:
            self._current = z3.Context()

    def current(self) -> z3.Context:
        self.prepare()
        self._used = True
        assert self._current is not None
        return self._current

    def begin(self) -> None:
        """A new spec: its queries see nothing of those asked before."""
        if self._used:
            self._current, self._used = None, False
        self.prepare()


_CONTEXTS = _Contexts()  # in the worker process only


def _solve(text: str, timeout_ms: int, nonlinear: bool, names: tuple[str, ...]) -> Reply:
    """One query, in the present spec's context, within `timeout_ms` over all its attempts."""
    import z3

    ctx = _CONTEXTS.current()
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
            values = tuple(
                (name, _value_text(model.eval(z3.Real(name, ctx), model_completion=True))) for name in names
            )  # z3, not eval
            return ("sat", engine, values, "")
        reason = f"{engine}: {solver.reason_unknown()}"
    return ("unknown", attempts[-1][0], (), reason or "timeout")


def _serve(conn: Connection, other_end: Connection, parent: int) -> None:
    """The worker's loop: ("begin",) starts a spec, ("solve", ...) answers a query. It ends with
    its parent (`lifetime`), and on EOF: the parent's end of the pipe, inherited by the fork, is
    closed here so that the parent's exit closes the pipe."""
    import z3

    die_with_parent(parent)
    other_end.close()
    _CONTEXTS.prepare()
    if not gc.isenabled():  # forked while the command imported with the collector off (cli.run)
        gc.enable()
    while True:
        try:
            job = conn.recv()
        except EOFError:
            return
        if job is None:
            return
        if job[0] == "begin":
            _CONTEXTS.begin()
        else:
            try:
                conn.send(_solve(*job[1:]))
            except z3.Z3Exception as exc:  # a malformed formula is a bug of ours: report, not crash
                conn.send(("error", "z3", (), str(exc)))


class Worker:
    """A z3 worker process: forked when made, forked again after it is killed or dies."""

    def __init__(self) -> None:
        self._process: mp.process.BaseProcess | None = None
        self._conn: Connection | None = None
        self._connection()

    def _connection(self) -> Connection:
        if self._process is None or not self._process.is_alive():
            fork = mp.get_context("fork")
            parent, child = fork.Pipe()
            self._process = fork.Process(target=_serve, args=(child, parent, os.getpid()), daemon=True)
            self._process.start()
            child.close()
            self._conn = parent
        assert self._conn is not None
        return self._conn

    @property
    def process(self) -> mp.process.BaseProcess | None:
        return self._process

    def begin(self) -> None:
        """The queries sent from now on are solved in a context of their own."""
        try:
            self._connection().send(("begin",))
        except OSError:  # the worker died since its last answer: the next one starts afresh
            self._kill()

    def ask(self, job: tuple[Any, ...], timeout_s: float) -> Reply:
        """The worker's reply to one ("solve", ...) job; unknown if it overran and was killed,
        error if it died (never unsat). A worker forked anew has a fresh context, as a new spec."""
        conn = self._connection()
        try:
            conn.send(job)
            if not conn.poll(timeout_s + GRACE_S):
                self._kill()
                return ("unknown", "z3", (), f"timeout after {timeout_s:g} s (query killed)")
            return conn.recv()
        except (EOFError, OSError) as exc:  # the worker died (crash, out of memory): not an answer
            self._kill()
            return ("error", "z3", (), f"the solver worker died: {exc!r}")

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
