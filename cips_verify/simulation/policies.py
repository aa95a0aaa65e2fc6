"""The scheduling policies of the paper's experiments (Sec 7.3), each driven by the spec's exact
quantities (`quantities.derive`), never by numbers typed in twice.

- static periodic: a regeneration every `period`, whatever the certificate does ("degenerate
  CIPS"); packets are independent, so several may be in flight (no pending flag);
- heuristic event-triggered: the closed-loop engine against a static threshold region;
- self-triggered (open loop, CIPS-STC): a timer set at every reset to the derived trigger time,
  the latest request that takes effect by tau*: tau* - L_reg, landing exactly at tau*, or with
  `takes_effect: next_sample` floor(tau*/dt)*dt - L_reg, landing at the last sample not after
  tau* (Thm 4.8 with corrections E1, E10; `quantities.latest_request`);
- canonical closed loop: the engine against the sound robust region A (-) w(dt + L_reg) (E1);
- as published: the engine against A (-) w(dt), Alg 2 Phase 1 as printed (L*dt), to show E1.

`guaranteed` says whether the theory promises the policy never leaves A under any admissible
drift: that is what the simulate command's exit code 1 checks.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy

from ..foundation.errors import SpecError
from ..model import Model
from ..foundation.numbers import listing, show
from ..quantities.derive import Quantities, trigger_rule
from .arith import exact_sign, number
from .geometry import Region, region, reset_of


@dataclass(frozen=True, slots=True)
class Periodic:
    name: str
    label: str
    period: Fraction  # seconds between requests; the first at t = 0
    guaranteed: bool


@dataclass(frozen=True, slots=True)
class SelfTriggered:
    name: str
    label: str
    delay: sympy.Expr | None  # seconds from each reset to the next request; None: never needed
    guaranteed: bool


@dataclass(frozen=True, slots=True)
class ClosedLoop:
    name: str
    label: str
    region: Region  # a request is made at a sample outside it (Alg 2 Sub-step B)
    guaranteed: bool


Policy = Periodic | SelfTriggered | ClosedLoop


def _tau_star(q: Quantities) -> sympy.Expr | None:
    if q.tau_star is None or q.tau_star.crossing.infinite:
        return None
    return q.tau_star.crossing.exact


def _at_most(a: sympy.Expr, b: sympy.Expr | None) -> bool:
    return b is None or exact_sign(number(b) - number(a)) >= 0


def _region_text(constraints: tuple[sympy.Expr, ...]) -> str:
    return listing(constraints, " and ")


def periodic(model: Model, q: Quantities, period: Fraction) -> Periodic:
    """Safe when no object outlives tau*: the first lives L_reg, every later one `period`."""
    rate = 1 / period
    text = (
        f"{show(sympy.Rational(rate.numerator, rate.denominator))} Hz"
        if rate.denominator == 1
        else f"every {show(sympy.Rational(period.numerator, period.denominator))} s"
    )
    tau = _tau_star(q)
    guaranteed = _at_most(sympy.Rational(period.numerator, period.denominator), tau) and _at_most(model.effective_latency, tau)
    return Periodic("periodic", f"Static periodic ({text})", period, guaranteed)


def self_triggered(model: Model, q: Quantities) -> SelfTriggered:
    tau = _tau_star(q)
    if tau is not None and q.trigger_time is None:
        raise SpecError(f"the self-triggered policy needs {trigger_rule(model)}, which could not be computed exactly")
    delay = q.trigger_time if tau is not None else None
    if delay is not None and exact_sign(delay) < 0:  # only an SOS bracket's lower end: nothing to schedule
        raise SpecError(
            f"the self-triggered policy needs {trigger_rule(model)} >= 0, and it is {show(delay)} s at "
            "the certified lower end of tau*, so no schedule from it is safe"
        )
    text = "never needed: tau* is infinite" if delay is None else f"{trigger_rule(model)} = {show(delay)} s after each reset"
    return SelfTriggered("self-triggered", f"Self-triggered ({text})", delay, True)


def closed_loop(model: Model, name: str, label: str, constraints: tuple[sympy.Expr, ...], guaranteed: bool) -> ClosedLoop:
    return ClosedLoop(name, f"{label} ({_region_text(constraints)})", region(model, constraints), guaranteed)


def canonical(model: Model, q: Quantities) -> ClosedLoop:
    """The sound region; guaranteed when the reset lies in it (Axiom 1, correction E6)."""
    if q.robust_region is None:
        raise SpecError(
            "the canonical policy needs an exact robust region, and this spec has none "
            "(some constraint needs SOS under-approximation)"
        )
    subs = dict(zip(model.symbols, reset_of(model)))
    axiom = all(exact_sign(c.subs(subs)) >= 0 for c in q.robust_region)
    return closed_loop(model, "canonical", "Canonical closed loop", q.robust_region, axiom)


def published(model: Model) -> ClosedLoop:
    """A eroded by w(dt) only: Alg 2 Phase 1 as printed, unsound once L_reg > 0 (correction E1)."""
    constraints: list[sympy.Expr] = []
    for piece in model.pieces:
        eroded = piece.eroded(piece.modulus(model.sample_period))
        if eroded is None:
            raise SpecError(f"'{piece.constraint.text}' has no exact erosion rule", piece.constraint.location)
        constraints.extend(e for e in eroded if e.free_symbols)
    return closed_loop(model, "published", "As published, A (-) L*dt", tuple(constraints), False)


def heuristic(model: Model, constraints: tuple[sympy.Expr, ...]) -> ClosedLoop:
    """A static threshold; the simulation does not prove it (check's claims.robust_region does)."""
    return closed_loop(model, "heuristic", "Heuristic ETC", constraints, False)
