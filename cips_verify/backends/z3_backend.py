"""The z3 backend: a query as SMT-LIB2 text, solved in a killable worker (backends/z3_worker.py).

`unknown` (a timeout, a killed or dead worker) and `error` (a formula z3 cannot take) are
answers like any other and never a pass; only the worker's unsat proves.
"""

from __future__ import annotations

import time

from ..foundation.errors import SolverError
from ..foundation.names import smt_name
from .base import Answer, Query
from .z3_translate import is_nonlinear, smt2
from .z3_worker import GRACE_S, Worker

__all__ = ["GRACE_S", "Z3Backend", "to_smt2"]


def to_smt2(query: Query) -> str:
    """The query as SMT-LIB2 benchmark text: the exact formula sent to the solver, the same
    text for the same formula whatever was built before it (certificates embed it)."""
    return smt2(query.formula, query.variables)


class Z3Backend:
    """Solve `Query`s with z3 in a killable worker process; `worker` is one forked earlier (the
    command line forks it before importing sympy, so that z3 loads meanwhile)."""

    name = "z3"

    def __init__(self, worker: Worker | None = None) -> None:
        self._worker = worker if worker is not None else Worker()

    def begin(self) -> None:
        self._worker.begin()

    def solve(self, query: Query, timeout_s: float) -> Answer:
        try:
            text = to_smt2(query)
        except SolverError as exc:  # a formula z3 cannot take is an error answer, never a pass
            return Answer("error", 0.0, "", "z3", (), str(exc))
        nonlinear = query.nonlinear_hint if query.nonlinear_hint is not None else is_nonlinear(query.formula)
        names = tuple(smt_name(v) for v in query.variables)
        start = time.monotonic()
        reply = self._worker.ask(("solve", text, max(1, int(timeout_s * 1000)), nonlinear, names), timeout_s)
        status, engine, model, reason = reply
        return Answer(status, time.monotonic() - start, text, engine, model, reason)

    def close(self) -> None:
        self._worker.close()
