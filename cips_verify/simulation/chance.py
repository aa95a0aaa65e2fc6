"""`simulate --monte-carlo`: a stochastic spec's proved chance quantities against Monte Carlo
runs of the worst case the proof assumes (`monte_carlo`), each read with Clopper-Pearson bounds
(`binomial`). Evidence beside the proof, never part of it.

The worst case (`chance_case`) is the one the proof's bound is attained by. The three runs:

- open loop: lives from the reset to the effect of a request at the proved trigger,
  e(trigger) <= tau*. The data agree with the proof when the rate is not shown above the risk
  (its one-sided lower bound is at most the risk). A risk of 1e-6 is far below what 10^5 paths
  resolve (`binomial`), so this can only catch a gross error; when no request reaches tau*
  (`check` refutes the trigger) the request is at the reset, and the rate is expected above it.
- closed loop: the engine samples every dt since the reset and requests at the first sample
  outside the chance robust region A (-) rho; the life ends when that request takes effect (or at
  the window's end). Run only when the reset lies in the region (the closed loop's axiom). The
  adversary is the same straight one: it dives at once, so a life has few windows; the theorem's
  bound also covers an adversary that holds the state just inside R for many samples, which is
  not simulated (its per-window risk, risk/N, is further below what any run resolves).
- the law: where the risk is measurable. At the grid time where the reference face's exact
  first-passage probability is about 1e-2 (the largest grid time with P <= 1/100), the two-sided
  interval of the face's empirical crossing rate must contain the exact enclosure. Where A is
  more than that face (several faces, a ball), the same lives' exits from A must not be shown
  above the bound the proof uses there (the union bound, Doob's tail).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy

from ..foundation.errors import UsageError
from ..foundation.numbers import show
from ..quantities.derive import takes_effect
from ..stochastic.laws import Polyhedron
from ..stochastic.model import rational
from ..stochastic.passage import Enclosure
from .binomial import Rate
from .monte_carlo import Exits, Loop, closed_loop, open_loop
from .chance_case import Case, measurable_time, open_loop_life

BALL_STEPS_PER_SAMPLE = 16  # a ball's closed-loop grid (its bridge is a lower bound: `monte_carlo`)


@dataclass(frozen=True, slots=True)
class Finding:
    """One run beside what the proof says of it."""

    name: str
    setting: str  # what was run
    rate: Rate
    against: str  # what the rate is read against
    agrees: bool
    what: str  # the rate's noun: "leave A" or "cross the face"


def _streams(seed: int) -> list[np.random.Generator]:
    """Independent generators for the runs (and the figure), all from one seed."""
    return [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(4)]


def _against_risk(name: str, setting: str, exits: Exits, risk: Fraction, confidence: float) -> Finding:
    """A life the proof keeps within the risk: the data agree unless they show the rate above it."""
    rate = Rate(exits.leaves, exits.paths, confidence)
    shown = rate.lower > float(risk)
    verdict = f"{rate.confidence * 100:g}% upper bound {rate.upper:.4g}; risk {show(rational(risk))}: " + (
        f"SHOWN ABOVE it (lower bound {rate.lower:.4g})" if shown else "consistent, not shown above it"
    )
    return Finding(name, setting, rate, verdict, not shown, "leave A")


def _refuted(name: str, setting: str, exits: Exits, risk: Fraction, least: Enclosure, confidence: float) -> Finding:
    """A life the proof shows leaving A with probability at least `least` > risk (the refuting
    scenario): the data agree unless they show the rate below that."""
    rate = Rate(exits.leaves, exits.paths, confidence)
    below = rate.upper < float(least.lo)
    verdict = (
        f"{rate.confidence * 100:g}% upper bound {rate.upper:.4g}; the proof's scenario has P >= "
        f"{float(least.lo):.4g} > risk {show(rational(risk))}: " + ("SHOWN BELOW it" if below else "consistent")
    )
    return Finding(name, setting, rate, verdict, not below, "leave A")


def check_open(case_: Case, paths: int, steps: int, rng: np.random.Generator, confidence: float) -> Finding:
    request, effect, reaches = open_loop_life(case_)
    tau = show(rational(case_.chance.horizon.proved.at))
    where = f"<= tau* = {tau} s" if reaches else f"> tau* = {tau} s: no request reaches tau*, the earliest is at the reset"
    exits = open_loop(case_.worst, float(effect), steps, paths, rng)
    setting = f"request at {'the trigger ' if reaches else ''}{show(request)} s, effect at {show(effect)} s {where}"
    if reaches:
        return _against_risk("open loop", setting, exits, case_.chance.risk, confidence)
    least = case_.chance.law.scenario(Fraction(str(effect)))
    return _refuted("open loop", setting, exits, case_.chance.risk, least, confidence)


def engine_grid(dt: Fraction, delay: Fraction, window: Fraction, rho: float, fine: int) -> Loop:
    """The closed loop's steps: a sample period cut where an effect lands (delay mod dt after a
    sample), each piece cut again into about `fine` steps a period (a ball's bridge is a lower
    bound: `monte_carlo`; a halfspace's is exact at any step, so a polyhedron needs no more).
    Exact in Fractions, so no step count depends on rounding: a latency of 0.1234567 s beside a
    dt of 0.3 s is two pieces, not 3 million steps of their common divisor."""
    landing = delay % dt
    cuts = [Fraction(0), *([landing] if landing else []), dt]
    period: list[Fraction] = []
    for a, b in zip(cuts, cuts[1:]):
        pieces = math.ceil(fine * (b - a) / dt)
        period += [(b - a) / pieces] * pieces
    ends = [sum(period[: i + 1], Fraction(0)) for i in range(len(period))]  # step i ends here

    def steps(t: Fraction) -> int:  # the steps that end at or before t
        return math.floor(t / dt) * len(period) + sum(1 for e in ends if e <= t % dt)

    return Loop(rho, tuple(float(h) for h in period), steps(delay), steps(window))


def check_closed(case_: Case, paths: int, rng: np.random.Generator, confidence: float) -> Finding | None:
    chance, model = case_.chance, case_.model
    rho = chance.radius.proved.at
    if chance.law.margins(rho) is None:
        return None
    delay = Fraction(str(takes_effect(model, sympy.Integer(0))))
    loop = engine_grid(
        Fraction(str(model.sample_period)),
        delay,
        Fraction(str(model.window)),
        float(rho),
        BALL_STEPS_PER_SAMPLE if case_.worst.ball is not None else 1,
    )
    exits = closed_loop(case_.worst, loop, paths, rng)
    cut = f"; {exits.unended} lives unregenerated at the window's end" if exits.unended else ""
    setting = (
        f"request at the first sample outside A (-) rho, rho = {show(rational(rho))}, effect {show(rational(delay))} s later{cut}"
    )
    return _against_risk("closed loop", setting, exits, chance.risk, confidence)


def check_law(case_: Case, paths: int, steps: int, rng: np.random.Generator, confidence: float) -> list[Finding]:
    """The reference face's crossings against its exact law; and, where A is more than that face
    (several faces, or a ball), the same lives' exits from A against the bound the proof uses
    (the union bound, or Doob's tail), which they must not be shown above."""
    t, p = measurable_time(case_.reference)
    exits = open_loop(case_.worst, float(t), steps, paths, rng)
    rate = Rate(exits.reference, paths, confidence)
    agrees = rate.contains(float(p.lo), float(p.hi))
    a, b = rate.interval
    exact = f"{float(p.lo):.6g}" if float(p.lo) == float(p.hi) else p.text()
    verdict = (
        f"{confidence * 100:g}% interval [{a:.4g}, {b:.4g}] {'contains' if agrees else 'DOES NOT contain'} the exact {exact}"
    )
    found = [
        Finding(
            "exact law",
            f"lives of {show(rational(t))} s, where P(cross {case_.reference.text}) = {exact}",
            rate,
            verdict,
            agrees,
            "cross the face",
        )
    ]
    law = case_.chance.law
    if isinstance(law, Polyhedron) and len(law.lines) == 1:  # one face: the bound is that face's exact law
        return found
    bound = float(law.from_reset(t).hi)
    whole = Rate(exits.leaves, paths, confidence)
    shown = whole.lower > bound
    found.append(
        Finding(
            "proved bound",
            f"the same lives, where P(leave A) <= {bound:.6g} ({law.describe()})",
            whole,
            f"{confidence * 100:g}% lower bound {whole.lower:.4g}: "
            + ("SHOWN ABOVE the bound" if shown else "consistent, not shown above it"),
            not shown,
            "leave A",
        )
    )
    return found


@dataclass(frozen=True, slots=True)
class MonteCarlo:
    """The Monte Carlo runs of one stochastic spec (the pipeline's `Report` is check's)."""

    case: Case
    paths: int
    seed: int
    steps: int
    findings: tuple[Finding, ...]

    @property
    def agrees(self) -> bool:
        return all(f.agrees for f in self.findings)


def run(case_: Case, paths: int, seed: int, steps: int, confidence: float = 0.95) -> MonteCarlo:
    for option, value, least in (("--paths", paths, 1), ("--steps", steps, 1), ("--seed", seed, 0)):
        if value < least:
            raise UsageError(f"{option} {value}: give at least {least}")
    opened, closed, law, _ = _streams(seed)
    found = [check_open(case_, paths, steps, opened, confidence)]
    loop = check_closed(case_, paths, closed, confidence)
    found += [loop] if loop is not None else []
    found += check_law(case_, paths, steps, law, confidence)
    return MonteCarlo(case_, paths, seed, steps, tuple(found))


def figure_stream(seed: int) -> np.random.Generator:
    return _streams(seed)[3]


def render(report: MonteCarlo) -> str:
    c = report.case
    sigma = show(rational(c.sigma))
    lines = [
        f"{c.model.name}: Monte Carlo, {report.paths} paths a run, seed {report.seed}, {report.steps} steps a "
        "life, Brownian-bridge crossings between steps",
        f"  worst case: from the reset, the adversary {c.adversary}, plus {sigma}*W",
    ]
    if c.worst.ball is not None:
        lines.append(
            "  (a ball's crossings between steps are its tangent halfspaces': a lower bound, so its rate "
            "leans low; the exact law's face is exact)"
        )
    for f in report.findings:
        r = f.rate
        lines.append(f"  {f.name + ':':13} {f.setting}")
        lines.append(f"  {'':13} {r.k} of {r.n} {f.what}: rate {r.value:.4g}; {f.against}")
    omitted = (
        ""
        if any(f.name == "closed loop" for f in report.findings)
        else " (the closed loop is not run: the reset is not inside the chance robust region)"
    )
    lines.append(f"  verdict: {'consistent with the proof' if report.agrees else 'NOT consistent with the proof'}{omitted}")
    return "\n".join(lines) + "\n"
