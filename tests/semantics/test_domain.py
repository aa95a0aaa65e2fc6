"""Horizons inside a domain (the semantics of time and domains): the worst case moves in the space, so tau*
is the time to reach the points of the domain outside A, not all of R^n's.

Hand-derived cases (L = 1 unless said, so tau* is a distance):
  - domain x >= 0, A = {y - x <= 1}, reset (0, 0): the nearest point of the domain outside A
    is (0, 1) under the Euclidean, max, sum and weighted diag(4, 1) norms alike (on the ray
    y = x + 1, x >= 0, every one of them is smallest at x = 0): tau* = 1. Without the domain
    it would be sqrt(2)/2, 1/2, 1 and 2/sqrt(5). With dt = L_reg = 0.1 the robust region is
    y - x <= 1 - 0.2 |(-1, 1)|_*, its nearest point in the domain (0, 1 - 0.2 |(-1, 1)|_*).
  - 1-D, domain x <= 10, A = {0 <= x <= 11}, reset 9: the upper face is never reached, so
    tau* = 9, binding x >= 0 (2 without the domain).
  - 1-D, domain e >= 0, A = {e <= 1.5}, reset 0: the domain is behind the reset, tau* = 1.5.
  - a disk (non-linear) whose reachable ball the domain does not cut: the exact rule stands;
    one it cuts: the nearest point of the circle inside the domain (tau* = 2 for the disk of
    radius 2 in x >= 0 from its centre); under the max norm, where the disk is not the norm's
    ball: unknown with the reason, never a bracket refuted by its own queries.
A property compares 2-D Euclidean cases with an oracle that enumerates the candidate nearest
points of the intersection of two half-planes in Fractions.
"""

from __future__ import annotations

from fractions import Fraction as F
from pathlib import Path

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.obligations import Verdict

HERE = Path(__file__).parent
SQRT2 = sympy.sqrt(2)


def verdicts(report) -> dict[str, Verdict]:
    return {r.id: r.verdict for r in report.results}


PLANE = dict(
    coordinates=["x", "y"],
    domain=["x >= 0"],
    admissible=["y - x <= 1"],
    lipschitz=1,
    sample_period="0.1",
    latency="0.1",
    reset={"x": 0, "y": 0},
)
# |(-1, 1)|_* per norm: the face of y - x <= 1 moves by r times it
NORMS = {"euclidean": SQRT2, "max": 2, "sum": 1, "weighted": sympy.sqrt(sympy.Rational(5, 4))}


def norm_spec(name: str):
    return {"weighted": [[4, 0], [0, 1]]} if name == "weighted" else name


@pytest.mark.slow
def test_the_issue_spec_file(run_check):
    report = run_check((HERE / "domain_half_plane.yaml").read_text(), source="domain_half_plane.yaml")
    assert report.quantities.tau_star.crossing.exact == 1
    assert report.verdict is Verdict.PROVED


@pytest.mark.slow
@pytest.mark.parametrize("norm", list(NORMS))
@pytest.mark.parametrize("takes_effect", [None, "next_sample"])
def test_half_plane_in_a_domain_every_norm(norm, takes_effect, run_check, spec_text):
    report = run_check(spec_text(**PLANE, norm=norm_spec(norm), takes_effect=takes_effect))
    q = report.quantities
    assert q.tau_star.crossing.exact == 1
    # relative to the domain, the nearest point of D outside A is the corner (0, 1), at distance 1
    # in every one of these norms, so the robust region is left at 1 - r = 4/5. Under the max norm
    # the corner rule (quadratic norms) does not apply: the R^n erosion, 1 - r * |(-1, 1)|_* = 3/5,
    # is kept as a sound under-approximation (flagged inexact, so it refutes nothing).
    r = sympy.Rational(1, 5)
    robust_distance = 1 - r * NORMS[norm] if norm == "max" else 1 - r
    assert robust_distance <= 1 - r
    assert sympy.simplify(q.tau_robust.crossing.exact - robust_distance) == 0
    dt = sympy.Rational(1, 10)
    assert q.tau_dt == dt * (sympy.floor(robust_distance / dt) + 1)
    assert q.trigger_time == sympy.Rational(9, 10)  # 1 - 0.1 either way: tau* is on the grid
    # nothing contradicts itself: every horizon and the trigger are proved
    v = verdicts(report)
    for oid in ("horizon.continuous", "horizon.sampled", "horizon.trigger", "regeneration.latency"):
        assert v[oid] is Verdict.PROVED, (oid, [r.summary for r in report.results if r.id == oid])


def test_an_unreachable_face_never_binds(run_check, spec_text):
    report = run_check(
        spec_text(coordinates=["x"], domain=["x <= 10"], admissible=["x >= 0", "x <= 11"], lipschitz=1, reset={"x": 9})
    )
    q = report.quantities
    assert q.tau_star.crossing.exact == 9 and q.tau_star.piece == 0
    assert q.tau_pieces[1].infinite
    assert verdicts(report)["horizon.continuous"] is Verdict.PROVED


def test_a_domain_behind_the_reset_changes_nothing(run_check, spec_text):
    report = run_check(
        spec_text(
            coordinates=["e"],
            domain=["e >= 0"],
            admissible=["e <= 1.5"],
            lipschitz=1,
            sample_period="0.1",
            latency="0.1",
            reset={"e": 0},
        )
    )
    assert report.quantities.tau_star.crossing.exact == sympy.Rational(3, 2)
    assert verdicts(report)["horizon.continuous"] is Verdict.PROVED


DISK = dict(
    coordinates=["x", "y"],
    admissible=["x**2 + y**2 <= 4"],
    lipschitz=1,
    sample_period="0.1",
    latency="0.1",
    reset={"x": 0, "y": 0},
)


def test_a_disk_whose_ball_the_domain_does_not_cut(run_check, spec_text):
    report = run_check(spec_text(**DISK, domain=["x >= -5"]))
    assert report.quantities.tau_star.crossing.exact == 2
    assert verdicts(report)["horizon.continuous"] is Verdict.PROVED


def test_a_disk_cut_by_the_domain_has_its_exact_horizon(run_check, spec_text):
    """x^2 + y^2 <= 4 in x >= 0 from the origin: every point of the circle is at 2, and the
    domain holds some ((2, 0), (0, +-2)), so tau* = 2 / L = 2; the robust region is the disk of
    radius 2 - 0.2 = 1.8 (the R^n erosion), left at 1.8, so tau_dt = 1.9 and the trigger 1.9."""
    report = run_check(spec_text(**DISK, domain=["x >= 0"]))
    q = report.quantities
    assert q.tau_star.crossing.exact == 2
    assert q.tau_robust.crossing.exact == sympy.Rational(9, 5)
    assert (q.tau_dt, q.trigger_time) == (sympy.Rational(19, 10), sympy.Rational(19, 10))
    assert all(v is Verdict.PROVED for k, v in verdicts(report).items() if k.startswith("horizon."))


def test_a_disk_cut_by_the_domain_under_the_max_norm_is_unknown_with_the_reason(run_check, spec_text):
    """Under the max norm the disk is not the norm's ball: the distance to it inside the domain
    has no exact rule here, so the horizons are unknown, never a bracket refuted."""
    report = run_check(spec_text(**DISK, domain=["x >= 0"], norm="max"))
    results = {r.id: r for r in report.results}
    assert report.quantities.tau_star is None
    assert results["horizon.continuous"].verdict is Verdict.UNKNOWN
    assert "domain" in results["horizon.continuous"].summary
    assert not any(r.verdict is Verdict.REFUTED for r in report.results if r.id.startswith("horizon."))


# -- the property: two half-planes in the Euclidean plane -----------------------------------------


def _project(p, a, b):
    """The point of the line a.y = b nearest to p (Fractions)."""
    t = (b - (a[0] * p[0] + a[1] * p[1])) / (a[0] ** 2 + a[1] ** 2)
    return (p[0] + t * a[0], p[1] + t * a[1])


def oracle_distance2(x0, domain, outside) -> F | None:
    """Squared distance from x0 to {domain.y >= da} n {outside.y >= oc} (the closure of the
    domain's part outside A = {outside.y <= oc}), by enumerating the
    candidates (x0 itself, its projections on each line, the lines' intersection); None if the
    set is empty."""
    (a, da), (c, oc) = domain, outside

    def inside(y):
        return a[0] * y[0] + a[1] * y[1] >= da and c[0] * y[0] + c[1] * y[1] >= oc

    det = a[0] * c[1] - a[1] * c[0]
    # the open part {domain} n {outside.y > oc} is empty only for opposite normals,
    # c = -k a with k > 0, when c.y = -k a.y <= -k da never exceeds oc
    if det == 0 and a[0] * c[0] + a[1] * c[1] < 0:
        k = -(c[0] / a[0] if a[0] != 0 else c[1] / a[1])
        if -k * da <= oc:
            return None
    candidates = [x0, _project(x0, a, da), _project(x0, c, oc)]
    if det != 0:
        candidates.append(((da * c[1] - a[1] * oc) / det, (a[0] * oc - da * c[0]) / det))
    feasible = [(y[0] - x0[0]) ** 2 + (y[1] - x0[1]) ** 2 for y in candidates if inside(y)]
    return min(feasible) if feasible else None


small = st.integers(-3, 3)


@pytest.mark.slow
@settings(max_examples=25)
@given(
    a=st.tuples(small, small).filter(any),
    c=st.tuples(small, small).filter(any),
    da=small,
    oc=small,
    lipschitz=st.sampled_from([F(1), F(2), F(1, 2)]),
)
def test_two_half_planes_against_the_oracle(a, c, da, oc, lipschitz, run_check, spec_text):
    # the reset (0, 0) lies in the domain and in A with some room: da <= -1, oc >= 1
    da, oc = min(da, -1), max(oc, 1)
    domain = f"{a[0]}*x + {a[1]}*y >= {da}"
    admissible = f"{c[0]}*x + {c[1]}*y <= {oc}"
    report = run_check(
        spec_text(
            coordinates=["x", "y"],
            domain=[domain],
            admissible=[admissible],
            lipschitz=lipschitz,
            sample_period="0.001",
            latency="0",
            reset={"x": 0, "y": 0},
        ),
        timeout_s=30,
    )
    d2 = oracle_distance2((F(0), F(0)), ((F(a[0]), F(a[1])), F(da)), ((F(c[0]), F(c[1])), F(oc)))
    tau = report.quantities.tau_star.crossing
    if d2 is None:
        assert tau.infinite
    else:
        assert sympy.simplify(tau.exact**2 - sympy.Rational(d2 / lipschitz**2)) == 0
    v = verdicts(report)
    assert v["horizon.continuous"] is Verdict.PROVED
