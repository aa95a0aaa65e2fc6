"""Where the verdict of a spec can change as one parameter moves: the piecewise structure.

`check` decides a spec at one value. Which values prove is not an interval in general: the sample
grid enters through floor and ceil (the next_sample latency ceil(L_reg/dt)*dt, the sampled
horizon's floor(tau_robust/dt), the trigger floor(tau*/dt)*dt - L_reg), so a larger dt can prove
where a smaller one fails (README, "Time and takes_effect"). This module models the obligations
that depend on the parameter as exact inequalities, for the class where that model is exact:

  - no domain, and every admissible constraint has an exact erosion rule (then the distance to
    leaving A eroded by r is the distance to leaving A less r) and a Lipschitz drift L_i*h, so with
    b = dt + L_eff (L_eff = L_reg on completion, ceil(L_reg/dt)*dt with next_sample) the
    robust region is A eroded by L_i*b, the reset's robust horizon is tau* - b, and
    tau_dt = dt*(floor((tau* - b)/dt) + 1);
  - a claimed robust region is sound iff b <= its own horizon (the continuous horizon from the
    claimed region taken as a reset set: its distance to leaving A, over L);
  - tau* and those horizons are rational.

The conditions (`holds`) are: regeneration.axiom b < tau*; claims.robust_region b <= tau_c;
a feasible trigger (tau* - L_reg, or floor(tau*/dt)*dt - L_reg, at least 0); regeneration.latency
L_eff <= tau_dt; claims.trigger_time e(t_c) <= tau*; with --for lipschitz also L >= the slope of
a stated trajectory. Each is piecewise monotone, and `breakpoints` lists every value where one can
change (where a floor or ceil jumps, where a side crosses a bound), each of the form c/j or
c - j*dt for the spec's own constants c. Below a bound derived from the same inequalities
(`_uniform_dt`; for lipschitz in `_lipschitz`) every floor condition holds, so the list is finite. Nothing here is a verdict: the
pieces are decided by `check` (`proving`); the model says where to look, and a disagreement
between the two makes the result inexact.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from fractions import Fraction

import sympy

from ..model import build
from ..model.erosion import Erosion
from ..quantities.derive import derive
from ..spec.types import H, S, ResetSpec, Spec

MAX_BREAKPOINTS = 250  # each is a piece and borders two more, each decided by a full check; beyond, bisection


@dataclass(frozen=True, slots=True)
class Shape:
    """The constants of the model, at the spec's own values (see the module docstring)."""

    parameter: str
    next_sample: bool
    dt: Fraction
    latency: Fraction
    tau: Fraction  # tau* at the spec's own drift
    claim_horizon: Fraction | None  # the least horizon of a claimed robust region, or None
    triggers: tuple[Fraction, ...]  # claimed trigger times
    lipschitz: Fraction  # the spec's own Lipschitz constant (for --for lipschitz)
    slope: Fraction  # the least Lipschitz constant a stated trajectory needs (0 without one)


@dataclass(frozen=True, slots=True)
class Outside:
    """The spec is outside the class the model is exact for, and why."""

    reason: str


def _fraction(value) -> Fraction | None:
    """The exact rational, or None (a float is never read as one: it is a hint, not a value)."""
    if isinstance(value, Fraction | int) and not isinstance(value, bool):
        return Fraction(value)
    if isinstance(value, sympy.Basic) and value.is_Rational:
        return Fraction(int(value.p), int(value.q))
    return None


def _rate(modulus: sympy.Expr) -> Fraction | None:
    """L when the modulus is exactly L*h."""
    if not modulus.is_polynomial(H):
        return None
    poly = sympy.Poly(modulus, H)
    if poly.degree() != 1 or poly.coeff_monomial(1) != 0:
        return None
    return _fraction(poly.coeff_monomial(H))


def _tau(spec: Spec) -> Fraction | None | Outside:
    """The exact rational tau* of the spec (None: the reset never leaves A)."""
    q = derive(build(spec))
    if q.tau_star is None or q.robust_region is None or q.sos:
        return Outside("; ".join(q.notes) or "a horizon or robust region is not known exactly")
    if q.tau_star.crossing.infinite:
        return None
    found = _fraction(q.tau_star.crossing.exact)
    return found if found is not None else Outside(f"tau* = {q.tau_star.crossing.exact} is not rational")


def _claim_horizon(spec: Spec) -> Fraction | None | Outside:
    """min over the claimed robust regions of their horizon: the region as a reset set."""
    least: Fraction | None = None
    for claim in spec.claims:
        if claim.kind != "robust_region":
            continue
        as_reset = dataclasses.replace(spec, reset=ResetSpec(None, claim.constraints, claim.location), claims=(), trajectory=None)
        found = _tau(as_reset)
        if isinstance(found, Outside) or found is None:
            return Outside(
                "the claimed region's horizon is not known exactly"
                if found is not None
                else "a claimed region that never leaves A"
            )
        least = found if least is None else min(least, found)
    return least


def _slope(spec: Spec) -> Fraction | Outside:
    """The least L a stated trajectory obeys: |C'| for a trajectory linear in s."""
    if spec.trajectory is None:
        return Fraction(0)
    model = build(spec)
    slopes = []
    for c in spec.trajectory.components:
        if not c.is_polynomial(S) or sympy.Poly(c, S).degree() > 1:
            return Outside("a trajectory that is not linear in s: its least Lipschitz constant is not computed here")
        slopes.append(sympy.Poly(c, S).coeff_monomial(S))
    found = _fraction(model.norm.value(tuple(slopes)))
    return found if found is not None else Outside("the trajectory's slope is not rational")


def shape_of(spec: Spec, parameter: str) -> Shape | Outside:
    """The model's constants, or why the spec is outside its class."""
    if parameter == "threshold":
        return Outside("the threshold has its own rule")
    drifts = [e.drift or spec.drift for e in spec.admissible]
    if any(d is None or _rate(d.modulus) is None for d in drifts):
        return Outside("a drift that is not a Lipschitz constant (the model needs w(h) = L*h)")
    if spec.space.domain:
        return Outside("a domain: the horizons are distances inside it, not tau* - b")
    if not all(isinstance(p.erosion, Erosion) and p.erosion.exact for p in build(spec).pieces):
        return Outside("a constraint without an exact erosion rule")
    if parameter == "lipschitz" and (any(e.drift is not None for e in spec.admissible) or spec.dynamics is not None):
        return Outside("a constraint with its own drift, or a drift derived from dynamics")
    tau = _tau(spec)
    if isinstance(tau, Outside):
        return tau
    if tau is None:
        return Outside("tau* is infinite (the reset never leaves A)")
    horizon = _claim_horizon(spec)
    slope = _slope(spec) if parameter == "lipschitz" else Fraction(0)
    if isinstance(horizon, Outside):
        return horizon
    if isinstance(slope, Outside):
        return slope
    timing = spec.timing
    triggers = tuple(
        c.value for c in spec.claims if c.kind == "trigger_time" and c.value is not None
    )  # the parser gives each one
    own = spec.drift.lipschitz if spec.drift is not None and spec.drift.lipschitz is not None else Fraction(1)
    return Shape(
        parameter, timing.takes_effect == "next_sample", timing.sample_period, timing.latency, tau, horizon, triggers, own, slope
    )


@dataclass(frozen=True, slots=True)
class At:
    """The model's quantities at one value of the parameter."""

    dt: Fraction
    latency: Fraction
    effective: Fraction  # L_eff
    blind: Fraction  # b = dt + L_eff
    tau: Fraction
    claim_horizon: Fraction | None
    scale: Fraction  # tau and the claim horizon scale by own L / L (1 unless --for lipschitz)


def _ceil(x: Fraction) -> int:
    return -math.floor(-x)


def at(shape: Shape, p: Fraction) -> At:
    dt = p if shape.parameter == "dt" else shape.dt
    latency = p if shape.parameter == "latency" else shape.latency
    effective = dt * _ceil(latency / dt) if shape.next_sample else latency
    scale = shape.lipschitz / p if shape.parameter == "lipschitz" else Fraction(1)
    horizon = None if shape.claim_horizon is None else shape.claim_horizon * scale
    return At(dt, latency, effective, dt + effective, shape.tau * scale, horizon, scale)


def lands(shape: Shape, q: At, request: Fraction) -> Fraction:
    """e(t_r) (README, "Time and takes_effect")."""
    done = request + q.latency
    return q.dt * _ceil(done / q.dt) if shape.next_sample else done


def trigger(shape: Shape, q: At) -> Fraction:
    return (q.dt * math.floor(q.tau / q.dt) if shape.next_sample else q.tau) - q.latency


def tau_dt(q: At) -> Fraction:
    return q.dt * (math.floor((q.tau - q.blind) / q.dt) + 1)


def failing(shape: Shape, p: Fraction) -> tuple[str, ...]:
    """The conditions of the module docstring that fail at p (empty: the model says it proves)."""
    q = at(shape, p)
    out = []
    if not q.blind < q.tau:
        out.append("regeneration.axiom")
    if q.claim_horizon is not None and not q.blind <= q.claim_horizon:
        out.append("claims.robust_region")
    if trigger(shape, q) < 0:
        out.append("feasible")
    if q.blind < q.tau and not q.effective <= tau_dt(q):
        out.append("regeneration.latency")
    if any(lands(shape, q, t) > q.tau for t in shape.triggers):
        out.append("claims.trigger_time")
    if shape.parameter == "lipschitz" and p < shape.slope:
        out.append("drift.trajectory")
    return tuple(out)


def holds(shape: Shape, p: Fraction) -> bool:
    return not failing(shape, p)


@dataclass(frozen=True, slots=True)
class Breakpoints:
    """Every value where `holds` can change, sorted; `lowest` is the range's lower end (0), open
    for dt and lipschitz, closed for latency."""

    points: tuple[Fraction, ...]
    lower_closed: bool


def _uniform_dt(shape: Shape) -> Fraction | Outside:
    """delta such that on (0, delta] every floor or ceil condition holds; 0 when one fails for
    every dt (the proving set is then empty and needs no delta).
    On completion (b = L + dt, X = tau* - L): tau_dt = dt floor(X/dt) > X - dt, so
      L <= tau_dt for dt <= tau* - 2 L, and never when tau* < 2 L (tau_dt <= X < L);
    trigger and e(t) do not depend on dt, and b crosses each bound once (a point of its own).
    With next_sample (b in [L + dt, L + 2 dt), L_eff in [L, L + dt), e(t) in [t + L, t + L + dt),
    tau_dt in (tau* - b, tau* - b + dt]):
      L_eff <= tau_dt for dt <= (tau* - 2 L)/3 (never when tau* < 2 L);
      trigger >= 0 for dt <= tau* - L; e(t) <= tau* for dt <= tau* - t - L;
      b < tau* for dt <= (tau* - L)/2, b <= tau_c likewise (never when tau* <= L, tau_c <= L).
    A floor limit exactly balanced (tau* = 2 L, or with next_sample tau* = L or t + L) makes the
    proving values accumulate at 0 (the divisors of L, say), which this model does not resolve."""
    tau, latency = shape.tau, shape.latency
    floors = [(tau - 2 * latency, Fraction(1, 3) if shape.next_sample else Fraction(1))]
    bounds = []
    if shape.next_sample:
        floors += [(tau - latency, Fraction(1))] + [(tau - t - latency, Fraction(1)) for t in shape.triggers]
        marks = [tau] + ([shape.claim_horizon] if shape.claim_horizon is not None else [])
        bounds = [(m - latency, Fraction(1, 2)) for m in marks]
    if any(gap < 0 for gap, _ in floors) or any(gap <= 0 for gap, _ in bounds):
        return Fraction(0)
    if any(gap == 0 for gap, _ in floors):
        return Outside("a limit as dt -> 0 is exactly balanced (e.g. tau* = 2 L_reg): the proving values accumulate at 0")
    return min(gap * k for gap, k in floors + bounds)


def _dt_constants(shape: Shape) -> tuple[list[Fraction], list[Fraction]]:
    """The constants c whose quotients c/j are breakpoints in dt, and the points b crosses once.
    On completion: floor(X/dt) jumps at X/j and k dt crosses L at L/k; b = L + dt meets tau* at
    X and tau_c at tau_c - L. With next_sample: ceil(L/dt) jumps at L/j, floor(tau*/dt) at
    tau*/j, ceil((t + L)/dt) at (t + L)/j, and a side k dt crosses tau*, tau_c, L or t + L at
    its quotient by k."""
    tau, latency, horizon = shape.tau, shape.latency, shape.claim_horizon
    if not shape.next_sample:
        return [tau - latency, latency], [tau - latency] + ([horizon - latency] if horizon is not None else [])
    marks = [tau] + ([horizon] if horizon is not None else [])
    return [*marks, latency, *[t + latency for t in shape.triggers]], []


def _quotients(constants: list[Fraction], floor: Fraction) -> set[Fraction]:
    """c/j for every positive c and every j with c/j >= floor; c itself always."""
    out: set[Fraction] = set()
    for c in (c for c in constants if c > 0):
        out.add(c)
        if floor > 0:
            out |= {c / j for j in range(2, math.floor(c / floor) + 1)}
    return out


def breakpoints(shape: Shape) -> Breakpoints | Outside:
    """Every value where `holds` can change (see `Breakpoints`), at most MAX_BREAKPOINTS."""
    found = _breakpoints(shape)
    if isinstance(found, Breakpoints) and len(found.points) > MAX_BREAKPOINTS:
        return Outside(f"too many pieces ({len(found.points)} breakpoints) for a check on each")
    return found


def _breakpoints(shape: Shape) -> Breakpoints | Outside:
    tau, horizon = shape.tau, shape.claim_horizon
    marks = [tau] + ([horizon] if horizon is not None else [])
    if shape.parameter == "dt":
        delta = _uniform_dt(shape)
        if isinstance(delta, Outside):
            return delta
        constants, once = _dt_constants(shape)
        if _too_many(constants, delta):
            return Outside("too many pieces: the sample grid's breakpoints are too dense for an exhaustive search")
        return Breakpoints(tuple(sorted(_quotients(constants, delta) | {p for p in once if p > 0})), False)
    if shape.parameter == "latency":
        dt = shape.dt
        n = math.floor(tau / dt) + 2
        if n > MAX_BREAKPOINTS:
            return Outside("too many pieces: the sample period is small against tau*")
        points = {tau, tau - dt, *[m - dt for m in marks], *[tau - t for t in shape.triggers]}
        for j in range(n + 1):
            points |= {j * dt, tau - j * dt, *[j * dt - t for t in shape.triggers]}
        return Breakpoints(tuple(sorted(p for p in points if p >= 0)), True)
    return _lipschitz(shape)


def _too_many(constants: list[Fraction], floor: Fraction) -> bool:
    return floor > 0 and sum(max(c, Fraction(0)) / floor for c in constants) > MAX_BREAKPOINTS


def _lipschitz(shape: Shape) -> Breakpoints | Outside:
    """With L the parameter, tau*(L) = D/L (D = tau* times the spec's own L) and b, L_eff, dt are
    fixed: the conditions change at D/b, D_c/b, D/L_reg, D/e(t) (e(t) = t + L_reg, or on the
    grid), where floor(tau*/dt) jumps (D/(k dt)) and where floor((tau* - b)/dt) jumps
    (D/(b + k dt)), and at the trajectory's slope. Below delta = D/(b + L_eff + dt) every
    floor condition holds (tau_dt > tau* - b >= L_eff, floor(tau*/dt) dt > tau* - dt >= L_reg)."""
    q = at(dataclasses.replace(shape, parameter="dt"), shape.dt)  # the fixed b, L_eff, dt
    d = shape.tau * shape.lipschitz
    ends = [q.blind] + ([shape.latency] if shape.latency > 0 else [])
    marks = {d / e for e in ends}  # each condition without a floor changes once, wherever that is
    if shape.claim_horizon is not None:
        marks.add(shape.claim_horizon * shape.lipschitz / q.blind)
    marks |= {d / e for e in (lands(shape, q, t) for t in shape.triggers) if e > 0}
    if shape.slope > 0:
        marks.add(shape.slope)
    delta = d / (q.blind + q.effective + q.dt + shape.latency)
    n = math.floor((d / delta) / q.dt) + 2
    if n > MAX_BREAKPOINTS:
        return Outside("too many pieces: the sample period is small against tau*")
    grid = {d / (q.blind + k * q.dt) for k in range(n + 1)}
    if shape.next_sample:
        grid |= {d / (k * q.dt) for k in range(1, n + 1)}
    return Breakpoints(tuple(sorted(marks | {p for p in grid if p >= delta})), False)
