"""Independent exact oracles for the semantics tests: plain Fractions, no checker code.

The worst case from a reset point x0 under a Lipschitz bound L, in a 1-D space A = {gap >= d}:
gap(t) = x0 - L t. Time 0 is the instant the last regeneration took effect; samples are at
k dt. A request at t_r completes at t_r + L_reg; on completion it takes effect then, with
`next_sample` at the first sample at or after it (found by walking the samples, not by a
ceiling formula). The request is safe iff gap(effect) >= d.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction as F


@dataclass(frozen=True)
class Line:
    d: F  # A = {gap >= d}
    lipschitz: F
    dt: F
    latency: F
    reset: F
    next_sample: bool

    def gap(self, t: F) -> F:
        return self.reset - self.lipschitz * t

    def effect(self, request: F) -> F:
        done = request + self.latency
        if not self.next_sample:
            return done
        tick = F(0)
        while tick < done:
            tick += self.dt
        return tick

    def safe(self, request: F) -> bool:
        return self.gap(self.effect(request)) >= self.d

    def tau_star(self) -> F:
        return (self.reset - self.d) / self.lipschitz

    def latest_tick_in_a(self) -> F:
        """The last sample at which the worst case is still in A (walking the samples)."""
        tick = F(0)
        while self.gap(tick + self.dt) >= self.d:
            tick += self.dt
        return tick

    def trigger(self) -> F:
        """The largest safe request: every later one lands past tau* (checked by the tests)."""
        if self.next_sample:
            return self.latest_tick_in_a() - self.latency
        return self.tau_star() - self.latency
