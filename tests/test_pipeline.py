"""`check` on small hand-made specs: each test states the exact answer the semantics of docs/theory.md
gives and why, then checks the verdicts and quantities the pipeline reports."""

from __future__ import annotations

import pytest
import sympy

from cips_verify.foundation.errors import ExitCode, SpecError
from cips_verify.obligations import Verdict

Q = sympy.Rational


def verdicts(report) -> dict[str, Verdict]:
    return {r.id: r.verdict for r in report.results}


def not_proved(report) -> dict[str, Verdict]:
    return {r.id: r.verdict for r in report.results if r.verdict is not Verdict.PROVED}


def test_latency_longer_than_the_horizon_is_invalid_with_its_location(run_check, spec_text):
    # tau* = (20 - 3)/8.5 = 2 s < L_reg = 3 s: no request can land in time
    with pytest.raises(SpecError) as info:
        run_check(spec_text(latency=3), source="late.yaml")
    assert info.value.path == "timing.latency"
    assert info.value.location is not None and info.value.location.file == "late.yaml"


def test_tau_dt_when_the_robust_exit_is_exactly_on_a_sample(run_check, spec_text):
    # reset 19.15: the worst case reaches the robust boundary 6.4 at (19.15 - 6.4)/8.5 = 1.5 s,
    # which is sample 5; it is still inside there (closed region), so tau_dt is sample 6
    report = run_check(spec_text(reset={"gap": "19.15"}))
    assert report.quantities.tau_robust.crossing.exact == Q(3, 2)
    assert report.quantities.tau_dt == Q(9, 5)
    assert report.verdict is Verdict.PROVED


def test_trigger_time_claim_at_the_bound_and_just_after(run_check, spec_text):
    # the latest sound request is tau* - L_reg = 1.9 s; 1.9 + 1e-6 lands after tau*
    assert verdicts(run_check(spec_text(claims={"trigger_time": "1.9"})))["claims.trigger_time"] is Verdict.PROVED
    late = run_check(spec_text(claims={"trigger_time": "1.900001"}))
    assert not_proved(late) == {"claims.trigger_time": Verdict.REFUTED}


def test_next_sample_rounds_the_latency_up_to_a_tick(run_check, spec_text):
    # L_reg = 0.35 with dt = 0.3 takes effect at the second tick: effective latency 0.6
    report = run_check(spec_text(latency="0.35", takes_effect="next_sample"))
    assert report.model.effective_latency == Q(3, 5)
    (e,) = report.quantities.robust_region
    assert sympy.solve(e, report.model.symbols[0]) == [3 + Q(17, 2) * Q(9, 10)]


def test_reset_on_the_robust_boundary_refutes_the_axiom(run_check, spec_text):
    report = run_check(spec_text(reset={"gap": "6.4"}))
    assert verdicts(report)["regeneration.axiom"] is Verdict.REFUTED
    assert report.exit_code == ExitCode.REFUTED


def test_a_ball_smaller_than_the_radius_leaves_nothing(run_check, spec_text):
    # a unit disk eroded by r = 10 (0.1 + 0.1) = 2 is empty: the reset cannot be inside it
    report = run_check(
        spec_text(
            coordinates=["x", "y"],
            admissible=["x**2 + y**2 <= 1"],
            lipschitz=10,
            sample_period="0.1",
            latency="0.1",
            reset={"x": 0, "y": 0},
        )
    )
    v = verdicts(report)
    assert v["erosion.interior"] is Verdict.REFUTED
    assert v["regeneration.axiom"] is Verdict.REFUTED


@pytest.mark.parametrize(("constraint", "why"), [("x**2 + 1 >= 0", "whole space"), ("-x**2 - 1 >= 0", "empty")])
def test_quadrics_with_no_real_boundary_do_not_crash(run_check, spec_text, constraint, why):
    report = run_check(spec_text(coordinates=["x"], admissible=[constraint], reset={"x": 0}, lipschitz=1))
    assert verdicts(report)["wellformed.region"] is Verdict.REFUTED, why
    assert report.exit_code == ExitCode.REFUTED


def test_a_fourth_root_modulus_is_encoded_for_the_solver(run_check, spec_text):
    # w(h) = h^(1/4) = sqrt(sqrt(h)): the translation writes the fourth root as k >= 0 with
    # k^4 = h (as it writes a square root), so the modulus and erosion obligations are proved
    report = run_check(spec_text(drift={"modulus": "sqrt(sqrt(h))"}))
    assert verdicts(report)["drift.modulus"] is Verdict.PROVED
    assert verdicts(report)["erosion.soundness"] is Verdict.PROVED


def test_a_term_the_solver_cannot_take_is_an_error_not_invalid(run_check, spec_text, monkeypatch):
    # a term the translation cannot write (here: roots, made untranslatable) makes the
    # obligations that need it errors (exit 2), never proved and never "invalid spec"
    from cips_verify.backends import z3_translate
    from cips_verify.foundation.errors import SolverError

    def refuse(self, base, q):
        raise SolverError(f"cannot translate the root of {base} for the solver")

    monkeypatch.setattr(z3_translate.Printer, "_root", refuse)
    report = run_check(spec_text(drift={"modulus": "sqrt(sqrt(h))"}))
    assert verdicts(report)["drift.modulus"] is Verdict.ERROR
    assert report.exit_code == ExitCode.UNKNOWN


def test_a_reset_set_takes_the_worst_reset(run_check, spec_text):
    # from [10, 20] the worst reset is 10: 7 m from gap = 3 at 8.5 m/s, tau* = 14/17 s
    report = run_check(spec_text(reset=["gap >= 10", "gap <= 20"]))
    v = verdicts(report)
    assert v["regeneration.axiom"] is Verdict.PROVED  # every point of [10, 20] is beyond 6.4
    assert v["horizon.continuous"] is Verdict.PROVED
    assert report.quantities.tau_star.crossing.exact == Q(14, 17)
    assert report.exit_code == ExitCode.PROVED


def test_a_reset_ball_of_the_line_takes_its_nearer_end(run_check, spec_text):
    # (gap - 19.5)^2 <= 1/4 is [19, 20]: the worst reset 19 is 16 m from gap = 3 at 8.5 m/s
    report = run_check(spec_text(reset=["(gap - 19.5)**2 <= 0.25"]))
    assert verdicts(report)["horizon.continuous"] is Verdict.PROVED
    assert report.quantities.tau_star.crossing.exact == Q(32, 17)


def test_a_non_linear_reset_set_leaves_the_horizons_unknown(run_check, spec_text):
    # x^4 + y^4 <= 1 in 2-D: neither a polyhedron nor a ball of the norm (by hand tau* = 4)
    report = run_check(spec_text(coordinates=["x", "y"], admissible=["x <= 5"], lipschitz=1, reset=["x**4 + y**4 <= 1"]))
    v = verdicts(report)
    assert v["regeneration.axiom"] is Verdict.PROVED
    assert v["horizon.continuous"] is Verdict.UNKNOWN
    assert report.exit_code == ExitCode.UNKNOWN


def test_a_reset_set_partly_outside_the_robust_region_is_refuted(run_check, spec_text):
    report = run_check(spec_text(reset=["gap >= 5", "gap <= 20"]))
    assert verdicts(report)["regeneration.axiom"] is Verdict.REFUTED


# C(s) = 30 (s - 1)(s - 1 - 1e-25) / (1 + 1e-25) starts at the reset 30 and is negative only on
# (1, 1 + 1e-25): it leaves A at 1; its slope on [0, 2] is at most 30 * 2 / (1 + 1e-25) < 60
CLOSE_ROOTS = dict(
    coordinates=["x"],
    admissible=["x >= 0"],
    reset={"x": 30},
    lipschitz=60,
    trajectory={"x": "30*(s - 1)*(s - 1 - 1e-15*1e-10)/(1 + 1e-15*1e-10)"},
    window=2,
)


def test_trajectory_exit_between_two_close_roots(run_check, spec_text):
    report = run_check(spec_text(**CLOSE_ROOTS))
    assert report.quantities.trajectory_exit.crossing.exact == 1


def test_trajectory_exit_between_two_close_roots_is_proved(run_check, spec_text):
    report = run_check(spec_text(**CLOSE_ROOTS))
    assert verdicts(report)["horizon.trajectory"] is Verdict.PROVED
    assert verdicts(report)["drift.trajectory"] is Verdict.PROVED


BOUNDED = dict(
    coordinates=["x"],
    admissible=["x >= 0"],
    reset={"x": 5},
    drift={"modulus": "min(h, 1)"},
    sample_period="0.1",
    latency="0.1",
    window=10,
)


def test_a_bounded_modulus_never_leaves(run_check, spec_text):
    # |C(t) - C(s)| <= min(|t - s|, 1) and the reset is 5 from the boundary: tau* = tau_dt = inf
    report = run_check(spec_text(**BOUNDED))
    q = report.quantities
    assert q.tau_star.crossing.infinite and q.tau_robust.crossing.infinite
    v = verdicts(report)
    assert v["horizon.continuous"] is Verdict.PROVED
    assert v["horizon.sampled"] is Verdict.PROVED
    assert v["horizon.trigger"] is Verdict.PROVED


def test_a_bounded_modulus_proves_the_latency_obligation(run_check, spec_text):
    report = run_check(spec_text(**BOUNDED))
    assert verdicts(report)["regeneration.latency"] is Verdict.PROVED
    assert report.exit_code == ExitCode.PROVED


def test_a_reset_outside_A_refutes_the_axiom(run_check, spec_text):
    report = run_check(spec_text(reset={"gap": 2}))
    assert verdicts(report)["regeneration.axiom"] is Verdict.REFUTED
