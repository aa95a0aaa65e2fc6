"""One eroded constraint as an SOS program, in scaled variables (Def 3.2).

For g(x) >= 0, radius r and a box X = [lo, hi] the program looks for q of degree D with

    g(x + u) - q(x) - sum_i s_i(x, u) (x_i - lo_i)(hi_i - x_i) - t(x, u) (r^2 - |u|^2)  SOS,

s_i, t SOS (for the max norm one t_i per (r - u_i)(r + u_i)), maximising the integral of q
over X. Then every x in X with q(x) >= 0 keeps g >= 0 under every displacement |u| <= r: the
set {x in X : q(x) >= 0} lies inside the eroded set. The box may be any region of interest;
it need not contain A.

The program is posed in y = (x - centre) / halfwidth in [-1, 1]^n and w = u / r in the unit
ball, and g(x + u) is divided by a power of two kappa so its coefficients are at most 1: the
same polynomials with a solver-friendly scale. `Program` holds everything the SDP and the
rounding need: the target, the premises with the certificate's indices, and the bases.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy

from . import basis as bases
from .certificate import Matrix, Monomial, Terms
from .polys import add_monomials, ball_premises, power_of_two, substituted, unit
from .symmetry import character, flip_group

Poly = dict[Monomial, Fraction]


@dataclass(frozen=True, slots=True)
class ErosionProblem:
    coordinates: tuple[str, ...]
    constraint: Terms  # g over the coordinates
    norm: str  # euclidean | weighted | max | sum (sum: the euclidean ball that contains it)
    radius: Fraction  # rational, at least the erosion radius
    lo: tuple[Fraction, ...]
    hi: tuple[Fraction, ...]
    degree: int  # the degree asked for; the program uses max(degree, deg g) rounded up to even
    weights: Matrix | None = None

    @property
    def n(self) -> int:
        return len(self.coordinates)

    @property
    def center(self) -> tuple[Fraction, ...]:
        return tuple((a + b) / 2 for a, b in zip(self.lo, self.hi))

    @property
    def halfwidth(self) -> tuple[Fraction, ...]:
        return tuple((b - a) / 2 for a, b in zip(self.lo, self.hi))


@dataclass(frozen=True, slots=True)
class Premise:
    """A premise of the program in (y, w), and how it maps back to the certificate."""

    poly: Poly  # e.g. 1 - y_i^2
    indices: tuple[int, ...]  # the certificate premises whose product it is, up to `factor`
    factor: Fraction  # product of the certificate premises = factor * poly
    blocks: tuple[tuple[Monomial, ...], ...]  # Gram blocks of its SOS multiplier


@dataclass(frozen=True, slots=True)
class Program:
    problem: ErosionProblem
    degree: int  # D, even
    kappa: Fraction  # the target is g(x + u) / kappa
    target: Poly  # over (y, w): 2n variables
    premises: tuple[Premise, ...]
    sigma: tuple[tuple[Monomial, ...], ...]  # Gram blocks of the free SOS term
    q_monomials: tuple[Monomial, ...]  # invariant monomials of q, over (y, w) with w = 0
    moments: tuple[Fraction, ...]  # integral over [-1, 1]^n of each q monomial
    group: tuple[tuple[int, ...], ...]  # generators of the detected sign-flip symmetry


def compile_program(problem: ErosionProblem) -> Program:
    n = problem.n
    raw = _raw(problem)
    kappa = _kappa(raw)
    target = {m: c / kappa for m, c in raw.items()}
    g_degree = max(sum(m) for m in target)
    degree = max(problem.degree, g_degree)
    degree += degree % 2
    displacement = _displacement(problem)
    group = flip_group([*target, *(m for d in displacement for m in d[0])], n)

    def key(m: Monomial) -> tuple[int, ...]:
        return character(m, n, group)

    # the multipliers' degree in w, rounded up to even: an odd top degree (a cubic g, whose
    # g(x + r w) has r^3 w_i^3) is only matched with the w^4 terms the free SOS term then has,
    # which the displacement multiplier must be able to cancel (every cubic was infeasible)
    w_degree = max(sum(m[n:]) for m in target)
    w_degree += w_degree % 2
    half = degree // 2
    directions = bases.functionals(n)
    premises: list[tuple[Poly, tuple[int, ...], Fraction, int]] = []
    for i in range(n):  # box: (x_i - lo_i)(hi_i - x_i) = h_i^2 (1 - y_i^2), certificate premises 1 + 2i, 2 + 2i
        box = {unit(2 * n, i, 2): Fraction(-1), (0,) * (2 * n): Fraction(1)}
        premises.append((box, (1 + 2 * i, 2 + 2 * i), problem.halfwidth[i] ** 2, w_degree))
    first = 1 + 2 * n
    for poly, indices in displacement:
        premises.append((poly, tuple(first + j for j in indices), problem.radius**2, w_degree - 2))
    compiled = []
    support: set[Monomial] = set(target)
    for poly, indices, factor, w_cap in premises:
        candidates = [m for m in bases.monomials(2 * n, half - 1) if sum(m[n:]) <= max(w_cap, 0) // 2]
        blocks = tuple(tuple(b) for b in bases.split(candidates, key))
        compiled.append(Premise(poly, indices, factor, blocks))
        support |= {
            add_monomials(add_monomials(a, b), p) for blk in blocks for a in blk for b in blk for p in poly if key(a) == key(b)
        }
    q_monomials = tuple(m for m in bases.monomials(n, degree) if not any(character(m + (0,) * n, n, group)))
    q_monomials = tuple(m + (0,) * n for m in q_monomials)
    support |= set(q_monomials) | {(0,) * (2 * n)}
    limits = bases.bounds(support, directions)
    sigma = bases.prune(bases.monomials(2 * n, half), directions, limits)
    moments = tuple(_moment(m[:n]) for m in q_monomials)
    return Program(
        problem,
        degree,
        kappa,
        target,
        tuple(compiled),
        tuple(tuple(b) for b in bases.split(sigma, key)),
        q_monomials,
        moments,
        tuple(group),
    )


def _raw(problem: ErosionProblem) -> Poly:
    """g(centre + halfwidth y + r w) over (y, w), exactly (sympy's ring, independent of the checker)."""
    n = problem.n
    ys = sympy.symbols(f"y0:{n}")
    ws = sympy.symbols(f"w0:{n}")
    x = [
        sympy.Rational(c.numerator, c.denominator)
        + sympy.Rational(h.numerator, h.denominator) * y
        + sympy.Rational(problem.radius.numerator, problem.radius.denominator) * w
        for c, h, y, w in zip(problem.center, problem.halfwidth, ys, ws)
    ]
    return substituted(problem.constraint, x, (*ys, *ws))


def _kappa(raw: Poly) -> Fraction:
    """The least power of two at least the largest coefficient: the target's coefficients <= 1."""
    return power_of_two(max(abs(c) for c in raw.values()))


def _displacement(problem: ErosionProblem) -> list[tuple[Poly, tuple[int, ...]]]:
    """The displacement ball in w (the last n of the 2n variables), with the certificate's
    displacement premises it stands for (`polys.ball_premises`)."""
    return ball_premises(problem.norm, problem.weights, 2 * problem.n, problem.n)


def _moment(exponents: tuple[int, ...]) -> Fraction:
    out = Fraction(1)
    for e in exponents:
        out *= Fraction(2, e + 1) if e % 2 == 0 else 0
    return out
