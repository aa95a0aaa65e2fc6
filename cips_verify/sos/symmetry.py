"""Sign-flip symmetries of one erosion problem, detected from its polynomials (never assumed).

In the scaled variables (y, w) of `problem.py` (box centred at 0, displacement ball centred
at 0) a flip s in {0,1}^n maps (y_i, w_i) to (-y_i, -w_i) for s_i = 1. The box, its moments
and the box premises are invariant under every flip; the constraint g(x + u) and the
displacement premise are invariant exactly when every monomial y^a w^b they contain has
s . (a + b) even. So the symmetry group is the GF(2) null space of those monomials' parity
vectors: a set symmetric about the box centre in x gets the flip of x, a point-symmetric set
(x, y) -> (-x, -y) gets the joint flip, an asymmetric one gets nothing.

Averaging any feasible SOS solution over the group gives an invariant one with the same
objective, so restricting to invariant q and block-diagonal Gram matrices loses nothing.
"""

from __future__ import annotations

from collections.abc import Iterable

Monomial = tuple[int, ...]


def parity(mono: Monomial, n: int) -> tuple[int, ...]:
    """(a_i + b_i) mod 2 for each coordinate i of y^a w^b."""
    return tuple((mono[i] + mono[n + i]) % 2 for i in range(n))


def flip_group(support: Iterable[Monomial], n: int) -> list[tuple[int, ...]]:
    """A GF(2) basis of the flips that fix every monomial of `support`."""
    rows = _echelon({parity(m, n) for m in support}, n)
    pivots = {next(j for j in range(n) if r[j]): r for r in rows}
    free = [j for j in range(n) if j not in pivots]
    basis = []
    for f in free:  # one null-space vector per free column
        s = [0] * n
        s[f] = 1
        for p, r in pivots.items():
            s[p] = sum(r[j] * s[j] for j in range(n) if j != p) % 2
        basis.append(tuple(s))
    return basis


def character(mono: Monomial, n: int, group: list[tuple[int, ...]]) -> tuple[int, ...]:
    """The sign pattern of y^a w^b under each generator: equal characters share a Gram block."""
    p = parity(mono, n)
    return tuple(sum(a * b for a, b in zip(s, p)) % 2 for s in group)


def _echelon(vectors: set[tuple[int, ...]], n: int) -> list[list[int]]:
    """Reduced row echelon form over GF(2)."""
    rows: list[list[int]] = []
    for v in sorted(vectors):
        r = list(v)
        for row in rows:
            lead = next(j for j in range(n) if row[j])
            if r[lead]:
                r = [(a + b) % 2 for a, b in zip(r, row)]
        if any(r):
            lead = next(j for j in range(n) if r[j])
            rows = [[(a + b) % 2 for a, b in zip(row, r)] if row[lead] else row for row in rows]
            rows.append(r)
    return rows
