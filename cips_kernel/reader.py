"""The kernel's own reader of a spec: YAML text -> `Spec`, exact numbers, polynomials (`expressions`).

Independent of `cips_verify.spec` on purpose (a second reading, STYLE principle 10): pyyaml's
BaseLoader gives every scalar as the text the user wrote, so `5.55` becomes Fraction(111, 20)
without a float ever existing; expressions are read by the kernel's small whitelisting parser
(`expressions`: numbers, coordinate names, `+ - * /` with division by numbers, `**` with a
non-negative integer exponent, parentheses) into polynomials over the rationals. Anything
else (sqrt, max, a modulus of continuity, an equality constraint) raises
`Unsupported`: the kernel then says which statements it cannot build, never guesses.

A polynomial is {exponents: coefficient}, one exponent per coordinate; the names of the
spec are data here, never identifiers of the kernel.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import yaml

from . import dynamics, modulus
from .expressions import constraint, polynomial
from .poly import Poly, Unsupported, number


@dataclass(frozen=True, slots=True)
class Constraint:
    text: str
    g: Poly  # the constraint is g >= 0
    drift: tuple | None  # its own drift bound (ERRATA E5) as a `modulus.Form`; None: the spec's, or unread
    own: bool = False  # the entry has a drift of its own (then a None `drift` is one the kernel does not read)


@dataclass(frozen=True, slots=True)
class Spec:
    name: str
    coordinates: tuple[str, ...]
    norm: str  # euclidean | max | sum | weighted
    weights: tuple[tuple[Fraction, ...], ...] | None
    domain: tuple[Poly, ...]
    constraints: tuple[Constraint, ...]
    drift: tuple | None  # a `modulus.Form`; None: per constraint (E5) or not read by the kernel
    several_drifts: bool
    dt: Fraction
    latency: Fraction
    next_sample: bool
    reset: tuple[Fraction, ...] | None
    reset_set: tuple[Poly, ...] | None  # a reset set's constraints (each p >= 0), when the reset is not a point
    trajectory: tuple[Poly, ...] | None  # each coordinate as a polynomial in s (one variable)
    trajectory_forms: tuple[tuple, ...] | None  # or each as a `modulus.Form` in s (C(0) = 0)
    has_trajectory: bool
    claimed_region: tuple[str, ...] | None
    claimed_trigger: Fraction | None
    dynamics: object = None  # a `dynamics.Dynamics`: the drift bound is derived from it (check's drift.dynamics)


def _drift(drift: object) -> tuple | None:
    """A drift bound as a `modulus.Form` (None: a form the kernel does not read)."""
    try:
        if isinstance(drift, dict) and set(drift) == {"lipschitz"}:
            return ((number(drift["lipschitz"]), Fraction(0)),)
        if isinstance(drift, dict) and set(drift) == {"modulus"}:
            return modulus.parse(drift["modulus"])
        if isinstance(drift, dict) and set(drift) == {"combine", "sources"} and isinstance(drift["sources"], list):
            sources = [_drift(source) for source in drift["sources"]]
            return None if None in sources else modulus.combine(_word(drift["combine"]), sources)
    except Unsupported:
        return None
    return None


def _word(value: object, allowed: tuple[str, ...] | None = None) -> str:
    """A name or keyword as check reads it (spec/schema: the scalar's text, stripped): a
    quoted ' next_sample ' is next_sample to check, so it must be to the kernel too (read as
    written, it was on_completion: the kernel derived the statements of the other semantics, a
    true certificate failed and one forged with the smaller radius would have re-verified)."""
    if not isinstance(value, str):
        raise Unsupported(f"{value!r} is not a name")
    text = value.strip()
    if allowed is not None and text not in allowed:
        raise Unsupported(f"{text!r} is none of {', '.join(allowed)}")
    return text


def read(text: str) -> Spec:
    """The spec's text as the kernel reads it (raises Unsupported or ValueError on what it cannot)."""
    # BaseLoader constructs no objects (no tags, no Python types): every scalar stays a string,
    # which the kernel reads with its own exact number and expression parsers
    data = yaml.load(text, Loader=yaml.BaseLoader)
    if not isinstance(data, dict):
        raise Unsupported("the spec is not a mapping")
    space = data["space"]
    names = tuple(_word(n) for n in space["coordinates"])
    norm, weights = space.get("norm", "euclidean"), None
    norm = _word(norm) if isinstance(norm, str) else norm
    if isinstance(norm, dict) and set(norm) == {"weighted"}:
        weights = tuple(tuple(number(v) for v in row) for row in norm["weighted"])
        norm = "weighted"
    if norm not in ("euclidean", "max", "sum", "weighted"):
        raise Unsupported(f"the norm {norm!r}")
    constraints = []
    for entry in data["admissible"]:
        if isinstance(entry, dict):
            constraints.append(Constraint(entry["constraint"], constraint(entry["constraint"], names),
                                          _drift(entry.get("drift")) if "drift" in entry else None, "drift" in entry))
        else:
            constraints.append(Constraint(entry, constraint(entry, names), None))
    timing = data["timing"]
    reset = data["regeneration"]["reset"]
    trajectory, forms, has_trajectory = None, None, "trajectory" in data
    if has_trajectory:
        try:
            trajectory = tuple(polynomial(data["trajectory"][n], ("s",)) for n in names)
        except Unsupported:
            forms = _forms([data["trajectory"][n] for n in names])
    claims = data.get("claims", {}) or {}
    system = None
    if "dynamics" in data:
        system = dynamics.read(data["dynamics"], names, tuple(c.g for c in constraints))
    return Spec(
        name=_word(data["name"]), coordinates=names, norm=norm, weights=weights,
        domain=tuple(constraint(c, names) for c in space.get("domain", []) or []),
        constraints=tuple(constraints),
        drift=_drift(data["drift"]) if "drift" in data else None,
        several_drifts=any(c.own for c in constraints) or not {"drift", "dynamics"} & set(data),
        dt=number(timing["sample_period"]), latency=number(timing["latency"]),
        next_sample=_word(timing.get("takes_effect", "on_completion"), ("on_completion", "next_sample")) == "next_sample",
        reset=tuple(number(reset[n]) for n in names) if isinstance(reset, dict) else None,
        reset_set=tuple(constraint(c, names) for c in reset) if isinstance(reset, list) else None,
        trajectory=trajectory, trajectory_forms=forms, has_trajectory=has_trajectory,
        claimed_region=tuple(claims["robust_region"]) if "robust_region" in claims else None,
        claimed_trigger=number(claims["trigger_time"]) if "trigger_time" in claims else None,
        dynamics=system,
    )


def _forms(texts: list[str]) -> tuple[tuple, ...] | None:
    try:
        return tuple(modulus.parse(t, "s") for t in texts)
    except Unsupported:
        return None
