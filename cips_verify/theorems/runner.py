"""Deciding theorems with z3: verdict, time, and the counterexample as exact text.

unsat is "proved", sat is "refuted"; unknown (including a timeout) and any exception are reported
as such and never count as the expected answer (only a proof counts). For a sat answer the model is
evaluated on every assertion once more: a model that does not satisfy its own formula is an error.

Many theorems are decided in `GROUPS` forked processes (the suite's solving, not its
start-up, is most of `prove`), theorem k in group k mod GROUPS, each group in registry order in a
process of its own. The groups are fixed, not one per core, so each theorem is decided after the
same ones on every machine. (A model can depend on what its z3 context saw before, down to the
ids z3 reuses; no verdict does, and every counterexample is checked on its own formula.)
"""

from __future__ import annotations

import multiprocessing as mp
import time
from collections.abc import Sequence
from fractions import Fraction
from multiprocessing.connection import Connection

import z3

from .base import Theorem, TheoremResult, Verdict

GROUPS = 2  # the processes `run_many` decides theorems in: the cores of the machine this runs on
GRACE_S = 1.0  # how long past its limit a theorem's process may take before it is killed


def value_text(v: z3.ExprRef) -> str:
    """An exact, solver-independent rendering of a model value: `111/20`, `-3`, `true`."""
    if z3.is_int_value(v):
        return str(v.as_long())
    if z3.is_rational_value(v):
        return str(Fraction(v.numerator_as_long(), v.denominator_as_long()))
    if z3.is_algebraic_value(v):
        return v.sexpr()  # (root-obj p k): exact, the k-th real root of the polynomial p
    if z3.is_true(v):
        return "true"
    if z3.is_false(v):
        return "false"
    return str(v)


def _uninterpreted_apps(assertions: list[z3.BoolRef]) -> list[z3.ExprRef]:
    """Constants and applications of uninterpreted functions, in order of first occurrence.

    Terms under a quantifier that mention its bound variables are skipped (they have no value).
    The walk reads z3's own terms through its C API and wraps only the terms it returns: a
    Python wrapper per subterm was most of a refuted theorem's time (for speed).
    """
    if not assertions:
        return []
    ctx = assertions[0].ctx
    ref = ctx.ref()
    mentions_bound: dict[int, bool] = {}  # per shared subterm, walked once (the formula is a DAG)
    found: list[z3.ExprRef] = []

    def walk(a) -> bool:  # noqa: ANN001 - a raw Z3_ast; True if it mentions a bound variable
        key = z3.Z3_get_ast_id(ref, a)
        if key in mentions_bound:
            return mentions_bound[key]
        kind = z3.Z3_get_ast_kind(ref, a)
        if kind == z3.Z3_QUANTIFIER_AST:
            walk(z3.Z3_get_quantifier_body(ref, a))
            bound = True
        elif kind == z3.Z3_VAR_AST:
            bound = True
        elif kind in (z3.Z3_APP_AST, z3.Z3_NUMERAL_AST):
            app = z3.Z3_to_app(ref, a)
            bound = False
            for i in range(z3.Z3_get_app_num_args(ref, app)):
                bound = walk(z3.Z3_get_app_arg(ref, app, i)) or bound
            decl = z3.Z3_get_app_decl(ref, app)
            if z3.Z3_get_decl_kind(ref, decl) == z3.Z3_OP_UNINTERPRETED and not bound:
                found.append(z3.ExprRef(a, ctx))
        else:
            bound = False
        mentions_bound[key] = bound
        return bound

    for assertion in assertions:
        walk(assertion.as_ast())
    return found


def extract_model(model: z3.ModelRef, assertions: list[z3.BoolRef]) -> dict[str, str]:
    """Every constant and uninterpreted application of the formula, with its exact model value.

    Keys are `name` for constants and `f(v1, v2)` for applications, the arguments evaluated in
    the model, e.g. `{"c(3/10)": "111/20"}`.
    """
    out: dict[str, str] = {}  # model.eval is z3's evaluation of a term in a model, not Python's eval
    for term in _uninterpreted_apps(assertions):
        decl = term.decl()
        if decl.arity() == 0:
            key = decl.name()
        else:
            args = ", ".join(
                value_text(model.eval(arg, model_completion=True))
                for arg in term.children()  # z3 model.eval
            )
            key = f"{decl.name()}({args})"
        out.setdefault(key, value_text(model.eval(term, model_completion=True)))  # z3, not Python eval
    return out


def _model_check(model: z3.ModelRef, assertions: list[z3.BoolRef]) -> str | None:
    """None if every assertion is true in the model; else a description of the first failure."""
    unchecked = 0
    for a in assertions:
        v = model.eval(a, model_completion=True)  # z3's model evaluation, not Python's eval
        if z3.is_false(v):
            return f"model does not satisfy: {a}"
        if not z3.is_true(v):
            unchecked += 1
    return f"{unchecked} assertion(s) not evaluable in the model" if unchecked else None


def run_theorem(t: Theorem, timeout_s: float = 10.0) -> TheoremResult:
    """Decide the negation of `t` with z3 and report the verdict."""
    start = time.perf_counter()
    counterexample: dict[str, str] | None = None
    verdict: Verdict
    try:
        assertions = t.build()
        solver = z3.Solver()
        solver.set("timeout", max(1, int(timeout_s * 1000)))
        solver.add(*assertions)
        answer = solver.check()
        if answer == z3.unsat:
            verdict, detail = "proved", "unsat: no counterexample exists"
        elif answer == z3.sat:
            model = solver.model()
            counterexample = extract_model(model, assertions)
            problem = _model_check(model, assertions)
            if problem is not None and problem.startswith("model does not satisfy"):
                verdict, detail = "error", problem
            else:
                verdict = "refuted"
                detail = "sat: the model is a counterexample" + (f" ({problem})" if problem else "")
        else:
            verdict, detail = "unknown", f"unknown: {solver.reason_unknown()}"
    except Exception as exc:  # noqa: BLE001 - a failing build or solver is an "error" verdict, never a pass
        verdict, detail = "error", f"{type(exc).__name__}: {exc}"
    seconds = time.perf_counter() - start
    if verdict in ("proved", "refuted") and seconds > timeout_s:
        verdict, detail = "unknown", f"answered after the {timeout_s:g} s limit ({seconds:.2f} s)"
    return TheoremResult(
        id=t.id,
        paper=t.paper,
        form=t.form,
        expected=t.expect,
        verdict=verdict,
        seconds=seconds,
        counterexample=counterexample,
        detail=detail,
    )


def _group(conn: Connection, theorems: Sequence[Theorem], timeout_s: float) -> None:
    for t in theorems:
        conn.send(run_theorem(t, timeout_s))
    conn.close()


def _undecided(t: Theorem, verdict: Verdict, why: str) -> TheoremResult:
    return TheoremResult(
        id=t.id, paper=t.paper, form=t.form, expected=t.expect, verdict=verdict, seconds=0.0, counterexample=None, detail=why
    )


def _start(theorems: Sequence[Theorem], timeout_s: float) -> tuple[Connection, mp.process.BaseProcess]:
    fork = mp.get_context("fork")
    parent, child = fork.Pipe(duplex=False)
    process = fork.Process(target=_group, args=(child, theorems, timeout_s), daemon=True)
    process.start()
    child.close()
    return parent, process


def _collect(
    group: Sequence[Theorem], timeout_s: float, conn: Connection, process: mp.process.BaseProcess
) -> dict[str, TheoremResult]:
    """Each theorem's result as the group's process sends it. One that outlasts its limit (z3
    does not always keep its own on nonlinear queries) is killed and reported unknown, one whose
    process dies an error, and the rest of the group goes on in a process forked anew."""
    out: dict[str, TheoremResult] = {}
    for k, t in enumerate(group):
        try:
            if conn.poll(timeout_s + GRACE_S):
                out[t.id] = conn.recv()
                continue
            died = False
        except EOFError:  # the process died (crash, out of memory): no verdict, never a pass
            died = True
        process.kill()
        process.join()  # so that a dead process's exit code is known
        conn.close()
        out[t.id] = (
            _undecided(t, "error", f"the process deciding it died (exit code {process.exitcode})")
            if died
            else _undecided(t, "unknown", f"no answer within the {timeout_s:g} s limit (its process was killed)")
        )
        conn, process = _start(group[k + 1 :], timeout_s)
    process.join()
    conn.close()
    return out


def run_many(theorems: Sequence[Theorem], timeout_s: float = 10.0) -> list[TheoremResult]:
    """Every theorem's result, in the given order, decided in `GROUPS` processes at once."""
    if len(theorems) < 2:
        return [run_theorem(t, timeout_s) for t in theorems]
    groups = [list(theorems[k::GROUPS]) for k in range(GROUPS)]
    started = [_start(group, timeout_s) for group in groups]
    decided: dict[str, TheoremResult] = {}
    for group, (conn, process) in zip(groups, started):
        decided.update(_collect(group, timeout_s, conn, process))
    return [decided[t.id] for t in theorems]
