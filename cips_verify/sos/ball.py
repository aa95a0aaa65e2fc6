"""The SOS program of one ball containment, with the structure of the inner-set program.

`distance.contained` proves B(x0, rho) in {p >= 0} by the identity

    p(x0 + rho w) / kappa = sum_k N_k(w) ball_k(w) + S(w),   N_k, S sums of squares.

Its structure does not depend on rho: the coefficient of w^m in p(x0 + rho w) is rho^|m| times
that of p(x0 + v), so the support is the same at every rho > 0, and `ball_program` fixes the
bases once per bracket with the machinery of `problem.py`. The sign flips that fix the support
and the ball premises (`symmetry.flip_group`, detected, never assumed) cut every Gram matrix
into parity blocks (`basis.split`): averaging a solution over the flips keeps it feasible, so
the blocks lose nothing. S's basis is pruned to half the Newton polytope of what it must
match (`basis.prune`), which no SOS decomposition can leave. The monomials are over (y, w)
with y-degree 0, as the certificate writes them.

The peanut of specs/peanut_6d.yaml from (1, 0, ..., 0) in n-D at degree 4 keeps the flips of
w_1..w_(n-1): S's one dense block over all (n + 1)(n + 2)/2 monomials of degree <= 2 (325 at
24-D) becomes {1, w_0, w_0^2, w_i^2} (n + 2), n - 1 pairs {w_i, w_0 w_i} and the
(n - 1)(n - 2)/2 singletons w_i w_j.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy

from . import basis as bases
from . import polys
from .blocks import Size, estimate
from .certificate import Monomial, Terms
from .polys import add_monomials, substituted
from .symmetry import character, flip_group

Poly = dict[Monomial, Fraction]
Blocks = tuple[tuple[Monomial, ...], ...]


@dataclass(frozen=True, slots=True)
class BallProgram:
    n: int
    half: int  # the SOS degree is 2 * half
    balls: tuple[tuple[Poly, tuple[int, ...]], ...]  # premise over (y, w), and the displacement premises it stands for
    multipliers: tuple[Blocks, ...]  # the Gram blocks of each ball premise's multiplier N_k
    sigma: Blocks  # the Gram blocks of S
    group: tuple[tuple[int, ...], ...]  # generators of the detected sign flips
    rows: int  # coefficient-matching equations
    entries: int  # coefficients of the Gram entries in them

    @property
    def sizes(self) -> tuple[int, ...]:
        return tuple(len(b) for blocks in (*self.multipliers, self.sigma) for b in blocks)

    @property
    def size(self) -> Size:
        return estimate(self.sizes, self.rows, self.entries)

    def programs(self) -> list[tuple[Poly, tuple[Monomial, ...]]]:
        """(premise, Gram basis) per block, in the order `distance.gram_sdp` solves them:
        the multipliers' blocks ball by ball, then S's."""
        one = {(0,) * (2 * self.n): Fraction(1)}
        return [(poly, block) for (poly, _), blocks in zip(self.balls, self.multipliers) for block in blocks] + [
            (one, block) for block in self.sigma
        ]


def ball_program(p: Terms, point: tuple[Fraction, ...], space, degree: int) -> BallProgram:
    """The bases of the containment program of balls around `point` in {p >= 0} (any rho)."""
    n = len(point)
    vs = sympy.symbols(f"v0:{n}")
    shape = substituted(p, [sympy.Rational(c.numerator, c.denominator) + v for c, v in zip(point, vs)], vs)
    support = {(0,) * n + m for m in shape}
    balls = tuple(polys.ball_premises(space.norm, space.weights, 2 * n, n))
    group = tuple(flip_group([*support, *(m for poly, _ in balls for m in poly)], n))

    def key(m: Monomial) -> tuple[int, ...]:
        return character(m, n, list(group))

    half = (max(degree, max(sum(m) for m in support)) + 1) // 2
    lifted = [(0,) * n + m for m in bases.monomials(n, half - 1)]
    multipliers = tuple(tuple(tuple(b) for b in bases.split(lifted, key)) for _ in balls)
    covered = support | {(0,) * (2 * n)}
    entries = 0
    for (poly, _), blocks in zip(balls, multipliers):
        covered |= {add_monomials(add_monomials(a, b), pm) for block in blocks for a in block for b in block for pm in poly}
        entries += sum(len(block) ** 2 for block in blocks) * len(poly)
    directions = bases.functionals(n)
    limits = bases.bounds(covered, directions)
    candidates = bases.prune([(0,) * n + m for m in bases.monomials(n, half)], directions, limits)
    sigma = tuple(tuple(b) for b in bases.split(candidates, key))
    covered |= {add_monomials(a, b) for block in sigma for a in block for b in block}
    entries += sum(len(block) ** 2 for block in sigma)
    return BallProgram(n, half, balls, multipliers, sigma, group, len(covered), entries)
