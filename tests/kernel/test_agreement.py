"""check against hand-derived truth, and recheck against check, over the corpus of agreement.py.

For every spec of the corpus: check's verdict, exact tau* and erosion radius are the ones
derived by hand in the family's docstring, and when check decides the spec (proved or refuted)
recheck re-verifies its certificate (the kernel re-derives the recorded verdict from the spec).
KNOWN is the ratchet: each spec that does not yet agree or re-verify, with the reason; it may
only shrink (a spec listed here that now agrees and re-verifies fails the test until it is
removed). Even a listed spec must never have check give the opposite verdict of the truth, and
a genuine certificate must never be FAILED by recheck (that would be a kernel bug).
"""

from __future__ import annotations

import pytest

from tests.kernel.agreement import cases, run

KNOWN = {
    # check: a disk reset set under the max or sum norm has no exact horizon rule in check (the worst
    # reset of a euclidean disk against a face is c - rho a/|a|, a surd the check leaves unknown)
    "resetshape-max-disk": "check unknown",
    "resetshape-sum-disk": "check unknown",
    # check: the off-axis Cassini oval under the sum norm is certified through the euclidean ball that
    # holds the diamond, so its tau* bracket starts at 1.9976 s, below the truth 2 sqrt(2): unknown
    "cassini-off-sum": "check unknown",
    "cassini-off-sum-trigger": "check unknown",
    # recheck: a face whose nearest direction leaves the domain: check's relative erosion is not
    # one of the kernel's shares
    "domain-cut": "undecided",
}

CASES = cases()


def test_known_names_are_cases():
    """A ratchet entry for a spec the corpus no longer has is stale."""
    assert set(KNOWN) <= {c.name for c in CASES}


def test_corpus_is_broad():
    """The corpus spans >= 150 specs, and both verdicts and refusals."""
    assert len(CASES) >= 150
    assert {c.verdict for c in CASES} == {"proved", "refuted", "invalid"}


@pytest.mark.slow
@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_check_and_recheck_agree(case, tmp_path):
    out = run(case, tmp_path)
    flipped = out.decided and case.verdict in ("proved", "refuted") and out.verdict != case.verdict
    assert not flipped, f"check says {out.verdict}, the truth is {case.verdict}"
    if case.name in KNOWN:
        assert out.wrong or (out.decided and out.recheck != "RE-VERIFIED"), (
            f"{case.name} now agrees and re-verifies: remove it from KNOWN"
        )
        assert out.recheck != "FAILED" or KNOWN[case.name] == "failed", out.why
        return
    assert out.wrong == []
    if out.decided:
        assert out.recheck == "RE-VERIFIED", out.details or out.why
