"""Horizons from a reset point for the constraints without an exact rule.

The worst case from the reset x0 at time s is the ball B(x0, w(s)); it leaves a closed set S
at sup{s : w(s) <= d} with d = dist(x0, outside S) (Def 3.4; corrections E8, E9). For a constraint
g >= 0 with an SOS inner set I = {q >= 0} n box, `distance.bracket` brackets d by exact
evidence, for S = {g >= 0} (tau*) and for the q part of I (tau_dt); the box faces of I are
halfspaces, whose distances are exact (slack / |e_i|_*). w is inverted exactly where
`horizon.first_crossing` can (polynomials in h and sqrt(h)) and its bracket taken outward, so

    tau_lo = w^-1(rho_lo) <= tau <= w^-1(rho_hi) = tau_hi.

In 1-D and in 2-D under a quadratic norm the distance is also found exactly where it is the
one candidate in the bracket (`_exact`); the exit time is then exact, and its 1e-13 bracket
is proved by nlsat in the obligations, not taken from here.

The lower ends are the ones safety uses (`quantities`: tau* = tau_lo for the trigger and the
export); the obligations (`obligations/sos_horizons.py`) re-check each end against its evidence.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING

import sympy

from .horizon import Crossing, exact_sign, first_crossing
from ..model import Model, Piece
from ..spec.types import S, SosSpec
from ..sos.polys import reduced, to_terms

if TYPE_CHECKING:  # numpy comes with the distance programs: loaded when a spec has an SOS share
    from ..sos.distance import Inside, Outside, Space

REACH = 2  # the search for an outside point reaches this many box diagonals from the reset


@dataclass(frozen=True, slots=True)
class Exit:
    """The certified exit of the worst case from one set: distance bracket and time bracket."""

    rho_lo: sympy.Rational  # the reset's (every reset's) rho_lo-ball is inside (evidence: `inside`, faces)
    rho_hi: sympy.Rational | None  # some drift within rho_hi gets outside (None: a box face is nearer)
    tau_lo: sympy.Expr
    tau_hi: sympy.Expr
    inside: Inside | None  # the SOS certificate at rho_lo (of g, or of q for the inner set)
    outside: Outside | None  # the exact witness drift at rho_hi
    reset: tuple[Fraction, ...] | None = None  # with a reset set: the witness's reset point, in the set
    face: sympy.Expr | None = None  # a reset point's nearest box face distance, when nearer than q's
    faces: tuple[Inside, ...] = ()  # with a reset set: each box face's certificate at rho_lo
    exact: Crossing | None = None  # in 2-D, the exact exit time and its 1e-13 bracket (`lagrange`)

    @property
    def upper(self) -> sympy.Expr:
        """The largest the exit time can be on this evidence: the exact value, or tau_hi."""
        return self.tau_hi if self.exact is None else self.exact.exact

    @property
    def crossing(self) -> Crossing:
        """The exact crossing where known; else one whose value is the safe lower end (a bracket)."""
        if self.exact is not None:
            return self.exact
        return Crossing(self.tau_lo, _down(self.tau_lo), _up(self.tau_hi))


@dataclass(frozen=True, slots=True)
class SosHorizon:
    index: int  # into model.pieces
    admissible: Exit | str  # the exit from {g >= 0}, or why it is not known
    robust: Exit | str | None  # the exit from the inner set; None without an inner set


def settings(model: Model) -> SosSpec:
    """The spec's `sos:` section: only a spec with one reaches the SOS horizons (`derive`)."""
    found = model.spec.sos
    if found is None:
        raise ValueError(f"{model.spec.source}: no 'sos' section, so no SOS horizon")
    return found


def space_of(model: Model) -> Space:
    from ..sos.distance import Space

    return Space(tuple(s.name for s in model.symbols), model.norm.kind, model.norm.sos_weights())


def horizon(model: Model, piece: Piece, inner: tuple[sympy.Expr, ...]) -> SosHorizon:
    """The certified exits of the worst case from the piece and from its inner set `inner`
    (q >= 0 first, then the box faces, as `sos.pieces` writes them; () without one)."""
    admissible = _exit(model, piece, piece.expr, ())
    robust = _exit(model, piece, inner[0], inner[1:]) if inner else None
    return SosHorizon(piece.index, admissible, robust)


def _exit(model: Model, piece: Piece, g: sympy.Expr, faces: tuple[sympy.Expr, ...]) -> Exit | str:
    from ..sos.distance import bracket, value

    terms = to_terms(g, model.symbols)
    if terms is None:
        return "the constraint has irrational coefficients"
    if model.domain:
        return "the distance to a non-linear constraint within a domain is not certified"
    reset = model.reset_point
    if reset is None:
        return _set_exit(model, piece, terms, faces)
    x0 = tuple(Fraction(int(v.p), int(v.q)) for v in reset)
    if value(terms, x0) <= 0:
        return "the reset is not strictly inside it (for an SOS inner set: an under-approximation, so no verdict)"
    simple = reduced(g, model.symbols)
    found = bracket(
        terms,
        x0,
        space_of(model),
        settings(model).degree,
        _reach(model),
        None if simple is None else to_terms(simple, model.symbols),
    )
    face = _nearest_face(model, reset, faces)
    repeated = (
        ""
        if simple is None
        else f"; it has a repeated factor, and its square-free form {simple} >= 0 has the "
        "same closure and a simple boundary: write it so"
    )
    if found.outside is None and face is None:
        return "no point outside it was found near the reset (an infinite horizon is not certified)" + repeated
    if found.refused:
        return f"the distance to it is not certified: {found.refused}"
    if found.inside is None:
        return (
            f"no SOS certificate of a ball around the reset inside it was found at degree "
            f"{settings(model).degree}, down to half the distance to the nearest point outside found"
            + (repeated or "; raise sos.degree")
        )
    lo = _q(found.inside.radius)
    hi = None if found.outside is None else _q(found.outside.radius)
    if face is not None and (hi is None or exact_sign(face - hi) < 0):
        # a box face is nearer than any point of {q < 0} we know: the exit is through it, exactly
        low = lo if exact_sign(face - lo) >= 0 else face
        return Exit(
            low, hi, invert(piece, low, down=True), invert(piece, face, down=False), found.inside, found.outside, face=face
        )
    exact = _exact(model, reset, piece, g, lo, hi) if not faces else None
    return Exit(lo, hi, invert(piece, lo, down=True), invert(piece, hi, down=False), found.inside, found.outside, exact=exact)


def _exact(
    model: Model, reset: tuple[sympy.Rational, ...], piece: Piece, g: sympy.Expr, lo: sympy.Rational, hi: sympy.Rational
) -> Crossing | None:
    """The exact exit time in 1-D (`_line_distance`) or in 2-D under a quadratic norm
    (`lagrange.exact_distance`), when the exact distance is the one candidate value in the
    certified bracket and w inverts exactly. Without it tau* is the bracket's lower end, and a
    trigger whose next sample lands exactly on tau* (tau* = 5 on a 0.1 s grid) is undecided."""
    if len(model.symbols) == 1:
        d = _line_distance(model, reset, g, lo, hi)
    elif len(model.symbols) == 2 and model.norm.is_quadratic:
        from ..sos.lagrange import exact_distance

        d = exact_distance(g, model.symbols, reset, space_of(model).weights, lo, hi)
    else:
        return None
    if d is None:
        return None
    found = first_crossing(sympy.expand(d - piece.modulus(S)), S)
    return None if found is None or found.infinite else found


def _line_distance(
    model: Model, reset: tuple[sympy.Rational, ...], g: sympy.Expr, lo: sympy.Rational, hi: sympy.Rational
) -> sympy.Expr | None:
    """dist(x0, {g < 0}) on a line, exactly: g(x0) > 0, so the nearest point of the closure of
    {g < 0} is a real root of g, and the distance is |root - x0| in the norm (any norm on R is a
    multiple of |.|). It is the one such value in the certified bracket [lo, hi]; two or more
    there (or none) give None, and the bracket stands. A root where g only touches 0 is a
    candidate too, which can only make the answer None, never wrong."""
    (x,), (x0,) = model.symbols, reset
    try:
        roots = sympy.Poly(g, x).real_roots()
    except (sympy.PolynomialError, NotImplementedError):  # no exact roots: the certified SOS bracket stands
        return None
    found: list[sympy.Expr] = []
    for root in roots:
        d = model.norm.value((sympy.expand(root - x0),))
        if exact_sign(d - lo) >= 0 and exact_sign(hi - d) >= 0 and all(exact_sign(d - f) != 0 for f in found):
            found.append(d)
    return found[0] if len(found) == 1 else None


def _set_exit(model: Model, piece: Piece, terms, faces: tuple[sympy.Expr, ...]) -> Exit | str:
    """The exit from a reset set: min over the set, by `region_distance` (the set's constraints
    are the certificate's region); each box face of an inner set by its own certificate at the
    same radius (a face nearer than q's exit is not certified here)."""
    from ..sos.region_distance import bracket as set_bracket
    from ..sos.region_distance import contained as set_contained

    if any(c.relation != ">=" for c in model.reset_set):
        return "a reset set with an equality constraint is not certified"
    read = [to_terms(c.expr, model.symbols) for c in model.reset_set]
    region = tuple(r for r in read if r is not None)
    if len(region) != len(read):
        return "the reset set has irrational coefficients"
    space, box, degree = space_of(model), settings(model).box, settings(model).degree
    found = set_bracket(terms, region, space, box, degree, _reach(model))
    if found.pair is None:
        return "no reset of the set with a drift outside it was found (an infinite horizon is not certified)"
    if found.refused:
        return f"the distance to it is not certified: {found.refused}"
    if found.inside is None:
        return "no SOS certificate that the set's balls stay inside it was found"
    certified = []
    for face in faces:
        face_terms = to_terms(face, model.symbols)
        if face_terms is None:  # a face of the rational box: only a malformed inner set has one
            return f"the box face {face} >= 0 has irrational coefficients"
        inside = set_contained(face_terms, region, space, box, found.inside.radius, 2)
        if inside is None:
            return f"the box face {face} >= 0 may be nearer to the reset set than the exit (not certified)"
        certified.append(inside)
    lo, hi = _q(found.inside.radius), _q(found.pair.outside.radius)
    return Exit(
        lo,
        hi,
        invert(piece, lo, down=True),
        invert(piece, hi, down=False),
        found.inside,
        found.pair.outside,
        found.pair.reset,
        faces=tuple(certified),
    )


def _q(v: Fraction) -> sympy.Rational:
    return sympy.Rational(v.numerator, v.denominator)


def invert(piece: Piece, radius: sympy.Expr, down: bool) -> sympy.Expr:
    """sup{s : w(s) <= radius}, exactly when rational, else the end of its bracket on the safe
    side (`down` for a lower bound)."""
    found = first_crossing(sympy.expand(radius - piece.modulus(S)), S)
    if found is None or found.exact is None:  # None or infinite
        raise ValueError(f"w(s) = {piece.modulus(S)} cannot be inverted at {radius}")
    if found.exact.is_Rational:
        return found.exact
    return found.lo if down else found.hi


def _nearest_face(model: Model, reset: tuple[sympy.Rational, ...], faces: tuple[sympy.Expr, ...]) -> sympy.Expr | None:
    """min over the box faces a.x + b >= 0 of (a.x0 + b) / |a|_*, exactly (x0 = `reset`)."""
    subs = dict(zip(model.symbols, reset))
    best = None
    for face in faces:
        poly = sympy.Poly(face, *model.symbols)
        normal = tuple(poly.coeff_monomial(s) for s in model.symbols)
        d = sympy.radsimp(face.subs(subs) / model.norm.dual(normal))
        if best is None or exact_sign(d - best) < 0:
            best = d
    return best


def _reach(model: Model) -> float:
    box = settings(model).box
    diagonal = sum(float(hi - lo) ** 2 for lo, hi in box) ** 0.5
    return REACH * diagonal


def _down(v: sympy.Expr) -> sympy.Rational:
    return v if v.is_Rational else Crossing.at(v).lo


def _up(v: sympy.Expr) -> sympy.Rational:
    return v if v.is_Rational else Crossing.at(v).hi
