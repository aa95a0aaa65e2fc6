"""The two shapes of A whose exit probability is bounded: a polyhedron (each face a 1-D
Brownian motion with drift, joined by the union bound) and a euclidean ball (a chi-type tail
by Doob's inequality). Each gives enclosures of the probability that the worst case leaves A,
and one scenario's lower bound (a refutation needs an adversary that attains it).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy
from mpmath import iv

from .gauss import ends, exact, precise
from .passage import Enclosure, enclosure, exit_by


@dataclass(frozen=True, slots=True)
class Line:
    """One constraint k.x + b >= 0 seen as a 1-D process: its drift rate mu = L |k|_*, its
    noise scale sigma |k|_2, the dual norm |k|_* (a radius r moves the face by r |k|_*) and
    its value g0 at the reset, all exact."""

    index: int  # the model's piece
    text: str
    rate: sympy.Expr
    scale: sympy.Expr
    dual: sympy.Expr
    start: sympy.Rational | None  # None for a reset set

    def intervals(self) -> tuple[iv.mpf, iv.mpf, iv.mpf]:
        return interval(self.rate), interval(self.scale), interval(self.dual)


def interval(value: sympy.Expr) -> iv.mpf:
    """An exact real expression (rationals, +, *, integer powers, sqrt) as an enclosing interval."""
    with precise():
        if isinstance(value, sympy.Rational):
            return exact(Fraction(int(value.p), int(value.q)))
        if isinstance(value, sympy.Add):
            return sum((interval(a) for a in value.args), iv.mpf(0))
        if isinstance(value, sympy.Mul):
            out = iv.mpf(1)
            for a in value.args:
                out = out * interval(a)
            return out
        if isinstance(value, sympy.Pow) and value.exp == sympy.Rational(1, 2):
            return iv.sqrt(interval(value.base))
        if isinstance(value, sympy.Pow) and value.exp.is_Integer:
            return interval(value.base) ** int(value.exp)
    raise ValueError(f"no interval rule for {value}")


def _q(value: sympy.Expr | Fraction) -> iv.mpf:
    return interval(sympy.Rational(value.numerator, value.denominator) if isinstance(value, Fraction) else value)


@dataclass(frozen=True, slots=True)
class Polyhedron:
    """A = {k_i.x + b_i >= 0}: the union bound over the faces (exact for one face)."""

    lines: tuple[Line, ...]

    @property
    def brackets(self) -> bool:
        """Whether an enclosure's lower end bounds the true probability from below (one face:
        the law is exact); with several faces it bounds only their sum."""
        return len(self.lines) == 1

    def describe(self) -> str:
        n = len(self.lines)
        return "the exact law" if n == 1 else f"the union bound over the {n} constraints"

    def _sum(self, levels: tuple[iv.mpf, ...], t: Fraction) -> Enclosure:
        """The faces' first-passage enclosures added; faces with the same rate, scale and level
        (a box's four sides from its centre) share one evaluation."""
        total = Enclosure(Fraction(0), Fraction(0))
        seen: dict[tuple, Enclosure] = {}
        for line, level in zip(self.lines, levels):
            key = (line.rate, line.scale, level._mpi_)
            if key not in seen:
                rate, scale, _ = line.intervals()
                seen[key] = exit_by(rate, scale, level, t)
            total = total + seen[key]
        return total

    def _starts(self) -> tuple[iv.mpf, ...]:
        return tuple(_q(line.start) for line in self.lines)

    def _faces(self, rho: Fraction) -> tuple[iv.mpf, ...]:
        with precise():
            return tuple(exact(rho) * line.intervals()[2] for line in self.lines)

    def from_reset(self, t: Fraction) -> Enclosure:
        return self._sum(self._starts(), t)

    def from_boundary(self, rho: Fraction, t: Fraction) -> Enclosure:
        return self._sum(self._faces(rho), t)

    def margins(self, rho: Fraction) -> tuple[iv.mpf, ...] | None:
        """The reset's margins to R's faces, or None when one is not positive."""
        with precise():
            found = tuple(s - f for s, f in zip(self._starts(), self._faces(rho)))
        return found if all(ends(m)[0] > 0 for m in found) else None

    def from_reset_to_robust(self, margins: tuple[iv.mpf, ...], t: Fraction) -> Enclosure:
        return self._sum(margins, t)

    def scenario(self, t: Fraction) -> Enclosure:
        """The adversary drifting at L straight at one face crosses it with exactly that face's
        first-passage probability: the largest lower end over the faces."""
        best = Enclosure(Fraction(0), Fraction(0))
        for line, start in zip(self.lines, self._starts()):
            rate, scale, _ = line.intervals()
            p = exit_by(rate, scale, start, t)
            if p.lo > best.lo:
                best = p
        return best


@dataclass(frozen=True, slots=True)
class Ball:
    """A = {|x - c| <= R} in the euclidean norm of R^n, the reset x0 at margin a0 = R - |x0 - c|.

    Pathwise |c(s) - c| <= |x0 - c| + L s + sigma |W_s|, so leaving A by t needs
    sup_{s<=t} |W_s| >= r = (a - L t)/sigma. exp(theta |W_s|^2) is a submartingale, and Doob's
    inequality with E exp(theta |W_t|^2) = (1 - 2 theta t)^(-n/2), at its best theta, gives

        P(sup_{s<=t} |W_s| >= r) <= (2u/n)^(n/2) e^(n/2 - u),   u = r^2/(2t) > n/2

    (a chi-type tail: for n = 2 it is e u e^-u against the endpoint's e^-u). The lower bound is
    the tangent face's exact law: drifting straight out, the path crosses the tangent halfspace
    at margin a with the 1-D first-passage probability, and that halfspace lies outside A."""

    rate: sympy.Expr  # L
    noise: sympy.Expr  # sigma
    radius: sympy.Expr  # R
    start: sympy.Expr  # a0
    dimension: int
    index: int
    text: str

    brackets = True  # the lower end is the tangent face's exact law, attained by one adversary

    def describe(self) -> str:
        return f"Doob's chi-type tail for the {self.dimension}-D euclidean ball"

    def _upper(self, a: iv.mpf, t: Fraction) -> iv.mpf:
        with precise():
            r = (a - _q(self.rate) * exact(t)) / _q(self.noise)
            if ends(r)[0] <= 0:
                return iv.mpf(1)
            u = r * r / (2 * exact(t))
            n = self.dimension
            if ends(u)[0] <= Fraction(n, 2):
                return iv.mpf(1)
            factor = (2 * u / n) ** (n // 2) * (iv.sqrt(2 * u / n) if n % 2 else 1)
            return factor * iv.exp(exact(Fraction(n, 2)) - u)

    def _law(self, a: iv.mpf, t: Fraction) -> Enclosure:
        low = exit_by(_q(self.rate), _q(self.noise), a, t)
        high = enclosure(self._upper(a, t))
        return Enclosure(low.lo, min(Fraction(1), high.hi))

    def from_reset(self, t: Fraction) -> Enclosure:
        return self._law(_q(self.start), t)

    def from_boundary(self, rho: Fraction, t: Fraction) -> Enclosure:
        return self._law(exact(rho), t)

    def margins(self, rho: Fraction) -> tuple[iv.mpf, ...] | None:
        with precise():
            m = _q(self.start) - exact(rho)
        return (m,) if ends(m)[0] > 0 else None

    def from_reset_to_robust(self, margins: tuple[iv.mpf, ...], t: Fraction) -> Enclosure:
        return self._law(margins[0], t)

    def scenario(self, t: Fraction) -> Enclosure:
        return exit_by(_q(self.rate), _q(self.noise), _q(self.start), t)
