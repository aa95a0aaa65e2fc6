"""The validated spec: what the engineer wrote, with exact numbers and parsed expressions.

This is the output of the loader and the input of `model.build`. Every number is a
`fractions.Fraction` (YAML `5.55` is 111/20, never a float) and every expression is a sympy
object produced by our whitelisting parser (`spec.expr`), never by `sympify`.

Symbols: coordinates are `sympy.Symbol(name, real=True)`; trajectories use the time since the
last reset `S`; moduli of continuity use the elapsed time `H`. Both names are reserved.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Literal

import sympy

from ..foundation.errors import Location

S = sympy.Symbol("s", real=True)  # time since the regeneration took effect (trajectories)
H = sympy.Symbol("h", real=True)  # elapsed time (moduli of continuity)
RESERVED_NAMES = frozenset({"s", "h", "sqrt", "max", "min", "abs"})

FORMAT_VERSION = 1

NormKind = Literal["euclidean", "max", "sum", "weighted"]
Relation = Literal[">=", "=="]
Combine = Literal["sum", "max", "orthogonal"]
TakesEffect = Literal["on_completion", "next_sample"]


@dataclass(frozen=True, slots=True)
class Constraint:
    """A closed polynomial constraint, normalised to `expr >= 0` or `expr == 0`.

    `gap >= 3` has expr `gap - 3`; `e <= 1.5` has expr `3/2 - e`. `text` is what was written,
    kept for messages and reports.
    """

    text: str
    expr: sympy.Expr
    relation: Relation
    location: Location | None


@dataclass(frozen=True, slots=True)
class Drift:
    """A drift bound as a modulus of continuity w(h) in the symbol `H` (correction E3).

    A Lipschitz bound L is the modulus `L*h`; `lipschitz` keeps L so reports can say so and the
    drift obligation can refute a claimed constant with a witness interval.
    """

    modulus: sympy.Expr
    lipschitz: Fraction | None
    text: str
    location: Location | None
    brownian: Fraction | None = None  # sigma of a sigma*W source summed in (docs/how-to/stochastic.md); w is the rest


@dataclass(frozen=True, slots=True)
class AdmissibleEntry:
    """One constraint of the admissible region A, optionally with its own drift (correction E5)."""

    constraint: Constraint
    drift: Drift | None = None


@dataclass(frozen=True, slots=True)
class NormSpec:
    kind: NormKind
    weights: tuple[tuple[Fraction, ...], ...] | None = None  # the matrix W of |x|_W = sqrt(x'Wx)


@dataclass(frozen=True, slots=True)
class SpaceSpec:
    coordinates: tuple[str, ...]
    symbols: tuple[sympy.Symbol, ...]
    norm: NormSpec
    units: tuple[tuple[str, str], ...] = ()  # (coordinate, unit) pairs, in coordinate order
    domain: tuple[Constraint, ...] = ()  # closed constraints making the space itself smaller


@dataclass(frozen=True, slots=True)
class TimingSpec:
    sample_period: Fraction  # dt > 0
    latency: Fraction  # L_reg >= 0
    takes_effect: TakesEffect = "on_completion"  # "next_sample": Alg 2 exactly as printed


@dataclass(frozen=True, slots=True)
class ResetSpec:
    """Where the regeneration operator R puts the certificate: a point or a closed set."""

    point: tuple[Fraction, ...] | None
    constraints: tuple[Constraint, ...]
    location: Location | None


@dataclass(frozen=True, slots=True)
class TrajectorySpec:
    """An explicit certificate trajectory C(s), one expression in `S` per coordinate."""

    components: tuple[sympy.Expr, ...]
    texts: tuple[str, ...]
    location: Location | None


@dataclass(frozen=True, slots=True)
class Claim:
    """A number the engineer already uses, to be proved or refuted."""

    kind: Literal["robust_region", "trigger_time"]
    constraints: tuple[Constraint, ...] = ()  # for robust_region
    value: Fraction | None = None  # for trigger_time
    location: Location | None = None


@dataclass(frozen=True, slots=True)
class SosSpec:
    """How to under-approximate constraints that have no exact erosion rule.

    The robust region of such a constraint becomes {x in box : q(x) >= 0}, where q is found by
    an SOS program of this degree and accepted only after an exact certificate check.
    """

    degree: int  # the certificate's degree (even); the constraint's own degree if larger
    box: tuple[tuple[Fraction, Fraction], ...]  # [lo, hi] per coordinate, in coordinate order
    location: Location | None = None


@dataclass(frozen=True, slots=True)
class Bounded:
    """A named quantity confined to a closed interval [lo, hi]: an input, a disturbance, or a
    state variable of the operating box."""

    name: str
    symbol: sympy.Symbol
    lo: Fraction
    hi: Fraction


@dataclass(frozen=True, slots=True)
class DynamicsSpec:
    """The system the certificate is read from: dx/dt = f(x, u, d), polynomial.

    `certificate` gives C(x), one polynomial in the state per coordinate (the state itself when
    the coordinates are state names). The drift bound it implies is
    L = sup |DC(x) f(x, u, d)| over the operating set {x : C(x) in A} n box n invariant and the
    input and disturbance boxes, in the space's norm (`model.dynamics`).
    """

    state: tuple[sympy.Symbol, ...]
    inputs: tuple[Bounded, ...]
    disturbances: tuple[Bounded, ...]
    flow: tuple[sympy.Expr, ...]  # f, one polynomial per state variable, in state order
    certificate: tuple[sympy.Expr, ...]  # C(x), one polynomial per coordinate, in coordinate order
    box: tuple[Bounded, ...]  # state bounds the user states (operating.box)
    invariant: tuple[Constraint, ...]  # closed constraints on the state the user states
    location: Location | None = None


@dataclass(frozen=True, slots=True)
class Spec:
    version: int
    name: str
    summary: str
    space: SpaceSpec
    admissible: tuple[AdmissibleEntry, ...]
    drift: Drift | None  # the global bound; None only when every entry carries its own
    timing: TimingSpec
    reset: ResetSpec
    window: Fraction
    trajectory: TrajectorySpec | None = None
    claims: tuple[Claim, ...] = ()
    sos: SosSpec | None = None  # the SOS path for non-convex constraints
    dynamics: DynamicsSpec | None = None  # the drift is derived from these
    stated_drift: bool = True  # False when `drift` is the bound derived from `dynamics`
    risk: Fraction | None = None  # allowed probability that one life leaves A; only with a brownian source
    source: str = "<string>"  # file name as given on the command line
    locations: tuple[tuple[str, Location], ...] = field(default=())  # dotted key path -> place

    def location_of(self, path: str) -> Location | None:
        """The place of a key such as `timing.latency` or `admissible[0]`, for reports."""
        for key, loc in self.locations:
            if key == path:
                return loc
        return None
