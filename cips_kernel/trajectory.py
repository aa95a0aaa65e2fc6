"""A spec's own trajectory C(s): is it within the drift bound, and when does it leave A.

A linear C has ||C'|| <= L exactly when its velocity's norm is at most the bound's slope; a
1-D envelope max_j (a_j s + b_j sqrt(s)) is within w when each term is below a term of w (a
refutation is an exact witness at a square s). Its exits from the halfspaces of A are exact
roots; an exit from a non-linear constraint is not decided.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction

from . import modulus
from .decision import Decision, Derived
from .modulus import smallest
from .reader import Spec
from .shapes import linear, norm_value


def decide(spec: Spec, drift: list[modulus.Form], out: Derived) -> None:
    if not spec.has_trajectory:
        return
    if len(set(drift)) != 1:
        return _untraced(out, "a trajectory under several drifts")
    if spec.trajectory_forms is not None:
        _envelope(spec, spec.trajectory_forms, drift[0], out)
        return
    lines = [line for p in spec.trajectory or () if (line := linear(p, 1)) is not None]
    if spec.trajectory is None or len(lines) < len(spec.trajectory):
        return _untraced(out, "the trajectory is not linear in s nor a modulus in s")
    velocity, start = [a[0] for a, _ in lines], [c for _, c in lines]
    size, squared = norm_value(velocity, spec)
    slope = max(a for a, _ in drift[0])  # ||v|| h <= w(h) for every h >= 0 iff ||v|| <= max_i A_i
    bound = slope**2 if squared else slope
    out.decisions["drift.trajectory"] = (
        Decision("proved", "||C'|| <= L (C is linear)") if size <= bound else Decision("refuted", "||C'|| > L (C is linear)")
    )

    def exit_time(a: list[Fraction], const: Fraction) -> Fraction | None:  # a.C(s) + const = 0, falling
        slope = sum(p * q for p, q in zip(a, velocity))
        return -(sum(p * q for p, q in zip(a, start)) + const) / slope if slope < 0 else None

    _exits(spec, out, exit_time, "the first root of a linear function")


def _untraced(out: Derived, why: str) -> None:
    out.decisions["drift.trajectory"] = out.decisions["horizon.trajectory"] = Decision(None, why)


def _exits(spec: Spec, out: Derived, exit_time: Callable[[list[Fraction], Fraction], modulus.Value | None], how: str) -> None:
    """horizon.trajectory: the first exit of C through a halfspace a.x + const >= 0 (`exit_time`,
    None where C never crosses it); an exit from a non-linear constraint is not decided."""
    exits: list[modulus.Value] = []
    for c in spec.constraints:
        lin = linear(c.g, len(spec.coordinates))
        if lin is None:
            out.decisions["horizon.trajectory"] = Decision(None, "a trajectory's exit from a non-linear constraint")
            return
        t = exit_time(*lin)
        exits += [] if t is None else [t]
    if exits:
        out.quantities["trajectory_exit"] = smallest(exits)
    out.decisions["horizon.trajectory"] = Decision("proved", how)


WITNESS_TIMES = tuple(Fraction(1, 10**k) ** 2 for k in range(4)) + (Fraction(100), Fraction(10**4))


def _envelope(spec: Spec, forms: tuple[modulus.Form, ...], w: modulus.Form, out: Derived) -> None:
    """A 1-D trajectory C(s) = max_j (a_j s + b_j sqrt(s)) from the reset 0 (the worst-case envelope).

    Each term is non-decreasing and subadditive, so |C(s2) - C(s1)| <= C(s2 - s1); when each term
    is below a term of w coefficient by coefficient, that is <= w(s2 - s1) (Def 3.1(4), E3). A
    refutation is an exact witness C(s) - C(0) > w(s) at a square s (sqrt(s) rational). The
    exit from a 1-D halfspace x <= b is sup{s : C(s) <= b}, by `modulus.inverse`.
    """
    if len(forms) != 1 or spec.reset != (Fraction(0),):
        return _untraced(out, "a non-linear trajectory above 1-D or away from 0")
    [c] = forms
    if all(any(a <= big_a and b <= big_b for big_a, big_b in w) for a, b in c):
        out.decisions["drift.trajectory"] = Decision(
            "proved", "each term of C is below a term of w: |C(s2) - C(s1)| <= C(s2 - s1) <= w(s2 - s1)"
        )
    else:
        at = next((t for t in WITNESS_TIMES if modulus.value(c, t) > modulus.value(w, t)), None)
        out.decisions["drift.trajectory"] = (
            Decision(None, "no exact witness of C(s) - C(0) > w(s) found")
            if at is None
            else Decision("refuted", f"|C({at}) - C(0)| = {modulus.value(c, at)} > w({at}) = {modulus.value(w, at)}")
        )
    _exits(
        spec,
        out,
        lambda a, const: modulus.inverse(c, -const / a[0]) if a[0] < 0 else None,
        "the first s with C(s) on a constraint's bound: the least root of a_j t^2 + b_j t = bound, t = sqrt(s)",
    )
