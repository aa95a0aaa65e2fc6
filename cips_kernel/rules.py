"""Each constraint's share of the robust region A (-) r (Def 3.2, correction E7), by an exact rule.

Erosion distributes over an intersection, so A (-) r is the meet of each A_k (-) r_k. A rule is
sound by a closed argument: a halfspace a.x + c >= 0 moves by r ||a||_* (Hoelder's inequality,
the dual norm with exact coefficients; relative to a domain only where it is exact there); a
slab is the meet of its two faces and its complement keeps the gap grown by r ||a||_* on each
side; a ball or ball complement of the space's own quadratic norm has radius rho - r or
rho + r (triangle inequality); a euclidean ball under the max or sum norm keeps every vertex of
the polyhedral r-ball inside (a finite check: the ball is convex). A constraint without a rule
gets the region of an SOS certificate the certificate supplies (evidence), accepted only when
its claim is about this very constraint, this norm and a radius >= r_k, and `sos.failure`
finds it exact. Each share also carries the exact distance from the reset to the complement of
A_k and of the share where its rule gives it (the horizons' input).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from fractions import Fraction

from . import sos
from .modulus import biggest, smallest
from .poly import Poly, Unsupported, evaluate, multiple, plus, times
from .reader import Constraint, Spec
from .shapes import BALL, HALFSPACE, SOS, VERTEX, Slab, dual, exactly, form, linear, matrix, rule, solve, sphere, vertices
from .surd import Surd, compare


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
    lin = linear(g, n)
    rows = [row for d in spec.domain if (row := linear(d, n)) is not None]  # D lies in the meet of its linear rows
    if lin is None:
        return False  # `_halfspace` asks only of a linear g
    a, c = lin
    for size in range(1, min(n, len(rows)) + 1):
        for subset in itertools.combinations(rows, size):
            lam = combination([row[0] for row in subset], a)
            if (
                lam is not None
                and all(v >= 0 for v in lam)
                and compare(c - sum((v * row[1] for v, row in zip(lam, subset)), Fraction(0)), 0) >= 0
            ):
                return True
    return False


def combination(columns: list[list[Fraction]], target: list[Fraction]) -> list[Fraction] | None:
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


def infeasible(polys: list[Poly], n: int, strict: bool) -> list[Fraction] | None:
    """lam >= 0 with sum_j lam_j p_j a constant c < 0 (c <= 0 when `strict`) for linear p_j: then
    no x has every p_j(x) >= 0 (every p_j(x) > 0 when strict), since the combination would be
    >= 0 (> 0) there (Farkas, Gordan). Tried over subsets whose last row's normal is a
    combination of the others' (a minimal such system has at most n + 1 rows); None when none
    is found or a p_j is not linear."""
    rows = [row for p in polys if (row := linear(p, n)) is not None]
    if len(rows) < len(polys):
        return None
    for size in range(2, min(n + 1, len(rows)) + 1):
        for subset in itertools.combinations(range(len(rows)), size):
            *rest, last = subset
            lam = combination([rows[j][0] for j in rest], [-v for v in rows[last][0]])
            if lam is None or any(v < 0 for v in lam):
                continue
            c = sum((v * rows[j][1] for v, j in zip(lam, rest)), Fraction(0)) + rows[last][1]
            if c < 0 or (strict and c == 0):
                out = [Fraction(0)] * len(rows)
                for v, j in zip([*lam, Fraction(1)], subset):
                    out[j] = v
                return out
    return None


def _nearest(a: list[Fraction], spec: Spec) -> list[list[Fraction]]:
    """Directions u with a.u = -||a||_* ||u|| (Hoelder's equality case, negated): -W^-1 a for a
    quadratic norm, -sign(a) for max, -sign(a_j) e_j at each largest |a_j| for sum."""
    sign = [Fraction((v > 0) - (v < 0)) for v in a]
    if spec.norm == "max":
        return [[-v for v in sign]]
    if spec.norm == "sum":
        top = max(abs(v) for v in a)
        return [[-sign[j] if i == j else Fraction(0) for i in range(len(a))] for j in range(len(a)) if abs(a[j]) == top]
    w = matrix(spec)
    return [] if w is None else [[-v for v in solve(w, a)]]  # None: `dual` found no norm before


def _halfspace(g: Poly, r: Fraction | Surd, spec: Spec, how: str) -> Share | None:
    """A face a.x + c >= 0 moved by r ||a||_* (Hoelder), relative to the domain D as check erodes
    it (interior and boundary relative to the space): never violated in D, nothing to
    erode; a nearest direction u that D recedes along (d_j . u >= 0), the R^n rule is exact in D
    (x + t u stays in D and meets the face at g(x)/||a||_*, which is also the reset's distance
    inside D); otherwise not re-derived (check keeps a smaller, inexact region or cuts the face)."""
    n = len(spec.coordinates)
    lin = linear(g, n)
    norm = None if lin is None else dual(lin[0], spec)
    if lin is None or norm is None or norm == 0:
        return None
    a = lin[0]
    if spec.domain:
        if _never(g, spec):
            return Share((), how + ", never violated in the domain", None, None, True)
        rows = [row[0] for d in spec.domain if (row := linear(d, n)) is not None]
        if len(rows) < len(spec.domain) or not any(
            all(sum(p * q for p, q in zip(row, u)) >= 0 for row in rows) for u in _nearest(a, spec)
        ):
            return None
        how += ", exact in the domain (it recedes along a nearest direction)"
    eroded = exactly(lambda: plus(g, {(0,) * n: r * norm}, Fraction(-1)))  # type: ignore[dict-item]  # a surd offset: plus is exact on it
    x0 = spec.reset
    d = exactly(lambda: evaluate(g, x0) / norm) if x0 else None
    return None if eroded is None else Share((eroded,), how, d, _less(d, r))


def _less(d: Fraction | Surd | None, r: Fraction | Surd) -> Fraction | Surd | None:
    """d - r, the robust share's distance (None: d unknown, or two radicands in one number)."""
    return None if d is None else exactly(lambda: d - r)


def _meet(parts: list[Share | None], how: str) -> Share | None:
    """The share of an intersection (erosion distributes over it, E7): every part's polynomials,
    the least distance; a part the domain never violates adds nothing."""
    known = [p for p in parts if p is not None]
    if len(known) < len(parts):
        return None
    live = [p for p in known if not p.never]
    if not live:
        return Share((), how, None, None, True)
    ends = [[p.distance for p in live], [p.robust_distance for p in live]]
    d, rd = (None if None in e else smallest([v for v in e if v is not None]) for e in ends)
    return Share(tuple(q for p in live for q in p.polys), how, d, rd)


def share(k: int, c: Constraint, r: Fraction | Surd, spec: Spec, claims: dict[int, sos.Embedded]) -> Share | None:
    n = len(spec.coordinates)
    x0 = spec.reset
    kind, shape = rule(c.g, spec)
    if kind == HALFSPACE:
        return _halfspace(c.g, r, spec, "halfspace, dual norm")
    if isinstance(shape, Slab) and shape.inside:
        return _meet([_halfspace(f, r, spec, "slab face, dual norm") for f in shape.faces], "slab, each face by the dual norm")
    if isinstance(shape, Slab):
        # B_r(x) projects onto a as [a.x - r||a||_*, a.x + r||a||_*], which misses the open slab
        # t1 < a.x < t2 iff f1 + r||a||_* <= 0 or f2 + r||a||_* <= 0: -(f1 + s)(f2 + s) >= 0
        norm = dual(shape.normal, spec)
        grown = None if norm is None else exactly(lambda: [plus(f, {(0,) * n: r * norm}) for f in shape.faces])  # type: ignore[dict-item]  # a surd offset
        eroded = None if grown is None else exactly(lambda: {m: -v for m, v in times(*grown).items()})
        d = None if x0 is None or norm is None else exactly(lambda: biggest([-evaluate(f, x0) for f in shape.faces]) / norm)
        return (
            None
            if eroded is None or spec.domain
            else Share(
                (eroded,),
                "slab complement, the gap grown by r ||a||_* on each side (Hoelder on the normal)",
                d,
                _less(d, r),
            )
        )
    w = matrix(spec)
    if kind in (BALL, VERTEX) and spec.domain:
        return None  # cut by the domain the R^n erosion is smaller than A_k (-) r_k: no exact share (check: inexact)
    if kind == BALL and isinstance(shape, tuple) and w is not None:  # a ball has W (`shapes.rule`)
        inside, center, rho2 = shape
        rho = Surd.sqrt(rho2).exact()
        gap = None if x0 is None else Surd.sqrt(form(w, [p - q for p, q in zip(x0, center)])).exact()
        if inside and rho <= r:
            return None
        radius = exactly(lambda: (rho - r) ** 2 if inside else (rho + r) ** 2)
        d = None if gap is None else exactly(lambda: rho - gap if inside else gap - rho)
        how = "ball of the norm, triangle inequality" if inside else "ball complement of the norm, triangle inequality"
        return None if radius is None else Share((sphere(center, radius, 1 if inside else -1, w),), how, d, _less(d, r))
    if kind == VERTEX and isinstance(shape, tuple) and w is not None:
        polys = tuple(sphere(shape[1], shape[2], 1, w, v) for v in vertices(r, spec))
        d = None if x0 is None else _vertex_distance(shape[1], shape[2], x0, spec)
        return Share(polys, "euclidean ball, every vertex of the norm's ball inside", d, _less(d, r))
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


def _vertex_distance(center: list[Fraction], rho2: Fraction, x0: tuple[Fraction, ...], spec: Spec) -> Fraction | Surd | None:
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
        roots = [
            Surd(b / n, Fraction(1, n), b * b - n * k)
            for b in (sum((e[i] * (1 if (m >> i) & 1 else -1) for i in range(n)), Fraction(0)) for m in range(2**n))
        ]
    else:  # v = +-e_i: d^2 + 2 d s e_i + k = 0
        roots = [Surd(s * e[i], Fraction(1), e[i] * e[i] - k) for i in range(n) for s in (1, -1)]
    return smallest(roots)
