"""`drift`: a modulus of continuity w(h), as a Lipschitz constant, a formula in h, or a
combination of sources (sum, max or orthogonal).
"""

from __future__ import annotations

import difflib
from collections.abc import Sequence
from fractions import Fraction

import sympy

from ...foundation.errors import SpecError
from ...quantities.horizon import first_crossing
from ..types import Drift, H
from ..yaml_nodes import YMap, YNode, quoted
from .nodes import _check_keys, _Context, _mapping, _required, _scalar, _sequence
from .values import _expression, _number, _shown

MAX_DRIFT_SOURCES = 16
COMBINES = ("sum", "max", "orthogonal")


def _drift(node: YNode, path: str, ctx: _Context) -> Drift:
    """A modulus of continuity w(h): `lipschitz`, `modulus` or a `combine` of sources."""
    drift = _mapping(node, path, "drift: {lipschitz: 8.5}")
    _check_keys(drift, path, ("lipschitz", "modulus", "combine", "sources"), {})
    forms = [key for key in ("lipschitz", "modulus", "combine") if drift.get(key) is not None]
    if len(forms) != 1:
        found = "none of them" if not forms else " and ".join(repr(f) for f in forms)
        raise SpecError(
            f"a drift bound gives exactly one of 'lipschitz', 'modulus' or 'combine', found {found}",
            drift.location,
            path,
            "Write e.g. '{lipschitz: 8.5}' or '{modulus: \"max(0.55*h, 0.95*sqrt(h))\"}'.",
        )
    form = forms[0]
    if form != "combine" and drift.get("sources") is not None:
        raise SpecError(
            "'sources' belongs to a combined drift",
            drift.location,
            f"{path}.sources",
            "Write '{combine: sum, sources: [...]}' or remove 'sources'.",
        )
    value = _required(drift, form, f"{path}.{form}", ctx)
    if form == "lipschitz":
        constant, text = _number(value, f"{path}.lipschitz", "8.5")
        if constant <= 0:
            raise SpecError(
                f"{_shown(text, constant)} is not a positive Lipschitz constant",
                value.location,
                f"{path}.lipschitz",
                "Write the largest rate of change in the space's norm per second, e.g. 8.5.",
            )
        return Drift(sympy.Rational(constant.numerator, constant.denominator) * H, constant,
                     f"lipschitz {text}", drift.location)  # fmt: skip
    if form == "modulus":
        modulus, text = _expression(value, f"{path}.modulus", {"h": H}, "max(0.55*h, 0.95*sqrt(h))")
        if H not in modulus.free_symbols:
            raise SpecError(
                f"the modulus {quoted(text)} does not depend on h",
                value.location,
                f"{path}.modulus",
                f"A modulus w(h) bounds the change over a time h; for a constant rate write '{{lipschitz: {text}}}'.",
            )
        _require_defined(modulus, text, value.location, f"{path}.modulus")
        return Drift(modulus, None, text, drift.location)
    return _combined(drift, value, path, ctx)


def _require_defined(modulus: sympy.Expr, text: str, location, path: str) -> None:
    """A modulus is a function on [0, inf) with w(0) = 0 (Def 3.1(4), correction E3): every sqrt
    in it must have a non-negative argument for every h >= 0. Each argument's first negative
    instant is found exactly (`horizon.first_crossing`, the arithmetic of horizons); an argument
    outside that class is still tested at h = 0 here and for all h by `drift.modulus`."""
    for argument in _sqrt_arguments(modulus):
        crossing = first_crossing(argument, H)
        if crossing is None:
            at_zero = sympy.simplify(argument.subs(H, 0))
            if at_zero.is_extended_negative or at_zero.is_real is False:
                where = "at h = 0"
            else:
                continue
        elif crossing.infinite:
            continue
        elif sympy.simplify(argument.subs(H, crossing.exact)).is_extended_negative:
            where = f"at h = {sympy.sstr(crossing.exact)}"
        else:
            where = f"for h just above {sympy.sstr(crossing.exact)}"
        raise SpecError(
            f"w(h) = {quoted(text)} is undefined {where}: sqrt({sympy.sstr(argument)}) has a negative "
            "argument there, and a modulus must be defined for every h >= 0 with w(0) = 0",
            location,
            path,
            "Write a modulus such as 'max(0.55*h, 0.95*sqrt(h))', or shift the square root so that "
            "its argument is h times a positive number",
        )


def _sqrt_arguments(expr: sympy.Expr) -> list[sympy.Expr]:
    """Arguments of every square root (and power p/2) in w, innermost first."""
    found = [
        p.base
        for p in sympy.postorder_traversal(expr)
        if isinstance(p, sympy.Pow) and p.exp.is_Rational and p.exp.q == 2 and p.base.has(H)
    ]
    return list(dict.fromkeys(found))


def _combined(drift: YMap, kind_node: YNode, path: str, ctx: _Context) -> Drift:
    kind = _scalar(kind_node, f"{path}.combine", "sum").text.strip()
    if kind not in COMBINES:
        matches = difflib.get_close_matches(kind, COMBINES, n=1, cutoff=0.6)
        guess = f"Did you mean {matches[0]!r}? " if matches else ""
        raise SpecError(
            f"unknown way to combine drifts {quoted(kind)}",
            kind_node.location,
            f"{path}.combine",
            f"{guess}Write sum, max or orthogonal.",
        )
    sources_node = drift.get("sources")
    if sources_node is None:
        raise SpecError(
            "a combined drift needs 'sources'",
            drift.location,
            path,
            "Write e.g. '{combine: sum, sources: [{lipschitz: 1}, {lipschitz: 2}]}'.",
        )
    ctx.visit(f"{path}.sources", sources_node)
    items = _sequence(sources_node, f"{path}.sources", "[{lipschitz: 1}, {lipschitz: 2}]").items
    if not items or len(items) > MAX_DRIFT_SOURCES:
        raise SpecError(
            f"a combined drift needs 1 to {MAX_DRIFT_SOURCES} sources, found {len(items)}",
            sources_node.location,
            f"{path}.sources",
            "Write e.g. 'sources: [{lipschitz: 1}, {lipschitz: 2}]'.",
        )
    sources = []
    for i, item in enumerate(items):
        item_path = f"{path}.sources[{i}]"
        ctx.visit(item_path, item)
        sources.append(_brownian(item, item_path, ctx) if _is_brownian(item) else _drift(item, item_path, ctx))
    noise = _noise(kind, sources, items, path)
    moduli = [source.modulus for source in sources]
    if kind == "sum":
        modulus = sympy.Add(*moduli)
    elif kind == "max":
        modulus = sympy.Max(*moduli)
    else:
        modulus = sympy.sqrt(sympy.Add(*(w**2 for w in moduli)))
    text = f"{kind}({', '.join(source.text for source in sources)})"
    return Drift(modulus, None, text, drift.location, noise)


def _is_brownian(node: YNode) -> bool:
    return isinstance(node, YMap) and node.get("brownian") is not None


def _brownian(node: YNode, path: str, ctx: _Context) -> Drift:
    """`{brownian: SIGMA}`: sigma*W, W a standard Brownian motion with independent coordinates,
    measured in the space's norm. It has no modulus (its paths have none); w of the source is
    0 and sigma travels beside it (docs/how-to/stochastic.md)."""
    source = _mapping(node, path, "{brownian: 0.3}")
    _check_keys(source, path, ("brownian",), {})
    value = _required(source, "brownian", f"{path}.brownian", ctx)
    sigma, text = _number(value, f"{path}.brownian", "0.3")
    if sigma <= 0:
        raise SpecError(
            f"{_shown(text, sigma)} is not a positive noise scale",
            value.location,
            f"{path}.brownian",
            "Write sigma in the space's unit per sqrt(second), e.g. 0.3.",
        )
    return Drift(sympy.Integer(0), None, f"brownian {text}", source.location, sigma)


def _noise(kind: str, sources: list[Drift], items: Sequence[YNode], path: str) -> Fraction | None:
    """The one Brownian scale of a combined drift. Noise adds to the deterministic part (a sum);
    under max or orthogonal it has no meaning, and two sources of noise would need their
    correlation, which a spec does not state, so both are refused."""
    noisy = [(s, item) for s, item in zip(sources, items) if s.brownian is not None]
    if noisy and kind != "sum":
        raise SpecError(
            f"a Brownian source combined by {kind}: noise adds to the deterministic drift",
            noisy[0][1].location,
            f"{path}.combine",
            "Write 'combine: sum' for a drift with a brownian source.",
        )
    if len(noisy) > 1:
        raise SpecError(
            "two sources of Brownian noise: their correlation is not stated, so their sum has no one law",
            noisy[1][1].location,
            f"{path}.sources",
            "Write one brownian source with the combined scale (sqrt(s1^2 + s2^2) if they are independent).",
        )
    return noisy[0][0].brownian if noisy else None
