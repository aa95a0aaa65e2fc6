"""JUnit and SARIF reports validate against their schemas and say where and why."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import jsonschema
import pytest

from cips_verify.cli.main import main

from .conftest import ROOT, SCHEMAS

SPECS = ("specs/v2v_platoon_published.yaml", "specs/uav_slam.yaml")
# where the refuted claim sits in the published V2V spec: the '[' of 'robust_region: [gap >= 5.55]'
CLAIM = next(
    (n, text.index("[") + 1)
    for n, text in enumerate((ROOT / SPECS[0]).read_text().splitlines(), 1)
    if "robust_region: [gap >= 5.55]" in text
)


def _report(out, kind: str):
    """`cips-verify check SPECS --format KIND` from the repository root, as CI runs it (in this
    process: the command line's own exit codes and streams are test_cli's)."""
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(ROOT)
        assert main(["check", *SPECS, "--format", kind, "--output", str(out)]) == 1
    return out


@pytest.fixture(scope="module")
def junit(tmp_path_factory):
    return _report(tmp_path_factory.mktemp("junit") / "report.xml", "junit")


@pytest.fixture(scope="module")
def sarif(tmp_path_factory):
    return json.loads(_report(tmp_path_factory.mktemp("sarif") / "report.sarif", "sarif").read_text())


def test_junit_validates_against_the_ci_schema(junit):
    import xmlschema  # a third of a second at import: only for this test

    xmlschema.XMLSchema(str(SCHEMAS / "junit.xsd")).validate(str(junit))


def test_junit_has_one_testcase_per_obligation_and_the_counterexample(junit):
    root = ET.parse(junit).getroot()
    suites = root.findall("testsuite")
    assert [s.get("name") for s in suites] == ["v2v-platoon-published", "uav-slam"]
    published = suites[0]
    cases = published.findall("testcase")
    assert len(cases) == int(published.get("tests")) == len({c.get("name") for c in cases})
    [failed] = [c for c in cases if c.find("failure") is not None]
    assert failed.get("name") == "claims.robust_region" and published.get("failures") == "1"
    failure = failed.find("failure")
    assert "gap = 2.15 m at t = 0.7" in failure.get("message")
    line, column = CLAIM
    assert f"specs/v2v_platoon_published.yaml:{line}:{column}" in failure.text
    assert root.get("failures") == "1" and root.get("errors") == "0"


def test_sarif_validates_against_the_sarif_2_1_0_schema(sarif):
    schema = json.loads((SCHEMAS / "sarif-2.1.0-subset.schema.json").read_text())
    jsonschema.Draft7Validator.check_schema(schema)
    jsonschema.Draft7Validator(schema, format_checker=jsonschema.FormatChecker()).validate(sarif)


def test_the_sarif_schema_rejects_what_sarif_forbids(sarif):
    schema = json.loads((SCHEMAS / "sarif-2.1.0-subset.schema.json").read_text())
    broken = json.loads(json.dumps(sarif))
    broken["runs"][0]["results"][0]["level"] = "fatal"
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(broken, schema)


def test_sarif_results_sit_at_the_spec_line(sarif):
    results = sarif["runs"][0]["results"]
    [refuted] = [r for r in results if r["kind"] == "fail"]
    assert refuted["ruleId"] == "claims.robust_region" and refuted["level"] == "error"
    where = refuted["locations"][0]["physicalLocation"]
    assert where["artifactLocation"]["uri"] == "specs/v2v_platoon_published.yaml"
    line, column = CLAIM
    assert where["region"] == {"startLine": line, "startColumn": column}
    assert all(r["locations"] for r in results)  # every result is located in its spec
    rules = sarif["runs"][0]["tool"]["driver"]["rules"]
    assert all(rules[r["ruleIndex"]]["id"] == r["ruleId"] for r in results)
