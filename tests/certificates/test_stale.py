"""certificates/ must be what `check` writes today for every spec in specs/, byte for byte.

The regeneration runs in a fresh process with another PYTHONHASHSEED than the one that wrote
the committed files, so this also shows the files do not depend on hashing or on the order of
specs in a run (here two parallel processes, as `--jobs 2`).
"""

from __future__ import annotations

import re

import pytest

from .conftest import CERTIFICATES, REGENERATE, SPECS, cli, load


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    out = tmp_path_factory.mktemp("certificates")
    done = cli("check", "specs/", "--certificates", str(out), "--jobs", "2", "--format", "json", seed="4242")
    assert done.returncode in (0, 1, 2), done.stderr
    return out


def test_every_spec_has_an_up_to_date_certificate(regenerated):
    fresh = {p.name: p.read_bytes() for p in regenerated.glob("*.json")}
    kept = {p.name: p.read_bytes() for p in CERTIFICATES.glob("*.json")}
    missing = sorted(set(fresh) - set(kept))
    orphaned = sorted(set(kept) - set(fresh))
    stale = sorted(name for name in set(fresh) & set(kept) if fresh[name] != kept[name])
    problems = ([f"no certificate for specs/{n[:-5]}.yaml" for n in missing]
                + [f"certificates/{n} has no spec in specs/ (delete it)" for n in orphaned]
                + [f"certificates/{n} is stale" for n in stale])
    assert not problems, "; ".join(problems) + f". Regenerate with: {REGENERATE} (from the repository root)"


def test_regeneration_covers_every_spec(regenerated):
    specs = {p.stem for p in SPECS.glob("*.yaml")}
    assert specs == {p.stem for p in regenerated.glob("*.json")}


# an absolute path with at least one directory: "/a/b"; SMT-LIB2 division "(/ 32 5)", rationals
# "111/20" and units such as "m/s" do not match
ABSOLUTE_PATH = re.compile(r"(?<![\w.])/[A-Za-z_][\w.-]*/")


def test_certificates_carry_no_machine_path_or_float():
    for path in CERTIFICATES.glob("*.json"):
        text = path.read_text()
        assert not ABSOLUTE_PATH.search(text), (path.name, ABSOLUTE_PATH.search(text))
        data = load(path.name)
        assert not data["body"]["spec"]["file"].startswith("/"), path.name

        def walk(node):
            assert not isinstance(node, float), f"{path.name}: a float in a certificate"
            for child in node.values() if isinstance(node, dict) else node if isinstance(node, list) else ():
                walk(child)

        walk(data)
