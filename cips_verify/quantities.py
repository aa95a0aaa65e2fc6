"""The exact quantities a spec determines: radii, robust region, horizons, trigger times.

Computed once from the model with exact arithmetic (`horizon.first_crossing`); these are the
values the obligations then prove with the solver. Nothing here is reported as verified on
its own.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import sympy

from .horizon import Crossing, first_crossing
from .model import Model, Piece
from .model.erosion import NotExact
from .spec.types import S

if TYPE_CHECKING:
    from .sos.pieces import SosPiece


@dataclass(frozen=True, slots=True)
class Binding:
    """A crossing time and the admissible constraint that causes it (ERRATA E5)."""

    crossing: Crossing
    piece: int | None  # index into model.pieces; None when nothing ever binds (infinite)


@dataclass(frozen=True, slots=True)
class Quantities:
    radii: tuple[sympy.Expr, ...]  # r_i = w_i(dt + L_reg), per admissible constraint
    robust_region: tuple[sympy.Expr, ...] | None  # constraints >= 0; None if a piece has neither rule nor SOS set
    tau_star: Binding | None  # worst-case continuous horizon from the reset point
    tau_pieces: tuple[Crossing | None, ...]  # the same, per admissible constraint (ERRATA E5)
    tau_robust: Binding | None  # worst-case time to leave the robust region from the reset
    tau_dt: sympy.Rational | None  # first sample at which the reset can have left the robust region
    trigger_time: sympy.Expr | None  # tau_star - L_reg: the latest sound open-loop request
    trigger_sample: sympy.Rational | None  # the latest sample instant not after it
    min_inter_request: sympy.Rational | None  # closed loop: shortest time between two requests
    trajectory_exit: Binding | None  # exact first exit of the explicit trajectory from A
    sos: tuple["SosPiece", ...] = ()  # SOS inner sets of the pieces without an exact rule (issue 4)


def _earliest(candidates: list[tuple[Crossing, int]]) -> Binding | None:
    """The earliest crossing among pieces; None if any piece's crossing is unknown."""
    best: Binding = Binding(Crossing(None, None, None), None)
    for crossing, index in candidates:
        if crossing is None:
            return None
        if crossing.infinite:
            continue
        if best.crossing.infinite or crossing.exact.evalf(60) < best.crossing.exact.evalf(60):
            best = Binding(crossing, index)
    return best


def _horizon(model: Model, piece: Piece, radius_of_s: sympy.Expr) -> Crossing | None:
    """inf{s : the reset point is outside piece (-) radius(s)}: its worst-case exit time."""
    if model.reset_point is None:
        return None
    subs = dict(zip(model.symbols, model.reset_point))
    eroded = piece.eroded(radius_of_s)
    if eroded is None:
        return None
    crossings = [first_crossing(sympy.expand(e.subs(subs)), S) for e in eroded]
    if any(c is None for c in crossings):
        return None
    finite = [c for c in crossings if not c.infinite]
    if not finite:
        return Crossing(None, None, None)
    return min(finite, key=lambda c: c.exact.evalf(60))


def _sos_pieces(model: Model, radii: tuple[sympy.Expr, ...]) -> tuple["SosPiece", ...]:
    """Candidate inner sets for the pieces without an exact rule, when the spec asks for SOS.

    Imported here: only such specs load the SOS path (and, through it, cvxpy).
    """
    pending = [p for p in model.pieces if isinstance(p.erosion, NotExact)]
    if not pending or model.spec.sos is None:
        return ()
    from .sos.pieces import under_approximate

    return tuple(under_approximate(model, p, radii[p.index]) for p in pending)


def _robust_region(model: Model, sos: tuple["SosPiece", ...]) -> tuple[sympy.Expr, ...] | None:
    """The exact erosions, and for the other pieces their certified SOS inner sets (Def 3.2, E7)."""
    if not any(isinstance(p.erosion, NotExact) for p in model.pieces):
        return model.robust_region()
    inner = {s.index: s.constraints for s in sos}
    out: list[sympy.Expr] = []
    for piece in model.pieces:
        eroded = piece.eroded(model.radius(piece)) if not isinstance(piece.erosion, NotExact) else inner.get(piece.index)
        if not eroded:
            return None
        out.extend(e for e in eroded if e.free_symbols and e not in out)
    return tuple(out)


def derive(model: Model) -> Quantities:
    radii = tuple(model.radius(p) for p in model.pieces)
    sos = _sos_pieces(model, radii)
    robust = _robust_region(model, sos)
    tau_pieces = tuple(_horizon(model, p, p.modulus(S)) for p in model.pieces)
    tau_star = _earliest([(c, p.index) for c, p in zip(tau_pieces, model.pieces)])
    tau_robust = _earliest(
        [(_horizon(model, p, radii[p.index] + p.modulus(S)), p.index) for p in model.pieces]
    )
    dt = model.sample_period
    tau_dt = trigger = trigger_sample = min_gap = None
    if tau_robust is not None and not tau_robust.crossing.infinite:
        # the first sample k*dt with k*dt > tau_robust; sample 0 itself when the reset starts
        # outside the robust region (Axiom 1 then fails and says so)
        outside_at_reset = robust is not None and model.reset_point is not None and not all(
            e.subs(dict(zip(model.symbols, model.reset_point))) >= 0 for e in robust)
        tau_dt = sympy.Integer(0) if outside_at_reset else dt * (_floor(tau_robust.crossing.exact / dt) + 1)
        min_gap = dt * (_floor((model.effective_latency + tau_robust.crossing.exact) / dt) + 1)
    if tau_star is not None and not tau_star.crossing.infinite:
        trigger = sympy.expand(tau_star.crossing.exact - model.effective_latency)
        trigger_sample = dt * _floor(trigger / dt)
    exit_time = None
    if model.trajectory is not None:
        subs = dict(zip(model.symbols, model.trajectory))
        exit_time = _earliest(
            [(first_crossing(sympy.expand(p.expr.subs(subs)), S), p.index) for p in model.pieces]
        )
    return Quantities(radii, robust, tau_star, tau_pieces, tau_robust, tau_dt, trigger, trigger_sample, min_gap, exit_time, sos)


def _floor(value: sympy.Expr) -> int:
    """floor of an exact value; the result is re-proved wherever it matters."""
    if isinstance(value, sympy.Rational):
        return int(sympy.floor(value))
    return int(sympy.floor(sympy.N(value, 60)))
