"""Integer-tick time for the runtime engine (correction E2: compare times exactly).

Alg 2 advances t <- t + dt; in doubles 0.3 + 0.3 + 0.3 is 0.8999999999999999, and its test
(t - t_last) >= dt against a request at 0.6 fails, so a float engine skips a sample. Every instant
the engine acts on — samples, requests, completions, timer expiries, the end of the window — is
an integer number of ticks of one exact quantum, chosen so that dt, the latency, the window and
every policy's period are whole numbers of ticks.

A regeneration requested at tick t takes effect at `lands(t)`: at its completion t + L_reg, or
with `takes_effect: next_sample` at the first sample at or after it, ceil((t + L_reg)/dt)*dt
(`quantities.takes_effect`; docs/theory.md, "Time, sampling and latency"). For a request at a sample (every closed-loop
request) that is t + `latency`, the effective latency; an open-loop request between samples
completes earlier than t + ceil(L_reg/dt)*dt and is applied at the first tick after that.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from fractions import Fraction
from typing import TypeVar

import numpy as np

import sympy

from ..model import Model
from .arith import rational, number

T = TypeVar("T", int, np.ndarray)  # one tick, or an array of them


@dataclass(frozen=True, slots=True)
class Clock:
    quantum: Fraction  # seconds per tick
    sample: int  # dt, in ticks
    latency: int  # the effective L_reg (ceil(L_reg/dt)*dt when R takes effect on the next sample)
    window: int  # T, in ticks: the run covers [0, T)
    completion: int  # L_reg as written: a request completes this many ticks after it is made
    next_sample: bool  # a completed regeneration waits for the first sample at or after it

    @staticmethod
    def build(
        dt: Fraction, latency: Fraction, window: Fraction, extra: Iterable[Fraction] = (), *, next_sample: bool = False
    ) -> Clock:
        """`latency` is L_reg as the spec writes it; the effective latency is derived here."""
        values = [dt, latency, window, *extra]
        quantum = Fraction(1, math.lcm(*(v.denominator for v in values)))
        sample, completion = int(dt / quantum), int(latency / quantum)
        effective = -(-completion // sample) * sample if next_sample else completion
        return Clock(quantum, sample, effective, int(window / quantum), completion, next_sample)

    @staticmethod
    def for_model(model: Model, extra: Iterable[Fraction] = (), window: Fraction | None = None) -> Clock:
        return Clock.build(
            rational(model.sample_period),
            rational(model.latency),
            window if window is not None else rational(model.window),
            extra,
            next_sample=model.spec.timing.takes_effect == "next_sample",
        )

    def lands(self, request: T) -> T:
        """The tick at which a regeneration requested at tick(s) `request` takes effect."""
        done = request + self.completion
        return -(-done // self.sample) * self.sample if self.next_sample else done

    def ticks(self, seconds: Fraction) -> int:
        count = seconds / self.quantum
        if count.denominator != 1:
            raise ValueError(f"{seconds} s is not a whole number of {self.quantum} s ticks")
        return int(count)

    def ticks_at_most(self, seconds: sympy.Expr) -> int:
        """The latest tick not after an exact instant (rounded down: an earlier request is safe)."""
        value = number(seconds) / sympy.Rational(self.quantum.numerator, self.quantum.denominator)
        return int(sympy.floor(value))

    def seconds(self, tick: int) -> Fraction:
        return tick * self.quantum

    @property
    def samples(self) -> int:
        """Engine steps in [0, T): one per sample instant."""
        return -(-self.window // self.sample)

    def first_sample(self, tick: int) -> int:
        """The index of the first sample at or after `tick` (a completion at a sample instant is
        applied before that sample is read: correction E2)."""
        return -(-tick // self.sample)
