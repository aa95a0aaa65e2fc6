"""The proving set of a parameter as exact intervals, against hand derivations.

Rules used (README, "Time and takes_effect"): with a Lipschitz drift L and A = {x >= 0}, reset
x0, tau* = x0/L; the blind time is b = dt + L_eff (L_eff = L_reg on completion,
ceil(L_reg/dt)*dt with next_sample), the robust region is x >= L b; regeneration.axiom needs the
reset strictly inside it (b < tau*); the robust horizon is tau* - b and tau_dt = dt*(floor((tau* -
b)/dt) + 1); regeneration.latency needs L_eff <= tau_dt; a claim x >= c is sound iff L b <= c.
"""

from __future__ import annotations

import json
from fractions import Fraction as F

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.backends.z3_backend import Z3Backend
from cips_verify.spec import load_spec_text
from cips_verify.synthesize import proving_set
from cips_verify.synthesize.proving import Decided, Interval, _judge
from cips_verify.cli.synthesize import NOT_SHOWN, _text, main
from cips_verify.synthesize.search import Trial, trial


def _spec(
    *, dt="1", latency="1", mode="on_completion", reset="10", rate="1", claim: str | None = None, trigger: str | None = None
) -> str:
    parts = ([f"robust_region: [x >= {claim}]"] if claim else []) + ([f"trigger_time: {trigger}"] if trigger else [])
    claims = f"claims: {{{', '.join(parts)}}}\n" if parts else ""
    return (
        f"cips: 1\nname: t\nspace: {{coordinates: [x]}}\nadmissible: [x >= 0]\ndrift: {{lipschitz: {rate}}}\n"
        f"timing: {{sample_period: {dt}, latency: {latency}, takes_effect: {mode}}}\n"
        f"regeneration: {{reset: {{x: {reset}}}}}\nwindow: 100\n{claims}"
    )


@pytest.fixture(scope="module")
def backend():
    b = Z3Backend()
    yield b
    b.close()


def _texts(found) -> list[str]:
    return [i.text() for i in found.intervals]


def test_next_sample_proves_on_two_pieces(backend):
    """next_sample, L 1, L_reg 1, reset 10, claim x >= 2 (so b <= 2 is needed; tau* = 10 leaves
    every other condition slack for dt <= 1). b = dt (1 + ceil(1/dt)):
      dt > 1: ceil = 1, b = 2 dt > 2: fails;       dt = 1: b = 2: proves;
      dt in (1/2, 1): ceil = 2, b = 3 dt <= 2 iff dt <= 2/3;
      dt in (1/(k+1), 1/k), k >= 2: b = (k + 2) dt < (k + 2)/k <= 2; dt = 1/k: b = (k + 1)/k <= 2.
    So the proving set is (0, 2/3] u {1}: bisection's 2/3 is not the supremum, 1 is (attained)."""
    found = proving_set(load_spec_text(_spec(dt="1/2", mode="next_sample", claim="2")), "dt", backend, 10)
    assert found.exact and _texts(found) == ["(0, 2/3]", "{1}"]
    assert found.best() == (F(1), True)


def test_on_completion_proves_on_two_pieces(backend):
    """On completion, L 1, L_reg 4, reset 10: b = dt + 4 < 10 iff dt < 6; tau_robust = 6 - dt and
    tau_dt = dt (floor((6 - dt)/dt) + 1) = dt floor(6/dt) must be >= 4:
      dt <= 2: dt floor(6/dt) > 6 - dt >= 4;  dt in (2, 3]: floor = 2, 2 dt > 4;
      dt in (3, 4): floor = 1, dt < 4 fails;  dt in [4, 6): floor = 1, dt >= 4.
    So (0, 3] u [4, 6): the supremum 6 is not attained (at 6 the reset is on the robust boundary)."""
    found = proving_set(load_spec_text(_spec(latency="4")), "dt", backend, 10)
    assert found.exact and _texts(found) == ["(0, 3]", "[4, 6)"]
    assert found.best() == (F(6), False)


def test_three_pieces(backend):
    """The adversary's spec: on completion, L 1, L_reg 3, reset 7, so X = tau* - L_reg = 4 and
    tau_dt = dt floor(4/dt) >= 3 is needed (and b = dt + 3 < 7: dt < 4). With floor(4/dt) = k on
    (4/(k+1), 4/k], tau_dt = k dt >= 3 iff dt >= 3/k: k = 1 fails on (2, 3), k = 2 on (4/3, 3/2),
    k = 3 needs dt >= 1 on (1, 4/3] (holds), and dt <= 1 gives dt floor(4/dt) > 4 - dt >= 3.
    So (0, 4/3] u [3/2, 2] u [3, 4)."""
    found = proving_set(load_spec_text(_spec(latency="3", reset="7")), "dt", backend, 10)
    assert found.exact and _texts(found) == ["(0, 4/3]", "[3/2, 2]", "[3, 4)"]


def test_latency_and_lipschitz_sets(backend):
    """next_sample, dt 1/2, L_reg 1, claim x >= 2, reset 10:
    - latency p: b = 1/2 (1 + ceil(2p)) <= 2 iff ceil(2p) <= 3 iff p <= 3/2; at p = 3/2 tau_dt =
      (1/2)(floor((10 - 2)/(1/2)) + 1) = 17/2 >= L_eff = 3/2: [0, 3/2], attained;
    - lipschitz L: b = 1/2 + 1 = 3/2 (fixed), the claim needs 3/2 L <= 2: L <= 4/3, where
      tau* = 15/2 and tau_dt = (1/2)(floor(12) + 1) = 13/2 >= 1: (0, 4/3]."""
    spec = load_spec_text(_spec(dt="1/2", mode="next_sample", claim="2"))
    assert _texts(proving_set(spec, "latency", backend, 10)) == ["[0, 3/2]"]
    assert _texts(proving_set(spec, "lipschitz", backend, 10)) == ["(0, 4/3]"]


def test_threshold_infimum(backend):
    """next_sample, dt 1/2, L_reg 1: L_eff = 1, r = 1 (1/2 + 1) = 3/2, so x >= t is sound iff
    t >= 3/2: [3/2, inf), the infimum attained."""
    found = proving_set(load_spec_text(_spec(dt="1/2", mode="next_sample", claim="2")), "threshold", backend, 10)
    assert _texts(found) == ["[3/2, inf)"] and found.best() == (F(3, 2), True)


def _cli(tmp_path, capsys, text: str, *args: str) -> tuple[int, str]:
    path = tmp_path / "spec.yaml"
    path.write_text(text)
    code = main([str(path), *args])
    return code, capsys.readouterr().out


def test_json_fields(tmp_path, capsys):
    """The JSON of the on-completion case above: proving_set with its ends, supremum 6, not
    attained; the value reported (and checked) is a proving one below 6, in [4, 6)."""
    code, out = _cli(tmp_path, capsys, _spec(latency="4"), "--for", "dt", "--format", "json")
    data = json.loads(out)
    assert code == 0 and data["method"] == "piecewise" and data["attained"] is False
    assert data["supremum"]["exact"] == "6" and data["supremum"]["value"] == 6.0
    assert [(i["lo"]["exact"], i["hi"]["exact"], i["lo_closed"], i["hi_closed"]) for i in data["proving_set"]] == [
        ("0", "3", False, True),
        ("4", "6", True, False),
    ]
    assert 4 <= F(data["value"]["exact"]) < 6
    # 3 and 4 were each decided by check as a piece of their own: 3 proves, 7/2 (in (3, 4)) not
    verdicts = {F(p["value"]["exact"]): p["verdict"] for p in data["pieces"]}
    assert verdicts[F(3)] == "proved" and verdicts[F(4)] == "proved" and verdicts[F(6)] != "proved"
    assert any(3 < v < 4 and verdict != "proved" for v, verdict in verdicts.items())


def test_next_sample_text(tmp_path, capsys):
    """The next_sample case above on the command line: both pieces, and 1 is the extreme (the
    old bisection reported 2/3 there, the end of the first piece only)."""
    code, out = _cli(tmp_path, capsys, _spec(dt="1/2", mode="next_sample", claim="2"), "--for", "dt")
    assert code == 0 and "dt in (0, 2/3] u {1} " in out and "dt = 1: the extreme (the supremum, attained)" in out


@pytest.mark.parametrize(
    "text, args, attained",
    [
        (_spec(dt="1/2", mode="next_sample", claim="2"), ("--for", "dt"), True),
        (_spec(latency="4"), ("--for", "dt"), False),
    ],
)
def test_extreme_only_when_attained(tmp_path, capsys, text, args, attained):
    """'extreme' is said only of an exact supremum that a proving value equals (derived above)."""
    code, out = _cli(tmp_path, capsys, text, *args)
    assert code == 0 and ("extreme" in out) == attained


@pytest.mark.slow
def test_inexact_says_so(tmp_path, capsys):
    """A domain is outside the piecewise model (its horizons are distances inside it): the
    bisection's value is a proving value, never 'the extreme', and the exit is 2 (not a pass).
    The domain x <= 50 does not change the line's horizons: on completion with dt 1, tau* = 10,
    latency p needs p <= tau_dt = floor(9 - p) + 1, true on [0, 5] (p in (4, 5]: 5 >= p) and
    false above (p in (5, 6): 4 < p); doubling from 1 finds 4 proving and 8 failing, and the
    bisection between them closes on 5, which proves, with 5 + 1e-9 refuted."""
    text = _spec().replace("space: {coordinates: [x]}", "space: {coordinates: [x], domain: [x <= 50]}")
    code, out = _cli(tmp_path, capsys, text, "--for", "latency", "--format", "json")
    data = json.loads(out)
    assert code == 2 and data["method"] == "bisection" and data["wording"] == NOT_SHOWN and "domain" in data["reason"]
    assert data["proving_set"] is None and data["supremum"] is None and data["attained"] is False
    assert data["value"]["exact"] == "5" and data["past"]["verdict"] == "refuted"
    _text(data)  # the same result as text
    out = capsys.readouterr().out
    assert NOT_SHOWN in out and "extreme" not in out.replace(NOT_SHOWN, "")


def test_a_disagreement_is_never_exact():
    """Where check and the model differ on a piece (here: the model expects a proof, check
    finds the spec invalid at that value), the result is inexact, not the model's set."""
    piece = Interval(F(1), F(2), False, False)
    proved_nowhere = [Decided(piece, F(3, 2), True, Trial(F(3, 2), None, "invalid here"))]
    found = _judge("dt", proved_nowhere)
    assert not found.exact and found.intervals == () and "check says not proved" in found.inexact


def test_no_value_proves_is_exit_1(tmp_path, capsys):
    """L_reg 6 against tau* = 10 (on completion): tau_dt = dt floor(4/dt) <= 4 < 6 for every dt,
    so no dt proves: an exact, empty proving set, exit 1 (refuted), no value written."""
    code, out = _cli(tmp_path, capsys, _spec(latency="6"), "--for", "dt", "--format", "json", "-o", str(tmp_path / "out.yaml"))
    data = json.loads(out)
    assert code == 1 and data["method"] == "piecewise" and data["proving_set"] == [] and data["value"] is None
    assert not (tmp_path / "out.yaml").exists()


def test_starting_value_that_fails(backend):
    """The spec's own dt 7 fails (b = 7 + 4 = 11 > tau* = 10), and so does its own Lipschitz
    constant 3 at dt 1 (b = 5 > tau* = 10/3): the proving sets are found all the same, not exit 3.
    dt as derived above; L: b = 5 < 10/L iff L < 2, tau_dt = floor(10/L - 5) + 1 >= 4 iff
    10/L - 5 >= 3 iff L <= 5/4."""
    found = proving_set(load_spec_text(_spec(dt="7", latency="4")), "dt", backend, 10)
    assert _texts(found) == ["(0, 3]", "[4, 6)"]
    found = proving_set(load_spec_text(_spec(latency="4", rate="3")), "lipschitz", backend, 10)
    assert _texts(found) == ["(0, 5/4]"]


def test_starting_drift_that_fails_on_the_command_line(tmp_path, capsys):
    """The same Lipschitz case through the command line: exit 0 with (0, 5/4], not exit 3, and
    the spec written with 5/4 proves when checked again."""
    out_spec = tmp_path / "out.yaml"
    code, out = _cli(
        tmp_path, capsys, _spec(latency="4", rate="3"), "--for", "lipschitz", "--format", "json", "-o", str(out_spec)
    )
    data = json.loads(out)
    assert code == 0 and data["supremum"]["exact"] == "5/4" and data["attained"] is True
    assert data["written"]["verdict"] == "proved" and "lipschitz: 5/4}" in out_spec.read_text()


rational = st.fractions(min_value=F(1, 4), max_value=F(4), max_denominator=4)
inside = st.integers(1, 99).map(lambda k: F(k, 100))


@pytest.mark.slow
@settings(max_examples=8, deadline=None)
@given(
    rate=st.sampled_from(["1/2", "1", "2"]),
    dt=rational,
    latency=rational,
    reset=st.integers(2, 12),
    mode=st.sampled_from(["on_completion", "next_sample"]),
    claim=st.one_of(st.none(), st.integers(1, 6)),
    trigger=st.one_of(st.none(), rational),
    u=inside,
)
def test_reported_set_agrees_with_check_everywhere(backend, rate, dt, latency, reset, mode, claim, trigger, u):
    """For a 1-D halfspace x >= 0 with random L, dt, L_reg, reset and claims: at a point a random
    fraction u of the way through each reported interval check proves, at each closed end it
    proves, at each open end above 0 it does not, and at the same fraction of each gap (between
    two intervals, below the first, above the last) it does not. None of these points is one the
    search decided (u of the way, not a third), so the breakpoints are tested, not repeated."""
    spec = load_spec_text(
        _spec(
            dt=str(dt),
            latency=str(latency),
            mode=mode,
            reset=str(reset),
            rate=rate,
            claim=None if claim is None else str(claim),
            trigger=None if trigger is None else str(trigger),
        )
    )
    found = proving_set(spec, "dt", backend, 10)
    if not found.exact:
        assert found.inexact  # says why
        return

    def proves(p: F) -> bool:
        return trial(spec, "dt", p, backend, 10).proved

    ends = [F(0)] + [e for i in found.intervals for e in (i.lo, i.hi)] + [F(4 * reset)]  # tau* <= 2 reset: beyond, b > tau*
    for i in found.intervals:
        assert i.lo is not None and i.hi is not None  # b < tau* bounds every dt that proves
        if i.lo != i.hi:
            assert proves(i.lo + u * (i.hi - i.lo))
        for end, closed in ((i.lo, i.lo_closed), (i.hi, i.hi_closed)):
            if end > 0:
                assert proves(end) == closed
    for lo, hi in zip(ends[::2], ends[1::2]):  # the gaps
        if lo < hi:
            assert not proves(lo + u * (hi - lo))
