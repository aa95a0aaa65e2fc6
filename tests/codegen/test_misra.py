"""The generated header against MISRA C:2012 (cppcheck's misra addon) and the embedded build rules.

- zero Mandatory and Required findings on every exported spec, both formats; each Advisory
  finding is a rule of the README's deviation record (section "C export");
- the addon really ran: it reports a deliberately bad snippet (an `inline` function that is not
  static: Rule 8.10; a bitwise `&` on bools, which cppcheck reports as bitwiseOnBoolean), so an
  empty report means a clean header, not a silent addon; cppcheck's own style checks must be
  silent too;
- a parameter the region does not read is consumed, so `-Wall -Wextra -Werror` builds a spec
  whose robust region reads one of its two coordinates;
- branch-free where it matters: the assembly of a unit that calls every membership test, the
  engine step and the schedule has no conditional branch at -O1, -O2, -O3 and -Os (gcc, x86-64).

Where cppcheck is not installed the MISRA tests skip with that reason (`.ci/run` installs it).
"""

from __future__ import annotations

import re
import subprocess

import pytest

from cips_verify.codegen import FORMATS, plan

from . import misra
from .conftest import PER_SPEC, ROOT, STRICT, run, write, write_shim

REALS = ("double", "float")
BAD = """#include <stdbool.h>
inline bool both(bool a, bool b);
inline bool both(bool a, bool b)
{
    return a & b;
}
"""
CONDITIONAL_BRANCH = re.compile(r"^\s+j(?!mp\b)[a-z]+\s", re.MULTILINE)  # x86: every jcc, not jmp


@pytest.fixture(scope="module")
def cppcheck() -> str:
    path = misra.cppcheck()
    if path is None:
        pytest.skip(
            "cppcheck is not installed: the MISRA C:2012 check of the generated C did NOT run "
            "(apt-get install cppcheck; .ci/run installs it)"
        )
    return path


@pytest.fixture(scope="module")
def one_sided(run_check, spec_text):
    """Two coordinates, a robust region that reads only y (weighted norm [[2, 1], [1, 1]], y <= 3)."""
    report = run_check(
        spec_text(
            name="one-sided",
            coordinates=["x", "y"],
            norm={"weighted": [[2, 1], [1, 1]]},
            admissible=["y <= 3"],
            lipschitz=1,
            reset={"x": 0, "y": 0},
        ),
        timeout_s=60.0,
    )
    return {real: plan(report, FORMATS[real]) for real in REALS}


def _user(p, directory):
    """A translation unit that only includes the header, as a user's would."""
    source = write(p, directory) / "user.c"
    source.write_text(f'#include "{p.names.prefix}.h"\n')
    return source


def test_the_addon_really_reports_a_bad_snippet(cppcheck, tmp_path):
    source = tmp_path / "bad.c"
    source.write_text(BAD)
    ids = {finding for _, _, finding in misra.findings(source)}
    assert {"misra-c2012-8.10", "bitwiseOnBoolean"} <= ids, f"cppcheck did not report a known violation (it reported {ids})"
    assert misra.category("misra-c2012-8.10") == "required" and misra.category("bitwiseOnBoolean") == "cppcheck"


def _deviations() -> set[str]:
    readme = (ROOT / "README.md").read_text()
    section = readme.split("## C export", 1)[1].split("\n## ", 1)[0]
    return set(re.findall(r"\| Rule (\d+\.\d+) \(Advisory\)", section))


@pytest.mark.parametrize("real", REALS)
@pytest.mark.parametrize("name", PER_SPEC)
def test_no_required_or_mandatory_finding_and_advisories_are_recorded(name, real, cppcheck, plan_of, tmp_path):
    found = misra.findings(_user(plan_of(name, real), tmp_path))
    blocking = [f for f in found if misra.category(f[2]) != "advisory"]
    assert blocking == [], f"{name} ({real}): Required/Mandatory MISRA findings {blocking}"
    undocumented = {finding.removeprefix(misra.MISRA) for _, _, finding in found} - _deviations()
    assert not undocumented, f"{name} ({real}): Advisory findings without a README deviation: {undocumented}"


@pytest.mark.parametrize("real", REALS)
def test_an_unread_coordinate_builds_with_every_warning_an_error(real, one_sided, gcc, cppcheck, tmp_path):
    p = one_sided[real]
    robust = p.robust_region
    assert {v for c in robust.conjuncts for v in c.form.variables} == {1}  # the region reads y only
    source = write_shim(p, tmp_path)
    run([gcc, *STRICT, "-Wunused-parameter", "-O2", "-c", str(source), "-o", str(tmp_path / "one_sided.o")])
    assert "(void)x;" in (tmp_path / "one_sided.h").read_text()
    assert not [f for f in misra.findings(_user(p, tmp_path)) if misra.category(f[2]) != "advisory"]


@pytest.mark.parametrize("level", ["-O1", "-O2", "-O3", "-Os"])
@pytest.mark.parametrize("real", REALS)
@pytest.mark.parametrize("name", PER_SPEC)
def test_membership_and_engine_step_have_no_conditional_branch(name, real, level, gcc, plan_of, tmp_path):
    p = plan_of(name, real)
    source = write_shim(p, tmp_path)
    assembly = subprocess.run(
        [gcc, *STRICT, level, "-S", "-o", "-", str(source)], capture_output=True, text=True, check=True
    ).stdout
    # the whole unit: the wrappers and any static function the compiler chose not to inline (-Os)
    assert f"abi_{p.names.prefix}_engine_step:" in assembly
    branches = CONDITIONAL_BRANCH.findall(assembly)
    assert not branches, f"{name} ({real}, {level}): conditional branches {branches} in\n{assembly}"
