"""A certificate states no number the kernel does not derive (the inventory in cips_kernel/format.py).

Each forgery is rebuilt from certificates/v2v_platoon.json and re-signed with the project's own
digest code (`resign`), as a forger who knows the format would; recheck must refuse it with one
line naming the quantity that does not follow from the spec.

The truth, by hand, for specs/v2v_platoon.yaml (gap >= 3, L = 8.5 m/s, dt = 0.3 s, L_reg = 0.1 s,
reset gap = 20 m): r = 8.5 * (0.3 + 0.1) = 17/5 m; the robust region gap >= 3 + 17/5 = 32/5;
tau* = (20 - 3) / 8.5 = 2 s, attained by the one constraint 'gap >= 3'; the closed loop's
shortest time between requests is 9/5 s (a figure the kernel does not derive, so it is not
part of a certificate any more).
"""

from __future__ import annotations

import copy
import json
from fractions import Fraction

import pytest

from cips_kernel import format as fmt
from cips_kernel import recheck

from .conftest import ROOT, check_here, load, resign


def _recheck(pair, certificate: dict, tmp_path) -> recheck.RecheckReport:
    path = tmp_path / "forged.json"
    path.write_text(fmt.dumps(resign(certificate)))
    return recheck.recheck(path, ROOT, 20.0, pair)


def _refused_at(pair, certificate: dict, tmp_path, where: str) -> str:
    outcome = _recheck(pair, certificate, tmp_path)
    assert outcome.code == recheck.REFUTED, outcome.findings
    lines = [f.message for f in outcome.findings if f.code == recheck.REFUTED and f.where == where]
    assert lines and all("\n" not in m and "does not follow from the spec" in m for m in lines), outcome.findings
    return lines[0]


def _quantities(certificate: dict) -> dict:
    return certificate["body"]["quantities"]


FORGERIES = {
    "min_inter_request": lambda q: q.update(min_inter_request={"exact": "100"}),
    "erosion_radius": lambda q: q.update(erosion_radius={"exact": "1/100"}),
    "robust_region": lambda q: q["robust_region"]["constraints"][0].update(text="gap >= 3.01"),
    "tau_star": lambda q: q["tau_star"].update(unit="min"),
    "erosion_radii": lambda q: q["erosion_radii"][0].update(unit="mm"),
}


@pytest.mark.parametrize("where", sorted(FORGERIES))
def test_a_field_the_kernel_does_not_derive_is_refused(pair, tmp_path, where):
    """min_inter_request 100 s (true 9/5), a lone erosion_radius 1/100 (true 17/5), the robust
    region's text 'gap >= 3.01' beside exact 32/5, units changed: none is derived by the kernel,
    so none may be stated."""
    certificate = load("v2v_platoon.json")
    FORGERIES[where](_quantities(certificate))
    assert "not a field of the format" in _refused_at(pair, certificate, tmp_path, f"quantities.{where}")


def test_the_binding_constraint_renamed_is_refused(pair, tmp_path):
    """One constraint, so it binds: 'gap >= 3' is the only name tau* may carry."""
    certificate = load("v2v_platoon.json")
    _quantities(certificate)["tau_star"]["binding"] = "gap >= 2"
    message = _refused_at(pair, certificate, tmp_path, "quantities.tau_star.binding")
    assert "'gap >= 3'" in message


def test_a_constraint_named_by_a_radius_is_the_spec_s(pair, tmp_path):
    """The radius 17/5 is right, but it is filed under another constraint's text."""
    certificate = load("v2v_platoon.json")
    _quantities(certificate)["erosion_radii"][0]["constraint"] = "gap >= 2"
    assert "gap >= 3" in _refused_at(pair, certificate, tmp_path, "quantities.erosion_radii")


def test_an_inner_mark_on_an_exact_share_is_refused(pair, tmp_path):
    """v2v's share gap >= 32/5 comes from the exact halfspace rule, not from an SOS certificate:
    marking it as the inner set of admissible[0] claims evidence that is not there."""
    certificate = load("v2v_platoon.json")
    _quantities(certificate)["robust_region"]["constraints"][0]["inner"] = "admissible[0]"
    assert "SOS inner set" in _refused_at(pair, certificate, tmp_path, "quantities.robust_region")


def test_a_quantity_the_kernel_does_not_derive_for_this_spec_leaves_it_undecided(pair, tmp_path):
    """trajectory_exit is a field of the format, but v2v_platoon has no trajectory: the kernel
    derives none, so a stated one is never re-verified."""
    certificate = load("v2v_platoon.json")
    _quantities(certificate)["trajectory_exit"] = {"exact": "7"}
    outcome = _recheck(pair, certificate, tmp_path)
    assert outcome.code == recheck.UNDECIDED
    assert [f.where for f in outcome.findings] == ["quantities.trajectory_exit"]


def test_every_committed_certificate_states_only_the_format_s_fields():
    """What the writer emits is what the kernel compares: nothing else is signed."""
    for path in sorted((ROOT / "certificates").glob("*.json")):
        quantities = json.loads(path.read_text())["body"]["quantities"]
        assert quantities == fmt.project(quantities), path.name


# The Cassini oval ((x-1)^2 + y^2)((x+1)^2 + y^2) <= 1.21 under the max norm, L = 1/4, from the
# reset (1, 0): the nearest exit in the max norm is along the diagonal, (1 + d, d), where the oval's
# product is (2 d^2)((2 + d)^2 + d^2) = 4 d^4 + 8 d^3 + 8 d^2 = 1.21, d = 0.330456191737..., so
# tau* = d / L = 4 d = 1.32182476694820 s. SOS gives only a bracket around it.
CASSINI = """cips: 1
name: cassini-max
space: {coordinates: [x, y], norm: max}
admissible: ['((x-1)**2+y**2)*((x+1)**2+y**2) <= 1.21']
drift: {lipschitz: 0.25}
timing: {sample_period: 0.1, latency: 0.1}
regeneration: {reset: {x: 1, y: 0}}
window: 10
"""
TRUE_TAU = 1.32182476694820


@pytest.fixture(scope="module")
def cassini(tmp_path_factory):
    where = tmp_path_factory.mktemp("cassini")
    (where / "cassini.yaml").write_text(CASSINI)
    run = check_here("check", str(where / "cassini.yaml"), "--certificate", str(where / "c.json"))
    assert run.returncode == 0, run.stdout + run.stderr
    return where, json.loads((where / "c.json").read_text())


def _bracket_recheck(pair, where, certificate: dict) -> recheck.RecheckReport:
    (where / "f.json").write_text(fmt.dumps(resign(certificate)))
    return recheck.recheck(where / "f.json", where, 30.0, pair, spec=where / "cassini.yaml")


def test_a_bracketed_tau_star_is_stated_at_its_certified_lower_end(pair, cassini):
    """check's certificate states tau* below the truth (the bracket's lower end), the trigger
    0.1 s before it, and re-verifies."""
    where, certificate = cassini
    q = _quantities(certificate)
    tau = Fraction(q["tau_star"]["exact"])
    assert tau <= Fraction(TRUE_TAU) and TRUE_TAU - tau < 1e-6
    assert Fraction(q["trigger_time"]["exact"]) == tau - Fraction(1, 10)
    assert _bracket_recheck(pair, where, certificate).code == recheck.OK


@pytest.mark.parametrize(
    "tau, trigger",
    [
        ("1.32182476696960", "1.22182476696960"),  # inside the bracket, 2e-11 above the truth
        (None, "1.2218247669"),  # tau* at the lower end, the trigger 1e-10 s later than it allows
    ],
)
def test_a_number_inside_the_bracket_but_past_its_lower_end_is_refused(pair, cassini, tau, trigger):
    where, certificate = cassini
    q = copy.deepcopy(certificate)
    if tau is not None:
        _quantities(q)["tau_star"]["exact"] = tau
    _quantities(q)["trigger_time"]["exact"] = str(Fraction(trigger))
    outcome = _bracket_recheck(pair, where, q)
    assert outcome.code == recheck.REFUTED, outcome.findings
    refused = {f.where for f in outcome.findings if f.code == recheck.REFUTED}
    assert ("quantities.tau_star" if tau else "quantities.trigger_time") in refused, outcome.findings
