"""The kernel's distance on the line (kernel/line.py): from a point to where a polynomial is
negative, by Sturm sequences over the rationals, never above the true distance and equal to it
when the root it ends at is rational; sympy's exact solution of p < 0 is the oracle.

With it the kernel re-derives the trigger of a 1-D SOS spec by itself: the corpus quartic
(tau* = 5 s exactly, trigger 4.9 s on the grid) was UNDECIDED, its certified SOS bracket from
4.999999 s alone; a forged later trigger is refused."""

from __future__ import annotations

import copy
import json
from fractions import Fraction

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_kernel import line
from cips_kernel.judge import judge

from .conftest import ROOT, check_here, obligation, resign

X = sympy.Symbol("x", real=True)
QUARTIC = ROOT / "tests" / "corpus" / "nonconvex_quartic.yaml"


def _distance(p: sympy.Expr, x0: Fraction) -> sympy.Expr | None:
    """inf{|x - x0| : p(x) < 0} from sympy's exact real roots (CRootOf) and p's sign at a
    rational point of each gap between them (None: p is never negative)."""
    roots = sorted(set(sympy.Poly(p, X).real_roots()), key=lambda r: r.evalf(60))
    values = [sympy.Rational(str(r.evalf(60))) for r in roots]
    points = (
        ([values[0] - 1] if values else [sympy.Integer(0)])
        + [(a + b) / 2 for a, b in zip(values, values[1:])]
        + ([values[-1] + 1] if values else [])
    )
    point, ends = sympy.Rational(x0.numerator, x0.denominator), [None, *roots, None]
    found = []
    for k, t in enumerate(points):
        if p.subs(X, t) >= 0:
            continue
        left, right = ends[k], ends[k + 1]
        found.append(point - right if right is not None and right <= point else left - point)
    return min(found, key=lambda d: d.evalf(60)) if found else None


@given(
    st.lists(st.integers(-6, 6), min_size=2, max_size=5).filter(lambda c: c[-1] != 0),
    st.lists(st.integers(-3, 3), max_size=2),
    st.fractions(-4, 4, max_denominator=4),
)
def test_the_distance_is_never_above_the_true_one_and_exact_at_a_rational_root(coefficients, rational_roots, x0):
    """p = (a polynomial) * prod (x - r) over a few rational roots, so exact roots do occur."""
    p = sympy.expand(sum(c * X**i for i, c in enumerate(coefficients)) * sympy.prod([X - r for r in rational_roots]))
    poly = {(int(m[0]),): Fraction(int(c.p), int(c.q)) for m, c in sympy.Poly(p, X).terms()}
    found = line.lower(poly, x0)
    if p.subs(X, sympy.Rational(x0.numerator, x0.denominator)) < 0:
        assert found is None
        return
    true = _distance(p, x0)
    if true is None:
        assert found is None
        return
    assert found is not None and sympy.Rational(found.numerator, found.denominator) <= true
    assert true - sympy.Rational(found.numerator, found.denominator) < sympy.Rational(1, 10**20)
    if true.is_Rational:
        assert sympy.Rational(found.numerator, found.denominator) == true


@pytest.mark.parametrize(
    "coefficients, x0, wanted",
    [
        ({4: -1, 2: 5, 0: -4}, Fraction(3, 2), Fraction(1, 2)),  # -(x^2 - 1)(x^2 - 4) >= 0 from 1.5: both ends 0.5 away
        ({4: -1, 2: 5, 0: -4}, Fraction(1), Fraction(0)),  # on the boundary: p < 0 just left of 1
        ({3: 1, 2: -2, 1: 1}, Fraction(1, 2), Fraction(1, 2)),  # x (x - 1)^2 >= 0: the double root 1 is no exit
        ({2: 1}, Fraction(1), None),  # x^2 >= 0 is never violated
    ],
)
def test_hand_derived_distances(coefficients, x0, wanted):
    assert line.lower({(k,): Fraction(v) for k, v in coefficients.items()}, x0) == wanted


@pytest.fixture(scope="module")
def quartic(tmp_path_factory):
    out = tmp_path_factory.mktemp("quartic")
    run = check_here("check", str(QUARTIC), "--certificate", str(out / "q.json"), "--timeout", "60")
    assert run.returncode == 0, run.stdout + run.stderr
    return json.loads((out / "q.json").read_text())


@pytest.mark.slow
def test_the_quartic_trigger_is_re_derived_and_a_later_one_refused(quartic):
    verdict = judge(quartic, QUARTIC.read_text())
    assert not verdict.refused and not verdict.undecided, verdict
    assert "horizon.trigger" in verdict.rederived
    forged = copy.deepcopy(quartic)
    forged["body"]["quantities"]["trigger_time"].update(exact="99/20")  # 4.95 s: lands at 5.05 s, after tau* = 5
    obligation(forged, "horizon.trigger")  # the obligation itself stays as written
    refused = {s for s, _ in judge(resign(forged), QUARTIC.read_text()).refused}
    assert "quantities.trigger_time" in refused, refused
