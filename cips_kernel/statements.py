"""The kernel builds every obligation's statement from the spec, and decides it exactly.

From the kernel's own reading of the spec (`reader`) and nothing a certificate says:

- r_k = L_k (dt + L_eff), L_eff = L_reg when a regeneration takes effect on completion and
  ceil(L_reg / dt) dt when it takes effect on the next sample (correction E1; Def 3.2);
- each constraint's share of the robust region A (-) r by an exact rule whose soundness is a
  closed argument (Def 3.2, E7): a halfspace a.x + c >= 0 moves by r ||a||_* (Hoelder's
  inequality, the dual norm with exact coefficients); a ball or ball complement of the
  space's own euclidean norm has radius rho - r or rho + r (triangle inequality); a euclidean
  ball under the max or sum norm keeps every vertex of the polyhedral r-ball inside (a finite
  check: the ball is convex). A constraint without a rule gets the region of an SOS
  certificate the certificate supplies (evidence), accepted only when its claim is about this
  very constraint, this norm and a radius >= r_k, and `sos.failure` finds it exact;
- tau* = min_k d_k / L_k with d_k the exact distance from the reset to the complement of the
  constraint (Def 3.4, Thm 4.5(1), E8, E9), tau_dt = the first sample k dt with L k dt beyond
  the distance to the complement of the robust share, the trigger tau* - L_reg (on
  completion) or floor(tau*/dt) dt - L_reg (next sample), the trigger sample on the grid
  below it, and when a request takes effect (Thm 4.8, E1, E10).

A `Decision` is proved, refuted, or None: the kernel has no rule for this statement and says
why (never a guess). A drift bound is read as a modulus max_i (A_i h + B_i sqrt(h)) (`modulus`:
Lipschitz, square-root, their max and sum); any other leaves the statements that use it undecided.
A reset set's worst reset comes from `resets` (its vertices, or a ball of the norm).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from fractions import Fraction
from typing import Any

from . import claims as claimed, envelopes, horizons, modulus, resets, sos, trajectory
from .brackets import Evidence
from .decision import Decision, Derived
from .horizons import effective_latency
from .poly import Poly, evaluate, identity, multiple
from .reader import Spec
from .rules import infeasible, share
from .shapes import SOS, ball, matrix, norm_value, pivots, slab
from .surd import Surd


def anchor(spec: Spec) -> tuple[Fraction, ...] | None:
    """A point the kernel starts from: the reset, or for a reset set the centre of one of its
    balls (euclidean or of W) when that centre is in the set (checked exactly), or a polytope's mean vertex (inside
    it: the polytope is convex)."""
    if spec.reset is not None or not spec.reset_set:
        return spec.reset
    n = len(spec.coordinates)
    for p, w in itertools.product(spec.reset_set, (identity(n), matrix(spec))):
        shape = ball(p, n, w)
        if shape is not None and shape[0] and all(evaluate(q, tuple(shape[1])) >= 0 for q in spec.reset_set):
            return tuple(shape[1])
    points = resets.corners(spec)
    return None if points is None else tuple(sum(v, Fraction(0)) / len(points) for v in zip(*points))


def same_region(a: list[Poly], b: list[Poly]) -> bool:
    return all(any(multiple(p, q) for q in b) for p in a) and all(any(multiple(q, p) for p in a) for q in b)


NO_EVIDENCE = Evidence()  # a certificate without balls or exits (immutable: one serves every call)


def _modulus(drift: list[modulus.Form]) -> Decision:
    """drift.modulus: each w a max of A h + B sqrt(h) terms with A, B >= 0."""
    return (
        Decision("proved", "w(h) = max_i (A_i h + B_i sqrt(h)) with A_i, B_i >= 0 is non-decreasing, subadditive, 0 at 0")
        if all(a >= 0 and b >= 0 for w in drift for a, b in w)
        else Decision("refuted", "a negative Lipschitz bound")
    )


def derive(
    spec: Spec,
    claims: dict[int, sos.Embedded],
    escape: dict[str, Fraction] | None = None,
    evidence: Evidence = NO_EVIDENCE,
    claimed_tau: Fraction | Surd | None = None,
    stated: dict[str, Any] | None = None,
) -> Derived:
    """Every statement the kernel can build for this spec, decided; None where it cannot.

    `claims` are the certificate's SOS certificates, `escape` its counterexample of the axiom
    (drift values by SMT name), `evidence` its balls and exits around the resets (`brackets`):
    evidence, each checked before it is used. `claimed_tau` is the certificate's tau*, used for
    the trigger only when tau* is a bracket and it lies inside (Thm 4.8 from tau*'s value).
    `stated` holds a noisy spec's stated rho, tau* and tau_dt, each held to `envelopes.point`."""
    out = Derived()
    no: Callable[[str], Decision] = lambda why: Decision(None, why)  # noqa: E731
    if spec.noise is not None:  # a chance-constrained spec: its horizons and regions are probabilities
        out.decisions.update(_wellformed(spec))
        out.decisions["drift.modulus"] = _modulus([spec.drift])  # type: ignore[list-item]  # None: a noisy spec's drift not read (a TypeError here, as before)
        envelopes.decide(spec, stated or {}, out)
        return out
    drifts = [c.drift if c.own else spec.drift for c in spec.constraints]  # an own drift not read: None, never the spec's
    if any(w is None for w in drifts):
        for oid in (
            "erosion.soundness",
            "erosion.sos",
            "sampling.latency_safety",
            "erosion.interior",
            "horizon.continuous",
            "horizon.sampled",
            "regeneration.latency",
            "horizon.trigger",
            "drift.modulus",
            "drift.trajectory",
            "horizon.trajectory",
            "claims.robust_region",
            "claims.trigger_time",
            "composition.binding",
            "regeneration.axiom",
        ):
            out.decisions[oid] = no(
                "the drift is not a max or sum of L*h and sigma*sqrt(h) terms with "
                "non-negative coefficients (the moduli the kernel reads)"
            )
        out.decisions.update(_wellformed(spec))
        return out
    drift = [w for w in drifts if w is not None]  # every one
    latency = effective_latency(spec)
    out.radii = [modulus.value(w, spec.dt + latency) for w in drift]
    shares = [share(k, c, r, spec, claims) for k, (c, r) in enumerate(zip(spec.constraints, out.radii))]
    shares = resets.worst(shares, lambda k, at: share(k, spec.constraints[k], out.radii[k], at, claims), spec)
    out.unshared = [k for k, s in enumerate(shares) if s is None]
    out.never = [k for k, s in enumerate(shares) if s is not None and s.never]
    for s in shares:
        if s is not None:
            out.region += [(p, s.rule) for p in s.polys]
    out.decisions.update(_wellformed(spec))
    out.decisions["drift.modulus"] = _modulus(drift)
    exact_rule = [k for k, s in enumerate(shares) if s is not None and s.rule != SOS]
    sos_rule = [k for k, s in enumerate(shares) if s is not None and s.rule == SOS]
    if out.unshared:
        missing = ", ".join(f"admissible[{k}]" for k in out.unshared)
        for oid in (
            "sampling.latency_safety",
            "erosion.interior",
            "regeneration.axiom",
            "horizon.sampled",
            "regeneration.latency",
            "horizon.trigger",
            "claims.robust_region",
        ):
            out.decisions[oid] = no(f"no exact erosion rule or verified SOS certificate for {missing}")
    else:
        out.decisions["sampling.latency_safety"] = Decision("proved", "each share lies in A_k (-) r_k (its rule)")
        point = _search(spec, lambda x: all(evaluate(p, x) > 0 for p, _ in out.region), at_start=True)
        empty = None if point else infeasible([p for p, _ in out.region], len(spec.coordinates), strict=True)
        out.decisions["erosion.interior"] = (
            Decision("proved", f"{_show(point)} is strictly inside every share")
            if point
            else Decision(
                "refuted",
                f"the shares have no interior point: the combination {_show(tuple(empty))} of them is a constant <= 0 (Gordan)",
            )
            if empty and not sos_rule
            else no("no interior point found")
        )
        if spec.reset:
            out.decisions["regeneration.axiom"] = _axiom(spec, spec.reset, out, escape or {})
        elif (bad := resets.outside(spec, out.region)) is not None:
            out.decisions["regeneration.axiom"] = Decision(
                "refuted",
                f"the reset {_show(bad)} of the set is not in the interior of an exact share",
            )
    if exact_rule:
        out.decisions["erosion.soundness"] = Decision(
            "proved", "by the exact rules: " + ", ".join(sorted({s.rule for s in shares if s is not None and s.rule != SOS}))
        )
    if sos_rule:
        out.decisions["erosion.sos"] = Decision("proved", "the SOS certificates are exact and about these constraints")
    live = [k for k, s in enumerate(shares) if s is None or not s.never]  # a face never violated has no horizon
    horizons.decide(
        spec, [spec.constraints[k] for k in live], [shares[k] for k in live], [drift[k] for k in live], out, evidence, claimed_tau
    )
    trajectory.decide(spec, drift, out)
    claimed.decide(spec, shares, drift, out)
    return out


def _axiom(spec: Spec, reset: tuple[Fraction, ...], out: Derived, escape: dict[str, Fraction]) -> Decision:
    """Axiom 1 at the reset (E6). An exact share is A_k (-) r_k itself, so a reset outside it is
    refuted; an SOS share only under-approximates it, so there a refutation needs a drift u with
    ||u|| <= r_k and g_k(reset + u) < 0, checked exactly (the certificate's counterexample)."""
    outside = [(p, rule) for p, rule in out.region if evaluate(p, reset) <= 0]
    if not outside:
        return Decision("proved", "every share is positive at the reset")
    exact = [rule for _, rule in outside if rule != SOS]
    if exact:
        return Decision("refuted", f"the reset is not in the interior of a share ({exact[0]}), which is A_k (-) r_k")
    given = [escape.get(f"u_{c}", escape.get(f"u!{c}")) for c in spec.coordinates]
    u = [v for v in given if v is not None]
    if len(u) == len(given):
        size, squared = norm_value(u, spec)
        moved = tuple(x + d for x, d in zip(reset, u))
        for c, r in zip(spec.constraints, out.radii):
            if size <= (r * r if squared else r) and evaluate(c.g, moved) < 0:
                return Decision(
                    "refuted", f"the drift u = ({', '.join(map(str, u))}), ||u|| <= r = {r}, takes the reset outside {c.text!r}"
                )
    return Decision(
        None,
        "the reset is outside an SOS inner set, an under-approximation of A (-) r, which refutes "
        "nothing (E6), and no drift out of A is given that the kernel can check",
    )


def _wellformed(spec: Spec) -> dict[str, Decision]:
    out = {}
    d = pivots(spec.weights) if spec.norm == "weighted" and spec.weights is not None else None
    if spec.norm == "weighted" and matrix(spec) is None:
        out["wellformed.space"] = Decision(
            "refuted",
            "W is not a symmetric n x n matrix"
            if d is None
            else f"W is not positive definite: pivot {len(d)} of W = L D L^T is {d[-1]}",
        )
    elif not spec.domain:
        out["wellformed.space"] = Decision("proved", f"a norm on all of R^n{_definite(d)}")
    else:
        point = _search(spec, lambda x: all(evaluate(d, x) > 0 for d in spec.domain))
        out["wellformed.space"] = (
            Decision("proved", f"the domain has the interior point {_show(point)}{_definite(d)}")
            if point
            else Decision(None, "no interior point of the domain found")
        )
    start = anchor(spec)
    if start and all(evaluate(c.g, start) >= 0 for c in spec.constraints):
        outside = _search(
            spec, lambda x: any(evaluate(c.g, x) < 0 for c in spec.constraints) and all(evaluate(d, x) >= 0 for d in spec.domain)
        )
        out["wellformed.region"] = (
            Decision("proved", f"the reset is in A; {_show(outside)} is not")
            if outside
            else Decision(None, "no point outside A found")
        )
    else:
        empty = infeasible([c.g for c in spec.constraints], len(spec.coordinates), strict=False)
        out["wellformed.region"] = (
            Decision(
                "refuted", f"A is empty: the combination {_show(tuple(empty))} of its constraints is a negative constant (Farkas)"
            )
            if empty
            else Decision(None, "the reset is not a point of A")
        )
    return out


def _show(point: tuple[Fraction, ...]) -> str:
    return f"({', '.join(map(str, point))})"


def _definite(d: list[Fraction] | None) -> str:
    return "" if d is None else f"; W is symmetric with the positive pivots {', '.join(map(str, d))} (Sylvester)"


def _search(spec: Spec, wanted: Callable[[tuple[Fraction, ...]], bool], at_start: bool = False) -> tuple[Fraction, ...] | None:
    """A witness point near the reset (`anchor`; the anchor itself first when `at_start`), along
    an axis, or the reset moved along a slab's normal onto its middle plane (a finite, exact
    search)."""
    start = anchor(spec)
    if start is None:
        return None
    if at_start and wanted(start):
        return start
    for c in spec.constraints:
        shape = slab(c.g, len(start))
        if shape is not None:
            a = shape.normal
            t = (shape.middle - sum(p * q for p, q in zip(a, start))) / sum(v * v for v in a)
            x = tuple(v + t * p for v, p in zip(start, a))
            if wanted(x):
                return x
    for size in (Fraction(1, 1000), Fraction(1), Fraction(1000), Fraction(10**6)):
        for i in range(len(start)):
            for sign in (1, -1):
                x = tuple(v + sign * size if j == i else v for j, v in enumerate(start))
                if wanted(x):
                    return x
    return None
