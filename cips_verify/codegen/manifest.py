"""The export's manifest: what was generated, from what, and the margin argument in exact numbers.

The C comments state each bound rounded up for reading; the manifest keeps the exact rationals
(box, slab, shells, error), so a reviewer or a re-checker can redo the interval argument of
margin.py without trusting the printer. Keys are sorted and nothing depends on the clock, so
the same spec gives the same manifest.
"""

from __future__ import annotations

import hashlib
import json
from fractions import Fraction

import z3

from ..version import __version__
from .c_printer import expression
from .floats import hex_literal
from .intervals import Interval
from .membership import Conjunct, Membership
from .plan import Plan

SCHEMA = "cips-verify/export/1"


def _q(q: Fraction | None) -> str | None:
    return None if q is None else str(q)


def _box(box: tuple[Interval, ...] | None, plan: Plan) -> dict | None:
    if box is None:
        return None
    return {plan.coordinates[i]: [_q(b.lo), _q(b.hi)] for i, b in enumerate(box)}


def _conjunct(c: Conjunct, plan: Plan) -> dict:
    m = c.margin
    return {
        "source": c.source.label,
        "proof": c.source.proof,
        "constraint": c.form.text,
        "evaluates": f"{expression(c.tree, plan)} {c.form.relation} threshold",
        "tau": str(c.form.threshold),
        "threshold": {
            "exact": str(c.threshold),
            "literal": hex_literal(c.threshold, plan.fmt),
            "rounded": "up" if c.form.relation == ">=" else "down",
        },
        "filtered": [plan.coordinates[i] for i in c.filters],
        "margin": None
        if m is None
        else {
            "model": f"fl(a op b) = (a op b)(1 + d) [+ e for *], |d| <= 2^-{plan.fmt.precision}, "
            f"|e| <= {plan.fmt.underflow}; fused multiply-add covered",
            "box": _box(m.box, plan),
            "box_error": _q(m.box_error),
            "slab_width": _q(m.width),
            "slab": _box(m.slab, plan),
            "error": _q(m.error),
            "shells": [[_q(a), _q(b), _q(e)] for a, b, e in m.shells],
        },
    }


def _membership(m: Membership, plan: Plan) -> dict:
    return {"function": f"{plan.names.prefix}_in_{m.name}", "conjuncts": [_conjunct(c, plan) for c in m.conjuncts]}


def manifest(plan: Plan, generated: dict[str, str]) -> str:
    document = {
        "schema": SCHEMA,
        "tool": {"name": "cips-verify", "version": __version__, "z3": z3.get_version_string()},
        "spec": {"file": plan.spec_file, "name": plan.spec_name},
        "real": plan.fmt.c_type,
        "input_bound": {
            "exact": str(plan.input_bound),
            "literal": hex_literal(plan.input_bound, plan.fmt),
            "used": plan.filtered,
        },
        "obligations_proved": list(plan.proved),
        "files": {name: {"sha256": hashlib.sha256(text.encode()).hexdigest()} for name, text in sorted(generated.items())},
        "constants": [
            {
                "name": plan.names.constant(c.name),
                "exact": str(c.exact),
                "value": str(c.value) if isinstance(c.value, int) else hex_literal(c.value, plan.fmt),
                "rounded": None if c.ticks else "down",
                "source": c.source,
            }
            for c in plan.constants
        ],
        "tests": [_membership(m, plan) for m in plan.tests],
    }
    return json.dumps(document, indent=2, sort_keys=True) + "\n"
