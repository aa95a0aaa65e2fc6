"""Distance brackets from the reset, from a certificate's evidence (Def 3.4 on the SOS path).

Where a constraint has no exact distance from the reset (an SOS constraint, a reset set), tau*
and tau_dt rest on two kinds of evidence, each checked here before it is used:

- a **ball**: an SOS certificate that `sos.failure` finds exact, whose claim is over the spec's
  coordinates and norm (and weights) and whose region holds every reset (it contains the
  spec's reset point, exactly; or each of its polynomials is a positive multiple of one of the
  spec's reset-set constraints). It proves B(x0, rho) inside {p >= 0} for every reset x0, so the
  distance from the resets to {p < 0} is at least its radius rho (the sum norm's claim is about
  the euclidean ball that contains the sum-norm ball: the same conclusion);
- an **exit**: an exact point x0 + u with x0 the spec's reset (or a point of the reset set,
  checked) and p(x0 + u) < 0, so that distance is at most ||u||. Its values are read from the
  query's structured `exit` field (exact strings), never from its reason text: a sat query
  without the field is no evidence. How they were found is no matter: the kernel evaluates
  them itself.

The polynomial p is never taken from a label: a ball is about its claim's constraint (matched
to the spec's g_k or to a share by a positive multiple), an exit about whatever the kernel finds
negative at its point.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from . import sos
from .modulus import smallest
from .poly import Poly, evaluate, identity, multiple
from .reader import Spec
from .surd import Surd


@dataclass(frozen=True, slots=True)
class Ball:
    poly: Poly  # B(x0, radius) lies in {poly >= 0} for every reset x0
    radius: Fraction


@dataclass(frozen=True, slots=True)
class Exit:
    point: tuple[Fraction, ...]  # x0 + u, x0 a reset
    size: Fraction | Surd  # ||u|| in the spec's norm


@dataclass(frozen=True, slots=True)
class Evidence:
    balls: tuple[Ball, ...] = ()
    exits: tuple[Exit, ...] = ()


def _about_resets(claim: sos.Embedded, spec: Spec) -> bool:
    if spec.reset is not None:
        return sos.holds_at(claim, spec.reset)
    return spec.reset_set is not None and all(any(multiple(r, s) for s in spec.reset_set) for r in claim.region)


def _ball(data: object, spec: Spec) -> Ball | None:
    try:
        claim = sos.read(data)
    except sos.ExactError:
        return None
    if (claim.coordinates != spec.coordinates or claim.norm != spec.norm or claim.weights != spec.weights
            or not _about_resets(claim, spec) or sos.failure(claim) is not None):
        return None
    return Ball(claim.constraint, claim.radius)


def _numbers(values: object, n: int) -> tuple[Fraction, ...] | None:
    """n exact numbers from strings ('3/5', '0.25'), else None."""
    try:
        found = tuple(Fraction(v) for v in values if isinstance(v, str)) if isinstance(values, list) else ()
    except (ValueError, ZeroDivisionError):
        return None
    return found if len(found) == n else None


def norm(v: tuple[Fraction, ...], spec: Spec) -> Fraction | Surd | None:
    """||v|| in the spec's norm, exactly (None: a weight matrix the kernel cannot use)."""
    if spec.norm == "max":
        return max(abs(x) for x in v)
    if spec.norm == "sum":
        return sum(abs(x) for x in v)
    w = spec.weights or identity(len(v))
    return Surd.sqrt(sum(w[i][j] * v[i] * v[j] for i in range(len(v)) for j in range(len(v)))).exact()


def _exit(query: dict, spec: Spec) -> Exit | None:
    """The exit a sat query records: its `exit` field {"u": [...], "from": [...] | null} (exact
    strings; "from" is the reset of the set it starts at, null for the spec's reset point)."""
    n = len(spec.coordinates)
    data = query.get("exit")
    if not isinstance(data, dict):
        return None
    u, start = _numbers(data.get("u"), n), data.get("from")
    if u is None:
        return None
    if spec.reset is not None:
        x0 = spec.reset if start is None else None
    else:
        x0 = _numbers(start, n) if spec.reset_set is not None else None
        if x0 is not None and not all(evaluate(p, x0) >= 0 for p in spec.reset_set):
            x0 = None  # not a reset: no evidence
    size = None if x0 is None else norm(u, spec)
    return None if size is None else Exit(tuple(a + b for a, b in zip(x0, u)), size)


def collect(certificate: dict, spec: Spec) -> Evidence:
    """Every ball and exit of the certificate that survives the kernel's own checks."""
    balls, exits = [], []
    for ob in certificate.get("obligations", []):
        if ob.get("id") == "erosion.sos":
            continue  # shares over the box, used by `statements.share`
        for q in ob.get("queries", []):
            if q.get("certificate") and q.get("status") == "unsat":
                ball = _ball(q["certificate"], spec)
                balls += [ball] if ball else []
            elif q.get("status") == "sat":
                found = _exit(q, spec)
                exits += [found] if found else []
    return Evidence(tuple(balls), tuple(exits))


def lower(p: Poly, evidence: Evidence) -> Fraction | None:
    """The largest certified radius around the resets inside {p >= 0}."""
    radii = [b.radius for b in evidence.balls if multiple(b.poly, p)]
    return max(radii) if radii else None


def upper(polys: tuple[Poly, ...], evidence: Evidence) -> Fraction | Surd | None:
    """The smallest ||u|| of an exit from the resets out of {p >= 0 for all p in polys}."""
    sizes = [e.size for e in evidence.exits if any(evaluate(p, e.point) < 0 for p in polys)]
    return smallest(sizes) if sizes else None
