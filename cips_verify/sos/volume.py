"""How much of the exact eroded set an inner set covers: Monte Carlo with a membership oracle.

Uniform samples in the box X. A sample in the certified inner set is in A (-) r (proved). For
the others, membership in A (-) r is min over |u| <= r of g(x + u) >= 0: a cheap screen
(g(x) < 0, or g < 0 at fixed displacement samples), then casadi/IPOPT from several starts. A
negative minimum is a witness, re-checked in exact rationals; where the starts disagree (local
minima of different value) or the minimum is within a tolerance of 0, z3 decides the
univariate-in-x query exactly. Samples z3 cannot decide are counted as uncertain and widen the
interval. The ratio (inner / eroded among the samples) has a 95% Wilson interval.

A statistic, not a proof: nothing here changes a verdict, and `check` measures it only when
asked (`--volume`). The exact questions go to the caller's `Solve` (a `Backend`'s
`solve`, or an obligation's budgeted `ask`): this module starts no solver of its own. casadi is
imported lazily.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy

from ..backends.base import Answer, Query
from ..foundation.errors import optional
from ..model.logic import conjunction
from ..model.norms import Norm
from .certificate import Certificate, Terms

Solve = Callable[[Query, float], Answer]  # a query and at most how many seconds to spend on it

TOLERANCE = 1e-7
Z = 1.96  # 95%


@dataclass(frozen=True, slots=True)
class VolumeRatio:
    ratio: float
    low: float
    high: float
    samples: int
    eroded: int  # samples in A (-) r (inner ones included)
    inner: int
    uncertain: int  # neither decided by the optimiser nor by z3
    optimised: int  # samples that needed IPOPT
    z3_checked: int
    seconds: float

    def describe(self) -> str:
        return (
            f"volume ratio {self.ratio:.3f} (95% CI {self.low:.3f}-{self.high:.3f}; {self.inner}/{self.eroded} "
            f"of {self.samples} samples, {self.optimised} optimised, {self.z3_checked} by z3, {self.uncertain} uncertain)"
        )


def evaluator(t: Terms):
    """A vectorised float evaluation of exact terms (for sampling only)."""
    exps = np.array([m for m, _ in t], dtype=float)
    coeffs = np.array([float(c) for _, c in t])

    def f(points: np.ndarray) -> np.ndarray:
        return (np.prod(points[:, None, :] ** exps[None, :, :], axis=2)) @ coeffs

    return f


def volume_ratio(
    certificate: Certificate, solve: Solve, samples: int = 2000, seed: int = 0, starts: int = 4, timeout_s: float = 2.0
) -> VolumeRatio:
    """The ratio of the certificate's inner set to the exact erosion of its constraint (same
    radius); `solve` decides the samples the optimiser leaves open, `timeout_s` each at most."""
    start = time.perf_counter()
    claim = certificate.claim
    n = len(claim.coordinates)
    rng = np.random.default_rng(seed)
    lo = np.array([float(c - h) for c, h in zip(certificate.center, certificate.halfwidth)])
    hi = np.array([float(c + h) for c, h in zip(certificate.center, certificate.halfwidth)])
    points = lo + (hi - lo) * rng.random((samples, n))
    g = evaluator(claim.constraint)
    region = [evaluator(t) for t in claim.region]
    inside = np.all([f(points) >= 0 for f in region], axis=0)
    r = float(claim.radius)
    screen = _displacements(claim, n, rng)
    oracle = _Oracle(claim, n, r, starts, rng, solve, timeout_s)
    eroded = inner = uncertain = 0
    candidates = g(points) >= 0
    for k in range(samples):
        if inside[k]:
            eroded += 1
            inner += 1
            continue
        if not candidates[k] or np.any(g(points[k] + screen) < 0):
            continue
        verdict = oracle.member(points[k])
        eroded += verdict is True
        uncertain += verdict is None
    decided = max(eroded, 1)
    ratio = inner / decided
    low = _wilson(inner, eroded + uncertain)[0]
    high = _wilson(inner, decided)[1]
    return VolumeRatio(
        ratio, low, high, samples, eroded, inner, uncertain, oracle.optimised, oracle.z3_checked, time.perf_counter() - start
    )


def _wilson(k: int, n: int) -> tuple[float, float]:
    if n == 0:
        return 0.0, 1.0
    p = k / n
    centre = (p + Z * Z / (2 * n)) / (1 + Z * Z / n)
    half = Z * math.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n)) / (1 + Z * Z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def _displacements(claim, n: int, rng) -> np.ndarray:
    """Fixed displacements of norm r (and some inside) for the cheap screen."""
    r = float(claim.radius)
    if claim.norm == "max":
        corners = np.array(np.meshgrid(*[[-1.0, 1.0]] * n)).reshape(n, -1).T if n <= 10 else np.empty((0, n))
        return r * np.vstack([corners, rng.uniform(-1, 1, (64, n))])
    d = rng.normal(size=(128, n))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    if claim.norm == "sum":
        d /= np.abs(d).sum(axis=1, keepdims=True) / np.linalg.norm(d, axis=1, keepdims=True)
    elif claim.norm == "weighted":
        w = np.array([[float(v) for v in row] for row in claim.weights])
        d = d @ np.linalg.inv(np.linalg.cholesky(w)).T
    return r * np.vstack([d, 0.5 * d[:32]])


class _Oracle:
    """min over |u| <= r of g(x + u), from several starts; the exact `solve` where they disagree."""

    def __init__(self, claim, n: int, r: float, starts: int, rng, solve: Solve, timeout_s: float) -> None:
        ca = optional("casadi", "check --volume")

        self.claim, self.n, self.r, self.starts, self.rng, self.timeout_s = claim, n, r, starts, rng, timeout_s
        self._solve = solve
        self.optimised = self.z3_checked = 0
        u, p = ca.SX.sym("u", n), ca.SX.sym("p", n)
        y = [p[i] + u[i] for i in range(n)]
        f = sum(float(c) * _monomial(y, m) for m, c in claim.constraint)
        self._bounds: dict[str, float | list[float]]  # casadi's bounds of u (max) or of u'Wu
        if claim.norm == "max":
            self._bounds = {"lbx": [-r] * n, "ubx": [r] * n}
            nlp = {"x": u, "p": p, "f": f}
        else:
            w = np.eye(n) if claim.norm != "weighted" else np.array([[float(v) for v in row] for row in claim.weights])
            self._bounds = {"lbg": -ca.inf, "ubg": r * r}
            nlp = {"x": u, "p": p, "f": f, "g": ca.mtimes([u.T, ca.DM(w), u])}
        options = {"ipopt.print_level": 0, "print_time": 0, "ipopt.sb": "yes"}
        self._solver = ca.nlpsol("erosion_oracle", "ipopt", nlp, options)

    def member(self, x: np.ndarray) -> bool | None:
        self.optimised += 1
        minima = []
        for k in range(self.starts):
            u0 = self.rng.uniform(-1, 1, self.n) * self.r / math.sqrt(self.n) * (k > 0)
            out = self._solver(x0=u0, p=x, **self._bounds)
            u = np.array(out["x"]).ravel()
            value = float(out["f"])
            if value < -TOLERANCE and self._witness(x, u):
                return False
            minima.append(value)
        if min(minima) > TOLERANCE and max(minima) - min(minima) < TOLERANCE:
            return True
        return self._z3(x)

    def _witness(self, x: np.ndarray, u: np.ndarray) -> bool:
        """g(x + u) < 0 with |u| <= r, in exact rationals (u pulled in slightly)."""
        xs = [Fraction(float(v)) for v in x]
        us = [Fraction(float(v)) * Fraction(999999, 1000000) for v in u]
        if not _within(self.claim, us):
            return False
        y = [a + b for a, b in zip(xs, us)]
        return sum(c * _monomial(y, m) for m, c in self.claim.constraint) < 0

    def _z3(self, x: np.ndarray) -> bool | None:
        self.z3_checked += 1
        us = sympy.symbols(f"u0:{self.n}", real=True)
        point = [sympy.Rational(Fraction(float(v))) + du for v, du in zip(x, us)]
        g = sum(sympy.Rational(c) * sympy.Mul(*[p**e for p, e in zip(point, m)]) for m, c in self.claim.constraint)
        weights = (
            None
            if self.claim.weights is None
            else sympy.ImmutableMatrix([[sympy.Rational(v) for v in row] for row in self.claim.weights])
        )
        norm = Norm(self.claim.norm, self.n, weights)  # type: ignore[abstract, call-arg]  # Norm's metaclass builds the kind's concrete type
        radius = sympy.Rational(self.claim.radius)
        answer = self._solve(Query("leaves", conjunction(norm.within(us, radius), g < 0), "unsat", us), self.timeout_s)
        return {"unsat": True, "sat": False}.get(answer.status)


def _within(claim, u: list[Fraction]) -> bool:
    r = claim.radius
    if claim.norm == "max":
        return all(abs(v) <= r for v in u)
    if claim.norm == "sum":
        return sum(abs(v) for v in u) <= r
    n = len(u)
    w = claim.weights or tuple(tuple(Fraction(int(i == j)) for j in range(n)) for i in range(n))
    return sum(u[i] * w[i][j] * u[j] for i in range(n) for j in range(n)) <= r * r


def _monomial(y, m):
    out = 1
    for v, e in zip(y, m):
        if e:
            out = out * v**e
    return out
