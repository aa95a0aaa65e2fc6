"""The chance-constrained quantities of a stochastic spec, each proved at a rational point.

risk is the allowed probability that one life (a reset until the next regeneration takes
effect) leaves A. Two policies, each given the whole risk of its life:

- Open loop (the trigger): the life is [0, e(t_r)], one window from the reset. tau* is the
  largest grid time with P(the worst case leaves A by tau*) <= risk, proved by the enclosure's
  upper end; since the probability is non-decreasing in t, every effect at or before tau*
  keeps the life's risk within the budget. The trigger is latest_request(tau*).
- Closed loop (the robust region R = A (-) rho): a life is covered by blind windows of length
  at most B = dt + L_reg, each starting at a point of R (the reset, or a sample inside R):
  a time u of the life lies after the last sample before it, and if that sample was outside R
  the one before it (or the reset) was inside and its window reaches the effect. The windows
  overlap and depend on each other; the union bound needs neither. A life inside the
  operational window [0, T] has at most N = floor(T/dt) + 2 of them (the reset's, and one per
  sample in [0, T]). Every window has the same worst case (it starts on R's boundary and lasts
  B), so the even split risk/N per window is the one that allows the smallest rho: rho is the
  smallest grid radius with P(leave A within B from R's boundary) <= risk/N.

The split is per policy, not between them: a life follows one rule, and the open-loop window
needs no share for samples (it reads none). Without the operational window no N bounds the
samples of a life, and no per-life risk holds for a closed loop at all: an adversary that keeps
the state just inside R makes every window risk the same, and their number grows without end.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

from .laws import Ball, Polyhedron
from .passage import Enclosure

Law = Polyhedron | Ball

DIGITS = 7  # significant digits of a reported time or radius (the grid the search rounds to)


@dataclass(frozen=True, slots=True)
class Point:
    """A rational point and the probability enclosed there."""

    at: Fraction
    probability: Enclosure


@dataclass(frozen=True, slots=True)
class Boundary:
    """A quantity on the grid: `proved` satisfies the budget (its enclosure's upper end <=
    budget); `beyond`, the nearest grid point found past it that breaks it (lower end >
    budget), so the exact value lies between them: one grid step apart for an exact law.
    `beyond` is None when the search could not show that."""

    proved: Point
    beyond: Point | None


def largest_lower(f: Callable[[Fraction], Enclosure], budget: Fraction, grow: bool) -> Boundary:
    """The grid point at the budget of a monotone probability f: the largest t with
    f(t).hi <= budget when f grows with its argument (times), the smallest when it falls
    (radii). The floats of the grid's search only choose the point; the returned `proved` is
    decided by f's exact enclosure."""

    def ok(x: Fraction) -> bool:
        return f(x).hi <= budget

    hi = Fraction(1)
    if grow:  # a failing upper end, then halve it while its half fails: [hi/2, hi] brackets
        while ok(hi):
            hi *= 2
        while not ok(hi / 2):
            hi /= 2
            if hi < Fraction(1, 2**60):
                raise ValueError("the probability exceeds the budget at every positive time")
    else:  # radii: a passing upper end, then halve it while its half passes
        while not ok(hi):
            hi *= 2
        while ok(hi / 2):
            hi /= 2
    lo = hi / 2
    step = Fraction(10) ** (math.floor(math.log10(hi)) - DIGITS)
    a, b = (math.floor(lo / step), math.ceil(hi / step))
    # invariant: grow: ok(a*step) (or a == 0), not ok(b*step); fall: not ok(a*step) (or 0), ok(b*step)
    a, b = _narrow(f, budget, grow, a, b, step)
    inside = (a * step if a > 0 else lo) if grow else b * step  # a == 0: lo itself passed
    proved = Point(inside, f(inside))
    assert proved.probability.hi <= budget
    return Boundary(proved, _beyond(f, budget, grow, b if grow else a, step))


def _gap(p: Enclosure, budget: Fraction) -> float:
    """log(p / budget) at the enclosure's upper end, a float for choosing the next point only."""
    hi = max(p.hi, Fraction(1, 2**2000))
    return (math.log(hi.numerator) - math.log(hi.denominator)) - (math.log(budget.numerator) - math.log(budget.denominator))


def _narrow(f: Callable[[Fraction], Enclosure], budget: Fraction, grow: bool, a: int, b: int, step: Fraction) -> tuple[int, int]:
    """The grid bracket [a, b] shrunk to b = a + 1 by the Illinois variant of regula falsi on
    log(p / budget): every probe is decided by f's exact enclosure, so the invariant and the
    point found are those of plain bisection (ok is monotone); the floats only choose where
    to probe. A probe that keeps the same end twice halves the other end's weight, and one
    that shrinks the bracket by less than half is followed by a bisection, so it never takes
    more than twice bisection's probes (about 6 instead of 23 for a smooth law)."""
    ga, gb = _gap(f(a * step), budget) if a > 0 else (-1e4 if grow else 1e4), _gap(f(b * step), budget)
    last, bisect = 0, False
    while b - a > 1:
        width = b - a
        if bisect or ga == gb:
            m = (a + b) // 2
        else:
            m = round(a - ga * (b - a) / (gb - ga))
        m = min(max(m, a + 1), b - 1)
        p = f(m * step)
        if (p.hi <= budget) == grow:
            a, ga = m, _gap(p, budget)
            gb, last = (gb / 2 if last == -1 else gb), -1
        else:
            b, gb = m, _gap(p, budget)
            ga, last = (ga / 2 if last == 1 else ga), 1
        bisect = not bisect and 2 * (b - a) > width
    return a, b


def _beyond(f: Callable[[Fraction], Enclosure], budget: Fraction, grow: bool, first: int, step: Fraction) -> Point | None:
    """The nearest grid point past the proved one (from grid index `first` on) where f's lower
    end exceeds the budget: one step away for an exact law, further where only the upper end
    is tight (a ball's chi-type tail). None when none is found within 2^40 steps."""

    def fails(m: int) -> bool:
        return m > 0 and f(m * step).lo > budget

    if fails(first):
        return Point(first * step, f(first * step))
    if not grow:  # radii: toward 0, where the probability tends to 1
        good = next((m for m in (first >> k for k in range(1, 41)) if fails(m)), None)
        if good is None:
            return None
        lo, hi = good, first  # fails(lo), not fails(hi)
        while hi - lo > 1:
            mid = (lo + hi) // 2
            lo, hi = (mid, hi) if fails(mid) else (lo, mid)
        return Point(lo * step, f(lo * step))
    far = next((first + (1 << k) for k in range(41) if fails(first + (1 << k))), None)
    if far is None:
        return None
    lo, hi = first, far  # not fails(lo), fails(hi)
    while hi - lo > 1:
        mid = (lo + hi) // 2
        lo, hi = (lo, mid) if fails(mid) else (mid, hi)
    return Point(hi * step, f(hi * step))


@dataclass(frozen=True, slots=True)
class Chance:
    """What `derive` finds: the budgets and each quantity with its proving enclosure."""

    risk: Fraction
    windows: int  # N
    window_risk: Fraction  # risk / N
    blind: Fraction  # B = dt + L_reg
    law: Law
    radius: Boundary  # rho: the per-window probability from R's boundary
    horizon: Boundary  # tau*: the probability from the reset
    robust_horizon: Boundary | None  # the time to leave R from the reset, at the risk


def derive(law: Law, risk: Fraction, window: Fraction, period: Fraction, blind: Fraction) -> Chance:
    windows = math.floor(window / period) + 2
    window_risk = risk / windows
    radius = largest_lower(lambda rho: law.from_boundary(rho, blind), window_risk, grow=False)
    horizon = largest_lower(law.from_reset, risk, grow=True)
    margins = law.margins(radius.proved.at)
    robust = None
    if margins is not None:
        robust = largest_lower(lambda t: law.from_reset_to_robust(margins, t), risk, grow=True)
    return Chance(risk, windows, window_risk, blind, law, radius, horizon, robust)
