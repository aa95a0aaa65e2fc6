"""Certified distance from a reset SET to the outside of one polynomial constraint.

With a reset set R = {r_k >= 0} the horizons are minima over R (Def 3.4 at every reset), so
the distance is d(R) = min over x0 in R of dist(x0, {p < 0}), bracketed by exact evidence:

  - below, `distance.Inside`: an erosion certificate (`certificate.Certificate`, the format the
    exact checkers read) whose region is R itself: for every x with r_k(x) >= 0 and |u| <= rho,
    p(x + u) >= 0. In x = c + h y (the spec's `sos` box), u = rho w its identity is

        p(c + h y + rho w) / kappa = sum_k s_k r_k(c + h y) + N (1 - |w|^2) + S,

    s_k, N, S sums of squares in (y, w) found by one SDP (the reset set's constraints enter as
    multipliers), rounded and checked by `verify.failure`;
  - above, `Pair`: an exact x0 in R and an exact u with |u| <= rho_hi and p(x0 + u) < 0.

Where to look is numeric (a hint only): points of R sampled in the box, the nearest exit from
the best of them (`nearest.estimate`), then alternating nearest points: the point of R nearest
to that exit, its own nearest exit, and so on.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy

from .basis import monomials
from .certificate import Block, Certificate, ErosionClaim, Monomial, Multiplier, Terms
from . import polys
from .polys import power_of_two, substituted
from .blocks import estimate as sdp_size, refusal
from .distance import Inside, Outside, Space, backed_off, dyadic, gram_sdp, project, rounded, value
from .nearest import estimate, evaluator, local, norm_of
from .verify import failure

SAMPLES = 4000  # points of the box screened for membership in R
MOVES = 40  # rounds of alternating nearest points (linear convergence)


@dataclass(frozen=True, slots=True)
class Pair:
    """reset + displacement is outside {p >= 0} with the reset in R, exactly."""

    reset: tuple[Fraction, ...]
    outside: Outside


@dataclass(frozen=True, slots=True)
class SetBracket:
    inside: Inside | None
    pair: Pair | None
    refused: str = ""  # why the lower end's SDP was not built (`blocks.refusal`)


def bracket(
    p: Terms,
    region: tuple[Terms, ...],
    space: Space,
    box: tuple[tuple[Fraction, Fraction], ...],
    degree: int,
    reach: float,
    memory: int | None = None,
) -> SetBracket:
    """The certified bracket of min over R of dist(x0, {p < 0}); no lower end, and `refused`
    saying why, when the SDP's memory estimate is above `memory` bytes (`blocks.refusal`)."""
    found = _nearest_pair(p, region, space, box, reach)
    if found is None:
        return SetBracket(None, None)
    distance, pair = found
    top = _top(degree, [*(sum(m) for m, _ in p), *_region_degrees(region)])
    sizes = tuple(len(b) for _, _, b in _programs(_region_degrees(region), space, len(box), top)) + (
        len(monomials(2 * len(box), top // 2)),
    )
    why = refusal(sdp_size(sizes, len(monomials(2 * len(box), top))), memory)
    if why is not None:
        return SetBracket(
            None, pair, f"{why}; a lower sos.degree than {top} would shrink it (the reset set's program has no sign-flip blocks)"
        )
    return SetBracket(backed_off(distance, lambda rho: contained(p, region, space, box, rho, degree, memory)), pair)


def _region_degrees(region: tuple[Terms, ...]) -> list[int]:
    return [max(sum(m) for m, _ in r) for r in region]


def _top(degree: int, degrees: list[int]) -> int:
    """The SOS degree: at least `degree` and the target's and the region's degrees, even."""
    top = max([degree, *degrees])
    return top + top % 2


def _programs(
    degrees: list[int], space: Space, n: int, top: int
) -> list[tuple[int | dict[Monomial, Fraction], tuple[int, ...], list[Monomial]]]:
    """(premise index or ball polynomial, certificate premises, basis) of each multiplier: the
    region's constraints (by index k), then the balls; dense bases over (y, w)."""
    balls = polys.ball_premises(space.norm, space.weights, 2 * n, n)  # over (y, w): the w part
    out: list[tuple[int | dict[Monomial, Fraction], tuple[int, ...], list[Monomial]]] = [
        (k, (k,), monomials(2 * n, (top - d) // 2)) for k, d in enumerate(degrees)
    ]
    out += [(poly, tuple(len(degrees) + i for i in indices), monomials(2 * n, top // 2 - 1)) for poly, indices in balls]
    return out


def _members(region: tuple[Terms, ...], points: np.ndarray) -> np.ndarray:
    return np.all([evaluator(r)(points) > 0 for r in region], axis=0) if region else np.ones(len(points), bool)


def _exactly_in(region: tuple[Terms, ...], point: tuple[Fraction, ...]) -> bool:
    return all(value(r, point) >= 0 for r in region)


def _nearest_pair(p, region, space, box, reach) -> tuple[float, Pair] | None:
    rng = np.random.default_rng(0)
    lo = np.array([float(a) for a, _ in box])
    hi = np.array([float(b) for _, b in box])
    points = lo + (hi - lo) * rng.random((SAMPLES, len(box)))
    f = evaluator(p)
    points = points[_members(region, points) & (f(points) > 0)]
    if not len(points):
        return None
    x0 = points[np.argmin(f(points))]  # a start: the member where p is smallest
    near = estimate(p, tuple(x0), space.norm, space.matrix, reach)
    if near is None:
        return None
    x0, u = _alternate(f, region, space, x0, near.displacement, reach)
    distance = norm_of(u, space.norm, space.matrix)
    centre = np.array([float(a + b) / 2 for a, b in box])
    for pull in (0.0, 1e-12, 1e-9, 1e-6):  # pull the reset toward the box centre if rounding left R
        reset = tuple(Fraction(float(v)) for v in x0 + (centre - x0) * pull)
        if not _exactly_in(region, reset):
            continue
        target = x0 + u
        for push in (1e-12, 1e-10, 1e-8, 1e-6):
            disp = tuple(Fraction(float(v)) for v in (target - np.array([float(r) for r in reset])) * (1 + push))
            if value(p, tuple(a + b for a, b in zip(reset, disp))) < 0:
                return distance, Pair(reset, Outside(space.upper(disp), disp))
    return None


def _alternate(f, region, space, x0: np.ndarray, u: np.ndarray, reach: float):
    """Alternating nearest points: the exit y nearest to the reset x0, then the point of R
    nearest to y, and again (a hint; the certificates decide). For the max and sum norms the
    nearest point of R to y is measured in the same norm (the distance is symmetric)."""
    evals = [evaluator(r) for r in region]

    def outside_r(points: np.ndarray) -> np.ndarray:  # < 0 exactly in R's interior
        return -np.min([e(points) for e in evals], axis=0)

    best = (norm_of(u, space.norm, space.matrix), x0, u)
    for _ in range(MOVES):
        y = best[1] + best[2]
        back = local(outside_r, y, -best[2], space.norm, space.matrix, reach, finest=1e-5)  # the ray back to the reset hits R
        if back is None:
            break
        start = y + back.displacement
        near = local(f, start, best[2], space.norm, space.matrix, reach, finest=1e-5)
        if near is None or near.distance >= best[0] * (1 - 1e-9):
            break
        best = (near.distance, start, near.displacement)
    final = local(f, best[1], best[2], space.norm, space.matrix, reach)
    return (best[1], best[2]) if final is None or final.distance > best[0] else (best[1], final.displacement)


def contained(
    p: Terms, region: tuple[Terms, ...], space: Space, box, radius: Fraction, degree: int, memory: int | None = None
) -> Inside | None:
    """An exact certificate that every x in R has its closed radius-ball inside {p >= 0}."""
    n = len(box)
    centre = tuple((a + b) / 2 for a, b in box)
    half = tuple((b - a) / 2 for a, b in box)
    ys, ws = sympy.symbols(f"y0:{n}"), sympy.symbols(f"w0:{n}")
    q = sympy.Rational
    xs = [q(c.numerator, c.denominator) + q(h.numerator, h.denominator) * y for c, h, y in zip(centre, half, ys)]
    rho = q(radius.numerator, radius.denominator)
    target = substituted(p, [x + rho * w for x, w in zip(xs, ws)], (*ys, *ws))
    premises = [substituted(r, xs, (*ys, *ws)) for r in region]
    kappa = power_of_two(max(abs(c) for c in target.values()))
    degrees = [max(sum(m) for m in poly) for poly in premises]
    top = _top(degree, [*(sum(m) for m in target), *degrees])
    programs = [
        (premises[poly] if isinstance(poly, int) else poly, indices, basis)
        for poly, indices, basis in _programs(degrees, space, n, top)
    ]
    sigma_basis = monomials(2 * n, top // 2)
    grams = gram_sdp(
        [(poly, basis) for poly, _, basis in programs] + [({(0,) * (2 * n): Fraction(1)}, sigma_basis)],
        {m: float(c / kappa) for m, c in target.items()},
        memory,
    )
    if grams is None:
        return None
    residual = {m: c / kappa for m, c in target.items()}
    multipliers = []
    for (poly, indices, basis), gram in zip(programs, grams):
        g = rounded(gram, basis, poly, residual)
        factor = radius * radius if indices and indices[0] >= len(region) else Fraction(1)
        multipliers.append(Multiplier(indices, (Block(tuple(basis), tuple(tuple(v / factor for v in r) for r in g)),)))
    found = project([[[dyadic(v) for v in r] for r in (grams[-1] + grams[-1].T) / 2]], [sigma_basis], residual)
    if found is None:
        return None
    sigma = found[0]
    claim = ErosionClaim(space.coordinates, p, region, space.norm, radius, space.weights if space.norm == "weighted" else None)
    certificate = Certificate(
        claim,
        centre,
        half,
        radius,
        1 / kappa,
        tuple(multipliers),
        (Block(tuple(sigma_basis), tuple(tuple(r) for r in sigma)),),
        f"SOS degree {top} ball containment over the reset set (CLARABEL)",
    )
    return None if failure(certificate) is not None else Inside(radius, certificate)
