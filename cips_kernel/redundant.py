"""The kernel's own reading of which admissible halfspaces a parallel, tighter one implies.

a.x + b >= 0 implies c.x + d >= 0 when c = lam a and d >= lam b (lam > 0). With one global
drift, no domain and no dynamics, check proves everything on the constraints that remain
(model/redundant.py says why that loses nothing), and its certificate lists their radii and
eroded region only. The kernel leaves out the same ones from its own reading of the spec, by
its own exact comparison, so the certificate is held against the same statements: the first of
the least offset per direction a / |a_j| (a_j the first non-zero coefficient) is kept.
"""

from __future__ import annotations

from dataclasses import replace
from fractions import Fraction

from .poly import Poly, unit
from .reader import Spec


def binding(spec: Spec) -> Spec:
    """`spec` with the implied halfspaces left out (unchanged unless every drift is the spec's
    and there is neither a domain nor dynamics)."""
    if spec.domain or spec.dynamics is not None or any(c.own for c in spec.constraints):
        return spec
    n = len(spec.coordinates)
    keys = [_direction(c.g, n) for c in spec.constraints]
    tightest: dict[tuple[Fraction, ...], tuple[Fraction, int]] = {}
    for k, key in enumerate(keys):
        if key is not None and (key[0] not in tightest or key[1] < tightest[key[0]][0]):
            tightest[key[0]] = (key[1], k)
    kept = tuple(c for k, (c, key) in enumerate(zip(spec.constraints, keys)) if key is None or tightest[key[0]][1] == k)
    return replace(spec, constraints=kept)


def _direction(g: Poly, n: int) -> tuple[tuple[Fraction, ...], Fraction] | None:
    """(a / |a_j|, b / |a_j|) of g = a.x + b, or None when g is not of degree 1."""
    if any(sum(m) > 1 for m, c in g.items() if c):
        return None
    a = [g.get(unit(n, i), Fraction(0)) for i in range(n)]
    first = next((c for c in a if c), None)
    if first is None:
        return None
    scale = abs(first)
    return tuple(c / scale for c in a), g.get((0,) * n, Fraction(0)) / scale
