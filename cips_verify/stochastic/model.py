"""A stochastic spec's model -> its `Chance` (or the reason it is outside the decided class)
and the `Quantities` that reports and certificates show for it.

The deterministic quantities (`quantities.derive`) would read only the drift's deterministic
part and call the noise absent; a stochastic spec never reaches them. Its quantities are these:
radii rho (one per constraint, the same for all: the union bound gives every window one
radius), the robust region {k.x + b >= rho |k|_*}, tau* at its proved grid point (a certified
lower bound of the exact (1 - risk) quantile, as a bracketed tau* is stated at its certified
lower end), tau_dt from the time to leave R at the risk, and the trigger from tau*.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from fractions import Fraction

import sympy

from ..model import Model
from ..quantities.derive import Binding, Quantities, latest_request
from ..quantities.horizon import Crossing
from .envelope import Chance, derive
from .linear import OutsideClass, lines


@dataclass(frozen=True, slots=True)
class Outside:
    reason: str


def rational(value: Fraction) -> sympy.Rational:
    return sympy.Rational(value.numerator, value.denominator)


@functools.lru_cache(maxsize=16)
def chance_of(model: Model) -> Chance | Outside:
    """The chance quantities of a model with a brownian source (computed once per model: every
    chance obligation reads them)."""
    spec = model.spec
    try:
        found = lines(model, spec.drift.brownian)
    except OutsideClass as why:
        return Outside(str(why))
    if any(line.start <= 0 for line in found):
        return Outside("the reset is not strictly inside A, so the worst case leaves A at once (tau* = 0)")
    return derive(found, spec.risk, Fraction(str(model.window)), Fraction(str(model.sample_period)),
                  Fraction(str(model.blind_time)))


def quantities(model: Model, chance: Chance | Outside) -> Quantities:
    """The chance quantities in the fields every report and the certificate writer read."""
    n = len(model.pieces)
    if isinstance(chance, Outside):
        return Quantities(radii=(sympy.nan,) * n, robust_region=None, tau_star=None, tau_pieces=(None,) * n,
                          tau_robust=None, tau_dt=None, trigger_time=None, trigger_sample=None, min_inter_request=None,
                          trajectory_exit=None, notes=(chance.reason,))
    rho = rational(chance.radius.proved.at)
    robust = tuple(sympy.expand(model.pieces[line.index].expr - rho * line.dual) for line in chance.lines)
    tau = rational(chance.horizon.proved.at)
    binding = Binding(Crossing.at(tau), chance.lines[0].index if n == 1 else _binding(chance))
    dt = model.sample_period
    tau_robust = tau_dt = None
    if chance.robust_horizon is not None:
        t = rational(chance.robust_horizon.proved.at)
        tau_robust = Binding(Crossing.at(t), binding.piece)
        tau_dt = dt * (math.floor(t / dt) + 1)
    trigger = latest_request(model, tau)
    return Quantities(radii=(rho,) * n, robust_region=robust, tau_star=binding, tau_pieces=(None,) * n,
                      tau_robust=tau_robust, tau_dt=tau_dt, trigger_time=trigger,
                      trigger_sample=dt * math.floor(trigger / dt), min_inter_request=None, trajectory_exit=None)


def _binding(chance: Chance) -> int | None:
    """With several constraints the union bound binds as a whole; the one named is the
    constraint nearest the reset relative to its drift (the largest term), for reports."""
    return min(chance.lines, key=lambda line: line.start / line.dual).index
