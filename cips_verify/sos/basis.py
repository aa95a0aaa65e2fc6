"""Monomial bases for the Gram matrices: degree pruning and sign-flip parity blocks.

A polynomial P = sum z_a z_b Q_ab with Q PSD has its Newton polytope spanned by the squares
2a of the basis monomials, so a monomial a with 2 l(a) > max over supp(P) of l(b) for some
linear functional l (a face direction of the Newton polytope) can never carry weight: it is
dropped before the SDP is built. The functionals used are the total degree, the degree in the
displacement variables, and each variable's own degree; they cut exactly where the SOS
program's structure bounds the degrees (the displacement degree of g(x + u) is deg g).

Sign-flip symmetry (`symmetry.py`) splits every Gram matrix into blocks: monomials whose
parities differ on the symmetry group never multiply into an invariant monomial.
"""

from __future__ import annotations

from collections.abc import Iterable
from itertools import combinations_with_replacement

Monomial = tuple[int, ...]


def monomials(nvars: int, max_degree: int) -> list[Monomial]:
    """Every exponent vector of total degree <= max_degree, low degree first."""
    out = []
    for degree in range(max_degree + 1):
        for combo in combinations_with_replacement(range(nvars), degree):
            e = [0] * nvars
            for i in combo:
                e[i] += 1
            out.append(tuple(e))
    return out


def functionals(n: int) -> list[tuple[int, ...]]:
    """Total degree, displacement degree (the last n of 2n variables), each variable's degree."""
    total = (1,) * (2 * n)
    displacement = (0,) * n + (1,) * n
    singles = [tuple(int(j == i) for j in range(2 * n)) for i in range(2 * n)]
    return [total, displacement, *singles]


def bounds(support: Iterable[Monomial], directions: list[tuple[int, ...]]) -> list[int]:
    """max over the support of each functional: the Newton polytope's extent in that direction."""
    support = list(support)
    return [max((sum(l * e for l, e in zip(d, m)) for m in support), default=0) for d in directions]


def prune(candidates: Iterable[Monomial], directions: list[tuple[int, ...]], limits: list[int]) -> list[Monomial]:
    """The candidates whose square stays inside every half-space 2 l(a) <= limit."""
    return [a for a in candidates if all(2 * sum(l * e for l, e in zip(d, a)) <= limit for d, limit in zip(directions, limits))]


def split(basis: Iterable[Monomial], key) -> list[list[Monomial]]:
    """The basis cut into blocks by `key` (the parity character), in a stable order."""
    blocks: dict = {}
    for m in basis:
        blocks.setdefault(key(m), []).append(m)
    return [blocks[k] for k in sorted(blocks)]
