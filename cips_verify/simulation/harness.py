"""From a spec to runs: the model and quantities, the policies, one clock, one scenario per policy.

This is where the simulation meets the pipeline, in order: `prepare` builds the model and its
exact quantities (`quantities.derive`), `policies` turns them into the five schedules, `simulate`
runs each against its scenario on a shared clock (so every policy sees the same time grid) and
`replay` runs closed-loop policies on a recorded trace.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import numpy as np
import sympy

from ..pipeline import require_feasible
from ..foundation.errors import SpecError, UsageError
from ..model import Model, build
from ..quantities.derive import Quantities, derive
from ..spec.deterministic import require_deterministic
from ..spec.types import Spec
from .arith import EXACT, Arith
from .clock import Clock
from .engine import Run, requests, run
from .geometry import Admissible, Region, admissible
from .policies import ClosedLoop, Periodic, Policy, SelfTriggered, canonical, heuristic, periodic, published, self_triggered
from .safety import Ties, assess
from .rationals import Rationals
from .scenarios import Scenario, adversary, random_drift, trajectory, v2v, worst_case


@dataclass(frozen=True, slots=True)
class Setup:
    model: Model
    quantities: Quantities
    admissible: Admissible


def prepare(spec: Spec) -> Setup:
    require_deterministic(spec, "simulate")
    model = build(spec)
    if model.reset_point is None:
        raise SpecError(
            "the simulation needs a reset point, not a reset set: it must know where each regeneration puts the certificate",
            spec.reset.location,
            "regeneration.reset",
            "Write the reset as a point, e.g. 'reset: {gap: 20}'",
        )
    q = derive(model)
    require_feasible(model, q)
    return Setup(model, q, admissible(model))


def policies(setup: Setup, period: Fraction, thresholds: tuple[sympy.Expr, ...] = ()) -> list[Policy]:
    """The paper's baselines in its Table 1 order, then the policy it argues against (E1)."""
    model, q = setup.model, setup.quantities
    out: list[Policy] = [periodic(model, q, period), self_triggered(model, q)]
    if thresholds:
        out.append(heuristic(model, thresholds))
    out += [canonical(model, q), published(model)]
    return out


MAX_SAMPLES = 1_000_000  # per run: about 0.4 GB and 4 s for a 1-D spec in exact mode


def clock_for(setup: Setup, chosen: Sequence[Policy], window: Fraction | None = None) -> Clock:
    """One quantum for all: dt, the latency, the window, periods, and rational timer delays.

    A window of more than `MAX_SAMPLES` sample instants is refused before anything is
    allocated (the float engine holds a few arrays of one entry per sample: `--window 1e12`
    asked for 24 TiB)."""
    extra = [p.period for p in chosen if isinstance(p, Periodic)]
    extra += [_fraction(p.delay) for p in chosen if isinstance(p, SelfTriggered) and p.delay is not None and p.delay.is_Rational]
    clock = Clock.for_model(setup.model, extra, window)
    if clock.samples > MAX_SAMPLES:
        seconds = clock.seconds(clock.window)
        raise UsageError(
            f"a window of {float(seconds):g} s is {clock.samples} samples of {float(clock.seconds(clock.sample)):g} s, "
            f"more than the {MAX_SAMPLES} one run may hold: give a shorter --window (or spec window)"
        )
    return clock


def _fraction(value: sympy.Rational) -> Fraction:
    return Fraction(int(value.p), int(value.q))


ScenarioMaker = Callable[[Setup, Clock, Policy, int, Fraction], Scenario]

SCENARIOS: dict[str, tuple[ScenarioMaker, str]] = {
    "adversary": (
        lambda s, c, p, seed, sev: adversary(s.model, s.quantities, c, p),
        "stops on the policy's region boundary at a sample, then dives at the full bound",
    ),
    "worst-case": (
        lambda s, c, p, seed, sev: worst_case(s.model, s.quantities, c),
        "from every reset straight out at the full drift bound",
    ),
    "trajectory": (
        lambda s, c, p, seed, sev: trajectory(s.model, c, sev, seed),
        "the spec's trajectory after every reset (the UAV envelope for uav_slam.yaml)",
    ),
    "random": (
        lambda s, c, p, seed, sev: random_drift(s.model, s.quantities, c, seed),
        "random admissible drift from a seed, biased towards the exit",
    ),
    "v2v": (lambda s, c, p, seed, sev: v2v(s.model, c), "the paper's hard-braking event at 0.6 s, with stated kinematics"),
}


def simulate(
    setup: Setup,
    chosen: Sequence[Policy],
    scenario: str,
    arith: Arith,
    *,
    seed: int = 0,
    severity: Fraction = Fraction(1),
    window: Fraction | None = None,
) -> list[Run]:
    clock = clock_for(setup, chosen, window)
    make = SCENARIOS[scenario][0]
    return [run(p, make(setup, clock, p, seed, severity), setup.admissible, clock, arith) for p in chosen]


@dataclass(frozen=True, slots=True, eq=False)
class Recorded:
    """A recorded trace: what the engine read at each sample, regenerations already applied.
    It does not react to requests, so only closed-loop policies are replayed on it."""

    name: str
    exact: Rationals  # samples x coordinates
    floats: np.ndarray
    sample_ticks: int

    @staticmethod
    def of(name: str, samples: Sequence[tuple[Fraction, ...]], sample_ticks: int) -> "Recorded":
        exact = Rationals.of([list(s) for s in samples])
        return Recorded(name, exact, exact.floats(), sample_ticks)

    def positions(self, starts: np.ndarray, at: np.ndarray, arith: Arith) -> tuple[Any, ...]:
        index = np.minimum(np.asarray(at) // self.sample_ticks, self.floats.shape[0] - 1)
        table = self.exact if arith.exact else self.floats
        return tuple(table[index, i] for i in range(self.floats.shape[1]))

    def knots(self, starts: np.ndarray, ends: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)


def _inside(region: Region, x: tuple[Fraction, ...]) -> bool:
    return bool(region.inside(x, EXACT))


def replay(setup: Setup, chosen: Sequence[Policy], samples: Sequence[tuple[Fraction, ...]], name: str) -> list[Run]:
    """Closed-loop policies on a recorded trace, exactly, through the engine core `requests`."""
    window = setup.model.sample_period * len(samples)
    clock = clock_for(setup, chosen, Fraction(int(window.p), int(window.q)))
    trace = Recorded.of(name, samples, clock.sample)
    out = []
    for policy in chosen:
        if not isinstance(policy, ClosedLoop):
            continue
        began = time.perf_counter()
        region = policy.region
        found = np.array(requests(samples, functools.partial(_inside, region), clock.sample, clock.latency), dtype=np.int64)
        starts = np.concatenate([[0], clock.lands(found)]).astype(np.int64)
        safety, _ = assess(trace, setup.admissible, clock, starts, EXACT)
        out.append(Run(policy, trace, clock, EXACT.name, found, starts, safety, Ties(0, ()), time.perf_counter() - began))
    return out
