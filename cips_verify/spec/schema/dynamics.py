"""`dynamics`: the state, bounded inputs and disturbances, polynomial dx/dt = f(x, u, d), the
certificate C(x) and the operating set.

Every formula goes through the whitelisting parser with `polynomial=True` (sqrt, abs, max and
min of constants only) and must have rational coefficients, because the derived bound is
proved by exact Bernstein coefficients and by z3 over polynomial arithmetic.
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy

from ...foundation.errors import SpecError
from ...foundation.names import Coordinate
from ..expr import parse_expression
from ..types import RESERVED_NAMES, Bounded, Constraint, DynamicsSpec
from ..yaml_nodes import YNode, quoted
from .nodes import _check_keys, _Context, _mapping, _optional, _required, _scalar, _sequence
from .space import COORDINATE_PATTERN
from .values import _constraints, _expression_scalar, _number, _shown

_KEYS = ("state", "inputs", "disturbances", "flow", "certificate", "operating")
_EXAMPLE = "dynamics: {state: [gap, v], flow: {gap: v, v: a}, inputs: {a: [-8, 2]}}"


def _name(node: YNode, path: str, taken: set[str]) -> str:
    name = _scalar(node, path, "v").text.strip()
    if not COORDINATE_PATTERN.fullmatch(name) or name in RESERVED_NAMES:
        raise SpecError(
            f"{quoted(name)} is not a valid variable name (a letter, then letters, digits and '_'; "
            "not s, h, sqrt, max, min or abs)",
            node.location,
            path,
            "Write e.g. 'v_f'.",
        )
    if name in taken:
        raise SpecError(
            f"the name {name!r} is used twice in dynamics",
            node.location,
            path,
            "Give every state variable, input and disturbance its own name.",
        )
    taken.add(name)
    return name


def _interval(node: YNode, path: str, ctx: _Context) -> tuple:
    pair = _sequence(node, path, "[-1, 1]")
    if len(pair.items) != 2:
        raise SpecError(
            f"expected [lo, hi], found {len(pair.items)} values",
            pair.location,
            path,
            "Write the bounds as two numbers, e.g. [-1, 1]; an unbounded quantity has no drift bound.",
        )
    lo, lo_text = _number(pair.items[0], f"{path}[0]", "-1")
    hi, hi_text = _number(pair.items[1], f"{path}[1]", "1")
    if lo > hi:
        raise SpecError(
            f"the interval [{_shown(lo_text, lo)}, {_shown(hi_text, hi)}] is empty", pair.location, path, "Write lo <= hi."
        )
    ctx.visit(path, node)
    return lo, hi


def _boxes(node: YNode | None, path: str, taken: set[str], ctx: _Context) -> tuple[Bounded, ...]:
    if node is None:
        return ()
    box = _mapping(node, path, f"{path.split('.')[-1]}: {{a: [-1, 1]}}")
    out = []
    for key, value in box.items:
        name = _name(key, f"{path}.{key.text}", taken)
        lo, hi = _interval(value, f"{path}.{name}", ctx)
        out.append(Bounded(name, Coordinate(name), lo, hi))
    return tuple(out)


def _polynomial(node: YNode, path: str, variables: Mapping[str, sympy.Symbol], example: str) -> sympy.Expr:
    scalar = _expression_scalar(node, path, example)
    expr = parse_expression(
        scalar.text,
        variables,
        location=scalar.text_location or scalar.location,
        path=path,
        polynomial=True,
        exact_columns=scalar.text_location is not None,
    )
    coefficients = sympy.Poly(sympy.expand(expr), *variables.values()).coeffs()
    if not all(c.is_Rational for c in coefficients):
        raise SpecError(
            f"{quoted(scalar.text.strip())} has an irrational coefficient; the dynamics must be a "
            "polynomial with rational coefficients",
            scalar.location,
            path,
            "Round the coefficient to a decimal, e.g. 1.4142 for sqrt(2), on the safe side.",
        )
    return expr


def _operating(node: YNode | None, state: Mapping[str, sympy.Symbol], ctx: _Context) -> tuple:
    if node is None:
        return (), ()
    path = "dynamics.operating"
    operating = _mapping(node, path, "operating: {box: {v: [0, 30]}}")
    _check_keys(operating, path, ("box", "invariant"), {})
    box: list[Bounded] = []
    box_node = _optional(operating, "box")
    if box_node is not None:
        ctx.visit(f"{path}.box", box_node)
        mapping = _mapping(box_node, f"{path}.box", "box: {v: [0, 30]}")
        _check_keys(mapping, f"{path}.box", tuple(state), {})
        for key, value in mapping.items:
            lo, hi = _interval(value, f"{path}.box.{key.text}", ctx)
            box.append(Bounded(key.text, state[key.text], lo, hi))
    invariant: tuple[Constraint, ...] = ()
    invariant_node = _optional(operating, "invariant")
    if invariant_node is not None:
        ctx.visit(f"{path}.invariant", invariant_node)
        invariant = _constraints(invariant_node, f"{path}.invariant", state, ctx, empty=True)
    return tuple(box), invariant


def _dynamics(node: YNode, coordinates: tuple[str, ...], ctx: _Context) -> DynamicsSpec:
    dynamics = _mapping(node, "dynamics", _EXAMPLE)
    _check_keys(dynamics, "dynamics", _KEYS, {"state": "state: [gap, v]", "flow": "flow: {gap: v, v: a}"})
    taken: set[str] = set()
    state_node = _required(dynamics, "state", "dynamics.state", ctx)
    items = _sequence(state_node, "dynamics.state", "state: [gap, v]").items
    if not items:
        raise SpecError("no state variables", state_node.location, "dynamics.state", "Write e.g. 'state: [gap, v]'.")
    state = {}
    for i, item in enumerate(items):
        name = _name(item, f"dynamics.state[{i}]", taken)
        state[name] = Coordinate(name)
    inputs = _boxes(_optional(dynamics, "inputs"), "dynamics.inputs", taken, ctx)
    disturbances = _boxes(_optional(dynamics, "disturbances"), "dynamics.disturbances", taken, ctx)
    variables = {**state, **{b.name: b.symbol for b in inputs + disturbances}}
    flow_node = _required(dynamics, "flow", "dynamics.flow", ctx)
    flow = _mapping(flow_node, "dynamics.flow", "flow: {gap: v, v: a}")
    _check_keys(flow, "dynamics.flow", tuple(state), {x: f"{x}: 0" for x in state})
    rates = tuple(
        _polynomial(_required(flow, x, f"dynamics.flow.{x}", ctx), f"dynamics.flow.{x}", variables, "v - a") for x in state
    )
    certificate_node = _optional(dynamics, "certificate")
    if certificate_node is None:
        missing = [c for c in coordinates if c not in state]
        if missing:
            raise SpecError(
                f"the coordinate {missing[0]!r} is not a state variable, so the certificate is not the state itself",
                node.location,
                "dynamics.certificate",
                f"Give C(x) per coordinate, e.g. 'certificate: {{{missing[0]}: <polynomial in the state>}}'.",
            )
        certificate = tuple(state[c] for c in coordinates)
    else:
        mapping = _mapping(certificate_node, "dynamics.certificate", f"certificate: {{{coordinates[0]}: x}}")
        _check_keys(mapping, "dynamics.certificate", coordinates, {c: f"{c}: x" for c in coordinates})
        certificate = tuple(
            _polynomial(_required(mapping, c, f"dynamics.certificate.{c}", ctx), f"dynamics.certificate.{c}", state, "x")
            for c in coordinates
        )
    box, invariant = _operating(_optional(dynamics, "operating"), state, ctx)
    return DynamicsSpec(tuple(state.values()), inputs, disturbances, rates, certificate, box, invariant, node.location)
