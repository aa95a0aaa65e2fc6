"""Exact evidence first, z3 second: an exact erosion rule proves erosion.soundness,
sampling.latency_safety and the horizons' reach queries by its own argument, checked exactly.

Hand-derived cases (drift in the space's norm):
  - the paper's UAV composite w(h) = 0.55 h + 0.95 sqrt(h) on the disk x^2 + y^2 <= 2.25,
    dt 0.1, L_reg 0.35, reset at the centre: r = w(0.45) = 0.2475 + 57 sqrt(5)/200; tau* = 1
    (w(1) = 1.5, the disk's radius, under the euclidean and the sum norm alike: the sum-ball's
    farthest points are its vertices on the axes); the robust region keeps the vertices
    x + r e_j inside, so from the centre it is left when w(s) = 1.5 - r (s ~ 0.2518), tau_dt
    = 0.3 < L_reg = 0.35: regeneration.latency is refuted (correction E5's 1-D case, in 2-D);
  - the annulus 1 <= x^2 + y^2 <= 16, L 1, dt = L_reg = 0.1, reset (2.5, 0): r = 0.2, robust
    1.2 <= |x| <= 3.8, tau* = 1.5 (the hole), tau_dt = 1.4 (first sample beyond 1.3);
  - the 5-D ball |x|^2 <= 4 under the sum norm, L 1, dt = L_reg = 0.1, reset 0: tau* = 2,
    the robust region's vertices x + 0.2 e_j leave at 1.8, tau_dt = 1.9.
Trying to make it lie: a rule must never fire where it does not hold (a disk complement under a
polyhedral norm is not convex; a region larger than the erosion), which a property checks
against exact displacements on the ball's boundary.
"""

from __future__ import annotations

from fractions import Fraction as F
from pathlib import Path

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.model import build
from cips_verify.obligations import Verdict
from cips_verify.obligations.queries import DELTA, argued, escape
from cips_verify.obligations.refutation import sign
from cips_verify.spec import load_spec_text

UAV = dict(
    coordinates=["x", "y"],
    admissible=["x**2 + y**2 <= 2.25"],
    drift={"combine": "sum", "sources": [{"lipschitz": "0.55"}, {"modulus": "0.95*sqrt(h)"}]},
    sample_period="0.1",
    latency="0.35",
    reset={"x": 0, "y": 0},
)
ANNULUS = dict(
    coordinates=["x", "y"],
    admissible=["x**2 + y**2 >= 1", "x**2 + y**2 <= 16"],
    lipschitz=1,
    sample_period="0.1",
    latency="0.1",
    reset={"x": "2.5", "y": 0},
    window=20,
)
BALL5 = dict(
    coordinates=list("abcde"),
    norm="sum",
    admissible=["a**2 + b**2 + c**2 + d**2 + e**2 <= 4"],
    lipschitz=1,
    sample_period="0.1",
    latency="0.1",
    reset=dict.fromkeys("abcde", 0),
    window=20,
)
EXACT_ONLY = ("erosion.soundness", "sampling.latency_safety")


def results(report) -> dict:
    return {r.id: r for r in report.results}


def by_rule(result) -> bool:
    """Every query of the result was decided by an exact rule, none by a solver."""
    return bool(result.sent) and all(s.engine.startswith("exact rule") and s.status == "unsat" for s in result.sent)


@pytest.mark.parametrize("norm", ["sum", "euclidean"])
def test_the_uav_composite_disk_decides_every_obligation(run_check, spec_text, norm):
    report = run_check(spec_text(norm=norm, **UAV), timeout_s=60)
    found = results(report)
    assert report.quantities.radii == (sympy.Rational(2475, 10000) + 57 * sympy.sqrt(5) / 200,)
    for oid in EXACT_ONLY:
        assert found[oid].verdict is Verdict.PROVED and by_rule(found[oid]), found[oid].summary
    assert report.quantities.tau_star.crossing.exact == 1
    assert report.quantities.tau_dt == sympy.Rational(3, 10)
    assert found["horizon.sampled"].verdict is Verdict.PROVED
    assert found["regeneration.latency"].verdict is Verdict.REFUTED  # 0.35 s > tau_dt = 0.3 s
    assert {r.verdict for r in report.results} <= {Verdict.PROVED, Verdict.REFUTED}


def test_the_annulus_decides_by_the_triangle_inequality(run_check, spec_text):
    report = run_check(spec_text(**ANNULUS), timeout_s=60)
    found = results(report)
    for oid in EXACT_ONLY:
        assert by_rule(found[oid]) and "triangle inequality" in found[oid].summary
    assert report.verdict is Verdict.PROVED
    assert report.quantities.tau_star.crossing.exact == sympy.Rational(3, 2)
    assert report.quantities.tau_dt == sympy.Rational(7, 5)


@pytest.mark.slow
def test_a_5d_euclidean_ball_under_the_sum_norm(run_check, spec_text):
    report = run_check(spec_text(**BALL5), timeout_s=60)
    found = results(report)
    for oid in EXACT_ONLY:
        assert by_rule(found[oid]) and "vertex rule" in found[oid].summary
    # horizon.sampled's lower bracket (the ball of radius 1.8 inside the robust region) is exact
    assert any(s.engine.startswith("exact rule") for s in found["horizon.sampled"].sent)
    assert report.verdict is Verdict.PROVED
    assert report.quantities.tau_star.crossing.exact == 2
    assert report.quantities.tau_dt == sympy.Rational(19, 10)


def test_a_claimed_region_larger_than_the_erosion_is_still_refuted(run_check, spec_text):
    # |(x, y)| <= 1 plus the sum-norm drift r ~ 0.885 along an axis reaches 1.885 > 1.5
    report = run_check(spec_text(norm="sum", claims={"robust_region": ["x**2 + y**2 <= 1"]}, **UAV), timeout_s=60)
    claim = results(report)["claims.robust_region"]
    assert claim.verdict is Verdict.REFUTED and claim.counterexample


def model_of(spec_text, **overrides):
    return build(load_spec_text(spec_text(**overrides), "<test>"))


def test_no_rule_for_a_disk_complement_under_a_polyhedral_norm(spec_text):
    # the vertex rule needs a convex set: the sum-ball of radius 1 around (1.05, 1.05) has its
    # four vertices outside the hole x^2 + y^2 < 1 (the nearest, (0.05, 1.05), at 1.105 > 1),
    # but its edge point (0.55, 0.55) is inside the hole (0.605 < 1)
    model = model_of(spec_text, coordinates=["x", "y"], norm="sum", admissible=["x**2 + y**2 >= 1"], reset={"x": 2, "y": 0})
    x, y = model.symbols
    g, centre = x**2 + y**2 - 1, (sympy.Rational(21, 20), sympy.Rational(21, 20))
    assert all(g.subs({x: centre[0] + v[0], y: centre[1] + v[1]}) > 0 for v in ((1, 0), (-1, 0), (0, 1), (0, -1)))
    assert g.subs({x: sympy.Rational(11, 20), y: sympy.Rational(11, 20)}) < 0
    assert argued(model, g, centre, sympy.Integer(1)) is None


def test_no_rule_when_the_region_is_larger_than_the_erosion(spec_text):
    model = model_of(spec_text, norm="sum", **{k: v for k, v in UAV.items() if k != "norm"})
    x, y = model.symbols
    r = model.radius(model.pieces[0])
    assert argued(model, model.pieces[0].expr, model.symbols, r, (1 - x**2 - y**2,)) is None
    eroded = model.pieces[0].eroded(r)
    assert argued(model, model.pieces[0].expr, model.symbols, r, eroded) is not None


def test_the_escape_query_has_no_free_blind_time(spec_text):
    """drift.modulus proves w non-decreasing, so |u| <= w(dt + L_reg) replaces the free delta:
    delta only appears pinned at the full blind time, and no sqrt of a variable remains."""
    model = model_of(spec_text, **UAV)
    piece = model.pieces[0]
    formula = escape(model, piece, piece.eroded(model.radius(piece)), "q").formula
    pinned = [a for a in formula.args if DELTA in a.free_symbols]
    assert pinned == [sympy.Eq(DELTA, model.blind_time)]
    assert not any(p.exp.q != 1 and p.base.free_symbols for p in formula.atoms(sympy.Pow))


# --- a property: the exact rules never prove a ball inside a constraint it leaves --------------

NORMS = ("euclidean", "max", "sum")
DIRECTIONS = (
    (1, 0),
    (0, 1),
    (-1, 0),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
    (F(3, 5), F(4, 5)),
    (F(-4, 5), F(3, 5)),
    (F(5, 13), F(-12, 13)),
    (F(-8, 17), F(-15, 17)),
)


def norm_of(v, kind: str) -> sympy.Expr:
    if kind == "max":
        return max(abs(sympy.Rational(c)) for c in v)
    if kind == "sum":
        return sum(abs(sympy.Rational(c)) for c in v)
    return sympy.sqrt(sum(sympy.Rational(c) ** 2 for c in v))


def dual_of(a, kind: str) -> sympy.Expr:
    return norm_of(a, {"max": "sum", "sum": "max", "euclidean": "euclidean"}[kind])


small = st.fractions(min_value=-3, max_value=3, max_denominator=8)
positive = st.fractions(min_value=F(1, 8), max_value=3, max_denominator=8)


@st.composite
def constraints(draw):
    kind = draw(st.sampled_from(["halfspace", "disk", "complement", "slab", "gap"]))
    a, b, c = draw(small), draw(small), draw(small)
    rho = draw(positive)
    if kind == "halfspace" and (a, b) == (0, 0):
        a = F(1)
    text = {
        "halfspace": f"{a}*x + {b}*y + {c} >= 0",
        "disk": f"(x - {a})**2 + (y - {b})**2 <= {rho * rho}",
        "complement": f"(x - {a})**2 + (y - {b})**2 >= {rho * rho}",
        "slab": f"(x - {a})*(x - {a} - {rho}) <= 0",
        "gap": f"(x + y - {a})*(x + y - {a} - {rho}) >= 0",
    }[kind]
    return kind, text, (a, b, c)


@pytest.mark.slow
@settings(max_examples=60, deadline=None)
@given(constraints(), st.sampled_from(NORMS), small, small, positive)
def test_a_proved_ball_never_leaves_the_constraint(spec_text, constraint, kind, cx, cy, radius):
    shape, text, coefficients = constraint
    model = model_of(spec_text, coordinates=["x", "y"], norm=kind, admissible=[text], reset={"x": 9, "y": 9})
    g = model.pieces[0].expr
    x, y = model.symbols
    centre = (sympy.Rational(cx), sympy.Rational(cy))
    r = sympy.Rational(radius)
    proved = argued(model, g, centre, r) is not None
    for d in DIRECTIONS:
        scale = r / norm_of(d, kind)
        value = g.subs({x: centre[0] + scale * d[0], y: centre[1] + scale * d[1]})
        if proved:
            assert sign(value) >= 0, (text, kind, centre, r, d)
    if shape == "halfspace":  # Hoelder is also necessary: proved iff g(centre) >= r |a|_*
        a, b, c = (sympy.Rational(v) for v in coefficients)
        assert proved == (sign(a * centre[0] + b * centre[1] + c - r * dual_of((a, b), kind)) >= 0)


def test_an_interior_point_when_the_solver_does_not_answer_is_the_reset_checked_exactly():
    """erosion.interior's fallback (at 10^4 constraints building the query takes the
    budget): when the solver gives no answer, the reset, strictly inside every eroded
    constraint in exact arithmetic, is the interior point; never a refutation."""
    from cips_verify.backends.base import Answer
    from cips_verify.backends.z3_backend import Z3Backend
    from cips_verify.pipeline import check
    from cips_verify.spec import load_spec

    class Silent(Z3Backend):
        def solve(self, query, timeout_s):
            if query.name == "a point strictly inside every eroded constraint":
                return Answer("unknown", 0.0, "", "none", (), "timeout")
            return super().solve(query, timeout_s)

    backend = Silent()
    try:
        report = check(load_spec(Path(__file__).resolve().parents[2] / "specs" / "v2v_platoon.yaml"), backend, 30.0)
    finally:
        backend.close()
    interior = next(r for r in report.results if r.id == "erosion.interior")
    assert interior.verdict is Verdict.PROVED
    assert "the reset gap = 20 m is an interior point" in interior.summary and "checked exactly" in interior.summary
