"""A reset outside A, on its boundary, or an empty A: one refutation, horizons not applicable.

tau*(x) = inf{s : c(s) not in A} is 0 for a reset outside A (c(0) is outside) and for one on
its boundary (every drift direction that crosses the face leaves at once), so no request can
take effect by tau* and the trigger tau* - L_reg is negative: no horizon obligation has a
meaning. Wanted: regeneration.axiom refutes with the reset point (checked exactly against the
spec), every horizon says "not applicable" with the reason (UNKNOWN, never PROVED or ERROR),
no trigger time before 0 is reported, and nothing is an internal error.

Hand-derived cases (1-D: A = [15, 25], dt = 0.1):
  - reset 30, `modulus: 0.3*sqrt(h)`, L_reg 0.05: the trigger sample floor(-0.05/0.1)*0.1 =
    -0.1 made w(-0.1 + 0.05) = 0.3 sqrt(-0.05) non-real (an internal error before); 30 > 25,
    so 'temp <= 25' fails by 5 at the reset itself;
  - the same reset under L = 0.5 (the bracket queries of tau* = 0 came back sat: ERROR);
  - reset 25: on the boundary ('temp <= 25' holds with equality);
  - reset 25 - 1e-9: inside A, tau* = (25 - (25 - 1e-9))/0.5 = 2e-9 > 0: the horizons apply;
  - A = {temp >= 25, temp <= 15}: empty; the reset 20 fails 'temp >= 25'.
2-D reset sets (L = 1, dt = L_reg = 0.1):
  - box [0, 2] x [0, 1/2] against A = {x <= 1, y <= 1}: the part x > 1 is outside A;
  - box [0, 1] x [0, 1/2] against the same A: it touches the face x = 1 (boundary);
  - box [1, 3] x [0, 1] against the disk x^2 + y^2 <= 4: the vertex (3, 0) is outside;
  - box [-2, 2] x [0, 1] against the slab complement x^2 >= 1: it straddles the open slab.
In each a refuted axiom carries a witness whose point is re-evaluated here, exactly, against
the spec's own constraint text.
"""

from __future__ import annotations

import pytest
import sympy

from cips_verify.obligations import Verdict

HORIZONS = ("horizon.continuous", "horizon.sampled", "regeneration.latency", "horizon.trigger")
ONE_D = dict(coordinates=["temp"], admissible=["temp >= 15", "temp <= 25"], sample_period="0.1")
BOX_A = ["x <= 1", "y <= 1"]


def by_id(report):
    return {r.id: r for r in report.results}


def assert_not_applicable(report, reason: str) -> None:
    """Every horizon: UNKNOWN "not applicable" with the reason; no ERROR anywhere; no horizon
    or trigger time among the quantities (none exists)."""
    found = by_id(report)
    assert all(r.verdict is not Verdict.ERROR for r in report.results), [r.summary for r in report.results]
    for key in HORIZONS:
        assert found[key].verdict is Verdict.UNKNOWN, (key, found[key].summary)
        assert found[key].summary.startswith("not applicable: "), found[key].summary
        assert reason in found[key].summary, found[key].summary
    q = report.quantities
    assert q.tau_star is None and q.trigger_time is None and q.trigger_sample is None and q.tau_dt is None
    assert report.verdict is Verdict.REFUTED


def witness_point(result, names: list[str]) -> dict[str, sympy.Rational]:
    """The reset point of a refuted axiom's witness, under the spec's coordinate names."""
    values = dict(result.witness)
    return {n: sympy.Rational(values[f"c!{n}"]) for n in names}


def holds(text: str, point: dict[str, sympy.Rational]) -> bool:
    """A constraint as the spec wrote it ('lhs <= rhs' or 'lhs >= rhs'), evaluated exactly."""
    rel = sympy.sympify(text.replace("^", "**"), locals={n: sympy.Symbol(n) for n in point})
    return bool(rel.subs({sympy.Symbol(n): v for n, v in point.items()}))


@pytest.mark.parametrize(
    "drift, latency", [({"modulus": "0.3*sqrt(h)"}, "0.05"), ({"lipschitz": "0.5"}, "0.1"), ({"modulus": "0.3*sqrt(h)"}, "0.1")]
)
def test_a_reset_outside_a(drift, latency, run_check, spec_text):
    """30 > 25: the reset itself fails 'temp <= 25' (by 5); no drift is needed to say so."""
    report = run_check(spec_text(**ONE_D, drift=drift, latency=latency, reset={"temp": 30}))
    axiom = by_id(report)["regeneration.axiom"]
    assert axiom.verdict is Verdict.REFUTED
    assert axiom.summary.startswith("the reset temp = 30 is outside A: 'temp <= 25' fails")
    assert "drift u" not in axiom.summary
    assert not holds("temp <= 25", {"temp": sympy.Integer(30)})
    assert_not_applicable(report, "the reset temp = 30 is outside A: 'temp <= 25' fails")


def test_a_reset_on_the_boundary(run_check, spec_text):
    """25 satisfies 'temp <= 25' with equality: tau* = 0, the axiom refuted at the point itself."""
    report = run_check(spec_text(**ONE_D, lipschitz="0.5", latency="0.1", reset={"temp": 25}))
    axiom = by_id(report)["regeneration.axiom"]
    assert axiom.verdict is Verdict.REFUTED
    assert axiom.summary.startswith("the reset temp = 25 is on the boundary of A: 'temp <= 25' holds with equality")
    assert_not_applicable(report, "the reset temp = 25 is on the boundary of A")


def test_a_reset_just_inside_keeps_its_horizons(run_check, spec_text):
    """25 - 1e-9 is inside A: tau* = 1e-9 / 0.5 = 2e-9 s, a real horizon (not 'not applicable');
    the trigger 2e-9 - 0.1 < 0 is infeasible, which is bad input, not a verdict."""
    from cips_verify.foundation.errors import SpecError

    with pytest.raises(SpecError, match="exceeds the worst-case horizon"):
        run_check(spec_text(**ONE_D, lipschitz="0.5", latency="0.1", reset={"temp": "24.999999999"}))
    report = run_check(spec_text(**ONE_D, lipschitz="0.5", latency="0", reset={"temp": "24.999999999"}))
    assert report.quantities.start_outside is None
    assert report.quantities.tau_star.crossing.exact == sympy.Rational(2, 10**9)
    assert by_id(report)["horizon.continuous"].verdict is Verdict.PROVED


def test_an_empty_a(run_check, spec_text):
    """temp >= 25 and temp <= 15 have no common point: wellformed.region says A is empty, the
    reset 20 fails 'temp >= 25', and the horizons name the empty A."""
    report = run_check(
        spec_text(
            coordinates=["temp"],
            admissible=["temp >= 25", "temp <= 15"],
            lipschitz="0.5",
            sample_period="0.1",
            latency="0.1",
            reset={"temp": 20},
        )
    )
    found = by_id(report)
    assert found["wellformed.region"].verdict is Verdict.REFUTED
    assert found["wellformed.region"].summary.startswith("A is empty")
    assert found["regeneration.axiom"].summary.startswith("the reset temp = 20 is outside A: 'temp >= 25' fails")
    assert_not_applicable(report, "A is empty")


def test_a_reset_outside_the_domain(run_check, spec_text):
    """Domain x >= 0, reset -1: not a point of the space; the horizons say so."""
    report = run_check(
        spec_text(
            coordinates=["x"],
            domain=["x >= 0"],
            admissible=["x <= 5"],
            lipschitz=1,
            sample_period="0.1",
            latency="0.1",
            reset={"x": -1},
        )
    )
    assert by_id(report)["regeneration.axiom"].verdict is Verdict.REFUTED
    assert_not_applicable(report, "the reset x = -1 is outside the space's domain")


@pytest.mark.parametrize(
    "admissible, reset, failing, outside",
    [
        (BOX_A, ["x >= 0", "x <= 2", "y >= 0", "y <= 1/2"], "x <= 1", True),
        (BOX_A, ["x >= 0", "x <= 1", "y >= 0", "y <= 1/2"], "x <= 1", False),
        (["x**2 + y**2 <= 4"], ["x >= 1", "x <= 3", "y >= 0", "y <= 1"], "x**2 + y**2 <= 4", True),
        (["x**2 >= 1"], ["x >= -2", "x <= 2", "y >= 0", "y <= 1"], "x**2 >= 1", True),
    ],
)
def test_a_reset_set_partly_outside_a(admissible, reset, failing, outside, run_check, spec_text):
    """Some point of the set is outside A (or on its boundary, the second box): the axiom's
    witness is that point, a member of the set that fails (or meets) the constraint exactly."""
    report = run_check(
        spec_text(coordinates=["x", "y"], admissible=admissible, lipschitz=1, sample_period="0.1", latency="0.1", reset=reset)
    )
    axiom = by_id(report)["regeneration.axiom"]
    assert axiom.verdict is Verdict.REFUTED, axiom.summary
    point = witness_point(axiom, ["x", "y"])
    assert all(holds(c, point) for c in reset)
    if outside:
        assert any(not holds(c, point) for c in admissible)
    else:
        assert point["x"] == 1 or "drift u" in axiom.summary  # on the face, or a drift reaching it
    assert_not_applicable(report, "a point of the reset set is outside A or on its boundary")
    assert f"'{failing}'" in by_id(report)["horizon.continuous"].summary
