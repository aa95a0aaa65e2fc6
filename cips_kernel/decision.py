"""What the kernel derives from a spec: each obligation's decision and the quantities behind it.

A `Decision` is proved, refuted, or None: the kernel has no rule for this statement and says
why (never a guess). `Derived` collects them with the radii, the robust region's shares and the
exact quantities (tau*, tau_dt, the trigger ...), or their certified brackets.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

from .poly import Poly
from .surd import Exact, Surd


@dataclass(frozen=True, slots=True)
class Decision:
    verdict: str | None  # "proved", "refuted", or None: not re-derived
    reason: str


@dataclass(slots=True)
class Derived:
    radii: list[Fraction | Surd] = field(default_factory=list)
    region: list[tuple[Poly, str]] = field(default_factory=list)  # (share >= 0, where from)
    quantities: dict[str, Exact] = field(default_factory=dict)
    binding: str | None = None
    decisions: dict[str, Decision] = field(default_factory=dict)
    # quantity: (lo, hi) when only bracketed
    brackets: dict[str, tuple[Fraction | Surd, Fraction | Surd]] = field(default_factory=dict)
    unshared: list[int] = field(default_factory=list)  # constraints without a robust share
    never: list[int] = field(default_factory=list)  # constraints the domain never lets the certificate violate
    refused: list[tuple[str, str]] = field(default_factory=list)  # (stated quantity, why it does not follow)
    needs: tuple[str, ...] = ()  # the held queries its brackets rest on (`brackets`)
