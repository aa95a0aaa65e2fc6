"""Certified distance from a point to the outside of one polynomial constraint.

For p(x0) > 0, d = dist(x0, {p < 0}) in the space's norm is bracketed by exact evidence:

  - below, `Inside`: the closed ball B(x0, rho) lies in {p >= 0}, by an erosion certificate
    (`certificate.Certificate`, checked by `verify.failure`, re-checkable by recheck's own
    checker) whose region pins x to x0: premises x_i - x0_i >= 0 and x0_i - x_i >= 0. In the
    scaled variables x = x0 + y, u = rho w its identity is

        g(x0 + y + rho w) / kappa = sum_i y_i h_i(y, w)  +  N(w) (1 - |w|^2)  +  S(w),

    where sum_i y_i h_i = F(y, w) - F(0, w) is exact, each y_i h_i is a difference of squares
    times the pinning premises y_i >= 0 and -y_i >= 0 (`_pins`), and N, S are SOS found by a
    small SDP in w alone (Putinar's certificate that p(x0 + u) >= 0 on the ball; the max norm's
    box gets one multiplier per (r - u_i)(r + u_i)), its Gram matrices cut into sign-flip blocks
    and S's basis pruned to the Newton polytope (`ball.py`; each block is checked exactly).
    The sum norm is certified through the euclidean ball it lies in (as `verify.py` reads it):
    a valid but looser lower end;
  - above, `Outside`: an exact rational u with |u| <= rho_hi and p(x0 + u) < 0.

The numeric nearest point (`nearest.py`) only says where to look. A ball radius just below the
estimate is tried first and backed off until a certificate verifies, so the bracket is
rho_hi / rho_lo - 1 ~ 1e-6 when the SOS relaxation is tight at that degree, wider otherwise.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy

from .ball import BallProgram, ball_program
from .polys import add_monomials, power_of_two, substituted
from .blocks import BlockSdp, refusal, remedy, solve_blocks
from .certificate import Block, Certificate, ErosionClaim, Matrix, Monomial, Multiplier, Terms, terms
from .nearest import Estimate, estimate
from .verify import failure

GRID = 2**60  # rounding grid of the SDP's Gram matrices (far below its slack)
BACK_OFF = (2e-7, 5e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 5e-2, 0.2, 0.5)  # relative shrink of rho_lo
OVERSHOOT = (1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6)  # relative push of the witness beyond the boundary
DIGITS = 13  # significant digits of the reported radii
BISECTIONS = 8  # SDP solves at most, to raise a lower end that backed off far (`tighten`)


@dataclass(frozen=True, slots=True)
class Space:
    """What a distance is measured in: coordinate names, norm kind and (weighted) matrix."""

    coordinates: tuple[str, ...]
    norm: str
    weights: Matrix | None = None

    @property
    def matrix(self) -> np.ndarray | None:
        return None if self.weights is None else np.array([[float(v) for v in row] for row in self.weights])

    def within(self, u: tuple[Fraction, ...], radius: Fraction) -> bool:
        """|u| <= radius, exactly."""
        if self.norm == "max":
            return all(abs(v) <= radius for v in u)
        if self.norm == "sum":
            return sum(abs(v) for v in u) <= radius
        return radius >= 0 and _quadratic(self, u) <= radius * radius

    def upper(self, u: tuple[Fraction, ...]) -> Fraction:
        """A short decimal rational at least |u| (exact for the polyhedral norms)."""
        if self.norm == "max":
            return max(abs(v) for v in u)
        if self.norm == "sum":
            return sum((abs(v) for v in u), Fraction(0))
        square = _quadratic(self, u)
        value = decimal(math.sqrt(float(square)), up=True)
        while value * value < square:
            value += Fraction(1, 10**DIGITS)
        return value


@dataclass(frozen=True, slots=True)
class Inside:
    """B(point, radius) lies in {p >= 0}: `certificate` proves it (verify.failure accepted it)."""

    radius: Fraction
    certificate: Certificate


@dataclass(frozen=True, slots=True)
class Outside:
    """point + displacement is outside {p >= 0} (p < 0 exactly), |displacement| <= radius exactly."""

    radius: Fraction
    displacement: tuple[Fraction, ...]


@dataclass(frozen=True, slots=True)
class Bracket:
    """rho_lo = inside.radius <= d <= outside.radius = rho_hi, either end possibly missing
    (`refused`: why the lower end's SDP was not even built, `blocks.refusal`)."""

    inside: Inside | None
    outside: Outside | None
    nearest: Estimate | None
    refused: str = ""

    @property
    def width(self) -> Fraction | None:
        if self.inside is None or self.outside is None:
            return None
        return self.outside.radius - self.inside.radius


def value(p: Terms, point: tuple[Fraction, ...]) -> Fraction:
    """p at an exact point."""
    total = Fraction(0)
    for mono, coeff in p:
        term = coeff
        for x, e in zip(point, mono):
            term *= x**e
        total += term
    return total


def locate(p: Terms, point: tuple[Fraction, ...], space: Space, reach: float) -> Estimate | None:
    """The numeric nearest point of {p < 0} (a hint), or None when none is within reach."""
    return estimate(p, tuple(float(v) for v in point), space.norm, space.matrix, reach)


def bracket(
    p: Terms,
    point: tuple[Fraction, ...],
    space: Space,
    degree: int,
    reach: float,
    hint: Terms | None = None,
    memory: int | None = None,
) -> Bracket:
    """The certified bracket of dist(point, {p < 0}). `hint` is a polynomial whose negative set
    has the same closure (p's square-free part, `polys.reduced`) where p has a repeated factor:
    its boundary is a simple zero, so the numeric nearest point is found to float accuracy
    (at a triple zero of p it lay 4e-6 inside, and no witness was found past it); the
    certificate and the witness are about p itself. The SDP's bases are built once
    (`ball.ball_program`) and its memory estimated before any solve: above `memory` bytes
    (default: `blocks.memory_limit`) there is no lower end, and `refused` says why."""
    nearest = locate(p if hint is None else hint, point, space, reach)
    if nearest is None:
        return Bracket(None, None, None)
    outside = escape(p, point, space, nearest, None)
    program = ball_program(p, point, space, degree)
    why = refusal(program.size, memory)
    if why is not None:
        return Bracket(None, outside, nearest, f"{why}; {remedy(2 * program.half, len(program.group))}")
    inside = backed_off(nearest.distance, lambda rho: contained(p, point, space, rho, degree, program, memory))
    return Bracket(inside, outside, nearest)


def backed_off(distance: float, certify: Callable[[Fraction], Inside | None]) -> Inside | None:
    """The largest radius below the estimate `distance` that `certify` proves, as far as found:
    the back-off steps first, then bisection between the certified radius and the next larger
    one that was not (a back-off that jumped from 1e-1 to 0.2 or 0.5 below the estimate, where
    the SOS relaxation is not tight, would leave the lower end that far down: a trigger that
    much too early). Each radius kept has its own verified certificate; a failed one only moves
    the search's upper end down. At most BISECTIONS more solves, stopping at a relative 1e-4."""
    inside, failed = None, None
    for shrink in BACK_OFF:
        rho = decimal(distance * (1 - shrink), up=False)
        if rho <= 0:
            break
        inside = certify(rho)
        if inside is not None:
            break
        failed = rho
    if inside is None or failed is None:
        return inside
    high = failed
    for _ in range(BISECTIONS):
        if high - inside.radius <= inside.radius * Fraction(1, 10**4):
            break
        middle = decimal(float((inside.radius + high) / 2), up=False)
        if not inside.radius < middle < high:
            break
        found = certify(middle)
        if found is None:
            high = middle
        else:
            inside = found
    return inside


def escape(p: Terms, point: tuple[Fraction, ...], space: Space, nearest: Estimate, radius: Fraction | None) -> Outside | None:
    """An exact witness just beyond the nearest point found, within `radius` if given."""
    for push in OVERSHOOT:
        u = tuple(Fraction(float(v * (1 + push))) for v in nearest.displacement)
        y = tuple(a + b for a, b in zip(point, u))
        if value(p, y) >= 0:
            continue
        bound = space.upper(u) if radius is None else radius
        if space.within(u, bound):
            return Outside(bound, u)
    return None


def contained(
    p: Terms,
    point: tuple[Fraction, ...],
    space: Space,
    radius: Fraction,
    degree: int,
    program: BallProgram | None = None,
    memory: int | None = None,
) -> Inside | None:
    """An exact certificate that B(point, radius) lies in {p >= 0}, or None when none was found.
    `program` is the bases (`ball.ball_program`, the same at every radius: a bracket builds
    them once); `memory` the SDP's ceiling in bytes (`blocks.refusal`)."""
    if radius <= 0 or value(p, point) <= 0:
        return None
    n = len(point)
    program = ball_program(p, point, space, degree) if program is None else program
    ys, ws = sympy.symbols(f"y0:{n}"), sympy.symbols(f"w0:{n}")
    rho = sympy.Rational(radius.numerator, radius.denominator)
    full = substituted(
        p, [sympy.Rational(c.numerator, c.denominator) + y + rho * w for c, y, w in zip(point, ys, ws)], (*ys, *ws)
    )
    target = {m: c for m, c in full.items() if not any(m[:n])}
    kappa = power_of_two(max(abs(c) for c in target.values()))
    programs = program.programs()
    grams = gram_sdp(programs, {m: float(c / kappa) for m, c in target.items()}, memory)
    if grams is None:
        return None
    residual = {m: c / kappa for m, c in target.items()}
    multipliers, k = [*_pins(full, kappa, n)], 0
    for (_, indices), blocks in zip(program.balls, program.multipliers):
        out = []
        for block, gram in zip(blocks, grams[k : k + len(blocks)]):
            g = rounded(gram, block, programs[k][0], residual)
            out.append(Block(block, tuple(tuple(v / (radius * radius) for v in row) for row in g)))
            k += 1
        multipliers.append(Multiplier(tuple(2 * n + i for i in indices), tuple(out)))
    sigma = project([[[dyadic(v) for v in row] for row in (g + g.T) / 2] for g in grams[k:]], program.sigma, residual)
    if sigma is None:
        return None
    region = []
    for i in range(n):
        e = tuple(int(j == i) for j in range(n))
        region.append(terms({e: Fraction(1), (0,) * n: -point[i]}))
        region.append(terms({e: Fraction(-1), (0,) * n: point[i]}))
    claim = ErosionClaim(
        space.coordinates, p, tuple(region), space.norm, radius, space.weights if space.norm == "weighted" else None
    )
    certificate = Certificate(
        claim,
        point,
        (Fraction(1),) * n,
        radius,
        1 / kappa,
        tuple(multipliers),
        tuple(Block(b, tuple(tuple(row) for row in s)) for b, s in zip(program.sigma, sigma)),
        f"SOS degree {2 * program.half} ball containment (CLARABEL)",
    )
    return None if failure(certificate) is not None else Inside(radius, certificate)


def gram_sdp(
    programs: Sequence[tuple[dict[Monomial, Fraction], Sequence[Monomial]]],
    target: dict[Monomial, float],
    memory: int | None = None,
) -> list[np.ndarray] | None:
    """Gram matrices G_k, PSD and as far inside the cone as possible, with
    target = sum_k poly_k (b_k^T G_k b_k) for the (premise poly_k, basis b_k) programs: one
    block SDP, numeric (a candidate until `verify.failure` accepts the rounded certificate);
    None also when it is above the memory ceiling (`blocks.solve_blocks`)."""
    rows: dict[Monomial, int] = {}

    def row(m: Monomial) -> int:
        return rows.setdefault(m, len(rows))

    entries = []
    for k, (poly, basis) in enumerate(programs):
        entries += [
            (row(add_monomials(add_monomials(a, b), pm)), k, i, j, float(c))
            for i, a in enumerate(basis)
            for j, b in enumerate(basis)
            for pm, c in poly.items()
        ]
    for m in target:
        row(m)
    b = np.zeros(len(rows))
    for m, c in target.items():
        b[rows[m]] = c
    sizes = tuple(len(basis) for _, basis in programs)
    found = solve_blocks(BlockSdp(len(rows), sizes, tuple(entries), (), 0, b, np.zeros(0), None), 1e-12, memory)
    if not found.ok or found.margin <= 0:
        return None
    return list(found.blocks)


def rounded(
    gram: np.ndarray, basis: Sequence[Monomial], poly: dict[Monomial, Fraction], residual: dict[Monomial, Fraction]
) -> list[list[Fraction]]:
    """`gram` symmetrised and rounded to the dyadic grid, exactly; its product with the premise
    `poly` is taken off `residual` (what the last SOS term must then match, `project`)."""
    g = [[dyadic(v) for v in row] for row in (gram + gram.T) / 2]
    for i, a in enumerate(basis):
        for j, b in enumerate(basis):
            for pm, coeff in poly.items():
                m = add_monomials(add_monomials(a, b), pm)
                residual[m] = residual.get(m, Fraction(0)) - g[i][j] * coeff
    return g


def project(sigma: list[list[list[Fraction]]], blocks, residual: dict[Monomial, Fraction]):
    """S's Gram blocks moved exactly onto the identity: each monomial's gap spread over its
    Gram entries in every block; None when a monomial left to match is in no block."""
    slots: dict[Monomial, list[tuple[int, int, int]]] = {}
    for k, basis in enumerate(blocks):
        for i, a in enumerate(basis):
            for j, b in enumerate(basis):
                slots.setdefault(add_monomials(a, b), []).append((k, i, j))
    for m in set(residual) | set(slots):
        where = slots.get(m, [])
        gap = residual.get(m, Fraction(0)) - sum((sigma[k][i][j] for k, i, j in where), Fraction(0))
        if gap == 0:
            continue
        if not where:
            return None
        share = gap / len(where)
        for k, i, j in where:
            sigma[k][i][j] += share
    return sigma


def _pins(full: dict[Monomial, Fraction], kappa: Fraction, n: int) -> list[Multiplier]:
    """F(y, w) - F(0, w) = sum_i y_i h_i as SOS multipliers of the pinning premises y_i and -y_i.

    Term by term: c m = ((m + c)/2)^2 - ((m - c)/2)^2, two rank-one 2 x 2 Gram blocks over the
    basis (1, m) (1 x 1 for the constant term), so the certificate grows linearly with h."""
    out = []
    zero = (0,) * (2 * n)
    for i in range(n):
        h = {}
        for m, c in full.items():  # the monomials whose first y-variable is y_i, divided by y_i
            if next((k for k in range(n) if m[k]), None) == i:
                h[tuple(e - (k == i) for k, e in enumerate(m))] = c / kappa
        if not h:
            continue
        for premise, sign in ((2 * i, 1), (2 * i + 1, -1)):
            blocks = []
            for m, c in sorted(h.items()):
                if m == zero:
                    blocks.append(Block((zero,), ((((1 + sign * c) / 2) ** 2,),)))
                else:
                    v = (sign * c / 2, Fraction(1, 2))
                    blocks.append(Block((zero, m), tuple(tuple(a * b for b in v) for a in v)))
            out.append(Multiplier((premise,), tuple(blocks)))
    return out


def _quadratic(space: Space, u: tuple[Fraction, ...]) -> Fraction:
    n = len(u)
    w = space.weights if space.norm == "weighted" else None
    if w is None:
        return sum((v * v for v in u), Fraction(0))
    return sum((u[i] * w[i][j] * u[j] for i in range(n) for j in range(n)), Fraction(0))


def decimal(x: float, up: bool) -> Fraction:
    """x rounded to DIGITS significant digits, down or up."""
    if x == 0:
        return Fraction(0)
    exponent = DIGITS - 1 - math.floor(math.log10(abs(x)))
    scaled = Fraction(x) * Fraction(10) ** exponent
    whole = math.ceil(scaled) if up else math.floor(scaled)
    return Fraction(whole) / Fraction(10) ** exponent


def dyadic(v: float) -> Fraction:
    return Fraction(round(float(v) * GRID), GRID)
