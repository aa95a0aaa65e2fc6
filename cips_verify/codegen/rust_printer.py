"""Plan -> a `no_std` Rust crate: the same constants, thresholds, evaluation order and engine as the C.

Every number comes from the plan, as for C (c_printer.py), and every float is written as
`f64::from_bits(0x...)` / `f32::from_bits(0x...)` of the float the plan chose (Rust has no hex
float literals; a decimal literal would be one more rounding to argue about), with the C hex
literal beside it. The membership tests evaluate the same trees (tree.py) in the same order, so
the margins proved for the C code hold here: Rust rounds each `+ - *` once, to nearest, in the
order written, and never contracts `a * b + c` into a fused multiply-add (rustc sets no LLVM
`contract` flag; only an explicit `mul_add` fuses), and the margins hold with or without
contraction anyway. x86 without SSE2, whose x87 arithmetic rounds twice, is refused at
compile time, as C's `FLT_EVAL_METHOD != 0` is. No heap, no std, no dependencies, no `unsafe`.
"""

from __future__ import annotations

import struct
import textwrap
from fractions import Fraction
from functools import partial

from ..foundation.numbers import show
from .c_printer import TESTS, WIDTH, upper, expression
from .constants import Constant
from .floats import DOUBLE, hex_literal
from .membership import Membership
from .naming import RUST_TAKEN, Names, names
from .plan import Plan
from .tree import shifts

EDITION = "2021"


def _doc(text: str, marker: str = "///", indent: str = "") -> str:
    return "\n".join(
        f"{indent}{marker} {line}" for line in textwrap.wrap(text, WIDTH - len(indent) - len(marker) - 1, break_on_hyphens=False)
    )


def _type(plan: Plan) -> str:
    return "f64" if plan.fmt is DOUBLE else "f32"


def _bits(value: Fraction, plan: Plan) -> str:
    """`f64::from_bits(0x...)` of a value the plan chose as a float of its format (so exactly one)."""
    code = "d" if plan.fmt is DOUBLE else "f"
    packed = struct.pack(f">{code}", float(value))
    if Fraction(struct.unpack(f">{code}", packed)[0]) != value:
        raise AssertionError(f"{value} is not a {plan.fmt.c_type}: the plan only hands over floats of its format")
    return f"{_type(plan)}::from_bits(0x{packed.hex()})"


def _number(value: Fraction, plan: Plan) -> str:
    if value.denominator == 1 and abs(value) < 2**plan.fmt.precision:
        return f"{value.numerator}.0"
    return _bits(value, plan)


def rust_names(plan: Plan) -> Names:
    """The plan's names made safe for Rust (a coordinate called `fn` or `self`)."""
    return names(plan.spec_name, plan.coordinates, RUST_TAKEN)


def _constant(c: Constant, plan: Plan) -> str:
    if isinstance(c.value, int):  # `c.ticks`, said so that the float branch knows its Fraction
        return f"{_doc(f'{c.what}: {c.value} ({c.source}).')}\npub const {c.name}: u32 = {c.value};"
    text = f"{c.what} = {show(c.exact)} s, rounded down ({c.source}); {hex_literal(c.value, plan.fmt)}."
    return f"{_doc(text)}\npub const {c.name}: {_type(plan)} = {_bits(c.value, plan)};"


def threshold_name(m: Membership, k: int) -> str:
    return f"{TESTS[m.name][0]}_{k}"


def _membership(m: Membership, plan: Plan, n: Names) -> str:
    region = TESTS[m.name][1]
    blocks = []
    for k, c in enumerate(m.conjuncts):
        how = (
            "exact comparison of the input"
            if c.margin is None
            else f"threshold moved by the proven margin E <= {upper(c.margin.error)}"
        )
        blocks.append(
            f"{_doc(f'{c.form.text} ({c.source.label}, {c.source.proof}): {how}; {hex_literal(c.threshold, plan.fmt)}.')}\n"
            f"pub const {threshold_name(m, k)}: {_type(plan)} = {_bits(c.threshold, plan)};"
        )
    number = partial(_number, plan=plan)  # the tree's literals, in Rust
    body, terms = [], []
    read = {i for c in m.conjuncts for i in (*c.form.variables, *c.filters)}
    body += [
        f"    let _ = {n.parameters[i]}; // the set does not depend on {plan.coordinates[i]}"
        for i in range(len(plan.coordinates))
        if i not in read
    ]
    for k, c in enumerate(m.conjuncts):
        for i in c.filters:
            terms += [f"({n.parameters[i]} >= -INPUT_BOUND)", f"({n.parameters[i]} <= INPUT_BOUND)"]
        for s in shifts(c.tree):
            body.append(f"    let {n.locals[s.index]}{k} = {n.parameters[s.index]} - {number(s.center.value)};")
        text = expression(c.tree, plan, k=k, names=n, number=number)
        terms.append(f"({text} {c.form.relation} {threshold_name(m, k)})")
    body.append("    " + ("\n        & ".join(terms) if len(terms) > 1 else terms[0][1:-1]))
    params = ", ".join(f"{p}: {_type(plan)}" for p in n.parameters)
    doc = _doc(
        f"true only if the exact point lies in {region}; false for NaN"
        + (" and for inputs beyond the input bound" if any(c.filters for c in m.conjuncts) else "")
        + ". Every conjunct is evaluated and the answers are and-ed with `&` (not `&&`)."
    )
    blocks.append(f"{doc}\n#[inline]\n#[must_use]\npub fn in_{m.name}({params}) -> bool {{\n" + "\n".join(body) + "\n}")
    return "\n\n".join(blocks)


def _engine(plan: Plan, n: Names) -> str:
    params = ", ".join(f"{p}: {_type(plan)}" for p in n.parameters)
    args = ", ".join(n.parameters)
    engine = f"""{_doc("The runtime engine's state (Alg 2 with correction E2 applied): 8 bytes, no heap.")}
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Engine {{
    pending: bool,
    wait: u32,
}}

impl Engine {{
    {_doc("Nothing in flight: at power-up, or after a reset that was not requested.", indent="    ").strip()}
    #[must_use]
    pub const fn new() -> Self {{
        Engine {{ pending: false, wait: 0 }}
    }}

{
        _doc(
            "Call once per sample, with the certificate read at this sample after every regeneration completed by now has "
            "been applied. Returns true when a regeneration must be requested now; never while one is pending.",
            indent="    ",
        )
    }
    pub fn step(&mut self, {params}) -> bool {{
        let waiting = self.pending & (self.wait > 1);
        let request = !waiting & !in_robust_region({args});
        self.wait = u32::from(request) * LATENCY_TICKS + u32::from(waiting) * self.wait.wrapping_sub(1);
        self.pending = waiting | request;
        request
    }}

    {_doc("Whether a request is in flight.", indent="    ").strip()}
    #[must_use]
    pub const fn pending(&self) -> bool {{
        self.pending
    }}
}}"""
    if not any(c.name == "TRIGGER_TICKS" for c in plan.constants):
        return engine + "\n\n// Open loop: tau* is infinite, so no request is ever needed after a reset."
    return (
        engine
        + f"""

{
            _doc(
                "Open-loop schedule (Thm 4.8): the sample at which to request the next regeneration, given the last sample at "
                "or before the instant the previous one took effect. Tick counts wrap modulo 2^32."
            )
        }
#[must_use]
pub const fn next_request_tick(reset_tick: u32) -> u32 {{
    reset_tick.wrapping_add(TRIGGER_TICKS)
}}"""
    )


def _unit_tests(plan: Plan, n: Names) -> str:
    """The crate's own tests: what holds without an exact oracle (NaN, the engine's protocol)."""
    t = _type(plan)
    nan = ", ".join(f"{t}::NAN" for _ in n.parameters)
    lines = [f"        assert!(!in_{m.name}({nan}));" for m in plan.tests]
    tests = ["    #[test]\n    fn nan_is_outside_every_set() {\n" + "\n".join(lines) + "\n    }"]
    tests.append(f"""    #[test]
    fn no_request_while_one_is_pending() {{
        let mut engine = Engine::new();
        let mut since = None;
        for sample in 0..(4 * LATENCY_TICKS + 4) {{
            let request = engine.step({nan});
            if let Some(k) = since {{
                assert!(!request || sample - k >= LATENCY_TICKS, "second request {{sample}} after {{k}}");
            }}
            if request {{
                since = Some(sample);
            }}
        }}
        assert!(since.is_some(), "a sample outside the robust region must trigger a request");
    }}""")
    return "#[cfg(test)]\nmod tests {\n    use super::*;\n\n" + "\n\n".join(tests) + "\n}"


def lib_rs(plan: Plan) -> str:
    n = rust_names(plan)
    ieee = "binary64" if plan.fmt is DOUBLE else "binary32"
    intro = _doc(
        f"{n.prefix}: Rust export of the CIPS spec '{plan.spec_name}' ({plan.spec_file}). {plan.summary} "
        f"Generated by cips-verify export after every obligation was proved ({len(plan.proved)} proved); do not "
        f"edit. no_std, no heap, no dependencies, no unsafe. Arithmetic: {_type(plan)} (IEEE 754 {ieee}). The "
        f"same thresholds, margins and evaluation order as the C export: a membership test returns true only "
        f"if the exact point satisfies every exact constraint. Rust does not contract to FMA, and the margins "
        f"hold with or without contraction.",
        marker="//!",
    )
    parts = [
        intro,
        "#![no_std]\n#![forbid(unsafe_code)]\n#![allow(non_snake_case)]",
        '#[cfg(all(target_arch = "x86", not(target_feature = "sse2")))]\n'
        'compile_error!("x87 arithmetic rounds twice: the rounding margins assume each operation is rounded once (build with SSE2)");',
        "// ---- Timing, horizons and tick counts (each time rounded down) ----",
        *[_constant(c, plan) for c in plan.constants],
    ]
    if plan.filtered:
        parts.append(
            f"{_doc(f'Input bound (--input-bound), {hex_literal(plan.input_bound, plan.fmt)}.')}\n"
            f"pub const INPUT_BOUND: {_type(plan)} = {_bits(plan.input_bound, plan)};"
        )
    parts += [
        "// ---- Membership tests ----",
        *[_membership(m, plan, n) for m in plan.tests],
        "// ---- Runtime engine ----",
        _engine(plan, n),
        _unit_tests(plan, n),
    ]
    return "\n\n".join(parts) + "\n"


def cargo_toml(plan: Plan) -> str:
    n = rust_names(plan)
    return (
        f'[package]\nname = "{n.prefix}"\nversion = "0.1.0"\nedition = "{EDITION}"\n'
        f'description = "CIPS runtime monitor for the spec {plan.spec_name}, generated by cips-verify export"\n'
        f"publish = false\n\n[dependencies]\n"
    )


def files(plan: Plan) -> dict[str, str]:
    """The crate, relative to its root (the export's output directory)."""
    return {"Cargo.toml": cargo_toml(plan), "src/lib.rs": lib_rs(plan)}
