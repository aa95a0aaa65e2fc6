"""The kernel reads names and keywords as check does: a quoted scalar's surrounding spaces are
not part of it (spec/schema strips them; kernel/reader.py `_word`).

Tried as a forger would: the V2V spec with `takes_effect: " next_sample "` is Alg 2 as printed
to check (the latency rounds up to the next sample: r = 8.5 * 0.6 = 5.1, the sound boundary
8.1 m, correction E1). The kernel read the keyword as written, took on_completion (r = 8.5 * 0.4 =
3.4, boundary 6.4 m), failed the true certificate and would have re-verified one forged with
the unsound 6.4 m. Both readings must now agree, and the forgery must be refused."""

from __future__ import annotations

import copy
import json
from fractions import Fraction

import pytest

from cips_kernel.judge import judge
from cips_kernel.poly import Unsupported
from cips_kernel.reader import read
from cips_kernel.statements import derive

from .conftest import check_here, resign

SPACED = """cips: 1
name: " spaced "
space: {coordinates: [" gap "], norm: " euclidean "}
admissible: [gap >= 3]
drift: {combine: " sum ", sources: [{lipschitz: 8}, {lipschitz: 0.5}]}
timing: {sample_period: 0.3, latency: 0.1, takes_effect: " next_sample "}
regeneration: {reset: {gap: 20}}
window: 100
"""


def test_spaced_keywords_read_as_check_reads_them():
    spec = read(SPACED)
    assert (spec.name, spec.coordinates, spec.norm, spec.next_sample) == ("spaced", ("gap",), "euclidean", True)
    assert derive(spec, {}).radii == [Fraction(51, 10)]  # w(dt + ceil(L_reg/dt)*dt) = 8.5 * 0.6


def test_an_unknown_keyword_is_not_read_as_the_default():
    with pytest.raises(Unsupported):
        read(SPACED.replace('" next_sample "', "next_sampel"))


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = tmp_path_factory.mktemp("spaced")
    spec = out / "spaced.yaml"
    spec.write_text(SPACED)
    run = check_here("check", str(spec), "--certificate", str(out / "spaced.json"))
    assert run.returncode == 0, run.stdout + run.stderr
    return spec, json.loads((out / "spaced.json").read_text())


def test_the_true_certificate_is_re_derived_and_the_unsound_boundary_is_refused(written):
    spec, certificate = written
    verdict = judge(certificate, spec.read_text())
    assert not verdict.refused and not verdict.undecided, verdict
    forged = copy.deepcopy(certificate)
    quantities = forged["body"]["quantities"]
    quantities["erosion_radii"][0].update(exact="17/5")
    quantities["robust_region"]["constraints"][0].update(exact="gap - 32/5 >= 0")
    refused = {s for s, _ in judge(resign(forged), spec.read_text()).refused}
    assert {"quantities.erosion_radii", "quantities.robust_region"} <= refused, refused


@pytest.mark.parametrize("name", ["delta", "u_x", "t"])
def test_a_coordinate_named_like_an_internal_constant_is_read_as_the_coordinate(tmp_path, name):
    """The queries name the coordinate c!delta and the blind time delta; the kernel matched a
    query's bad event at the bare name first, took the blind time for the coordinate `delta` and
    failed every true certificate of such a spec (sampling.latency_safety: no bad event)."""
    spec = tmp_path / "named.yaml"
    spec.write_text(SPACED.replace('" gap "', name).replace("gap", name))
    run = check_here("check", str(spec), "--certificate", str(tmp_path / "named.json"))
    assert run.returncode == 0, run.stdout + run.stderr
    verdict = judge(json.loads((tmp_path / "named.json").read_text()), spec.read_text())
    assert not verdict.refused and not verdict.undecided, verdict
