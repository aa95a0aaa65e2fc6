"""Every verdict and quantity of one `check` run against the oracle's truth.

`disagreements` returns what differs, each tagged with a kind (`verdict:<id>`, `quantity:<name>`,
`witness:<id>`, `robust_region:sound|maximal`, `invalid`, `crash`). A verdict is only a
disagreement when it contradicts the truth: PROVED where the truth is false, REFUTED where it is
true (unknown is never a pass, and never a contradiction). A REFUTED escape (a claimed region or
the robust region leaving A) and a refuted trigger claim must carry a witness the oracle
re-checks exactly; the other refutations are exact comparisons the oracle makes itself.

`known_open` names the regression case (tests/oracle/cases) of a disagreement class the
checker is known to have and is being fixed; the property tests tolerate exactly those, and the
case's strict xfail flips when the fix lands (then drop the class here).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

import sympy

from . import exact
from .exact import Q, parse
from .semantics import Point, Truth, holds, within
from .specs import Half, OSpec, set_text
from .tool import ToolResult

ESCAPES = ("claims.robust_region", "sampling.latency_safety")


@dataclass(frozen=True, slots=True)
class Disagreement:
    kind: str
    detail: str

    def __str__(self) -> str:
        return f"{self.kind}: {self.detail}"


def expected_verdicts(t: Truth) -> dict[str, str | None]:
    """Obligation id -> the verdict the truth implies ("proved", "refuted"), None: no claim."""
    s = t.spec
    reaches_outside = any(not isinstance(e.set, Half) or t.escapable(e.set) for e in s.entries)
    out: dict[str, str | None] = {
        "wellformed.space": "proved",
        "wellformed.region": "proved" if reaches_outside else "refuted",
        "drift.modulus": "proved",
        "erosion.soundness": "proved",
        "erosion.interior": "proved" if t.axiom else None,
        "sampling.latency_safety": "proved",
        "regeneration.axiom": "proved" if t.axiom else "refuted",
        "horizon.continuous": "proved",
        "horizon.sampled": "refuted" if t.tau_dt == 0 else "proved",
        "regeneration.latency": "proved" if t.latency_fits else "refuted",
        "horizon.trigger": "proved",
        "composition.binding": "proved",
    }
    if s.claim_region is not None:
        sound = t.region_sound(s.claim_region)
        out["claims.robust_region"] = None if sound is None else ("proved" if sound else "refuted")
    if s.claim_trigger is not None:
        out["claims.trigger_time"] = "proved" if t.trigger_sound(s.claim_trigger) else "refuted"
    return out


def _same(a: sympy.Expr | None, b: sympy.Expr | None) -> bool:
    if a is None or b is None:
        return a is None and b is None
    return exact.eq(a, b)


def _witness_point(spec: OSpec, witness: dict[str, str]) -> tuple[Point, Point, sympy.Expr] | None:
    """(sample x, drift u, time delta) from a witness, read by position: the README does not fix
    how coordinates are spelled in it, only the order (coordinates, displacements, delta)."""
    n = spec.n
    if len(witness) != 2 * n + 1:
        return None
    values = [parse(v) for v in witness.values()]
    return tuple(values[:n]), tuple(values[n : 2 * n]), values[2 * n]


def _tool_region_holds(region: tuple[sympy.Expr, ...], coords: tuple[str, ...]):
    names = [sympy.Symbol(c, real=True) for c in coords]

    def holds_at(p: Point) -> bool:
        subs = dict(zip(names, p))
        return all(exact.sign(e.subs(subs)) >= 0 for e in region)

    return holds_at


def disagreements(spec: OSpec, t: Truth, tool: ToolResult) -> list[Disagreement]:
    if tool.crash is not None:
        return [Disagreement("crash", tool.crash)]
    if tool.invalid is not None:
        if t.feasible:
            return [Disagreement("invalid", f"refused a valid spec: {tool.invalid}")]
        return []
    out: list[Disagreement] = []
    if not t.feasible and "proved" in tool.verdicts.get("horizon.trigger", []):
        # accepted with the trigger left open is honest (an SOS bracket whose lower end only is
        # below the latency); a proved trigger for a latency that outlasts tau* is a lie
        out.append(Disagreement("invalid", "proved a trigger for a spec whose latency outlasts tau* (trigger time < 0)"))
    for ob_id, want in expected_verdicts(t).items():
        for got in tool.verdicts.get(ob_id, []):
            if want is not None and got in ("proved", "refuted") and got != want:
                out.append(Disagreement(f"verdict:{ob_id}", f"{got}, the truth is {want}: {tool.summaries[ob_id]}"))
    out += _witnesses(spec, t, tool)
    out += _quantities(spec, t, tool)
    if tool.region_error is not None:
        out.append(Disagreement("robust_region:unreadable", tool.region_error))
    if tool.robust_region is not None:
        out += _region(spec, t, tool.robust_region)
    return out


def _witnesses(spec: OSpec, t: Truth, tool: ToolResult) -> list[Disagreement]:
    out = []
    for ob_id in ESCAPES:
        for got, witness in zip(tool.verdicts.get(ob_id, []), tool.witnesses.get(ob_id, [])):
            if got != "refuted":
                continue
            found = _witness_point(spec, witness)
            if found is None:
                out.append(Disagreement(f"witness:{ob_id}", f"refuted without a full witness: {witness}"))
                continue
            if ob_id == "claims.robust_region":
                claim = spec.claim_region or ()
                inside = lambda p, claim=claim: all(holds(c, p) for c in claim)
            else:
                inside = _tool_region_holds(tool.robust_region or (), spec.coords)
            if not t.escapes(inside, *found):
                out.append(Disagreement(f"witness:{ob_id}", f"the witness {witness} does not re-check"))
    for got, witness in zip(tool.verdicts.get("claims.trigger_time", []), tool.witnesses.get("claims.trigger_time", [])):
        if got == "refuted" and not _trigger_witness(spec, t, witness):
            out.append(Disagreement("witness:claims.trigger_time", f"the witness {witness} does not re-check"))
    return out


def _trigger_witness(spec: OSpec, t: Truth, witness: dict[str, str]) -> bool:
    """A drift u from the reset, within w_i(e(T)) at the instant the request takes effect, to a
    point of D outside A_i."""
    if len(witness) != spec.n or spec.claim_trigger is None:
        return False
    u = tuple(parse(v) for v in witness.values())
    y = tuple(Q(a) + b for a, b in zip(spec.reset, u))
    lands = t.lands(Q(spec.claim_trigger))
    return t.in_domain(y) and any(within(spec.norm, u, t.rate(e) * lands) and not holds(e.set, y) for e in spec.entries)


BRACKET = re.compile(r"bracket \[([0-9./]+), ([0-9./]+)\]")


def _quantities(spec: OSpec, t: Truth, tool: ToolResult) -> list[Disagreement]:
    q = tool.quantities
    want = {
        "tau_star": t.tau_star,
        "tau_dt": t.tau_dt,
        "trigger_time": t.trigger_time,
        "trigger_sample": t.trigger_sample,
        "min_inter_request": t.min_inter_request,
    }
    out = []
    for key, value in want.items():
        if key == "min_inter_request" and value is None:
            continue
        if key not in q:
            if value is not None:
                out.append(Disagreement(f"quantity:{key}", f"not reported; the truth is {value}"))
            continue
        if not _same(q[key], value):
            out.append(Disagreement(f"quantity:{key}", f"{q[key]}, the truth is {value}"))
    for summary in tool.summaries.get("horizon.continuous", []):
        found = BRACKET.search(summary)
        if (
            found
            and t.tau_star is not None
            and not (exact.le(Fraction(found[1]), t.tau_star) and exact.le(t.tau_star, Fraction(found[2])))
        ):
            out.append(Disagreement("quantity:tau_star_bracket", f"[{found[1]}, {found[2]}] misses the truth {t.tau_star}"))
    if t.binding and tool.binding is not None:
        names = {set_text(spec.entries[i].set, spec.coords) for i in t.binding}
        if tool.binding not in names:
            out.append(Disagreement("quantity:binding", f"{tool.binding!r}, the truth is one of {sorted(names)}"))
    return out


# -- the robust region, compared point by point ------------------------------------------------


def _rays(spec: OSpec) -> list[tuple[float, ...]]:
    n = spec.n
    out = [tuple(float(s * (i == j)) for j in range(n)) for i in range(n) for s in (1, -1)]
    for e in spec.entries:
        if isinstance(e.set, Half):
            out.append(tuple(-float(a) for a in e.set.a))
        else:
            away = tuple(float(x - c) for x, c in zip(spec.reset, e.set.center))
            if any(away):
                out += [away, tuple(-v for v in away)]
    return [r for r in out if any(r)]


def _crossing(inside, start: tuple[float, ...], ray: tuple[float, ...]) -> float | None:
    """The float step along ray at which `inside` turns false (a hint only), None if it never does."""

    def at(lam: float) -> bool:
        return inside(tuple(s + lam * r for s, r in zip(start, ray)))

    hi = 1.0
    while at(hi):
        hi *= 2
        if hi > 1e4:
            return None
    lo = 0.0
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if at(mid) else (lo, mid)
    return (lo + hi) / 2


def _region(spec: OSpec, t: Truth, region: tuple[sympy.Expr, ...]) -> list[Disagreement]:
    """Points just inside and just outside the reported region's boundary, along rays from the
    reset, must be in (resp. out of) the oracle's RR; points outside D are not compared."""
    names = [sympy.Symbol(c, real=True) for c in spec.coords]
    funcs = [sympy.lambdify(names, e, "math") for e in region]

    def tool_float(p: tuple[float, ...]) -> bool:
        return all(f(*p) >= 0 for f in funcs)

    tool_exact = _tool_region_holds(region, spec.coords)
    x0 = tuple(Q(v) for v in spec.reset)
    out = []
    if tool_exact(x0) and t.in_domain(x0) and not t.in_robust(x0):
        out.append(Disagreement("robust_region:sound", f"the reset {x0} is in the reported region, not in A (-) r"))
    if not tool_float(tuple(float(v) for v in x0)):
        return out
    for ray in _rays(spec):
        lam = _crossing(tool_float, tuple(float(v) for v in x0), ray)
        if lam is None:
            continue
        for scale, kind in ((1 - 1e-9, "sound"), (1 + 1e-9, "maximal")):
            step = Fraction(lam * scale).limit_denominator(10**15)
            p = tuple(a + Q(step) * Q(Fraction(r).limit_denominator(10**6)) for a, r in zip(x0, ray))
            if not t.in_domain(p) or tool_exact(p) != (kind == "sound"):
                continue
            if t.in_robust(p) != (kind == "sound"):
                side = "inside" if kind == "sound" else "outside"
                out.append(Disagreement(f"robust_region:{kind}", f"{p} is {side} the reported region, not {side} A (-) r"))
    return out


KNOWN_OPEN: dict[str, str] = {
    # class -> why it is open (a regression case under tests/oracle/cases where there is one)
    "domain_corner_polyhedral": "no case yet: see _CORNER",
}
# In a 2-D domain under the max or sum norm, a face of A cut by the domain keeps the R^n erosion
# (flagged inexact by the checker: the corner rule is derived for quadratic norms only). That
# region is sound but smaller than A (-) r relative to the domain, so tau_dt and the time between
# requests can come out early. Only these quantities are tolerated; any verdict disagreement
# (a false refutation above all) still fails.
_CORNER = {"quantity:tau_dt", "quantity:min_inter_request", "robust_region:maximal"}


def known_open(spec: OSpec, d: Disagreement) -> str | None:
    """The known-open class a disagreement belongs to, or None if it is new."""
    if spec.domain and len(spec.coords) == 2 and spec.norm.kind in ("max", "sum") and d.kind in _CORNER:
        return "domain_corner_polyhedral"
    return None
