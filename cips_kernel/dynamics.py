"""The drift bound of a `dynamics:` spec, re-derived by the kernel (Def 3.1(4), correction E3).

C(t) moves at the rate g = DC(x) f(x, u, d) (the chain rule, computed here from the spec's flow
and certificate polynomials), so L is a sound Lipschitz drift when |g| <= L on the operating set
{x : C(x) in A} n box n invariant, for every input and disturbance in their boxes. The kernel
proves the certificate's bound U that way itself:

- the upper end: on a cover of the variables' box by sub-boxes (found here by halving, in
  exact rationals), every Bernstein coefficient of every norm target (+-g_i for the max norm,
  the signed sums for the sum norm, |g|^2 for a quadratic norm, against U^2) is at most U. A
  polynomial is a convex combination of its Bernstein coefficients on a box, so |g| <= U on the
  whole box; a sub-box where an operating constraint in the box's variables is negative
  everywhere (all its coefficients) holds no operating point and is dropped;
- the lower end: the certificate's witness (state, input, disturbance), checked to lie in the
  operating set and the boxes exactly, has |g| = U there.

Both ends meeting, U is the supremum, so the drift every other statement uses is the spec's
own, not the certificate's choice. Anything else (an unbounded variable, a witness below U, a
cover that needs more than `MAX_BOXES`) is not re-derived.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from math import comb
from typing import Any

from .poly import Poly, Unsupported, compose, evaluate, identity, interval, number, plus, times, total
from .expressions import constraint, polynomial
from .surd import Surd, compare

MAX_BOXES = 2000
Box = tuple[tuple[Fraction, Fraction], ...]


@dataclass(frozen=True, slots=True)
class Dynamics:
    names: tuple[str, ...]  # state, then inputs, then disturbances: the polynomials' variables
    ranges: tuple[tuple[Fraction, Fraction] | None, ...]  # a box per variable where the spec gives one
    rate: tuple[Poly, ...]  # g_i = DC_i(x) f per coordinate
    operating: tuple[tuple[Poly, str], ...]  # (p, '>=' | '==') in the variables: C(x) in A, the invariant


def _derivative(p: Poly, i: int) -> Poly:
    out: Poly = {}
    for mono, c in p.items():
        if mono[i]:
            out[mono[:i] + (mono[i] - 1,) + mono[i + 1 :]] = c * mono[i]
    return out


def _range(entry: object) -> tuple[Fraction, Fraction]:
    if not isinstance(entry, list) or len(entry) != 2:
        raise Unsupported(f"{entry!r} is not a range [lo, hi]")
    return number(entry[0]), number(entry[1])


def read(data: dict[str, Any], coordinates: tuple[str, ...], admissible: tuple[Poly, ...]) -> Dynamics:
    """The `dynamics:` block as polynomials (raises Unsupported on what the kernel does not read)."""
    state = tuple(data["state"])
    inputs = data.get("inputs", {}) or {}
    disturbances = data.get("disturbances", {}) or {}
    names = state + tuple(inputs) + tuple(disturbances)
    n = len(names)
    flow = [polynomial(data["flow"][x], names) for x in state]
    certificate = data.get("certificate") or {c: c for c in coordinates}
    cert = tuple(polynomial(certificate[c], names) for c in coordinates)
    rate = tuple(total(times(_derivative(c, i), f) for i, f in enumerate(flow)) for c in cert)
    operating = data.get("operating", {}) or {}
    box = {**(operating.get("box", {}) or {}), **inputs, **disturbances}
    ranges = tuple(_range(box[x]) if x in box else None for x in names)
    kept = [(compose(g, cert, n), ">=") for g in admissible]
    for text in operating.get("invariant", []) or []:
        if text.count("==") == 1:
            lhs, rhs = text.split("==")
            kept.append((plus(polynomial(lhs, names), polynomial(rhs, names), Fraction(-1)), "=="))
        else:
            kept.append((constraint(text, names), ">="))
    return Dynamics(names, ranges, rate, tuple(kept))


def targets(d: Dynamics, norm: str, weights: tuple[tuple[Fraction, ...], ...] | None) -> tuple[tuple[Poly, ...], bool]:
    """Polynomials whose largest supremum is sup |g| (or |g|^2 for a quadratic norm: True)."""
    g = d.rate
    neg: Callable[[Poly], Poly] = lambda p: {m: -c for m, c in p.items()}  # noqa: E731
    if norm == "max" or (norm == "euclidean" and len(g) == 1):
        return tuple(q for p in g for q in (p, neg(p))), False
    if norm == "sum":
        return tuple(
            total(p if s > 0 else neg(p) for p, s in zip(g, signs)) for signs in itertools.product((1, -1), repeat=len(g))
        ), False
    w = weights or identity(len(g))
    return (total({m: c * w[i][j] for m, c in times(g[i], g[j]).items()} for i in range(len(g)) for j in range(len(g))),), True


def bernstein(p: Poly, box: Box, used: tuple[int, ...]) -> list[Fraction]:
    """The Bernstein coefficients of p on the box, in the variables `used` (p's only variables)."""
    degree = [max((m[i] for m in p), default=0) for i in used]
    scaled = {tuple(m[i] for i in used): c for m, c in p.items()}
    for axis, (lo, hi) in enumerate(box):  # x = lo + (hi - lo) t, t in [0, 1]
        out: Poly = {}
        for mono, c in scaled.items():
            e = mono[axis]
            for k in range(e + 1):
                key = mono[:axis] + (k,) + mono[axis + 1 :]
                out[key] = out.get(key, Fraction(0)) + c * comb(e, k) * lo ** (e - k) * (hi - lo) ** k
        scaled = out
    for axis, d in enumerate(degree):  # b_k = sum_{j <= k} C(k, j) / C(d, j) a_j
        out = {}
        for mono, c in scaled.items():
            j = mono[axis]
            for k in range(j, d + 1):
                key = mono[:axis] + (k,) + mono[axis + 1 :]
                out[key] = out.get(key, Fraction(0)) + c * Fraction(comb(k, j), comb(d, j))
        scaled = out
    return [scaled.get(k, Fraction(0)) for k in itertools.product(*(range(d + 1) for d in degree))]


def _bounds(d: Dynamics, used: tuple[int, ...]) -> Box | None:
    """Each used variable's range: its box, or a one-variable linear operating constraint's ends."""
    out = []
    for i in used:
        lo, hi = interval([p for p, rel in d.operating if rel == ">="], i, len(d.names), *(d.ranges[i] or (None, None)))
        if lo is None or hi is None or lo > hi:
            return None
        out.append((lo, hi))
    return tuple(out)


def covered(d: Dynamics, polys: tuple[Poly, ...], level: Fraction | Surd) -> int | None:
    """The number of boxes of a cover on which every coefficient of every poly is <= level (None:
    none found within MAX_BOXES, or a variable is unbounded)."""
    n = len(d.names)
    used = tuple(i for i in range(n) if any(m[i] for p in polys for m in p))
    box = _bounds(d, used)
    if box is None:
        return None
    local = [(p, r) for p, r in d.operating if all(not m[i] or i in used for m in p for i in range(n))]
    todo, leaves = [box], 0
    while todo:
        b = todo.pop()
        if leaves + len(todo) > MAX_BOXES:
            return None
        leaves += 1
        if any(max(bernstein(p, b, used)) < 0 for p, r in local if r == ">="):
            continue  # no operating point in this box
        if all(compare(c, level) <= 0 for p in polys for c in bernstein(p, b, used)):
            continue
        axis = max(range(len(b)), key=lambda k: b[k][1] - b[k][0])
        lo, hi = b[axis]
        mid = (lo + hi) / 2
        todo += [b[:axis] + ((lo, mid),) + b[axis + 1 :], b[:axis] + ((mid, hi),) + b[axis + 1 :]]
    return leaves


def at_witness(d: Dynamics, polys: tuple[Poly, ...], values: dict[str, Fraction]) -> Fraction | None:
    """max of the targets at the witness, when it is a point of the operating set and the boxes."""
    if any(x not in values for x in d.names):
        return None
    point = tuple(values[x] for x in d.names)
    if any(r is not None and not r[0] <= v <= r[1] for r, v in zip(d.ranges, point)):
        return None
    if any(evaluate(p, point) < 0 if rel == ">=" else evaluate(p, point) != 0 for p, rel in d.operating):
        return None
    return max(evaluate(p, point) for p in polys)


@dataclass(frozen=True, slots=True)
class Bound:
    value: Fraction | Surd | None  # sup |g|, when both ends meet
    verdict: str | None  # of drift.dynamics against the drift in use
    reason: str
    below: str | None = None  # why the certificate's bound is below |g| at its own witness


def derive(
    d: Dynamics,
    norm: str,
    weights: tuple[tuple[Fraction, ...], ...] | None,
    claimed: Fraction | Surd | None,
    witness: dict[str, Fraction],
    stated: Fraction | None,
) -> Bound:
    """sup |g| = claimed, proved from both ends; and drift.dynamics for the stated drift (if any)."""
    if claimed is None:
        return Bound(None, None, "the certificate records no drift bound to check")
    polys, squared = targets(d, norm, weights)
    level = claimed * claimed if squared else claimed
    top = at_witness(d, polys, witness)
    if top is not None and compare(top, level) > 0:
        return Bound(
            None,
            None,
            "the recorded bound is below the rate at its witness",
            f"the certificate says sup |DC f| = {claimed}, but at its witness |DC f|{'^2' if squared else ''} = {top} > {level}",
        )
    leaves = covered(d, polys, level)
    if leaves is None:
        return Bound(None, None, f"no cover of the operating box with every Bernstein coefficient <= {claimed} found")
    exact = top is not None and compare(top, level) == 0
    cap = stated if stated is not None else claimed
    lower = stated is not None and top is not None and compare(top, stated * stated if squared else stated) > 0
    verdict = "proved" if compare(claimed, cap) <= 0 else "refuted" if lower else None
    said = f"sup |DC f| <= {claimed} on {leaves} boxes (Bernstein)" + (", reached at the witness" if exact else "")
    return Bound(claimed if exact else None, verdict, said + f"; the drift in use is {cap}")
