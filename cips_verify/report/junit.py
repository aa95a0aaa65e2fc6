"""The `--format junit` report: one testsuite per spec, one testcase per obligation.

CI servers (Jenkins, GitLab, GitHub test reporters) read the Ant JUnit XML format: a refuted
obligation is a <failure> whose message is the counterexample, an unknown or error obligation
an <error> (never a pass); with `--fail-on refuted` an unknown is <skipped> instead, so the
report fails the build exactly when the exit code does. A spec that could not be checked
(invalid, or an internal error) is a testsuite with one <error> testcase, whatever `--fail-on`.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

from ..pipeline import Report
from ..obligations import Result, Verdict
from .unchecked import Unchecked


def _detail(r: Result, report: Report) -> str:
    lines = [r.summary]
    if r.counterexample and r.counterexample != r.summary:
        lines.append(f"counterexample: {r.counterexample}")
    reasons = sorted({s.reason for s in r.sent if s.reason})
    if reasons:
        lines.append(f"reason: {'; '.join(reasons)}")
    lines.append(f"at {r.location or report.spec.source}  [{r.paper}{f'; correction {r.erratum}' if r.erratum else ''}]")
    return "\n".join(lines)


def _testcase(r: Result, report: Report, strict: bool) -> ET.Element:
    case = ET.Element("testcase", name=r.id, classname=f"{report.spec.name}.{r.id.split('.')[0]}", time=f"{r.seconds:.6f}")
    if r.verdict is Verdict.REFUTED:
        ET.SubElement(case, "failure", type="refuted", message=r.counterexample or r.summary).text = _detail(r, report)
    elif r.verdict is not Verdict.PROVED:
        tag = "error" if strict else "skipped"
        ET.SubElement(case, tag, type=str(r.verdict), message=r.summary).text = _detail(r, report)
    return case


def _unchecked_case(u: Unchecked) -> ET.Element:
    case = ET.Element("testcase", name=u.rule, classname=u.source, time="0.000000")
    ET.SubElement(case, "error", type=u.verdict, message=u.message).text = u.message
    return case


def _suite(outcome: Report | Unchecked, strict: bool) -> tuple[ET.Element, dict[str, int]]:
    if isinstance(outcome, Unchecked):
        cases, name, source, seconds, verdict = [_unchecked_case(outcome)], outcome.source, outcome.source, 0.0, outcome.verdict
    else:
        cases = [_testcase(r, outcome, strict) for r in outcome.results]
        name, source, seconds, verdict = outcome.spec.name, outcome.spec.source, outcome.seconds, str(outcome.verdict)
    counts = {
        "tests": len(cases),
        "failures": sum(1 for c in cases if c.find("failure") is not None),
        "errors": sum(1 for c in cases if c.find("error") is not None),
    }
    suite = ET.Element(
        "testsuite",
        {
            "name": name,
            "file": source,
            "skipped": str(sum(1 for c in cases if c.find("skipped") is not None)),
            "time": f"{seconds:.6f}",
            **{k: str(v) for k, v in counts.items()},
        },
    )
    properties = ET.SubElement(suite, "properties")
    ET.SubElement(properties, "property", name="verdict", value=verdict)
    suite.extend(cases)
    return suite, counts


def render(reports: list[Report | Unchecked], strict: bool = True) -> str:
    root = ET.Element("testsuites", name="cips-verify")
    totals = {"tests": 0, "failures": 0, "errors": 0}
    for outcome in reports:
        suite, counts = _suite(outcome, strict)
        root.append(suite)
        for key in totals:
            totals[key] += counts[key]
    root.set("time", f"{sum(r.seconds for r in reports if isinstance(r, Report)):.6f}")
    for key, value in totals.items():
        root.set(key, str(value))
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"
