"""The drift bound derived from polynomial dynamics, its proof, witness and claim."""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.cli import main as cli
from cips_verify.pipeline import check
from cips_verify.model.dynamics import bound_of
from cips_verify.obligations import Verdict
from cips_verify.report.quantities import quantities
from cips_verify.spec import load_spec, load_spec_text

ROOT = Path(__file__).resolve().parents[2]

EXAMPLES = {  # spec -> sup |DC f|, by hand in each spec's comments
    "v2v_kinematics": Fraction(17, 2),
    "uav_crosstrack": Fraction(9, 2),
    "pendulum_energy": Fraction(4),
}


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_examples_prove_with_the_derived_bound_and_its_witness(name, backend):
    report = check(load_spec(str(ROOT / "specs" / f"{name}.yaml")), backend, 30.0)
    assert report.verdict is Verdict.PROVED
    found = quantities(report)["drift_bound"]
    assert Fraction(found["exact"]) == EXAMPLES[name]
    assert [Fraction(end["exact"]) for end in found["bracket"]] == [EXAMPLES[name]] * 2
    assert found["used_as_drift"] is True
    assert report.model.pieces[0].drift.lipschitz == EXAMPLES[name]  # the derived bound is the drift
    bound = bound_of(report.spec)
    assert bound.problem.feasible(tuple(dict(bound.witness)[x.name] for x in bound.problem.variables))
    assert bound.problem.norm_value(tuple(dict(bound.witness)[x.name] for x in bound.problem.variables)) == EXAMPLES[name]
    result = next(r for r in report.results if r.id == "drift.dynamics")
    assert "exactly" in result.summary and {k for k, _ in result.witness} == set(found["witness"])


def _v2v(extra: str) -> str:
    return (ROOT / "specs" / "v2v_kinematics.yaml").read_text().replace("window: 100", "window: 100\n" + extra)


def test_understated_drift_beside_dynamics_is_refuted_with_the_witness(backend):
    report = check(load_spec_text(_v2v("drift: {lipschitz: 8.4}"), "v2v.yaml"), backend, 30.0)
    result = next(r for r in report.results if r.id == "drift.dynamics")
    assert result.verdict is Verdict.REFUTED
    values = {k: sympy.Rational(v) for k, v in result.witness}
    assert values["c!v_l"] - values["c!v_f"] > sympy.Rational(84, 10) or values["c!v_f"] - values["c!v_l"] > sympy.Rational(
        84, 10
    )
    assert quantities(report)["drift_bound"]["used_as_drift"] is False


def test_overstated_drift_beside_dynamics_is_proved(backend):
    report = check(load_spec_text(_v2v("drift: {lipschitz: 9}"), "v2v.yaml"), backend, 30.0)
    assert next(r for r in report.results if r.id == "drift.dynamics").verdict is Verdict.PROVED
    assert report.model.pieces[0].drift.lipschitz == 9


def _spec(flow: str, inputs: str, box: str = "", norm: str = "euclidean", coords: str = "[x]") -> str:
    return f"""cips: 1
name: random-dynamics
space: {{coordinates: {coords}, norm: {norm}}}
admissible: [x >= -1000]
dynamics:
  state: [x, y]
  inputs: {inputs}
  flow: {flow}
  operating: {{box: {box or "{x: [-1, 1], y: [-1, 1]}"}}}
timing: {{sample_period: 0.001, latency: 0.001}}
regeneration: {{reset: {{x: 0}}}}
window: 10
"""


coefficient = st.fractions(min_value=-5, max_value=5, max_denominator=8)


@settings(max_examples=25, deadline=None)
@given(a=coefficient, b=coefficient, c=coefficient, u=st.fractions(min_value=0, max_value=3, max_denominator=4))
def test_linear_dynamics_bracket_contains_the_closed_form(a, b, c, u):
    """dx/dt = a x + b y + c u over |x|, |y| <= 1, |u| <= U: sup |.| = |a| + |b| + |c| U (a vertex)."""
    text = _spec(f"{{x: '{a}*x + {b}*y + {c}*v', y: '0'}}", f"{{v: [{-u}, {u}]}}")
    bound = bound_of(load_spec_text(text))
    truth = abs(a) + abs(b) + abs(c) * u
    assert sympy.Rational(bound.lower.p, bound.lower.q) <= truth <= bound.upper
    assert bound.exact  # a multilinear polynomial is extreme at a corner, where the bound closes


@pytest.mark.slow
@settings(max_examples=25, deadline=None)
@given(
    a=st.fractions(min_value=Fraction(1, 4), max_value=4, max_denominator=8),
    m=st.fractions(min_value=-3, max_value=3, max_denominator=8),
)
def test_quadratic_dynamics_bracket_contains_the_closed_form(a, m):
    """dx/dt = -a (x - m)^2 + 1 over x in [-4, 4]: the range is [1 - a (4 + |m|)^2, 1], so
    sup |.| = max(1, a (4 + |m|)^2 - 1), whether or not the maximum 1 sits inside the box."""
    text = _spec(f"{{x: '-{a}*(x - ({m}))**2 + 1', y: '0'}}", "{}", "{x: [-4, 4], y: [0, 0]}")
    bound = bound_of(load_spec_text(text))
    truth = max(Fraction(1), a * (4 + abs(m)) ** 2 - 1)
    assert bound.lower <= truth <= bound.upper
    assert bound.upper - bound.lower <= Fraction(1, 10**3) or bound.exact


@pytest.mark.parametrize("norm, truth", [("max", 3), ("sum", 5), ("euclidean", sympy.sqrt(13))])
def test_two_dimensional_rate_in_the_space_norm(norm, truth):
    """C = (x, y), dx/dt = 3 v, dy/dt = 2 w with |v|, |w| <= 1: |(3, 2)| in each norm."""
    text = (
        _spec("{x: '3*v', y: '2*w'}", "{v: [-1, 1], w: [-1, 1]}", coords="[x, y]", norm=norm)
        .replace("reset: {x: 0}", "reset: {x: 0, y: 0}")
        .replace("[x >= -1000]", "[x >= -1000, y >= -1000]")
    )
    bound = bound_of(load_spec_text(text))
    assert sympy.simplify(bound.upper - truth) == 0 and bound.exact


BAD = [
    ("dynamics:\n  state: [gap, v]\n  flow: {gap: v, v: a}\n  inputs: {a: [-1, 1]}\n  speed: 3\n", "unknown key 'speed'"),
    ("dynamics:\n  state: [gap, v]\n  flow: {gap: 'sqrt(v)', v: a}\n  inputs: {a: [-1, 1]}\n", "sqrt"),
    ("dynamics:\n  state: [gap, v]\n  flow: {gap: v, v: a}\n  inputs: {a: [-1]}\n", "expected [lo, hi]"),
    ("dynamics:\n  state: [gap, v]\n  flow: {gap: v, v: a}\n  inputs: {a: [-1, 1]}\n", "does not bound"),
]


@pytest.mark.parametrize("section, message", BAD)
def test_bad_dynamics_is_one_located_error_with_exit_3(tmp_path, capsys, section, message):
    text = (
        (ROOT / "specs" / "v2v_platoon.yaml")
        .read_text()
        .replace("drift:\n  lipschitz: 8.5          # m/s, worst-case closing speed\n", section)
    )
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    assert cli.main(["check", str(path)]) == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0] and f"{path}:" in err[0]
    assert err[0].split(f"{path}:")[1].split(":")[0].isdigit()
