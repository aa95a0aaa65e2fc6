"""Building blocks shared by the theorem modules: exact numerals, 1-D regions, moduli, spaces.

Encoding conventions (see proofs/README.md):

- Numbers are exact: `num(Fraction(111, 20))` is the z3 numeral 111/20, never a float.
- A trajectory is an uninterpreted function of time. Its drift bound |c(t) - c(s)| <= w(|t - s|)
  is written only between the time points a proof uses (finite instantiation). For a proof this is
  sound: the formula assumes less than the statement does. For a refutation the finitely many
  sample values are extended to a real trajectory (piecewise linear between the points); the tests
  re-check that extension with exact rational arithmetic.
- A modulus of continuity w is an uninterpreted function with its axioms (w(0) = 0, monotone,
  subadditive, continuous at 0) instantiated at the arguments the proof uses. A Lipschitz bound L
  is the modulus w(h) = L*h, whose axioms hold identically.
- A 1-D admissible region is a closed interval whose ends may be infinite (`Interval`): every
  closed connected subset of R. Its erosion A (-) r and signed distance have closed forms
  (`def-3.2` proves the erosion form equal to the ball form of Def 3.2).
- A general region in a general metric space uses an uninterpreted sort of points, an
  uninterpreted distance and an uninterpreted membership predicate (`Metric`): nothing is assumed
  about them beyond what the statement says.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from typing import TypeAlias

import z3

Number: TypeAlias = Fraction | int | str
Real: TypeAlias = z3.ArithRef
Bool: TypeAlias = z3.BoolRef | bool


def num(value: Number) -> z3.ArithRef:
    """An exact real numeral (`"111/20"` or Fraction(111, 20)), never via float."""
    f = Fraction(value)
    if f.denominator == 1:
        return z3.RealVal(f.numerator)
    return z3.RealVal(f"{f.numerator}/{f.denominator}")


def zabs(x: Real) -> Real:
    return z3.If(x >= 0, x, -x)


def zmin(a: Real, b: Real) -> Real:
    return z3.If(a <= b, a, b)


def zmax(a: Real, b: Real) -> Real:
    return z3.If(a >= b, a, b)


def conj(*parts: Bool) -> z3.BoolRef:
    """And of the parts, dropping Python `True` (so constant flags leave no `true` in the SMT text)."""
    kept = [p for p in parts if p is not True]
    if any(p is False for p in kept):
        return z3.BoolVal(False)
    if not kept:
        return z3.BoolVal(True)
    if len(kept) == 1:
        return kept[0]
    return z3.And(*kept)


def clean(parts: "list[Bool] | tuple[Bool, ...]") -> tuple[z3.BoolRef, ...]:
    """The parts as assertions: Python `True` dropped, Python `False` kept as `false`."""
    return tuple(z3.BoolVal(False) if p is False else p for p in parts if p is not True)


def disj(*parts: z3.BoolRef) -> z3.BoolRef:
    return parts[0] if len(parts) == 1 else z3.Or(*parts)


def guard(cond: Bool, body: z3.BoolRef) -> Bool:
    """`cond -> body`, simplified when `cond` is a Python constant."""
    if cond is True:
        return body
    if cond is False:
        return True
    return z3.Implies(cond, body)


def ite(cond: Bool, a: Real, b: Real) -> Real:
    if cond is True:
        return a
    if cond is False:
        return b
    return z3.If(cond, a, b)


@dataclass(frozen=True)
class Interval:
    """A closed interval {x : (has_lo -> x >= lo) and (has_hi -> x <= hi)} of R.

    With symbolic flags this is every closed connected subset of R (a point, a segment, a
    half-line, R itself); with `has_lo=True, has_hi=False` it is [lo, inf).
    """

    lo: Real
    hi: Real
    has_lo: Bool
    has_hi: Bool

    @staticmethod
    def symbolic(prefix: str = "") -> Interval:
        return Interval(
            lo=z3.Real(f"{prefix}lo"),
            hi=z3.Real(f"{prefix}hi"),
            has_lo=z3.Bool(f"{prefix}has_lo"),
            has_hi=z3.Bool(f"{prefix}has_hi"),
        )

    @staticmethod
    def half_line(lo: Number) -> Interval:
        """[lo, inf), e.g. the V2V admissible gap [3, inf)."""
        return Interval(lo=num(lo), hi=num(0), has_lo=True, has_hi=False)

    def wellformed(self) -> Bool:
        """Non-empty: lo <= hi when both ends are finite."""
        return guard(conj(self.has_lo, self.has_hi), self.lo <= self.hi)

    def proper(self) -> Bool:
        """A is not all of R (at least one end is finite), so it has a boundary."""
        if self.has_lo is True or self.has_hi is True:
            return True
        if self.has_lo is False and self.has_hi is False:
            return False
        return z3.Or(self.has_lo, self.has_hi)

    def contains(self, x: Real) -> z3.BoolRef:
        return conj(guard(self.has_lo, x >= self.lo), guard(self.has_hi, x <= self.hi))

    def interior(self, x: Real) -> z3.BoolRef:
        return conj(guard(self.has_lo, x > self.lo), guard(self.has_hi, x < self.hi))

    def eroded(self, x: Real, r: Real) -> z3.BoolRef:
        """x in A (-) r (for r >= 0): the closed r-ball [x - r, x + r] lies in A (Def 3.2)."""
        return conj(guard(self.has_lo, x >= self.lo + r), guard(self.has_hi, x <= self.hi - r))

    def eroded_interior(self, x: Real, r: Real) -> z3.BoolRef:
        """x in int(A (-) r) (Axiom 1 / E6: where a regeneration must put the certificate)."""
        return conj(guard(self.has_lo, x > self.lo + r), guard(self.has_hi, x < self.hi - r))

    def sd(self, x: Real) -> Real:
        """Signed distance to the boundary: +dist(x, A^c) inside, -dist(x, A) outside.

        For an interval this is min(x - lo, hi - x) over the finite ends, inside and outside
        alike. Needs `proper()`.
        """
        below = x - self.lo
        above = self.hi - x
        if self.has_lo is True and self.has_hi is True:
            return zmin(below, above)
        if self.has_lo is True and self.has_hi is False:
            return below
        if self.has_lo is False and self.has_hi is True:
            return above
        return ite(self.has_lo, ite(self.has_hi, zmin(below, above), below), above)

    def gap_outside(self, x: Real) -> Real:
        """dist(x, A) for x outside A (positive there; meaningless inside)."""
        return ite(conj(self.has_lo, x < self.lo), self.lo - x, x - self.hi)

    def clearance(self, x: Real) -> Real:
        """dist(x, A^c) for x in A; 1 when A = R (any positive number will do there)."""
        if self.proper() is True:
            return self.sd(x)
        return ite(self.proper(), self.sd(x), num(1))

    def nearer_lo(self, x: Real) -> Bool:
        """The nearest boundary point of A to x is its lower end (used for worst cases)."""
        if self.has_lo is True and self.has_hi is False:
            return True
        if self.has_lo is False and self.has_hi is True:
            return False
        both = conj(self.has_lo, self.has_hi)
        return z3.Or(conj(self.has_lo, z3.Not(self.has_hi)), conj(both, x - self.lo <= self.hi - x))


class Modulus:
    """A drift bound w(h): a modulus of continuity, or the Lipschitz modulus L*h.

    The uninterpreted form is a function symbol `w` whose axioms are asserted only at the
    arguments a proof needs (`zero`, `mono`, `subadd`). For the Lipschitz form the axioms hold
    identically and the helpers return Python `True` (dropped by `conj`).
    """

    def __init__(self, name: str = "w", lipschitz: Real | Number | None = None) -> None:
        self.name = name
        if lipschitz is None:
            self.rate: Real | None = None
            self.fn: z3.FuncDeclRef | None = z3.Function(name, z3.RealSort(), z3.RealSort())
        else:
            self.rate = lipschitz if isinstance(lipschitz, z3.ArithRef) else num(lipschitz)
            self.fn = None

    @property
    def linear(self) -> bool:
        return self.fn is None

    def __call__(self, h: Real | Number) -> Real:
        arg = h if isinstance(h, z3.ArithRef) else num(h)
        if self.fn is None:
            assert self.rate is not None
            return self.rate * arg
        return self.fn(arg)

    def zero(self) -> Bool:
        """w(0) = 0."""
        return True if self.fn is None else self.fn(num(0)) == 0

    def mono(self, a: Real, b: Real) -> Bool:
        """0 <= a <= b -> w(a) <= w(b) (non-decreasing on [0, inf), the domain of w)."""
        if self.fn is None:
            return True
        if z3.is_rational_value(a) and a.as_fraction() == 0:
            return z3.Implies(a <= b, self.fn(a) <= self.fn(b))
        return z3.Implies(z3.And(0 <= a, a <= b), self.fn(a) <= self.fn(b))

    def nonneg(self, a: Real) -> Bool:
        """0 <= a -> 0 <= w(a): monotonicity between 0 and a, with w(0) = 0."""
        if self.fn is None:
            return True
        return conj(self.zero(), self.mono(num(0), a))

    def subadd(self, a: Real, b: Real, total: Real) -> Bool:
        """w(total) <= w(a) + w(b) where total = a + b (subadditivity)."""
        if self.fn is None:
            return True
        return z3.Implies(z3.And(0 <= a, 0 <= b, total == a + b), self.fn(total) <= self.fn(a) + self.fn(b))

    def drift(self, gap: Real, earlier: Real, later: Real) -> z3.BoolRef:
        """The drift bound between two times: earlier <= later -> gap <= w(later - earlier).

        Guarded by the time order: for the Lipschitz modulus an unguarded instance at a negative
        time difference would be false and would make part of a proof vacuous.
        """
        return z3.Implies(earlier <= later, gap <= self(later - earlier))


def real_fn(name: str) -> z3.FuncDeclRef:
    """A trajectory R -> R (time to certificate), uninterpreted."""
    return z3.Function(name, z3.RealSort(), z3.RealSort())


class Metric:
    """An arbitrary metric space: a sort of points, a distance and a set, all uninterpreted.

    Erosion is a predicate `E(x, r)` ("x in A (-) r") about which only the ball property of
    Def 3.2 is assumed, at the points a proof uses: E(x, r) and d(x, y) <= r imply y in A. Nothing
    else (no symmetry, no triangle inequality, no closedness unless a statement asks for it) is
    assumed, so a proof over `Metric` holds in every metric space and for every subset A.
    """

    def __init__(self, sort: str = "Point", region: str = "inA") -> None:
        self.P = z3.DeclareSort(sort)
        self.d = z3.Function("d", self.P, self.P, z3.RealSort())
        self.inA = z3.Function(region, self.P, z3.BoolSort())
        self.E = z3.Function("eroded", self.P, z3.RealSort(), z3.BoolSort())

    def traj(self, name: str) -> z3.FuncDeclRef:
        return z3.Function(name, z3.RealSort(), self.P)

    def ball(self, x: z3.ExprRef, y: z3.ExprRef, r: Real) -> z3.BoolRef:
        """The ball property of A (-) r at the pair (x, y)."""
        return z3.Implies(z3.And(self.E(x, r), self.d(x, y) <= r), self.inA(y))


def lipschitz_pairs(c: z3.FuncDeclRef, times: list[Fraction], rate: Fraction) -> list[z3.BoolRef]:
    """|c(a) - c(b)| <= rate |a - b| for every pair of the given (exact) time points.

    With all pairs asserted, the piecewise-linear interpolation of the values is rate-Lipschitz,
    so a model extends to a real trajectory.
    """
    out: list[z3.BoolRef] = []
    for i, a in enumerate(times):
        for b in times[i + 1 :]:
            out.append(zabs(c(num(b)) - c(num(a))) <= num(rate * abs(b - a)))
    return out


@dataclass(frozen=True)
class Infimum:
    """tau = inf{t >= 0 : exits(t)}, finite iff `finite`, by its two defining properties.

    `facts(eps, at)`: the approximation property at eps (an exit time in [tau, tau + eps), Skolem
    function `exit_<name>`) and the lower-bound property (no exit before tau; none at all when
    tau is infinite) at each time in `at`.
    """

    name: str
    tau: z3.ArithRef
    finite: z3.BoolRef
    exit_fn: z3.FuncDeclRef

    @staticmethod
    def named(name: str) -> Infimum:
        return Infimum(name, z3.Real(f"tau_{name}"), z3.Bool(f"finite_{name}"), real_fn(f"exit_{name}"))

    def exit_at(self, eps: Real) -> Real:
        return self.exit_fn(eps)

    def facts(self, exits: Callable[[Real], z3.BoolRef], eps: Real | None, at: list[Real]) -> list[z3.BoolRef]:
        out = [z3.Implies(self.finite, self.tau >= 0)]
        if eps is not None:
            e = self.exit_at(eps)
            out.append(z3.Implies(z3.And(self.finite, eps > 0), z3.And(self.tau <= e, e < self.tau + eps, exits(e))))
        for t in at:
            out.append(z3.Implies(z3.And(t >= 0, z3.Or(z3.Not(self.finite), t < self.tau)), z3.Not(exits(t))))
        return out

    def before(self, other: Infimum) -> z3.BoolRef:
        """self < other, with infinite horizons."""
        return z3.And(self.finite, z3.Or(z3.Not(other.finite), self.tau < other.tau))
