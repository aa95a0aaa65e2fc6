"""z3 and cvc5 on SMT-LIB2 text, each in its own killable worker process, for the re-checker.

Both solvers sometimes overrun their own time limits on nonlinear queries (z3's nlsat, cvc5's
coverings), so each runs in a forked worker that is killed when the limit passes: a killed
query is `unknown`, never a pass. cvc5 runs two strategies at the same time, each killable.

A sat answer comes with the model's values as exact rationals where the solver gives them
(None for irrational algebraic values), so the re-checker can evaluate the formula itself.

This module imports nothing from cips_verify.
"""

from __future__ import annotations

import multiprocessing as mp
import time
from dataclasses import dataclass
from fractions import Fraction
from collections.abc import Callable
from multiprocessing.connection import Connection, wait
from multiprocessing.process import BaseProcess
from typing import Any

GRACE_S = 1.0  # time a worker may take beyond the solver's own limit before it is killed


@dataclass(frozen=True, slots=True)
class SolverAnswer:
    """One solver's answer to one SMT-LIB2 query, with its model when sat (a re-checker's raw
    material, not an obligation's `Verdict`)."""

    solver: str
    status: str  # sat | unsat | unknown | error
    model: tuple[tuple[str, Fraction | None], ...] = ()
    reason: str = ""


def _z3(text: str, timeout_ms: int) -> SolverAnswer:
    """qfnra-nlsat first (fast on small nonlinear queries), then the default solver."""
    import z3

    ctx = z3.Context()
    assertions = z3.parse_smt2_string(text, ctx=ctx)
    start, reason = time.monotonic(), "timeout"
    makers: tuple[Callable[[], Any], ...] = (lambda: z3.Tactic("qfnra-nlsat", ctx).solver(), lambda: z3.Solver(ctx=ctx))
    for make in makers:
        left = timeout_ms - int((time.monotonic() - start) * 1000)
        if left <= 0:
            break
        solver = make()
        solver.set("timeout", left)
        solver.add(assertions)
        answer = solver.check()
        if answer == z3.unsat:
            return SolverAnswer("z3", "unsat")
        if answer == z3.sat:
            model = solver.model()
            values = []
            for decl in model.decls():
                value = model[decl]
                exact = Fraction(value.numerator_as_long(), value.denominator_as_long()) if z3.is_rational_value(value) else None
                values.append((decl.name(), exact))
            return SolverAnswer("z3", "sat", tuple(sorted(values, key=lambda kv: kv[0])))
        reason = solver.reason_unknown()
    return SolverAnswer("z3", "unknown", reason=reason)


def _cvc5(text: str, timeout_ms: int, options: tuple[tuple[str, str], ...] = ()) -> SolverAnswer:
    import cvc5

    tm = cvc5.TermManager()
    solver = cvc5.Solver(tm)
    solver.setOption("produce-models", "true")
    solver.setOption("tlimit-per", str(timeout_ms))
    for key, value in options:
        solver.setOption(key, value)
    solver.setLogic("QF_NRA")
    symbols = cvc5.SymbolManager(tm)
    parser = cvc5.InputParser(solver, symbols)
    parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, text, "certificate")
    while not (command := parser.nextCommand()).isNull():
        if command.getCommandName() not in ("check-sat", "set-logic"):
            command.invoke(solver, symbols)
    answer = solver.checkSat()
    if answer.isUnsat():
        return SolverAnswer("cvc5", "unsat")
    if answer.isSat():
        values = []
        for term in symbols.getDeclaredTerms():
            value = solver.getValue(term)
            values.append((str(term), Fraction(value.getRealValue()) if value.isRealValue() else None))
        return SolverAnswer("cvc5", "sat", tuple(sorted(values, key=lambda kv: kv[0])))
    return SolverAnswer("cvc5", "unknown", reason=str(answer.getUnknownExplanation()))


def _cvc5_coverings(text: str, timeout_ms: int) -> SolverAnswer:
    """Cylindrical algebraic coverings alone: they decide some nonlinear queries on which the
    default (coverings after incremental linearisation) runs past any limit, and the other way
    round. Both ignore their time limits on such queries, hence one killable worker each."""
    return _cvc5(text, timeout_ms, (("nl-ext", "none"), ("nl-cov", "true")))


_RUN = {"z3": _z3, "cvc5": _cvc5, "cvc5-coverings": _cvc5_coverings}
STRATEGIES = {"z3": ("z3",), "cvc5": ("cvc5", "cvc5-coverings")}  # a solver's answer: its first decided strategy


def _serve(conn: Connection, strategy: str) -> None:
    while True:
        try:
            job = conn.recv()
        except EOFError:
            return
        if job is None:
            return
        try:
            conn.send(_RUN[strategy](*job))
        except Exception as exc:  # noqa: BLE001 - any solver failure is an answer: error, never a pass
            conn.send(SolverAnswer(strategy.split("-")[0], "error", reason=f"{type(exc).__name__}: {exc}"))


class _Worker:
    def __init__(self, strategy: str) -> None:
        self.strategy = strategy
        self._process: BaseProcess | None = None
        self.conn: Connection | None = None

    def start(self, text: str, timeout_s: float) -> None:
        if self._process is None or not self._process.is_alive() or self.conn is None:  # both are None or neither
            parent, child = mp.get_context("fork").Pipe()
            self._process = mp.get_context("fork").Process(target=_serve, args=(child, self.strategy), daemon=True)
            self._process.start()
            self.conn = parent
        self.conn.send((text, max(1, int(timeout_s * 1000))))

    def close(self, kill: bool = False) -> None:
        if self._process is not None:
            if not kill and self._process.is_alive() and self.conn is not None:
                self.conn.send(None)
                self._process.join(timeout=1)
            self._process.kill()
            self._process.join()
        self._process = self.conn = None


def _first_decided(solver: str, workers: list[_Worker], deadline: float) -> SolverAnswer:
    """The first sat/unsat among a solver's strategies; the others are killed (their late
    answers would otherwise be read as the next query's)."""
    pending, answers = list(workers), list[SolverAnswer]()
    while pending and (left := deadline - time.monotonic()) > 0:
        ready = wait([w.conn for w in pending if w.conn is not None], timeout=left)  # each started: its pipe
        for worker, conn in [(w, w.conn) for c in ready for w in pending if w.conn is c and w.conn is not None]:
            pending.remove(worker)
            answers.append(conn.recv())
        if any(a.status in ("sat", "unsat") for a in answers):
            break
    for worker in pending:
        worker.close(kill=True)
    decided = [a for a in answers if a.status in ("sat", "unsat")]
    if decided:
        return decided[0]
    reasons = [a.reason for a in answers if a.reason] + (["timeout (killed)"] if pending else [])
    errors = answers and not pending and all(a.status == "error" for a in answers)
    return SolverAnswer(solver, "error" if errors else "unknown", reason="; ".join(reasons))


class Pair:
    """z3 and cvc5, asked the same question."""

    def __init__(self) -> None:
        self.workers = {solver: [_Worker(s) for s in strategies] for solver, strategies in STRATEGIES.items()}

    def solve(self, text: str, timeout_s: float) -> tuple[SolverAnswer, ...]:
        """One solver after the other (z3 is fast; cvc5's two strategies share the cores)."""
        answers = []
        for solver, group in self.workers.items():
            for worker in group:
                worker.start(text, timeout_s)
            answers.append(_first_decided(solver, group, time.monotonic() + timeout_s + GRACE_S))
        return tuple(answers)

    def close(self) -> None:
        for group in self.workers.values():
            for worker in group:
                worker.close()
