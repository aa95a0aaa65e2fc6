"""Horizons from a reset set for the exact shapes: the worst reset of the set decides.

Hand-derived cases (L = 1, dt = L_reg = 0.1, so r = 0.2 and tau* is a distance):
  - A = {x + 2y <= 6}, reset box [0, 1] x [0, 1]: the slack 6 - x - 2y is least at the corner
    (1, 1), 3, and the face moves by |(1, 2)|_*: sqrt(5) (Euclidean), 3 (max: the dual is the
    sum), 2 (sum: the dual is the max), sqrt(1/4 + 4) = sqrt(17)/2 (weighted diag(4, 1): the dual
    is sqrt(a' W^-1 a)). tau* = 3/|a|_*: 3/sqrt(5), 1, 3/2, 6/sqrt(17); the robust region is left
    0.2 s earlier, so tau_dt is the first sample after tau* - 0.2: 1.2, 0.9, 1.4, 1.3 s.
  - the disk (x - 1)^2 + y^2 <= 25, reset box [-2, 1] x [0, 2]: the vertex farthest from the
    centre is (-2, 2), at sqrt(13): tau* = 5 - sqrt(13) (Euclidean). Under the max norm the
    square of half-width t around (-2, 2) leaves the disk when its corner (-2 - t, 2 + t) does:
    (3 + t)^2 + (2 + t)^2 = 25, t = 1 (the other vertices give 2.39 and 1.70).
  - outside the disk x^2 + y^2 >= 1, reset box [2, 3] x [0, 1]: the nearest reset is (2, 0),
    tau* = 2 - 1 = 1; outside the slab -1 < x < 1 (x^2 >= 1) the same box's nearest end is
    x = 2, tau* = 1, and [-5, -3] x [0, 1]'s is x = -3, tau* = 2.
  - a trigger claim 1e-9 past the true trigger 1.4 s (sum norm, tau* = 3/2) is refuted.
A property compares the set's horizon with the minimum over the box's corners of each corner's
own horizon (a point reset, the path every other test covers).
"""

from __future__ import annotations

import dataclasses
import pytest
import sympy
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from cips_verify.quantities import reset_sets
from cips_verify.backends.base import Answer
from cips_verify.quantities.horizon import InexactDistance
from cips_verify.model import build
from cips_verify.foundation.names import smt_name
from cips_verify.obligations import Verdict
from cips_verify.obligations.base import Outcome
from cips_verify.obligations.horizons import _confirm
from cips_verify.obligations.queries import reach_from_reset
from cips_verify.obligations.refutation import decide
from cips_verify.obligations.witness import model_values
from cips_verify.quantities.derive import derive
from cips_verify.spec import load_spec_text

SQRT5, SQRT13, SQRT17 = sympy.sqrt(5), sympy.sqrt(13), sympy.sqrt(17)
BOX = ["x >= 0", "x <= 1", "y >= 0", "y <= 1"]
TIMING = dict(coordinates=["x", "y"], lipschitz=1, sample_period="0.1", latency="0.1")
# norm -> (tau*, tau_dt) for A = {x + 2y <= 6} from the unit box, derived in the docstring
HALF_PLANE = {
    "euclidean": (3 / SQRT5, sympy.Rational(6, 5)),
    "max": (sympy.Integer(1), sympy.Rational(9, 10)),
    "sum": (sympy.Rational(3, 2), sympy.Rational(7, 5)),
    "weighted": (6 / SQRT17, sympy.Rational(13, 10)),
}


def norm_spec(name: str):
    return {"weighted": [[4, 0], [0, 1]]} if name == "weighted" else name


def verdicts(report) -> dict[str, Verdict]:
    return {r.id: r.verdict for r in report.results}


def model_of(text: str):
    return build(load_spec_text(text, "<test>"))


def same(a: sympy.Expr, b: sympy.Expr) -> bool:
    return sympy.simplify(a - b) == 0


@pytest.mark.parametrize("norm", list(HALF_PLANE))
def test_half_plane_from_a_box_every_norm(norm, run_check, spec_text):
    """The worst corner (1, 1) gives tau*, tau_dt and the trigger, and every horizon is proved."""
    tau, tau_dt = HALF_PLANE[norm]
    report = run_check(spec_text(**TIMING, norm=norm_spec(norm), admissible=["x + 2*y <= 6"], reset=BOX), timeout_s=60)
    q = report.quantities
    assert same(q.tau_star.crossing.exact, tau)
    assert q.tau_dt == tau_dt
    assert same(q.trigger_time, tau - sympy.Rational(1, 10))
    found = verdicts(report)
    for oid in ("horizon.continuous", "horizon.sampled", "horizon.trigger", "regeneration.latency"):
        assert found[oid] is Verdict.PROVED, (oid, report.results)


def test_half_plane_worst_corner_is_not_a_point_reset(spec_text):
    """A reset at the box's best corner (0, 0) has slack 6, not 3: the set is not its first point."""
    point = derive(model_of(spec_text(**TIMING, norm="sum", admissible=["x + 2*y <= 6"], reset={"x": 0, "y": 0})))
    box = derive(model_of(spec_text(**TIMING, norm="sum", admissible=["x + 2*y <= 6"], reset=BOX)))
    assert point.tau_star.crossing.exact == 3
    assert box.tau_star.crossing.exact == sympy.Rational(3, 2)


DISK_BOX = ["x >= -2", "x <= 1", "y >= 0", "y <= 2"]


@pytest.mark.parametrize("norm, tau", [("euclidean", 5 - SQRT13), ("max", sympy.Integer(1))])
def test_disk_from_a_box_the_farthest_vertex(norm, tau, spec_text):
    model = model_of(spec_text(**TIMING, norm=norm, admissible=["(x - 1)**2 + y**2 <= 25"], reset=DISK_BOX))
    q = derive(model)
    assert same(q.tau_star.crossing.exact, tau)
    assert same(q.tau_robust.crossing.exact, tau - sympy.Rational(1, 5))


OUTSIDE_BOX = ["x >= 2", "x <= 3", "y >= 0", "y <= 1"]


@pytest.mark.parametrize(
    "admissible, reset, norm",
    [
        ("(x - 1)**2 + y**2 <= 25", DISK_BOX, "euclidean"),
        ("(x - 1)**2 + y**2 <= 25", DISK_BOX, "max"),
        ("x**2 + y**2 >= 1", OUTSIDE_BOX, "euclidean"),
        ("x**2 >= 1", OUTSIDE_BOX, "euclidean"),
    ],
)
def test_the_curved_shapes_from_a_box_are_proved(admissible, reset, norm, run_check, spec_text):
    """The brackets from a free reset of the set, and the trigger, proved by the solver."""
    report = run_check(spec_text(**TIMING, norm=norm, admissible=[admissible], reset=reset), timeout_s=60)
    found = verdicts(report)
    for oid in ("horizon.continuous", "horizon.sampled", "horizon.trigger"):
        assert found[oid] is Verdict.PROVED, (oid, report.results)


def test_outside_a_disk_the_nearest_reset(spec_text):
    model = model_of(spec_text(**TIMING, admissible=["x**2 + y**2 >= 1"], reset=OUTSIDE_BOX))
    assert derive(model).tau_star.crossing.exact == 1


def test_the_pair_past_tau_star_is_a_checked_witness(spec_text, backend):
    """Just past tau* = 3/2 (sum norm) some reset of the box and some drift leave A: the solver's
    pair re-checks exactly, its reset is in the box and its end point is outside A."""
    model = model_of(spec_text(**TIMING, norm="sum", admissible=["x + 2*y <= 6"], reset=BOX))
    piece = model.pieces[0]
    late = sympy.Rational(3, 2) + sympy.Rational(1, 10**9)
    query = reach_from_reset(model, piece.modulus(late), (piece.expr,), "past tau*", "sat")
    answer = backend.solve(query, 60)
    assert answer.status == "sat"
    decision = decide(query.formula, model_values(answer, query.variables))
    assert decision.witness is not None
    start = decision.witness.point(model.symbols)
    assert all(c.expr.subs(dict(zip(model.symbols, start))) >= 0 for c in model.reset_set)
    assert (
        reach_from_reset(model, piece.modulus(sympy.Rational(3, 2)), (piece.expr,), "at tau*", "sat").formula.xreplace(
            dict(decision.witness.values)
        )
        is not sympy.true
    )


def test_a_model_that_fails_the_recheck_makes_the_horizon_unknown(spec_text):
    """A SAT answer whose reset lies outside the set is no witness: the outcome is unknown."""
    model = model_of(spec_text(**TIMING, norm="sum", admissible=["x + 2*y <= 6"], reset=BOX))
    piece = model.pieces[0]
    query = reach_from_reset(model, piece.modulus(sympy.Integer(2)), (piece.expr,), "past tau*", "sat")
    names = {s: smt_name(s) for s in query.variables}
    outside = Answer("sat", 0.0, "", "test", tuple((names[s], v) for s, v in zip(query.variables, ("5", "5", "0", "0"))))
    inside = dataclasses.replace(outside, model=tuple((names[s], v) for s, v in zip(query.variables, ("1", "1", "0", "2"))))
    for answer, verdict in ((outside, Verdict.UNKNOWN), (inside, Verdict.PROVED)):
        outcome = Outcome(Verdict.PROVED, answers=[answer])
        _confirm([query], outcome)
        assert outcome.verdict is verdict


def test_a_trigger_claim_just_past_the_true_one_is_refuted(run_check, spec_text):
    report = run_check(
        spec_text(**TIMING, norm="sum", admissible=["x + 2*y <= 6"], reset=BOX, claims={"trigger_time": "1.400000001"}),
        timeout_s=60,
    )
    assert verdicts(report)["claims.trigger_time"] is Verdict.REFUTED


@pytest.mark.parametrize(
    "reset, why",
    [
        (["x**2 + 4*y**2 <= 1"], "not linear"),  # an ellipse, not a ball of the norm (tests/semantics/test_reset_balls.py)
        (["x >= 0", "x <= -1"], "empty"),
    ],
)
def test_what_is_not_computed_says_why(reset, why, spec_text):
    model = model_of(spec_text(**TIMING, admissible=["x + 2*y <= 6"], reset=reset))
    with pytest.raises(InexactDistance, match=why):
        reset_sets.exit_time(model, model.pieces[0], sympy.Integer(0))
    assert derive(model).tau_star is None


@pytest.mark.parametrize(
    "box, tau",
    [
        (["x >= 2", "x <= 3", "y >= 0", "y <= 1"], sympy.Integer(1)),  # all above the slab, nearest x = 2
        (["x >= -5", "x <= -3", "y >= 0", "y <= 1"], sympy.Integer(2)),  # all below, nearest x = -3
    ],
)
def test_outside_a_slab_the_nearest_end(box, tau, spec_text):
    """x**2 >= 1 in 2-D is the complement of the open slab -1 < x < 1 (L = 1, Euclidean)."""
    assert derive(model_of(spec_text(**TIMING, admissible=["x**2 >= 1"], reset=box))).tau_star.crossing.exact == tau


def test_a_set_across_the_slab_has_a_reset_outside_a(spec_text):
    """A box meeting the open slab holds points outside A: tau* = 0, and the robust exit is not
    given a horizon (regeneration.axiom refutes the set with its own witness)."""
    model = model_of(spec_text(**TIMING, admissible=["x**2 >= 1"], reset=["x >= 0", "x <= 3", "y >= 0", "y <= 1"]))
    assert reset_sets.exit_time(model, model.pieces[0], sympy.Integer(0)).exact == 0
    with pytest.raises(InexactDistance, match="outside the robust region"):
        reset_sets.exit_time(model, model.pieces[0], model.radius(model.pieces[0]))


def test_a_shape_without_a_rule_says_why(spec_text):
    """An ellipse that is not a ball of the Euclidean norm has no exact erosion rule here."""
    model = model_of(spec_text(**TIMING, admissible=["x**2 + 4*y**2 <= 4"], reset=BOX))
    with pytest.raises(InexactDistance, match="no exact erosion rule"):
        reset_sets.exit_time(model, model.pieces[0], sympy.Integer(0))


@settings(max_examples=20, deadline=None, derandomize=True)
@given(
    st.sampled_from(["euclidean", "max", "sum"]),
    st.tuples(*[st.integers(-3, 3)] * 2).filter(lambda a: a != (0, 0)),
    st.integers(-2, 2),
    st.integers(1, 3),
    st.integers(-2, 2),
    st.integers(1, 3),
    st.integers(8, 20),
)
def test_the_set_horizon_is_the_least_corner_horizon(spec_text, norm, normal, x0, w, y0, h, offset):
    """Oracle: the minimum over the box's four corners of each corner's point horizon."""
    constraint = f"{normal[0]}*x + {normal[1]}*y + {offset} >= 0"
    box = [f"x >= {x0}", f"x <= {x0 + w}", f"y >= {y0}", f"y <= {y0 + h}"]
    points = [(cx, cy) for cx in (x0, x0 + w) for cy in (y0, y0 + h)]
    assume(min(normal[0] * cx + normal[1] * cy + offset for cx, cy in points) >= 2)  # inside the robust region
    got = derive(model_of(spec_text(**TIMING, norm=norm, admissible=[constraint], reset=box)))
    corners = [
        derive(model_of(spec_text(**TIMING, norm=norm, admissible=[constraint], reset={"x": cx, "y": cy}))) for cx, cy in points
    ]
    want = min((c.tau_star.crossing.exact for c in corners), key=lambda v: v.evalf(60))
    assert same(got.tau_star.crossing.exact, want)
    assert got.tau_dt == min(c.tau_dt for c in corners)


def test_a_latency_past_tau_dt_of_the_worst_reset_is_refuted_with_that_reset(run_check, spec_text):
    # gap >= 3 from [10, 20] at 8.5 m/s, dt 0.1, L_reg 0.5: r = 5.1, the robust region gap >= 8.1
    # is left from gap = 10 after 1.9/8.5 s, so tau_dt = 0.3 s < L_reg; the witness starts at 10
    report = run_check(spec_text(reset=["gap >= 10", "gap <= 20"], sample_period="0.1", latency="0.5"), timeout_s=60)
    latency = next(r for r in report.results if r.id == "regeneration.latency")
    assert latency.verdict is Verdict.REFUTED
    assert report.quantities.tau_dt == sympy.Rational(3, 10)
    assert "takes the reset gap = 10 to" in latency.summary
