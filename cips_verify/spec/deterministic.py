"""A command that models the drift as adversarial only (simulate, synthesize) refuses a spec with
a Brownian source: it would silently drop the noise and print the deterministic numbers (the
noisy V2V spec's region gap >= 6.4 instead of its chance-constrained 7.508). `check` proves such
specs (docs/how-to/stochastic.md)."""

from __future__ import annotations

import sympy

from ..foundation.errors import UsageError
from ..foundation.numbers import show
from .types import Spec


def require_deterministic(spec: Spec, command: str) -> None:
    if spec.risk is not None:
        raise UsageError(
            f"{spec.source}: {command} models adversarial drift only, and this spec has a brownian source "
            f"(risk {show(sympy.Rational(spec.risk))}): `cips-verify check` proves its chance constraints"
        )
