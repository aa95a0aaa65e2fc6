"""What the certificate does between regenerations: the scenarios the engine is run against.

Every scenario is memoryless in the sense of Axiom 1: once a regeneration takes effect at tick
`start`, the certificate's path depends only on `start` (and, for exogenous scenarios, on
absolute time), never on earlier objects. `positions(starts, at, arith)` gives it for whole
arrays of (start, tick) pairs at once, in either number kind, which is what lets the engine
vectorise the closed loop (see engine.py). `knots(starts, ends)` names extra instants, inside
objects' lives, at which clearance must be read because the path can turn there.

- `WorstCase`: from every reset, straight out along the fastest exit direction at the full
  drift bound, x0 + w(s) u: the path the horizons tau*, tau_dt are computed for.
- `Adversary`: against a closed-loop policy, it drives at the full bound toward the boundary of
  the policy's region, stops on it exactly at a sample (inside, closed: no request), then dives
  at the full bound while the engine cannot see it — the next sample, then the latency. Against a
  sound region it lands exactly on the boundary of A (E1 is tight in 1-D); against the paper's
  5.55 m it reproduces correction E1's trace (8.1, 5.55, 3.0, 2.15 m). Open-loop policies see
  nothing, so against them it is the worst case.
- `Trajectory`: the spec's explicit C(s) after every reset (for `uav_slam.yaml` the paper's
  UAV envelope max(0.55 s, 0.95 sqrt(s))), optionally scaled towards C(0) by a factor in
  [severity, 1] drawn per reset from the seed: milder realisations inside the envelope.
- `RandomDrift`: an exogenous drift velocity, piecewise constant between samples, admissible by
  construction, biased towards the exit; reproducible from its seed.
- `V2VBraking`: the paper's hard-braking event with stated kinematics (class docstring).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Protocol

import numpy as np
import sympy

from ..foundation.errors import SpecError
from ..quantities.horizon import first_crossing
from ..model import Model
from ..model.shapes import Halfspace
from ..quantities.derive import Quantities
from ..spec.types import H, S
from .arith import Arith, evaluate, exact_sign, rational
from .clock import Clock
from .rationals import Rationals
from .geometry import exit_direction, reset_of
from .policies import ClosedLoop, Policy

Pairs = tuple[np.ndarray, np.ndarray]
_NONE: Pairs = (np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64))


class Scenario(Protocol):
    @property
    def name(self) -> str: ...  # read-only: the scenarios are frozen dataclasses

    def positions(self, starts: np.ndarray, at: np.ndarray, arith: Arith) -> tuple[Any, ...]: ...

    def knots(self, starts: np.ndarray, ends: np.ndarray) -> Pairs: ...


def _elapsed(clock: Clock, starts: np.ndarray, at: np.ndarray, arith: Arith) -> Any:
    return arith.seconds(np.asarray(at) - np.asarray(starts), clock.quantum)


def _modulus(w: sympy.Expr, h: Any, arith: Arith) -> Any:
    return evaluate(w, {H: h}, arith)


@dataclass(frozen=True, slots=True)
class Ray:
    """x0 + lam * u: the reset point and a rational exit direction with |u| <= 1."""

    origin: tuple[Fraction, ...]
    direction: tuple[Fraction, ...]
    modulus: sympy.Expr  # w(h) of the constraint it exits

    def at(self, lam: Any, arith: Arith) -> tuple[Any, ...]:
        return tuple(arith.const(o) + lam * arith.const(u) for o, u in zip(self.origin, self.direction))


def ray(model: Model, q: Quantities) -> Ray:
    """Out of the binding constraint (the one with the earliest worst-case exit, correction E5)."""
    index = q.tau_star.piece if q.tau_star is not None and q.tau_star.piece is not None else 0
    piece = model.pieces[index]
    u = exit_direction(model, piece)
    for other in model.pieces:
        if other.drift.modulus == piece.drift.modulus:
            continue
        shape = other.shape
        approaches = not isinstance(shape, Halfspace) or exact_sign(sum(a * v for a, v in zip(shape.normal, u))) < 0
        if approaches:
            raise SpecError(
                f"the fastest way out of '{piece.constraint.text}' also approaches "
                f"'{other.constraint.text}', whose own drift bound it might exceed",
                other.constraint.location,
                f"admissible[{other.index}]",
                "Simulate per-constraint drift bounds only for constraints on separate coordinates",
            )
    return Ray(tuple(rational(v) for v in reset_of(model)), u, piece.drift.modulus)


@dataclass(frozen=True, slots=True)
class WorstCase:
    name: str
    clock: Clock
    path: Ray

    def positions(self, starts: np.ndarray, at: np.ndarray, arith: Arith) -> tuple[Any, ...]:
        return self.path.at(_modulus(self.path.modulus, _elapsed(self.clock, starts, at, arith), arith), arith)

    def knots(self, starts: np.ndarray, ends: np.ndarray) -> Pairs:
        return _NONE  # monotone along a ray: extremes at the ends of each life


@dataclass(frozen=True, slots=True)
class Adversary:
    name: str
    clock: Clock
    path: Ray
    stop: sympy.Expr  # lam at which the ray leaves the policy's region
    reach: int  # ticks the full bound needs to get there from the reset, rounded up

    def positions(self, starts: np.ndarray, at: np.ndarray, arith: Arith) -> tuple[Any, ...]:
        clock, w = self.clock, self.path.modulus
        dive = clock.sample * (-(-(np.asarray(starts) + self.reach) // clock.sample))
        stop = arith.const(self.stop)
        approach = arith.minimum(_modulus(w, _elapsed(clock, starts, at, arith), arith), stop)
        blind = _modulus(w, arith.seconds(np.maximum(np.asarray(at) - dive, 0), clock.quantum), arith)
        return self.path.at(arith.where(np.asarray(at) < dive, approach, stop + blind), arith)

    def knots(self, starts: np.ndarray, ends: np.ndarray) -> Pairs:
        return _NONE  # monotone along a ray


def worst_case(model: Model, q: Quantities, clock: Clock) -> WorstCase:
    return WorstCase("worst case", clock, ray(model, q))


def adversary(model: Model, q: Quantities, clock: Clock, policy: Policy) -> WorstCase | Adversary:
    path = ray(model, q)
    if not isinstance(policy, ClosedLoop):
        return WorstCase("adversary", clock, path)
    lam = sympy.Symbol("lam", real=True)
    point = {x: o + lam * u for x, o, u in zip(model.symbols, map(_sym, path.origin), map(_sym, path.direction))}
    found = [first_crossing(sympy.expand(c.subs(point)), lam) for c in policy.region.constraints]
    exits = [e for e in found if e is not None]
    if len(exits) != len(found):
        raise SpecError("the adversary cannot locate the policy's region boundary along its exit direction exactly")
    finite = [e.exact for e in exits if not e.infinite]
    if not finite:
        return WorstCase("adversary", clock, path)  # the region never stops it: it drives straight out
    stop = min(finite, key=lambda v: sympy.N(v, 40))
    reach = first_crossing(stop - path.modulus, H)
    if reach is None or reach.infinite:
        return WorstCase("adversary", clock, path)  # the drift bound never gets it there
    ticks = 0 if reach.exact == 0 else int(sympy.ceiling(reach.exact / _sym(clock.quantum)))
    return Adversary("adversary", clock, path, stop, ticks)


def _sym(value: Fraction) -> sympy.Rational:
    return sympy.Rational(value.numerator, value.denominator)


def _severity(seed: int, starts: np.ndarray, arith: Arith, low: Fraction) -> Any:
    """A factor in [low, 1] per reset tick, from a counter-based hash (splitmix64) of the seed and
    the tick, so the same reset gets the same factor in both number kinds."""
    golden = 0x9E3779B97F4A7C15
    z = np.atleast_1d(np.asarray(starts, dtype=np.uint64)) + np.uint64((seed + 1) * golden % 2**64)  # arrays wrap silently
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    bits = (z ^ (z >> np.uint64(31))) >> np.uint64(11)  # 53 bits: exact as a double too
    if arith.exact:
        unit = Rationals(bits, 1 << 53)
    else:
        unit = bits.astype(float) / float(1 << 53)
    return arith.const(low) + (1 - arith.const(low)) * unit


@dataclass(frozen=True, slots=True)
class Trajectory:
    name: str
    clock: Clock
    symbols: tuple[sympy.Symbol, ...]
    components: tuple[sympy.Expr, ...]  # C(s)
    severity: Fraction  # 1: the trajectory itself
    seed: int

    def positions(self, starts: np.ndarray, at: np.ndarray, arith: Arith) -> tuple[Any, ...]:
        s = _elapsed(self.clock, starts, at, arith)
        out = []
        factor = 1 if self.severity == 1 else _severity(self.seed, np.broadcast_to(starts, np.shape(at)), arith, self.severity)
        for c in self.components:
            origin = arith.const(c.subs(S, 0))
            out.append(origin + factor * (evaluate(c, {S: s}, arith) - origin))
        return tuple(out)

    def knots(self, starts: np.ndarray, ends: np.ndarray) -> Pairs:
        """Probes every dt/8 (a written trajectory can turn anywhere; it is read, not proved:
        check's horizon.trajectory proves its exit time)."""
        step = max(1, self.clock.sample // 8)
        counts = np.maximum((ends - starts - 1) // step, 0)
        owner = np.repeat(np.arange(len(starts)), counts)
        offset = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
        return starts[owner], starts[owner] + step * (offset + 1)


def trajectory(model: Model, clock: Clock, severity: Fraction, seed: int) -> Trajectory:
    if model.trajectory is None:
        raise SpecError(
            "the trajectory scenario needs a 'trajectory:' section in the spec",
            hint="Add one, or choose --scenario worst-case, adversary or random",
        )
    return Trajectory(
        "trajectory" if severity == 1 else f"trajectory (severity {severity}, seed {seed})",
        clock,
        model.symbols,
        model.trajectory,
        severity,
        seed,
    )


class RandomDrift:
    """Velocity piecewise constant between samples, each run of 1..8 samples either at the full
    rate along the exit direction (30%), still (15%), or random of norm <= the rate. The rate is
    the Lipschitz constant of every constraint's drift, or w(T)/(2T) for a modulus w, which no
    admissible path over [0, T] can beat (subadditivity: w(h) >= w(T) h / (T + h)). Coordinates
    bounded by the space's domain are clamped to it, which only shortens moves."""

    def __init__(self, model: Model, q: Quantities, clock: Clock, seed: int) -> None:
        self.name = f"random (seed {seed})"
        self.clock = clock
        path = ray(model, q)
        self.origin = path.origin
        self.bounds = _clamps(model)
        rate = min(_rate(p.drift, rational(model.window)) for p in model.pieces)
        rng = np.random.default_rng(seed)
        intervals = clock.first_sample(clock.window + clock.latency) + 2
        n = len(model.symbols)
        divisor = _norm_divisor(model)
        dt = clock.sample * clock.quantum
        steps: list[tuple[Fraction, ...]] = []
        while len(steps) < intervals:
            length = int(rng.integers(1, 9))
            kind = rng.random()
            if kind < 0.3:
                v = tuple(rate * u for u in path.direction)
            elif kind < 0.45:
                v = (Fraction(0),) * n
            else:
                speed = Fraction(int(rng.integers(0, 1001)), 1000)
                v = tuple(rate * speed * Fraction(int(c), divisor) for c in rng.integers(-1000, 1001, size=n))
            steps.extend([tuple(c * dt for c in v)] * length)
        moves = Rationals.of(steps[:intervals])  # displacement over each sample interval, exact
        self.exact_moves = moves
        self.exact_table = Rationals(
            np.vstack([np.zeros((1, n), dtype=int).astype(object), np.cumsum(moves.num, axis=0)]), moves.den
        )
        self.float_moves = moves.floats()
        self.float_table = self.exact_table.floats()

    def _displacement(self, at: np.ndarray, arith: Arith) -> list[Any]:
        """Cumulative displacement at ticks `at`: linear within each sample interval."""
        table, moves = (self.exact_table, self.exact_moves) if arith.exact else (self.float_table, self.float_moves)
        at = np.asarray(at)
        index = at // self.clock.sample
        part = at - index * self.clock.sample
        frac = Rationals(part, self.clock.sample) if arith.exact else part / self.clock.sample
        return [table[index, i] + moves[index, i] * frac for i in range(len(self.origin))]

    def positions(self, starts: np.ndarray, at: np.ndarray, arith: Arith) -> tuple[Any, ...]:
        now, then = self._displacement(at, arith), self._displacement(np.broadcast_to(starts, np.shape(at)), arith)
        out = []
        for i, (o, a, b) in enumerate(zip(self.origin, now, then)):
            x = arith.const(o) + a - b
            low, high = self.bounds[i]
            if low is not None:
                x = arith.maximum(x, arith.const(low))
            if high is not None:
                x = arith.minimum(x, arith.const(high))
            out.append(x)
        return tuple(out)

    def knots(self, starts: np.ndarray, ends: np.ndarray) -> Pairs:
        return _NONE  # linear between samples and resets, both of which are read


def _rate(drift: Any, window: Fraction) -> Fraction:
    if drift.lipschitz is not None:
        return drift.lipschitz
    value = sympy.N(drift.modulus.subs(H, _sym(window)) / (2 * _sym(window)), 30)
    return Fraction(int(value * 10**12), 10**12)  # rounded down: still admissible


def _norm_divisor(model: Model) -> int:
    """d with |c/d| <= 1 in the space's norm for every integer vector c with |c_i| <= 1000."""
    return 1000 * model.norm.cube_bound()


def _clamps(model: Model) -> list[tuple[Fraction | None, Fraction | None]]:
    bounds: list[list[Fraction | None]] = [[None, None] for _ in model.symbols]
    for d in model.domain:
        coefficients = [d.coeff(x) for x in model.symbols]
        used = [i for i, c in enumerate(coefficients) if c != 0]
        if len(used) != 1:
            raise SpecError(
                f"the random scenario clamps to the space's domain coordinate by coordinate; "
                f"'{d} >= 0' involves several coordinates"
            )
        i = used[0]
        edge = rational(-d.subs(model.symbols[i], 0) / coefficients[i])
        bounds[i][0 if coefficients[i] > 0 else 1] = edge
    return [(lo, hi) for lo, hi in bounds]


def random_drift(model: Model, q: Quantities, clock: Clock, seed: int) -> RandomDrift:
    return RandomDrift(model, q, clock, seed)


@dataclass(frozen=True, slots=True)
class V2VBraking:
    """The paper's V2V case study as kinematics (Sec 7.1; the paper does not state them).

    Leader and follower cruise at `speed` (25 m/s). At `brake_at` (0.6 s, the paper's instant)
    the leader brakes at `deceleration` (8 m/s^2) until it has shed `shed` m/s (the drift bound
    L: the closing speed then reaches exactly L and never exceeds it), and holds that speed.
    Between packets the follower holds the speed the leader had when the last packet was sent
    (the follower learns nothing else); when a packet takes effect, its controller restores the
    spec's reset gap, idealised as instantaneous as Axiom 1 and the spec's `reset` say. The
    initial object is a packet that landed at t = 0. The closing speed is never negative, so
    the gap only falls between packets: the clearance is read exactly at the left limits."""

    name: str
    clock: Clock
    reset_gap: Fraction
    speed: Fraction
    brake_at: Fraction
    deceleration: Fraction
    shed: Fraction

    def _braked(self, t: Any, arith: Arith) -> Any:
        duration = arith.const(self.shed / self.deceleration)
        return arith.minimum(arith.maximum(t - arith.const(self.brake_at), arith.const(0)), duration)

    def _leader(self, t: Any, arith: Arith) -> tuple[Any, Any]:
        """(position, speed) of the leader at time t."""
        a, v0 = arith.const(self.deceleration), arith.const(self.speed)
        tau = self._braked(t, arith)
        after = arith.maximum(t - arith.const(self.brake_at + self.shed / self.deceleration), arith.const(0))
        return v0 * t - a * tau * tau / 2 - arith.const(self.shed) * after, v0 - a * tau

    def positions(self, starts: np.ndarray, at: np.ndarray, arith: Arith) -> tuple[Any, ...]:
        q = self.clock.quantum
        t, e = arith.seconds(at, q), arith.seconds(starts, q)
        sent = arith.seconds(np.asarray(starts) - self.clock.latency, q)
        follower = self._leader(sent, arith)[1]
        leader_now, leader_then = self._leader(t, arith)[0], self._leader(e, arith)[0]
        return (arith.const(self.reset_gap) - ((t - e) * follower - (leader_now - leader_then)),)

    def knots(self, starts: np.ndarray, ends: np.ndarray) -> Pairs:
        return _NONE  # the gap is non-increasing within each life


def v2v(model: Model, clock: Clock) -> V2VBraking:
    piece = model.pieces[0]
    one_lower_bound = (
        len(model.symbols) == 1 and len(model.pieces) == 1 and isinstance(piece.shape, Halfspace) and piece.shape.normal[0] > 0
    )
    if not one_lower_bound or piece.drift.lipschitz is None:
        raise SpecError(
            "the v2v scenario needs a 1-D spec with one lower bound such as 'gap >= 3' "
            "and a Lipschitz drift bound (the worst-case closing speed)"
        )
    return V2VBraking(
        "V2V hard braking at 0.6 s",
        clock,
        rational(reset_of(model)[0]),
        Fraction(25),
        Fraction(3, 5),
        Fraction(8),
        piece.drift.lipschitz,
    )
