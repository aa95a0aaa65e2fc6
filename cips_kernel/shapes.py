"""Which exact shape a constraint g >= 0 is, and the space's norm in exact arithmetic.

A halfspace (g linear), a slab or slab complement (rank-one quadratic part, two real roots), a
ball or ball complement of the norm's quadratic form (W, or the identity); the dual norm of a
normal (Def 3.2: sum, max, sqrt(a.a), sqrt(a' W^-1 a)), the vertices of the max and sum norm's
r-ball, Sylvester's criterion for W. Each recogniser checks the shape coefficient by
coefficient in exact rationals, so a constraint gets a rule (`rules`) only when it has that
shape exactly; anything else is left to an SOS certificate.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import TypeVar

from .poly import Poly, Unsupported, identity, plus, times, unit
from .reader import Spec
from .surd import Surd

R = TypeVar("R")  # what the function `exactly` runs returns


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
    d = None if spec.weights is None else pivots(spec.weights)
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
    return sum((w[i][j] * v[i] * v[j] for i in range(len(v)) for j in range(len(v))), Fraction(0))


def quadratic(g: Poly, n: int) -> list[list[Fraction]]:
    """The symmetric Q of g's quadratic part x' Q x (the x_i x_j coefficient halved off the diagonal)."""
    return [
        [g.get(tuple(a + b for a, b in zip(unit(n, i), unit(n, j))), Fraction(0)) / (1 if i == j else 2) for j in range(n)]
        for i in range(n)
    ]


BallShape = tuple[bool, list[Fraction], Fraction]  # (inside, centre, rho^2): a ball of W, or its complement


def ball(g: Poly, n: int, w: Matrix | None) -> BallShape | None:
    """g = lam (rho^2 - (x - c)' W (x - c)) (a ball of W, True) or lam ((x - c)' W (x - c) - rho^2)
    (its complement, False), lam > 0: the quadratic part x' Q x of g is a non-zero multiple mu W."""
    if w is None or any(sum(m) > 2 for m in g):
        return None
    q = quadratic(g, n)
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
    q = quadratic(g, n)
    pivot = next((i for i in range(n) if q[i][i]), None)
    if pivot is None:
        return None
    lam = -q[pivot][pivot]
    a = [-q[j][pivot] / lam for j in range(n)]
    mu, c0 = g.get(unit(n, pivot), Fraction(0)), g.get((0,) * n, Fraction(0))
    if any(-q[i][j] != lam * a[i] * a[j] or g.get(unit(n, i), Fraction(0)) != mu * a[i] for i in range(n) for j in range(n)):
        return None
    discriminant = mu * mu + 4 * lam * c0
    if discriminant <= 0:
        return None
    t1, t2 = (Surd(mu / (2 * lam), s / (2 * abs(lam)), discriminant).exact() for s in (-1, 1))
    ax = {unit(n, i): v for i, v in enumerate(a) if v}
    return Slab(lam > 0, a, (plus(ax, {(0,) * n: t1}, Fraction(-1)), plus({(0,) * n: t2}, ax, Fraction(-1))), mu / (2 * lam))  # type: ignore[dict-item]  # the roots may be surds: plus is exact on them too


HALFSPACE, SLAB, BALL, VERTEX, SOS = "halfspace", "slab", "ball", "vertex", "certified SOS inner set"


def rule(g: Poly, spec: Spec) -> tuple[str, Slab | BallShape | None]:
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
        return sum((abs(v) for v in a), Fraction(0))
    if spec.norm == "sum":
        return max(abs(v) for v in a)
    w = matrix(spec)
    return None if w is None else Surd.sqrt(sum((p * q for p, q in zip(a, solve(w, a))), Fraction(0))).exact()


def sphere(
    center: list[Fraction], rho2: Fraction | Surd, sign: int, w: Matrix, shift: Sequence[Fraction | Surd] | None = None
) -> Poly:
    """sign (rho^2 - (x + shift - c)' W (x + shift - c)) as a polynomial."""
    n = len(center)
    offsets = [
        {m: v for m, v in ((unit(n, i), Fraction(1)), ((0,) * n, (shift[i] if shift else 0) - center[i])) if v} for i in range(n)
    ]
    out: Poly = {(0,) * n: rho2}  # type: ignore[dict-item]  # rho^2 may be a surd: plus and times are exact on it too
    for i in range(n):
        for j in range(n):
            out = plus(out, times(offsets[i], offsets[j]), -w[i][j])  # type: ignore[arg-type]  # a surd shift (the vertex rule's r)
    return {m: c * sign for m, c in out.items() if c}


def exactly(f: Callable[[], R]) -> R | None:
    """f(), or None where it needs two radicands in one number (`surd.Unsupported`)."""
    try:
        return f()
    except Unsupported:
        return None


def vertices(r: Fraction | Surd, spec: Spec) -> list[list[Fraction | Surd]]:
    """The vertices of the norm's r-ball: (+-r, ..., +-r) for max, +-r e_i for sum."""
    n = len(spec.coordinates)
    if spec.norm == "max":
        return [[r if (k >> i) & 1 else -r for i in range(n)] for k in range(2**n)]
    return [[s * r * v for v in row] for row in identity(n) for s in (1, -1)]


def norm_value(v: list[Fraction], spec: Spec) -> tuple[Fraction, bool]:
    """||v|| as (value, squared?): a quadratic norm (euclidean, weighted) is compared by its square."""
    if spec.norm == "max":
        return max(abs(x) for x in v), False
    if spec.norm == "sum":
        return sum((abs(x) for x in v), Fraction(0)), False
    w = matrix(spec)
    if w is None:
        raise Unsupported("a weight matrix that is not positive definite")
    return form(w, v), True
