"""Per-constraint drift (correction E5) in `drift.trajectory`, and moduli that are undefined.

A constraint's own drift bounds what that constraint reads: C's change on its coordinates, in
the quotient norm (the norm of the change alone for max, sum and diagonal norms). With
c1 >= 0 at L 0.5 and c2 <= 5 at L 3 (max norm), C(s) = (1 - s/2, 3s) moves each coordinate at
exactly its own bound: proved. 1e-9 faster in either coordinate: refuted, with a witness
interval re-checked exactly here. The top-level drift still bounds the whole vector.

Weighted M = [[2, 1], [1, 1]]: the quotient norm of x alone is |v_x| / sqrt((M^-1)_xx) = |v_x|
((M^-1)_xx = 1), which is how far the face x >= 0 moves under a ball of radius r (r times
sqrt(a' M^-1 a) = r). x = 10 - 2s at L 2 is exactly at the bound (the norm restricted to x,
sqrt(2)|v_x|, would call it too fast).
"""

from __future__ import annotations

from fractions import Fraction as F

import pytest
import sympy

from cips_verify.foundation.errors import SpecError
from cips_verify.obligations import Verdict
from cips_verify.spec import load_spec_text

S = sympy.Symbol("s", real=True)
EPS = "0.000000001"


def composition(spec_text, c1: str, c2: str, top: dict | None = None) -> str:
    return spec_text(
        coordinates=["c1", "c2"],
        norm="max",
        drift=top,
        admissible=[
            {"constraint": "c1 >= 0", "drift": {"lipschitz": "0.5"}},
            {"constraint": "c2 <= 5", "drift": {"lipschitz": 3}},
        ],
        sample_period="0.1",
        latency="0.05",
        reset={"c1": 1, "c2": 0},
        trajectory={"c1": c1, "c2": c2},
        window=2,
    )


def trajectory_result(report):
    (r,) = [r for r in report.results if r.id == "drift.trajectory"]
    return r


def test_each_coordinate_at_its_own_bound_is_proved(run_check, spec_text):
    assert trajectory_result(run_check(composition(spec_text, "1 - s/2", "3*s"))).verdict is Verdict.PROVED


@pytest.mark.parametrize(
    "c1,c2,rate,index",
    [
        (f"1 - (0.5 + {EPS})*s", "3*s", F(1, 2), 0),
        ("1 - s/2", f"(3 + {EPS})*s", F(3), 1),
    ],
    ids=["c1 too fast", "c2 too fast"],
)
def test_one_part_in_a_billion_above_is_refuted_with_a_witness(c1, c2, rate, index, run_check, spec_text):
    r = trajectory_result(run_check(composition(spec_text, c1, c2)))
    assert r.verdict is Verdict.REFUTED
    w = {k: sympy.Rational(v) for k, v in r.witness}
    s1, s2 = w["s1"], w["s2"]
    assert 0 <= s1 < s2 <= 2
    component = sympy.sympify(c1 if index == 0 else c2, locals={"s": S})
    moved = abs(component.subs(S, s2) - component.subs(S, s1))
    assert moved > sympy.Rational(rate) * (s2 - s1)


def test_the_top_level_drift_bounds_the_whole_vector(run_check, spec_text):
    common = dict(coordinates=["x", "y"], admissible=["x >= 0"], lipschitz=1, reset={"x": 10, "y": 0}, window=2)
    at_bound = run_check(spec_text(**common, trajectory={"x": "10 - s", "y": "0"}))
    assert trajectory_result(at_bound).verdict is Verdict.PROVED
    # y is not read by any constraint, but the top-level bound is on |C(t) - C(s)|
    sideways = run_check(spec_text(**common, trajectory={"x": "10 - s", "y": f"{EPS}*s"}))
    assert trajectory_result(sideways).verdict is Verdict.REFUTED


def test_a_weighted_norm_uses_the_quotient_norm(run_check, spec_text):
    def spec(rate: str) -> str:
        return spec_text(
            coordinates=["x", "y"],
            norm={"weighted": [[2, 1], [1, 1]]},
            drift=None,
            admissible=[{"constraint": "x >= 0", "drift": {"lipschitz": 2}}],
            reset={"x": 10, "y": 0},
            trajectory={"x": f"10 - {rate}*s", "y": "5*s"},
            window=2,
        )

    assert trajectory_result(run_check(spec("2"))).verdict is Verdict.PROVED
    assert trajectory_result(run_check(spec(f"(2 + {EPS})"))).verdict is Verdict.REFUTED


# -- moduli undefined somewhere on [0, inf): refused with file:line:col, never a traceback -------

UNDEFINED = [
    "sqrt(h - 1)",
    "sqrt(h-2)",
    "sqrt(h - 1) + h",
    "max(h, sqrt(h - 1))",
    "abs(sqrt(h-1))",
    "sqrt(h**2 - 1)",
    "sqrt(-h)",
    "sqrt(1 - h)",
    "sqrt(h*(h-1))",
    "sqrt(sqrt(h+1) - 2)",
    "sqrt(h - h**2)",
]


@pytest.mark.parametrize("modulus", UNDEFINED)
def test_an_undefined_modulus_is_a_spec_error(modulus, spec_text):
    text = spec_text(drift={"modulus": modulus})
    with pytest.raises(SpecError) as caught:
        load_spec_text(text, "m.yaml")
    error = caught.value
    assert error.location is not None and error.location.file == "m.yaml"
    line = text.splitlines()[error.location.line - 1]
    assert modulus.split("(")[0] in line[error.location.column - 1 :]
    assert "undefined" in error.message and error.hint


@pytest.mark.parametrize("modulus", ["max(0.55*h, 0.95*sqrt(h))", "0.5*sqrt(h)", "sqrt(h + h**2)", "sqrt(abs(h - 1))"])
def test_a_defined_modulus_loads(modulus, spec_text):
    load_spec_text(spec_text(drift={"modulus": modulus}), "m.yaml")
