"""`check --executor dask`: the same reports, exit codes and certificates as `--jobs 2`, from
a Dask cluster; a lost worker's spec rerun and reported once; an interrupted run leaves no task
on the cluster; a missing extra or a bad address is one line and exit 3.

Truth by hand: specs/v2v_platoon.yaml proves (13 obligations), specs/box_max_norm.yaml proves
(11), specs/v2v_platoon_published.yaml is refuted (12 proved, 1 refuted: the paper's 5.55 m
region), so the run's code is 1, refuted outranking proved. A run's bytes are compared with
`--no-timings`: seconds are the one thing allowed to differ between two runs of the same specs.
"""

from __future__ import annotations

import hashlib
import os
import signal
import subprocess
import sys
import time
from functools import partial
from pathlib import Path

import pytest

from cips_verify.cli import executors, runner
from cips_verify.cli.main import main
from cips_verify.foundation.errors import ExitCode

distributed = pytest.importorskip("distributed")  # the dask extra; the test extra installs it

ROOT = Path(__file__).resolve().parents[2]
SPECS = [str(ROOT / "specs" / name) for name in ("v2v_platoon.yaml", "box_max_norm.yaml", "v2v_platoon_published.yaml")]


@pytest.fixture(scope="module")
def cluster():
    """Two single-threaded worker processes, forked as `--executor dask` forks its own."""
    made = executors._local_cluster(distributed, 2)
    yield made
    made.close()


@pytest.fixture(scope="module")
def client(cluster):
    with distributed.Client(cluster, set_as_default=False) as made:
        yield made


def address(cluster) -> str:
    return "dask://" + cluster.scheduler_address.removeprefix("tcp://")


def run(capsys, tmp_path: Path, name: str, *options: str) -> tuple[int, str, str, dict[str, bytes]]:
    """The exit code, stdout, stderr and certificates (name -> bytes) of one `check` of SPECS."""
    where = tmp_path / name
    code = main(["check", *SPECS, "--no-timings", "--certificates", str(where), *options])
    captured = capsys.readouterr()
    return code, captured.out, captured.err, {path.name: path.read_bytes() for path in sorted(where.iterdir())}


@pytest.mark.slow
def test_a_dask_run_is_byte_identical_to_a_jobs_run(cluster, capsys, tmp_path):
    """Both the LocalCluster `--executor dask` makes and a running scheduler's address."""
    local = run(capsys, tmp_path, "local", "--jobs", "2")
    assert local[0] == ExitCode.REFUTED and len(local[3]) == 3
    assert "verdict: REFUTED (12 proved, 1 refuted)" in local[1]
    assert run(capsys, tmp_path, "made", "--jobs", "2", "--executor", "dask") == local
    assert run(capsys, tmp_path, "remote", "--executor", address(cluster)) == local


@pytest.mark.slow
def test_a_spec_given_twice_is_checked_and_reported_twice_in_order(cluster, capsys):
    """Each task is keyed by the spec's index: the same spec at two places is two verdicts,
    not one result shared or taken twice, and the order is the command line's."""
    twice = [SPECS[0], SPECS[2], SPECS[0]]
    code = main(["check", *twice, "--no-timings", "-q", "--executor", address(cluster)])
    out = capsys.readouterr().out
    assert code == ExitCode.REFUTED
    lines = [line for line in out.splitlines() if line.startswith(str(ROOT))]
    assert lines == [f"{SPECS[0]}: PROVED (13 proved)", f"{SPECS[2]}: REFUTED (12 proved, 1 refuted)", lines[0]]


def _dies_once(marker: str, index: int) -> tuple[int, int]:
    """The first call for index 1 kills its worker process (as a crash or the kernel's OOM killer
    would); every other call answers its index and the process it ran in."""
    if index == 1 and not os.path.exists(marker):
        Path(marker).touch()
        os._exit(1)
    return index, os.getpid()


@pytest.mark.slow
def test_a_lost_workers_task_is_rerun_and_taken_once(cluster, tmp_path):
    """The worker running item 1 dies mid-task; Dask reruns it on a live worker (the marker now
    exists): every index answered exactly once, in order, none an exception."""
    marker = str(tmp_path / "died")
    mapper = executors.Dask(cluster.scheduler_address, 2, "dask")
    got = list(mapper.map(lambda index: _dies_once(marker, index), range(4)))
    assert [answer[0] for answer in got] == [0, 1, 2, 3]
    assert os.path.exists(marker)


def _slow(index: int) -> int:
    time.sleep(30 if index else 0)
    return index


@pytest.mark.slow
def test_closing_the_run_cancels_its_tasks_on_the_cluster(cluster, client):
    """Taking the first outcome and closing (what Ctrl-C does through `contextlib.closing` in
    `_run`) leaves none of the run's tasks on the scheduler, though each would sleep for 30 s."""
    mapper = executors.Dask(cluster.scheduler_address, 2, "dask")
    outcomes = mapper.map(_slow, range(6))  # 1..5 would take 30 s each
    assert next(outcomes) == 0
    running = client.run_on_scheduler(lambda dask_scheduler: [str(key) for key in dask_scheduler.tasks])
    assert sum(key.startswith("cips-verify-") for key in running) >= 5  # 1..5 sleep; 0 may be released already
    outcomes.close()
    left = client.run_on_scheduler(lambda dask_scheduler: [str(key) for key in dask_scheduler.tasks])
    assert [key for key in left if key.startswith("cips-verify-")] == []


@pytest.mark.slow
def test_a_worker_that_reads_other_bytes_than_this_run_is_refused(cluster, tmp_path):
    """The certificate hashes this process's copy of the spec, so a worker's verdict counts only
    for those bytes: given the hash of other bytes (as a worker without the shared file system
    would find), the spec is invalid (exit 3) and never checked; given the file's own hash, it
    proves (the platoon: 13 obligations)."""
    spec = tmp_path / "platoon.yaml"
    spec.write_bytes(Path(SPECS[0]).read_bytes())
    other, own = hashlib.sha256(b"another copy").hexdigest(), hashlib.sha256(spec.read_bytes()).hexdigest()
    mapper = executors.Dask(cluster.scheduler_address, 2, "dask")
    refused, proved = mapper.map(partial(runner._same_copy, timeout_s=10.0, volume=False), [(spec, other), (spec, own)])
    assert refused.report is None and refused.outcome.exit_code == ExitCode.INVALID
    assert (
        f"the worker read other bytes (sha256 {own[:12]}) than this run's copy (sha256 {other[:12]})" in refused.outcome.message
    )
    assert str(proved.outcome.verdict) == "proved" and len(proved.report.results) == 13


@pytest.mark.slow
def test_sigterm_ends_the_run_and_leaves_no_task_on_the_cluster(cluster, client, tmp_path):
    """A run of 40 platoons (about 0.25 s each, two workers: seconds of work left) is sent
    SIGTERM once its first spec is reported: exit 143, the one stop line, and none of its tasks
    left on the scheduler, which keeps running for others."""
    for index in range(40):
        (tmp_path / f"platoon_{index:02d}.yaml").write_bytes(Path(SPECS[0]).read_bytes())
    argv = [sys.executable, "-m", "cips_verify.cli.main", "check", str(tmp_path), "-q", "--progress"]
    with subprocess.Popen(
        [*argv, "--executor", address(cluster)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True
    ) as run:
        assert run.stderr is not None
        first = ""
        while "[1/40]" not in first and (first := run.stderr.readline()):
            pass  # lines before the first spec's (a scheduler's warning) are not this test's
        assert "[1/40]" in first
        run.send_signal(signal.SIGTERM)
        rest = run.stderr.read()
    assert run.returncode == ExitCode.TERMINATED
    assert rest.splitlines()[-1] == "cips-verify: stopped by SIGTERM; every worker process was ended"
    left = client.run_on_scheduler(lambda dask_scheduler: [str(key) for key in dask_scheduler.tasks])
    assert [key for key in left if key.startswith("cips-verify-")] == []


def test_without_the_extra_it_is_one_line_naming_it(monkeypatch, capsys):
    """A None in sys.modules makes `import distributed` fail as it does where it is not installed."""
    monkeypatch.setitem(sys.modules, "distributed", None)
    code = main(["check", SPECS[0], "--executor", "dask"])
    err = capsys.readouterr().err
    assert code == ExitCode.INVALID
    assert err.count("\n") == 1 and "Traceback" not in err
    assert "pip install 'cips-verify[dask]'" in err and "dask[distributed]==2026.11.0" in err  # the pin in pyproject.toml


@pytest.mark.parametrize(
    "option",
    [
        "dask://",
        "dask://localhost",
        "dask://:8786",
        "dask://host:port",
        "dask://host:0",
        "dask://host:65536",
        "dask://h:８７",
        "spark",
    ],
)
def test_a_malformed_executor_is_one_line(option, capsys):
    code = main(["check", SPECS[0], "--executor", option])
    err = capsys.readouterr().err
    assert code == ExitCode.INVALID
    assert err.count("\n") == 1 and err.startswith(f"cips-verify: --executor {option}: ")


def test_an_address_where_no_scheduler_answers_is_one_line(monkeypatch, capsys):
    """Port 9 (discard) of this machine: nothing listens there, so the connection is refused
    until the (shortened) connect timeout; no spec is checked, no traceback."""
    monkeypatch.setattr(executors, "CONNECT_S", 1.0)
    code = main(["check", SPECS[0], "--executor", "dask://127.0.0.1:9"])
    captured = capsys.readouterr()
    assert code == ExitCode.INVALID
    assert captured.err.count("\n") == 1 and "Traceback" not in captured.err
    assert captured.err.startswith("cips-verify: --executor dask://127.0.0.1:9: no Dask scheduler answered at tcp://127.0.0.1:9")
    assert "PROVED" not in captured.out
