"""Random 2-D specs against hand-derived exact formulas.

Boxes [a1, b1] x [a2, b2] with a diagonal face x + y <= c, under the max and sum norms: every
face moves inward by r |normal|_*, r = L (dt + L_reg); the dual of max is sum (|(1, 1)|_* = 2)
and the dual of sum is max (|(1, 1)|_* = 1), while the axis faces have dual norm 1 in both.
tau* is the least slack / (L |normal|_*) over the faces.

Disks under the euclidean norm, an arena |x - c| <= rho with an obstacle |x - o| >= rho_o: the
arena shrinks to radius rho - r and the obstacle grows to rho_o + r;
tau* = min(rho - |x0 - c|, |x0 - o| - rho_o) / L, an algebraic number compared exactly.
"""

from __future__ import annotations

from fractions import Fraction

import pytest
import sympy
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from cips_verify.model import build
from cips_verify.foundation.names import Coordinate
from cips_verify.obligations import Verdict
from cips_verify.quantities.derive import derive
from cips_verify.spec import load_spec_text

pytestmark = pytest.mark.slow  # hypothesis over whole `check` runs of 2-D specs: 10-20 s per test

Q = sympy.Rational
x, y = Coordinate("x"), Coordinate("y")  # the spec's coordinates (cips_verify.foundation.names)


def fr(lo, hi, den):
    return st.fractions(min_value=lo, max_value=hi, max_denominator=den).map(lambda f: Q(f.numerator, f.denominator))


def positive(lo, hi, den):
    return fr(lo, hi, den).filter(lambda v: v > 0)


def text(v: sympy.Rational) -> str:
    return str(v.p) if v.q == 1 else f"{v.p}/{v.q}"


def same_up_to_positive_scale(e: sympy.Expr, expected: sympy.Expr) -> bool:
    ratio = sympy.cancel(sympy.expand(e) / sympy.expand(expected))
    return ratio.is_Rational and ratio > 0


def match_region(reported: tuple[sympy.Expr, ...], expected: list[sympy.Expr]) -> bool:
    left = list(reported)
    for want in expected:
        hits = [e for e in left if same_up_to_positive_scale(e, want)]
        if len(hits) != 1:
            return False
        left.remove(hits[0])
    return not left


def exact_floor(v, exact) -> int:
    k = int(sympy.floor(sympy.N(v, 50)))
    while not exact.le(k, v):
        k -= 1
    while exact.le(k + 1, v):
        k += 1
    return k


def spec_for(spec_text, *, norm, admissible, L, dt, lreg, reset):
    return spec_text(
        coordinates=["x", "y"],
        norm=norm,
        admissible=admissible,
        lipschitz=L,
        sample_period=dt,
        latency=lreg,
        reset={"x": reset[0], "y": reset[1]},
        window=50,
    )


ALWAYS = (
    "erosion.soundness",
    "erosion.interior",
    "sampling.latency_safety",
    "regeneration.axiom",
    "horizon.continuous",
    "horizon.sampled",
    "horizon.trigger",
)


@st.composite
def boxes(draw):
    L = draw(positive(Fraction(1, 10), 5, 10))
    dt = draw(positive(Fraction(1, 50), Fraction(1, 2), 50))
    lreg = draw(fr(0, Fraction(1, 2), 50))
    r = L * (dt + lreg)
    a1, a2 = draw(fr(-10, 10, 4)), draw(fr(-10, 10, 4))
    w1, w2 = 2 * r + draw(positive(Fraction(1, 10), 10, 10)), 2 * r + draw(positive(Fraction(1, 10), 10, 10))
    f1, f2 = draw(positive(Fraction(1, 20), Fraction(19, 20), 20)), draw(positive(Fraction(1, 20), Fraction(19, 20), 20))
    reset = (a1 + r + f1 * (w1 - 2 * r), a2 + r + f2 * (w2 - 2 * r))
    norm = draw(st.sampled_from(["max", "sum"]))
    dual = 2 if norm == "max" else 1
    c = reset[0] + reset[1] + dual * r + draw(positive(Fraction(1, 10), 10, 10))
    return dict(L=L, dt=dt, lreg=lreg, r=r, a=(a1, a2), b=(a1 + w1, a2 + w2), reset=reset, norm=norm, dual=dual, c=c)


@settings(max_examples=12)
@given(box=boxes())
def test_boxes_under_max_and_sum_norms(box, run_check, spec_text, exact):
    (a1, a2), (b1, b2), c, r, L, dual = box["a"], box["b"], box["c"], box["r"], box["L"], box["dual"]
    admissible = [f"x >= {text(a1)}", f"x <= {text(b1)}", f"y >= {text(a2)}", f"y <= {text(b2)}", f"x + y <= {text(c)}"]
    report = run_check(
        spec_for(
            spec_text,
            norm=box["norm"],
            admissible=admissible,
            L=text(L),
            dt=text(box["dt"]),
            lreg=text(box["lreg"]),
            reset=tuple(map(text, box["reset"])),
        )
    )
    q = report.quantities
    expected_region = [x - (a1 + r), (b1 - r) - x, y - (a2 + r), (b2 - r) - y, (c - dual * r) - x - y]
    assert match_region(q.robust_region, expected_region), q.robust_region
    x0, y0 = box["reset"]
    slacks = [(x0 - a1) / L, (b1 - x0) / L, (y0 - a2) / L, (b2 - y0) / L, (c - x0 - y0) / (dual * L)]
    tau = min(slacks)
    assert q.tau_star.crossing.exact == tau
    if slacks.count(tau) == 1:
        assert q.tau_star.piece == slacks.index(tau)
    tau_robust = min(s - r / L for s in slacks)  # every face has |normal|_* r / (|normal|_* L) = r / L
    tau_dt = box["dt"] * (sympy.floor(tau_robust / box["dt"]) + 1)
    assert q.tau_dt == tau_dt
    v = {res.id: res.verdict for res in report.results}
    assert all(v[k] is Verdict.PROVED for k in ALWAYS), v
    assert (v["regeneration.latency"] is Verdict.PROVED) == (box["lreg"] <= tau_dt)


@st.composite
def arenas(draw):
    L = draw(positive(Fraction(1, 10), 4, 10))
    dt = draw(positive(Fraction(1, 50), Fraction(1, 4), 50))
    lreg = draw(fr(0, Fraction(1, 4), 50))
    r = L * (dt + lreg)
    centre = (draw(fr(-5, 5, 2)), draw(fr(-5, 5, 2)))
    rho = draw(fr(3, 12, 2))
    offset = (draw(fr(-10, 10, 4)), draw(fr(-10, 10, 4)))
    reset = (centre[0] + offset[0], centre[1] + offset[1])
    obstacle = (draw(fr(-12, 12, 2)), draw(fr(-12, 12, 2)))
    rho_o = draw(positive(Fraction(1, 2), 3, 4))
    return dict(L=L, dt=dt, lreg=lreg, r=r, centre=centre, rho=rho, reset=reset, obstacle=obstacle, rho_o=rho_o)


def arena_spec(spec_text, arena, with_obstacle: bool) -> str:
    (cx, cy), (ox, oy), (x0, y0) = arena["centre"], arena["obstacle"], arena["reset"]
    admissible = [f"(x - {text(cx)})**2 + (y - {text(cy)})**2 <= {text(arena['rho'] ** 2)}"]
    if with_obstacle:
        admissible.append(f"(x - {text(ox)})**2 + (y - {text(oy)})**2 >= {text(arena['rho_o'] ** 2)}")
    return spec_for(
        spec_text,
        norm="euclidean",
        admissible=admissible,
        L=text(arena["L"]),
        dt=text(arena["dt"]),
        lreg=text(arena["lreg"]),
        reset=(text(x0), text(y0)),
    )


def check_arena_quantities(q, arena, with_obstacle: bool, exact) -> None:
    (cx, cy), (ox, oy), (x0, y0) = arena["centre"], arena["obstacle"], arena["reset"]
    rho, rho_o, r, L = arena["rho"], arena["rho_o"], arena["r"], arena["L"]
    expected_region = [(rho - r) ** 2 - (x - cx) ** 2 - (y - cy) ** 2]
    taus = [(rho - sympy.sqrt((x0 - cx) ** 2 + (y0 - cy) ** 2)) / L]
    if with_obstacle:
        expected_region.append((x - ox) ** 2 + (y - oy) ** 2 - (rho_o + r) ** 2)
        taus.append((sympy.sqrt((x0 - ox) ** 2 + (y0 - oy) ** 2) - rho_o) / L)
    assert match_region(q.robust_region, expected_region), q.robust_region
    tau = taus[0] if len(taus) == 1 or exact.le(taus[0], taus[1]) else taus[1]
    assert exact.eq(q.tau_star.crossing.exact, tau)
    if len(taus) == 2 and not exact.eq(taus[0], taus[1]):
        assert q.tau_star.piece == taus.index(tau)
    tau_robust = tau - r / L  # each piece's slack shrinks by r, at speed L
    assert exact.eq(q.tau_robust.crossing.exact, tau_robust)
    assert q.tau_dt == arena["dt"] * (exact_floor(tau_robust / arena["dt"], exact) + 1)


def inside_robust(arena, with_obstacle: bool, exact) -> bool:
    (cx, cy), (ox, oy), (x0, y0) = arena["centre"], arena["obstacle"], arena["reset"]
    ok = exact.lt(sympy.sqrt((x0 - cx) ** 2 + (y0 - cy) ** 2) + arena["r"], arena["rho"])
    if with_obstacle:
        ok = ok and exact.lt(arena["rho_o"] + arena["r"], sympy.sqrt((x0 - ox) ** 2 + (y0 - oy) ** 2))
    return ok


@settings(max_examples=8)
@given(arena=arenas())
def test_a_disk_arena_under_the_euclidean_norm(arena, run_check, spec_text, exact):
    assume(inside_robust(arena, False, exact))
    report = run_check(arena_spec(spec_text, arena, False))
    check_arena_quantities(report.quantities, arena, False, exact)
    v = {res.id: res.verdict for res in report.results}
    assert all(v[k] is Verdict.PROVED for k in ALWAYS), v


@settings(max_examples=10)
@given(arena=arenas())
def test_an_arena_with_an_obstacle_quantities(arena, spec_text, exact):
    """The quantities alone (no solver): the escape queries around an obstacle are slow in nlsat."""
    assume(inside_robust(arena, True, exact))
    q = derive(build(load_spec_text(arena_spec(spec_text, arena, True))))
    check_arena_quantities(q, arena, True, exact)


@settings(max_examples=10)
@given(
    rho=fr(2, 8, 2),
    L=positive(Fraction(1, 4), 2, 4),
    offset=st.tuples(fr(-3, 3, 4), fr(-3, 3, 4)),
    norm=st.sampled_from(["max", "sum"]),
)
def test_a_euclidean_disk_under_polyhedral_norms(rho, L, offset, norm, run_check, spec_text, exact):
    """The worst drift from x0 is toward the farthest vertex of the polyhedral ball: under the
    max norm the corner (|dx| + Ls, |dy| + Ls), under the sum norm the larger of the two axis
    moves, so tau* solves |vertex(s)|^2 = rho^2 exactly.

    Under the sum norm only the quantities are compared: z3 does not decide that erosion's
    soundness query within a test's time (it times out even for x^2 + y^2 <= 4).
    """
    dt, lreg = Q(1, 10), Q(1, 20)
    r = L * (dt + lreg)
    dx, dy = abs(offset[0]), abs(offset[1])
    s = sympy.Symbol("s", positive=True)
    if norm == "max":
        vertices = [(dx + L * s, dy + L * s)]
        edge_r = (dx + r) ** 2 + (dy + r) ** 2
    else:
        vertices = [(dx + L * s, dy), (dx, dy + L * s)]
        edge_r = max((dx + r) ** 2 + dy**2, dx**2 + (dy + r) ** 2)
    assume(edge_r < rho**2)  # the reset inside the robust region
    roots = [v for a, b in vertices for v in sympy.solve(sympy.Eq(a**2 + b**2, rho**2), s)]
    tau = min(roots, key=lambda v: sympy.N(v, 50))
    text_ = spec_for(
        spec_text,
        norm=norm,
        admissible=[f"x**2 + y**2 <= {text(rho**2)}"],
        L=text(L),
        dt=text(dt),
        lreg=text(lreg),
        reset=tuple(map(text, offset)),
    )
    if norm == "sum":
        q = derive(build(load_spec_text(text_)))
        assert exact.eq(q.tau_star.crossing.exact, tau)
        return
    report = run_check(text_)
    assert exact.eq(report.quantities.tau_star.crossing.exact, tau)
    v = {res.id: res.verdict for res in report.results}
    assert all(v[k] is Verdict.PROVED for k in ALWAYS), v


@st.composite
def rotated_faces(draw):
    """One face a.x <= b with an integer normal, the reset at the origin well inside, under the
    euclidean, max, sum or a diagonal weighted norm diag(w1, w2); the dual norms are
    sqrt(a1^2 + a2^2), |a1| + |a2|, max(|a1|, |a2|) and sqrt(a1^2/w1 + a2^2/w2)."""
    a = (draw(st.integers(-4, 4)), draw(st.integers(-4, 4)))
    assume(a != (0, 0))
    norm = draw(st.sampled_from(["euclidean", "max", "sum", "weighted"]))
    weights = (draw(st.integers(1, 4)), draw(st.integers(1, 4)))
    dual = {
        "euclidean": sympy.sqrt(a[0] ** 2 + a[1] ** 2),
        "max": Q(abs(a[0]) + abs(a[1])),
        "sum": Q(max(abs(a[0]), abs(a[1]))),
        "weighted": sympy.sqrt(Q(a[0] ** 2, weights[0]) + Q(a[1] ** 2, weights[1])),
    }[norm]
    L = draw(positive(Fraction(1, 4), 4, 4))
    dt = draw(positive(Fraction(1, 20), Fraction(1, 2), 20))
    lreg = draw(fr(0, Fraction(1, 2), 20))
    # tau* = b / (L |a|_*) at least two blind times, so the reset is strictly inside the robust region
    b = draw(st.integers(1, 50)) + int(sympy.ceiling(2 * L * (dt + lreg) * dual))
    spelled = {"weighted": {"weighted": [[weights[0], 0], [0, weights[1]]]}}.get(norm, norm)
    return dict(a=a, b=b, norm=spelled, dual=dual, L=L, dt=dt, lreg=lreg)


@settings(max_examples=25, deadline=None)
@given(face=rotated_faces(), below=st.booleans(), next_sample=st.booleans())
def test_a_rotated_face_under_each_norm_and_a_trigger_claim_either_side_of_the_sound_one(
    face, below, next_sample, run_check, spec_text, exact
):
    # on completion the regeneration lands at t + L_reg, so the latest request is tau* - L_reg;
    # on the next sample it lands at the first sample from t + L_reg: the robust region is eroded
    # for dt + ceil(L_reg/dt) dt and the latest request is floor(tau*/dt) dt - L_reg
    a, b, L, dt, lreg = face["a"], face["b"], face["L"], face["dt"], face["lreg"]
    tau_star = b / (L * face["dual"])
    blind = dt + (dt * sympy.ceiling(lreg / dt) if next_sample else lreg)
    trigger = dt * exact_floor(tau_star / dt, exact) - lreg if next_sample else tau_star - lreg
    assume(exact.le(blind * L * face["dual"] * 2, b))
    nudge = Q(1, 10**6)
    claim = exact_floor(trigger * 10**6, exact) * nudge if below else (exact_floor(trigger * 10**6, exact) + 1) * nudge
    spec = spec_text(
        coordinates=["x", "y"],
        norm=face["norm"],
        admissible=[f"{a[0]}*x + {a[1]}*y <= {b}"],
        lipschitz=text(L),
        sample_period=text(dt),
        latency=text(lreg),
        reset={"x": 0, "y": 0},
        window=50,
        takes_effect="next_sample" if next_sample else "on_completion",
        claims={"trigger_time": text(claim)},
    )
    report = run_check(spec, 20)
    verdicts = {r.id: r.verdict for r in report.results}
    assert all(verdicts[k] is Verdict.PROVED for k in ALWAYS), {k: verdicts[k] for k in ALWAYS}
    q = report.quantities
    assert exact.eq(q.tau_star.crossing.exact, tau_star)
    assert exact.eq(q.trigger_time, trigger)
    robust = L * blind * face["dual"]  # the face moves in by r |a|_*
    (e,) = q.robust_region
    assert exact.eq(e.subs({x: 0, y: 0}), b - robust)
    leave = (b - robust) / (L * face["dual"])  # the worst case leaves the robust region then
    assert q.tau_dt == dt * (exact_floor(leave / dt, exact) + 1)
    assert verdicts["claims.trigger_time"] is (Verdict.PROVED if exact.le(claim, trigger) else Verdict.REFUTED)
