"""Frama-C WP on the generated header: every ACSL contract and every runtime-error goal proved.

`frama-c -wp -wp-rte` (Debian's frama-c-base, with z3 and cvc4 through why3) on a unit that only
includes the header: the RTE plugin adds an assertion for every memory access through `state`,
every read of a bool and every arithmetic operation that C leaves undefined, and WP must prove
all of them and the contracts (the engine keeps its invariant, a request leaves it pending for
LATENCY_TICKS samples, no request while one is pending, init, the schedule). Floats follow IEEE
754 as C's Annex F defines them (`-warn-special-float none`): an infinite or NaN intermediate is a
defined value the tests compare as "outside", not a runtime error; see the README for what this
does not prove. A control run on a broken contract must fail, so "all proved" is not vacuous.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from .conftest import PROVED, write

REALS = ("double", "float")
PROVED_GOALS = re.compile(r"Proved goals:\s+(\d+)\s*/\s*(\d+)")


@pytest.fixture(scope="module")
def why3_config(tmp_path_factory) -> Path:
    missing = [tool for tool in ("frama-c", "why3") if shutil.which(tool) is None]
    if missing:
        pytest.skip(
            f"{' and '.join(missing)} not installed: the Frama-C WP proofs of the generated C did NOT run "
            "(apt-get install frama-c-base why3 z3 cvc4; .ci/run installs them)"
        )
    config = tmp_path_factory.mktemp("why3") / "why3.conf"
    subprocess.run(["why3", "--config", str(config), "config", "detect"], capture_output=True, text=True, check=True)
    if "[partial_prover]" not in config.read_text() and "[prover]" not in config.read_text():
        pytest.skip("why3 found no prover (z3 or cvc4): the Frama-C WP proofs did NOT run (apt-get install z3 cvc4)")
    return config


def wp(header: Path, config: Path) -> tuple[int, int]:
    """(goals proved, goals) of frama-c -wp -wp-rte on a unit that includes `header`."""
    unit = header.parent / "wp_unit.c"
    unit.write_text(f'#include "{header.name}"\n')
    done = subprocess.run(
        [
            "frama-c",
            "-cpp-extra-args=-DFLT_EVAL_METHOD=0",
            "-warn-special-float",
            "none",
            "-wp",
            "-wp-rte",
            "-wp-prover",
            "z3,cvc4",
            "-wp-timeout",
            "60",
            "-wp-par",
            "1",
            "-wp-cache",
            "none",
            str(unit),
        ],
        capture_output=True,
        text=True,
        timeout=900,
        cwd=header.parent,
        env={"PATH": "/usr/bin:/bin", "HOME": str(header.parent), "WHY3CONFIG": str(config)},
    )
    match = PROVED_GOALS.search(done.stdout)
    assert match, f"frama-c reported no goals ({done.returncode}):\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return int(match[1]), int(match[2])


@pytest.mark.slow
@pytest.mark.parametrize("real", REALS)
@pytest.mark.parametrize("name", PROVED)
def test_wp_proves_every_contract_and_runtime_error_goal(name, real, why3_config, plan_of, tmp_path):
    p = plan_of(name, real)
    header = write(p, tmp_path) / f"{p.names.prefix}.h"
    proved, goals = wp(header, why3_config)
    print(f"{name} ({real}): WP proved {proved} of {goals} goals")  # the README's figures (pytest -rP)
    # at least: each function's assigns, the engine's ensures, the accesses through state
    assert goals >= 10 + len(p.tests)
    assert proved == goals, f"{name} ({real}): WP proved {proved} of {goals} goals"


@pytest.mark.slow
def test_a_broken_contract_is_not_proved(why3_config, plan_of, tmp_path):
    p = plan_of("disk_obstacle")
    header = write(p, tmp_path) / f"{p.names.prefix}.h"
    text = header.read_text()
    invariant = f"    ensures {p.names.prefix}_engine_ok(state);\n    ensures \\result == \\true"
    assert invariant in text
    header.write_text(text.replace(invariant, "    ensures state->wait == 0;\n    ensures \\result == \\true"))
    proved, goals = wp(header, why3_config)
    assert proved < goals  # a request sets wait to LATENCY_TICKS > 0: WP must not prove wait == 0
