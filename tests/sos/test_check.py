"""`check` on the SOS specs: proved only with exact certificates that re-verify from their data."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import sympy

from cips_verify.pipeline import check
from cips_verify.obligations import Verdict
from cips_verify.sos.certificate import Certificate
from cips_verify.sos.verify import verify
from cips_verify.spec import load_spec, load_spec_text

SPECS = Path(__file__).resolve().parents[2] / "specs"
SOS_SPECS = ["cassini_peanut", "annulus_max_norm", "peanut_3d"]


def results(report) -> dict:
    return {r.id: r for r in report.results}


@pytest.mark.slow
@pytest.mark.parametrize("name", SOS_SPECS)
def test_sos_pieces_are_proved_by_certificates_that_reverify(name, backend):
    report = check(load_spec(SPECS / f"{name}.yaml"), backend, 5.0)
    by_id = results(report)
    assert by_id["erosion.sos"].verdict is Verdict.PROVED
    assert by_id["sampling.latency_safety"].verdict is Verdict.PROVED
    certified = [s for r in report.results if r.verdict is Verdict.PROVED for s in r.sent if s.certificate]
    assert certified, "a proved SOS piece must carry its certificate"
    for sent in certified:
        assert sent.status == "unsat"
        assert verify(Certificate.from_json(sent.certificate)), sent.name
    # the robust region is the certified inner set: its constraints are the certificate's region
    assert report.quantities.robust_region is not None
    assert all(sp.inner.certificate is not None for sp in report.quantities.sos)


def test_a_6d_ball_is_proved_well_under_a_second(backend):
    report = check(load_spec(SPECS / "ball_6d.yaml"), backend, 10.0)
    by_id = results(report)
    assert report.verdict is Verdict.PROVED
    assert by_id["erosion.soundness"].seconds < 0.5
    assert all(s.engine.startswith("exact certificate") for s in by_id["erosion.soundness"].sent)


SPEC = """cips: 1
name: quartic
space: {coordinates: [x, y]}
admissible: ["x**4 + y**4 <= 1"]
drift: {lipschitz: 1}
timing: {sample_period: 0.05, latency: 0.05}
regeneration: {reset: {x: 0, y: 0}}
window: 10
"""


def test_without_an_sos_key_the_piece_is_unknown_with_a_hint(backend):
    # x^4 - y^4 <= 1 holds the whole diagonal x = y: unbounded, so no box is derived by itself
    unbounded = SPEC.replace("x**4 + y**4 <= 1", "x**4 - y**4 <= 1")
    by_id = results(check(load_spec_text(unbounded, "quartic.yaml"), backend, 5.0))
    assert by_id["erosion.sos"].verdict is Verdict.UNKNOWN
    assert "sos: {degree: 4, box:" in by_id["erosion.sos"].summary
    assert "erosion.soundness" not in by_id  # no constraint with an exact rule


def test_a_bounded_quartic_takes_the_sos_path_without_a_key(backend):
    """x^4 + y^4 <= 16 lies in |x| <= 32^(1/4) ~ 2.378 (x^4 + y^4 >= (x^2 + y^2)^2 / 2). From the
    origin the nearest boundary points are (+-2, 0), (0, +-2) (on the circle of radius rho the
    largest x^4 + y^4 is rho^4, on an axis): tau* = 2 / 1 = 2 s, trigger 1.9 s."""
    text = SPEC.replace("x**4 + y**4 <= 1", "x**4 + y**4 <= 16").replace(
        "sample_period: 0.05, latency: 0.05", "sample_period: 0.1, latency: 0.1"
    )
    report = check(load_spec_text(text, "quartic.yaml"), backend, 10.0)
    assert results(report)["erosion.sos"].verdict is Verdict.PROVED
    assert report.quantities.trigger_time == sympy.Rational(19, 10)


@pytest.mark.slow
def test_an_irrational_radius_is_rounded_up_and_the_bound_proved(backend):
    text = SPEC.replace("drift: {lipschitz: 1}", 'drift: {modulus: "0.3*sqrt(h)"}') + "sos: {box: {x: [-1, 1], y: [-1, 1]}}\n"
    report = check(load_spec_text(text, "quartic.yaml"), backend, 5.0)
    (sp,) = report.quantities.sos
    assert sp.bound > 0 and not sp.radius.is_Rational
    sos = results(report)["erosion.sos"]
    assert sos.verdict is Verdict.PROVED, sos.summary
    assert "rounded up to" in sos.summary
    bounds = [s for s in sos.sent if ": r = " in s.name]
    assert bounds and all(s.status == "unsat" for s in bounds)


@pytest.mark.slow
def test_check_on_a_1d_spec_does_not_import_cvxpy_or_casadi():
    code = (
        "import sys; from cips_verify.cli.main import main; "
        f"main(['check', {str(SPECS / 'v2v_platoon.yaml')!r}, '--format', 'json', '--output', '/dev/null']); "
        "print(sorted(m for m in ('cvxpy', 'casadi', 'clarabel') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.stdout.strip().splitlines()[-1] == "[]", out.stderr


@pytest.mark.parametrize(
    "extra, message",
    [
        ("sos: {degree: 5, box: {x: [-1, 1], y: [-1, 1]}}", "not a supported SOS degree"),
        ("sos: {box: {x: [1, -1], y: [-1, 1]}}", "is empty or a point"),
        ("sos: {degre: 4, box: {x: [-1, 1], y: [-1, 1]}}", "Did you mean 'degree'"),
        ("sos: {box: {x: [-1, 1]}}", "missing required key 'y'"),
    ],
)
def test_the_sos_key_is_validated_with_locations(extra, message):
    from cips_verify.foundation.errors import SpecError

    with pytest.raises(SpecError) as info:
        load_spec_text(SPEC + extra + "\n", "quartic.yaml")
    assert message in str(info.value)
    assert str(info.value).startswith("quartic.yaml:9:")


def test_the_box_of_a_quartic_is_the_power_mean_bound_rounded_out():
    """x^4 + y^4 <= 16: the top form is at most -|x|^4 / 2 on the sphere (power mean), so the
    radius R solves 16 - R^4 / 2 = 0, R = 32^(1/4) = 2.3784..., rounded up to 2.38; the crude
    bound alone (x^4 + y^4 = |x|^4 - 2 x^2 y^2 bounded by +1) showed no box."""
    from cips_verify.model.shapes import bounding_box

    x, y = sympy.symbols("x y")
    assert bounding_box(16 - x**4 - y**4, (x, y)) == ((-sympy.Rational(238, 100), sympy.Rational(238, 100)),) * 2
