"""How close a run came to the boundary of A, and how often and how deep it left it.

The certificate is read at every sample, at every regeneration instant just before the
regeneration takes effect (the left limit: where a late regeneration shows), at the end of the
window, and at the scenario's own knots. Between readings the worst case and the adversary
move out along a ray and the random drift along straight segments, where halfspace and ball
slacks are monotone or concave, so the least clearance is at a reading (only an obstacle, a
ball complement, passed by a random segment could dip lower in between); the V2V gap only
falls within a life; a written trajectory is probed every dt/8 (its knots), and no more.
Clearance is the signed distance to the boundary of A in the space's norm (correction E10): negative outside, its depth. A violation is one excursion: a
maximal run of consecutive readings outside A.

In `EXACT` the minimum is found exactly (see geometry.Admissible); in `FLOAT` every reading
within the tie band of a constraint is re-decided exactly and recorded as a `Tie`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from .arith import EXACT, Arith, exact_sign
from .clock import Clock
from .geometry import Admissible
from .rationals import Rationals
from .scenarios import Scenario

_CHUNK = 1 << 18  # readings evaluated per numpy call in FLOAT


@dataclass(frozen=True, slots=True, eq=False)
class TieTable:
    """FLOAT readings within the tie band, as arrays: whose life, when, and both decisions."""

    owners: np.ndarray
    ticks: np.ndarray
    float_inside: np.ndarray
    exact_inside: np.ndarray

    @staticmethod
    def empty() -> "TieTable":
        none = np.zeros(0, dtype=np.int64)
        return TieTable(none, none, none.astype(bool), none.astype(bool))

    @staticmethod
    def join(tables: list["TieTable"]) -> "TieTable":
        if not tables:
            return TieTable.empty()
        return TieTable(
            *(np.concatenate([getattr(t, f) for t in tables]) for f in ("owners", "ticks", "float_inside", "exact_inside"))
        )

    def select(self, keep: np.ndarray) -> "TieTable":
        return TieTable(self.owners[keep], self.ticks[keep], self.float_inside[keep], self.exact_inside[keep])

    def unique(self) -> "TieTable":
        _, first = np.unique(np.stack([self.owners, self.ticks]), axis=1, return_index=True)
        return self.select(np.sort(first))


@dataclass(frozen=True, slots=True)
class Tie:
    """A reading where doubles alone decide membership differently from exact arithmetic."""

    tick: int
    kind: str  # "request": the policy's region; "admissible": A
    float_inside: bool


@dataclass(frozen=True, slots=True)
class Ties:
    """What FLOAT re-decided exactly: how many readings, and where doubles would differ."""

    near: int
    differing: tuple[Tie, ...]

    @staticmethod
    def of(requests: TieTable, admissible: TieTable) -> "Ties":
        differing = []
        for kind, table in (("request", requests), ("admissible", admissible)):
            odd = table.select(table.float_inside != table.exact_inside)
            differing += [Tie(int(k), kind, bool(f)) for k, f in zip(odd.ticks, odd.float_inside)]
        return Ties(len(requests.ticks) + len(admissible.ticks), tuple(sorted(differing, key=lambda t: t.tick)))


@dataclass(frozen=True, slots=True)
class Safety:
    clearance: Any  # minimum signed distance to the boundary of A (exact in EXACT)
    clearance_at: int  # tick of that reading
    binding: int  # index of the admissible constraint it is measured to
    violations: int  # excursions outside A
    readings: int

    @property
    def depth(self) -> Any:
        """The worst depth outside A (0 when A was never left)."""
        return -self.clearance if self.violations else 0


def readings(scenario: Scenario, clock: Clock, starts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(owner start, tick) of every reading, in time order; a left limit sorts before the
    regeneration that ends it. Lives follow one another, so each source is already in order
    and the three are merged, not sorted."""
    ticks = np.arange(clock.samples, dtype=np.int64) * clock.sample
    owner = starts[np.searchsorted(starts, ticks, side="right") - 1]
    ends = np.minimum(np.append(starts[1:], clock.window), clock.window)
    alive = starts < clock.window
    knot_owner, knot_tick = scenario.knots(starts[alive], ends[alive])
    owner, ticks = _merge((owner, ticks), (knot_owner, knot_tick), "right")
    return _merge((owner, ticks), (starts[alive], ends[alive]), "left")


def _merge(
    a: tuple[np.ndarray, np.ndarray], b: tuple[np.ndarray, np.ndarray], side: Literal["left", "right"]
) -> tuple[np.ndarray, np.ndarray]:
    """Merge b into a (both in time order); at equal ticks b goes first with side='left'."""
    if not len(b[1]):
        return a
    into = np.searchsorted(a[1], b[1], side=side) + np.arange(len(b[1]))
    rest = np.ones(len(a[1]) + len(b[1]), dtype=bool)
    rest[into] = False
    out = []
    for x, y in zip(a, b):
        merged = np.empty(len(rest), dtype=np.int64)
        merged[into], merged[rest] = y, x
        out.append(merged)
    return out[0], out[1]


def assess(scenario: Scenario, a: Admissible, clock: Clock, starts: np.ndarray, arith: Arith) -> tuple[Safety, TieTable]:
    owners, ticks = readings(scenario, clock, starts)
    ties: list[TieTable] = []
    if arith.exact:
        values = scenario.positions(owners, ticks, arith)
        slacks = a.region.slacks(values, arith)
        outside = np.logical_or.reduce([arith.sign(s) < 0 for s in slacks])
        clearance, index, binding = _exact_minimum(a, values, slacks, arith)
        at = int(ticks[index])
    else:
        outside = np.zeros(len(ticks), dtype=bool)
        best = (np.inf, 0, 0)
        for lo in range(0, len(ticks), _CHUNK):
            o, t = owners[lo : lo + _CHUNK], ticks[lo : lo + _CHUNK]
            out, stacked, tie = _float_chunk(scenario, a, o, t, arith)
            ties += [tie] if tie is not None else []
            outside[lo : lo + _CHUNK] = out
            j, i = np.unravel_index(np.argmin(stacked), stacked.shape)
            if stacked[j, i] < best[0]:
                best = (float(stacked[j, i]), int(t[i]), int(j))
        clearance, at, binding = best
    excursions = int(np.count_nonzero(outside & ~np.concatenate([[False], outside[:-1]])))
    return Safety(clearance, at, binding, excursions, len(ticks)), TieTable.join(ties)


def _float_chunk(
    scenario: Scenario, a: Admissible, owners: np.ndarray, ticks: np.ndarray, arith: Arith
) -> tuple[np.ndarray, np.ndarray, TieTable | None]:
    """Outside-A flags and distances (one row per constraint) of some readings in doubles;
    readings within the tie band get the exact decision and the exact distance, rounded."""
    values = scenario.positions(owners, ticks, arith)
    out = ~a.region.inside(values, arith)
    stacked = np.vstack([np.broadcast_to(a.distance(j, values, arith), ticks.shape) for j in range(len(a.distances))])
    near = a.region.near_tie(values, arith)
    if not near.any():
        return out, stacked, None
    exact_values = scenario.positions(owners[near], ticks[near], EXACT)
    inside = np.asarray(a.region.inside(exact_values, EXACT), dtype=bool)
    tie = TieTable(owners[near], ticks[near], ~out[near], inside)
    out[near] = ~inside
    for j in range(len(a.distances)):
        stacked[j, near] = EXACT.to_float(a.distance(j, exact_values, EXACT))
    return out, stacked, tie


def _exact_minimum(a: Admissible, values: tuple[Any, ...], slacks: list[Any], arith: Arith) -> tuple[Any, int, int]:
    """The exact minimum signed distance: per constraint the reading with the least slack (the
    slack orders readings like the distance does), then the least of those distances."""
    shape = np.broadcast_shapes(*(np.shape(v) for v in values))
    best: tuple[Any, int, int] | None = None
    for j, slack in enumerate(slacks):
        slack = arith.broadcast(slack, shape)
        i = slack.argmin() if isinstance(slack, Rationals) else _argmin(slack)
        point = tuple(arith.broadcast(v, shape)[np.unravel_index(i, shape)] for v in values)
        d = a.distance(j, point, EXACT)
        if best is None or exact_sign(best[0] - d) > 0:
            best = (d, i, j)
    if best is None:  # A has at least one constraint, so one slack per constraint
        raise ValueError("no constraint to take the minimum distance over")
    return best


def _argmin(values: np.ndarray) -> int:
    flat = values.ravel()
    index = 0
    for i in range(1, len(flat)):
        if exact_sign(flat[i] - flat[index]) < 0:
            index = i
    return index
