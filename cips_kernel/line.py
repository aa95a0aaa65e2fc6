"""The distance from a point to {p < 0} on the line, by Sturm sequences over the rationals.

In one coordinate the kernel needs no certificate to bound how far the reset is from where a
polynomial constraint fails (an SOS constraint's horizon, Def 3.4): the set {p < 0} begins at a
real root of p where p changes sign, and Sturm's theorem counts the distinct real roots of the
square-free part s of p in any interval exactly. The nearest such root on each side is isolated
by bisection; a root is exact when an end point or a rational guess makes s vanish, else the
side's end of its isolating interval toward the point bounds the distance from below (`lower`,
never above the true distance). Every step is exact arithmetic on Fractions.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from .poly import Poly

Coefficients = list[Fraction]  # c[i] is the coefficient of x^i
WIDTH = Fraction(1, 10**30)  # an isolating interval this narrow is as good as the root


def coefficients(p: Poly) -> Coefficients:
    """p in its one variable, lowest degree first, without trailing zeros."""
    degree = max((m[0] for m, c in p.items() if c), default=0)
    out = [Fraction(0)] * (degree + 1)
    for m, c in p.items():
        out[m[0]] += c
    return _trim(out)


def _trim(c: Coefficients) -> Coefficients:
    while len(c) > 1 and c[-1] == 0:
        c = c[:-1]
    return c


def value(c: Coefficients, x: Fraction) -> Fraction:
    out = Fraction(0)
    for a in reversed(c):
        out = out * x + a
    return out


def _remainder(a: Coefficients, b: Coefficients) -> Coefficients:
    a = list(a)
    while len(a) >= len(b) and any(a):
        k, shift = a[-1] / b[-1], len(a) - len(b)
        for i, coefficient in enumerate(b):
            a[i + shift] -= k * coefficient
        a = _trim(a[:-1]) if len(a) > 1 else [Fraction(0)]
    return _trim(a)


def _derivative(c: Coefficients) -> Coefficients:
    return _trim([i * a for i, a in enumerate(c)][1:] or [Fraction(0)])


def _gcd(a: Coefficients, b: Coefficients) -> Coefficients:
    while any(b):
        a, b = b, _remainder(a, b)
    return a


def _quotient(a: Coefficients, b: Coefficients) -> Coefficients:
    """a / b for b dividing a exactly."""
    a, out = list(a), [Fraction(0)] * max(1, len(a) - len(b) + 1)
    while len(a) >= len(b) and any(a):
        k, shift = a[-1] / b[-1], len(a) - len(b)
        out[shift] = k
        for i, coefficient in enumerate(b):
            a[i + shift] -= k * coefficient
        a = a[:-1]
    return _trim(out)


def square_free(c: Coefficients) -> Coefficients:
    """p / gcd(p, p'): the same real roots, each simple."""
    return _quotient(c, _gcd(c, _derivative(c)))


def sturm(s: Coefficients) -> list[Coefficients]:
    chain = [s, _derivative(s)]
    while len(chain[-1]) > 1 or chain[-1][0] != 0:
        rest = _remainder(chain[-2], chain[-1])
        if not any(rest):
            break
        chain.append([-a for a in rest])
    return chain


def _changes(chain: list[Coefficients], x: Fraction | None, sign: int = 1) -> int:
    """Sign changes of the chain at x (at sign * infinity for x None)."""
    if x is None:
        signs = [(1 if c[-1] > 0 else -1) * (sign ** (len(c) - 1)) for c in chain]
    else:
        signs = [1 if v > 0 else -1 for v in (value(c, x) for c in chain) if v != 0]
    return sum(1 for a, b in zip(signs, signs[1:]) if a != b)


def _count(chain: list[Coefficients], a: Fraction, b: Fraction) -> int:
    """Distinct real roots in (a, b) of the chain's square-free polynomial, for a < b not roots
    (Sturm's theorem)."""
    return _changes(chain, a) - _changes(chain, b)


@dataclass(frozen=True, slots=True)
class Root:
    """The one root of s in the open (lo, hi), lo and hi not roots; `exact` it, when rational."""

    lo: Fraction
    hi: Fraction
    exact: Fraction | None


def isolate(s: Coefficients, x0: Fraction) -> list[Root]:
    """Every real root of the square-free s, left to right, each interval as narrow as WIDTH
    and none holding x0 unless x0 is that (exact) root."""
    chain = sturm(s)
    bound = 1 + max((abs(a / s[-1]) for a in s[:-1]), default=Fraction(0)) + abs(x0)
    todo, out = [(-bound, bound)], []
    while todo:
        a, b = todo.pop()
        n = _count(chain, a, b)
        if n == 0:
            continue
        inside = a < x0 < b and value(s, x0) != 0
        if n == 1 and b - a <= WIDTH and not inside:
            out.append(_exactly(s, a, b, x0))
            continue
        mid = x0 if inside else (a + b) / 2
        while value(s, mid) == 0:  # a bisection point is never a root: nudge it (finitely many roots)
            mid = (mid + b) / 2
        todo += [(a, mid), (mid, b)]
    return sorted(out, key=lambda r: r.lo)


def _exactly(s: Coefficients, a: Fraction, b: Fraction, x0: Fraction) -> Root:
    """The root in (a, b), exact when x0 or the simplest rational near it makes s vanish."""
    for guess in (x0, ((a + b) / 2).limit_denominator(10**12)):
        if a < guess < b and value(s, guess) == 0:
            return Root(a, b, guess)
    return Root(a, b, None)


def lower(p: Poly, x0: Fraction) -> Fraction | None:
    """A rational d <= dist(x0, {p < 0}), equal to it when the root {p < 0} begins at is exact;
    None when p(x0) < 0 or p is never negative (nothing to bound).

    {p < 0} is a union of the open gaps between consecutive real roots in which p is negative,
    read at one point of each gap (an end of a root's interval, never a root)."""
    c = coefficients(p)
    if value(c, x0) < 0:
        return None
    s = square_free(c)
    roots = isolate(s, x0) if len(s) > 1 else []
    points = ([roots[0].lo] if roots else [x0]) + [r.hi for r in roots]  # one point in each gap
    ends = [None, *roots, None]
    found = []
    for k, point in enumerate(points):
        if value(c, point) >= 0:
            continue
        left, right = ends[k], ends[k + 1]  # the roots bounding gap k (None: unbounded)
        if right is not None and _at_most(right, x0):  # the gap lies left of x0, it ends at `right`
            found.append(x0 - (right.exact if right.exact is not None else right.hi))
        elif left is not None and _at_least(left, x0):  # the gap lies right of x0, it begins at `left`
            found.append((left.exact if left.exact is not None else left.lo) - x0)
        else:  # x0 would be inside a gap where p < 0: p(x0) >= 0 says it is not
            return None
    return min(found) if found else None


def _at_most(root: Root, x0: Fraction) -> bool:
    """root <= x0, known exactly (an interval never holds x0 but as its exact root)."""
    return root.exact <= x0 if root.exact is not None else root.hi <= x0


def _at_least(root: Root, x0: Fraction) -> bool:
    return root.exact >= x0 if root.exact is not None else root.lo >= x0
