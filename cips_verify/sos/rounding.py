"""From a numeric SDP solution to an exact certificate candidate (Peyrl and Parrilo's recipe).

q and the multipliers' Gram matrices are rounded to dyadic rationals; then the free SOS term's
Gram matrix is projected, exactly, onto the affine space where the polynomial identity holds.
With monomial bases that projection is diagonal: every monomial m collects the Gram entries
(a, b) with z_a z_b = m, and the residual of m is spread evenly over them. The identity then
holds coefficient by coefficient, and whether the projected matrix is still PSD is decided by
the exact checker alone. The SDP's margin (Gram >= margin * I, q shrunk by the margin) is
what leaves room for the rounding; `inner.py` backs off to a larger margin when it was not
enough.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import sympy

from .certificate import Block, Certificate, ErosionClaim, Multiplier, Terms, terms
from .problem import Program
from .sdp import Numeric

DENOMINATOR = 2**30  # rounding grid: far below the margins 1e-6 .. 1e-3, cheap for exact arithmetic


def dyadic(value: float) -> Fraction:
    return Fraction(round(float(value) * DENOMINATOR), DENOMINATOR)


def _matrix(x: np.ndarray) -> list[list[Fraction]]:
    sym = (x + x.T) / 2
    return [[dyadic(v) for v in row] for row in sym]


def candidate(program: Program, numeric: Numeric) -> tuple[Certificate | None, str]:
    """The exact certificate this numeric solution rounds to, or why there is none."""
    n = program.problem.n
    if numeric.q is None:  # `Numeric.ok` is false without coefficients, and only an ok solution is rounded
        return None, "the numeric solution has no coefficients of q"
    q = [dyadic(v) for v in numeric.q]
    residual = dict(program.target)
    for m, c in zip(program.q_monomials, q):
        residual[m] = residual.get(m, Fraction(0)) - c
    multipliers = []
    for premise, grams in zip(program.premises, numeric.multipliers):
        blocks = []
        for block, x in zip(premise.blocks, grams):
            gram = _matrix(x)
            for i, za in enumerate(block):
                for j, zb in enumerate(block):
                    for pm, coeff in premise.poly.items():
                        m = tuple(a + b + p for a, b, p in zip(za, zb, pm))
                        residual[m] = residual.get(m, Fraction(0)) - gram[i][j] * coeff
            blocks.append(Block(tuple(block), _frozen([[v / premise.factor for v in row] for row in gram])))
        multipliers.append(Multiplier(premise.indices, tuple(blocks)))
    sigma = [_matrix(x) for x in numeric.sigma]
    slots: dict = {}
    for k, block in enumerate(program.sigma):
        for i, za in enumerate(block):
            for j, zb in enumerate(block):
                slots.setdefault(tuple(a + b for a, b in zip(za, zb)), []).append((k, i, j))
    for m in set(residual) | set(slots):
        where = slots.get(m, [])
        gap = residual.get(m, Fraction(0)) - sum((sigma[k][i][j] for k, i, j in where), Fraction(0))
        if gap == 0:
            continue
        if not where:
            return None, f"the monomial {m} of the identity is outside the SOS basis"
        share = gap / len(where)
        for k, i, j in where:
            sigma[k][i][j] += share
    zero = (0,) * (2 * n)
    q_poly = _in_coordinates(program, q)
    problem = program.problem
    region = (q_poly, *_box(problem))
    claim = ErosionClaim(problem.coordinates, problem.constraint, region, problem.norm, problem.radius, problem.weights)
    certificate = Certificate(
        claim,
        problem.center,
        problem.halfwidth,
        problem.radius,
        1 / program.kappa,
        (Multiplier((0,), (Block((zero,), ((Fraction(1),),)),)), *multipliers),
        tuple(Block(tuple(b), _frozen(g)) for b, g in zip(program.sigma, sigma)),
        f"SOS degree {program.degree} ({numeric.solver})",
    )
    return certificate, ""


def _in_coordinates(program: Program, q: list[Fraction]) -> Terms:
    """q(x) = q~((x - centre) / halfwidth), exactly, over the original coordinates."""
    problem = program.problem
    xs = sympy.symbols(f"x0:{problem.n}")
    ys = [(x - _r(c)) / _r(h) for x, c, h in zip(xs, problem.center, problem.halfwidth)]
    expr = sympy.Add(*[_r(c) * sympy.Mul(*[y**e for y, e in zip(ys, m[: problem.n])]) for m, c in zip(program.q_monomials, q)])
    poly = sympy.Poly(sympy.expand(expr), *xs)
    return terms({tuple(m): Fraction(int(c.p), int(c.q)) for m, c in poly.terms()})


def _box(problem) -> list[Terms]:
    """x_i - lo_i >= 0 and hi_i - x_i >= 0, in the certificate's premise order."""
    n = problem.n
    out = []
    for i in range(n):
        e = tuple(int(j == i) for j in range(n))
        out.append(terms({e: Fraction(1), (0,) * n: -problem.lo[i]}))
        out.append(terms({e: Fraction(-1), (0,) * n: problem.hi[i]}))
    return out


def _r(v: Fraction) -> sympy.Rational:
    return sympy.Rational(v.numerator, v.denominator)


def _frozen(rows) -> tuple[tuple[Fraction, ...], ...]:
    return tuple(tuple(row) for row in rows)
