"""The exact quantities a spec determines: radii, robust region, horizons, trigger times.

Computed once from the model with exact arithmetic (`horizon.first_crossing`); these are the
values the obligations then prove with the solver. Nothing here is reported as verified on
its own.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import sympy

from .horizon import (
    INFINITE,
    Crossing,
    InexactDistance,
    Row,
    exact_sign,
    first_crossing,
    linear_program,
    meets_open,
    polyhedron_distance,
    row_value,
    sphere_distance,
)
from ..model import Model, Piece
from ..model import erosion
from ..model.erosion import NotExact, norm_ball
from ..model.shapes import Ellipsoid, Halfspace, Slab
from . import reset_sets
from ..foundation.errors import SpecError
from ..foundation.numbers import show
from ..spec.types import S

if TYPE_CHECKING:
    from .sos import SosHorizon
    from ..sos.pieces import SosPiece


@dataclass(frozen=True, slots=True)
class Binding:
    """A crossing time and the admissible constraint that causes it (correction E5)."""

    crossing: Crossing
    piece: int | None  # index into model.pieces; None when nothing ever binds (infinite)

    def binding_piece(self) -> int:
        """The index of the constraint a finite crossing binds (`_earliest` records one with
        each); asked of an infinite crossing, which binds none, it raises."""
        if self.piece is None:
            raise ValueError("an infinite horizon has no binding constraint")
        return self.piece


@dataclass(frozen=True, slots=True)
class Quantities:
    radii: tuple[sympy.Expr, ...]  # r_i = w_i(dt + L_reg), per admissible constraint
    robust_region: tuple[sympy.Expr, ...] | None  # constraints >= 0; None if a piece has neither rule nor SOS set
    tau_star: Binding | None  # worst-case continuous horizon from the reset point
    tau_pieces: tuple[Crossing | None, ...]  # the same, per admissible constraint (correction E5)
    tau_robust: Binding | None  # worst-case time to leave the robust region from the reset
    tau_dt: sympy.Rational | None  # first sample at which the reset can have left the robust region
    trigger_time: sympy.Expr | None  # the latest t_r with e(t_r) <= tau* (`latest_request`)
    trigger_sample: sympy.Rational | None  # the latest sample instant not after it
    min_inter_request: sympy.Rational | None  # closed loop: shortest time between two requests
    trajectory_exit: Binding | None  # exact first exit of the explicit trajectory from A
    sos: tuple["SosPiece", ...] = ()  # SOS inner sets of the pieces without an exact rule
    sos_horizons: tuple["SosHorizon", ...] = ()  # their certified exits from the reset
    notes: tuple[str, ...] = ()  # why a horizon is not known exactly (shown where it is reported unknown)
    start_outside: "StartOutside | None" = None  # the reset does not start in the interior of A: no horizon applies


@dataclass(frozen=True, slots=True)
class StartOutside:
    """Why no horizon from the reset applies: the worst case does not start inside A.

    `kind` is "empty" (A has no point: only the linear case is decided here), "domain" (the
    reset point is outside the space), "outside" (the reset point fails `piece` strictly),
    "boundary" (the reset point is on the boundary of A: tau* = 0, binding `piece`) or "set"
    (some point of the reset set is outside A or on its boundary: tau* = 0, binding `piece`).
    Then tau* = 0 by its definition (inf{s : c(s) not in A}), no request can take effect by
    it, and the horizons and the trigger are reported as not applicable, with this reason;
    regeneration.axiom refutes the reset with an exactly checked point.
    """

    kind: str
    piece: int | None = None


def _earliest(candidates: list[tuple[Crossing | None, int]]) -> Binding | None:
    """The earliest crossing among pieces; None if any piece's crossing is unknown."""
    best: Binding = Binding(Crossing(None, None, None), None)
    for crossing, index in candidates:
        if crossing is None:
            return None
        if crossing.infinite:
            continue
        if best.crossing.infinite or crossing.order() < best.crossing.order():
            best = Binding(crossing, index)
    return best


@dataclass(frozen=True, slots=True)
class Undetermined:
    """A horizon that is not computed exactly, and why (the obligations then say unknown)."""

    reason: str


def _horizon(model: Model, piece: Piece, offset: sympy.Expr) -> Crossing | Undetermined:
    """inf{s : the worst case from the reset can be outside piece (-) offset}: with offset 0 the
    piece's worst-case exit time, with offset r_i its exit from the piece's robust region.

    The worst case moves inside the space: with a domain, the reachable set at time s is
    {y in domain : |y - reset| <= w(s)}, so the exit time is sup{s : w(s) <= d} for d the
    distance from the reset to the points of the domain outside the set (the semantics of docs/theory.md:
    interior and boundary are relative to the space).
    """
    if model.reset_point is None:  # the worst reset of the set
        try:
            if len(model.symbols) == 1 and not reset_sets.polyhedral(model):
                return _worst_end(model, piece, offset)
            if model.domain:
                reset_sets.require_inside_domain(model, _rows(model, model.domain))
                if not _flat(piece):
                    raise InexactDistance(
                        f"the worst reset of a reset set inside a domain, for '{piece.constraint.text}' "
                        "(not linear), is not computed exactly"
                    )
                return _domain_horizon(model, piece, offset)
            return reset_sets.exit_time(model, piece, offset)
        except InexactDistance as why:
            return Undetermined(f"the horizon of '{piece.constraint.text}' from the reset set: {why}")
    if model.domain and (_flat(piece) or norm_ball(piece.shape, model.norm) is not None):
        try:
            return _domain_horizon(model, piece, offset)
        except InexactDistance as why:
            return Undetermined(f"the horizon of '{piece.constraint.text}' inside the domain: {why}")
    free = _free_horizon(model, model.reset_point, piece, offset)
    if not model.domain or isinstance(free, Undetermined) or free.exact is None:
        return free  # the domain only removes reachable points: an infinite horizon stays so
    try:
        if _ball_inside_domain(model, model.reset_point, piece.modulus(free.exact)):
            return free
    except InexactDistance as why:
        return Undetermined(f"the horizon of '{piece.constraint.text}' inside the domain: {why}")
    return Undetermined(
        f"the domain cuts the reachable ball before it leaves '{piece.constraint.text}', and the "
        "distance to a non-linear constraint within a domain is not computed exactly"
    )


def _worst_end(model: Model, piece: Piece, offset: sympy.Expr) -> Crossing:
    """On the line, the worst reset of the set is an end of one of its intervals
    (`reset_sets.line_ends`): the least of the ends' horizons, each as from a reset point; 0
    when an interval is not inside the piece. A point of the set outside the robust region is
    refused, as for a polyhedral set (regeneration.axiom decides it with its own witness)."""
    ends = reset_sets.line_ends(model, piece)
    if ends is None:
        return Crossing.at(sympy.Integer(0))
    found: list[Crossing] = []
    for end in ends:
        at = _horizon(replace(model, reset_point=(end,), reset_set=()), piece, offset)
        if isinstance(at, Undetermined):
            raise InexactDistance(at.reason)
        found.append(at)
    finite = [c for c in found if not c.infinite]
    if not finite:
        return INFINITE
    least = min(finite, key=Crossing.order)
    if offset != 0 and least.exact == 0:
        raise InexactDistance("a point of the reset set is outside the robust region (see regeneration.axiom)")
    return least


def _free_horizon(model: Model, reset: tuple[sympy.Rational, ...], piece: Piece, offset: sympy.Expr) -> Crossing | Undetermined:
    """The exit time in all of R^n: the reset's slack in piece (-) (offset + w(s))."""
    subs = dict(zip(model.symbols, reset))
    eroded = piece.eroded(offset + piece.modulus(S))
    if eroded is None:
        return Undetermined(f"'{piece.constraint.text}' has no exact erosion rule")
    # one simultaneous replacement of the coordinates (subs' pattern search found the same at several
    # times the cost, which grew with the number of constraints as sympy's cache overflowed)
    found = [first_crossing(sympy.expand(e.xreplace(subs)), S) for e in eroded]
    crossings = [c for c in found if c is not None]
    if len(crossings) < len(found):
        return Undetermined(
            f"the worst-case exit from '{piece.constraint.text}' is outside the exact class (polynomials, sqrt(s), max, min, abs)"
        )
    finite = [c for c in crossings if not c.infinite]
    if not finite:
        return INFINITE
    return min(finite, key=Crossing.order)


def _rows(model: Model, exprs: tuple[sympy.Expr, ...]) -> list[Row]:
    out = []
    for e in exprs:
        poly = sympy.Poly(e, *model.symbols)
        if poly.total_degree() > 1:
            raise InexactDistance(f"'{e}' is not linear")
        out.append((tuple(poly.coeff_monomial(x) for x in model.symbols), poly.coeff_monomial(1)))
    return out


def _flat(piece: Piece) -> bool:
    """A halfspace or a slab's inside: a piece whose complement is one or two open halfspaces."""
    return isinstance(piece.shape, Halfspace) or isinstance(piece.shape, Slab) and piece.shape.inside


def _faces(model: Model, piece: Piece) -> list[Row]:
    """The halfspaces a flat piece is the intersection of (a slab's two faces)."""
    if isinstance(piece.shape, Slab):
        return [(f.normal, f.offset) for f in piece.shape.faces]
    return _rows(model, (piece.expr,))


def _domain_horizon(model: Model, piece: Piece, offset: sympy.Expr) -> Crossing:
    """A flat piece (a halfspace g >= 0, or a slab's two faces) inside the domain D. Reachable
    sets compose in the convex D ({y in D : |y - x0| <= a + b} is the b-neighbourhood in D of
    the a-one), so the worst case can leave the piece's robust region by time s iff some point
    of P = D n {g <= 0} (for some face g) is within offset + w(s) of the reset:
    s = sup{s : w(s) <= dist(x0, P) - offset}, with P's distance exact (a polyhedron), and P
    taken as the closure of D n {g < 0} only when that is non-empty. From a reset set S the
    worst reset is the nearest: dist(S, P) (`reset_sets.polyhedra_distance`). That is the
    relative erosion (model.erosion.erode_in_domain); where the piece keeps the smaller R^n
    erosion (`exact=False`), its own region's exit is computed instead, so that the horizon is
    the one of the region reported.
    """
    domain = _rows(model, model.domain)
    shape = piece.shape
    if isinstance(shape, Ellipsoid) and (ball := norm_ball(shape, model.norm)) is not None:  # None for other shapes
        if model.reset_point is None:  # not from `_horizon`, which brings a reset set here only for a flat piece
            raise InexactDistance("the worst reset of a reset set for a ball of the norm inside a domain is not computed")
        return _domain_ball_horizon(model, model.reset_point, piece, shape, offset, domain, ball)
    if isinstance(piece.erosion, NotExact):  # not for a flat piece: a halfspace and a slab have their exact rules
        raise InexactDistance(f"'{piece.constraint.text}' has no exact erosion rule")
    if piece.erosion.exact:
        rows, reach = _faces(model, piece), offset
    else:
        rows, reach = _rows(model, tuple(e for e in piece.eroded_exactly(offset) if e.free_symbols)), sympy.Integer(0)
    distance = sympy.oo
    for row in rows:
        if meets_open(domain, row):
            flipped = (tuple(-a for a in row[0]), -row[1])
            distance = sympy.Min(distance, _distance_to(model, [*domain, flipped]))
    if distance == sympy.oo:
        return INFINITE
    found = first_crossing(sympy.expand(distance - reach - piece.modulus(S)), S)
    if found is None:
        raise InexactDistance("the modulus is outside the exact class")
    return found


def _distance_to(model: Model, rows: list[Row]) -> sympy.Expr:
    """From the reset point, or the nearest point of the (polyhedral) reset set, to {rows}."""
    if model.reset_point is not None:
        return polyhedron_distance(model.norm, model.reset_point, rows)
    return reset_sets.polyhedra_distance(model.norm, reset_sets.reset_rows(model), rows)


def _domain_ball_horizon(
    model: Model,
    reset: tuple[sympy.Rational, ...],
    piece: Piece,
    shape: Ellipsoid,
    offset: sympy.Expr,
    domain: list[Row],
    ball: tuple[tuple[sympy.Expr, ...], sympy.Expr],
) -> Crossing:
    """A ball of the norm |x - c| <= R (or its complement) inside the domain D: the reachable set
    at time s is {y in D : |y - x0| <= w(s)}, so the exit is sup{s : w(s) <= d} for d the
    distance from the reset to the points of D where the region is left
    (`horizon.sphere_distance`). The region is the piece's own R^n erosion (the one reported):
    the ball of radius R - offset (the complement's R + offset)."""
    centre, radius = ball
    leaving = shape.inside
    target = sympy.expand(radius - offset if leaving else radius + offset)
    if leaving and exact_sign(target) <= 0:
        return Crossing.at(sympy.Integer(0))
    distance = sphere_distance(model.norm, reset, centre, target, domain, leaving)
    if distance == sympy.oo:
        return INFINITE
    found = first_crossing(sympy.expand(distance - piece.modulus(S)), S)
    if found is None:
        raise InexactDistance("the modulus is outside the exact class")
    return found


def _ball_inside_domain(model: Model, reset: tuple[sympy.Rational, ...], radius: sympy.Expr) -> bool:
    """The reset's closed ball of this radius lies in the interior of the domain, so the domain
    removes nothing the worst case reaches before that radius (each face: slack > r |a|_*)."""
    return all(
        exact_sign(sympy.expand(row_value(row, reset) - radius * model.norm.dual(row[0]))) > 0
        for row in _rows(model, model.domain)
    )


def _note(found: Crossing | Undetermined, notes: list[str]) -> Crossing | None:
    if isinstance(found, Undetermined):
        if found.reason not in notes:
            notes.append(found.reason)
        return None
    return found


def _sos_pieces(model: Model, radii: tuple[sympy.Expr, ...]) -> tuple["SosPiece", ...]:
    """Candidate inner sets for the pieces without an exact rule, when the spec asks for SOS.

    Imported here: only such specs load the SOS path (and, through it, cvxpy).
    """
    pending = [p for p in model.pieces if isinstance(p.erosion, erosion.NotExact)]
    if not pending or model.spec.sos is None:
        return ()
    from ..sos.pieces import under_approximate

    return tuple(under_approximate(model, p, radii[p.index]) for p in pending)


def _sos_horizons(model: Model, sos: tuple["SosPiece", ...]) -> tuple["SosHorizon", ...]:
    """The certified exits from the reset point for the SOS pieces (`sos.horizons`)."""
    if not sos:
        return ()
    from .sos import horizon

    return tuple(horizon(model, model.pieces[sp.index], sp.constraints) for sp in sos)


def _sos_exit(found) -> Crossing | Undetermined:
    """A certified exit as the crossing its lower end stands for (a bracket, not an exact value)."""
    if found is None:
        return Undetermined("the constraint has no certified SOS inner set, so no sampled horizon")
    if isinstance(found, str):
        return Undetermined(found)
    return found.crossing


def _robust_region(model: Model, sos: tuple["SosPiece", ...]) -> tuple[sympy.Expr, ...] | None:
    """The exact erosions, and for the other pieces their certified SOS inner sets (Def 3.2, E7)."""
    if not any(isinstance(p.erosion, erosion.NotExact) for p in model.pieces):
        return model.robust_region()
    inner = {s.index: s.constraints for s in sos}
    out: list[sympy.Expr] = []
    for piece in model.pieces:
        eroded = piece.eroded(model.radius(piece)) if not isinstance(piece.erosion, erosion.NotExact) else inner.get(piece.index)
        if not eroded:
            return None
        out.extend(e for e in eroded if e.free_symbols and e not in out)
    return tuple(out)


def takes_effect(model: Model, request: sympy.Expr) -> sympy.Expr:
    """e(t_r): when a regeneration requested at t_r (seconds after the last one took effect)
    takes effect. On completion, t_r + L_reg; with `next_sample`, the first sample at or after
    the completion, ceil((t_r + L_reg)/dt)*dt: samples are the multiples of dt since the last
    regeneration took effect (correction E1; README, "timing")."""
    done = request + model.latency
    if model.spec.timing.takes_effect == "next_sample":
        return model.sample_period * _ceiling(done / model.sample_period)
    return done


def latest_request(model: Model, tau: sympy.Expr) -> sympy.Expr:
    """The largest t_r with e(t_r) <= tau (the worst case is still in the closed A when the
    regeneration takes effect): tau - L_reg on completion, floor(tau/dt)*dt - L_reg with
    `next_sample` (Thm 4.8 with corrections E1, E10)."""
    if model.spec.timing.takes_effect == "next_sample":
        return model.sample_period * _floor(tau / model.sample_period) - model.latency
    return sympy.expand(tau - model.latency)


def trigger_rule(model: Model) -> str:
    """`latest_request` as reports write it."""
    if model.spec.timing.takes_effect == "next_sample":
        return "floor(tau*/dt)*dt - L_reg"
    return "tau* - L_reg"


def derive(model: Model) -> Quantities:
    _require_start_at_reset(model)
    radii = tuple(model.radius(p) for p in model.pieces)
    _require_real(model, radii)
    sos = _sos_pieces(model, radii)
    robust = _robust_region(model, sos)
    outside = _start_outside(model)
    if outside is not None:
        return _without_horizons(model, radii, robust, sos, outside)
    notes: list[str] = []
    certified = _sos_horizons(model, sos)
    exits = {h.index: h for h in certified}
    tau_pieces = tuple(
        _note(_sos_exit(exits[p.index].admissible) if p.index in exits else _horizon(model, p, sympy.Integer(0)), notes)
        for p in model.pieces
    )
    tau_star = _earliest([(c, p.index) for c, p in zip(tau_pieces, model.pieces)])
    tau_robust = _earliest(
        [
            (_note(_sos_exit(exits[p.index].robust) if p.index in exits else _horizon(model, p, radii[p.index]), notes), p.index)
            for p in model.pieces
        ]
    )
    # an exact horizon of 0 (never an SOS bracket's lower end): the worst case leaves A at once
    at_once = next(
        (
            p.index
            for c, p in zip(tau_pieces, model.pieces)
            if p.index not in exits and c is not None and not c.infinite and c.exact == 0
        ),
        None,
    )
    if at_once is not None:
        kind = "boundary" if model.reset_point is not None else "set"
        return _without_horizons(model, radii, robust, sos, StartOutside(kind, at_once))
    dt = model.sample_period
    tau_dt = trigger = trigger_sample = min_gap = None
    if tau_robust is not None and not tau_robust.crossing.infinite:
        # the first sample k*dt with k*dt > tau_robust; sample 0 itself when the reset starts
        # outside the robust region (Axiom 1 then fails and says so)
        outside_at_reset = (
            robust is not None
            and model.reset_point is not None
            and not all(e.xreplace(dict(zip(model.symbols, model.reset_point))) >= 0 for e in robust)
        )
        tau_dt = sympy.Integer(0) if outside_at_reset else dt * (_floor(tau_robust.crossing.exact / dt) + 1)
        min_gap = dt * (_floor((model.effective_latency + tau_robust.crossing.exact) / dt) + 1)
    if tau_star is not None and not tau_star.crossing.infinite:
        trigger = latest_request(model, tau_star.crossing.exact)
        trigger_sample = dt * _floor(trigger / dt)
    return Quantities(
        radii=radii,
        robust_region=robust,
        tau_star=tau_star,
        tau_pieces=tau_pieces,
        tau_robust=tau_robust,
        tau_dt=tau_dt,
        trigger_time=trigger,
        trigger_sample=trigger_sample,
        min_inter_request=min_gap,
        trajectory_exit=_trajectory_exit(model),
        sos=sos,
        sos_horizons=certified,
        notes=tuple(notes),
    )


def _start_outside(model: Model) -> StartOutside | None:
    """The cases decided before any horizon: A empty (every constraint linear and the linear
    program over them infeasible), the reset point outside the domain or strictly outside a
    constraint of A, each by exact signs at the point. A reset on the boundary, or a reset set
    reaching it, shows as tau* = 0 once the horizons are computed (`derive`)."""
    try:
        rows = _rows(model, (*model.domain, *(p.expr for p in model.pieces)))
    except InexactDistance:
        rows = None  # a non-linear constraint: emptiness is wellformed.region's alone
    inside = model.reset_point is not None and rows is not None and all(row_value(r, model.reset_point) >= 0 for r in rows)
    if rows is not None and not inside and linear_program((0,) * len(model.symbols), rows)[0] == "infeasible":
        return StartOutside("empty")  # (a reset point inside every row is a point of A: no program needed)
    if model.reset_point is None:
        return None
    subs = dict(zip(model.symbols, model.reset_point))
    if any(_negative(d.xreplace(subs)) for d in model.domain):
        return StartOutside("domain")
    failing = next((p.index for p in model.pieces if _negative(p.expr.xreplace(subs))), None)
    return None if failing is None else StartOutside("outside", failing)


def _negative(value: sympy.Expr) -> bool:
    """value < 0, by its exact sign (not decided, or not real, counts as not negative: the
    horizons then say what they can)."""
    try:
        return exact_sign(sympy.expand(value)) < 0
    except InexactDistance:
        return False


def _without_horizons(
    model: Model,
    radii: tuple[sympy.Expr, ...],
    robust: tuple[sympy.Expr, ...] | None,
    sos: tuple["SosPiece", ...],
    outside: StartOutside,
) -> Quantities:
    """The quantities of a reset that does not start inside A: the radii and the robust region
    (erosion and sampling do not depend on the reset), no horizon, no trigger."""
    return Quantities(
        radii=radii,
        robust_region=robust,
        tau_star=None,
        tau_pieces=(None,) * len(model.pieces),
        tau_robust=None,
        tau_dt=None,
        trigger_time=None,
        trigger_sample=None,
        min_inter_request=None,
        trajectory_exit=_trajectory_exit(model),
        sos=sos,
        start_outside=outside,
    )


def _trajectory_exit(model: Model) -> Binding | None:
    """The explicit trajectory's exact first exit from A (None without a trajectory, or when
    some constraint's crossing is outside the exact class)."""
    if model.trajectory is None:
        return None
    subs = dict(zip(model.symbols, model.trajectory))
    return _earliest([(first_crossing(sympy.expand(p.expr.subs(subs)), S), p.index) for p in model.pieces])


def _require_real(model: Model, radii: tuple[sympy.Expr, ...]) -> None:
    """A modulus the spec stage could not test for all h (a sqrt of a sqrt) may still be
    undefined at the blind time; then no erosion radius exists, and that is bad input."""
    for piece, radius in zip(model.pieces, radii):
        if radius.is_real is False or radius.has(sympy.I, sympy.zoo, sympy.nan):
            raise SpecError(
                f"w(dt + L_reg) = w({show(model.blind_time)}) = {radius} is not a real number, so "
                f"'{piece.constraint.text}' has no erosion radius",
                piece.drift.location,
                "drift",
                "A modulus must be defined for every h >= 0; write e.g. 'max(0.55*h, 0.95*sqrt(h))'",
            )


def _require_start_at_reset(model: Model) -> None:
    """A trajectory is C(s) with s the time since the reset, so C(0) is the reset (a point of
    the reset set). One that starts elsewhere describes another life: its exit time would sit
    beside horizons and trigger claims it does not bound, so it is refused."""
    if model.trajectory is None:
        return
    start = tuple(sympy.radsimp(c.subs(S, 0)) for c in model.trajectory)
    if any(v.is_real is not True for v in start):
        return  # C is not real at 0: drift.trajectory refutes it with that instant
    shown = ", ".join(f"{x.name} = {show(v)}" for x, v in zip(model.symbols, start))
    if model.reset_point is not None:
        if all(sympy.simplify(a - b) == 0 for a, b in zip(start, model.reset_point)):
            return
        reset = ", ".join(f"{x.name} = {show(v)}" for x, v in zip(model.symbols, model.reset_point))
        wanted = f"the reset {reset}"
        example = f"{model.symbols[0].name}: {show(model.reset_point[0])} + (a displacement that is 0 at s = 0)"
    else:
        subs = dict(zip(model.symbols, start))
        if all(_holds_exactly(c.expr.subs(subs), c.relation) for c in model.reset_set):
            return
        wanted = "a point of the reset set"
        example = "a C(s) whose value at s = 0 satisfies every reset constraint"
    raise SpecError(
        f"C(0) is {shown}, not {wanted}: s is the time since the reset, so a trajectory starts there",
        None if model.spec.trajectory is None else model.spec.trajectory.location,
        "trajectory",
        f"Write it from the reset, e.g. '{example}', or remove 'trajectory'",
    )


def _holds_exactly(value: sympy.Expr, relation: str) -> bool:
    """`value >= 0` or `value == 0`, decided exactly; undecidable or not real counts as false."""
    value = sympy.simplify(value)
    if value == 0:
        return True
    try:
        return relation == ">=" and exact_sign(value) > 0
    except InexactDistance:
        return False


def _ceiling(value: sympy.Expr) -> int:
    return -_floor(-value)


def _floor(value: sympy.Expr) -> int:
    """floor of an exact value; the result is re-proved wherever it matters."""
    if isinstance(value, sympy.Rational):
        return int(sympy.floor(value))
    return int(sympy.floor(sympy.N(value, 60)))
