"""Implied halfspaces left out (model/redundant.py, kernel/redundant.py) and own drifts the kernel
does not read.

check proves a spec on A's binding constraints when a parallel, tighter halfspace implies the
rest; the kernel leaves out the same ones by its own reading. Tried as a forger would: a
certificate's region with a looser face, or a tau* from the looser face, is refused; a spec
whose faces carry their own drifts keeps every face. And an entry whose own drift the kernel
cannot read is never judged with the spec's drift (it was: a true certificate failed and a
forged one with the spec's horizon would have re-verified)."""

from __future__ import annotations

import copy
import json
from fractions import Fraction

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.foundation.errors import SpecError
from cips_kernel import redundant as kernel_redundant
from cips_kernel.judge import judge
from cips_kernel.poly import evaluate
from cips_kernel.reader import read
from cips_verify.model import build
from cips_verify.spec import load_spec_text

from .conftest import check_here, resign

SPEC = """cips: 1
name: faces
space: {{coordinates: [x, y], norm: {norm}}}
admissible: [{admissible}]
drift: {{lipschitz: 1}}
timing: {{sample_period: 0.1, latency: 0.1}}
regeneration: {{reset: {{x: 0, y: 0}}}}
window: 100
"""
# the square |x|, |y| <= 10 written with looser copies of its faces (scaled, shifted outward)
SQUARE = ["x <= 10", "-x <= 10", "y <= 10", "-y <= 10"]
LOOSE = ["2*x <= 21", "3*x <= 30", "-5*y <= 50.5", "x/2 >= -6", "y <= 10"]  # the last repeats a face: left out too

face = st.tuples(st.integers(-2, 2), st.integers(-2, 2), st.fractions(-5, 5, max_denominator=4)).filter(lambda f: f[:2] != (0, 0))


def spec_text(faces: list[str], norm: str = "euclidean") -> str:
    return SPEC.format(admissible=", ".join(f"'{f}'" for f in faces), norm=norm)


def kept_by_check(text: str) -> list[str]:
    return [p.constraint.text for p in build(load_spec_text(text)).pieces]


@given(st.lists(face, min_size=1, max_size=8))
def test_check_and_the_kernel_keep_the_same_faces_and_each_left_out_face_is_implied(faces):
    """Every face left out is implied by a kept one: g_left - lam g_kept is a constant >= 0 for
    a lam > 0 (checked exactly on the kernel's polynomials at three points)."""
    texts = [f"{a}*x + {b}*y + {c} >= 0" for a, b, c in faces]
    text = spec_text(texts)
    kept = kept_by_check(text)
    spec = read(text)
    reduced = kernel_redundant.binding(spec)
    assert [c.text for c in reduced.constraints] == kept
    points = [(Fraction(0), Fraction(0)), (Fraction(1), Fraction(0)), (Fraction(0), Fraction(1))]
    for c in spec.constraints:
        if c.text in kept:
            continue
        assert any(_implies(k.g, c.g, points) for k in reduced.constraints)


def _implies(kept, left, points) -> bool:
    """left = lam kept + d with lam > 0 and d >= 0, read off at the origin and the unit points."""
    at = [(evaluate(kept, p), evaluate(left, p)) for p in points]
    (k0, l0), (k1, l1), (k2, l2) = at
    steps = [(k1 - k0, l1 - l0), (k2 - k0, l2 - l0)]
    lam = next((ls / ks for ks, ls in steps if ks), None)
    if lam is None or lam <= 0 or any(ls != lam * ks for ks, ls in steps):
        return False
    return l0 - lam * k0 >= 0


def test_opposite_faces_are_both_kept_and_a_scaled_copy_is_left_out():
    assert kept_by_check(spec_text(["x <= 10", "x >= -10"])) == ["x <= 10", "x >= -10"]
    assert kept_by_check(spec_text(["2*x <= 20", "x <= 10"])) == ["2*x <= 20"]  # equal: the first stays
    assert kept_by_check(spec_text(["x <= 11", "3*x <= 30"])) == ["3*x <= 30"]


def test_own_drifts_a_domain_or_a_curve_keep_every_face():
    own = SPEC.format(norm="euclidean", admissible="'x <= 10', {constraint: 'x <= 11', drift: {lipschitz: 3}}")
    assert kept_by_check(own) == ["x <= 10", "x <= 11"]  # x <= 11 with w = 3h leaves first: it binds
    assert len(kernel_redundant.binding(read(own)).constraints) == 2
    domain = spec_text(["x <= 10", "x <= 11"]).replace("norm: euclidean", "norm: euclidean, domain: ['y >= -20']")
    assert kept_by_check(domain) == ["x <= 10", "x <= 11"]
    assert len(kernel_redundant.binding(read(domain)).constraints) == 2
    assert kept_by_check(spec_text(["x**2 + y**2 <= 100", "x <= 11"])) == ["x**2 + y**2 <= 100", "x <= 11"]


def _quantities(report: dict) -> dict:
    q = report["quantities"]
    return {k: q[k]["exact"] for k in ("tau_star", "tau_dt", "trigger_time", "min_inter_request")} | {
        "region": sorted(c["exact"] for c in q["robust_region"]["constraints"])
    }


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = tmp_path_factory.mktemp("redundant")
    paths = {}
    for key, faces in {"square": SQUARE, "loose": SQUARE + LOOSE}.items():
        for norm in ("euclidean", "max"):
            path = out / f"{key}_{norm}.yaml"
            path.write_text(spec_text(faces, norm).replace("name: faces", f"name: {key}_{norm}"))
            paths[key, norm] = path
    run = check_here(
        "check", *map(str, paths.values()), "--certificates", str(out / "c"), "--format", "json", "--output", str(out / "r.json")
    )
    assert run.returncode == 0, run.stdout + run.stderr
    reports = {r["spec"]["name"]: r for r in json.loads((out / "r.json").read_text())["reports"]}
    return paths, reports, {k: json.loads((out / "c" / f"{p.stem}.json").read_text()) for k, p in paths.items()}


@pytest.mark.slow
@pytest.mark.parametrize("norm", ["euclidean", "max"])
def test_looser_copies_change_no_quantity_and_the_certificate_re_derives_in_full(written, norm):
    """By hand: the square's faces at distance 10 from the reset, r = 0.2 under either norm
    (|a|_* = 1 for a unit face), tau* = 10 s, tau_dt = 9.9 s, trigger 9.9 s."""
    paths, reports, certificates = written
    loose, square = reports[f"loose_{norm}"], reports[f"square_{norm}"]
    assert _quantities(loose) == _quantities(square)
    assert _quantities(square)["tau_star"] == "10" and _quantities(square)["tau_dt"] == "99/10"
    verdict = judge(certificates["loose", norm], paths["loose", norm].read_text())
    assert not verdict.refused and not verdict.undecided, verdict
    assert len(verdict.rederived) == 11


@pytest.mark.slow
@pytest.mark.parametrize(
    "edit, statement",
    [
        # the robust region with a looser face's erosion in place of the binding one
        (lambda q: q["robust_region"]["constraints"][0].update(exact="-x + 10.3 >= 0"), "quantities.robust_region"),
        # tau* from the looser copy 2x <= 21 (10.5 s), as if the binding face had been left out
        (lambda q: q["tau_star"].update(exact="21/2"), "quantities.tau_star"),
    ],
)
def test_a_certificate_built_on_a_looser_face_is_refused(written, edit, statement):
    paths, _, certificates = written
    forged = copy.deepcopy(certificates["loose", "euclidean"])
    edit(forged["body"]["quantities"])
    refused = judge(resign(forged), paths["loose", "euclidean"].read_text()).refused
    assert statement in [s for s, _ in refused], refused


def test_an_own_drift_the_kernel_does_not_read_is_never_the_specs():
    """x >= -10 with its own w(h) = min(2h, 3h) (= 2h): check gives tau* = 5 s from it. The kernel
    reads no min, so it must not derive tau* = 10 s with the spec's w(h) = h: it builds no
    statement from that drift, and the horizons are not re-derived (never a pass)."""
    text = SPEC.format(norm="euclidean", admissible="'x <= 10', {constraint: 'x >= -10', drift: {modulus: 'min(2*h, 3*h)'}}")
    spec = read(text)
    assert spec.constraints[1].own and spec.constraints[1].drift is None and spec.several_drifts
    from cips_kernel.statements import derive

    derived = derive(spec, {})
    assert derived.radii == [] and derived.decisions["horizon.continuous"].verdict is None
    assert sympy.Rational(5) == _check_tau(text)


def _check_tau(text: str) -> sympy.Expr:
    from cips_verify.quantities.derive import derive

    return derive(build(load_spec_text(text))).tau_star.crossing.exact


PROPERTY = """cips: 1
name: copies
space: {{coordinates: [x, y], norm: {norm}}}
admissible: [{admissible}]
drift: {{lipschitz: {lipschitz}}}
timing: {{sample_period: 0.1, latency: {latency}, takes_effect: {effect}}}
regeneration: {{reset: {{x: {rx}, y: {ry}}}}}
window: 100
claims: {{trigger_time: {claim}}}
"""


@pytest.mark.slow
@given(
    st.sampled_from(["euclidean", "max", "sum"]),
    st.lists(st.tuples(face, st.integers(1, 3), st.fractions(0, 2, max_denominator=4)), min_size=1, max_size=3),
    st.sampled_from(["1", "2", "1/2"]),
    st.sampled_from(["0.1", "0.25"]),
    st.sampled_from(["on_completion", "next_sample"]),
    st.fractions(-1, 1, max_denominator=2),
    st.fractions(-1, 1, max_denominator=2),
    st.sampled_from(["1", "1.5", "4"]),
)
def test_looser_parallel_copies_change_no_verdict_and_no_quantity(
    run_check, norm, faces, lipschitz, latency, effect, rx, ry, claim
):
    """A spec and the same spec with a looser parallel copy of each face (scaled by k, its
    offset grown by d >= 0) give the same verdict per obligation and the same quantities: the
    closed box |x|, |y| <= 5 keeps A bounded, the faces drawn cut it anywhere."""
    box = ["x <= 5", "x >= -5", "y <= 5", "y >= -5"]
    drawn = [f"{a}*x + {b}*y + {c} >= 0" for (a, b, c), _, _ in faces]
    copies = [f"{k * a}*x + {k * b}*y + {k * c + d} >= 0" for (a, b, c), k, d in faces]

    def run(admissible):
        text = PROPERTY.format(
            norm=norm,
            admissible=", ".join(f"'{f}'" for f in admissible),
            lipschitz=lipschitz,
            latency=latency,
            effect=effect,
            rx=rx,
            ry=ry,
            claim=claim,
        )
        try:
            report = run_check(text)
        except SpecError as refused:  # a latency past tau*: refused alike, with the same message
            return str(refused)
        q = report.quantities
        return (
            [(r.id, r.verdict) for r in report.results],
            (q.radii[0], q.tau_star and q.tau_star.crossing.exact, q.tau_dt, q.trigger_time),
            sorted(map(str, (_unit(e, report.model.symbols) for e in q.robust_region or ()))),
        )

    plain, padded = run(box + drawn), run(copies[::-1] + box + drawn)  # copies first: a later face is kept
    assert padded == plain


def _unit(e: sympy.Expr, symbols) -> sympy.Expr:
    """A face a.x + b >= 0 divided by |a_j| (its first non-zero coefficient): a constraint and
    its positive multiples print alike, so robust regions compare as sets."""
    first = next(c for c in (e.coeff(s) for s in symbols) if c != 0)
    return sympy.expand(e / abs(first))
