"""Slabs and domains in the kernel (`shapes.slab`, `rules._halfspace`), as check erodes
them (model/shapes.py `Slab`, model/erosion.py `erode_in_domain`): a quadric that factors into two
parallel faces is a slab (both faces eroded by Hoelder) or a slab complement (the gap grown by
r ||a||_* on each side), exactly; a face the domain never lets the certificate violate is dropped
(Farkas over the domain's rows), one whose nearest direction recedes in the domain keeps the R^n
rule. Then certificates written by `check` at test time re-verify, and forged ones are refused."""

from __future__ import annotations

import copy
import json
from fractions import Fraction

import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from cips_kernel import rules, shapes
from cips_kernel.judge import judge
from cips_kernel.poly import evaluate
from cips_kernel.reader import read

from .conftest import ROOT, check_here, obligation, resign

HERE = ROOT / "tests" / "certificates" / "specs"
SPECS = {
    "slab": ROOT / "tests" / "corpus" / "slab_from_quadric.yaml",
    "complement": HERE / "slab_complement.yaml",
    "domain": HERE / "uav_domain_face.yaml",
}
PLANE = """cips: 1
name: plane
space: {{coordinates: [x, y], norm: max{domain}}}
admissible: [{admissible}]
drift: {{lipschitz: 1}}
timing: {{sample_period: 0.1, latency: 0.1}}
regeneration: {{reset: {{x: 0, y: 0}}}}
window: 10
"""
small = st.integers(-3, 3)
q = st.fractions(-4, 4, max_denominator=6)


def plane(admissible: str, domain: str = ""):
    return read(PLANE.format(admissible=admissible, domain=f", domain: [{domain}]" if domain else ""))


@given(small, small, st.integers(1, 3) | st.integers(-3, -1), q, q, q, q)
def test_a_quadric_that_factors_is_a_slab_whose_erosion_is_the_projection_of_the_ball(a, b, lam, t, width, x, y):
    """g = lam (t1 - a.x)(a.x - t2): under the max norm the r-ball projects onto a as
    [a.x - r ||a||_1, a.x + r ||a||_1], so x is in the share iff that interval lies in [t1, t2]
    (inside) or misses the open (t1, t2) (complement), decided here from the roots directly."""
    assume((a, b) != (0, 0) and width > 0)
    t1, t2 = t, t + width
    text = f"{lam}*({t1} - ({a}*x + {b}*y))*(({a}*x + {b}*y) - {t2}) >= 0"
    spec = plane(text)
    shape = shapes.slab(spec.constraints[0].g, 2)
    k = Fraction(a or b)  # the kernel's normal has its first non-zero entry 1
    assert shape is not None and shape.inside == (lam > 0) and shape.normal == [a / k, b / k]
    assert shape.middle == (t1 + t2) / (2 * k)
    r, size = Fraction(1, 5), abs(a) + abs(b)
    [share] = [rules.share(0, spec.constraints[0], r, spec, {})]
    p = Fraction(a) * x + b * y
    lo, hi = p - r * size, p + r * size
    wanted = t1 <= lo and hi <= t2 if lam > 0 else hi <= t1 or lo >= t2
    assert all(evaluate(poly, (x, y)) >= 0 for poly in share.polys) == wanted
    assert share.distance == (min(-t1, t2) if lam > 0 else max(t1, -t2)) / size  # from the reset (0, 0)


def test_a_quadric_that_does_not_factor_over_the_reals_is_no_slab():
    assert shapes.slab(plane("x**2 + 1 >= 0").constraints[0].g, 2) is None  # no real roots
    assert shapes.slab(plane("x**2 + y**2 <= 1").constraints[0].g, 2) is None  # rank two
    assert shapes.slab(plane("x**2 - y <= 1").constraints[0].g, 2) is None  # linear part not along a
    assert shapes.rule(read(SPECS["slab"].read_text()).constraints[0].g, read(SPECS["slab"].read_text()))[0] == "slab"


@given(small, small, q, small, small, q, small, small, q, q, q)
def test_a_face_dropped_in_the_domain_holds_on_the_domain(a, b, c, d1, e1, f1, d2, e2, f2, x, y):
    """Whenever `_never` drops a face, g >= 0 at every point of the domain (checked at a drawn one)."""
    assume((a, b) != (0, 0) and (d1, e1) != (0, 0) and (d2, e2) != (0, 0))
    spec = plane(f"{a}*x + {b}*y + {c} >= 0", f"{d1}*x + {e1}*y + {f1} >= 0, {d2}*x + {e2}*y + {f2} >= 0")
    inside = all(evaluate(row, (x, y)) >= 0 for row in spec.domain)
    if rules._never(spec.constraints[0].g, spec) and inside:
        assert evaluate(spec.constraints[0].g, (x, y)) >= 0


@pytest.mark.parametrize(
    "face, domain, never",
    [
        ("x + y >= -1", "x >= 0, y >= 0", True),  # two rows: 1*x + 1*y + 1
        ("x - y >= -1", "x >= 0, y >= 0", False),
        ("x >= -1", "x >= 0", True),
        ("x >= 1", "x >= 0", False),
    ],
)
def test_a_face_is_dropped_exactly_when_the_domain_never_violates_it(face, domain, never):
    spec = plane(face, domain)
    assert rules._never(spec.constraints[0].g, spec) is never
    s = rules.share(0, spec.constraints[0], Fraction(1, 5), spec, {})
    assert (s is not None and s.never) is never


def test_a_face_whose_nearest_direction_leaves_the_domain_is_not_re_derived():
    """x <= 1 in the domain x >= -5: the nearest direction +e_x recedes, so the R^n rule is exact;
    x + y >= -1 in the domain x >= 0: -sign(a) = (-1, -1) does not recede (check cuts the face)."""
    recedes = plane("x <= 1", "x >= -5")
    share = rules.share(0, recedes.constraints[0], Fraction(1, 5), recedes, {})
    assert share.polys == ({(0, 0): Fraction(4, 5), (1, 0): Fraction(-1)},) and share.distance == 1
    cut = plane("x + y >= -1", "x >= 0")
    assert rules.share(0, cut.constraints[0], Fraction(1, 5), cut, {}) is None


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = tmp_path_factory.mktemp("certs")
    run = check_here("check", *map(str, SPECS.values()), "--timeout", "30", "--certificates", str(out))
    assert run.returncode in (0, 1), run.stdout + run.stderr
    return {key: json.loads((out / f"{path.stem}.json").read_text()) for key, path in SPECS.items()}


@pytest.mark.slow
@pytest.mark.parametrize("key", sorted(SPECS))
def test_a_true_certificate_of_a_slab_or_a_domain_is_re_derived_in_full(written, key):
    verdict = judge(written[key], SPECS[key].read_text())
    assert not verdict.refused and not verdict.undecided, verdict
    assert {o["id"] for o in written[key]["obligations"] if o["verdict"] in ("proved", "refuted")} == set(verdict.rederived)


@pytest.mark.slow
@pytest.mark.parametrize(
    "key, edit, statement",
    [
        (
            "complement",
            lambda c: c["body"]["quantities"]["robust_region"]["constraints"][0].update(exact="(1.1 - x)*(-x - 1.1) >= 0"),
            "quantities.robust_region",
        ),
        ("complement", lambda c: c["body"]["quantities"]["tau_star"].update(exact="3"), "quantities.tau_star"),
        ("slab", lambda c: c["body"]["quantities"]["tau_dt"].update(exact="3/2"), "quantities.tau_dt"),
        # the R^n horizon of the dropped face e >= -1 (1 / 0.55), not the spec's
        ("domain", lambda c: c["body"]["quantities"]["tau_star"].update(exact="20/11"), "quantities.tau_star"),
        (
            "domain",
            lambda c: c["body"]["quantities"]["robust_region"]["constraints"].append({"exact": "e >= -0.7525"}),
            "quantities.robust_region",
        ),
        ("domain", lambda c: obligation(c, "regeneration.latency").update(verdict="refuted"), "regeneration.latency"),
    ],
)
def test_a_forged_slab_or_domain_certificate_is_refused(written, key, edit, statement):
    forged = copy.deepcopy(written[key])
    edit(forged)
    refused = judge(resign(forged), SPECS[key].read_text()).refused
    assert statement in [s for s, _ in refused], refused


def test_a_disk_cut_by_the_domain_has_no_exact_share(tmp_path):
    """tests/corpus/disk_in_strip.yaml: under the max norm the R^n vertex-rule erosion of the disk
    is empty, but relative to the strip |y| <= 0.1 the reset's ball is inside A. A share there
    would refute Axiom 1 for a true certificate (and accept a forged refutation): the kernel
    builds none, as check flags that erosion inexact."""
    spec = read((ROOT / "tests" / "corpus" / "disk_in_strip.yaml").read_text())
    assert rules.share(0, spec.constraints[0], Fraction(9, 10), spec, {}) is None
