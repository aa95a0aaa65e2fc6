"""The kernel builds every obligation's statement from the spec, and decides it exactly.

From the kernel's own reading of the spec (`reader`) and nothing a certificate says:

- r_k = L_k (dt + L_eff), L_eff = L_reg when a regeneration takes effect on completion and
  ceil(L_reg / dt) dt when it takes effect on the next sample (ERRATA E1; Def 3.2);
- each constraint's share of the robust region A (-) r by an exact rule whose soundness is a
  closed argument (Def 3.2, E7): a halfspace a.x + c >= 0 moves by r ||a||_* (Hoelder's
  inequality, the dual norm with exact coefficients); a ball or ball complement of the
  space's own euclidean norm has radius rho - r or rho + r (triangle inequality); a euclidean
  ball under the max or sum norm keeps every vertex of the polyhedral r-ball inside (a finite
  check: the ball is convex). A constraint without a rule gets the region of an SOS
  certificate the certificate supplies (evidence), accepted only when its claim is about this
  very constraint, this norm and a radius >= r_k, and `sos.failure` finds it exact;
- tau* = min_k d_k / L_k with d_k the exact distance from the reset to the complement of the
  constraint (Def 3.4, Thm 4.5(1), E8, E9), tau_dt = the first sample k dt with L k dt beyond
  the distance to the complement of the robust share, the trigger tau* - L_reg (on
  completion) or floor(tau*/dt) dt - L_reg (next sample), the trigger sample on the grid
  below it, and when a request takes effect (Thm 4.8, E1, E10).

A `Decision` is proved, refuted, or None: the kernel has no rule for this statement and says
why (never a guess). Only Lipschitz drift bounds are read; a modulus of continuity is not.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from fractions import Fraction

from . import brackets, line, modulus, sos
from .brackets import Evidence
from .modulus import biggest, smallest
from .surd import compare
from .reader import (Constraint, Poly, Spec, Unsupported, constraint, evaluate, identity, interval, multiple, plus,
                     times, unit)
from .surd import Surd


@dataclass(frozen=True, slots=True)
class Decision:
    verdict: str | None  # "proved", "refuted", or None: not re-derived
    reason: str


@dataclass(slots=True)
class Derived:
    radii: list[Fraction | None] = field(default_factory=list)
    region: list[tuple[Poly, str]] = field(default_factory=list)  # (share >= 0, where from)
    quantities: dict[str, Fraction] = field(default_factory=dict)
    binding: str | None = None
    decisions: dict[str, Decision] = field(default_factory=dict)
    brackets: dict[str, tuple] = field(default_factory=dict)  # quantity: (lo, hi) when only bracketed
    unshared: list[int] = field(default_factory=list)  # constraints without a robust share
    never: list[int] = field(default_factory=list)  # constraints the domain never lets the certificate violate


def linear(g: Poly, n: int) -> tuple[list[Fraction], Fraction] | None:
    """g = a.x + c, or None when g has a term of degree 2 or more."""
    if any(sum(m) > 1 for m in g):
        return None
    return [g.get(unit(n, i), Fraction(0)) for i in range(n)], g.get((0,) * n, Fraction(0))


Matrix = tuple[tuple[Fraction, ...], ...]


def pivots(w: tuple[tuple[Fraction, ...], ...]) -> list[Fraction] | None:
    """The pivots d_1.. of W = L D L^T by elimination in exact rationals, up to the first that is
    not positive (None: W is not square and symmetric). W is positive definite iff there are n,
    all positive: d_1 ... d_k is W's k-th leading principal minor (Sylvester's criterion)."""
    n = len(w)
    if any(len(row) != n for row in w) or any(w[i][j] != w[j][i] for i in range(n) for j in range(i)):
        return None
    a, out = [list(row) for row in w], []
    for k in range(n):
        out.append(a[k][k])
        if a[k][k] <= 0:
            break
        for i in range(k + 1, n):
            f = a[i][k] / a[k][k]
            a[i] = [x - f * y for x, y in zip(a[i], a[k])]
    return out


def matrix(spec: Spec) -> Matrix | None:
    """The form whose balls are the norm's (W, or the identity); None: W is not positive definite."""
    n = len(spec.coordinates)
    if spec.norm != "weighted":
        return identity(n)
    d = pivots(spec.weights)
    return spec.weights if d is not None and len(d) == n and d[-1] > 0 else None


def solve(w: Matrix, b: list[Fraction]) -> list[Fraction]:
    """y with W y = b, W positive definite (elimination needs no row exchange)."""
    n = len(w)
    a = [list(row) + [v] for row, v in zip(w, b)]
    for k in range(n):
        for i in range(n):
            if i != k:
                f = a[i][k] / a[k][k]
                a[i] = [x - f * y for x, y in zip(a[i], a[k])]
    return [a[i][n] / a[i][i] for i in range(n)]


def form(w: Matrix, v: list[Fraction]) -> Fraction:
    """v' W v."""
    return sum(w[i][j] * v[i] * v[j] for i in range(len(v)) for j in range(len(v)))


def ball(g: Poly, n: int, w: Matrix | None) -> tuple[bool, list[Fraction], Fraction] | None:
    """g = lam (rho^2 - (x - c)' W (x - c)) (a ball of W, True) or lam ((x - c)' W (x - c) - rho^2)
    (its complement, False), lam > 0: the quadratic part x' Q x of g is a non-zero multiple mu W."""
    if w is None or any(sum(m) > 2 for m in g):
        return None
    q = [[g.get(tuple(a + b for a, b in zip(unit(n, i), unit(n, j))), Fraction(0)) / (1 if i == j else 2)
          for j in range(n)] for i in range(n)]
    mu = q[0][0] / w[0][0]
    if mu == 0 or any(q[i][j] != mu * w[i][j] for i in range(n) for j in range(n)):
        return None
    inside = mu < 0
    h = {m: c / abs(mu) for m, c in g.items()}
    b = [h.get(unit(n, i), Fraction(0)) / 2 for i in range(n)]
    k = h.get((0,) * n, Fraction(0))
    if inside:  # -x'Wx + 2b.x + k = rho^2 - (x - c)'W(x - c) with W c = b
        center = solve(w, b)
        rho2 = k + form(w, center)
    else:  # x'Wx + 2b.x + k = (x - c)'W(x - c) - rho^2 with W c = -b
        center = solve(w, [-v for v in b])
        rho2 = form(w, center) - k
    return (inside, center, rho2) if rho2 > 0 else None


@dataclass(frozen=True, slots=True)
class Slab:
    """g = -lam (a.x)^2 + mu a.x + c0 with two real roots t1 < t2 (model/shapes.py `Slab`): the
    faces f1 = a.x - t1 >= 0 and f2 = t2 - a.x >= 0 both hold (lam > 0, `inside`) or one fails or
    is met (lam < 0, the closed complement of the open slab). `middle` = (t1 + t2)/2 = mu/(2 lam)
    is rational even where the roots are surds."""

    inside: bool
    normal: list[Fraction]
    faces: tuple[Poly, Poly]
    middle: Fraction


def slab(g: Poly, n: int) -> Slab | None:
    """The slab or slab complement g >= 0 is, when g's quadratic part is -lam (a.x)^2 (rank one),
    its linear part is parallel to a and the discriminant mu^2 + 4 lam c0 is positive; in 1-D a
    slab is a ball and keeps the ball rules (as in check)."""
    if n < 2 or any(sum(m) > 2 for m in g):
        return None
    q = [[g.get(tuple(a + b for a, b in zip(unit(n, i), unit(n, j))), Fraction(0)) / (1 if i == j else 2)
          for j in range(n)] for i in range(n)]
    pivot = next((i for i in range(n) if q[i][i]), None)
    if pivot is None:
        return None
    lam = -q[pivot][pivot]
    a = [-q[j][pivot] / lam for j in range(n)]
    mu, c0 = g.get(unit(n, pivot), Fraction(0)), g.get((0,) * n, Fraction(0))
    if any(-q[i][j] != lam * a[i] * a[j] or g.get(unit(n, i), Fraction(0)) != mu * a[i]
           for i in range(n) for j in range(n)):
        return None
    discriminant = mu * mu + 4 * lam * c0
    if discriminant <= 0:
        return None
    t1, t2 = (Surd(mu / (2 * lam), s / (2 * abs(lam)), discriminant).exact() for s in (-1, 1))
    ax = {unit(n, i): v for i, v in enumerate(a) if v}
    return Slab(lam > 0, a, (plus(ax, {(0,) * n: t1}, Fraction(-1)), plus({(0,) * n: t2}, ax, Fraction(-1))),
                mu / (2 * lam))


HALFSPACE, SLAB, BALL, VERTEX, SOS = "halfspace", "slab", "ball", "vertex", "certified SOS inner set"


def rule(g: Poly, spec: Spec) -> tuple[str, object]:
    """Which erosion rule the constraint g >= 0 has under the spec's norm (`share`): a halfspace's
    dual norm, each face's for a slab (Hoelder on the normal for its complement), the triangle
    inequality for a ball or ball complement of a quadratic norm, the vertex rule for a euclidean
    ball under max or sum; else only an SOS certificate (E7)."""
    n = len(spec.coordinates)
    if linear(g, n) is not None:
        return HALFSPACE, None
    faces = slab(g, n)
    if faces is not None:
        return SLAB, faces
    shape = ball(g, n, matrix(spec))
    if shape is not None and spec.norm in ("euclidean", "weighted"):
        return BALL, shape
    return (VERTEX, shape) if shape is not None and shape[0] else (SOS, None)


def exact_shape(g: Poly, spec: Spec) -> bool:
    return rule(g, spec)[0] != SOS


def dual(a: list[Fraction], spec: Spec) -> Fraction | Surd | None:
    """||a||_* of the space's norm, exactly: sum |a_i|, max |a_i|, sqrt(a.a), sqrt(a' W^-1 a) (Def 3.2)."""
    if spec.norm == "max":
        return sum(abs(v) for v in a)
    if spec.norm == "sum":
        return max(abs(v) for v in a)
    w = matrix(spec)
    return None if w is None else Surd.sqrt(sum(p * q for p, q in zip(a, solve(w, a)))).exact()


def sphere(center: list[Fraction], rho2: Fraction | Surd, sign: int, w: Matrix, shift: list[Fraction] | None = None) -> Poly:
    """sign (rho^2 - (x + shift - c)' W (x + shift - c)) as a polynomial."""
    n = len(center)
    offsets = [{m: v for m, v in ((unit(n, i), Fraction(1)), ((0,) * n, (shift[i] if shift else 0) - center[i])) if v}
               for i in range(n)]
    out: Poly = {(0,) * n: rho2}
    for i in range(n):
        for j in range(n):
            out = plus(out, times(offsets[i], offsets[j]), -w[i][j])
    return {m: c * sign for m, c in out.items() if c}


def _exactly(f):
    """f(), or None where it needs two radicands in one number (`surd.Unsupported`)."""
    try:
        return f()
    except Unsupported:
        return None


def vertices(r: Fraction, spec: Spec) -> list[list[Fraction]]:
    """The vertices of the norm's r-ball: (+-r, ..., +-r) for max, +-r e_i for sum."""
    n = len(spec.coordinates)
    if spec.norm == "max":
        return [[r if (k >> i) & 1 else -r for i in range(n)] for k in range(2 ** n)]
    return [[s * r * v for v in row] for row in identity(n) for s in (1, -1)]


@dataclass(frozen=True, slots=True)
class Share:
    polys: tuple[Poly, ...]
    rule: str
    distance: Fraction | Surd | None  # from the reset to the complement of A_k (None: not exact here)
    robust_distance: Fraction | Surd | None  # from the reset to the complement of the share
    never: bool = False  # the domain never lets the certificate violate A_k: no erosion, no horizon


def _never(g: Poly, spec: Spec) -> bool:
    """g >= 0 on the whole domain D (model/erosion.py `erode_in_domain`, its first case): g = sum_j
    lam_j d_j + c with lam >= 0 over linearly independent domain rows d_j and c >= 0 (Farkas). The
    least c over D is a linear program whose dual optimum, when D is not empty, is attained at such
    a basic lam, so trying every independent subset of rows decides it exactly."""
    n = len(spec.coordinates)
    a, c = linear(g, n)
    rows = [linear(d, n) for d in spec.domain]
    for size in range(1, min(n, len(rows)) + 1):
        for subset in itertools.combinations(rows, size):
            lam = _combination([row[0] for row in subset], a)
            if lam is not None and all(v >= 0 for v in lam) and compare(
                    c - sum(v * row[1] for v, row in zip(lam, subset)), 0) >= 0:
                return True
    return False


def _combination(columns: list[list[Fraction]], target: list[Fraction]) -> list[Fraction] | None:
    """lam with sum_j lam_j columns_j = target for linearly independent columns (exact
    elimination); None when the columns are dependent or target is not in their span."""
    k = len(columns)
    rows = [[col[i] for col in columns] + [target[i]] for i in range(len(target))]
    for j in range(k):
        p = next((i for i in range(j, len(rows)) if rows[i][j] != 0), None)
        if p is None:
            return None
        rows[j], rows[p] = rows[p], rows[j]
        for i in range(len(rows)):
            if i != j and rows[i][j]:
                f = rows[i][j] / rows[j][j]
                rows[i] = [x - f * y for x, y in zip(rows[i], rows[j])]
    if any(row[k] != 0 for row in rows[k:]):
        return None
    return [rows[j][k] / rows[j][j] for j in range(k)]


def _nearest(a: list[Fraction], spec: Spec) -> list[list[Fraction]]:
    """Directions u with a.u = -||a||_* ||u|| (Hoelder's equality case, negated): -W^-1 a for a
    quadratic norm, -sign(a) for max, -sign(a_j) e_j at each largest |a_j| for sum."""
    sign = [Fraction((v > 0) - (v < 0)) for v in a]
    if spec.norm == "max":
        return [[-v for v in sign]]
    if spec.norm == "sum":
        top = max(abs(v) for v in a)
        return [[-sign[j] if i == j else Fraction(0) for i in range(len(a))] for j in range(len(a)) if abs(a[j]) == top]
    return [[-v for v in solve(matrix(spec), a)]]


def _halfspace(g: Poly, r: Fraction, spec: Spec, how: str) -> Share | None:
    """A face a.x + c >= 0 moved by r ||a||_* (Hoelder), relative to the domain D as check erodes
    it (ERRATA: interior and boundary relative to the space): never violated in D, nothing to
    erode; a nearest direction u that D recedes along (d_j . u >= 0), the R^n rule is exact in D
    (x + t u stays in D and meets the face at g(x)/||a||_*, which is also the reset's distance
    inside D); otherwise not re-derived (check keeps a smaller, inexact region or cuts the face)."""
    n = len(spec.coordinates)
    a = linear(g, n)[0]
    norm = dual(a, spec)
    if norm is None or norm == 0:
        return None
    if spec.domain:
        if _never(g, spec):
            return Share((), how + ", never violated in the domain", None, None, True)
        rows = [linear(d, n)[0] for d in spec.domain]
        if not any(all(sum(p * q for p, q in zip(row, u)) >= 0 for row in rows) for u in _nearest(a, spec)):
            return None
        how += ", exact in the domain (it recedes along a nearest direction)"
    eroded = _exactly(lambda: plus(g, {(0,) * n: r * norm}, Fraction(-1)))
    d = _exactly(lambda: evaluate(g, spec.reset) / norm) if spec.reset else None
    return None if eroded is None else Share((eroded,), how, d, _exactly(lambda: d - r) if d is not None else None)


def _meet(parts: list[Share | None], how: str) -> Share | None:
    """The share of an intersection (erosion distributes over it, E7): every part's polynomials,
    the least distance; a part the domain never violates adds nothing."""
    if None in parts:
        return None
    live = [p for p in parts if not p.never]
    if not live:
        return Share((), how, None, None, True)
    ends = [[p.distance for p in live], [p.robust_distance for p in live]]
    d, rd = (None if None in e else smallest(e) for e in ends)
    return Share(tuple(q for p in live for q in p.polys), how, d, rd)


def share(k: int, c: Constraint, r: Fraction, spec: Spec, claims: dict[int, sos.Embedded]) -> Share | None:
    n = len(spec.coordinates)
    x0 = spec.reset
    kind, shape = rule(c.g, spec)
    if kind == HALFSPACE:
        return _halfspace(c.g, r, spec, "halfspace, dual norm")
    if kind == SLAB and shape.inside:
        return _meet([_halfspace(f, r, spec, "slab face, dual norm") for f in shape.faces], "slab, each face by the dual norm")
    if kind == SLAB:
        # B_r(x) projects onto a as [a.x - r||a||_*, a.x + r||a||_*], which misses the open slab
        # t1 < a.x < t2 iff f1 + r||a||_* <= 0 or f2 + r||a||_* <= 0: -(f1 + s)(f2 + s) >= 0
        norm = dual(shape.normal, spec)
        grown = [_exactly(lambda f=f: plus(f, {(0,) * n: r * norm})) for f in shape.faces]
        eroded = None if None in grown else _exactly(lambda: {m: -v for m, v in times(*grown).items()})
        d = None if x0 is None else _exactly(lambda: biggest([-evaluate(f, x0) for f in shape.faces]) / norm)
        return None if eroded is None or spec.domain else Share(
            (eroded,), "slab complement, the gap grown by r ||a||_* on each side (Hoelder on the normal)", d,
            None if d is None else _exactly(lambda: d - r))
    w = matrix(spec)
    if kind in (BALL, VERTEX) and spec.domain:
        return None  # cut by the domain the R^n erosion is smaller than A_k (-) r_k: no exact share (check: inexact)
    if kind == BALL:
        inside, center, rho2 = shape
        rho = Surd.sqrt(rho2).exact()
        gap = None if x0 is None else Surd.sqrt(form(w, [p - q for p, q in zip(x0, center)])).exact()
        if inside and rho <= r:
            return None
        radius = _exactly(lambda: (rho - r) ** 2 if inside else (rho + r) ** 2)
        d = None if gap is None else _exactly(lambda: rho - gap if inside else gap - rho)
        how = "ball of the norm, triangle inequality" if inside else "ball complement of the norm, triangle inequality"
        return None if radius is None else Share((sphere(center, radius, 1 if inside else -1, w),), how, d,
                                                 None if d is None else _exactly(lambda: d - r))
    if kind == VERTEX:
        polys = tuple(sphere(shape[1], shape[2], 1, w, v) for v in vertices(r, spec))
        d = None if x0 is None else _vertex_distance(shape[1], shape[2], x0, spec)
        return Share(polys, "euclidean ball, every vertex of the norm's ball inside", d,
                     None if d is None else _exactly(lambda: d - r))
    claim = claims.get(k)
    if claim is None:
        return None
    if claim.coordinates != spec.coordinates or claim.norm != spec.norm or claim.radius < r:
        raise Unsupported(f"admissible[{k}]: the SOS certificate is for another space, norm or a radius below {r}")
    if not multiple(claim.constraint, c.g):
        raise Unsupported(f"admissible[{k}]: the SOS certificate is about another constraint than {c.text!r}")
    why = sos.failure(claim)
    if why is not None:
        raise Unsupported(f"admissible[{k}]: the SOS certificate does not prove its claim: {why}")
    return Share(claim.region, SOS, None, None)


def _vertex_distance(center: list[Fraction], rho2: Fraction, x0: tuple[Fraction, ...], spec: Spec) -> Surd | None:
    """The distance from x0 to the outside of the euclidean ball |x - c|^2 <= rho2 under the max or
    sum norm: the largest d with every vertex x0 + d v of the norm's unit ball inside (the ball is
    convex), i.e. the least positive root over the vertices of |x0 - c + d v|^2 = rho2. The vertices
    come in pairs v, -v, so the roots (-b + sqrt(b^2 - n k))/n over them are those with +b."""
    e = [a - b for a, b in zip(x0, center)]
    k = sum(v * v for v in e) - rho2
    if k >= 0:
        return None
    n = len(e)
    if spec.norm == "max":  # v in {-1, 1}^n: n d^2 + 2 d (s.e) + k = 0
        roots = [Surd(b / n, Fraction(1, n), b * b - n * k)
                 for b in (sum(e[i] * (1 if (m >> i) & 1 else -1) for i in range(n)) for m in range(2 ** n))]
    else:  # v = +-e_i: d^2 + 2 d s e_i + k = 0
        roots = [Surd(s * e[i], Fraction(1), e[i] * e[i] - k) for i in range(n) for s in (1, -1)]
    return smallest(roots)


def anchor(spec: Spec) -> tuple[Fraction, ...] | None:
    """A point the kernel starts from: the reset, or for a reset set the centre of one of its
    balls when that centre is in the set (checked exactly)."""
    if spec.reset is not None or not spec.reset_set:
        return spec.reset
    n = len(spec.coordinates)
    for p in spec.reset_set:
        shape = ball(p, n, identity(n))
        if shape is not None and shape[0] and all(evaluate(q, tuple(shape[1])) >= 0 for q in spec.reset_set):
            return tuple(shape[1])
    return None


def same_region(a: list[Poly], b: list[Poly]) -> bool:
    return all(any(multiple(p, q) for q in b) for p in a) and all(any(multiple(q, p) for p in a) for q in b)


def effective_latency(spec: Spec) -> Fraction:
    return math.ceil(spec.latency / spec.dt) * spec.dt if spec.next_sample else spec.latency


def takes_effect(t: Fraction, spec: Spec) -> Fraction:
    """When a request at t takes effect (ERRATA E1): on completion, or at the next sample."""
    return math.ceil((t + spec.latency) / spec.dt) * spec.dt if spec.next_sample else t + spec.latency


def _norm(v: list[Fraction], spec: Spec) -> tuple[Fraction, bool]:
    """||v|| as (value, squared?): a quadratic norm (euclidean, weighted) is compared by its square."""
    if spec.norm == "max":
        return max(abs(x) for x in v), False
    if spec.norm == "sum":
        return sum(abs(x) for x in v), False
    w = matrix(spec)
    if w is None:
        raise Unsupported("a weight matrix that is not positive definite")
    return form(w, v), True


def derive(spec: Spec, claims: dict[int, sos.Embedded], escape: dict[str, Fraction] | None = None,
           evidence: Evidence = Evidence(), claimed_tau: Fraction | Surd | None = None) -> Derived:
    """Every statement the kernel can build for this spec, decided; None where it cannot.

    `claims` are the certificate's SOS certificates, `escape` its counterexample of the axiom
    (drift values by SMT name), `evidence` its balls and exits around the resets (`brackets`):
    evidence, each checked before it is used. `claimed_tau` is the certificate's tau*, used for
    the trigger only when tau* is a bracket and it lies inside (Thm 4.8 from tau*'s value)."""
    out = Derived()
    no = lambda why: Decision(None, why)  # noqa: E731
    drift = [c.drift if c.own else spec.drift for c in spec.constraints]  # an own drift not read: None, never the spec's
    if any(w is None for w in drift):
        for oid in ("erosion.soundness", "erosion.sos", "sampling.latency_safety", "erosion.interior",
                    "horizon.continuous", "horizon.sampled", "regeneration.latency", "horizon.trigger",
                    "drift.modulus", "drift.trajectory", "horizon.trajectory", "claims.robust_region",
                    "claims.trigger_time", "composition.binding", "regeneration.axiom"):
            out.decisions[oid] = no("the drift is not a max or sum of L*h and sigma*sqrt(h) terms with "
                                    "non-negative coefficients (the moduli the kernel reads)")
        out.decisions.update(_wellformed(spec))
        return out
    latency = effective_latency(spec)
    out.radii = [modulus.value(w, spec.dt + latency) for w in drift]
    shares = [share(k, c, r, spec, claims) for k, (c, r) in enumerate(zip(spec.constraints, out.radii))]
    out.unshared = [k for k, s in enumerate(shares) if s is None]
    out.never = [k for k, s in enumerate(shares) if s is not None and s.never]
    for k, s in enumerate(shares):
        if s is not None:
            out.region += [(p, s.rule) for p in s.polys]
    out.decisions.update(_wellformed(spec))
    out.decisions["drift.modulus"] = (
        Decision("proved", "w(h) = max_i (A_i h + B_i sqrt(h)) with A_i, B_i >= 0 is non-decreasing, subadditive, 0 at 0")
        if all(a >= 0 and b >= 0 for w in drift for a, b in w) else Decision("refuted", "a negative Lipschitz bound"))
    exact_rule = [k for k, s in enumerate(shares) if s is not None and s.rule != SOS]
    sos_rule = [k for k, s in enumerate(shares) if s is not None and s.rule == SOS]
    if out.unshared:
        missing = ", ".join(f"admissible[{k}]" for k in out.unshared)
        for oid in ("sampling.latency_safety", "erosion.interior", "regeneration.axiom", "horizon.sampled",
                    "regeneration.latency", "horizon.trigger", "claims.robust_region"):
            out.decisions[oid] = no(f"no exact erosion rule or verified SOS certificate for {missing}")
    else:
        out.decisions["sampling.latency_safety"] = Decision("proved", "each share lies in A_k (-) r_k (its rule)")
        start = anchor(spec)
        inside = all(evaluate(p, start) > 0 for p, _ in out.region) if start else False
        out.decisions["erosion.interior"] = (Decision("proved", "the reset is strictly inside every share") if inside
                                             else no("no interior point found"))
        if spec.reset:
            out.decisions["regeneration.axiom"] = _axiom(spec, out, escape or {})
    if exact_rule:
        out.decisions["erosion.soundness"] = Decision("proved", "by the exact rules: " + ", ".join(
            sorted({shares[k].rule for k in exact_rule})))
    if sos_rule:
        out.decisions["erosion.sos"] = Decision("proved", "the SOS certificates are exact and about these constraints")
    live = [k for k, s in enumerate(shares) if s is None or not s.never]  # a face never violated has no horizon
    _horizons(spec, [spec.constraints[k] for k in live], [shares[k] for k in live], [drift[k] for k in live], out,
              evidence, claimed_tau)
    _trajectory(spec, drift, out)
    _claims(spec, shares, drift, out)
    return out


def _axiom(spec: Spec, out: Derived, escape: dict[str, Fraction]) -> Decision:
    """Axiom 1 at the reset (E6). An exact share is A_k (-) r_k itself, so a reset outside it is
    refuted; an SOS share only under-approximates it, so there a refutation needs a drift u with
    ||u|| <= r_k and g_k(reset + u) < 0, checked exactly (the certificate's counterexample)."""
    outside = [(p, rule) for p, rule in out.region if evaluate(p, spec.reset) <= 0]
    if not outside:
        return Decision("proved", "every share is positive at the reset")
    exact = [rule for _, rule in outside if rule != SOS]
    if exact:
        return Decision("refuted", f"the reset is not in the interior of a share ({exact[0]}), which is A_k (-) r_k")
    u = [escape.get(f"u_{c}", escape.get(f"u!{c}")) for c in spec.coordinates]
    if None not in u:
        size, squared = _norm(u, spec)
        moved = tuple(x + d for x, d in zip(spec.reset, u))
        for c, r in zip(spec.constraints, out.radii):
            if size <= (r * r if squared else r) and evaluate(c.g, moved) < 0:
                return Decision("refuted", f"the drift u = ({', '.join(map(str, u))}), ||u|| <= r = {r}, "
                                f"takes the reset outside {c.text!r}")
    return Decision(None, "the reset is outside an SOS inner set, an under-approximation of A (-) r, which refutes "
                    "nothing (E6), and no drift out of A is given that the kernel can check")


def _wellformed(spec: Spec) -> dict[str, Decision]:
    out = {}
    d = pivots(spec.weights) if spec.norm == "weighted" else None
    if spec.norm == "weighted" and matrix(spec) is None:
        out["wellformed.space"] = Decision("refuted", "W is not a symmetric n x n matrix" if d is None else
                                           f"W is not positive definite: pivot {len(d)} of W = L D L^T is {d[-1]}")
    elif not spec.domain:
        out["wellformed.space"] = Decision("proved", f"a norm on all of R^n{_definite(d)}")
    else:
        point = _search(spec, lambda x: all(evaluate(d, x) > 0 for d in spec.domain))
        out["wellformed.space"] = (Decision("proved", f"the domain has the interior point {_show(point)}{_definite(d)}") if point
                                   else Decision(None, "no interior point of the domain found"))
    start = anchor(spec)
    if start and all(evaluate(c.g, start) >= 0 for c in spec.constraints):
        outside = _search(spec, lambda x: any(evaluate(c.g, x) < 0 for c in spec.constraints)
                          and all(evaluate(d, x) >= 0 for d in spec.domain))
        out["wellformed.region"] = (Decision("proved", f"the reset is in A; {_show(outside)} is not") if outside
                                    else Decision(None, "no point outside A found"))
    else:
        out["wellformed.region"] = Decision(None, "the reset is not a point of A")
    return out


def _show(point: tuple[Fraction, ...]) -> str:
    return f"({', '.join(map(str, point))})"


def _definite(d: list[Fraction] | None) -> str:
    return "" if d is None else f"; W is symmetric with the positive pivots {', '.join(map(str, d))} (Sylvester)"


def _search(spec: Spec, wanted) -> tuple[Fraction, ...] | None:
    """A witness point near the reset (`anchor`), along an axis, or the reset moved along a slab's
    normal onto its middle plane (a finite, exact search)."""
    start = anchor(spec)
    if start is None:
        return None
    for c in spec.constraints:
        shape = slab(c.g, len(start))
        if shape is not None:
            a = shape.normal
            t = (shape.middle - sum(p * q for p, q in zip(a, start))) / sum(v * v for v in a)
            x = tuple(v + t * p for v, p in zip(start, a))
            if wanted(x):
                return x
    for size in (Fraction(1, 1000), Fraction(1), Fraction(1000), Fraction(10 ** 6)):
        for i in range(len(start)):
            for sign in (1, -1):
                x = tuple(v + sign * size if j == i else v for j, v in enumerate(start))
                if wanted(x):
                    return x
    return None


@dataclass(frozen=True, slots=True)
class Span:
    """Distances from the resets to the outside of A_k (lo <= d_k <= hi) and of its share (rlo, rhi)."""
    lo: Fraction | Surd | None
    hi: Fraction | Surd | None
    rlo: Fraction | Surd | None
    rhi: Fraction | Surd | None


def _face(p: Poly, spec: Spec) -> Fraction | Surd | None:
    """The exact distance from the reset point to {p < 0} for a linear p (Hoelder), else None."""
    lin = linear(p, len(spec.coordinates))
    size = None if lin is None or spec.reset is None else dual(lin[0], spec)
    return None if not size else _exactly(lambda: evaluate(p, spec.reset) / size)


def _span(c: Constraint, s: Share | None, spec: Spec, evidence: Evidence) -> Span:
    """Exact where the share's rule gives the distance; else a bracket from the evidence."""
    if s is not None and s.distance is not None and spec.reset is not None:
        return Span(s.distance, s.distance, s.robust_distance, s.robust_distance)
    lo, hi = _below(c.g, spec, evidence), brackets.upper((c.g,), evidence)
    if s is None:
        return Span(lo, hi, None, None)
    ends = [_face(p, spec) if _face(p, spec) is not None else _below(p, spec, evidence) for p in s.polys]
    return Span(lo, hi, None if None in ends else smallest(ends), brackets.upper(s.polys, evidence))


def _below(p: Poly, spec: Spec, evidence: Evidence) -> Fraction | Surd | None:
    """The larger lower end of the distance from the reset to {p < 0}: a ball certificate's
    radius, or on the line the kernel's own (`line.lower`, Sturm; a lower end in R is one in a
    domain too, whose reachable points are fewer), in the spec's norm."""
    ends = [brackets.lower(p, evidence)]
    if len(spec.coordinates) == 1 and spec.reset is not None:
        d = line.lower(p, spec.reset[0])
        ends.append(None if d is None else brackets.norm((d,), spec))
    ends = [e for e in ends if e is not None]
    return biggest(ends) if ends else None


def _time(w: modulus.Form, d: Fraction | Surd | None) -> Fraction | Surd | None:
    """sup{s : w(s) <= d} exactly (None: unknown d, d < 0, or not one radicand)."""
    if d is None or compare(d, 0) < 0:
        return None
    try:
        return modulus.inverse(w, d)
    except (Unsupported, TypeError):
        return None


def _horizons(spec: Spec, constraints: list[Constraint], shares: list[Share | None], drift: list[modulus.Form],
              out: Derived, evidence: Evidence, claimed_tau: Fraction | Surd | None) -> None:
    """tau* in [min_k w_k^-1(lo_k), min_k w_k^-1(hi_k)] (Def 3.4, Thm 4.5(1), E8, E9): exact when the
    ends meet; tau_dt the first sample past the lower ends of the shares, proved when the binding
    share's exit is reached there (Thm 4.1); the trigger lands by the lower end of tau* and the next
    sample's request after its upper end (Thm 4.8, E1, E10)."""
    no = lambda why: Decision(None, why)  # noqa: E731
    spans = [_span(c, s, spec, evidence) for c, s in zip(constraints, shares)]
    lows = [_time(w, sp.lo) for sp, w in zip(spans, drift)]
    highs = [_time(w, sp.hi) for sp, w in zip(spans, drift)]
    if (spec.reset is None and not spec.reset_set) or None in lows or all(h is None for h in highs) or not spans:
        for oid in ("horizon.continuous", "horizon.sampled", "regeneration.latency", "horizon.trigger",
                    "composition.binding", "claims.trigger_time"):
            out.decisions.setdefault(oid, no("no exact distance from the reset to a constraint's complement and no "
                                             "checked evidence (a ball certificate below, an exit above) for it"))
        return
    lo, hi = smallest(lows), smallest([h for h in highs if h is not None])
    binding = next(k for k, t in enumerate(lows) if t == lo)
    exact = compare(lo, hi) == 0
    if highs[binding] is not None and all(j == binding or compare(highs[binding], t) < 0 or exact
                                          for j, t in enumerate(lows)):
        out.binding = constraints[binding].text
    if exact:
        out.quantities["tau_star"] = tau = lo
        out.decisions["horizon.continuous"] = Decision("proved", f"tau* = min_k d_k / L_k = {tau}")
    else:
        out.brackets["tau_star"] = (lo, hi)
        out.decisions["horizon.continuous"] = Decision("proved", f"tau* in [{lo}, {hi}]: a ball certificate below, "
                                                       "an exit above, checked exactly")
        inside = claimed_tau is not None and compare(lo, claimed_tau) <= 0 and compare(claimed_tau, hi) <= 0
        tau = claimed_tau if inside else None
    if spec.several_drifts and out.binding is not None:
        out.decisions["composition.binding"] = Decision("proved", f"binding: {out.binding}")
    if spec.reset_set and all(sp.rlo is not None and compare(sp.rlo, 0) > 0 for sp in spans):
        out.decisions["regeneration.axiom"] = Decision("proved", "every reset of the set has a ball of positive radius "
                                                       "inside every share (the ball certificates)")
    _sampled(spec, spans, drift, out)
    if tau is None:
        out.decisions["horizon.trigger"] = no("the certificate's tau* is not in the certified bracket")
        return
    base = math.floor(tau / spec.dt) * spec.dt if spec.next_sample else tau
    trigger = base - spec.latency
    sample = math.floor(trigger / spec.dt) * spec.dt
    out.quantities["trigger_time"], out.quantities["trigger_sample"] = trigger, sample
    # built from a tau in [lo, hi], the request at `sample` takes effect by tau <= hi and the next
    # sample's after tau >= lo: never refuted; proved when those hold of lo and hi themselves
    first, second = takes_effect(sample, spec), takes_effect(sample + spec.dt, spec)
    verdict = "proved" if compare(first, lo) <= 0 and compare(second, hi) > 0 else None
    out.decisions["horizon.trigger"] = Decision(verdict, f"a request at {sample} takes effect at {first}, the next "
                                                f"sample's at {second}; tau* in [{lo}, {hi}]")
    if spec.claimed_trigger is not None:
        at = takes_effect(spec.claimed_trigger, spec)
        verdict = "proved" if compare(at, lo) <= 0 else "refuted" if compare(at, hi) > 0 else None
        out.decisions["claims.trigger_time"] = Decision(verdict, f"a request at {spec.claimed_trigger} takes effect "
                                                        f"at {at}; tau* in [{lo}, {hi}]")


def _sampled(spec: Spec, spans: list[Span], drift: list[modulus.Form], out: Derived) -> None:
    """tau_dt: the first sample k dt with w(k dt) past the share's lower end (inside before it, by the
    evidence), proved when w(k dt) reaches its upper end (an exit at that sample)."""
    bounds = [_time(w, sp.rlo) for sp, w in zip(spans, drift)]
    if any(sp.rlo is None for sp in spans) or any(b is None and compare(sp.rlo, 0) >= 0 for b, sp in zip(bounds, spans)):
        for oid in ("horizon.sampled", "regeneration.latency"):
            out.decisions[oid] = Decision(None, "no lower end of the distance from the reset to a share")
        return
    samples = [modulus.first_sample(w, spec.dt, sp.rlo, 0 if b is None else math.floor(b / spec.dt) + 1)
               for sp, w, b in zip(spans, drift, bounds)]
    k = min(samples)
    binding = samples.index(k)
    tau_dt = k * spec.dt
    rhi = spans[binding].rhi
    out.quantities["tau_dt"] = tau_dt
    if tau_dt == 0:  # the sample at the reset instant requests: refuted, as check refutes it, by a
        # drift within r_k of the reset that leaves A_k (d_k < r_k); a share alone refutes nothing
        near = [k for k, (sp, r) in enumerate(zip(spans, out.radii)) if sp.hi is not None and compare(sp.hi, r) < 0]
        out.decisions["horizon.sampled"] = (
            Decision("refuted", f"tau_dt = 0: constraint {near[0]} fails within r of the reset") if near else
            Decision(None, "tau_dt = 0 from a share, with no exit from A within r of the reset"))
    elif rhi is None or compare(modulus.value(drift[binding], tau_dt), rhi) < 0:
        out.decisions["horizon.sampled"] = Decision(None, f"no exit from share {binding} within w({tau_dt})")
    else:
        out.decisions["horizon.sampled"] = Decision("proved", f"tau_dt = {tau_dt}")
    latency = effective_latency(spec)
    out.decisions["regeneration.latency"] = (Decision("proved", f"L_reg = {latency} <= tau_dt = {tau_dt}")
                                             if latency <= tau_dt else
                                             Decision("refuted", f"L_reg = {latency} > tau_dt = {tau_dt}"))


def _trajectory(spec: Spec, drift: list[modulus.Form], out: Derived) -> None:
    if not spec.has_trajectory:
        return
    if len(set(drift)) != 1:
        return _untraced(out, "a trajectory under several drifts")
    if spec.trajectory_forms is not None:
        _envelope(spec, drift[0], out)
        return
    lines = None if spec.trajectory is None else [linear(p, 1) for p in spec.trajectory]
    if lines is None or any(line is None for line in lines):
        return _untraced(out, "the trajectory is not linear in s nor a modulus in s")
    velocity, start = [a[0] for a, _ in lines], [c for _, c in lines]
    size, squared = _norm(velocity, spec)
    slope = max(a for a, _ in drift[0])  # ||v|| h <= w(h) for every h >= 0 iff ||v|| <= max_i A_i
    bound = slope ** 2 if squared else slope
    out.decisions["drift.trajectory"] = (Decision("proved", "||C'|| <= L (C is linear)") if size <= bound else
                                         Decision("refuted", "||C'|| > L (C is linear)"))

    def exit_time(a: list[Fraction], const: Fraction) -> Fraction | None:  # a.C(s) + const = 0, falling
        slope = sum(p * q for p, q in zip(a, velocity))
        return -(sum(p * q for p, q in zip(a, start)) + const) / slope if slope < 0 else None

    _exits(spec, out, exit_time, "the first root of a linear function")


def _untraced(out: Derived, why: str) -> None:
    out.decisions["drift.trajectory"] = out.decisions["horizon.trajectory"] = Decision(None, why)


def _exits(spec: Spec, out: Derived, exit_time, how: str) -> None:
    """horizon.trajectory: the first exit of C through a halfspace a.x + const >= 0 (`exit_time`,
    None where C never crosses it); an exit from a non-linear constraint is not decided."""
    exits = []
    for c in spec.constraints:
        lin = linear(c.g, len(spec.coordinates))
        if lin is None:
            out.decisions["horizon.trajectory"] = Decision(None, "a trajectory's exit from a non-linear constraint")
            return
        t = exit_time(*lin)
        exits += [] if t is None else [t]
    if exits:
        out.quantities["trajectory_exit"] = smallest(exits)
    out.decisions["horizon.trajectory"] = Decision("proved", how)


WITNESS_TIMES = tuple(Fraction(1, 10 ** k) ** 2 for k in range(4)) + (Fraction(100), Fraction(10 ** 4))


def _envelope(spec: Spec, w: modulus.Form, out: Derived) -> None:
    """A 1-D trajectory C(s) = max_j (a_j s + b_j sqrt(s)) from the reset 0 (the worst-case envelope).

    Each term is non-decreasing and subadditive, so |C(s2) - C(s1)| <= C(s2 - s1); when each term
    is below a term of w coefficient by coefficient, that is <= w(s2 - s1) (Def 3.1(4), E3). A
    refutation is an exact witness C(s) - C(0) > w(s) at a square s (sqrt(s) rational). The
    exit from a 1-D halfspace x <= b is sup{s : C(s) <= b}, by `modulus.inverse`.
    """
    if len(spec.trajectory_forms) != 1 or spec.reset != (Fraction(0),):
        return _untraced(out, "a non-linear trajectory above 1-D or away from 0")
    [c] = spec.trajectory_forms
    if all(any(a <= big_a and b <= big_b for big_a, big_b in w) for a, b in c):
        out.decisions["drift.trajectory"] = Decision("proved", "each term of C is below a term of w: "
                                                     "|C(s2) - C(s1)| <= C(s2 - s1) <= w(s2 - s1)")
    else:
        at = next((t for t in WITNESS_TIMES if modulus.value(c, t) > modulus.value(w, t)), None)
        out.decisions["drift.trajectory"] = (
            Decision(None, "no exact witness of C(s) - C(0) > w(s) found") if at is None else
            Decision("refuted", f"|C({at}) - C(0)| = {modulus.value(c, at)} > w({at}) = {modulus.value(w, at)}"))
    _exits(spec, out, lambda a, const: modulus.inverse(c, -const / a[0]) if a[0] < 0 else None,
           "the first s with C(s) on a constraint's bound: the least root of a_j t^2 + b_j t = bound, t = sqrt(s)")


def _claims(spec: Spec, shares: list[Share | None], drift: list[Fraction], out: Derived) -> None:
    """A claimed 1-D interval against each share's interval: decided only where every share is one
    halfspace (a ball's share is quadratic, and its interval is not read from its linear terms)."""
    if spec.claimed_region is None:
        return
    try:
        claimed = [constraint(text, spec.coordinates) for text in spec.claimed_region]
    except Unsupported as exc:
        out.decisions["claims.robust_region"] = Decision(None, f"the claimed region is not read: {exc}")
        return
    if len(spec.coordinates) != 1 or any(linear(g, 1) is None for g in claimed) or any(
            s is None or (not s.never and (len(s.polys) != 1 or linear(s.polys[0], 1) is None)) for s in shares):
        out.decisions["claims.robust_region"] = Decision(None, "a claimed region is decided in 1-D against halfspace "
                                                         "shares only")
        return
    lo, hi = interval(claimed, 0, 1)
    for s, c in zip(shares, spec.constraints):
        if s.never:
            continue
        slo, shi = interval(s.polys, 0, 1)
        low = slo is not None and (lo is None or lo < slo)
        if low or (shi is not None and (hi is None or hi > shi)):
            out.decisions["claims.robust_region"] = Decision(
                "refuted", f"{', '.join(spec.claimed_region)!s} is not inside A (-) r for {c.text!r}: "
                f"{spec.coordinates[0]} = {_end(lo, '-oo') if low else _end(hi, 'oo')} is claimed, the sound region is "
                f"[{_end(slo, '-oo')}, {_end(shi, 'oo')}]")
            return
    out.decisions["claims.robust_region"] = Decision("proved", "the claimed interval lies inside every share")


def _end(v: Fraction | Surd | None, infinite: str) -> str:
    return infinite if v is None else str(v)
