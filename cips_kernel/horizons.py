"""The horizons from the reset (Def 3.4, Thm 4.1, Thm 4.5(1), Thm 4.8; correction E1, E8, E9, E10).

tau* = min_k w_k^-1(d_k) with d_k the exact distance from the reset to the complement of A_k
(or a bracket [lo, hi] from checked evidence: a ball certificate below, an exit above); tau_dt
the first sample k dt whose drift w(k dt) passes the distance to the complement of the robust
share; the trigger tau* - L_reg (on completion) or floor(tau*/dt) dt - L_reg (next sample), the
trigger sample on the grid below it, and when a request takes effect. Every time is derived
from exact numbers (Fraction or `Surd`) and compared exactly.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

from . import brackets, line, modulus
from .brackets import Evidence
from .decision import Decision, Derived
from .modulus import N, biggest, smallest
from .poly import Poly, Unsupported, evaluate
from .reader import Constraint, Spec
from .rules import Share
from .shapes import dual, exactly, linear
from .surd import Surd, compare


def effective_latency(spec: Spec) -> Fraction:
    return math.ceil(spec.latency / spec.dt) * spec.dt if spec.next_sample else spec.latency


def takes_effect(t: Fraction, spec: Spec) -> Fraction:
    """When a request at t takes effect (correction E1): on completion, or at the next sample."""
    return math.ceil((t + spec.latency) / spec.dt) * spec.dt if spec.next_sample else t + spec.latency


def request(tau: N, spec: Spec) -> tuple[N, Fraction]:
    """The trigger from tau*: tau* - L_reg on completion, floor(tau*/dt) dt - L_reg on the next
    sample (Thm 4.8, E1), and the trigger sample on the grid below it."""
    base = math.floor(tau / spec.dt) * spec.dt if spec.next_sample else tau
    trigger = base - spec.latency
    return trigger, math.floor(trigger / spec.dt) * spec.dt


@dataclass(frozen=True, slots=True)
class Span:
    """Distances from the resets to the outside of A_k (lo <= d_k <= hi) and of its share (rlo, rhi)."""

    lo: Fraction | Surd | None
    hi: Fraction | Surd | None
    rlo: Fraction | Surd | None
    rhi: Fraction | Surd | None


def _face(p: Poly, spec: Spec) -> Fraction | Surd | None:
    """The exact distance from the reset point to {p < 0} for a linear p (Hoelder), else None."""
    lin = linear(p, len(spec.coordinates))
    x0 = spec.reset
    size = None if lin is None or x0 is None else dual(lin[0], spec)
    return None if not size or x0 is None else exactly(lambda: evaluate(p, x0) / size)


def _span(c: Constraint, s: Share | None, spec: Spec, evidence: Evidence) -> Span:
    """Exact where the share's rule gives the distance; else a bracket from the evidence."""
    if s is not None and s.distance is not None:
        return Span(s.distance, s.distance, s.robust_distance, s.robust_distance)
    lo, hi = _below(c.g, spec, evidence), brackets.upper((c.g,), evidence)
    if s is None:
        return Span(lo, hi, None, None)
    ends = [_face(p, spec) if _face(p, spec) is not None else _below(p, spec, evidence) for p in s.polys]
    known = [e for e in ends if e is not None]
    return Span(lo, hi, None if len(known) < len(ends) else smallest(known), brackets.upper(s.polys, evidence))


def _below(p: Poly, spec: Spec, evidence: Evidence) -> Fraction | Surd | None:
    """The larger lower end of the distance from the reset to {p < 0}: a ball certificate's
    radius, or on the line the kernel's own (`line.lower`, Sturm; a lower end in R is one in a
    domain too, whose reachable points are fewer), in the spec's norm."""
    ends = [brackets.lower(p, evidence)]
    if len(spec.coordinates) == 1 and spec.reset is not None:
        d = line.lower(p, spec.reset[0])
        ends.append(None if d is None else brackets.norm((d,), spec))
    found = [e for e in ends if e is not None]
    return biggest(found) if found else None


def _time(w: modulus.Form, d: Fraction | Surd | None) -> Fraction | Surd | None:
    """sup{s : w(s) <= d} exactly (None: unknown d, d < 0, or not one radicand)."""
    if d is None or compare(d, 0) < 0:
        return None
    try:
        return modulus.inverse(w, d)
    except (Unsupported, TypeError):
        return None


def decide(
    spec: Spec,
    constraints: list[Constraint],
    shares: list[Share | None],
    drift: list[modulus.Form],
    out: Derived,
    evidence: Evidence,
    claimed_tau: Fraction | Surd | None,
) -> None:
    """tau* in [min_k w_k^-1(lo_k), min_k w_k^-1(hi_k)] (Def 3.4, Thm 4.5(1), E8, E9): exact when the
    ends meet; tau_dt the first sample past the lower ends of the shares, proved when the binding
    share's exit is reached there (Thm 4.1); the trigger lands by the lower end of tau* and the next
    sample's request after its upper end (Thm 4.8, E1, E10)."""
    no: Callable[[str], Decision] = lambda why: Decision(None, why)  # noqa: E731
    spans = [_span(c, s, spec, evidence) for c, s in zip(constraints, shares)]
    lows = [_time(w, sp.lo) for sp, w in zip(spans, drift)]
    highs = [_time(w, sp.hi) for sp, w in zip(spans, drift)]
    known = [t for t in lows if t is not None]
    if (spec.reset is None and not spec.reset_set) or len(known) < len(lows) or all(h is None for h in highs) or not spans:
        for oid in (
            "horizon.continuous",
            "horizon.sampled",
            "regeneration.latency",
            "horizon.trigger",
            "composition.binding",
            "claims.trigger_time",
        ):
            out.decisions.setdefault(
                oid,
                no(
                    "no exact distance from the reset to a constraint's complement and no "
                    "checked evidence (a ball certificate below, an exit above) for it"
                ),
            )
        return
    if any(sp.hi is not None and compare(sp.hi, 0) <= 0 for sp in spans):
        for oid in ("horizon.continuous", "horizon.sampled", "regeneration.latency", "horizon.trigger"):
            out.decisions[oid] = no(
                "not applicable: a reset is not in the interior of A (at most 0 from a "
                "constraint's complement), so there is no horizon to derive"
            )
        return
    lo, hi = smallest(known), smallest([h for h in highs if h is not None])
    binding = next(k for k, t in enumerate(known) if t == lo)
    exact = compare(lo, hi) == 0
    tau: Fraction | Surd | None
    if highs[binding] is not None and all(j == binding or compare(highs[binding], t) < 0 or exact for j, t in enumerate(known)):
        out.binding = constraints[binding].text
    if exact:
        out.quantities["tau_star"] = tau = lo
        out.decisions["horizon.continuous"] = Decision("proved", f"tau* = min_k d_k / L_k = {tau}")
    else:
        out.brackets["tau_star"] = (lo, hi)
        out.decisions["horizon.continuous"] = Decision(
            "proved", f"tau* in [{lo}, {hi}]: a ball certificate below, an exit above, checked exactly"
        )
        inside = claimed_tau is not None and compare(lo, claimed_tau) <= 0 and compare(claimed_tau, hi) <= 0
        tau = claimed_tau if inside else None
    if spec.several_drifts and out.binding is not None:
        out.decisions["composition.binding"] = Decision("proved", f"binding: {out.binding}")
    if spec.reset_set and all(sp.rlo is not None and compare(sp.rlo, 0) > 0 for sp in spans):
        out.decisions["regeneration.axiom"] = Decision(
            "proved", "every reset of the set has a ball of positive radius inside every share (the ball certificates)"
        )
    _sampled(spec, spans, drift, out)
    if tau is None:
        out.decisions["horizon.trigger"] = no("the certificate's tau* is not in the certified bracket")
        return
    trigger, sample = request(tau, spec)
    out.quantities["trigger_time"], out.quantities["trigger_sample"] = trigger, sample
    # built from a tau in [lo, hi], the request at `sample` takes effect by tau <= hi and the next
    # sample's after tau >= lo: never refuted; proved when those hold of lo and hi themselves
    first, second = takes_effect(sample, spec), takes_effect(sample + spec.dt, spec)
    verdict = "proved" if compare(first, lo) <= 0 and compare(second, hi) > 0 else None
    out.decisions["horizon.trigger"] = Decision(
        verdict, f"a request at {sample} takes effect at {first}, the next sample's at {second}; tau* in [{lo}, {hi}]"
    )
    if spec.claimed_trigger is not None:
        at = takes_effect(spec.claimed_trigger, spec)
        verdict = "proved" if compare(at, lo) <= 0 else "refuted" if compare(at, hi) > 0 else None
        out.decisions["claims.trigger_time"] = Decision(
            verdict, f"a request at {spec.claimed_trigger} takes effect at {at}; tau* in [{lo}, {hi}]"
        )


def _sampled(spec: Spec, spans: list[Span], drift: list[modulus.Form], out: Derived) -> None:
    """tau_dt: the first sample k dt with w(k dt) past the share's lower end (inside before it, by the
    evidence), proved when w(k dt) reaches its upper end (an exit at that sample)."""
    bounds = [_time(w, sp.rlo) for sp, w in zip(spans, drift)]
    if spec.reset_set and any(sp.rlo is not None and compare(sp.rlo, 0) <= 0 for sp in spans):
        for oid in ("horizon.sampled", "regeneration.latency"):  # as check: unknown, no tau_dt stated
            out.decisions[oid] = Decision(None, "a reset of the set is outside the robust region (regeneration.axiom)")
        return
    if any(sp.rlo is None for sp in spans):  # (a drift of 0 has no tau* either: `decide` stopped before)
        for oid in ("horizon.sampled", "regeneration.latency"):
            out.decisions[oid] = Decision(None, "no lower end of the distance from the reset to a share")
        return
    samples = [
        modulus.first_sample(w, spec.dt, sp.rlo, None if b is None else math.floor(b / spec.dt) + 1)
        for sp, w, b in zip(spans, drift, bounds)
        if sp.rlo is not None  # every one (checked above)
    ]
    k = min(samples)
    binding = samples.index(k)
    tau_dt = k * spec.dt
    rhi = spans[binding].rhi
    out.quantities["tau_dt"] = tau_dt
    if tau_dt == 0:  # the sample at the reset instant requests: refuted, as check refutes it, by a
        # drift within r_k of the reset that leaves A_k (d_k < r_k); a share alone refutes nothing
        near = [k for k, (sp, r) in enumerate(zip(spans, out.radii)) if sp.hi is not None and compare(sp.hi, r) < 0]
        out.decisions["horizon.sampled"] = (
            Decision("refuted", f"tau_dt = 0: constraint {near[0]} fails within r of the reset")
            if near
            else Decision(None, "tau_dt = 0 from a share, with no exit from A within r of the reset")
        )
    elif rhi is None or compare(modulus.value(drift[binding], tau_dt), rhi) < 0:
        out.decisions["horizon.sampled"] = Decision(None, f"no exit from share {binding} within w({tau_dt})")
    else:
        out.decisions["horizon.sampled"] = Decision("proved", f"tau_dt = {tau_dt}")
    latency = effective_latency(spec)
    out.decisions["regeneration.latency"] = (
        Decision("proved", f"L_reg = {latency} <= tau_dt = {tau_dt}")
        if latency <= tau_dt
        else Decision("refuted", f"L_reg = {latency} > tau_dt = {tau_dt}")
    )
