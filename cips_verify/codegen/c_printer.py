"""Plan -> C99 text: one self-contained header of `static inline` definitions.

`static inline` (MISRA C:2012 Rule 8.10) lets a caller inline the membership test into its
sampling loop (the speed of a hand-written `d >= 6.4`), and every translation unit that
includes the header gets its own definition, so a build at -O0 links with no second file.
The printer decides nothing: every number comes from the plan, so what is printed is what was
proved. No heap, no recursion, no libm, no loops; the tests and the step evaluate everything and
combine the answers without branching, so each takes the same time on every input. The answers
are combined as the unsigned values 0u and 1u, never with a bitwise operator on a bool (MISRA
Rule 10.1) and never by `&&`/`||`, which compilers turn into branches; the generated assembly
has no conditional branch at -O1 to -O3 (tests/codegen/test_misra.py).
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable
from fractions import Fraction

import sympy

from ..foundation.numbers import approx, show
from .constants import Constant
from .floats import DOUBLE, hex_literal, round_to
from .membership import Conjunct, Membership
from .naming import Names
from .plan import Plan
from .tree import Input, Literal, Node, Shifted, shifts

WIDTH = 100


def _comment(text: str, indent: str = "") -> str:
    """A C comment of `text`; a '*/' in it (the trigger rule's floor(tau*/dt)) would end the
    comment early, so it is written '* /'."""
    lines = textwrap.wrap(text.replace("*/", "* /"), WIDTH - len(indent) - 3, break_on_hyphens=False)
    if len(lines) == 1 and len(lines[0]) <= WIDTH - len(indent) - 6:
        return f"{indent}/* {lines[0]} */"
    body = "\n".join(f"{indent} * {line}" for line in lines)
    return f"{indent}/*\n{body}\n{indent} */"


def _number(value: Fraction, plan: Plan) -> str:
    """An integer-valued literal as '3.0' (exact in C), anything else as its hex literal."""
    if value.denominator == 1 and abs(value) < 2**plan.fmt.precision:
        return f"{value.numerator}.0{plan.fmt.suffix}"
    return hex_literal(value, plan.fmt)


def upper(q: Fraction) -> str:
    """A bound for a comment: the double just above it, in hex."""
    return hex_literal(round_to(q, DOUBLE, "up"), DOUBLE)


def _approx(q: Fraction) -> str:
    return approx(sympy.Rational(q.numerator, q.denominator), 7)


def _local(node: Shifted, k: int, names: Names) -> str:
    """The local holding x_i - z_i for conjunct k (two conjuncts may centre x_i differently)."""
    return f"{names.locals[node.index]}{k}"


def expression(
    node: Node,
    plan: Plan,
    top: bool = True,
    k: int = 0,
    names: Names | None = None,
    number: Callable[[Fraction], str] | None = None,
) -> str:
    """The expression of conjunct k's tree, parenthesised so it is evaluated in tree order.

    C by default; the Rust printer passes its own names and literals (the syntax is the same).
    """
    n = names or plan.names
    if isinstance(node, Input):
        return n.parameters[node.index]
    if isinstance(node, Shifted):
        return _local(node, k, n)
    if isinstance(node, Literal):
        return number(node.value) if number else _number(node.value, plan)
    left = expression(node.left, plan, False, k, names, number)
    right = expression(node.right, plan, False, k, names, number)
    text = f"{left} {node.op} {right}"
    return text if top else f"({text})"


# per test: the word in its threshold macros, and the set it decides
TESTS = {
    "space": ("SPACE", "the certificate space (space.domain)"),
    "admissible": ("ADMISSIBLE", "A"),
    "robust_region": ("ROBUST", "the robust region A (-) w(dt + L_reg)"),
}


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
    where = (
        f"whose exact value is within {upper(m.width)} of the boundary"
        if m.slab is not None
        else "(none of them is near the boundary)"
    )
    shells = f"; {len(m.shells)} doubling shells out to the box-wide bound {upper(m.box_error)} checked" if m.shells else ""
    return (
        f"{head} C computes {expression(c.tree, plan, k=k)} with |computed - exact| <= E = {upper(m.error)} for every "
        f"input with {_box_text(m.box, plan, form.variables)} {where}{shells}. "
        f"Threshold tau {moved} E with tau = {show(form.threshold)}, rounded {side}."
    )


def _constant_block(c: Constant, plan: Plan) -> str:
    if isinstance(c.value, int):  # `c.ticks`, said so that the float branch knows its Fraction
        literal = f"{c.value}u"
        text = f"{c.what}: {c.value} ({c.source})."
    else:
        literal = hex_literal(c.value, plan.fmt)
        text = f"{c.what} = {show(c.exact)} s, rounded down ({c.source})."
    return f"{_comment(text)}\n#define {plan.names.constant(c.name)} {literal}"


def _membership(m: Membership, plan: Plan) -> str:
    n, region = plan.names, TESTS[m.name][1]
    blocks = [_comment(f"{region}: " + ", ".join(c.form.text for c in m.conjuncts) + ".")]
    blocks += [
        f"{_comment(_threshold_comment(c, k, plan))}\n#define {threshold_macro(m, k, plan)} {hex_literal(c.threshold, plan.fmt)}"
        for k, c in enumerate(m.conjuncts)
    ]
    body, terms = [], []
    for k, c in enumerate(m.conjuncts):
        bound = n.constant("INPUT_BOUND")
        for i in c.filters:
            terms += [f"({n.parameters[i]} >= -{bound})", f"({n.parameters[i]} <= {bound})"]
        for s in shifts(c.tree):
            body.append(
                f"    const {plan.fmt.c_type} {_local(s, k, n)} = {n.parameters[s.index]} - {_number(s.center.value, plan)};"
            )
        terms.append(f"({expression(c.tree, plan, k=k)} {c.form.relation} {threshold_macro(m, k, plan)})")
    body[:0] = [
        f"    (void){n.parameters[i]}; /* the set does not depend on {plan.coordinates[i]} */"
        for i in range(len(plan.coordinates))
        if i not in _read(m)
    ]
    body.append("    return " + _conjunction(terms) + ";")
    signature = f"/*@ assigns \\nothing; */\nstatic inline bool {n.prefix}_in_{m.name}({_parameters(plan)})"
    doc = _comment(
        f"true only if the exact point lies in {region}; false for NaN"
        + (" and for inputs beyond the input bound" if any(c.filters for c in m.conjuncts) else "")
        + "."
        + (
            " Every conjunct is evaluated (no branch) and the answers are and-ed: each margin assumes "
            "the conjuncts before it held, and its answer only counts when they did."
            if len(terms) > 1
            else ""
        )
    )
    blocks.append(f"{doc}\n{signature}\n{{\n" + "\n".join(body) + "\n}")
    return "\n\n".join(blocks)


def _read(m: Membership) -> set[int]:
    """The coordinates a test reads; the others are consumed with (void) (MISRA Rule 2.7)."""
    return {i for c in m.conjuncts for i in (*c.form.variables, *c.filters)}


def _conjunction(terms: list[str]) -> str:
    """One comparison as it is; several as the 0u/1u values of the comparisons, and-ed as unsigned.

    Not `&&` (a branch per conjunct) and not `&` on bools (MISRA Rule 10.1). The cast of each
    comparison to uint32_t (Advisory Rule 10.5, a recorded deviation: C99 6.5.8 defines the value
    as 1 or 0) is what keeps gcc branch-free once the test is inlined into the engine step: with
    `c ? 1u : 0u`, or a sum or a product of those, gcc -O2 branches around the remaining
    conjuncts when one is false (tests/codegen/test_misra.py checks the assembly).
    """
    if len(terms) == 1:
        return terms[0][1:-1]
    return "(" + "\n        & ".join(f"(uint32_t){t}" for t in terms) + ") == 1u"


def _parameters(plan: Plan) -> str:
    return ", ".join(f"{plan.fmt.c_type} {p}" for p in plan.names.parameters)


def _has(plan: Plan, name: str) -> bool:
    return any(c.name == name for c in plan.constants)


def _engine(plan: Plan) -> str:
    """The engine and its ACSL contracts (checked by `frama-c -wp -wp-rte`, tests/codegen/test_wp.py)."""
    n = plan.names
    latency = n.constant("LATENCY_TICKS")
    args = ", ".join(n.parameters)
    engine = f"""typedef struct {{
    bool pending;  /* a request is in flight: no second request until it has taken effect */
    uint32_t wait; /* samples left until the first sample that sees it applied */
}} {n.prefix}_engine;

/*@ predicate {n.prefix}_engine_ok({n.prefix}_engine *s) =
        \\valid(s) && s->wait <= {latency} && (s->pending == \\false ==> s->wait == 0);
*/

/* Nothing in flight: at power-up, or after a reset that was not requested. */
/*@ requires \\valid(state);
    assigns *state;
    ensures {n.prefix}_engine_ok(state) && state->pending == \\false;
*/
static inline void {n.prefix}_engine_init({n.prefix}_engine *state)
{{
    state->pending = false;
    state->wait = 0u;
}}

{
        _comment(
            "Alg 2 with correction E2 applied. Call once per sample, with the certificate read at this sample after "
            "every regeneration completed by now has been applied. Applies a completed regeneration first (the "
            "pending flag clears LATENCY_TICKS samples after the request), then tests the sample. Returns true when "
            "a regeneration must be requested now; never while one is pending. Branch-free: the flags are the "
            "values 0u and 1u, and request and waiting exclude each other, so it takes the same time at every "
            "sample (when waiting is 0u, wait - 1u may wrap; it is then multiplied by 0u)."
        )
    }
/*@ requires {n.prefix}_engine_ok(state);
    assigns *state;
    ensures {n.prefix}_engine_ok(state);
    ensures \\result == \\true ==> state->pending == \\true && state->wait == {latency};
    ensures \\old(state->pending) == \\true && \\old(state->wait) > 1 ==>
        \\result == \\false && state->pending == \\true && state->wait == \\old(state->wait) - 1;
*/
static inline bool {n.prefix}_engine_step({n.prefix}_engine *state, {_parameters(plan)})
{{
    const uint32_t inside = {n.prefix}_in_robust_region({args}) ? 1u : 0u;
    const uint32_t waiting = (state->pending ? 1u : 0u) & ((state->wait > 1u) ? 1u : 0u);
    const uint32_t request = (waiting | inside) ^ 1u;
    state->wait = (request * {n.constant("LATENCY_TICKS")}) + (waiting * (state->wait - 1u));
    state->pending = (waiting | request) == 1u;
    return request == 1u;
}}"""
    if not _has(plan, "TRIGGER_TICKS"):
        return engine + "\n\n" + _comment("Open loop: tau* is infinite, so no request is ever needed after a reset.")
    schedule = f"""{
        _comment(
            "Open-loop schedule (Thm 4.8): the sample at which to request the next regeneration, given "
            "the last sample at or before the instant the previous one took effect (for a request at "
            "sample k: k + RESET_DELAY_TICKS). Tick counts wrap modulo 2^32."
        )
    }
/*@ assigns \\nothing;
    ensures \\result == (uint32_t)(reset_tick + {n.constant("TRIGGER_TICKS")});
*/
static inline uint32_t {n.prefix}_next_request_tick(uint32_t reset_tick)
{{
    return reset_tick + {n.constant("TRIGGER_TICKS")};
}}"""
    return engine + "\n\n" + schedule


def header(plan: Plan) -> str:
    n, fmt = plan.names, plan.fmt
    guard = f"{n.macro}_H"
    ieee = "binary64" if fmt.c_type == "double" else "binary32"
    intro = _comment(
        f"{n.prefix}.h: C export of the CIPS spec '{plan.spec_name}' ({plan.spec_file}). {plan.summary} "
        f"Generated by cips-verify export after every obligation was proved ({len(plan.proved)} proved); do not edit. "
        f"C99, one self-contained header (static inline: include it, nothing else to build or link), MISRA C:2012 "
        f"with the deviations listed in the README, no heap, no recursion, no libm, constant time and memory. "
        f"Arithmetic: {fmt.c_type} (IEEE 754 {ieee}, round to nearest, each operation rounded once). Every constant is "
        f"a hex literal chosen by exact comparison with its exact value and rounded toward the safe side. A membership "
        f"test returns true only if the exact point satisfies every exact constraint: it compares an input itself "
        f"exactly, or moves the threshold by a proven bound on the rounding error of its evaluation order over the "
        f"inputs it can see (stated at each threshold; it holds with or without FMA contraction)."
    )
    parts = [
        intro,
        f"#ifndef {guard}\n#define {guard}\n\n#include <float.h>\n#include <stdbool.h>\n#include <stdint.h>",
        f"#if !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0\n"
        f'#error "{n.prefix}.h: the rounding margins assume FLT_EVAL_METHOD == 0"\n#endif\n'
        f"#if defined(__FAST_MATH__)\n"
        f'#error "{n.prefix}.h: -ffast-math reorders the evaluation the margins were proved for"\n#endif',
        _comment(
            "---- Timing, horizons and tick counts. Each time is a limit the firmware must not exceed "
            "(sample at least every dt, request by the trigger time), so each is rounded down. ----"
        ),
        *[_constant_block(c, plan) for c in plan.constants],
    ]
    if plan.filtered:
        parts.append(
            f"{_comment(f'Input bound: inputs a test cannot otherwise bound are checked against +-{_approx(plan.input_bound)} first (--input-bound).')}\n"
            f"#define {n.constant('INPUT_BOUND')} {hex_literal(plan.input_bound, fmt)}"
        )
    parts += [
        "/* ---- Membership tests ---- */",
        *[_membership(m, plan) for m in plan.tests],
        "/* ---- Runtime engine ---- */",
        _engine(plan),
        f"#endif /* {guard} */",
    ]
    return "\n\n".join(parts) + "\n"


def abi_unit(plan: Plan) -> str:
    """A translation unit giving every function of the header an external wrapper `abi_<name>`.

    Not exported (the header is the product): a static inline function has no symbol, so this is
    what a foreign-function caller loads (the tests, through ctypes) and what code size is
    measured on (benchmarks/export_speed.py, the Cortex-M4 build).
    """
    n = plan.names
    params, args = _parameters(plan), ", ".join(n.parameters)
    wrappers = [f"bool abi_{n.prefix}_in_{m.name}({params}) {{ return {n.prefix}_in_{m.name}({args}); }}" for m in plan.tests]
    wrappers += [
        f"void abi_{n.prefix}_engine_init({n.prefix}_engine *state) {{ {n.prefix}_engine_init(state); }}",
        f"bool abi_{n.prefix}_engine_step({n.prefix}_engine *state, {params}) "
        f"{{ return {n.prefix}_engine_step(state, {args}); }}",
    ]
    if _has(plan, "TRIGGER_TICKS"):
        wrappers.append(
            f"uint32_t abi_{n.prefix}_next_request_tick(uint32_t reset_tick) "
            f"{{ return {n.prefix}_next_request_tick(reset_tick); }}"
        )
    prototypes = [w.split(" {", 1)[0] + ";" for w in wrappers]
    return f'#include "{n.prefix}.h"\n\n' + "\n".join(prototypes) + "\n\n" + "\n".join(wrappers) + "\n"


def files(plan: Plan) -> dict[str, str]:
    return {f"{plan.names.prefix}.h": header(plan)}
