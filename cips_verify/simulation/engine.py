"""The runtime engine: Alg 2 with correction E2 applied, and a fast way to run it closed loop.

The core, for anyone who needs the engine's exact decisions (the C export compares its generated
step function against it on the same trace):

    requests(samples, in_region, dt_ticks, latency_ticks) -> list[int]

`samples[n]` is the certificate read at tick n * dt_ticks, after any regeneration that has
completed by then was applied (E2: apply, then read; a stale value would re-trigger).
`in_region(sample)` is the policy's membership test. The result is the ticks at which a
regeneration is requested: at a sample outside the region, unless one is pending (E2: a
pending flag, else L_reg > dt requests at every tick). A request at tick k completes at
k + latency_ticks; it is no longer pending at a sample whose tick is at or after that. All time
is integer ticks (E2: with t accumulated in doubles, 0.3 + 0.3 + 0.3 - 0.6 < 0.3).

`run(policy, scenario, clock, arith)` closes the loop: the certificate's path restarts at every
regeneration (Axiom 1), so the request that follows a request at sample n depends on n alone.
The engine computes those successors for thousands of candidate n at once with numpy (float64
arrays, or exact `Rationals`), then walks from one request to the next. It makes exactly the
decisions `requests` makes on the samples it read (tested).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TypeVar

import numpy as np

from .arith import EXACT, Arith
from .clock import Clock
from .geometry import Admissible, Region
from .policies import ClosedLoop, Periodic, Policy, SelfTriggered
from .safety import Safety, Ties, TieTable, assess
from .scenarios import Scenario

T = TypeVar("T")

_ROWS = 4096  # candidate requests whose successors FLOAT computes per numpy batch
_WIDTH = 16  # samples searched per candidate in a batch; longer lives are searched on their own


def requests(samples: Sequence[T], in_region: Callable[[T], bool], dt_ticks: int, latency_ticks: int) -> list[int]:
    out: list[int] = []
    lands: int | None = None
    for n, sample in enumerate(samples):
        tick = n * dt_ticks
        if lands is not None and tick >= lands:
            lands = None  # Sub-step A first: the completed regeneration is applied
        if lands is None and not in_region(sample):
            out.append(tick)
            lands = tick + latency_ticks
    return out


@dataclass(frozen=True, slots=True, eq=False)
class Run:
    policy: Policy
    scenario: Scenario
    clock: Clock
    arith: str
    requests: np.ndarray  # ticks at which a regeneration was requested, in [0, T)
    starts: np.ndarray  # ticks at which each object took effect: 0, then each request's `Clock.lands`
    safety: Safety
    ties: Ties  # FLOAT: decisions re-made exactly, and where doubles alone disagree
    seconds: float

    @property
    def interventions(self) -> int:
        return len(self.requests)

    @property
    def steps(self) -> int:
        return self.clock.samples


class _Search:
    """First sample outside a closed-loop policy's region in an object's life, in bulk."""

    def __init__(self, scenario: Scenario, region: Region, clock: Clock, arith: Arith) -> None:
        self.scenario, self.region, self.clock, self.arith = scenario, region, clock, arith
        self.ties: list[TieTable] = []  # every re-decided reading, speculative ones included

    def _inside(self, starts: np.ndarray, ticks: np.ndarray) -> np.ndarray:
        values = self.scenario.positions(starts, ticks, self.arith)
        inside = np.array(np.broadcast_to(self.region.inside(values, self.arith), ticks.shape))
        if self.arith.exact:
            return inside
        near = np.broadcast_to(self.region.near_tie(values, self.arith), ticks.shape)
        if near.any():
            owners = np.broadcast_to(starts, ticks.shape)[near]
            exact = self.region.inside(self.scenario.positions(owners, ticks[near], EXACT), EXACT)
            self.ties.append(TieTable(owners, ticks[near], inside[near], np.asarray(exact, dtype=bool)))
            inside[near] = exact
        return inside

    def block(self, starts: np.ndarray, first: np.ndarray, width: int) -> np.ndarray:
        """Per row: the first sample index in [first, first + width) outside the region, or -1."""
        index = first[:, None] + np.arange(width)[None, :]
        valid = index < self.clock.samples
        ticks = np.where(valid, index * self.clock.sample, starts[:, None])  # past T: read nothing new
        outside = ~self._inside(starts[:, None], ticks) & valid
        found = outside.any(axis=1)
        return np.where(found, index[np.arange(len(first)), np.argmax(outside, axis=1)], -1)

    def find(self, start: int, first: int, width: int) -> int | None:
        """The first sample index from `first` on outside the region, for one life."""
        while first < self.clock.samples:
            hit = int(self.block(np.array([start]), np.array([first]), width)[0])
            if hit >= 0:
                return hit
            first += width
            width = min(2 * width, 1 << 16)
        return None


def _closed_loop(search: _Search, clock: Clock) -> list[int]:
    """Request sample indices; a request at sample n starts a life at n*dt + latency.

    The successors of `_ROWS` candidate requests are computed per numpy batch (in either number
    kind): when the last two lives had the same length l, the candidates are n, n + l, n + 2l,
    ... and the walk follows that steady state as far as it holds in one step (under the
    adversary: about one evaluation per sample); otherwise every sample from n on is a
    candidate in FLOAT, and only n in EXACT. A life longer than `_WIDTH` samples is searched on
    its own."""
    # samples from a request to the first one its regeneration is read at: the first at or after
    # the landing (E2), and never the request's own sample again (as in `requests`)
    lead = max(1, clock.first_sample(clock.latency))
    found: list[int] = []
    hit = search.find(0, 0, _WIDTH)
    known: dict[int, int] = {}
    lengths = (0, -1)
    while hit is not None:
        found.append(hit)
        n = hit
        if n not in known:
            stride = lengths[0] if lengths[0] == lengths[1] else 1
            # speculating on every sample costs an evaluation per sample: cheap in doubles, not in
            # exact arithmetic, which then searches the one life it needs
            count = _ROWS if stride > 1 or not search.arith.exact else 1
            rows = n + stride * np.arange(min(count, (clock.samples - 1 - n) // stride + 1), dtype=np.int64)
            successors = search.block(rows * clock.sample + clock.latency, rows + lead, _WIDTH)
            if stride > 1:  # follow the steady state as far as it holds, in one step
                broken = np.flatnonzero(successors[:-1] != rows[1:])
                last = int(broken[0]) if len(broken) else len(rows) - 1
                found.extend(rows[1 : last + 1].tolist())
                n = int(rows[last])
            known = dict(zip(rows.tolist(), successors.tolist()))
        hit = known[n]
        if hit < 0:
            hit = search.find(n * clock.sample + clock.latency, n + lead + _WIDTH, 2 * _WIDTH)
        if hit is not None:
            lengths = (hit - n, lengths[0])
    return found


def _read(ties: list[TieTable], starts: np.ndarray, found: np.ndarray, clock: Clock) -> TieTable:
    """The ties among readings the engine actually made: in a life, up to its request."""
    table = TieTable.join(ties)
    k = np.searchsorted(starts, table.owners)
    k = np.minimum(k, len(starts) - 1)
    until = np.append(found, clock.window)[k]
    keep = (starts[k] == table.owners) & (table.ticks <= until)
    return table.select(keep).unique()


def schedule(policy: Policy, scenario: Scenario, clock: Clock, arith: Arith) -> tuple[np.ndarray, TieTable]:
    """The request ticks a policy makes against a scenario over [0, T)."""
    if isinstance(policy, Periodic):
        return np.arange(0, clock.window, clock.ticks(policy.period), dtype=np.int64), TieTable.empty()
    if isinstance(policy, SelfTriggered):
        out: list[int] = []
        if policy.delay is not None:
            delay = clock.ticks_at_most(policy.delay)
            if delay + clock.completion <= 0:
                raise ValueError("a self-triggered delay of zero with zero latency never advances")
            tick = delay
            while tick < clock.window:  # each timer is set when the last regeneration takes effect
                out.append(tick)
                tick = clock.lands(tick) + delay
        return np.array(out, dtype=np.int64), TieTable.empty()
    assert isinstance(policy, ClosedLoop)
    search = _Search(scenario, policy.region, clock, arith)
    found = np.array(_closed_loop(search, clock), dtype=np.int64) * clock.sample
    starts = np.concatenate([[0], clock.lands(found)]).astype(np.int64)
    return found, _read(search.ties, starts, found, clock)


def run(policy: Policy, scenario: Scenario, a: Admissible, clock: Clock, arith: Arith) -> Run:
    began = time.perf_counter()
    found, ties = schedule(policy, scenario, clock, arith)
    starts = np.concatenate([[0], clock.lands(found)]).astype(np.int64)
    safety, more = assess(scenario, a, clock, starts, arith)
    return Run(policy, scenario, clock, arith.name, found, starts, safety, Ties.of(ties, more), time.perf_counter() - began)
