"""Spec -> Model: exact numbers to sympy, shapes recognised, erosions prepared.

Only checks that make the later stages meaningless are raised here as `SpecError` (a weight
matrix that is not positive definite, an equality in A, a nonlinear domain); everything that is
a property of the system is an obligation with a verdict.
"""

from __future__ import annotations

import dataclasses
from fractions import Fraction

import sympy

from ..foundation.errors import SpecError
from ..spec.types import SosSpec, Spec
from .erosion import NotExact, erode_in_domain
from .model import R, Model, Piece
from .norms import Norm
from .redundant import binding
from .shapes import Halfspace, bounding_box, classify

DEFAULT_SOS_DEGREE = 4  # the degree the SOS path takes when the spec has no `sos:` key


def rational(value: Fraction) -> sympy.Rational:
    return sympy.Rational(value.numerator, value.denominator)


def build(spec: Spec) -> Model:
    original = spec
    symbols = spec.space.symbols
    norm = Norm.from_spec(spec.space.norm, len(symbols))
    if not norm.is_definite():
        raise SpecError(
            "the weight matrix is not positive definite, so it does not define a norm",
            spec.location_of("space.norm"),
            "space.norm",
            "Use a symmetric matrix whose leading principal minors are all positive, e.g. [[2, 0], [0, 1]]",
        )
    domain, faces = [], []
    for c in spec.space.domain:
        face = classify(c.expr, symbols)
        if c.relation != ">=" or not isinstance(face, Halfspace):
            raise SpecError(
                f"'{c.text}' must be a linear inequality: the space is cut down by halfspaces only, "
                "so that it stays convex and boundaries are relative to it",
                c.location,
                "space.domain",
                "Write bounds such as 'e >= 0'",
            )
        domain.append(c.expr)
        faces.append(face)
    rows = tuple((face.normal, face.offset) for face in faces)
    shapes, drifts = [], []
    for index, entry in enumerate(spec.admissible):
        c = entry.constraint
        if c.relation == "==":
            raise SpecError(
                f"'{c.text}' is an equality: it leaves A without interior, so no robust region exists (correction E6)",
                c.location,
                f"admissible[{index}]",
                "Describe A by closed inequalities with '<=' or '>='",
            )
        drift = entry.drift or spec.drift
        if drift is None:
            raise SpecError(
                "no drift bound applies to this constraint",
                c.location,
                f"admissible[{index}]",
                "Add a top-level 'drift: {lipschitz: ...}' or give this entry its own drift",
            )
        shapes.append(classify(c.expr, symbols))
        drifts.append(drift)
    kept, implied = binding(spec, tuple(shapes))
    if implied:  # the model's spec is A's binding constraints: pieces and entries share their indices
        spec = dataclasses.replace(spec, admissible=tuple(spec.admissible[i] for i in kept))
    pieces = []
    for index, entry in enumerate(spec.admissible):
        shape = shapes[kept[index]]
        pieces.append(Piece(index, entry.constraint, shape, drifts[kept[index]], erode_in_domain(shape, norm, symbols, R, rows)))
    dt = rational(spec.timing.sample_period)
    latency = rational(spec.timing.latency)
    effective = latency
    if spec.timing.takes_effect == "next_sample":
        effective = dt * sympy.ceiling(latency / dt)
    spec = _with_sos(spec, tuple(pieces), symbols)
    reset_point = None
    if spec.reset.point is not None:
        reset_point = tuple(rational(v) for v in spec.reset.point)
    return Model(
        spec=spec,
        symbols=symbols,
        norm=norm,
        domain=tuple(domain),
        pieces=tuple(pieces),
        implied=tuple((original.admissible[i.index].constraint, original.admissible[i.by].constraint) for i in implied),
        sample_period=dt,
        latency=latency,
        effective_latency=sympy.Rational(effective),
        reset_point=reset_point,
        reset_set=spec.reset.constraints if reset_point is None else (),
        trajectory=spec.trajectory.components if spec.trajectory else None,
        window=rational(spec.window),
    )


def _with_sos(spec: Spec, pieces: tuple[Piece, ...], symbols: tuple[sympy.Symbol, ...]) -> Spec:
    """The spec with the SOS settings the pipeline uses.

    A constraint without an exact erosion rule takes the SOS path by itself when A is shown to
    be bounded: degree 4 and the box that provably holds A (`shapes.bounding_box` of each
    constraint, intersected: A lies in every one of them). The spec's own `sos:` key overrides
    both; without a key and without a box, nothing changes and erosion.sos says what to add.
    The settings are carried as the spec's `sos` because every SOS stage reads them there.
    """
    if spec.sos is not None or not any(isinstance(p.erosion, NotExact) for p in pieces):
        return spec
    boxes = [b for b in (bounding_box(p.expr, symbols) for p in pieces) if b is not None]
    if not boxes:
        return spec
    box = tuple((max(b[i][0] for b in boxes), min(b[i][1] for b in boxes)) for i in range(len(symbols)))
    if any(lo >= hi for lo, hi in box):
        return spec  # A is empty: wellformed.region says so
    fractions = tuple((Fraction(int(lo.p), int(lo.q)), Fraction(int(hi.p), int(hi.q))) for lo, hi in box)
    return dataclasses.replace(spec, sos=SosSpec(DEFAULT_SOS_DEGREE, fractions))
