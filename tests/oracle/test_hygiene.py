"""Hygiene: a coordinate's name can never become one of the checker's own names.

The property: a spec whose coordinates are named like an internal symbol of cips_verify (each
name the code declares, listed in INTERNAL below) or an SMT-LIB word gets the same verdicts,
quantities and robust region as the same spec with neutral names. `test_every_internal_name_is_listed`
reads cips_verify's source (without importing it) and fails when a new internal symbol appears
that INTERNAL does not list, so the property keeps covering every name.
"""

from __future__ import annotations

import ast
import re
from dataclasses import replace
from fractions import Fraction as F
from pathlib import Path

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from . import tool
from .exact import parse
from .specs import Entry, Half, Norm, OSpec, text
from .strategies import halfspace_specs

PACKAGE = Path(__file__).resolve().parents[2] / "cips_verify"
# Internal names as declared in cips_verify (sympy.Symbol/symbols, z3.Real/Int/Bool), by the form
# they take: "{c}" is a coordinate's name, "{i}" an index. theorems/ is left out: its z3 proofs
# never meet a spec's names. sqrt!{i} cannot be spelled in a spec ('!' is refused), and s, h are
# reserved words of the spec grammar (refused with a message), so neither is drawn below.
INTERNAL = {
    "r",
    "u",
    "t",
    "a",
    "b",
    "s1",
    "s2",
    "delta",
    "lam",
    "x_sign",
    "s",
    "h",
    "u_{c}",
    "sqrt!{i}",
    "nu{i}",
    "y{i}",
    "w{i}",
    "x{i}",
    "u{i}",
    "v{i}",
}
UNREACHABLE = {"s", "h", "sqrt!{i}"}
SMT_WORDS = [
    "and",
    "or",
    "not",
    "let",
    "forall",
    "exists",
    "ite",
    "distinct",
    "as",
    "true",
    "false",
    "par",
    "xor",
    "match",
    "assert",
    "Real",
    "Int",
    "Bool",
]
NEUTRAL = ("p", "q", "v")


def declared_names() -> set[str]:
    """The names cips_verify gives sympy or z3 symbols, as forms ("u_{c}", "y{i}")."""
    found: set[str] = set()
    for path in PACKAGE.rglob("*.py"):
        if "theorems" in path.parts:
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if not (isinstance(node, ast.Call) and node.args):
                continue
            func = node.func.attr if isinstance(node.func, ast.Attribute) else getattr(node.func, "id", "")
            if func not in ("Symbol", "symbols", "Dummy", "Real", "Int", "Bool", "Const", "Reals", "Ints"):
                continue
            arg = node.args[0]
            if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                found.update(arg.value.replace(",", " ").split())
            elif isinstance(arg, ast.JoinedStr):
                form = "".join(v.value if isinstance(v, ast.Constant) else "{}" for v in arg.values)
                form = re.sub(r"0:\{\}$", "{i}", form)  # symbols("y0:{n}") -> y0, y1, ...
                found.add(form.replace("{}", "{c}" if form.startswith("u_") else "{i}"))
    return found


def test_every_internal_name_is_listed() -> None:
    unlisted = declared_names() - INTERNAL
    assert not unlisted, f"new internal symbol names {sorted(unlisted)}: add them to INTERNAL so the hygiene property draws them"


def concrete(form: str, others: tuple[str, ...]) -> list[str]:
    if form in UNREACHABLE:
        return []
    if "{c}" in form:
        return [form.replace("{c}", c) for c in others]
    return [form.replace("{i}", str(i)) for i in (0, 1)] if "{i}" in form else [form]


@st.composite
def named(draw) -> tuple[OSpec, OSpec]:
    """(the spec with neutral names, the same spec with names an internal symbol could capture)."""
    spec = draw(halfspace_specs())
    pool = sorted({name for form in INTERNAL for name in concrete(form, ("p", "q", "x"))} | set(SMT_WORDS))
    names = list(draw(st.lists(st.sampled_from(pool), min_size=spec.n, max_size=spec.n, unique=True)))
    if spec.n > 1 and draw(st.booleans()):  # the name capture: coordinates [x, u_x]
        names[1] = f"u_{names[0]}"
    return spec.renamed(NEUTRAL[: spec.n]), spec.renamed(tuple(names))


def observed(spec: OSpec, backend) -> dict:
    """What a user reads, with the coordinates' names replaced by positions."""
    result = tool.run(text(spec), backend, spec.coords)
    if result.raw is None:
        return {"invalid": result.invalid is not None, "crash": result.crash}
    q = result.raw["quantities"]
    out = {
        "verdicts": result.verdicts,
        "quantities": {k: v["exact"] for k, v in q.items() if isinstance(v, dict) and "exact" in v},
    }
    region = q.get("robust_region", {}).get("constraints", [])
    positions = {name: sympy.Symbol(f"pos{i}", real=True) for i, name in enumerate(spec.coords)}
    renamed = []
    for c in region:
        body = c["exact"].removesuffix(">= 0")
        for i, name in enumerate(spec.coords):  # longest names first would not matter: they are whole words
            body = re.sub(rf"(?<![A-Za-z0-9_!]){re.escape(name)}(?![A-Za-z0-9_])", f"pos{i}", body)
        renamed.append(sympy.expand(parse(body, {str(s): s for s in positions.values()})))
    out["robust_region"] = sorted(map(sympy.srepr, renamed))
    return out


@pytest.mark.slow
@settings(max_examples=25)
@given(pair=named())
def test_names_never_change_verdicts_or_quantities(pair: tuple[OSpec, OSpec], backend) -> None:
    neutral, captured = pair
    assert observed(captured, backend) == observed(neutral, backend), text(captured)


def issue_example(second: str) -> OSpec:
    """Name hygiene: A = {x >= 3, second >= 0}, L 8.5, dt 0.3, L_reg 0.1, reset (20, 20)."""
    e = (F(1), F(0)), (F(0), F(1))
    return OSpec(
        ("x", second),
        Norm("euclidean"),
        (Entry(Half(e[0], F(-3))), Entry(Half(e[1], F(0)))),
        F(17, 2),
        F(3, 10),
        F(1, 10),
        "on_completion",
        (F(20), F(20)),
        claim_region=(Half(e[0], F(-111, 20)), Half(e[1], F(-17, 5))),
    )


@pytest.mark.slow
@pytest.mark.parametrize("second", ["v_x", "u_x"])
def test_issue_example_claim_is_refuted_whatever_the_name(second: str, backend) -> None:
    """x >= 5.55 is unsound (the sound face is 6.4: correction E1), whatever the second axis is called."""
    result = tool.run(text(issue_example(second)), backend, ("x", second))
    assert result.verdicts["claims.robust_region"] == ["refuted"]
    assert observed(issue_example(second), backend) == observed(replace(issue_example(second), coords=("x", "v_x")), backend)
