"""certificates/ must state what `check` derives today for every spec in specs/: freshness by
meaning (`cips_kernel.meaning`), not bytes.

The regeneration runs in a fresh process with another PYTHONHASHSEED than the one that wrote
the committed files and in two parallel processes (as `--jobs 2`). Evidence (SOS Gram entries,
SMT-LIB2 renderings, counterexample values) may differ between CPUs and BLAS builds: the tests
below perturb the SDP's output and change OPENBLAS_CORETYPE, and the certificate must still
count as fresh, still re-verify exactly, and `check --certificates` must keep the file.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from fractions import Fraction

import pytest

from cips_kernel import meaning
from cips_kernel import sos as exact

from .conftest import CERTIFICATES, REGENERATE, ROOT, SPECS, cli, load


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    out = tmp_path_factory.mktemp("certificates")
    done = cli("check", "specs/", "--certificates", str(out), "--jobs", "2", "--format", "json", seed="4242")
    assert done.returncode in (0, 1, 2), done.stderr
    return out


def _statements(directory) -> dict[str, str]:
    return {p.name: meaning.statement_digest(json.loads(p.read_text())) for p in directory.glob("*.json")}


@pytest.mark.slow
def test_every_spec_has_an_up_to_date_certificate(regenerated):
    fresh, kept = _statements(regenerated), _statements(CERTIFICATES)
    missing = sorted(set(fresh) - set(kept))
    orphaned = sorted(set(kept) - set(fresh))
    stale = sorted(name for name in set(fresh) & set(kept) if fresh[name] != kept[name])
    broken = sorted(name for name in kept if not meaning.intact(load(name)))
    problems = (
        [f"no certificate for specs/{n[:-5]}.yaml" for n in missing]
        + [f"certificates/{n} has no spec in specs/ (delete it)" for n in orphaned]
        + [f"certificates/{n} is stale (it states something else than check derives now)" for n in stale]
        + [f"certificates/{n} does not re-verify (digests or exact certificates)" for n in broken]
    )
    assert not problems, "; ".join(problems) + f". Regenerate with: {REGENERATE} (from the repository root)"


@pytest.mark.slow
def test_regeneration_covers_every_spec(regenerated):
    specs = {p.stem for p in SPECS.glob("*.yaml")}
    assert specs == {p.stem for p in regenerated.glob("*.json")}


def _sos_certificates(certificate: dict) -> list[dict]:
    return [q["certificate"] for o in certificate["obligations"] for q in o["queries"] if q.get("certificate")]


def test_evidence_is_not_part_of_the_meaning_but_statements_are():
    """A Gram entry moved by one 2^-30 unit is evidence; a threshold is a statement."""
    certificate = load("cassini_peanut.json")
    before = meaning.statement_digest(certificate)
    gram = _sos_certificates(certificate)[0]["sigma"][0]["gram"]
    gram[0][0] = str(Fraction(gram[0][0]) + Fraction(1, 2**30))
    assert meaning.statement_digest(certificate) == before
    certificate["obligations"][0]["verdict"] = "refuted"
    assert meaning.statement_digest(certificate) != before
    other = load("v2v_platoon.json")
    digest = meaning.statement_digest(other)
    other["body"]["quantities"]["robust_region"]["constraints"][0]["exact"] = "gap - 111/20 >= 0"
    assert meaning.statement_digest(other) != digest


def _check(monkeypatch, name: str, perturb: bool) -> dict:
    """check SPEC in this process and its certificate; with `perturb`, the SDP's first Gram
    matrix is moved by one 2^-30 unit on its diagonal, as another CPU's last bits would move it."""
    from cips_verify.backends.z3_backend import Z3Backend
    from cips_verify.certificates.writer import certificate
    from cips_verify.pipeline import check
    from cips_verify.sos import inner
    from cips_verify.spec import load_spec

    original = inner.solve

    def solve(program, margin):
        numeric = original(program, margin)
        if numeric.ok and numeric.multipliers and numeric.multipliers[0]:
            first = numeric.multipliers[0][0].copy()
            first[0, 0] += 2.0**-30
            numeric = type(numeric)(
                numeric.solver,
                numeric.status,
                numeric.seconds,
                numeric.q,
                ((first, *numeric.multipliers[0][1:]), *numeric.multipliers[1:]),
                numeric.sigma,
                numeric.objective,
            )
        return numeric

    monkeypatch.setattr(inner, "solve", solve if perturb else original)
    monkeypatch.chdir(ROOT)
    backend = Z3Backend()
    try:
        return certificate(check(load_spec(SPECS / f"{name}.yaml"), backend, 30.0))
    finally:
        backend.close()


@pytest.mark.slow
def test_a_perturbed_sdp_gives_the_same_statement_and_check_keeps_the_file(monkeypatch, tmp_path):
    from cips_kernel.format import dumps

    baseline = _check(monkeypatch, "cassini_peanut", perturb=False)
    perturbed = _check(monkeypatch, "cassini_peanut", perturb=True)
    assert _sos_certificates(perturbed) != _sos_certificates(baseline)  # the evidence did move
    assert all(exact.failure(exact.read(c)) is None for c in _sos_certificates(perturbed))  # and still verifies
    assert meaning.statement_digest(perturbed) == meaning.statement_digest(baseline)
    assert meaning.still_fresh(baseline, perturbed) and meaning.still_fresh(perturbed, baseline)
    # check --certificate keeps an existing fresh file (here the perturbed one), byte for byte
    kept = tmp_path / "cassini_peanut.json"
    kept.write_text(dumps(perturbed))
    before = kept.read_bytes()
    done = cli("check", "specs/cassini_peanut.yaml", "--certificate", str(kept), "--format", "json")
    assert done.returncode in (0, 2), done.stderr
    assert kept.read_bytes() == before


def _check_in_subprocess(out, env: dict, *where: str) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "cips_verify.cli.main", "check", "specs/peanut_4d.yaml", *where, str(out), "--format", "json"],
        cwd=ROOT,
        env={**os.environ, "PYTHONHASHSEED": "11", **env},
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode in (0, 2), done.stderr


@pytest.fixture(scope="module")
def baseline(tmp_path_factory):
    out = tmp_path_factory.mktemp("baseline") / "peanut_4d.json"
    _check_in_subprocess(out, {}, "--certificate")
    return out


@pytest.mark.slow
@pytest.mark.parametrize("coretype", ["Haswell", "Sandybridge", "Prescott"])
def test_the_certificate_round_trip_holds_under_other_blas_kernels(tmp_path, baseline, coretype):
    """Another CPU, simulated: OpenBLAS's kernel choice changes the SDP's floating point."""
    out = tmp_path / "peanut_4d.json"
    _check_in_subprocess(out, {"OPENBLAS_CORETYPE": coretype}, "--certificate")
    written = json.loads(out.read_text())
    assert all(exact.failure(exact.read(c)) is None for c in _sos_certificates(written))
    assert meaning.statement_digest(written) == meaning.statement_digest(json.loads(baseline.read_text()))
    # the baseline file, in a directory of its own, is kept as it is by check --certificates
    directory = tmp_path / "kept"
    directory.mkdir()
    shutil.copy(baseline, directory / "peanut_4d.json")
    _check_in_subprocess(directory, {"OPENBLAS_CORETYPE": coretype}, "--certificates")
    assert (directory / "peanut_4d.json").read_bytes() == baseline.read_bytes()


# an absolute path with at least one directory: "/a/b"; SMT-LIB2 division "(/ 32 5)", rationals
# "111/20" and units such as "m/s" do not match
ABSOLUTE_PATH = re.compile(r"(?<![\w.])/[A-Za-z_][\w.-]*/")


def test_certificates_carry_no_machine_path_or_float():
    for path in CERTIFICATES.glob("*.json"):
        text = path.read_text()
        assert not ABSOLUTE_PATH.search(text), (path.name, ABSOLUTE_PATH.search(text))
        data = load(path.name)
        assert not data["body"]["spec"]["file"].startswith("/"), path.name

        def walk(node, path=path):
            assert not isinstance(node, float), f"{path.name}: a float in a certificate"
            for child in node.values() if isinstance(node, dict) else node if isinstance(node, list) else ():
                walk(child)

        walk(data)
