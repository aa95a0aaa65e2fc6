"""Distance brackets from the reset, from a certificate's evidence (Def 3.4 on the SOS path).

Where a constraint has no exact distance from the reset (an SOS constraint, a reset set), tau*
and tau_dt rest on two kinds of evidence, each checked here before it is used:

- a **ball**: an SOS certificate that `sos.failure` finds exact, whose claim is over the spec's
  coordinates and norm (and weights) and whose region holds every reset (it contains the
  spec's reset point, exactly; or each of its polynomials is a positive multiple of one of the
  spec's reset-set constraints). It proves B(x0, rho) inside {p >= 0} for every reset x0, so the
  distance from the resets to {p < 0} is at least its radius rho (the sum norm's claim is about
  the euclidean ball that contains the sum-norm ball: the same conclusion);
- a **held query**: an unsat query that states exactly "some u with u'Wu <= R^2 takes the reset
  point outside {p >= 0}" under a quadratic norm (`_held`: every conjunct is one atom, each
  about the reset's coordinates alone and true at the reset, the ball, or p(x0 + u) < 0, p one
  of the spec's constraints without an exact distance rule), so B(x0, R) lies in {p >= 0} once z3 and cvc5 both find it unsat
  again: the recheck re-solves each (`Evidence.queries`), and without both answers the
  certificate is not re-verified;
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

from typing import Any
from dataclasses import dataclass
from fractions import Fraction

from . import smtlib, sos
from .modulus import biggest, smallest
from .poly import Poly, compose, const, evaluate, identity, multiple, plus, var
from .reader import Spec
from .shapes import exact_shape, sphere
from .surd import Surd


@dataclass(frozen=True, slots=True)
class Ball:
    poly: Poly  # B(x0, radius) lies in {poly >= 0} for every reset x0
    radius: Fraction | Surd


@dataclass(frozen=True, slots=True)
class Exit:
    point: tuple[Fraction, ...]  # x0 + u, x0 a reset
    size: Fraction | Surd  # ||u|| in the spec's norm


@dataclass(frozen=True, slots=True)
class Evidence:
    balls: tuple[Ball, ...] = ()
    exits: tuple[Exit, ...] = ()
    queries: tuple[str, ...] = ()  # the held queries' texts, which must be re-solved unsat


def _about_resets(claim: sos.Embedded, spec: Spec) -> bool:
    if spec.reset is not None:
        return sos.holds_at(claim, spec.reset)
    return spec.reset_set is not None and all(any(multiple(r, s) for s in spec.reset_set) for r in claim.region)


def _ball(data: object, spec: Spec) -> Ball | None:
    try:
        claim = sos.read(data)
    except sos.ExactError:
        return None
    if (
        claim.coordinates != spec.coordinates
        or claim.norm != spec.norm
        or claim.weights != spec.weights
        or not _about_resets(claim, spec)
        or sos.failure(claim) is not None
    ):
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
        return sum((abs(x) for x in v), Fraction(0))
    w = spec.weights or identity(len(v))
    return Surd.sqrt(sum((w[i][j] * v[i] * v[j] for i in range(len(v)) for j in range(len(v))), Fraction(0))).exact()


def _exit(query: dict[str, Any], spec: Spec) -> Exit | None:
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
        if x0 is not None and spec.reset_set is not None and not all(evaluate(p, x0) >= 0 for p in spec.reset_set):
            x0 = None  # not a reset: no evidence
    size = None if x0 is None else norm(u, spec)
    return None if size is None or x0 is None else Exit(tuple(a + b for a, b in zip(x0, u)), size)


def _conjuncts(term: smtlib.Term) -> list[smtlib.Term]:
    return [t for arg in term[1:] for t in _conjuncts(arg)] if isinstance(term, tuple) and term[:1] == ("and",) else [term]


def _held(query: dict[str, Any], spec: Spec) -> Ball | None:
    """The ball an unsat query states (module docstring), or None when it states anything else."""
    try:
        script = smtlib.parse(query.get("smt2", ""))
    except smtlib.SmtError:
        return None
    n, names = len(spec.coordinates), script.constants
    us, cs = [f"u_{c}" for c in spec.coordinates], [f"c!{c}" for c in spec.coordinates]
    if spec.reset is None or spec.norm not in ("euclidean", "weighted") or not set(us) <= set(names) <= set(us + cs):
        return None
    index, nv = {name: i for i, name in enumerate(names)}, len(names)
    atoms = [sos.as_atoms(t, {}, index, nv) for a in script.assertions for t in _conjuncts(a)]
    base = [var(nv, index[c]) if c in index else const(nv, x) for c, x in zip(cs, spec.reset)]
    z = [plus(b, var(nv, index[u])) for b, u in zip(base, us)]
    at = tuple(spec.reset[cs.index(name)] if name in cs else Fraction(0) for name in names)
    w = spec.weights or identity(n)
    size = compose(sphere([Fraction(0)] * n, Fraction(0), 1, w), [var(nv, index[u]) for u in us], nv)  # -u'Wu
    radius, bad = None, None
    for found in atoms:
        if len(found) != 1:
            return None
        p, rel = found[0]
        if all(e == 0 or names[i] in cs for m in p for i, e in enumerate(m)):
            if not (evaluate(p, at) > 0 if rel == ">" else evaluate(p, at) >= 0):
                return None
        elif (
            rel == ">="
            and radius is None
            and multiple(plus(p, const(nv, p.get((0,) * nv, Fraction(0))), Fraction(-1)), size)
            and p.get((0,) * nv, Fraction(0)) > 0
        ):
            lam = next(p[m] / c for m, c in size.items())
            radius = Surd.sqrt(p[(0,) * nv] / lam).exact()
        elif rel == ">" and bad is None:
            bad = next(
                (
                    c.g
                    for c in spec.constraints
                    if not exact_shape(c.g, spec) and multiple(p, {m: -v for m, v in compose(c.g, z, nv).items()})
                ),
                None,
            )
            if bad is None:
                return None
        else:
            return None
    return None if radius is None or bad is None else Ball(bad, radius)


def collect(certificate: dict[str, Any], spec: Spec) -> Evidence:
    """Every ball, held query and exit of the certificate that survives the kernel's own checks."""
    balls, exits, queries = [], [], []
    for ob in certificate.get("obligations", []):
        if ob.get("id") == "erosion.sos":
            continue  # shares over the box, used by `statements.share`
        for q in ob.get("queries", []):
            if q.get("certificate") and q.get("status") == "unsat":
                ball = _ball(q["certificate"], spec)
                balls += [ball] if ball else []
            elif q.get("status") == "unsat" and (held := _held(q, spec)) is not None:
                balls.append(held)
                queries.append(q["smt2"])
            elif q.get("status") == "sat":
                found = _exit(q, spec)
                exits += [found] if found else []
    return Evidence(tuple(balls), tuple(exits), tuple(dict.fromkeys(queries)))


def lower(p: Poly, evidence: Evidence) -> Fraction | Surd | None:
    """The largest certified radius around the resets inside {p >= 0}."""
    radii = [b.radius for b in evidence.balls if multiple(b.poly, p)]
    return biggest(radii) if radii else None


def upper(polys: tuple[Poly, ...], evidence: Evidence) -> Fraction | Surd | None:
    """The smallest ||u|| of an exit from the resets out of {p >= 0 for all p in polys}."""
    sizes = [e.size for e in evidence.exits if any(evaluate(p, e.point) < 0 for p in polys)]
    return smallest(sizes) if sizes else None
