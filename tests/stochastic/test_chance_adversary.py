"""Trying to make the chance check lie: the pointwise tube's horizon, claimed regions that
leave A or are too close to its boundary, a spec outside the decided class, and a seeded Monte
Carlo run of the worst case against tau*."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import sympy

from cips_verify.obligations import Verdict

from .test_chance import by_id, line


def test_the_pointwise_tube_horizon_is_refuted(run_check) -> None:
    """Correction E4 in the tool. The paper's pointwise tube for 10 - s + W_s at risk 0.01 is
    the t with P(X_t <= 0) = Q((10 - t)/sqrt t) = 0.01, i.e. (10 - t)/sqrt t = 2.3263:
    sqrt t = (-2.3263 + sqrt(2.3263^2 + 40))/2 = 2.2065, t = 4.8688. A trigger that lands there
    (4.7688 + L_reg 0.1) is refuted: pathwise, Q(2.3263) + phi(2.3263) R(6.74) = 0.01 + 0.0039
    > 0.01."""
    report = run_check(line(claims="claims: {trigger_time: 4.7688}"))
    claim = by_id(report, "chance.claims.trigger_time")[0]
    assert claim.verdict is Verdict.REFUTED
    p = Fraction(dict(claim.witness)["p_lo"])
    assert Fraction(13, 1000) < p < Fraction(15, 1000)


def test_claimed_regions(run_check) -> None:
    """x >= 3 from the 1-D target (B = 0.2, N = floor(100/0.1) + 2 = 1002): rho = 2.1676512,
    so x >= 3 is a region whose boundary window risks less than 0.01/1002: proved. x >= 1:
    from x = 1 with drift 1 and noise 1 over 0.2 s, Q((1 - 0.2)/sqrt 0.2) = Q(1.789) = 0.037
    alone, far above 1e-5: not proved, but not refuted either (the union bound is only
    sufficient). x <= 20 is unbounded below, so it leaves A: refuted with a point below 0."""
    report = run_check(line(claims="claims: {robust_region: [x >= 3]}"))
    assert by_id(report, "chance.claims.robust_region")[0].verdict is Verdict.PROVED
    report = run_check(line(claims="claims: {robust_region: [x >= 1]}"))
    assert by_id(report, "chance.claims.robust_region")[0].verdict is Verdict.UNKNOWN
    report = run_check(line(claims="claims: {robust_region: [x <= 20]}"))
    claim = by_id(report, "chance.claims.robust_region")[0]
    assert claim.verdict is Verdict.REFUTED
    assert sympy.Rational(dict(claim.witness)["x"]) < 0


def test_outside_the_class_is_unknown_never_proved(run_check) -> None:
    """A disk cut by a halfspace is neither a polyhedron nor a lone ball: no bound on its exit
    probability is implemented, so chance.class is unknown with the reason, nothing else is
    claimed, and the verdict is unknown."""
    text = line().replace("coordinates: [x]", "coordinates: [x, y]").replace("[x >= 0]", '["x**2 + y**2 <= 100", "x >= -5"]')
    text = text.replace("reset: {x: 10}", "reset: {x: 0, y: 0}")
    report = run_check(text)
    assert by_id(report, "chance.class")[0].verdict is Verdict.UNKNOWN
    assert not by_id(report, "chance.horizon")
    assert report.verdict is Verdict.UNKNOWN


def test_monte_carlo_agrees_with_tau_star(run_check) -> None:
    """40000 worst-case paths 10 - s + W_s on a grid of 1/200 s up to tau* = 4.692272 (seed 1,
    so the figure is the same on every run). A path crossing 0 at a grid time crosses it in
    continuous time too, so the estimate is of a probability p_d <= P(tau*) <= 0.01: at 5
    standard errors (5 sqrt(0.01 * 0.99 / 40000) = 0.0025; a false alarm once in 3.5 million
    seeds) it stays below 0.0125. And the path probability is well above the pointwise one at
    tau*, Q((10 - 4.692)/sqrt 4.692) = Q(2.4504) = 0.0071: the discrete estimate is near
    0.0096 (the discretisation lowers 0.01 by about 0.0004), so above 0.0081 at 3 errors."""
    tau = float(run_check(line()).quantities.tau_star.crossing.exact)
    rng = np.random.default_rng(1)
    steps, h, paths = int(tau * 200), 1 / 200, 40000
    crossed = 0
    for _ in range(paths // 5000):
        walk = 10 - h * np.arange(1, steps + 1) + np.cumsum(rng.normal(0, np.sqrt(h), (5000, steps)), axis=1)
        crossed += int(np.count_nonzero(walk.min(axis=1) <= 0))
    estimate = crossed / paths
    assert 0.0081 < estimate < 0.0125


def test_claimed_regions_of_the_box(run_check, specs_dir) -> None:
    """specs/box_max_norm_brownian.yaml: rho = 2.2985773, so the box |x|, |y| <= 2.7 has margin
    2.3 > rho on every face: a window from it risks below 0.01/1002, proved. The box
    |x|, |y| <= 4 has margin 1 < rho: not proved, unknown (not refuted). x <= 6 reaches beyond
    the face x <= 5 (margin -1): not inside A, unknown above 1-D (no point is computed)."""
    text = (specs_dir / "box_max_norm_brownian.yaml").read_text()

    def claim(region: str):
        report = run_check(text + f"\nclaims:\n  robust_region: {region}\n")
        return by_id(report, "chance.claims.robust_region")[0].verdict

    assert claim("[x <= 2.7, x >= -2.7, y <= 2.7, y >= -2.7]") is Verdict.PROVED
    assert claim("[x <= 4, x >= -4, y <= 4, y >= -4]") is Verdict.UNKNOWN
    assert claim("[x <= 6, x >= -4, y <= 4, y >= -4]") is Verdict.UNKNOWN
