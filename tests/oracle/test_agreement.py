"""`cips-verify check` against the independent oracle on generated specs.

For every generated spec: no PROVED that the oracle's truth contradicts, no REFUTED without a
witness the oracle re-checks exactly (or, for refutations that are exact comparisons, without
the oracle refuting too), and tau*, tau_dt, the trigger time and sample, the minimum time between
requests, the binding constraint and the robust region equal to the oracle's, exactly.
Disagreements of a class listed in `compare.KNOWN_OPEN` are counted, not failed: their
regression case in tests/oracle/cases fails (strict xfail) until the fix lands.

Examples per family (the "ci" profile of tests/conftest.py is derandomised, so CI runs the same
specs every time): 50 halfspace specs (about 1 s each), 20 ball specs (z3 leaves some nonlinear
queries unknown only after the 10 s budget of an obligation, see strategies), 40 domain specs
(1-D and 2-D).
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings

from . import record, tool
from .compare import disagreements, expected_verdicts, known_open
from .semantics import Truth
from .specs import OSpec, text
from .strategies import ball_specs, domain_specs, halfspace_specs


def agree(family: str, spec: OSpec, backend) -> None:
    truth = Truth(spec)
    source = text(spec)
    result = tool.run(source, backend, spec.coords)
    found = disagreements(spec, truth, result)
    record.CASES[family] += 1
    record.VERDICTS[result.verdict or ("invalid" if result.invalid else "crash")] += 1
    for ob_id, want in expected_verdicts(truth).items():
        if want is None and ob_id.startswith("claims."):
            record.UNDECIDED[ob_id] += 1
    new = []
    for d in found:
        cls = known_open(spec, d)
        record.FOUND[d.kind + (f" [{cls}]" if cls else "")] += 1
        record.FIRST.setdefault(d.kind, f"{source}# {d}")
        if cls is None:
            new.append(d)
    assert not new, "the checker disagrees with the oracle on\n" + source + "\n".join(map(str, new))


@pytest.mark.slow
@settings(max_examples=50)
@given(spec=halfspace_specs())
def test_halfspaces_boxes_and_polytopes_agree_with_the_oracle(spec: OSpec, backend) -> None:
    agree("halfspaces", spec, backend)


@pytest.mark.slow
@settings(max_examples=20)
@given(spec=ball_specs())
def test_balls_and_ball_complements_agree_with_the_oracle(spec: OSpec, backend) -> None:
    agree("balls", spec, backend)


@pytest.mark.slow
@settings(max_examples=40)
@given(spec=domain_specs())
def test_specs_with_a_domain_agree_with_the_oracle(spec: OSpec, backend) -> None:
    agree("domains", spec, backend)
