"""The exact certificate of one erosion claim, as plain data with a JSON form.

A certificate says: for every x with `region[k](x) >= 0` (all k) and every displacement u in
the closed ball |u| <= radius of the space's norm, the constraint g(x + u) >= 0 still holds.
Its evidence is a polynomial identity, in scaled variables x = center + halfwidth * y and
u = displacement * w,

    scale * g(x + u) = sum_m  prod(premises of m) * SOS_m  +  SOS_0,

where each SOS is given by exact Gram matrices over monomial bases (block-diagonal when the
set has symmetry). The premises are the region's constraints followed by the displacement
ball's (derived by the checker from the norm, never taken from the certificate).

This module is only the format: it imports nothing from cips_verify, so the checker in
`verify.py` (and the certificate re-checker) can read certificates without the code that
produced them (a checker that trusted that code would inherit its bugs).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from fractions import Fraction

FORMAT = "cips-verify/erosion-certificate/1"

Monomial = tuple[int, ...]
Terms = tuple[tuple[Monomial, Fraction], ...]  # a polynomial: sorted (exponents, coefficient)
Matrix = tuple[tuple[Fraction, ...], ...]


@dataclass(frozen=True, slots=True)
class ErosionClaim:
    """What an erosion certificate proves: region (all >= 0) plus |u| <= radius implies
    constraint(x + u) >= 0 (not a spec's `claims:` entry, which is `spec.types.Claim`)."""

    coordinates: tuple[str, ...]
    constraint: Terms  # g in the coordinates
    region: tuple[Terms, ...]  # the (inner) eroded set, each polynomial >= 0
    norm: str  # euclidean | weighted | max | sum (sum is bounded by the euclidean ball)
    radius: Fraction
    weights: Matrix | None = None  # for the weighted norm |u|^2 = u' W u


@dataclass(frozen=True, slots=True)
class Block:
    """One Gram block: sum_ab gram[a][b] * basis[a] * basis[b], PSD when the claim holds."""

    basis: tuple[Monomial, ...]  # exponents over the scaled variables (y_1..y_n, w_1..w_n)
    gram: Matrix


@dataclass(frozen=True, slots=True)
class Multiplier:
    """An SOS multiplying the product of some premises (indices: region, then displacement)."""

    premises: tuple[int, ...]
    blocks: tuple[Block, ...]


@dataclass(frozen=True, slots=True)
class Certificate:
    claim: ErosionClaim
    center: tuple[Fraction, ...]
    halfwidth: tuple[Fraction, ...]
    displacement: Fraction  # u = displacement * w
    scale: Fraction  # > 0
    multipliers: tuple[Multiplier, ...]
    sigma: tuple[Block, ...]
    method: str  # how it was found, for reports: "SOS degree 4 (CLARABEL)", "Lagrange identity"

    def to_json(self) -> str:
        return json.dumps(_encode(self), sort_keys=True, separators=(",", ":"))

    @staticmethod
    def from_json(text: str) -> "Certificate":
        return _decode(json.loads(text))


def terms(poly: dict[Monomial, Fraction]) -> Terms:
    """A coefficient dictionary as canonical Terms: sorted, zero coefficients dropped."""
    return tuple(sorted((m, Fraction(c)) for m, c in poly.items() if c != 0))


def _q(value: Fraction) -> str:
    return f"{value.numerator}/{value.denominator}" if value.denominator != 1 else str(value.numerator)


def _terms_out(t: Terms) -> list:
    return [[list(m), _q(c)] for m, c in t]


def _terms_in(data: list) -> Terms:
    return tuple((tuple(int(e) for e in m), Fraction(c)) for m, c in data)


def _matrix_out(m: Matrix) -> list:
    return [[_q(v) for v in row] for row in m]


def _matrix_in(data: list) -> Matrix:
    return tuple(tuple(Fraction(v) for v in row) for row in data)


def _blocks_out(blocks: tuple[Block, ...]) -> list:
    return [{"basis": [list(m) for m in b.basis], "gram": _matrix_out(b.gram)} for b in blocks]


def _blocks_in(data: list) -> tuple[Block, ...]:
    return tuple(Block(tuple(tuple(int(e) for e in m) for m in b["basis"]), _matrix_in(b["gram"])) for b in data)


def _encode(c: Certificate) -> dict:
    claim = c.claim
    return {
        "format": FORMAT,
        "claim": {
            "coordinates": list(claim.coordinates),
            "constraint": _terms_out(claim.constraint),
            "region": [_terms_out(t) for t in claim.region],
            "norm": claim.norm,
            "radius": _q(claim.radius),
            "weights": None if claim.weights is None else _matrix_out(claim.weights),
        },
        "center": [_q(v) for v in c.center],
        "halfwidth": [_q(v) for v in c.halfwidth],
        "displacement": _q(c.displacement),
        "scale": _q(c.scale),
        "multipliers": [{"premises": list(m.premises), "blocks": _blocks_out(m.blocks)} for m in c.multipliers],
        "sigma": _blocks_out(c.sigma),
        "method": c.method,
    }


def _decode(data: dict) -> Certificate:
    if data.get("format") != FORMAT:
        raise ValueError(f"not an erosion certificate of format {FORMAT!r}: format={data.get('format')!r}")
    cl = data["claim"]
    claim = ErosionClaim(
        coordinates=tuple(cl["coordinates"]),
        constraint=_terms_in(cl["constraint"]),
        region=tuple(_terms_in(t) for t in cl["region"]),
        norm=cl["norm"],
        radius=Fraction(cl["radius"]),
        weights=None if cl.get("weights") is None else _matrix_in(cl["weights"]),
    )
    return Certificate(
        claim=claim,
        center=tuple(Fraction(v) for v in data["center"]),
        halfwidth=tuple(Fraction(v) for v in data["halfwidth"]),
        displacement=Fraction(data["displacement"]),
        scale=Fraction(data["scale"]),
        multipliers=tuple(Multiplier(tuple(int(i) for i in m["premises"]), _blocks_in(m["blocks"])) for m in data["multipliers"]),
        sigma=_blocks_in(data["sigma"]),
        method=str(data["method"]),
    )
