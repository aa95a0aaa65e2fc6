"""A claimed robust region, held against the shares the kernel derived (`rules`).

check proves a claim C when no drift from a sample in C leaves A before the regeneration lands:
C lies inside every share A_k (-) r_k. The kernel decides that exactly in three cases, each a
closed argument:

- in 1-D against halfspace shares, by intervals (an end of C past an end of a share refutes);
- a bounded polytope C (linear constraints, every coordinate bounded by one-variable ones) is the
  convex hull of its vertices, so it lies in a convex set {p >= 0} (p linear, or quadratic with a
  negative definite quadratic part) iff every vertex does; a vertex outside is a point of C
  outside the share (`_polytope`);
- a ball C = B_M(c1, rho1) of a quadratic form M (the identity, or the space's W) lies in a
  halfspace a.x + b >= 0 iff a.c1 + b >= rho1 sqrt(a' M^-1 a) (the least value of a linear
  function on the ball), and in a ball B_M(c, rho) of the same form iff |c1 - c|_M + rho1 <= rho
  (triangle inequality; necessary too: the point of C farthest from c is that far) (`_ball`).

Containment in an SOS share (an under-approximation of A_k (-) r_k) proves; only an exact share
refutes, and with a domain only a vertex inside the domain does (check asks about samples in D).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from fractions import Fraction

from .decision import Decision, Derived
from .expressions import constraint
from .modulus import Form
from .poly import Poly, Unsupported, evaluate, identity, interval, unit
from .reader import Spec
from .rules import Share, combination
from .shapes import SOS, Matrix, ball, form, linear, matrix, pivots, quadratic, solve
from .surd import Surd, compare

UNDECIDED = (
    "a claimed region is decided in 1-D against halfspace shares only, and above 1-D as a bounded "
    "polytope or a ball against linear or concave quadratic shares"
)


def decide(spec: Spec, shares: list[Share | None], drift: list[Form], out: Derived) -> None:
    """claims.robust_region: the 1-D interval rule where it applies, else the polytope or ball rule."""
    if spec.claimed_region is None:
        return
    try:
        claimed = [constraint(text, spec.coordinates) for text in spec.claimed_region]
    except Unsupported as exc:
        out.decisions["claims.robust_region"] = Decision(None, f"the claimed region is not read: {exc}")
        return
    known = [s for s in shares if s is not None]
    if (
        len(spec.coordinates) == 1
        and all(linear(g, 1) is not None for g in claimed)
        and len(known) == len(shares)
        and all(s.never or (len(s.polys) == 1 and linear(s.polys[0], 1) is not None) for s in known)
    ):
        out.decisions["claims.robust_region"] = _interval(spec, claimed, known)
    elif len(known) < len(shares):
        out.decisions["claims.robust_region"] = Decision(None, UNDECIDED)
    else:
        out.decisions["claims.robust_region"] = _bounded(spec, claimed, known) or Decision(None, UNDECIDED)


def _interval(spec: Spec, claimed: list[Poly], shares: list[Share]) -> Decision:
    """A claimed 1-D interval against each share's interval (a ball's share is quadratic, and its
    interval is not read from its linear terms: `decide` sends it elsewhere)."""
    lo, hi = interval(claimed, 0, 1)
    for s, c in zip(shares, spec.constraints):
        if s.never:
            continue
        slo, shi = interval(s.polys, 0, 1)
        low = slo is not None and (lo is None or lo < slo)
        if low or (shi is not None and (hi is None or hi > shi)):
            return Decision(
                "refuted",
                f"{', '.join(spec.claimed_region or ())!s} is not inside A (-) r for {c.text!r}: "
                f"{spec.coordinates[0]} = {_end(lo, '-oo') if low else _end(hi, 'oo')} is claimed, the sound region is "
                f"[{_end(slo, '-oo')}, {_end(shi, 'oo')}]",
            )
    return Decision("proved", "the claimed interval lies inside every share")


def _end(v: Fraction | Surd | None, infinite: str) -> str:
    return infinite if v is None else str(v)


def _bounded(spec: Spec, claimed: list[Poly], shares: list[Share]) -> Decision | None:
    """Every share polynomial against the claim by `_polytope` or `_ball` (True inside, a reason
    string when outside, None: no rule); proved when all are inside, refuted at the first outside
    of an exact share. None when the claim is neither shape or a polynomial has no rule."""
    n = len(spec.coordinates)
    corners = vertices(claimed, n)
    disk = _claimed_ball(claimed, spec) if corners is None else None
    if corners is None and disk is None:
        return None
    undecided = False
    for s, c in zip(shares, spec.constraints):
        for p in () if s.never else s.polys:
            got = _polytope(p, corners, spec) if corners is not None else _ball(p, disk, n) if disk is not None else None
            if got is None or (isinstance(got, str) and (s.rule == SOS or (spec.domain and corners is None))):
                undecided = True
            elif isinstance(got, str):
                return Decision("refuted", f"{', '.join(spec.claimed_region or ())} is not inside A (-) r for {c.text!r}: {got}")
    return (
        None
        if undecided
        else Decision(
            "proved",
            "every vertex of the claimed polytope lies in every (convex) share"
            if corners is not None
            else "the claimed ball lies in every share (triangle inequality, the least value of each face on the ball)",
        )
    )


def vertices(claimed: list[Poly], n: int) -> list[tuple[Fraction, ...]] | None:
    """The vertices of a bounded polytope {g >= 0 : g in claimed}, all g linear: the points where
    n constraints with independent normals are tight and every constraint holds (exact
    elimination). Bounded because each coordinate has a finite lower and upper end among the
    one-variable constraints (`interval`), so the polytope is the convex hull of its vertices.
    None: not such a polytope, or empty (no vertex)."""
    rows = [row for g in claimed if (row := linear(g, n)) is not None]
    if len(rows) < len(claimed) or any(None in interval(claimed, i, n) for i in range(n)):
        return None
    out = set()
    for subset in itertools.combinations(rows, n):
        x = combination([[a[j] for a, _ in subset] for j in range(n)], [-c for _, c in subset])
        if x is not None and all(sum(p * q for p, q in zip(a, x)) + c >= 0 for a, c in rows):
            out.add(tuple(x))
    return sorted(out) or None


def _polytope(p: Poly, corners: list[tuple[Fraction, ...]], spec: Spec) -> bool | str | None:
    """The polytope inside {p >= 0} iff every vertex is, where {p >= 0} is convex: p linear, or of
    degree 2 with -Q positive definite (Sylvester) so p is concave. Outside: the first vertex
    with p < 0 (inside the domain); None: p is not concave, or no such vertex is in the domain."""
    n = len(spec.coordinates)
    if any(sum(m) > 2 for m in p):
        return None
    if linear(p, n) is None:
        d = pivots(tuple(tuple(-v for v in row) for row in quadratic(p, n)))
        if d is None or len(d) < n or min(d) <= 0:
            return None
    outside = [v for v in corners if compare(evaluate(p, v), 0) < 0]
    if not outside:
        return True
    inside_domain = [v for v in outside if all(evaluate(d, v) >= 0 for d in spec.domain)]
    return f"its vertex {_point(inside_domain[0])} is outside the share" if inside_domain else None


def _claimed_ball(claimed: list[Poly], spec: Spec) -> tuple[Matrix, list[Fraction], Fraction] | None:
    """The claim as one ball (M, c1, rho1^2) of the identity's form or the space's W (`shapes.ball`)."""
    n = len(spec.coordinates)
    if len(claimed) != 1:
        return None
    for m in (identity(n), matrix(spec)):
        shape = ball(claimed[0], n, m)
        if shape is not None and shape[0] and m is not None:
            return m, shape[1], shape[2]
    return None


def _ball(p: Poly, disk: tuple[Matrix, list[Fraction], Fraction], n: int) -> bool | str | None:
    """B_M(c1, rho1) inside {p >= 0}. p = a.x + b: iff v = p(c1) >= 0 and v^2 >= rho1^2 a' M^-1 a.
    p = mu (rho^2 - (x - c)' M (x - c)), mu > 0 (read off Q = -mu M, the linear part 2 mu M c,
    the constant mu (rho^2 - c' M c)): iff sqrt(q) + rho1 <= rho with q = |c1 - c|_M^2, i.e.
    D = rho^2 - q - rho1^2 >= 0 and D^2 >= 4 q rho1^2. None: another shape of p."""
    m, c1, r1sq = disk
    lin = linear(p, n)
    if lin is not None:
        v = evaluate(p, tuple(c1))
        need = r1sq * sum(x * y for x, y in zip(lin[0], solve(m, lin[0])))
        inside = compare(v, 0) >= 0 and compare(v * v, need) >= 0
        return True if inside else f"a face of the share cuts the claimed ball (centre {_point(c1)}, radius^2 {r1sq})"
    if any(sum(e) > 2 for e in p):
        return None
    q = quadratic(p, n)
    mu = -q[0][0] / m[0][0]
    if mu <= 0 or any(q[i][j] != -mu * m[i][j] for i in range(n) for j in range(n)):
        return None
    centre = solve(m, [p.get(unit(n, i), Fraction(0)) / (2 * mu) for i in range(n)])
    rho2 = p.get((0,) * n, Fraction(0)) / mu + form(m, centre)
    gap = form(m, [x - y for x, y in zip(c1, centre)])
    d = rho2 - gap - r1sq
    if compare(d, 0) >= 0 and compare(d * d, 4 * gap * r1sq) >= 0:
        return True
    return f"the claimed ball reaches past the share's ball of centre {_point(centre)}"


def _point(x: Sequence[Fraction]) -> str:
    return f"({', '.join(map(str, x))})"
