"""The proving set of one parameter as exact intervals, every piece decided by `check`.

`structure` lists every value where the verdict can change; between two of them the model is
constant. Every piece, each breakpoint and each open gap between two, is decided by `check`
(the gap at a rational point inside it), and the proving set is the union of the pieces where
`check` proves: the model says only where to look. It is also asked what it expects on each
piece, and where it and `check` disagree (or `check` cannot decide) the whole result is inexact:
the model is wrong for this spec, so its breakpoints are not trusted either, and the caller
falls back to a proving value found by bisection, which is never called the extreme.

Obligations the model does not cover and that cannot depend on the parameter (`INDEPENDENT`:
the drift is a modulus, the space and region are well formed) may fail where the model expects
a proof: they fail at every value then, and that is no disagreement.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy

from ..backends.base import Backend
from ..model import build
from ..obligations import Verdict
from ..quantities.derive import derive
from ..spec.types import Spec
from . import structure
from .search import Trial, current, simplest, threshold_claim, trial

INDEPENDENT = frozenset({"drift.modulus", "wellformed.space", "wellformed.region"})


@dataclass(frozen=True, slots=True)
class Interval:
    """An interval of the parameter; None is an unbounded end (always open)."""

    lo: Fraction | None
    hi: Fraction | None
    lo_closed: bool
    hi_closed: bool

    def contains(self, p: Fraction) -> bool:
        above = self.lo is None or p > self.lo or (self.lo_closed and p == self.lo)
        below = self.hi is None or p < self.hi or (self.hi_closed and p == self.hi)
        return above and below

    def text(self) -> str:
        if self.lo is not None and self.lo == self.hi:
            return "{" + str(self.lo) + "}"
        lo = "-inf" if self.lo is None else str(self.lo)
        hi = "inf" if self.hi is None else str(self.hi)
        return f"{'[' if self.lo_closed else '('}{lo}, {hi}{']' if self.hi_closed else ')'}"


@dataclass(frozen=True, slots=True)
class Decided:
    """One piece checked at one value: what the model predicted and what `check` said."""

    piece: Interval
    value: Fraction
    predicted: bool
    trial: Trial


@dataclass(frozen=True, slots=True)
class ProvingSet:
    parameter: str
    intervals: tuple[Interval, ...]  # disjoint, increasing; the values for which check proves
    decided: tuple[Decided, ...]
    inexact: str = ""  # why the intervals are not exact (then `intervals` is empty and not a claim)

    @property
    def exact(self) -> bool:
        return not self.inexact

    def best(self) -> tuple[Fraction | None, bool]:
        """The supremum (the infimum for a threshold) and whether a proving value equals it."""
        if not self.intervals:
            return None, False
        if self.parameter == "threshold":
            first = self.intervals[0]
            return first.lo, first.lo_closed
        last = self.intervals[-1]
        return last.hi, last.hi_closed

    def near_best(self) -> Fraction | None:
        """A value of the proving set at its supremum (infimum) when that is attained, else a
        simple one inside the last (first) interval within 1/100 of its width of it."""
        best, attained = self.best()
        if best is None or attained:
            return best
        if self.parameter == "threshold":  # (t, inf)
            return simplest(best + Fraction(1, 1000), best + Fraction(1, 100))
        last = self.intervals[-1]
        lo = last.lo if last.lo is not None else best - 1
        return simplest(best - (best - lo) / 100, best - (best - lo) / 1000)


def _inside(lo: Fraction, hi: Fraction | None) -> Fraction:
    """A simple rational strictly inside (lo, hi), away from both ends."""
    if hi is None:
        return lo + 1
    third = (hi - lo) / 3
    return simplest(lo + third, hi - third)


def _pieces(points: tuple[Fraction, ...], lower_closed: bool) -> list[tuple[Interval, Fraction]]:
    """The points and the open gaps between consecutive breakpoints, from 0 up (0 itself a
    piece when the range is closed there), each with the value it is decided at."""
    zero = Fraction(0)
    ends = sorted(set(points) | ({zero} if lower_closed else set()))
    ends = [p for p in ends if p > 0 or (lower_closed and p == 0)]
    if not ends:
        return [(Interval(zero, None, False, False), Fraction(1))]
    out: list[tuple[Interval, Fraction]] = []
    if ends[0] > 0:
        out.append((Interval(zero, ends[0], False, False), _inside(zero, ends[0])))
    for i, p in enumerate(ends):
        nxt = ends[i + 1] if i + 1 < len(ends) else None
        out += [(Interval(p, p, True, True), p), (Interval(p, nxt, False, False), _inside(p, nxt))]
    return out


def _samples(interval: Interval) -> list[Fraction]:
    """Rational points spread over an open piece, close to both ends too: the model must be
    constant on them (a self-check of the breakpoint list, before any check is run)."""
    if interval.lo == interval.hi or interval.lo is None:
        return []
    lo = interval.lo
    hi = interval.hi if interval.hi is not None else 2 * lo + 2
    width = hi - lo
    return [lo + width * Fraction(k, 16) for k in range(1, 16)] + [lo + width / 10**9, hi - width / 10**9]


def _failed_ids(t: Trial) -> set[str]:
    return {r.id for r in t.report.results if r.verdict is not Verdict.PROVED} if t.report is not None else {"feasible"}


def _undecided(t: Trial) -> bool:
    return t.report is not None and any(r.verdict in (Verdict.UNKNOWN, Verdict.ERROR) for r in t.report.results)


def _agrees(d: Decided) -> bool:
    """The model's expectation matches `check` (a failure of an `INDEPENDENT` obligation alone
    is outside the model's scope)."""
    if d.trial.proved:
        return d.predicted
    return not d.predicted or _failed_ids(d.trial) <= INDEPENDENT


def proving_set(spec: Spec, parameter: str, backend: Backend, timeout: float) -> ProvingSet:
    """The exact proving set, or an inexact one saying why (see the module docstring)."""
    if parameter == "threshold":
        return _threshold(spec, backend, timeout)
    shape = structure.shape_of(spec, parameter)
    if isinstance(shape, structure.Outside):
        return ProvingSet(parameter, (), (), shape.reason)
    marks = structure.breakpoints(shape)
    if isinstance(marks, structure.Outside):
        return ProvingSet(parameter, (), (), marks.reason)
    pieces = _pieces(marks.points, marks.lower_closed)
    for interval, at in pieces:
        expected = structure.holds(shape, at)
        varies = next((p for p in _samples(interval) if structure.holds(shape, p) != expected), None)
        if varies is not None:  # a breakpoint the list lacks: a bug of the model, never a verdict
            return ProvingSet(parameter, (), (), f"the piecewise model changes inside {interval.text()} (at {varies})")
    decided = [
        Decided(interval, at, structure.holds(shape, at), trial(spec, parameter, at, backend, timeout)) for interval, at in pieces
    ]
    return _judge(parameter, decided)


def _judge(parameter: str, decided: list[Decided]) -> ProvingSet:
    """The union of the pieces where check proves, when it decided every piece and agrees with
    the model on each; otherwise inexact, with the first disagreement."""
    for d in decided:
        if _undecided(d.trial):
            return ProvingSet(parameter, (), tuple(decided), f"check could not decide {parameter} = {d.value}")
        if not _agrees(d):
            said = "proved" if d.trial.proved else "not proved"
            model = "proved" if d.predicted else "not proved"
            return ProvingSet(
                parameter, (), tuple(decided), f"at {parameter} = {d.value} check says {said}, the piecewise model {model}"
            )
    return ProvingSet(parameter, tuple(_joined([d.piece for d in decided if d.trial.proved])), tuple(decided))


def _joined(intervals: list[Interval]) -> list[Interval]:
    """Adjacent intervals as one (a closed end meeting an open one)."""
    out: list[Interval] = []
    for i in intervals:
        if out and out[-1].hi == i.lo and (out[-1].hi_closed or i.lo_closed):
            out[-1] = Interval(out[-1].lo, i.hi, out[-1].lo_closed, i.hi_closed)
        else:
            out.append(i)
    return out


def _threshold(spec: Spec, backend: Backend, timeout: float) -> ProvingSet:
    """A claim 'x >= t' is sound iff {x >= t} lies in the robust region: with no domain and a
    robust region of exact linear constraints, iff every constraint is a x + c >= 0 with a > 0
    in x alone, and t >= max(-c/a); a constraint that bounds x from above or reads another
    coordinate contains no such halfspace (the proving set is empty). The soundness of the claim
    is monotone in t, so the pieces are (-inf, t*), {t*} and (t*, inf), each decided by check."""
    claim = threshold_claim(spec)
    x = next(iter(claim.constraints[0].expr.free_symbols))
    model = build(spec)
    robust = derive(model).robust_region
    if spec.space.domain or robust is None:
        return ProvingSet("threshold", (), (), "a domain, or a robust region not known exactly")
    bounds: list[Fraction] = []
    contained = True  # some {x >= t} lies in the robust region
    for e in robust:
        poly = sympy.Poly(e, *model.symbols)
        if poly.total_degree() > 1 or not all(c.is_Rational for c in poly.coeffs()):
            return ProvingSet("threshold", (), (), "a robust region that is not a polyhedron with rational data")
        a = poly.coeff_monomial(x)
        contained = contained and a > 0 and not e.free_symbols - {x}
        if contained:
            bounds.append(-_fraction(poly.coeff_monomial(1)) / _fraction(a))
    least = max(bounds) if contained and bounds else None
    everywhere = Interval(None, None, False, False)
    if not contained or least is None:
        pieces = [(everywhere, current(spec, "threshold"), contained)]
    else:
        pieces = [
            (Interval(None, least, False, False), least - 1, False),
            (Interval(least, least, True, True), least, True),
            (Interval(least, None, False, False), least + 1, True),
        ]
    return _judge(
        "threshold", [Decided(i, p, verdict, trial(spec, "threshold", p, backend, timeout)) for i, p, verdict in pieces]
    )


def _fraction(q: sympy.Rational) -> Fraction:
    return Fraction(int(q.p), int(q.q))
