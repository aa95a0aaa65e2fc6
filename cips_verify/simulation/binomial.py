"""Clopper-Pearson bounds of a binomial rate: k events in n independent trials.

The exact (not normal-approximated) interval: the upper bound at confidence c is the p with
P(Bin(n, p) <= k) = 1 - c, which is the c-quantile of Beta(k + 1, n - k); the lower bound is the
(1 - c)-quantile of Beta(k, n - k + 1). At k = 0 the upper bound is 1 - (1 - c)^(1/n), about
3/n at 95%: with 10^5 paths no rate below 3e-5 can be told apart from zero, which is why a risk
of 1e-6 is checked only for consistency, and the law itself where it is measurable. Floats:
statistics, never a proof.
"""

from __future__ import annotations

from dataclasses import dataclass

from scipy.stats import beta


def upper(k: int, n: int, confidence: float) -> float:
    """One-sided: the rate is at most this, at `confidence`."""
    return 1.0 if k >= n else float(beta.ppf(confidence, k + 1, n - k))


def lower(k: int, n: int, confidence: float) -> float:
    """One-sided: the rate is at least this, at `confidence`."""
    return 0.0 if k <= 0 else float(beta.ppf(1 - confidence, k, n - k + 1))


@dataclass(frozen=True, slots=True)
class Rate:
    """k of n, and what the data say about the rate at a confidence."""

    k: int
    n: int
    confidence: float

    @property
    def value(self) -> float:
        return self.k / self.n

    @property
    def upper(self) -> float:
        return upper(self.k, self.n, self.confidence)

    @property
    def lower(self) -> float:
        return lower(self.k, self.n, self.confidence)

    @property
    def interval(self) -> tuple[float, float]:
        """Two-sided at the confidence: each side at (1 + c)/2."""
        side = (1 + self.confidence) / 2
        return lower(self.k, self.n, side), upper(self.k, self.n, side)

    def contains(self, lo: float, hi: float) -> bool:
        """Whether the two-sided interval contains [lo, hi] (an exact value's enclosure)."""
        a, b = self.interval
        return a <= lo and hi <= b
