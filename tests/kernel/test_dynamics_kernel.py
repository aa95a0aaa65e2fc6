"""The kernel re-derives the drift bound of `dynamics:` specs (README "Dynamics"): the
rate DC(x) f from the spec's polynomials (against sympy's own differentiation), the upper end by
Bernstein coefficients on a cover it finds itself, the lower end at the certificate's witness;
a bound below the rate at its witness, a stated drift below the supremum, and a witness outside
the operating set are refused or leave the bound undecided; fresh certificates of the three
dynamics specs re-derive in full."""

from __future__ import annotations

import itertools
import json
from fractions import Fraction

import pytest
import sympy
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_kernel import dynamics, judge, reader
from cips_kernel.poly import evaluate

from .conftest import ROOT, SPECS, check_here

DYNAMICS_SPECS = ("pendulum_energy", "v2v_kinematics", "uav_crosstrack")
WITNESS = {"pendulum_energy": {"cs": "1", "sn": "0", "u": "1", "w": "-2"}}


def _spec(name: str, extra: str = "") -> reader.Spec:
    return reader.read((SPECS / f"{name}.yaml").read_text() + extra)


def _values(raw: dict[str, str]) -> dict[str, Fraction]:
    return {k: Fraction(v) for k, v in raw.items()}


@pytest.mark.parametrize("name", DYNAMICS_SPECS)
def test_the_rate_is_the_chain_rule_of_the_spec_polynomials(name):
    data = yaml.safe_load((SPECS / f"{name}.yaml").read_text())["dynamics"]
    spec = _spec(name)
    symbols = {n: sympy.Symbol(n) for n in spec.dynamics.names}
    flow = [sympy.sympify(str(data["flow"][x]), locals=symbols) for x in data["state"]]
    certificate = data.get("certificate") or {c: c for c in spec.coordinates}
    for c, got in zip(spec.coordinates, spec.dynamics.rate):
        cert = sympy.sympify(str(certificate[c]), locals=symbols)
        want = sympy.expand(sum(sympy.diff(cert, symbols[x]) * f for x, f in zip(data["state"], flow)))
        mine = sum(
            sympy.Rational(v.numerator, v.denominator) * sympy.Mul(*[symbols[n] ** e for n, e in zip(spec.dynamics.names, m)])
            for m, v in got.items()
        )
        assert sympy.expand(mine - want) == 0


box_side = st.tuples(st.fractions(-3, 3, max_denominator=4), st.fractions(Fraction(1, 4), 3, max_denominator=4))


@settings(max_examples=40, deadline=None)
@given(
    st.dictionaries(
        st.tuples(st.integers(0, 3), st.integers(0, 2)), st.fractions(-5, 5, max_denominator=6), min_size=1, max_size=5
    ),
    box_side,
    box_side,
    st.tuples(st.fractions(0, 1, max_denominator=5), st.fractions(0, 1, max_denominator=5)),
)
def test_bernstein_coefficients_enclose_the_polynomial_and_meet_it_at_the_corners(poly, side_x, side_y, t):
    box = ((side_x[0], side_x[0] + side_x[1]), (side_y[0], side_y[0] + side_y[1]))
    poly = {m: c for m, c in poly.items() if c} or {(0, 0): Fraction(1)}
    used = (0, 1)
    coefficients = dynamics.bernstein(poly, box, used)
    point = tuple(lo + (hi - lo) * s for (lo, hi), s in zip(box, t))
    assert min(coefficients) <= evaluate(poly, point) <= max(coefficients)
    degree = [max(m[i] for m in poly) for i in used]
    grid = list(itertools.product(*(range(d + 1) for d in degree)))
    for corner in itertools.product((0, 1), repeat=2):
        index = tuple(c * d for c, d in zip(corner, degree))
        at = tuple(box[i][c] for i, c in enumerate(corner))
        assert coefficients[grid.index(index)] == evaluate(poly, at)


def test_the_pendulum_bound_is_proved_from_both_ends():
    spec = _spec("pendulum_energy")
    bound = dynamics.derive(spec.dynamics, spec.norm, spec.weights, Fraction(4), _values(WITNESS["pendulum_energy"]), None)
    assert bound.value == 4 and bound.verdict == "proved" and bound.below is None


def test_a_bound_below_the_rate_at_its_witness_is_refused():
    spec = _spec("pendulum_energy")
    bound = dynamics.derive(spec.dynamics, spec.norm, spec.weights, Fraction(7, 2), _values(WITNESS["pendulum_energy"]), None)
    assert bound.value is None and bound.below is not None and "7/2" in bound.below


def test_a_larger_bound_or_a_witness_outside_the_operating_set_is_not_the_supremum():
    spec = _spec("pendulum_energy")
    larger = dynamics.derive(spec.dynamics, spec.norm, spec.weights, Fraction(5), _values(WITNESS["pendulum_energy"]), None)
    assert larger.value is None and larger.verdict == "proved"  # an upper end, but not shown to be the supremum
    outside = {**WITNESS["pendulum_energy"], "sn": "1/2"}  # cs^2 + sn^2 != 1: off the invariant
    moved = dynamics.derive(spec.dynamics, spec.norm, spec.weights, Fraction(4), _values(outside), None)
    assert moved.value is None


@pytest.mark.parametrize("stated, verdict", [("8", "refuted"), ("17/2", "proved"), ("9", "proved")])
def test_a_stated_drift_beside_the_dynamics_is_a_claim(stated, verdict):
    spec = _spec("v2v_kinematics", f"\ndrift:\n  lipschitz: {stated}\n")
    witness = {"a_f": "-6", "a_l": "-8", "gap": "20", "v_f": "39/2", "v_l": "28"}
    bound = dynamics.derive(spec.dynamics, spec.norm, spec.weights, Fraction(17, 2), _values(witness), Fraction(stated))
    assert bound.verdict == verdict


@pytest.mark.slow
@pytest.mark.parametrize("name", DYNAMICS_SPECS)
def test_fresh_dynamics_certificates_re_derive_in_full(tmp_path, name):
    path = tmp_path / f"{name}.json"
    done = check_here("check", str((SPECS / f"{name}.yaml").relative_to(ROOT)), "--certificate", str(path))
    assert done.returncode == 0, done.stdout + done.stderr
    certificate = json.loads(path.read_text())
    verdict = judge.judge(certificate, (SPECS / f"{name}.yaml").read_text())
    assert verdict.refused == [] and verdict.undecided == []
    assert {o["id"] for o in certificate["obligations"]} - {"wellformed.space"} <= set(verdict.rederived)
    assert "drift.dynamics" in verdict.rederived
    certificate["body"]["quantities"]["drift_bound"]["exact"] = str(
        Fraction(certificate["body"]["quantities"]["drift_bound"]["exact"]) * 9 / 10
    )
    forged = judge.judge(certificate, (SPECS / f"{name}.yaml").read_text())
    assert any(where == "quantities.drift_bound" for where, _ in forged.refused)
