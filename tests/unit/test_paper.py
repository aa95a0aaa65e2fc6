"""The paper's case studies end to end through `check`, with the numbers of docs/case-studies.md.

Expected values are derived by hand here, not copied from a run:
  V2V: d_min = 3, L = 8.5, dt = 0.3, L_reg = 0.1, reset 20. Robust boundary
  3 + 8.5 (0.3 + 0.1) = 6.4 = 32/5; tau* = (20 - 3)/8.5 = 2; trigger 2 - 0.1 = 1.9; the worst
  case leaves the robust region at (20 - 6.4)/8.5 = 1.6, so tau_dt is the next sample, 1.8.
  Alg 2 as printed: the latency rounds up to one tick, 3 + 8.5 (0.3 + 0.3) = 8.1.
  UAV: w(h) = max(0.55 h, 0.95 sqrt(h)), reset 0, A: e <= 1.5. The sqrt piece binds first:
  tau* = (1.5/0.95)^2 = 900/361, trigger 900/361 - 0.35 = 15473/7220.
"""

from __future__ import annotations

import re
from collections.abc import Callable

import pytest
import sympy

from cips_verify.pipeline import Report, check
from cips_verify.obligations import Verdict
from cips_verify.spec import load_spec

Q = sympy.Rational


@pytest.fixture(scope="module")
def paper(backend, specs_dir) -> Callable[[str], Report]:
    cache: dict[str, Report] = {}

    def get(name: str) -> Report:
        if name not in cache:
            cache[name] = check(load_spec(specs_dir / f"{name}.yaml"), backend, 20)
        return cache[name]

    return get


def by_id(report: Report) -> dict[str, object]:
    return {r.id: r for r in report.results}


def single_boundary(report: Report) -> sympy.Expr:
    """The robust region of a 1-D spec as `coordinate >= b`; returns b (checked exactly)."""
    (e,) = report.quantities.robust_region
    (symbol,) = report.model.symbols
    slope = sympy.diff(e, symbol)
    assert slope.is_Rational and slope > 0, f"{e} is not a lower bound"
    assert sympy.diff(e, symbol, 2) == 0
    return sympy.nsimplify(-e.subs(symbol, 0) / slope)


def test_v2v_sound_threshold_proves_everything(paper):
    report = paper("v2v_platoon")
    assert report.verdict is Verdict.PROVED
    assert {r.verdict for r in report.results} == {Verdict.PROVED}
    q = report.quantities
    assert single_boundary(report) == Q(32, 5)
    assert q.tau_star.crossing.exact == 2
    assert q.trigger_time == Q(19, 10)
    assert q.tau_dt == Q(9, 5)
    assert q.radii == (Q(17, 5),)
    ids = by_id(report)
    assert ids["claims.robust_region"].verdict is Verdict.PROVED
    assert ids["claims.trigger_time"].verdict is Verdict.PROVED  # lands at 2.0 = tau*, A is closed


TRACE = re.compile(r"gap = (-?[0-9.]+) m at t = ([0-9.]+)")


def test_v2v_published_threshold_is_refuted_with_the_errata_trace(paper):
    report = paper("v2v_platoon_published")
    assert report.verdict is Verdict.REFUTED
    refuted = [r for r in report.results if r.verdict is not Verdict.PROVED]
    assert [r.id for r in refuted] == ["claims.robust_region"]
    claim = refuted[0]
    assert claim.erratum is not None and "E1" in claim.erratum
    trace = [(Q(g), Q(t)) for g, t in TRACE.findall(claim.counterexample)]
    assert trace == [(Q(81, 10), 0), (Q(111, 20), Q(3, 10)), (Q(3), Q(3, 5)), (Q(43, 20), Q(7, 10))]
    # the trace is admissible and shows the failure, checked step by step:
    L, threshold, d_min = Q(17, 2), Q(111, 20), Q(3)
    for (g0, t0), (g1, t1) in zip(trace, trace[1:]):
        assert abs(g1 - g0) <= L * (t1 - t0)  # drift within the Lipschitz bound
    assert trace[1][0] >= threshold  # the sample at 0.3 is inside the claimed region: no request
    assert trace[2][0] < threshold  # the sample at 0.6 requests
    assert trace[3][1] == trace[2][1] + Q(1, 10)  # the packet lands L_reg later
    assert trace[3][0] < d_min  # outside A when it lands
    # the exact witness behind it: a sample in the claimed region, a drift within w(delta)
    w = {k: Q(v) for k, v in claim.witness}
    assert w["c!gap"] >= threshold
    assert 0 <= w["delta"] <= Q(3, 10) + Q(1, 10)
    assert abs(w["u_gap"]) <= L * w["delta"]
    assert w["c!gap"] + w["u_gap"] < d_min


def test_v2v_alg2_as_printed_needs_8_1(paper):
    report = paper("v2v_alg2_as_printed")
    assert report.model.effective_latency == Q(3, 10)  # ceil(0.1/0.3) * 0.3
    assert single_boundary(report) == Q(81, 10)
    assert report.verdict is Verdict.PROVED


def test_uav_sqrt_modulus(paper, exact):
    report = paper("uav_slam")
    q = report.quantities
    assert report.verdict is Verdict.PROVED
    assert {r.verdict for r in report.results} == {Verdict.PROVED}
    assert q.tau_star.crossing.exact == Q(900, 361)
    assert q.trigger_time == Q(15473, 7220)
    assert q.trajectory_exit.crossing.exact == Q(900, 361)
    assert q.trigger_sample == Q(21, 10)  # the latest 0.1 s tick not after 2.1430...
    # r = w(0.45) = 0.95 sqrt(0.45) = 57 sqrt(5)/200 (the sqrt piece is larger at 0.45)
    assert exact.eq(q.radii[0], 57 * sympy.sqrt(5) / 200)


C_PUBLISHED = lambda s: sympy.Max(Q(11, 20) * s, Q(19, 20) * sympy.sqrt(s))  # noqa: E731


def test_uav_published_lipschitz_claim_is_refuted_with_a_witness_interval(paper, exact):
    report = paper("uav_slam_published")
    results = by_id(report)
    assert report.verdict is Verdict.REFUTED
    assert results["drift.trajectory"].verdict is Verdict.REFUTED
    assert [r.id for r in report.results if r.verdict is not Verdict.PROVED] == ["drift.trajectory"]
    w = {k: Q(v) for k, v in results["drift.trajectory"].witness}
    s1, s2 = w["s1"], w["s2"]
    assert 0 <= s1 < s2 <= 100
    moved = sympy.Abs(C_PUBLISHED(s2) - C_PUBLISHED(s1))
    assert exact.lt(Q(11, 20) * (s2 - s1), moved)  # |C(s2) - C(s1)| > 0.55 (s2 - s1)
    assert "E3" in results["drift.trajectory"].counterexample
    # with L = 0.55 alone the deterministic horizon is 1.5/0.55
    assert report.quantities.tau_star.crossing.exact == Q(30, 11)


def test_composition_sum_of_bias_and_noise(run_check, spec_text):
    """correction E5: errors that add have the horizon of the sum, 1 s, not 900/361 s."""
    report = run_check(
        spec_text(
            coordinates=["e"],
            domain=["e >= 0"],
            admissible=["e <= 1.5"],
            reset={"e": 0},
            drift={"combine": "sum", "sources": [{"lipschitz": "0.55"}, {"modulus": "0.95*sqrt(h)"}]},
            sample_period="0.1",
            latency="0.35",
            window=100,
        )
    )
    q = report.quantities
    assert q.tau_star.crossing.exact == 1
    assert q.trigger_time == Q(13, 20)
    # r = 0.55*0.45 + 0.95 sqrt(0.45) ~ 0.885; the worst case reaches 1.5 - r when
    # sqrt(s) = (-0.95 + sqrt(0.95^2 + 2.2 (1.5 - r)))/1.1 ~ 0.502, s ~ 0.252: the next tick is
    # 0.3 < L_reg = 0.35, so the latency obligation fails (it holds for the max envelope)
    assert q.tau_dt == Q(3, 10)
    assert [r.id for r in report.results if r.verdict is not Verdict.PROVED] == ["regeneration.latency"]
    assert report.verdict is Verdict.REFUTED


@pytest.mark.parametrize(
    ("name", "tau", "binding"),
    [
        ("box_max_norm", Q(5, 2), "ey <= 0.5"),  # 0.5 / 0.2
        ("composition", Q(5, 3), "c2 <= 5"),  # min(10/0.5, 5/3)
        pytest.param(
            "disk_obstacle", Q(5, 2), "(x - 4)**2 + y**2 >= 4", marks=pytest.mark.slow
        ),  # (|(-3,0) - (4,0)| - 2)/2 < (10 - 3)/2
        ("polytope_corridor", Q(4, 3), "y >= 0"),  # min(2, 2, (24 - 8)/5)/1.5, first listed
    ],
)
def test_example_shapes_horizons(paper, name, tau, binding):
    report = paper(name)
    assert report.verdict is Verdict.PROVED
    assert report.quantities.tau_star.crossing.exact == tau
    assert report.model.pieces[report.quantities.tau_star.piece].constraint.text == binding


def test_polytope_trajectory_exit(paper):
    # x = 1.2 s, y = 2 + 0.9 s: y <= 4 fails after 20/9; 3x + 4y <= 24 also at 16/7.2 = 20/9
    assert paper("polytope_corridor").quantities.trajectory_exit.crossing.exact == Q(20, 9)
