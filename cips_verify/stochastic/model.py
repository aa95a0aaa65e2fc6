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
from ..model.shapes import Ellipsoid
from ..quantities.derive import Binding, Quantities, latest_request
from ..quantities.horizon import Crossing
from .envelope import Chance, derive
from .laws import Ball, Polyhedron
from .linear import OutsideClass, law


@dataclass(frozen=True, slots=True)
class Outside:
    """Why no chance quantity is derived. `refutes`: the reset is on A's boundary or outside it,
    where the noise leaves A at once with probability 1 (above any risk), which refutes the
    spec; otherwise the spec is only outside the decided class."""

    reason: str
    refutes: bool = False


def rational(value: Fraction) -> sympy.Rational:
    return sympy.Rational(value.numerator, value.denominator)


def noise(model: Model) -> tuple[Fraction, Fraction]:
    """sigma of the spec's brownian source and its risk. The parser gives a spec a risk exactly
    when its drift has a brownian source, and only such a spec reaches the chance quantities, so
    a model without them here is a caller's error, never a spec's."""
    drift = model.spec.drift
    sigma = None if drift is None else drift.brownian
    risk = model.spec.risk
    if sigma is None or risk is None:
        raise ValueError(f"{model.spec.source}: no brownian source with a risk, so no chance quantity applies")
    return sigma, risk


@functools.lru_cache(maxsize=16)
def chance_of(model: Model) -> Chance | Outside:
    """The chance quantities of a model with a brownian source (computed once per model: every
    chance obligation reads them)."""
    sigma, risk = noise(model)
    try:
        found = law(model, sigma)
    except OutsideClass as why:
        return Outside(str(why))
    starts = [(found.start, found.text)] if isinstance(found, Ball) else [(line.start, line.text) for line in found.lines]
    for start, text in starts:
        if start is None:  # only a reset set has no margin, and `law` refuses one before any face
            raise ValueError(f"'{text}' has no margin at the reset")
        if not start > 0:
            return Outside(
                f"the reset is {'on the boundary of' if start == 0 else 'outside'} '{text}' (margin "
                f"{sympy.sstr(start)}): Brownian noise leaves A at once with probability 1",
                refutes=True,
            )
    try:
        return derive(
            found, risk, Fraction(str(model.window)), Fraction(str(model.sample_period)), Fraction(str(model.blind_time))
        )
    except ValueError as why:  # the risk is spent before any grid time the search reaches
        return Outside(str(why))


def quantities(model: Model, chance: Chance | Outside) -> Quantities:
    """The chance quantities in the fields every report and the certificate writer read."""
    n = len(model.pieces)
    if isinstance(chance, Outside):
        return Quantities(
            radii=(),
            robust_region=None,
            tau_star=None,
            tau_pieces=(None,) * n,
            tau_robust=None,
            tau_dt=None,
            trigger_time=None,
            trigger_sample=None,
            min_inter_request=None,
            trajectory_exit=None,
            notes=(chance.reason,),
        )
    rho = rational(chance.radius.proved.at)
    robust = robust_region(model, chance.law, rho)
    tau = rational(chance.horizon.proved.at)
    binding = Binding(Crossing.at(tau), _binding(chance.law))
    dt = model.sample_period
    tau_robust = tau_dt = None
    if chance.robust_horizon is not None:
        t = rational(chance.robust_horizon.proved.at)
        tau_robust = Binding(Crossing.at(t), binding.piece)
        tau_dt = dt * (math.floor(t / dt) + 1)
    trigger = latest_request(model, tau)
    return Quantities(
        radii=(rho,) * n,
        robust_region=robust,
        tau_star=binding,
        tau_pieces=(None,) * n,
        tau_robust=tau_robust,
        tau_dt=tau_dt,
        trigger_time=trigger,
        trigger_sample=dt * math.floor(trigger / dt),
        min_inter_request=None,
        trajectory_exit=None,
    )


def robust_region(model: Model, law: Polyhedron | Ball, rho: sympy.Rational) -> tuple[sympy.Expr, ...]:
    """R = A (-) rho as constraints >= 0: each face moved in by rho |k|_*, or the ball's radius
    less rho."""
    if isinstance(law, Ball):
        if not law.radius > rho:
            return (sympy.Integer(-1),)  # nothing is left: -1 >= 0, as model.robust_region writes it
        shape = model.pieces[law.index].shape
        if not isinstance(shape, Ellipsoid):  # `linear.law` builds a Ball from an ellipsoid piece only
            raise ValueError(f"piece {law.index} is no ellipsoid, so no ball's centre")
        center = shape.center
        return (sympy.expand((law.radius - rho) ** 2 - sum((x - c) ** 2 for x, c in zip(model.symbols, center))),)
    return tuple(sympy.expand(model.pieces[line.index].expr - rho * line.dual) for line in law.lines)


def _binding(law: Polyhedron | Ball) -> int | None:
    """The constraint named as binding: the ball itself, the one face, or with several faces
    (the union bound binds as a whole) the one nearest the reset relative to its drift (the
    largest term), for reports."""
    if isinstance(law, Ball):
        return law.index
    return min(law.lines, key=lambda line: line.start / line.dual).index
