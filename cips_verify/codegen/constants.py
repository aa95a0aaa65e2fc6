"""The exported numbers: timing, horizons and the engine's integer tick counts, all exact first.

Every time constant is a limit the firmware must not exceed (sample at least every dt, expect
the worst case to leave A no earlier than tau*, request no later than the trigger time), so
each is rounded *down*. The engine never uses them: it counts samples in integers (correction E2:
0.9 - 0.6 < 0.3 in floats), and the tick counts are exact quotients, checked to be integers.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy

from ..foundation.errors import ExportError
from ..model import Model
from ..foundation.numbers import show
from ..quantities.derive import Quantities, trigger_rule
from ..quantities.sos import Exit
from .algebraic import round_exact
from .floats import FloatFormat

MAX_TICKS = 2**32 - 1  # the engine's counters are uint32_t


@dataclass(frozen=True, slots=True)
class Constant:
    name: str  # suffix after the spec's prefix, e.g. 'TAU_STAR_S'
    exact: sympy.Expr
    value: Fraction | int  # the float literal's value, or an exact tick count
    what: str  # one line for the comment
    source: str  # the obligation that proved it, or the spec key that gave it

    @property
    def ticks(self) -> bool:
        return isinstance(self.value, int)


def _seconds(name: str, value: sympy.Expr, what: str, source: str, fmt: FloatFormat) -> Constant:
    return Constant(name, value, round_exact(value, fmt, "down"), what, source)


def _ticks(name: str, value: sympy.Expr, what: str, source: str) -> Constant:
    if not isinstance(value, sympy.Integer) or not 0 <= value <= MAX_TICKS:
        raise ExportError(f"{name}: {show(value)} is not a tick count that fits the engine's uint32_t counters")
    return Constant(name, value, int(value), what, source)


def _bracketed(q: Quantities) -> bool:
    """Whether tau* is known only as a certified bracket (an SOS exit without the exact 2-D value):
    then its crossing's value is the bracket's lower end, the one safety uses."""
    binding = q.tau_star.piece if q.tau_star is not None else None
    found = next((h.admissible for h in q.sos_horizons if h.index == binding), None)
    return isinstance(found, Exit) and found.exact is None


def timing_constants(model: Model, q: Quantities, fmt: FloatFormat) -> tuple[Constant, ...]:
    dt = model.sample_period
    bracketed = _bracketed(q)
    out = [
        _seconds("DT_S", dt, "sample period dt", "given: timing.sample_period", fmt),
        _seconds("L_REG_S", model.latency, "regeneration latency L_reg", "given: timing.latency", fmt),
    ]
    if q.tau_star is not None and not q.tau_star.crossing.infinite:
        c = q.tau_star.crossing
        what = "tau*: worst-case time from a reset until A can be left"
        if bracketed:
            what = (
                f"the certified lower end of tau*'s bracket [{show(c.lo)}, {show(c.hi)}] s (tau*: worst-case time "
                "from a reset until A can be left)"
            )
        out.append(_seconds("TAU_STAR_S", c.exact, what, "proved by horizon.continuous", fmt))
    if q.tau_dt is not None:
        out.append(
            _seconds(
                "TAU_DT_S",
                q.tau_dt,
                "tau_dt: first sample at which the worst case can be outside the robust region",
                "proved by horizon.sampled",
                fmt,
            )
        )
        out.append(_ticks("TAU_DT_TICKS", q.tau_dt / dt, "tau_dt in samples", "proved by horizon.sampled"))
    if q.trigger_time is not None:
        rule = trigger_rule(model) + (" with tau*'s certified lower end" if bracketed else "")
        out.append(
            _seconds(
                "TRIGGER_TIME_S",
                q.trigger_time,
                f"latest sound open-loop request after a reset, {rule}",
                "proved by horizon.trigger",
                fmt,
            )
        )
        out.append(
            _ticks(
                "TRIGGER_TICKS",
                q.trigger_sample / dt,
                "the latest sample not after it, in samples after the reset",
                "proved by horizon.trigger",
            )
        )
    if q.min_inter_request is not None:
        out.append(
            _ticks(
                "MIN_INTER_REQUEST_TICKS",
                q.min_inter_request / dt,
                "closed loop: fewest samples between two requests",
                "proved by regeneration.latency",
            )
        )
    return tuple(out)


def engine_constants(model: Model) -> tuple[Constant, ...]:
    """The closed-loop engine's two tick counts (Alg 2 with correction E2 applied).

    A request at sample k takes effect L_eff after it (L_reg, or ceil(L_reg/dt)*dt when it only
    takes effect on the next sample): by sample k + ceil(L_eff/dt), and after sample
    k + floor(L_eff/dt). With L_eff = 0 it takes effect at once, so sample k + 1 already sees it.
    """
    steps = model.effective_latency / model.sample_period
    why = f"L_eff = {show(model.effective_latency)} s and dt = {show(model.sample_period)} s"
    return (
        _ticks(
            "LATENCY_TICKS",
            sympy.Max(1, sympy.ceiling(steps)),
            f"samples from a request to the first sample that sees it applied, max(1, ceil(L_eff/dt)) with {why}",
            "Alg 2, correction E2",
        ),
        _ticks(
            "RESET_DELAY_TICKS",
            sympy.floor(steps),
            f"samples from a request to the last sample at or before it took effect, floor(L_eff/dt) with {why}",
            "Thm 4.8",
        ),
    )
