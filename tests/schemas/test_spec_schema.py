"""schemas/spec.schema.json against the loader: a spec validates exactly when `load_spec`
accepts it, where a JSON Schema can express the rule.

What the schema cannot express (docs/reference/outputs.md, "JSON Schemas"), each a named case below: the value of
an expression given as a string (exactness, ranges such as 'above 0' for "1/30"), the grammar
and limits of expressions (parsed by cips-verify's own parser), polynomiality, closedness beyond
the comparison operator, cross-field rules (units, reset, trajectory and sos.box keyed by the
coordinates; an n x n, symmetric, positive definite weighted matrix), a modulus defined on
[0, inf), YAML-level limits (nesting, size, duplicate keys) and a literal's digits (YAML reads
8.5000...01 as the double 8.5).
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from pathlib import Path

import pytest
import yaml

from cips_verify.foundation.errors import SpecError
from cips_verify.spec import load_spec, load_spec_text

ROOT = Path(__file__).resolve().parents[2]
FILES = sorted([*ROOT.glob("specs/*.yaml"), *ROOT.glob("tests/corpus/*.yaml"), *ROOT.glob("tests/bad_input/*.yaml")])

# files the loader refuses for a rule no JSON Schema can state: they are expected to validate
INEXPRESSIBLE = {
    "limit_digits.yaml": "a literal's significant digits (YAML reads it as a double)",
    "limit_exponent.yaml": "an exponent inside an expression string",
    "limit_expression_nesting.yaml": "the nesting of an expression string",
    "limit_literal_range.yaml": "the range of a literal ('1e16' is a string to YAML 1.1)",
    "modulus_undefined_at_zero.yaml": "a modulus defined for every h >= 0",
}


def _accepted(text: str) -> bool:
    try:
        load_spec_text(text, "<mutant>")
    except SpecError:
        return False
    return True


@pytest.mark.parametrize("path", FILES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_a_file_validates_exactly_when_the_loader_accepts_it(path: Path, schema_errors) -> None:
    try:
        load_spec(path)
        accepted = True
    except SpecError:
        accepted = False
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError:  # too deep for pyyaml: the loader refuses it first, by its own limit
        assert not accepted
        return
    found = schema_errors("spec", data)
    if path.name in INEXPRESSIBLE:
        assert not accepted and not found, f"{path.name} is listed as inexpressible: {INEXPRESSIBLE[path.name]}"
    else:
        assert accepted == (not found), found or f"{path.name} validates but the loader refuses it"


def _base() -> dict:
    return yaml.safe_load((ROOT / "specs" / "v2v_platoon.yaml").read_text())


def _set(path: str, value: object) -> Callable[[dict], None]:
    """A mutation: set (or, with value ..., delete) the key at a dotted path."""

    def apply(spec: dict) -> None:
        *parents, last = path.split(".")
        node = spec
        for key in parents:
            node = node.setdefault(key, {})
        if value is ...:
            node.pop(last, None)
        else:
            node[last] = copy.deepcopy(value)

    return apply


MUTATIONS: dict[str, Callable[[dict], None]] = {
    **{
        f"no {key}": _set(key, ...)
        for key in ("cips", "name", "space", "admissible", "timing", "regeneration", "window", "drift")
    },
    "unknown top key": _set("colour", "blue"),
    "newer version": _set("cips", 2),
    "name starts with a digit": _set("name", "1platoon"),
    "name with a space": _set("name", "v2v platoon"),
    "no coordinates": _set("space.coordinates", []),
    "reserved coordinate": lambda s: (
        s["space"].update(coordinates=["s"], units={}),
        s.update(admissible=["s >= 3"], regeneration={"reset": {"s": 20}}),
        s.pop("claims"),
    ),
    "coordinate listed twice": _set("space.coordinates", ["gap", "gap"]),
    "coordinate with a dash": _set("space.coordinates", ["gap-1"]),
    "unknown norm": _set("space.norm", "manhattan"),
    "weighted without matrix": _set("space.norm", "weighted"),
    "weighted norm": _set("space.norm", {"weighted": [[2]]}),
    "max norm": _set("space.norm", "max"),
    "space key misspelt": _set("space.coordinate", ["gap"]),
    "empty admissible": _set("admissible", []),
    "strict inequality": _set("admissible", ["gap > 3"]),
    "=> for >=": _set("admissible", ["gap => 3"]),
    "no comparison": _set("admissible", ["gap"]),
    "a number as a constraint": _set("admissible", [3]),
    "entry with its own drift": _set("admissible", [{"constraint": "gap >= 3", "drift": {"lipschitz": 1}}]),
    "entry without constraint": _set("admissible", [{"drift": {"lipschitz": 1}}]),
    "every entry has its drift, no top drift": lambda s: (
        s.pop("drift"),
        s.update(admissible=[{"constraint": "gap >= 3", "drift": {"lipschitz": 8.5}}]),
    ),
    "empty drift": _set("drift", {}),
    "zero lipschitz": _set("drift", {"lipschitz": 0}),
    "negative lipschitz": _set("drift", {"lipschitz": -1}),
    "two drift forms": _set("drift", {"lipschitz": 1, "modulus": "h"}),
    "combine without sources": _set("drift", {"combine": "sum"}),
    "unknown combine": _set("drift", {"combine": "avg", "sources": [{"lipschitz": 1}]}),
    "sources without combine": _set("drift", {"modulus": "h", "sources": [{"lipschitz": 1}]}),
    "combined drift": _set("drift", {"combine": "max", "sources": [{"lipschitz": 1}, {"modulus": "2*h"}]}),
    "a number as a modulus": _set("drift", {"modulus": 2}),
    "zero sample period": _set("timing.sample_period", 0),
    "negative latency": _set("timing.latency", -0.1),
    "zero latency": _set("timing.latency", 0),
    "unknown takes_effect": _set("timing.takes_effect", "later"),
    "next_sample": _set("timing.takes_effect", "next_sample"),
    "timing extra key": _set("timing.jitter", 0.01),
    "fraction sample period": _set("timing.sample_period", "3/10"),
    "empty reset point": _set("regeneration.reset", {}),
    "empty reset set": _set("regeneration.reset", []),
    "reset set": _set("regeneration.reset", ["gap >= 19", "gap <= 21"]),
    "scalar reset": _set("regeneration.reset", 20),
    "zero window": _set("window", 0),
    "fraction window": _set("window", "1/3"),
    "empty claimed region": _set("claims.robust_region", []),
    "negative trigger claim": _set("claims.trigger_time", -1),
    "unknown claim": _set("claims.speed", 1),
    "sos degree 3": _set("sos", {"degree": 3, "box": {"gap": [0, 30]}}),
    "sos box of one number": _set("sos", {"box": {"gap": [0]}}),
    "sos": _set("sos", {"degree": 4, "box": {"gap": [0, 30]}}),
    "sos without box": _set("sos", {"degree": 4}),
    "trajectory": _set("trajectory", {"gap": "20 - 8.5*s"}),
    "infinite window": _set("window", float("inf")),
    "minus infinity in the reset": _set("regeneration.reset", {"gap": float("-inf")}),
    "a huge lipschitz constant": _set("drift", {"lipschitz": 1e16}),
}

# loader-only rules: the schema accepts these, the loader refuses them (listed in the README)
LOADER_ONLY: dict[str, Callable[[dict], None]] = {
    "units of an unknown coordinate": _set("space.units", {"speed": "m/s"}),
    "reset without a coordinate": _set("regeneration.reset", {"speed": 20}),
    "weighted matrix of the wrong size": _set("space.norm", {"weighted": [[1, 0], [0, 1]]}),
    "not polynomial": _set("admissible", ["sqrt(gap) >= 3"]),
    "unknown name in a constraint": _set("admissible", ["speed >= 3"]),
    "a string that is not a number": _set("window", "forever"),
    "a string that is not positive": _set("timing.sample_period", "1 - 1"),
    "not-a-number": _set("drift", {"lipschitz": float("nan")}),  # NaN passes every JSON Schema bound
}


@pytest.mark.parametrize("name", MUTATIONS)
def test_a_mutant_validates_exactly_when_the_loader_accepts_it(name: str, schema_errors) -> None:
    spec = _base()
    MUTATIONS[name](spec)
    found = schema_errors("spec", spec)
    assert _accepted(yaml.safe_dump(spec)) == (not found), found or "validates, but the loader refuses it"


@pytest.mark.parametrize("name", LOADER_ONLY)
def test_the_rules_only_the_loader_checks(name: str, schema_errors) -> None:
    spec = _base()
    LOADER_ONLY[name](spec)
    assert not _accepted(yaml.safe_dump(spec)) and schema_errors("spec", spec) == []
