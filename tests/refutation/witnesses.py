"""Every REFUTED is re-checked against the spec's true semantics by `semantics.py`, the tests' own
exact reading of the spec, and never by the query that found it (refutations only from checked witnesses).

A refutation with a witness (a point, a displacement, a time) is evaluated at those values. A
universal failure (A is empty, an exact erosion has no interior) has no witness point; for the
1-D specs where the corpus has them, the sets are computed here with sympy's own solver and
eroded interval by interval. A REFUTED of a kind this module cannot check fails the test: a new
kind of refutation needs its independent check first.

`assert_witnessed` is called on the JSON report of every refuted spec: the corpus's by
tests/test_corpus.py (on the run that checks its verdicts), specs/'s by test_corpus_witnesses.py.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy

from .semantics import H, S, Semantics


def _point(sem: Semantics, witness: dict, prefix: str) -> tuple[sympy.Rational, ...] | None:
    names = [f"{prefix}{x.name}" for x in sem.coordinates]
    if not all(n in witness for n in names):
        return None
    return tuple(sympy.Rational(witness[n]) for n in names)


def _add(a, b):
    return tuple(p + q for p, q in zip(a, b))


def _one_dim_set(sem: Semantics, exprs) -> sympy.Set:
    (x,) = sem.coordinates
    out = sympy.S.Reals
    for g in exprs:
        out = out.intersect(sympy.solveset(g >= 0, x, sympy.S.Reals))
    return out


def _components(s: sympy.Set) -> list[sympy.Interval]:
    if s is sympy.S.EmptySet:
        return []
    if isinstance(s, sympy.Union):
        return [c for part in s.args for c in _components(part)]
    if s is sympy.S.Reals:
        return [sympy.Interval(-sympy.oo, sympy.oo)]
    assert isinstance(s, sympy.Interval), f"not a union of intervals: {s}"
    return [s]


def _one_dim(sem: Semantics) -> None:
    if len(sem.coordinates) != 1:
        pytest.fail("a universal refutation above 1-D: this test has no independent check for it yet")


def _eroded(sem: Semantics) -> list[tuple[sympy.Expr, sympy.Expr]]:
    """The true erosion of a 1-D A by each constraint's own radius, as closed intervals [a + r, b - r]."""
    parts = []
    for i, (g, _) in enumerate(sem.admissible):
        r = sem.radius(i)
        parts.append([(c.start + r, c.end - r) for c in _components(_one_dim_set(sem, [g, *sem.domain]))])
    out = [(-sympy.oo, sympy.oo)]
    for part in parts:  # intersect the unions: one interval per constraint, every choice
        out = [(sympy.Max(lo, a), sympy.Min(hi, b)) for lo, hi in out for a, b in part]
    return out


# -- one check per obligation, from the spec's semantics alone ---------------------------------


def axiom(sem: Semantics, w: dict, exact) -> None:
    start = sem.reset if sem.reset is not None else _point(sem, w, "c!")
    assert start is not None and sem.in_reset(start), f"the witness's reset {start} is not a reset"
    u = _point(sem, w, "u_")
    if u is None:
        assert not sem.in_domain(start), "a witness without a drift must be a reset outside the domain"
        return
    y = _add(start, u)
    assert any(sem.within(u, sem.radius(i)) and sem.touches_outside(i, y) for i in range(len(sem.admissible))), (
        f"reset {start} + u {u} = {y}: no constraint is violated within its radius"
    )


def latency(sem: Semantics, w: dict, exact) -> None:
    """A sample s < L_reg at which the worst case can be outside A (-) r: a drift u with
    |u| <= w_i(s) + r_i from the reset strictly outside constraint i (B(a) + B(b) = B(a + b))."""
    s = sympy.Rational(w["s"])
    k = s / sem.sample_period
    assert k.is_integer and k >= 0, f"{s} is not a sample instant"
    assert exact.lt(s, sem.latency), f"the sample {s} is not before the latency {sem.latency} ends"
    z = _add(sem.reset, _point(sem, w, "u_"))
    assert any(
        sem.within(_point(sem, w, "u_"), wi.subs(H, s) + sem.radius(i)) and sem.outside(i, z)
        for i, (_, wi) in enumerate(sem.admissible)
    ), f"{z} is inside A"


def claimed_region(sem: Semantics, w: dict, exact) -> None:
    x, u, delta = _point(sem, w, "c!"), _point(sem, w, "u_"), sympy.Rational(w["delta"])
    assert exact.le(0, delta) and exact.le(delta, sem.sample_period + sem.latency)
    assert sem.in_domain(x) and all(exact.sign(sem.at(e, x)) >= 0 for e in sem.claimed_region), f"{x} is not in the claim"
    y = _add(x, u)
    assert any(sem.within(u, wi.subs(H, delta)) and sem.outside(i, y) for i, (_, wi) in enumerate(sem.admissible))


def claimed_trigger(sem: Semantics, w: dict, exact) -> None:
    """A drift from the reset, within the bound at the instant the claimed request takes effect
    (computed here from the spec's timing), that ends outside A."""
    lands = sem.effect(sem.claimed_trigger)
    u = _point(sem, w, "u_")
    y = _add(sem.reset, u)
    assert any(sem.within(u, wi.subs(H, lands)) and sem.outside(i, y) for i, (_, wi) in enumerate(sem.admissible)), (
        f"reset {sem.reset} + u {u} = {y} at {lands} s: inside A or beyond the drift bound"
    )


def sampled_at_reset(sem: Semantics, w: dict, exact) -> None:
    """tau_dt = 0: a drift within some r_i takes the reset strictly outside constraint i, so the
    reset is not in A (-) r and its own sample already requests."""
    u = _point(sem, w, "u_")
    y = _add(sem.reset, u)
    assert any(sem.within(u, sem.radius(i)) and sem.outside(i, y) for i in range(len(sem.admissible))), (
        f"reset {sem.reset} + u {u} = {y}: no constraint is violated within its radius"
    )


def _not_real(expr: sympy.Expr) -> bool:
    return expr.is_extended_real is False


def drift_modulus(sem: Semantics, w: dict, exact) -> None:
    m = sem.drift
    if not w:  # the one failure without a pair of instants: w(0) is not 0
        assert exact.sign(m.subs(H, 0)) != 0
        return
    if set(w) == {"h"}:  # w itself undefined at some h >= 0
        h = sympy.Rational(w["h"])
        assert h >= 0 and _not_real(m.subs(H, h)), f"w({h}) = {m.subs(H, h)} is real"
        return
    a, b = sympy.Rational(w["a"]), sympy.Rational(w["b"])
    assert a >= 0 and b >= 0
    subadditive_fails = exact.lt(m.subs(H, a) + m.subs(H, b), m.subs(H, a + b))
    decreasing = a <= b and exact.lt(m.subs(H, b), m.subs(H, a))
    assert subadditive_fails or decreasing


def drift_trajectory(sem: Semantics, w: dict, exact) -> None:
    if set(w) == {"s"}:  # C itself undefined at an instant
        at = sympy.Rational(w["s"])
        assert at >= 0 and any(_not_real(c.subs(S, at)) for c in sem.trajectory), f"C({at}) is real"
        return
    s1, s2 = sympy.Rational(w["s1"]), sympy.Rational(w["s2"])
    assert 0 <= s1 <= s2
    c1, c2 = (tuple(e.subs(S, t) for e in sem.trajectory) for t in (s1, s2))
    assert not sem.within(tuple(b - a for a, b in zip(c1, c2)), sem.drift.subs(H, s2 - s1))


def wellformed_region(sem: Semantics, ob: dict, exact) -> None:
    _one_dim(sem)
    inside = _one_dim_set(sem, [g for g, _ in sem.admissible] + sem.domain)
    if "empty" in ob["summary"]:
        assert inside is sympy.S.EmptySet
    else:
        assert _one_dim_set(sem, sem.domain) - inside is sympy.S.EmptySet


def empty_interior(sem: Semantics, ob: dict, exact) -> None:
    _one_dim(sem)
    assert all(a.is_finite and b.is_finite and not exact.lt(a, b) for a, b in _eroded(sem)), _eroded(sem)


WITH_WITNESS = {
    "regeneration.axiom": axiom,
    "regeneration.latency": latency,
    "claims.robust_region": claimed_region,
    "drift.modulus": drift_modulus,
    "drift.trajectory": drift_trajectory,
    "claims.trigger_time": claimed_trigger,
    "horizon.sampled": sampled_at_reset,
}
UNIVERSAL = {"wellformed.region": wellformed_region, "erosion.interior": empty_interior}


def assert_witnessed(report: dict, path: Path, exact) -> None:
    """Each refuted obligation of `report` (a spec's JSON report) holds against `path`'s semantics."""
    sem = Semantics.read(path.read_text(encoding="utf-8"), exact)
    for ob in report["obligations"]:
        if ob["verdict"] != "refuted":
            continue
        ident, witness = ob["id"], ob.get("witness") or {}
        assert ob["counterexample"], f"{ident} is refuted without a printed counterexample"
        if ident in UNIVERSAL and not witness:
            UNIVERSAL[ident](sem, ob, exact)
        elif ident in WITH_WITNESS and (witness or ident == "drift.modulus"):
            WITH_WITNESS[ident](sem, witness, exact)
        else:
            pytest.fail(f"{ident} is refuted ({ob['counterexample']}) and nothing here can check it independently")
