"""`cips-verify simulate`: tables, exit codes, plots, traces, and one-line errors."""

from __future__ import annotations

import json

import pytest

from cips_verify.cli.simulate import main

from .conftest import SPECS

V2V = str(SPECS / "v2v_platoon.yaml")


def test_text_table_in_the_shape_of_table_1(capsys):
    assert main([V2V, "--rate", "25", "--threshold", "gap >= 6.2"]) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert lines[0] == "v2v-platoon: adversary, [0, 100) s, exact"
    assert "Static periodic (25 Hz)" in lines[3] and " 2500 " in lines[3] and "baseline" in lines[3]
    canonical = next(line for line in lines if line.startswith("Canonical closed loop (gap >= 6.4)"))
    assert " 47 " in canonical and "98.12%" in canonical and " 0 " in canonical
    heuristic = next(line for line in lines if line.startswith("Heuristic ETC (gap >= 6.2)"))
    assert "47, depth 0.2" in heuristic  # correction E1: 6.20 m is unsafe too


def test_json_is_exact_and_machine_readable(capsys):
    assert main([V2V, "--format", "json", "--window", "10", "--policies", "canonical,published"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["schema"] == "cips-verify/simulate/1"
    rows = {r["policy"]: r for r in data["tables"][0]["policies"]}
    assert rows["published"]["worst_depth"] == {"exact": "17/20", "value": 0.85}
    assert rows["canonical"]["min_clearance"]["exact"] == "0" and rows["canonical"]["guaranteed"] is True
    # the first life's packet lands at 2.2 s exactly on the boundary of 'gap >= 3'
    assert rows["canonical"]["min_clearance_at"]["exact"] == "11/5" and rows["canonical"]["binding"] == "gap >= 3"


def test_float_mode_reports_where_doubles_differ(capsys):
    assert (
        main(
            [
                V2V,
                "--mode",
                "float",
                "--window",
                "10",
                "--policies",
                "heuristic",
                "--threshold",
                "gap >= 6.2",
                "--format",
                "markdown",
            ]
        )
        == 0
    )
    out = capsys.readouterr().out
    assert out.startswith("**v2v-platoon: adversary, [0, 10) s, float**")
    assert "doubles alone decide 4 of them differently (first: the region at t = 1.8 s)" in out


def test_exit_1_when_a_policy_required_to_be_safe_leaves_a(capsys):
    assert main([V2V, "--window", "10", "--policies", "published", "--require-safe", "published"]) == 1
    assert "the published policy must not leave A, and it did" in capsys.readouterr().err


@pytest.mark.slow
def test_exit_1_when_a_guaranteed_policy_leaves_a_because_the_drift_claim_is_false(capsys):
    # uav_slam_published claims L = 0.55 for a sqrt envelope (correction E3): the self-triggered
    # schedule computed from that claim is overrun by the envelope itself
    spec = str(SPECS / "uav_slam_published.yaml")
    assert main([spec, "--scenario", "trajectory", "--window", "10", "--policies", "self-triggered"]) == 1


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--threshold", "gap > 6.2"], "strict inequality"),
        (["--rate", "fast"], "--rate 'fast' is not a number"),
        (["--policies", "magic"], "choose from periodic"),
        (["--policies", "heuristic"], "needs its region"),
        (["--scenario", "trajectory"], "needs a 'trajectory:' section"),
        (["--severity", "2"], "a factor in (0, 1]"),
    ],
)
def test_bad_input_is_one_line_and_exit_3(capsys, argv, message):
    assert main([V2V, *argv]) == 3
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_a_missing_spec_is_exit_3(capsys):
    assert main([str(SPECS / "nope.yaml")]) == 3
    assert "Traceback" not in capsys.readouterr().err


def test_recorded_trace_replay(tmp_path, capsys):
    trace = tmp_path / "recorded.csv"
    trace.write_text("# an engine's readings\ngap\n20\n11.5\n6.4\n5.55\n19\n4\n2.5\n", encoding="utf-8")
    assert main([V2V, "--trace", str(trace), "--format", "json"]) == 0
    rows = {r["policy"]: r for r in json.loads(capsys.readouterr().out)["tables"][0]["policies"]}
    # the packet requested at 1.5 s landed at 1.6 s, so the sample at 1.8 s may request again
    assert rows["canonical"]["interventions"] == [3]  # 5.55 at 0.9 s, 4 at 1.5 s, 2.5 at 1.8 s
    assert rows["published"]["interventions"] == [2]  # 6.4 and 5.55 are inside 'gap >= 5.55'
    # a recording does not react to requests: its 2.5 m is outside A whatever the policy
    assert rows["canonical"]["violations"] == 1 and rows["canonical"]["worst_depth"]["exact"] == "1/2"
    assert "periodic" not in rows  # open-loop policies do not read a trace


def test_a_trace_with_a_time_column_replays_as_without_it(tmp_path, capsys):
    """`t,gap` with t on the 0.3 s grid is the same recording as the bare column above."""
    readings = ["20", "11.5", "6.4", "5.55", "19", "4", "2.5"]
    plain, timed = tmp_path / "plain.csv", tmp_path / "timed.csv"
    plain.write_text("gap\n" + "\n".join(readings) + "\n", encoding="utf-8")
    timed.write_text("t,gap\n" + "\n".join(f"{3 * k / 10},{g}" for k, g in enumerate(readings)) + "\n", encoding="utf-8")
    outputs = []
    for trace in (plain, timed):
        assert main([V2V, "--trace", str(trace), "--format", "json"]) == 0
        outputs.append(json.loads(capsys.readouterr().out)["tables"][0]["policies"])
    assert outputs[0] == outputs[1]


@pytest.mark.parametrize(
    "rows, line, expected",
    [
        ("0,20\n0.3,11.5\n0.7,6.4\n", 4, "3/5"),  # jitter
        ("0,20\n0.6,11.5\n", 3, "3/10"),
    ],
)  # a missing sample
def test_a_time_column_off_the_sample_grid_is_refused_with_its_line(tmp_path, capsys, rows, line, expected):
    trace = tmp_path / "off.csv"
    trace.write_text("time gap\n" + rows, encoding="utf-8")
    assert main([V2V, "--trace", str(trace)]) == 3
    err = capsys.readouterr().err
    assert f"{trace}:{line}: time" in err and f"must be at {expected}" in err and "resample" in err


def test_a_bad_trace_line_is_located(tmp_path, capsys):
    trace = tmp_path / "bad.csv"
    trace.write_text("20\n1,2\n", encoding="utf-8")
    assert main([V2V, "--trace", str(trace)]) == 3
    assert f"{trace}:2: 2 values, the spec has 1 coordinates (gap)" in capsys.readouterr().err


@pytest.mark.slow
def test_plots_one_figure_per_policy_in_png_and_svg(tmp_path, capsys):
    assert main([V2V, "--window", "8", "--policies", "canonical,published", "--plot", str(tmp_path)]) == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == [
        "v2v-platoon-adversary-canonical.png",
        "v2v-platoon-adversary-canonical.svg",
        "v2v-platoon-adversary-published.png",
        "v2v-platoon-adversary-published.svg",
    ]
    assert (tmp_path / names[1]).read_text(encoding="utf-8").lstrip().startswith("<?xml")
    assert (tmp_path / names[0]).read_bytes()[:4] == b"\x89PNG"


def test_a_sweep_over_seeds_aggregates_and_draws_progress(capsys):
    assert (
        main(
            [
                V2V,
                "--scenario",
                "random",
                "--seeds",
                "4",
                "--mode",
                "float",
                "--window",
                "30",
                "--policies",
                "canonical",
                "--progress",
            ]
        )
        == 0
    )
    captured = capsys.readouterr()
    assert "4/4 seeds" in captured.err
    assert "random (seed 0), [0, 30) s, float, 4 runs" in captured.out


def test_a_refutation_replays_through_the_engine_and_leaves_a_where_check_said(tmp_path, capsys):
    """specs/v2v_platoon_published.yaml's counterexample (8.1, 5.55, 3 at the samples 0, 0.3, 0.6;
    2.15 at 0.7): the engine, with the claimed region gap >= 5.55 as its policy, requests at
    0.6 (3 < 5.55) and nothing before; the regeneration lands at 0.7, when the gap is 2.15 < 3."""
    from cips_verify.cli.main import main as check

    report = tmp_path / "report.json"
    published = str(SPECS / "v2v_platoon_published.yaml")
    assert check(["check", published, "--format", "json", "-o", str(report)]) == 1
    capsys.readouterr()
    assert main([published, "--replay", str(report)]) == 1
    out = capsys.readouterr().out
    rows = [line.split() for line in out.splitlines() if line.startswith("  ") and "(s)" not in line]
    assert [r[0] for r in rows[:4]] == ["0", "3/10", "3/5", "7/10"]
    assert "request sent" in out.splitlines()[4] and "no request" in out.splitlines()[3]
    assert "leaves A at t = 7/10 (~0.7) s" in out


def test_the_same_trace_under_the_sound_region_is_no_counterexample(tmp_path, capsys):
    """Under specs/v2v_platoon.yaml (claimed region gap >= 6.4) the sample 5.55 at 0.3 requests;
    the regeneration lands at 0.4, before the trace's 2.15 at 0.7: exit 0, and it says why."""
    from cips_verify.cli.main import main as check

    report = tmp_path / "report.json"
    assert check(["check", str(SPECS / "v2v_platoon_published.yaml"), "--format", "json", "-o", str(report)]) == 1
    capsys.readouterr()
    assert main([V2V, "--replay", str(report)]) == 0
    out = capsys.readouterr().out
    assert "lands at t = 2/5 (~0.4) s, before the trace leaves A" in out and "not reached" in out


def test_a_report_without_a_trace_is_one_clear_error(tmp_path, capsys):
    from cips_verify.cli.main import main as check

    report = tmp_path / "report.json"
    assert check(["check", V2V, "--format", "json", "-o", str(report)]) == 0
    capsys.readouterr()
    assert main([V2V, "--replay", str(report)]) == 3
    err = capsys.readouterr().err
    assert "no counterexample trace to replay" in err and len(err.splitlines()) == 1


@pytest.mark.parametrize("command", ["simulate", "synthesize"])
def test_a_spec_with_brownian_noise_is_refused_not_simulated_without_it(capsys, command):
    """The noisy V2V spec's sound region is the chance-constrained gap >= 7.508..., not the
    adversarial 6.4: a command that models no noise refuses it (exit 3, one line) instead of
    printing the deterministic numbers."""
    from cips_verify.cli.main import main as top

    spec = str(SPECS / "v2v_platoon_brownian.yaml")
    argv = [command, spec] + (["--for", "dt"] if command == "synthesize" else [])
    assert top(argv) == 3
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and "brownian source (risk 0.000001)" in err and "6.4" not in err
