"""Plan -> C99 text: one header with inline definitions, one .c file with their external ones.

C99 `inline` (6.7.4) lets a caller that includes the header inline the membership test into
its sampling loop (the speed of a hand-written `d >= 6.4`), while `<name>.c` holds the one
external definition of each function for callers that do not inline and for `size`. The
printer decides nothing: every number comes from the plan, so what is printed is what was
proved. No heap, no recursion, no libm, no loops; the tests and the step evaluate everything and
combine the answers without branching, so each takes the same time on every input.
"""

from __future__ import annotations

import textwrap
from fractions import Fraction

import sympy

from ..numbers import approx, show
from .constants import Constant
from .floats import DOUBLE, hex_literal, round_to
from .membership import Conjunct, Membership
from .plan import Plan
from .tree import Input, Literal, Node, Op, Shifted, shifts

WIDTH = 100


def _comment(text: str, indent: str = "") -> str:
    lines = textwrap.wrap(text, WIDTH - len(indent) - 3, break_on_hyphens=False)
    if len(lines) == 1 and len(lines[0]) <= WIDTH - len(indent) - 6:
        return f"{indent}/* {lines[0]} */"
    body = "\n".join(f"{indent} * {line}" for line in lines)
    return f"{indent}/*\n{body}\n{indent} */"


def _number(value: Fraction, plan: Plan) -> str:
    """An integer-valued literal as '3.0' (exact in C), anything else as its hex literal."""
    if value.denominator == 1 and abs(value) < 2**plan.fmt.precision:
        return f"{value.numerator}.0{plan.fmt.suffix}"
    return hex_literal(value, plan.fmt)


def _upper(q: Fraction) -> str:
    """A bound for a comment: the double just above it, in hex."""
    return hex_literal(round_to(q, DOUBLE, "up"), DOUBLE)


def _approx(q: Fraction) -> str:
    return approx(sympy.Rational(q.numerator, q.denominator), 7)


def _local(node: Shifted, k: int, plan: Plan) -> str:
    """The local holding x_i - z_i for conjunct k (two conjuncts may centre x_i differently)."""
    return f"{plan.names.locals[node.index]}{k}"


def expression(node: Node, plan: Plan, top: bool = True, k: int = 0) -> str:
    """The C expression of conjunct k's tree, parenthesised so C evaluates it in tree order."""
    if isinstance(node, Input):
        return plan.names.parameters[node.index]
    if isinstance(node, Shifted):
        return _local(node, k, plan)
    if isinstance(node, Literal):
        return _number(node.value, plan)
    text = f"{expression(node.left, plan, False, k)} {node.op} {expression(node.right, plan, False, k)}"
    return text if top else f"({text})"


# per test: the word in its threshold macros, and the set it decides
TESTS = {"space": ("SPACE", "the certificate space (space.domain)"), "admissible": ("ADMISSIBLE", "A"),
         "robust_region": ("ROBUST", "the robust region A (-) w(dt + L_reg)")}


def threshold_macro(m: Membership, k: int, plan: Plan) -> str:
    return plan.names.constant(f"{TESTS[m.name][0]}_{k}")


def _box_text(box, plan: Plan, variables) -> str:
    return ", ".join(f"{plan.coordinates[i]} in [{_approx(box[i].lo)}, {_approx(box[i].hi)}]" for i in variables)


def _threshold_comment(c: Conjunct, k: int, plan: Plan) -> str:
    form = c.form
    side = "up" if form.relation == ">=" else "down"
    head = f"{form.text} ({c.source.label}, {c.source.proof}):"
    if c.margin is None:
        return f"{head} compares the input itself, exactly, with tau = {show(form.threshold)} rounded {side}."
    m = c.margin
    moved = "+" if form.relation == ">=" else "-"
    where = (f"whose exact value is within {_upper(m.width)} of the boundary" if m.slab is not None
             else "(none of them is near the boundary)")
    shells = f"; {len(m.shells)} doubling shells out to the box-wide bound {_upper(m.box_error)} checked" if m.shells else ""
    return (f"{head} C computes {expression(c.tree, plan, k=k)} with |computed - exact| <= E = {_upper(m.error)} for every "
            f"input with {_box_text(m.box, plan, form.variables)} {where}{shells}. "
            f"Threshold tau {moved} E with tau = {show(form.threshold)}, rounded {side}.")


def _constant_block(c: Constant, plan: Plan) -> str:
    if c.ticks:
        literal = f"{c.value}u"
        text = f"{c.what}: {c.value} ({c.source})."
    else:
        literal = hex_literal(c.value, plan.fmt)
        text = f"{c.what} = {show(c.exact)} s, rounded down ({c.source})."
    return f"{_comment(text)}\n#define {plan.names.constant(c.name)} {literal}"


def _membership(m: Membership, plan: Plan) -> str:
    n, region = plan.names, TESTS[m.name][1]
    blocks = [_comment(f"{region}: " + ", ".join(c.form.text for c in m.conjuncts) + ".")]
    blocks += [f"{_comment(_threshold_comment(c, k, plan))}\n#define {threshold_macro(m, k, plan)} {hex_literal(c.threshold, plan.fmt)}"
               for k, c in enumerate(m.conjuncts)]
    body, terms = [], []
    for k, c in enumerate(m.conjuncts):
        bound = n.constant("INPUT_BOUND")
        for i in c.filters:
            terms += [f"({n.parameters[i]} >= -{bound})", f"({n.parameters[i]} <= {bound})"]
        for s in shifts(c.tree):
            body.append(f"    const {plan.fmt.c_type} {_local(s, k, plan)} = {n.parameters[s.index]} - "
                        f"{_number(s.center.value, plan)};")
        terms.append(f"({expression(c.tree, plan, k=k)} {c.form.relation} {threshold_macro(m, k, plan)})")
    body.append("    return " + "\n        & ".join(terms) + ";")
    signature = f"inline bool {n.prefix}_in_{m.name}({_parameters(plan)})"
    doc = _comment(f"true only if the exact point lies in {region}; false for NaN"
                   + (" and for inputs beyond the input bound" if any(c.filters for c in m.conjuncts) else "") + "."
                   + (" Every conjunct is evaluated (no branch) and the answers are and-ed: each margin assumes "
                      "the conjuncts before it held, and its answer only counts when they did." if len(terms) > 1 else ""))
    blocks.append(f"{doc}\n{signature}\n{{\n" + "\n".join(body) + "\n}")
    return "\n\n".join(blocks)


def _parameters(plan: Plan) -> str:
    return ", ".join(f"{plan.fmt.c_type} {p}" for p in plan.names.parameters)


def _has(plan: Plan, name: str) -> bool:
    return any(c.name == name for c in plan.constants)


def _engine(plan: Plan) -> str:
    n = plan.names
    args = ", ".join(n.parameters)
    engine = f"""typedef struct {{
    bool pending;  /* a request is in flight: no second request until it has taken effect */
    uint32_t wait; /* samples left until the first sample that sees it applied */
}} {n.prefix}_engine;

/* Nothing in flight: at power-up, or after a reset that was not requested. */
inline void {n.prefix}_engine_init({n.prefix}_engine *state)
{{
    state->pending = false;
    state->wait = 0u;
}}

{_comment("Alg 2 with ERRATA E2 fixed. Call once per sample, with the certificate read at this sample after "
          "every regeneration completed by now has been applied. Applies a completed regeneration first (the "
          "pending flag clears LATENCY_TICKS samples after the request), then tests the sample. Returns true when "
          "a regeneration must be requested now; never while one is pending. Branch-free (request and waiting "
          "exclude each other), so it takes the same time at every sample.")}
inline bool {n.prefix}_engine_step({n.prefix}_engine *state, {_parameters(plan)})
{{
    const bool waiting = state->pending & (state->wait > 1u);
    const bool request = !waiting & !{n.prefix}_in_robust_region({args});
    state->wait = (uint32_t)request * {n.constant("LATENCY_TICKS")} + (uint32_t)waiting * (state->wait - 1u);
    state->pending = waiting | request;
    return request;
}}"""
    if not _has(plan, "TRIGGER_TICKS"):
        return engine + "\n\n" + _comment("Open loop: tau* is infinite, so no request is ever needed after a reset.")
    schedule = f"""{_comment("Open-loop schedule (Thm 4.8): the sample at which to request the next regeneration, given "
                             "the last sample at or before the instant the previous one took effect (for a request at "
                             "sample k: k + RESET_DELAY_TICKS). Tick counts wrap modulo 2^32.")}
inline uint32_t {n.prefix}_next_request_tick(uint32_t reset_tick)
{{
    return (uint32_t)(reset_tick + {n.constant("TRIGGER_TICKS")});
}}"""
    return engine + "\n\n" + schedule


def header(plan: Plan) -> str:
    n, fmt = plan.names, plan.fmt
    guard = f"{n.macro}_H"
    ieee = "binary64" if fmt.c_type == "double" else "binary32"
    intro = _comment(
        f"{n.prefix}.h: C export of the CIPS spec '{plan.spec_name}' ({plan.spec_file}). {plan.summary} "
        f"Generated by cips-verify export after every obligation was proved ({len(plan.proved)} proved); do not edit. "
        f"C99, no heap, no recursion, no libm, constant time and memory. "
        f"Arithmetic: {fmt.c_type} (IEEE 754 {ieee}, round to nearest, each operation rounded once). Every constant is "
        f"a hex literal chosen by exact comparison with its exact value and rounded toward the safe side. A membership "
        f"test returns true only if the exact point satisfies every exact constraint: it compares an input itself "
        f"exactly, or moves the threshold by a proven bound on the rounding error of its evaluation order over the "
        f"inputs it can see (stated at each threshold; it holds with or without FMA contraction).")
    parts = [
        intro,
        f"#ifndef {guard}\n#define {guard}\n\n#include <float.h>\n#include <stdbool.h>\n#include <stdint.h>",
        f'#if !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0\n'
        f'#error "{n.prefix}.h: the rounding margins assume FLT_EVAL_METHOD == 0"\n#endif\n'
        f'#if defined(__FAST_MATH__)\n'
        f'#error "{n.prefix}.h: -ffast-math reorders the evaluation the margins were proved for"\n#endif',
        _comment("---- Timing, horizons and tick counts. Each time is a limit the firmware must not exceed "
                 "(sample at least every dt, request by the trigger time), so each is rounded down. ----"),
        *[_constant_block(c, plan) for c in plan.constants],
    ]
    if plan.filtered:
        parts.append(f"{_comment(f'Input bound: inputs a test cannot otherwise bound are checked against +-{_approx(plan.input_bound)} first (--input-bound).')}\n"
                     f"#define {n.constant('INPUT_BOUND')} {hex_literal(plan.input_bound, fmt)}")
    parts += [
        "/* ---- Membership tests ---- */",
        *[_membership(m, plan) for m in plan.tests],
        "/* ---- Runtime engine ---- */",
        _engine(plan),
        f"#endif /* {guard} */",
    ]
    return "\n\n".join(parts) + "\n"


def source(plan: Plan) -> str:
    n = plan.names
    params = _parameters(plan)
    declarations = [
        *[f"extern inline bool {n.prefix}_in_{m.name}({params});" for m in plan.tests],
        f"extern inline void {n.prefix}_engine_init({n.prefix}_engine *state);",
        f"extern inline bool {n.prefix}_engine_step({n.prefix}_engine *state, {params});",
    ]
    if _has(plan, "TRIGGER_TICKS"):
        declarations.append(f"extern inline uint32_t {n.prefix}_next_request_tick(uint32_t reset_tick);")
    intro = _comment(f"{n.prefix}.c: the external definitions of the inline functions of {n.prefix}.h (C99 6.7.4), "
                     f"for callers that do not inline them. Generated by cips-verify export; do not edit.")
    return f'{intro}\n\n#include "{n.prefix}.h"\n\n' + "\n".join(declarations) + "\n"


def files(plan: Plan) -> dict[str, str]:
    return {f"{plan.names.prefix}.h": header(plan), f"{plan.names.prefix}.c": source(plan)}
