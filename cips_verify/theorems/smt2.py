"""SMT-LIB2 files for the theorems, so any SMT-LIB2 solver can re-check them.

Each file is: a comment header (id, paper result, erratum, form, scope, expected answer, the note),
`(set-logic ...)`, the declarations and assertions of the negated statement, `(check-sat)`, and a
closing comment with the expected answer. The text is generated from a solver that has never been
checked, so it carries no model.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import z3

from .base import Theorem

_KNOWN_LOGICS = frozenset(
    {
        "QF_UF",
        "QF_LIA",
        "QF_LRA",
        "QF_NIA",
        "QF_NRA",
        "QF_LIRA",
        "QF_NIRA",
        "QF_UFLIA",
        "QF_UFLRA",
        "QF_UFNIA",
        "QF_UFNRA",
        "LIA",
        "LRA",
        "NIA",
        "NRA",
        "UFLIA",
        "UFLRA",
        "UFNIA",
    }
)


def detect_logic(assertions: list[z3.BoolRef]) -> str:
    """The smallest standard SMT-LIB logic of the formula, or ALL when none fits."""
    quantified = uf = ints = reals = nonlinear = False
    seen: set[int] = set()
    stack: list[z3.ExprRef] = list(assertions)
    while stack:
        e = stack.pop()
        if e.get_id() in seen:
            continue
        seen.add(e.get_id())
        if z3.is_quantifier(e):
            quantified = True
            stack.append(e.body())
            continue
        if not z3.is_app(e) and not z3.is_var(e):
            continue
        sort = e.sort()
        if sort.kind() == z3.Z3_INT_SORT:
            ints = True
        elif sort.kind() == z3.Z3_REAL_SORT:
            reals = True
        elif sort.kind() == z3.Z3_UNINTERPRETED_SORT:
            uf = True
        if z3.is_var(e):
            continue
        kind = e.decl().kind()
        if kind == z3.Z3_OP_UNINTERPRETED and e.decl().arity() > 0:
            uf = True
        args = e.children()
        if kind == z3.Z3_OP_MUL and sum(not _is_numeral(a) for a in args) >= 2:
            nonlinear = True
        if kind in (z3.Z3_OP_DIV, z3.Z3_OP_IDIV, z3.Z3_OP_MOD) and not _is_numeral(args[1]):
            nonlinear = True
        if kind == z3.Z3_OP_POWER:
            nonlinear = True
        for a in args:
            if a.sort().kind() == z3.Z3_INT_SORT:
                ints = True
            stack.append(a)
    arith = ""
    if ints or reals:
        arith = ("N" if nonlinear else "L") + ("IRA" if ints and reals else "IA" if ints else "RA")
    name = ("" if quantified else "QF_") + ("UF" if uf else "") + arith
    if name == "QF_":
        name = "QF_UF"
    return name if name in _KNOWN_LOGICS else "ALL"


def _is_numeral(e: z3.ExprRef) -> bool:
    if z3.is_int_value(e) or z3.is_rational_value(e):
        return True
    if z3.is_app(e) and e.decl().kind() in (z3.Z3_OP_TO_REAL, z3.Z3_OP_UMINUS):
        return _is_numeral(e.children()[0])
    return False


def _comment(text: str) -> list[str]:
    return [f"; {line}".rstrip() for line in text.rstrip().splitlines()]


def _declarations(assertions: list[z3.BoolRef]) -> list[str]:
    solver = z3.Solver()
    solver.add(*assertions)
    lines = solver.sexpr().splitlines()
    return [line for line in lines if line.startswith(("(declare-sort", "(declare-fun"))]


def _asserts(title: str, parts: tuple[z3.BoolRef, ...] | list[z3.BoolRef]) -> list[str]:
    if not parts:
        return []
    return [f"; {title}", *[f"(assert {p.sexpr()})" for p in parts]]


def smt2_text(t: Theorem) -> str:
    """The SMT-LIB2 text of theorem `t` (deterministic for a given z3 version)."""
    assertions = t.build()
    logic = t.logic or detect_logic(assertions)
    answer = "unsat" if t.expect == "proved" else "sat"
    meaning = (
        "unsat: the statement is proved (its negation has no model)"
        if t.expect == "proved"
        else "sat: the statement is refuted (the model is a counterexample)"
    )
    if t.query is not None:
        q = t.query()
        body = [
            *_asserts("hypotheses (universal ones instantiated at the terms the proof uses)", q.hypotheses),
            *_asserts("negated conclusion", [q.goal]),
            *_asserts("witness selection (only shrinks the model set: the correction's counterexample)", q.witness),
        ]
    else:
        body = _asserts("assertions", assertions)
    lines = [
        f"; cips-verify theorem {t.id}",
        f"; paper: {t.paper}; erratum: {t.erratum or 'none'}; form: {t.form}",
        f"; scope: {t.scope}",
        f"; expected: {meaning}",
        ";",
        *_comment(t.note),
        f"(set-logic {logic})",
        *_declarations(assertions),
        *body,
        "(check-sat)",
        f"; expected answer: {answer}",
    ]
    return "\n".join(lines) + "\n"


def write_smt2_files(theorems: Iterable[Theorem], directory: str | Path) -> list[Path]:
    """Write `<id>.smt2` for each theorem into `directory` (created if missing)."""
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    for t in theorems:
        path = out / f"{t.id}.smt2"
        path.write_text(smt2_text(t), encoding="utf-8")
        written.append(path)
    return written
