"""`build_spec`: the top level of a spec file, then each section in the order a reader meets it.

The top-level keys, the format version, the name and the summary are read here; every other
section has its own module.
"""

from __future__ import annotations

import re
from fractions import Fraction

from ...foundation.errors import SpecError
from ..types import FORMAT_VERSION, AdmissibleEntry, Claim, Drift, DynamicsSpec, ResetSpec, SpaceSpec, Spec
from ..yaml_nodes import YMap, YNode, quoted
from .admissible import _admissible
from .claims import _claims
from .drift import _drift
from .dynamics import _dynamics
from .nodes import _check_keys, _Context, _optional, _present, _required, _scalar
from .regeneration import _reset, _trajectory
from .sos import _sos
from .space import _space
from .timing import _timing, _window
from .values import _number, _shown

NAME_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9_-]{0,63}")

_TOP_KEYS = (
    "cips", "name", "summary", "space", "admissible", "drift", "timing", "regeneration",
    "trajectory", "window", "claims", "sos", "dynamics", "risk",
)  # fmt: skip
_TOP_REQUIRED = {
    "cips": f"cips: {FORMAT_VERSION}",
    "name": "name: my-system",
    "space": "space: {coordinates: [gap]}",
    "admissible": "admissible: [gap >= 3]",
    "timing": "timing: {sample_period: 0.3, latency: 0.1}",
    "regeneration": "regeneration: {reset: {gap: 20}}",
    "window": "window: 100",
}


def _version(node: YNode, ctx: _Context) -> int:
    ctx.visit("cips", node)
    value, text = _number(node, "cips", str(FORMAT_VERSION))
    if value.denominator != 1 or value < 1:
        raise SpecError(
            f"{quoted(text)} is not a format version",
            node.location,
            "cips",
            f"Write 'cips: {FORMAT_VERSION}'.",
        )
    if value != FORMAT_VERSION:
        raise SpecError(
            f"this file uses format version {value}, but this tool reads version {FORMAT_VERSION}",
            node.location,
            "cips",
            "Upgrade cips-verify, or rewrite the spec in version 1.",
        )
    return FORMAT_VERSION


def _name(node: YNode, ctx: _Context) -> str:
    ctx.visit("name", node)
    text = _scalar(node, "name", "name: my-system").text.strip()
    if not NAME_PATTERN.fullmatch(text):
        raise SpecError(
            f"{quoted(text)} is not a valid name: it must start with a letter and use only "
            "letters, digits, '_' and '-' (at most 64 characters), because it prefixes generated "
            "C names",
            node.location,
            "name",
            "Write e.g. 'name: v2v-platoon'.",
        )
    return text


def _summary(top: YMap, ctx: _Context) -> str:
    node = _optional(top, "summary")
    if node is None:
        return ""
    ctx.visit("summary", node)
    return _scalar(node, "summary", "summary: what this system is").text.strip()


def _derived(dynamics: DynamicsSpec, admissible: tuple[AdmissibleEntry, ...], space: SpaceSpec, reset: ResetSpec) -> Drift:
    """Without `drift:`, the drift is the bound the dynamics imply, so that every
    later stage (erosion, horizons, export, simulate) reads one drift. The bound is exact
    arithmetic on the spec alone (`model.dynamics`, imported here so that a spec without
    dynamics never loads it); `drift.dynamics` proves it again and gives its witness."""
    from ...model.dynamics import derive

    constraints = tuple(entry.constraint for entry in admissible)
    return derive(dynamics, constraints, space.norm, space.symbols, reset.point).drift()


def _risk(top: YMap, drift: Drift | None, admissible: tuple[AdmissibleEntry, ...], ctx: _Context) -> Fraction | None:
    """`risk`: the allowed probability that one life (a reset until the next regeneration
    takes effect) leaves A. Required with a brownian source, refused without one (a sure bound
    has no risk to allow); noise is read on the top-level drift only."""
    for i, entry in enumerate(admissible):
        if entry.drift is not None and entry.drift.brownian is not None:
            raise SpecError(
                "a brownian source in an admissible entry's own drift: noise moves the whole state",
                entry.drift.location,
                f"admissible[{i}].drift",
                "Put the brownian source in the top-level drift.",
            )
    node = _optional(top, "risk")
    noisy = drift is not None and drift.brownian is not None
    if node is None:
        if drift is not None and noisy:
            raise SpecError(
                "a drift with a brownian source needs 'risk'",
                drift.location,
                "risk",
                "Add e.g. 'risk: 0.01', the allowed probability that one life leaves A.",
            )
        return None
    ctx.visit("risk", node)
    if not noisy:
        raise SpecError(
            "'risk' applies only to a drift with a brownian source: every other drift bound is sure",
            node.location,
            "risk",
            "Remove 'risk', or add '{brownian: SIGMA}' to a 'combine: sum' drift.",
        )
    value, text = _number(node, "risk", "0.01")
    if not 0 < value < 1:
        raise SpecError(
            f"{_shown(text, value)} is not a probability strictly between 0 and 1",
            node.location,
            "risk",
            "Write the allowed probability that one life leaves A, e.g. 0.01.",
        )
    return value


def build_spec(top: YMap, source: str) -> Spec:
    """Validate the located tree of one spec file and build the `Spec`."""
    ctx = _Context(source)
    # A newer version may have new keys: say so before calling them unknown. Without `cips`,
    # the key check comes first so that a misspelt `cps:` gets its "did you mean".
    version_node = top.get("cips")
    if version_node is not None:
        _version(version_node, ctx)
    _check_keys(top, "", _TOP_KEYS, _TOP_REQUIRED)
    version = FORMAT_VERSION
    name = _name(_present(top, "name"), ctx)
    summary = _summary(top, ctx)
    space = _space(_required(top, "space", "space", ctx), ctx)
    variables = dict(zip(space.coordinates, space.symbols))
    admissible = _admissible(_required(top, "admissible", "admissible", ctx), variables, ctx)
    drift = None
    drift_node = _optional(top, "drift")
    dynamics = None
    dynamics_node = _optional(top, "dynamics")
    if dynamics_node is not None:
        ctx.visit("dynamics", dynamics_node)
        dynamics = _dynamics(dynamics_node, space.coordinates, ctx)
    if drift_node is not None:
        ctx.visit("drift", drift_node)
        drift = _drift(drift_node, "drift", ctx)
    elif dynamics is None:
        for i, entry in enumerate(admissible):
            if entry.drift is None:
                raise SpecError(
                    f"no drift bound for admissible[{i}] ({quoted(entry.constraint.text)})",
                    entry.constraint.location,
                    "drift",
                    "Add a top-level 'drift: {lipschitz: 8.5}', or give every admissible entry "
                    "its own: '- {constraint: ..., drift: {lipschitz: 8.5}}'.",
                )
    timing = _timing(_required(top, "timing", "timing", ctx), ctx)
    reset = _reset(_required(top, "regeneration", "regeneration", ctx), variables, ctx)
    trajectory = None
    trajectory_node = _optional(top, "trajectory")
    if trajectory_node is not None:
        ctx.visit("trajectory", trajectory_node)
        trajectory = _trajectory(trajectory_node, space.coordinates, ctx)
    if drift is None and dynamics is not None:
        drift = _derived(dynamics, admissible, space, reset)
    window = _window(_present(top, "window"), ctx)
    claims: tuple[Claim, ...] = ()
    claims_node = _optional(top, "claims")
    if claims_node is not None:
        ctx.visit("claims", claims_node)
        claims = _claims(claims_node, variables, ctx)
    risk = _risk(top, drift, admissible, ctx)
    sos = None
    sos_node = _optional(top, "sos")
    if sos_node is not None:
        ctx.visit("sos", sos_node)
        sos = _sos(sos_node, space.coordinates, ctx)
    return Spec(
        version=version,
        name=name,
        summary=summary,
        space=space,
        admissible=admissible,
        drift=drift,
        timing=timing,
        reset=reset,
        window=window,
        trajectory=trajectory,
        claims=claims,
        sos=sos,
        dynamics=dynamics,
        stated_drift=drift_node is not None,
        risk=risk,
        source=source,
        locations=tuple(ctx.locations),
    )
