"""The hooks other repositories use by reference: `.pre-commit-hooks.yaml` (tried with
`pre-commit try-repo` on a temporary repository with a good and a bad spec) and `action.yml`
(its check and recheck scripts run as GitHub would run them, against this checkout's command).

`pre-commit try-repo` clones the repository and installs the hook's environment from it, which
pip-installs cips-verify's dependencies from PyPI: about 30 s per try with a warm pip cache,
about a minute cold, so those tests are slow. They clone a clean copy of HEAD (uncommitted
changes of the checkout are not what another repository would get)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
GIT = {
    "GIT_AUTHOR_NAME": "cips-verify tests",
    "GIT_AUTHOR_EMAIL": "tests@invalid",
    "GIT_COMMITTER_NAME": "cips-verify tests",
    "GIT_COMMITTER_EMAIL": "tests@invalid",
    "GIT_CONFIG_NOSYSTEM": "1",
}


def _git(repo: Path, *args: str) -> None:
    subprocess.run(
        ["git", "-c", "commit.gpgsign=false", *args], cwd=repo, check=True, capture_output=True, env={**os.environ, **GIT}
    )


def _repository(tmp: Path, specs: dict[str, str], expected: str | None = None) -> Path:
    """A git repository with specs/ copied from this project's specs, committed."""
    repo = tmp / "user-repo"
    (repo / "specs").mkdir(parents=True)
    for name, source in specs.items():
        shutil.copy(ROOT / "specs" / source, repo / "specs" / name)
    if expected is not None:
        (repo / "specs" / "EXPECTED").write_text(expected)
    _git(repo, "init", "-q")
    _git(repo, "add", ".")
    _git(repo, "commit", "-q", "-m", "specs")
    return repo


def test_the_hook_manifest_and_the_action_are_well_formed() -> None:
    hooks = {h["id"]: h for h in yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())}
    assert set(hooks) == {"cips-verify-check", "cips-verify-certificates"}
    assert all(h["language"] == "python" and h["entry"].split()[0] in ("cips-verify", "sh") for h in hooks.values())
    assert "recheck" in hooks["cips-verify-certificates"]["entry"] and not hooks["cips-verify-certificates"]["pass_filenames"]
    action = yaml.safe_load((ROOT / "action.yml").read_text())
    assert action["runs"]["using"] == "composite"
    steps = action["runs"]["steps"]
    scripts = [s.get("run", "") for s in steps]
    assert any("check" in s and "--expect" in s for s in scripts) and any(" recheck " in s for s in scripts)
    assert any(s.get("uses", "").startswith("github/codeql-action/upload-sarif@") for s in steps)
    for script in filter(None, scripts):
        subprocess.run(["bash", "-n"], input=script, text=True, check=True)
        assert "${{" not in script, "inputs reach scripts through env, never pasted into the shell text"


def _step(name_part: str) -> str:
    steps = yaml.safe_load((ROOT / "action.yml").read_text())["runs"]["steps"]
    return next(s["run"] for s in steps if name_part in s.get("name", ""))


@pytest.mark.slow
def test_the_action_gates_on_verdicts_staleness_and_recheck(tmp_path: Path) -> None:
    repo = _repository(
        tmp_path, {"good.yaml": "v2v_platoon.yaml", "bad.yaml": "v2v_platoon_published.yaml"}, "bad.yaml refuted\n"
    )
    env = {
        **os.environ,
        **GIT,
        "CIPS_VERIFY": str(Path(sys.executable).parent / "cips-verify"),
        "SPECS": "specs/",
        "EXPECT": "specs/EXPECTED",
        "CERTIFICATES": "certificates",
        "JOBS": "1",
        "SARIF": "out.sarif",
    }
    check, recheck = _step("expected verdict"), _step("Re-check")

    def run(script: str, **extra: str) -> subprocess.CompletedProcess:
        return subprocess.run(["bash", "-e", "-c", script], cwd=repo, env={**env, **extra}, capture_output=True, text=True)

    first = run(check)
    assert first.returncode == 1 and "stale" in first.stdout, first.stdout + first.stderr  # no certificates yet
    _git(repo, "add", "certificates")
    _git(repo, "commit", "-q", "-m", "certificates")
    assert run(check).returncode == 0 and (repo / "out.sarif").exists()
    assert run(recheck).returncode == 0
    assert run(check, EXPECT="").returncode == 1  # without the manifest the refutation fails the gate
    (repo / "specs" / "EXPECTED").write_text("")
    assert run(check).returncode == 1


@pytest.fixture(scope="module")
def clean_clone(tmp_path_factory: pytest.TempPathFactory) -> Path:
    pytest.importorskip("pre_commit", reason="pre-commit is in the test extras")
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout: pre-commit try-repo needs the repository's history")
    clone = tmp_path_factory.mktemp("hooks") / "cips-verify"
    subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True, capture_output=True)
    return clone


@pytest.mark.slow
def test_pre_commit_try_repo_passes_a_good_spec_and_fails_a_bad_one(clean_clone: Path, tmp_path: Path) -> None:
    repo = _repository(tmp_path, {"good.yaml": "v2v_platoon.yaml", "bad.yaml": "v2v_platoon_published.yaml"})
    env = {**os.environ, **GIT, "PRE_COMMIT_HOME": str(tmp_path / "pre-commit-home")}

    def attempt(spec: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [sys.executable, "-m", "pre_commit", "try-repo", str(clean_clone), "cips-verify-check", "--files", f"specs/{spec}"],
            cwd=repo,
            env=env,
            capture_output=True,
            text=True,
            timeout=900,
        )

    good, bad = attempt("good.yaml"), attempt("bad.yaml")
    assert good.returncode == 0 and "Passed" in good.stdout, good.stdout + good.stderr
    assert bad.returncode == 1 and "REFUTED" in bad.stdout and "claims.robust_region" in bad.stdout, bad.stdout + bad.stderr
