"""A claimed robust region, held against the shares the kernel derived (`rules`).

A claim is proved when it lies inside every share and refuted with the point of the claim that
leaves one; in 1-D both are read off the intervals of halfspace shares.
"""

from __future__ import annotations

from fractions import Fraction

from .decision import Decision, Derived
from .expressions import constraint
from .poly import Unsupported, interval
from .reader import Spec
from .rules import Share
from .shapes import linear
from .surd import Surd


def decide(spec: Spec, shares: list[Share | None], drift: list[Fraction], out: Derived) -> None:
    """A claimed 1-D interval against each share's interval: decided only where every share is one
    halfspace (a ball's share is quadratic, and its interval is not read from its linear terms)."""
    if spec.claimed_region is None:
        return
    try:
        claimed = [constraint(text, spec.coordinates) for text in spec.claimed_region]
    except Unsupported as exc:
        out.decisions["claims.robust_region"] = Decision(None, f"the claimed region is not read: {exc}")
        return
    if len(spec.coordinates) != 1 or any(linear(g, 1) is None for g in claimed) or any(
            s is None or (not s.never and (len(s.polys) != 1 or linear(s.polys[0], 1) is None)) for s in shares):
        out.decisions["claims.robust_region"] = Decision(None, "a claimed region is decided in 1-D against halfspace "
                                                         "shares only")
        return
    lo, hi = interval(claimed, 0, 1)
    for s, c in zip(shares, spec.constraints):
        if s.never:
            continue
        slo, shi = interval(s.polys, 0, 1)
        low = slo is not None and (lo is None or lo < slo)
        if low or (shi is not None and (hi is None or hi > shi)):
            out.decisions["claims.robust_region"] = Decision(
                "refuted", f"{', '.join(spec.claimed_region)!s} is not inside A (-) r for {c.text!r}: "
                f"{spec.coordinates[0]} = {_end(lo, '-oo') if low else _end(hi, 'oo')} is claimed, the sound region is "
                f"[{_end(slo, '-oo')}, {_end(shi, 'oo')}]")
            return
    out.decisions["claims.robust_region"] = Decision("proved", "the claimed interval lies inside every share")


def _end(v: Fraction | Surd | None, infinite: str) -> str:
    return infinite if v is None else str(v)
