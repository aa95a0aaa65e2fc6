"""The chance statements of a spec with a brownian source (correction E4, pathwise), re-derived
with the kernel's rational tail bounds (`chance`) from the spec and the numbers a certificate states.

The class the kernel decides, as check does: a reset point; the deterministic part Lipschitz
(w(h) = L h, L = 0 without one); no domain, no weighted norm, no drift of an entry's own; A a
polyhedron (each face a 1-D process, `chance.Line`, joined by the union bound) or one ball of the
euclidean norm (Doob's chi-type tail, `chance.ball`). A reset on A's boundary or outside it is
left at once with probability 1: the class is refuted.

A chance quantity is a point of a grid of eight significant digits, where check's search stops.
The kernel does not repeat that search; it holds each stated point to three tests, and refuses
it when one fails: on the grid (a multiple of 10^(e - 7), e its decimal exponent); sound (the
bound's enclosure there is within the budget, its upper end); and tight (the upper end two
coarse steps 10^(e - 6) further exceeds the budget, so the point is the bound's limit to within
the grid: a lowered horizon or a widened radius is as false as a raised one).

    tau*   from the reset, budget risk (the open loop: one window of the life from the reset);
    rho    from R's boundary for one blind window B = dt + L_eff, budget risk/N, N = floor(T/dt) + 2
           the windows of a closed-loop life inside the operational window T;
    tau_dt (k + 1) dt for k dt sound and (k + 1) dt tight for leaving R from the reset;
    the trigger and its sample from tau* by the grid rules (`horizons.request`).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from . import chance
from .chance import Interval, Line, enclose
from .decision import Decision, Derived
from .horizons import effective_latency, request, takes_effect
from .claims import vertices
from .expressions import constraint
from .poly import Poly, evaluate, identity, interval
from .reader import Spec
from .shapes import ball, dual, linear, sphere
from .surd import Surd, compare

IDS = (
    "chance.class",
    "chance.robust_region",
    "chance.axiom",
    "chance.horizon",
    "chance.trigger",
    "chance.claims.robust_region",
    "chance.claims.trigger_time",
)


@dataclass(frozen=True, slots=True)
class Law:
    """The exit law: per face its line, exact value at the reset and dual norm (a ball: one
    tangent line, its margin R - |x0 - c| as the pair (R, |x0 - c|), dual 1, `dimension` n)."""

    lines: tuple[Line, ...]
    starts: tuple[tuple[Fraction | Surd, Fraction | Surd], ...]  # (value, subtracted): start = value - subtracted
    duals: tuple[Fraction | Surd, ...]
    texts: tuple[str, ...]
    dimension: int = 0  # n for a ball, 0 for a polyhedron
    centre: tuple[Fraction, ...] = ()

    def upper(self, levels: tuple[Interval, ...], t: Fraction) -> Fraction:
        if self.dimension:
            return chance.ball(self.lines[0].rate, self.lines[0].scale, levels[0], t, self.dimension)
        return chance.union(self.lines, levels, t).hi

    def margins(self, rho: Fraction) -> tuple[Interval, ...]:
        return tuple(enclose(v) - enclose(s) - enclose(d * rho) for (v, s), d in zip(self.starts, self.duals))

    def scenario(self, t: Fraction) -> Fraction:
        """The lower end of the largest one-face law: the adversary drifting straight at that face
        (or radially out of the ball) attains it, so above the risk it refutes."""
        return max(
            chance.passage(line.rate, line.scale, level, t).lo for line, level in zip(self.lines, self.margins(Fraction(0)))
        )


def law(spec: Spec) -> Law | str:
    """The spec's exit law, or why it is outside the class the kernel decides."""
    n, w = len(spec.coordinates), spec.drift
    why = (
        "a reset set"
        if spec.reset is None
        else "a domain"
        if spec.domain
        else "a weighted norm"
        if spec.norm == "weighted"
        else "a drift of an entry's own"
        if any(c.own for c in spec.constraints)
        else "a deterministic part that is not L*h"
        if w is None or len(w) != 1 or w[0][1] != 0
        else None
    )
    if why or spec.reset is None or w is None or spec.noise is None:  # why names the first two; noise: `decide`'s spec
        return f"{why} beside Brownian noise: no chance law is derived for it"
    rate, sigma, reset = w[0][0], spec.noise, spec.reset
    shape = ball(spec.constraints[0].g, n, identity(n)) if len(spec.constraints) == 1 else None
    if shape is not None and shape[0] and spec.norm == "euclidean":
        far = Surd.sqrt(sum(((p - c) ** 2 for p, c in zip(reset, shape[1])), Fraction(0))).exact()
        return Law(
            (Line(Interval.of(rate), Interval.of(sigma)),),
            ((Surd.sqrt(shape[2]).exact(), far),),
            (Fraction(1),),
            (spec.constraints[0].text,),
            n,
            tuple(shape[1]),
        )
    lines, starts, duals = [], [], []
    for c in spec.constraints:
        face = linear(c.g, n)
        size = None if face is None else dual(face[0], spec)  # not None: the norm is not weighted
        if face is None or size is None:
            return f"'{c.text}' is neither linear nor the one euclidean ball of A: no chance law is derived for it"
        lines.append(Line(enclose(size).scale(rate), chance.sqrt(Interval.of(sum(v * v for v in face[0]))).scale(sigma)))
        starts.append((sum((a * x for a, x in zip(face[0], reset)), Fraction(0)) + face[1], Fraction(0)))
        duals.append(size)
    return Law(tuple(lines), tuple(starts), tuple(duals), tuple(c.text for c in spec.constraints))


def _exponent(x: Fraction) -> int:
    """floor(log10 x), exactly."""
    e = len(str(x.numerator)) - len(str(x.denominator))
    while Fraction(10) ** e > x:
        e -= 1
    while Fraction(10) ** (e + 1) <= x:
        e += 1
    return e


def point(
    x: Fraction | Surd | None, name: str, upper: Callable[[Fraction], Fraction], budget: Fraction, grows: bool
) -> str | None:
    """Why the stated x is not check's grid point of the monotone bound `upper` at the budget
    (None: it is): off the grid, not sound, or not tight (module docstring)."""
    if not isinstance(x, Fraction) or x <= 0:
        return f"{name} = {x} is not a positive rational"
    e = _exponent(x)
    step = Fraction(10) ** (e - 6)
    if (x / (step / 10)).denominator != 1:
        return f"{name} = {x} is not on the grid of eight significant digits check's search stops at"
    if upper(x) > budget:
        return f"{name} = {x} is not sound: the bound there is above the budget {budget}"
    beyond = x + 2 * step if grows else x - 2 * step
    if beyond > 0 and upper(beyond) <= budget:
        return f"{name} = {x} is not tight: the bound proves {beyond} too (the grid's limit is further)"
    return None


def decide(spec: Spec, stated: dict[str, Any], out: Derived) -> None:
    """Every chance statement, from the spec and the stated rho, tau* and tau_dt (`point`)."""
    found, risk, window = law(spec), spec.risk, spec.window
    if isinstance(found, str) or risk is None or window is None:  # a noisy spec states both (`reader`)
        out.decisions.update({oid: Decision(None, found if isinstance(found, str) else "no risk or window") for oid in IDS})
        return
    outside = [t for (v, s), t in zip(found.starts, found.texts) if compare(v, s) <= 0]
    if outside:
        out.decisions["chance.class"] = Decision(
            "refuted", f"the reset is not inside '{outside[0]}': Brownian noise leaves A at once with probability 1"
        )
        return
    out.decisions["chance.class"] = Decision(
        "proved", "A is a ball of the euclidean norm" if found.dimension else "A is a polyhedron (the union bound over its faces)"
    )
    dt = spec.dt
    windows = math.floor(window / dt) + 2
    blind = dt + effective_latency(spec)
    rho, tau, tau_dt = stated.get("radius"), stated.get("tau_star"), stated.get("tau_dt")
    bad = point(
        rho, "rho", lambda r: found.upper(tuple(enclose(d).scale(r) for d in found.duals), blind), risk / windows, grows=False
    )
    if bad is not None:
        out.refused.append(("quantities.erosion_radii", bad))
    elif isinstance(rho, Fraction):  # always, when `point` finds nothing wrong with it
        out.radii = [rho] * len(spec.constraints)
        out.region = [(p, "chance") for p in _robust(spec, found, rho)]
        out.decisions["chance.robust_region"] = Decision(
            "proved", f"rho = {rho}: one blind window of {blind} from R's boundary risks at most risk/N = {risk}/{windows}"
        )
        inside = all(compare(v - d * rho, s) > 0 for (v, s), d in zip(found.starts, found.duals))
        out.decisions["chance.axiom"] = Decision(
            "proved" if inside else "refuted",
            "every margin at the reset exceeds rho |k|_*" if inside else "a margin at the reset is at most rho |k|_*",
        )
        if inside and tau_dt is not None:
            _sampled(found, found.margins(rho), tau_dt, spec, risk, out)
    if spec.claimed_region is not None:
        out.decisions["chance.claims.robust_region"] = _claimed(spec, found, blind, risk / windows)
    bad = point(tau, "tau*", lambda t: found.upper(found.margins(Fraction(0)), t), risk, grows=True)
    if bad is not None:
        out.refused.append(("quantities.tau_star", bad))
    if bad is not None or not isinstance(tau, Fraction):  # a rational, when `point` finds nothing wrong with it
        return
    out.quantities["tau_star"] = tau
    out.binding = min(zip(found.starts, found.duals, found.texts), key=functools.cmp_to_key(_nearer))[2]
    out.decisions["chance.horizon"] = Decision("proved", f"P(leave A by {tau}) <= risk {risk}")
    trigger, sample = request(tau, spec)
    out.quantities["trigger_time"], out.quantities["trigger_sample"] = trigger, sample
    out.decisions["chance.trigger"] = _lands(found, trigger if trigger >= 0 else Fraction(0), tau, spec, risk, trigger < 0)
    if spec.claimed_trigger is not None:
        out.decisions["chance.claims.trigger_time"] = _lands(found, spec.claimed_trigger, tau, spec, risk, False)


def _nearer(
    x: tuple[tuple[Fraction | Surd, Fraction | Surd], Fraction | Surd, str],
    y: tuple[tuple[Fraction | Surd, Fraction | Surd], Fraction | Surd, str],
) -> int:
    """The order of two faces by start / |k|_* (a polyhedron's starts subtract nothing): check
    names the least as binding."""
    return compare(x[0][0] * y[1], y[0][0] * x[1])


def _robust(spec: Spec, found: Law, rho: Fraction) -> list[Poly]:
    """R = A (-) rho: each face moved in by rho |k|_*, or the ball's radius less rho."""
    if found.dimension:
        radius = found.starts[0][0] - rho
        return (
            [sphere(list(found.centre), radius * radius, 1, identity(found.dimension))]
            if compare(radius, 0) > 0
            else [{(0,) * found.dimension: Fraction(-1)}]
        )
    n = len(spec.coordinates)
    return [{**c.g, (0,) * n: c.g.get((0,) * n, Fraction(0)) - rho * d} for c, d in zip(spec.constraints, found.duals)]  # type: ignore[dict-item]  # a surd |k|_*


def _sampled(
    found: Law, margins: tuple[Interval, ...], tau_dt: Fraction | Surd, spec: Spec, risk: Fraction, out: Derived
) -> None:
    """tau_dt = (k + 1) dt: leaving R from the reset by k dt is within the risk, and (k + 1) dt is
    tight (a grid step past it is not)."""
    k = tau_dt / spec.dt - 1 if isinstance(tau_dt, Fraction) else Fraction(1, 2)
    upper: Callable[[Fraction], Fraction] = lambda t: found.upper(margins, t)  # noqa: E731
    at = (k + 1) * spec.dt
    reach = at + 2 * Fraction(10) ** (_exponent(at) - 6)
    if k.denominator != 1 or k < 0 or (k > 0 and upper(k * spec.dt) > risk) or upper(reach) <= risk:
        out.refused.append(
            ("quantities.tau_dt", f"tau_dt = {tau_dt} is not the sample after the proved time to leave R from the reset")
        )
    else:
        out.quantities["tau_dt"] = tau_dt


def _lands(found: Law, at: Fraction, tau: Fraction, spec: Spec, risk: Fraction, late: bool) -> Decision:
    """A request at `at` is safe when it takes effect by tau*; refuted when even its effect comes
    after the worst case has left A with probability above the risk (lower end); else undecided."""
    effect = takes_effect(at, spec)
    if effect <= tau and not late:
        return Decision("proved", f"a request at {at} takes effect at {effect} <= tau* = {tau}")
    p = found.scenario(effect)
    return (
        Decision(
            "refuted",
            f"a request at {at} takes effect at {effect}, when the worst case has left A with probability >= {p} > risk",
        )
        if p > risk
        else Decision(
            None, f"the effect at {effect} lies past tau* = {tau}, but the probability there is not shown above the risk"
        )
    )


def _claimed(spec: Spec, found: Law, blind: Fraction, budget: Fraction) -> Decision:
    """A claimed polyhedral R: its least margin on each face (`_least`); a point of it on A's
    boundary or outside refutes (the noise leaves A at once from there), else proved when one
    blind window from those margins is within risk/N, and undecided when it is not shown."""
    n = len(spec.coordinates)
    claimed = [constraint(text, spec.coordinates) for text in spec.claimed_region or ()]
    if found.dimension or any(linear(g, n) is None for g in claimed):
        return Decision(None, "a claimed region is decided under noise for a polyhedral A and claim only")
    least = _least(spec, claimed)
    if isinstance(least, str):
        return Decision(None, least)
    for (margin, at), text in zip(least, found.texts):
        if margin <= 0:
            return Decision(
                "refuted",
                f"the claimed region holds ({', '.join(map(str, at))}), with margin {margin} "
                f"<= 0 on '{text}': the noise leaves A at once from there",
            )
    p = found.upper(tuple(Interval.of(m) for m, _ in least), blind)
    return Decision(
        "proved" if p <= budget else None,
        f"a blind window from the claimed region leaves A with P <= "
        f"{float(p):.6g}" + (" <= risk/N" if p <= budget else ", not shown <= risk/N"),
    )


def _least(spec: Spec, claimed: list[Poly]) -> list[tuple[Fraction, tuple[Fraction, ...]]] | str:
    """Each face's least value on the claim and a point of the claim attaining it (or, where the
    claim is unbounded toward the face, a point where the face is <= 0): the ends of a 1-D
    interval, the vertices of a bounded polytope (a linear function's least is at one)."""
    n = len(spec.coordinates)
    if n > 1:
        corners = vertices(claimed, n)
        if corners is None:
            return "the claimed region is not a bounded polytope: its least margins are not derived"
        return [min((evaluate(c.g, v), v) for v in corners) for c in spec.constraints]
    lo, hi = interval(claimed, 0, 1)
    if lo is not None and hi is not None and lo > hi:
        return "the claimed interval is empty"
    out: list[tuple[Fraction, tuple[Fraction, ...]]] = []
    for c in spec.constraints:
        a, b = c.g.get((1,), Fraction(0)), c.g.get((0,), Fraction(0))
        end, other = (lo, hi) if a > 0 else (hi, lo)
        if end is None:  # the claim reaches to infinity against this face: its boundary point, or the claim's end
            root = -b / a
            x = root if other is None else min(other, root) if a > 0 else max(other, root)
            out.append((a * x + b, (x,)))
        else:
            out.append((a * end + b, (end,)))
    return out
