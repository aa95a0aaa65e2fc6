"""The truth, from docs/theory.md ("What cips-verify proves") and the README, in exact arithmetic.

For a spec (`specs.OSpec`) with drift bounds w_i(h) = L_i h (one per constraint, correction E5),
blind time b = dt + L_eff (L_eff = L_reg, or ceil(L_reg/dt)*dt when regenerations take effect
on the next sample, correction E1) and domain D (the certificate space; interior, boundary and
distances are relative to it):

  - d_i(x) = dist(x, D minus A_i) in the space's norm (0 outside A_i; None: never reached);
  - robust region RR = {x in D : d_i(x) >= r_i for every i}, r_i = w_i(b);
  - tau* = min_i sup{s : w_i(s) <= d_i(reset)} = min_i d_i(reset) / L_i;
  - tau_dt = the first sample k*dt at which the worst-case ball B_{w_i(k dt)}(reset), taken in D,
    leaves RR; in a convex D balls compose (B_a(B_b(x)) = B_{a+b}(x)), so with
    tau_rob = min_i (d_i(reset) - r_i) / L_i it is dt*(floor(tau_rob/dt) + 1), and 0 when the
    reset is outside RR;
  - a request at t lands at e(t) = t + L_reg (on_completion) or the first tick at or after
    t + L_reg (next_sample), and is safe iff e(t) <= tau*; the trigger time is the latest safe
    request (tau* - L_reg, resp. floor(tau*/dt)*dt - L_reg), trigger_sample the latest sample
    not after it;
  - a claimed region C is sound iff C intersected with D lies in RR; a claimed trigger time T iff
    e(T) <= tau*.

Distances: to a halfspace a.x + b >= 0, (a.x + b)/|a|_* (dual norm); to the complement of a ball of
the norm's own shape, rho - |x - c|_M (of a complement, |x - c|_M - rho); to the complement of a
Euclidean ball under the max or sum norm, the largest t with every vertex x + t*v of the norm's
ball inside (a convex set holds a polytope iff it holds its vertices), a root of a quadratic.
With a domain (halfspace constraints only), the distance to the polyhedron D cut by h <= 0: a
linear program for the max and sum norms, for quadratic norms the least distance among the
projections onto the faces' affine hulls that land in it (the nearest point is one of them).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property
from itertools import combinations, product

import sympy

from . import exact
from .exact import Q
from .lp import minimum
from .specs import Ball, Entry, Half, Norm, OSpec, Set, identity

Point = tuple[sympy.Expr, ...]


# -- norms --------------------------------------------------------------------------------------


def _matrix(norm: Norm, n: int) -> sympy.Matrix:
    m = norm.matrix if norm.kind == "weighted" else identity(n)
    return sympy.Matrix([[Q(v) for v in row] for row in m])


def quadratic(m: sympy.Matrix, u: Point) -> sympy.Expr:
    v = sympy.Matrix(u)
    return (v.T * m * v)[0, 0]


def norm_value(norm: Norm, u: Point) -> sympy.Expr:
    if norm.kind == "max":
        return sympy.Max(*[abs(Q(c)) for c in u])
    if norm.kind == "sum":
        return sum((abs(Q(c)) for c in u), sympy.Integer(0))
    return sympy.sqrt(quadratic(_matrix(norm, len(u)), u))


def dual(norm: Norm, a: Point) -> sympy.Expr:
    """|a|_* = sup{a.u : |u| <= 1}: sum for max, max for sum, sqrt(a^T M^-1 a) for M."""
    if norm.kind == "max":
        return sum((abs(Q(c)) for c in a), sympy.Integer(0))
    if norm.kind == "sum":
        return sympy.Max(*[abs(Q(c)) for c in a])
    return sympy.sqrt(quadratic(_matrix(norm, len(a)).inv(), a))


def vertices(norm: Norm, n: int) -> list[Point]:
    """The vertices of the unit ball of a polyhedral norm."""
    if norm.kind == "max":
        return [tuple(sympy.Integer(s) for s in signs) for signs in product((1, -1), repeat=n)]
    return [tuple(sympy.Integer(s if j == i else 0) for j in range(n)) for i in range(n) for s in (1, -1)]


def within(norm: Norm, u: Point, radius: sympy.Expr) -> bool:
    """|u| <= radius, exactly."""
    return exact.le(norm_value(norm, u), radius)


# -- sets -----------------------------------------------------------------------------------------


def value(s: Set, p: Point) -> sympy.Expr:
    """The slack of p in s (>= 0 inside)."""
    if isinstance(s, Half):
        return sum((Q(a) * Q(x) for a, x in zip(s.a, p)), Q(s.b))
    d = tuple(Q(x) - Q(c) for x, c in zip(p, s.center))
    q = quadratic(sympy.Matrix([[Q(v) for v in row] for row in s.shape]), d)
    return Q(s.rho2) - q if s.inside else q - Q(s.rho2)


def holds(s: Set, p: Point) -> bool:
    return exact.sign(value(s, p)) >= 0


def _rows(halves: tuple[Half, ...] | list[Half]) -> list[tuple[Point, sympy.Expr]]:
    """a.x + b >= 0 as G_k . x <= g_k."""
    return [(tuple(-Q(a) for a in h.a), Q(h.b)) for h in halves]


def _linear(h: Half, xs: Point) -> sympy.Expr:
    return sum((Q(a) * x for a, x in zip(h.a, xs)), Q(h.b))


def projection_dist2(m: sympy.Matrix, x0: Point, rows: list[tuple[Point, sympy.Expr]]) -> sympy.Rational | None:
    """min (y - x0)^T M (y - x0) over {y : G y <= g}; None if that set is empty.

    The nearest point is the projection onto the affine hull of the face it lies on: try every
    set of at most n active rows, keep the projections that land in the set, take the least."""
    n, minv, best = len(x0), m.inv(), None
    x = sympy.Matrix(list(x0))
    for k in range(0, min(n, len(rows)) + 1):
        for active in combinations(rows, k):
            if k == 0:
                y = x
            else:
                g_s = sympy.Matrix([list(r[0]) for r in active])
                a = g_s * minv * g_s.T
                if a.det() == 0:
                    continue
                lam = a.solve(sympy.Matrix([r[1] for r in active]) - g_s * x)
                y = x + minv * g_s.T * lam
            if all(sum(gi * yi for gi, yi in zip(r[0], y)) <= r[1] for r in rows):
                d2 = quadratic(m, tuple(y - x))
                best = d2 if best is None or d2 < best else best
    return best


def lp_dist(norm: Norm, first: list[Half], second: list[Half], n: int) -> sympy.Rational | None:
    """min |x - y| over x in the first polyhedron, y in the second, for a polyhedral norm
    (None if either is empty). A point is the polyhedron of its coordinates' bounds."""
    xs = sympy.symbols(f"px0:{n}", real=True)
    ys = sympy.symbols(f"py0:{n}", real=True)
    t = sympy.Symbol("pt", real=True)
    cons = [_linear(h, xs) >= 0 for h in first] + [_linear(h, ys) >= 0 for h in second]
    diff = [x - y for x, y in zip(xs, ys)]
    if norm.kind == "max":
        cons += [c for d in diff for c in (d <= t, -d <= t)]
    else:
        cons += [sum(s * d for s, d in zip(signs, diff)) <= t for signs in product((1, -1), repeat=n)]
    out = minimum(t, cons)
    return out.value if out.status == "optimal" else None


def point_halves(p: Point) -> list[Half]:
    """The point p as the polyhedron x_i >= p_i, -x_i >= -p_i."""
    n = len(p)
    out = []
    for i in range(n):
        e = tuple(Fraction(int(j == i)) for j in range(n))
        out.append(Half(e, -Fraction(str(p[i]))))
        out.append(Half(tuple(-v for v in e), Fraction(str(p[i]))))
    return out


# -- the oracle for one spec ------------------------------------------------------------------------


@dataclass(frozen=True)
class Truth:
    spec: OSpec

    @property
    def n(self) -> int:
        return self.spec.n

    @cached_property
    def effective_latency(self) -> sympy.Rational:
        s = self.spec
        if s.takes_effect == "next_sample":
            return Q(s.dt) * exact.ceil(Q(s.latency) / Q(s.dt))
        return Q(s.latency)

    @cached_property
    def blind(self) -> sympy.Rational:
        return Q(self.spec.dt) + self.effective_latency

    def rate(self, entry: Entry) -> sympy.Rational:
        return Q(self.spec.drift(entry))

    def radius(self, entry: Entry) -> sympy.Rational:
        return self.rate(entry) * self.blind

    def in_domain(self, p: Point) -> bool:
        return all(holds(d, p) for d in self.spec.domain)

    # distances ------------------------------------------------------------------------------

    @cached_property
    def _escapable(self) -> dict[Half, bool]:
        return {}

    def escapable(self, h: Half) -> bool:
        """D minus {h >= 0} is non-empty: inf of h over D is negative (or unbounded)."""
        if not self.spec.domain:
            return True
        if h not in self._escapable:
            self._escapable[h] = self._reaches(h)
        return self._escapable[h]

    def _reaches(self, h: Half) -> bool:
        xs = sympy.symbols(f"px0:{self.n}", real=True)
        out = minimum(_linear(h, xs), [_linear(d, xs) >= 0 for d in self.spec.domain])
        return out.status == "unbounded" or (out.status == "optimal" and out.value < 0)

    def dist(self, entry: Entry, p: Point) -> sympy.Expr | None:
        """dist(p, D minus A_i) in the space's norm; 0 when p is outside A_i; None: unreachable."""
        s, norm = entry.set, self.spec.norm
        if not holds(s, p):
            return sympy.Integer(0)
        if isinstance(s, Half):
            if not self.spec.domain:
                return value(s, p) / dual(norm, s.a)
            if not self.escapable(s):
                return None
            outside = [*self.spec.domain, Half(tuple(-a for a in s.a), -s.b)]
            if norm.kind in ("max", "sum"):
                return lp_dist(norm, point_halves(p), outside, self.n)
            return sympy.sqrt(projection_dist2(_matrix(norm, self.n), p, _rows(outside)))
        assert not self.spec.domain, "the generators put balls in specs without a domain"
        d = tuple(Q(x) - Q(c) for x, c in zip(p, s.center))
        rho = sympy.sqrt(Q(s.rho2))
        if norm.kind in ("euclidean", "weighted"):
            size = sympy.sqrt(quadratic(_matrix(norm, self.n), d))
            return rho - size if s.inside else size - rho
        assert s.inside, "ball complements are generated under quadratic norms only"
        n, d2 = self.n, sum(c**2 for c in d)
        if norm.kind == "max":  # max_v |d + t v|^2 = |d|^2 + 2 t |d|_1 + n t^2
            l1 = sum(abs(c) for c in d)
            return (-l1 + sympy.sqrt(l1**2 + n * (Q(s.rho2) - d2))) / n
        linf = sympy.Max(*[abs(c) for c in d])  # sum norm: max_i |d +- t e_i|^2 = |d|^2 + 2 t |d|_inf + t^2
        return -linf + sympy.sqrt(linf**2 + Q(s.rho2) - d2)

    def in_robust(self, p: Point) -> bool:
        if not self.in_domain(p):
            return False
        for e in self.spec.entries:
            d = self.dist(e, p)
            if d is not None and exact.lt(d, self.radius(e)):
                return False
        return True

    # horizons --------------------------------------------------------------------------------

    @cached_property
    def reset_dists(self) -> tuple[sympy.Expr | None, ...]:
        x0 = tuple(Q(v) for v in self.spec.reset)
        return tuple(self.dist(e, x0) for e in self.spec.entries)

    @cached_property
    def tau_pieces(self) -> tuple[sympy.Expr | None, ...]:
        return tuple(None if d is None else d / self.rate(e) for d, e in zip(self.reset_dists, self.spec.entries))

    @staticmethod
    def _least(values) -> sympy.Expr | None:
        finite = [v for v in values if v is not None]
        if not finite:
            return None
        best = finite[0]
        for v in finite[1:]:
            if exact.lt(v, best):
                best = v
        return best

    @cached_property
    def tau_star(self) -> sympy.Expr | None:
        return self._least(self.tau_pieces)

    @cached_property
    def binding(self) -> tuple[int, ...]:
        """Indices of the constraints whose horizon is tau* (several on a tie)."""
        if self.tau_star is None:
            return ()
        return tuple(i for i, t in enumerate(self.tau_pieces) if t is not None and exact.eq(t, self.tau_star))

    @cached_property
    def reset_in_robust(self) -> bool:
        return self.in_domain(tuple(Q(v) for v in self.spec.reset)) and all(
            d is None or exact.le(self.radius(e), d) for d, e in zip(self.reset_dists, self.spec.entries)
        )

    @cached_property
    def axiom(self) -> bool:
        """The reset is strictly inside every eroded constraint (relative interior, E6)."""
        return self.in_domain(tuple(Q(v) for v in self.spec.reset)) and all(
            d is None or exact.lt(self.radius(e), d) for d, e in zip(self.reset_dists, self.spec.entries)
        )

    @cached_property
    def tau_robust(self) -> sympy.Expr | None:
        return self._least(
            [None if d is None else (d - self.radius(e)) / self.rate(e) for d, e in zip(self.reset_dists, self.spec.entries)]
        )

    @cached_property
    def tau_dt(self) -> sympy.Rational | None:
        if self.tau_robust is None:
            return None
        if not self.reset_in_robust:
            return sympy.Integer(0)
        dt = Q(self.spec.dt)
        return dt * (exact.floor(self.tau_robust / dt) + 1)

    @cached_property
    def min_inter_request(self) -> sympy.Rational | None:
        if self.tau_robust is None or not self.reset_in_robust:
            return None
        dt = Q(self.spec.dt)
        return dt * (exact.floor((self.effective_latency + self.tau_robust) / dt) + 1)

    def lands(self, t: sympy.Expr) -> sympy.Expr:
        """e(t): when a request sent at t takes effect."""
        done = Q(t) + Q(self.spec.latency)
        if self.spec.takes_effect == "next_sample":
            dt = Q(self.spec.dt)
            return dt * exact.ceil(done / dt)
        return done

    @cached_property
    def trigger_time(self) -> sympy.Expr | None:
        if self.tau_star is None:
            return None
        if self.spec.takes_effect == "next_sample":
            dt = Q(self.spec.dt)
            return dt * exact.floor(self.tau_star / dt) - Q(self.spec.latency)
        return self.tau_star - Q(self.spec.latency)

    @cached_property
    def trigger_sample(self) -> sympy.Rational | None:
        if self.trigger_time is None:
            return None
        dt = Q(self.spec.dt)
        return dt * exact.floor(self.trigger_time / dt)

    @cached_property
    def feasible(self) -> bool:
        """Some request lands in time: not (trigger < 0 while the horizon is positive)."""
        return not (self.trigger_time is not None and exact.sign(self.trigger_time) < 0 and exact.sign(self.tau_star) > 0)

    @cached_property
    def latency_fits(self) -> bool:
        return self.tau_dt is None or exact.le(self.effective_latency, self.tau_dt)

    # claims ----------------------------------------------------------------------------------

    def trigger_sound(self, t: Fraction) -> bool:
        return self.tau_star is None or exact.le(self.lands(Q(t)), self.tau_star)

    def region_sound(self, claim: tuple[Set, ...]) -> bool | None:
        """C (the claim) intersected with D lies in RR; None where the oracle cannot decide."""
        verdicts = [self._claim_in(claim, e) for e in self.spec.entries]
        if any(v is False for v in verdicts):
            return False
        return None if any(v is None for v in verdicts) else True

    def _claim_in(self, claim: tuple[Set, ...], entry: Entry) -> bool | None:
        s, norm, r, n = entry.set, self.spec.norm, self.radius(entry), self.n
        if all(isinstance(c, Half) for c in claim):
            xs = sympy.symbols(f"px0:{n}", real=True)
            region = [_linear(c, xs) >= 0 for c in claim]
            if isinstance(s, Half):
                if self.spec.domain and not self.escapable(s):
                    return True
                low = minimum(_linear(s, xs), region + [_linear(d, xs) >= 0 for d in self.spec.domain])
                if low.status == "infeasible":
                    return True
                if low.status == "optimal" and exact.le(r * dual(norm, s.a), low.value):
                    return True  # inside the erosion in R^n, hence inside it relative to D
                if not self.spec.domain:
                    return False
                if norm.kind in ("max", "sum"):  # dist(C cut by D, D cut by h <= 0) >= r
                    outside = [*self.spec.domain, Half(tuple(-a for a in s.a), -s.b)]
                    gap = lp_dist(norm, [*claim, *self.spec.domain], outside, n)
                    return gap is None or exact.le(r, gap)
                return None  # a quadratic norm in a domain: the distance of two polyhedra is not computed
            if s.inside or self.spec.domain:
                return None
            d2 = projection_dist2(_matrix(norm, n), tuple(Q(c) for c in s.center), _rows(list(claim)))
            return d2 is None or exact.le(sympy.sqrt(Q(s.rho2)) + r, sympy.sqrt(d2))
        (ball,) = claim
        assert isinstance(ball, Ball) and ball.inside and not self.spec.domain
        shape = sympy.Matrix([[Q(v) for v in row] for row in ball.shape])
        c1, rho1 = tuple(Q(v) for v in ball.center), sympy.sqrt(Q(ball.rho2))
        if isinstance(s, Half):  # min of h over the ellipsoid
            low = value(s, c1) - rho1 * sympy.sqrt(quadratic(shape.inv(), tuple(Q(a) for a in s.a)))
            return exact.le(r * dual(norm, s.a), low)
        offset = tuple(a - Q(b) for a, b in zip(c1, s.center))
        rho = sympy.sqrt(Q(s.rho2))
        if norm.kind in ("euclidean", "weighted"):
            size = sympy.sqrt(quadratic(shape, offset))
            return exact.le(size + rho1, rho - r) if s.inside else exact.le(rho + r, size - rho1)
        return all(
            exact.le(sympy.sqrt(sum((o + r * v) ** 2 for o, v in zip(offset, vert))) + rho1, rho) for vert in vertices(norm, n)
        )

    def escapes(self, region_holds, x: Point, u: Point, delta: sympy.Expr) -> tuple[int, ...]:
        """The constraints an escape witness (sample x, drift u over delta) leaves, exactly:
        0 <= delta <= dt + L_eff, x in D and in the region, x + u in D, |u| <= w_i(delta) and
        x + u outside A_i. Empty when the witness shows nothing."""
        y = tuple(a + b for a, b in zip(x, u))
        if not (
            exact.le(0, delta) and exact.le(delta, self.blind) and self.in_domain(x) and region_holds(x) and self.in_domain(y)
        ):
            return ()
        return tuple(
            i for i, e in enumerate(self.spec.entries) if within(self.spec.norm, u, self.rate(e) * delta) and not holds(e.set, y)
        )
