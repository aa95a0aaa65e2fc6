"""Weighted norms |x|_W = sqrt(x' W x) in the kernel (Def 3.1(2), Def 3.2): W symmetric positive
definite by exact pivots (Sylvester), the dual norm sqrt(a' W^-1 a) of a halfspace's normal, the
norm's own balls and their complements, each against sympy; then certificates of the weighted
specs of tests/certificates/specs/ written by `check` and held against the kernel end to end.
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import pytest
import sympy
from hypothesis import assume, given
from hypothesis import strategies as st

from cips_kernel import format as fmt
from cips_kernel import recheck
from cips_kernel import shapes, statements
from cips_kernel.judge import judge
from cips_kernel.expressions import constraint
from cips_kernel.reader import read

from .conftest import ROOT, cli, resign

HERE = ROOT / "tests" / "certificates" / "specs"
WEIGHTED = ("weighted_tilted.yaml", "weighted_obstacle.yaml")
entry = st.integers(-4, 4)


def rational(q: Fraction) -> sympy.Rational:
    return sympy.Rational(q.numerator, q.denominator)


@st.composite
def symmetric(draw, n: int | None = None) -> tuple[tuple[Fraction, ...], ...]:
    n = n or draw(st.integers(1, 3))
    upper = {(i, j): Fraction(draw(entry)) for i in range(n) for j in range(i, n)}
    return tuple(tuple(upper[min(i, j), max(i, j)] for j in range(n)) for i in range(n))


@st.composite
def definite(draw) -> tuple[tuple[Fraction, ...], ...]:
    """B'B + I: positive definite by construction."""
    n = draw(st.integers(1, 3))
    b = sympy.Matrix(n, n, [draw(entry) for _ in range(n * n)])
    m = b.T * b + sympy.eye(n)
    return tuple(tuple(Fraction(int(m[i, j])) for j in range(n)) for i in range(n))


def is_definite(w) -> bool:
    d = shapes.pivots(w)
    return d is not None and len(d) == len(w) and d[-1] > 0


@given(symmetric())
def test_positive_definiteness_is_sylvesters_criterion(w):
    m = sympy.Matrix([[rational(v) for v in row] for row in w])
    assert is_definite(w) == all(m[:k, :k].det() > 0 for k in range(1, len(w) + 1)) == m.is_positive_definite


@pytest.mark.parametrize(
    "w",
    [
        ((Fraction(1), Fraction(2)), (Fraction(3), Fraction(1))),  # not symmetric
        ((Fraction(1), Fraction(0)),),
    ],
)  # not square
def test_a_matrix_that_is_not_square_and_symmetric_has_no_pivots(w):
    assert shapes.pivots(w) is None


@given(definite(), st.data())
def test_the_dual_norm_is_sqrt_of_a_w_inverse_a(w, data):
    a = [Fraction(data.draw(entry)) for _ in w]
    assume(any(a))
    text = "".join(f" + {v}*x{i}" for i, v in enumerate(a))
    spec = read(_spec("[" + ", ".join(f"x{i}" for i in range(len(w))) + "]", w, f"0{text} <= 1"))
    m, vector = sympy.Matrix([[rational(v) for v in row] for row in w]), sympy.Matrix([rational(v) for v in a])
    want = sympy.sqrt((vector.T * m.inv() * vector)[0, 0])
    got = shapes.dual(a, spec)
    assert (
        sympy.expand(
            rational(got) - want
            if isinstance(got, Fraction)
            else rational(got.a) + rational(got.b) * sympy.sqrt(rational(got.m)) - want
        )
        == 0
    )


@given(definite(), st.data())
def test_a_ball_of_the_norm_is_recognised_with_its_center_and_radius(w, data):
    n = len(w)
    names = tuple(f"x{i}" for i in range(n))
    center = [Fraction(data.draw(st.integers(-3, 3)), data.draw(st.integers(1, 3))) for _ in range(n)]
    rho2 = Fraction(data.draw(st.integers(1, 40)), data.draw(st.integers(1, 4)))
    lam = Fraction(data.draw(st.integers(1, 5)))
    inside = data.draw(st.booleans())
    quad = " + ".join(f"({w[i][j]})*(x{i} - ({center[i]}))*(x{j} - ({center[j]}))" for i in range(n) for j in range(n))
    g = constraint(f"{lam}*({quad}) {'<=' if inside else '>='} {lam * rho2}", names)
    matrix = [list(row) for row in w]
    assert shapes.ball(g, n, matrix) == (inside, center, rho2)
    identity = [[Fraction(int(i == j)) for j in range(n)] for i in range(n)]
    if any(matrix[i][j] != matrix[0][0] * identity[i][j] for i in range(n) for j in range(n)):
        assert shapes.ball(g, n, identity) is None  # an ellipsoid is not a ball of the euclidean norm


def _spec(coordinates: str, w, constraint_text: str, name: str = "weighted") -> str:
    rows = ", ".join("[" + ", ".join(str(v) for v in row) + "]" for row in w)
    reset = ", ".join(f"{c}: 0" for c in coordinates.strip("[]").split(", "))
    return (
        f"cips: 1\nname: {name}\nspace:\n  coordinates: {coordinates}\n  norm: {{weighted: [{rows}]}}\n"
        f"admissible: ['{constraint_text}']\ndrift: {{lipschitz: 1}}\n"
        f"timing: {{sample_period: 0.1, latency: 0.1}}\nregeneration:\n  reset: {{{reset}}}\nwindow: 10\n"
    )


@pytest.mark.parametrize("w, definite_", [([[2, 1], [1, 2]], True), ([[1, 2], [2, 1]], False), ([[0, 0], [0, 1]], False)])
def test_wellformed_space_is_re_derived_for_a_weight_matrix(w, definite_):
    spec = read(_spec("[x, y]", w, "x <= 1"))
    decision = statements.derive(spec, {}).decisions["wellformed.space"]
    assert decision.verdict == ("proved" if definite_ else "refuted"), decision.reason
    assert ("pivot" in decision.reason) and ("Sylvester" in decision.reason) == definite_


@pytest.fixture(scope="module")
def certificates(tmp_path_factory) -> dict[str, dict]:
    """The certificates `check` writes now for the weighted specs (its verdicts may be unknown where
    z3 times out: the kernel derives each statement itself, so the test does not depend on them)."""
    tmp = tmp_path_factory.mktemp("weighted")
    out = {}
    for name in WEIGHTED:
        path = tmp / name.replace(".yaml", ".json")
        spec = (HERE / name).relative_to(ROOT)
        written = cli("check", str(spec), "--timeout", "5", "--certificate", str(path))
        assert written.returncode in (0, 2), written.stdout + written.stderr
        out[name] = json.loads(path.read_text())
    return out


def _recheck(pair, certificate: dict, tmp_path: Path) -> recheck.RecheckReport:
    path = tmp_path / "weighted.json"
    path.write_text(fmt.dumps(certificate))
    return recheck.recheck(path, ROOT, 20.0, pair)


@pytest.mark.slow
@pytest.mark.parametrize("name", WEIGHTED)
def test_a_weighted_certificate_is_re_derived_in_full(certificates, pair, tmp_path, name):
    certificate = certificates[name]
    outcome = _recheck(pair, certificate, tmp_path)
    assert outcome.code == recheck.OK, outcome.findings
    assert set(outcome.rederived) == {ob["id"] for ob in certificate["obligations"]}
    assert outcome.solved == 0  # no solver asked: every statement decided by the kernel


@pytest.mark.slow
@pytest.mark.parametrize(
    "name, key, forged",
    [
        ("weighted_tilted.yaml", "tau_star", "3*sqrt(6) + 1/10"),
        ("weighted_tilted.yaml", "trigger_time", "3*sqrt(6)"),
        ("weighted_obstacle.yaml", "tau_star", "41/10"),
    ],
)
def test_a_forged_horizon_is_refused(certificates, pair, tmp_path, name, key, forged):
    certificate = json.loads(json.dumps(certificates[name]))
    certificate["body"]["quantities"][key]["exact"] = forged
    outcome = _recheck(pair, resign(certificate), tmp_path)
    assert outcome.code == recheck.REFUTED
    assert any(f.where == f"quantities.{key}" and "from the spec" in f.message for f in outcome.findings), outcome.findings


@pytest.mark.slow
@pytest.mark.parametrize(
    "name, old, new",
    [
        ("weighted_tilted.yaml", "-x - y - sqrt(6)/20 + 3 >= 0", "-x - y - sqrt(6)/40 + 3 >= 0"),  # the face moved by r/2
        ("weighted_tilted.yaml", "(3 - 3*sqrt(2)/40)**2", "(3 - 3*sqrt(2)/80)**2"),  # the ball shrunk by r/2
        ("weighted_obstacle.yaml", "121/100", "1"),  # the obstacle not grown
    ],
)
def test_a_forged_threshold_is_refused(certificates, pair, tmp_path, name, old, new):
    certificate = json.loads(json.dumps(certificates[name]))
    region = certificate["body"]["quantities"]["robust_region"]["constraints"]
    assert any(old in c["exact"] for c in region), region
    for c in region:
        c["exact"] = c["exact"].replace(old, new)
    outcome = _recheck(pair, resign(certificate), tmp_path)
    assert outcome.code == recheck.REFUTED
    assert "quantities.robust_region" in {f.where for f in outcome.findings}, outcome.findings


@pytest.mark.slow
def test_a_certificate_held_against_an_indefinite_weight_matrix_is_refused(certificates):
    text = (HERE / "weighted_obstacle.yaml").read_text().replace("[[4, 0], [0, 1]]", "[[4, 0], [0, -1]]")
    verdict = judge(certificates["weighted_obstacle.yaml"], text)
    assert any(where == "wellformed.space" and "not positive definite" in why for where, why in verdict.refused)
    assert "erosion.soundness" not in verdict.rederived  # no norm: no erosion rule
