"""The specs the oracle reasons about, as plain exact data, and their YAML text.

A generated spec is an `OSpec`: halfspaces `a.x + b >= 0`, Euclidean (or the weighted norm's
own) balls and ball complements, a norm, an optional domain of halfspaces, one Lipschitz drift
bound per constraint (correction E5) or a shared one, the timing, a reset point and the claims.
`text` writes it in the README's spec format; everything is a Fraction, so the YAML is exact.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, replace
from fractions import Fraction

Vector = tuple[Fraction, ...]
Matrix = tuple[Vector, ...]


@dataclass(frozen=True, slots=True)
class Half:
    """a.x + b >= 0."""

    a: Vector
    b: Fraction


@dataclass(frozen=True, slots=True)
class Ball:
    """(x - c)^T S (x - c) <= rho2 (inside) or >= rho2 (a complement); S is I or the norm's M."""

    center: Vector
    rho2: Fraction
    inside: bool
    shape: Matrix


Set = Half | Ball


@dataclass(frozen=True, slots=True)
class Norm:
    kind: str  # euclidean | max | sum | weighted
    matrix: Matrix | None = None  # weighted only: |u| = sqrt(u^T M u)


@dataclass(frozen=True, slots=True)
class Entry:
    set: Set
    lipschitz: Fraction | None = None  # this constraint's own drift bound (E5); None: the shared one


@dataclass(frozen=True, slots=True)
class OSpec:
    coords: tuple[str, ...]
    norm: Norm
    entries: tuple[Entry, ...]
    lipschitz: Fraction | None  # the shared drift bound (None when every entry has its own)
    dt: Fraction
    latency: Fraction
    takes_effect: str  # on_completion | next_sample
    reset: Vector
    domain: tuple[Half, ...] = ()
    claim_region: tuple[Set, ...] | None = None
    claim_trigger: Fraction | None = None
    window: Fraction = Fraction(1000)

    @property
    def n(self) -> int:
        return len(self.coords)

    def drift(self, entry: Entry) -> Fraction:
        bound = entry.lipschitz if entry.lipschitz is not None else self.lipschitz
        assert bound is not None
        return bound

    def renamed(self, coords: tuple[str, ...]) -> "OSpec":
        return replace(self, coords=coords)


def identity(n: int) -> Matrix:
    return tuple(tuple(Fraction(int(i == j)) for j in range(n)) for i in range(n))


# -- YAML text -------------------------------------------------------------------------------


def number(v: Fraction) -> str:
    return str(v.numerator) if v.denominator == 1 else f"{v.numerator}/{v.denominator}"


def _terms(pairs: list[tuple[Fraction, str]], constant: Fraction) -> str:
    """c1*t1 + c2*t2 + ... + constant, with signs folded ('x - 1/2*y + 3')."""
    parts: list[str] = []
    for coeff, term in pairs:
        if coeff == 0:
            continue
        magnitude = abs(coeff)
        body = term if magnitude == 1 else f"{number(magnitude)}*{term}"
        parts.append(("- " if coeff < 0 else "+ ") + body)
    if constant != 0 or not parts:
        parts.append(("- " if constant < 0 else "+ ") + number(abs(constant)))
    out = " ".join(parts)
    return out[2:] if out.startswith("+ ") else "-" + out[2:]


def _offset(name: str, c: Fraction) -> str:
    if c == 0:
        return name
    return f"({name} - {number(c)})" if c > 0 else f"({name} + {number(-c)})"


def set_text(s: Set, coords: tuple[str, ...]) -> str:
    if isinstance(s, Half):
        lhs = _terms([(a, x) for a, x in zip(s.a, coords)], Fraction(0))
        return f"{lhs} >= {number(-s.b)}"
    n = len(coords)
    pairs = []
    for i in range(n):
        for j in range(i, n):
            coeff = s.shape[i][j] * (1 if i == j else 2)
            xi, xj = _offset(coords[i], s.center[i]), _offset(coords[j], s.center[j])
            pairs.append((coeff, f"{xi}**2" if i == j else f"{xi}*{xj}"))
    return f"{_terms(pairs, Fraction(0))} {'<=' if s.inside else '>='} {number(s.rho2)}"


def _scalar(value: object) -> str:
    if isinstance(value, Fraction):
        return number(value)
    if isinstance(value, int):
        return str(value)
    return json.dumps(str(value))


def text(spec: OSpec, name: str = "oracle-case") -> str:
    """The spec in the README's format (block YAML, constraints as double-quoted strings)."""
    c = spec.coords
    names = [json.dumps(x) for x in c]  # quoted: YAML would read a coordinate named false as a boolean
    lines = ["cips: 1", f"name: {name}", "space:", f"  coordinates: [{', '.join(names)}]"]
    if spec.norm.kind == "weighted":
        rows = ", ".join("[" + ", ".join(number(v) for v in row) + "]" for row in spec.norm.matrix or ())
        lines.append(f"  norm: {{weighted: [{rows}]}}")
    else:
        lines.append(f"  norm: {spec.norm.kind}")
    if spec.domain:
        lines.append("  domain:")
        lines += [f"    - {_scalar(set_text(d, c))}" for d in spec.domain]
    lines.append("admissible:")
    for e in spec.entries:
        body = _scalar(set_text(e.set, c))
        if e.lipschitz is None:
            lines.append(f"  - {body}")
        else:
            lines.append(f"  - {{constraint: {body}, drift: {{lipschitz: {number(e.lipschitz)}}}}}")
    if spec.lipschitz is not None:
        lines.append(f"drift: {{lipschitz: {number(spec.lipschitz)}}}")
    lines += [
        "timing:",
        f"  sample_period: {number(spec.dt)}",
        f"  latency: {number(spec.latency)}",
        f"  takes_effect: {spec.takes_effect}",
        "regeneration:",
        "  reset: {" + ", ".join(f"{x}: {number(v)}" for x, v in zip(names, spec.reset)) + "}",
        f"window: {number(spec.window)}",
    ]
    if spec.claim_region is not None or spec.claim_trigger is not None:
        lines.append("claims:")
        if spec.claim_region is not None:
            lines.append("  robust_region: [" + ", ".join(_scalar(set_text(s, c)) for s in spec.claim_region) + "]")
        if spec.claim_trigger is not None:
            lines.append(f"  trigger_time: {number(spec.claim_trigger)}")
    return "\n".join(lines) + "\n"
