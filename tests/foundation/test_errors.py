"""A package the install lacks is exit 3 and one line with the exact `pip install`, never exit 4.

Each run below starts a fresh interpreter whose path finder does not see one package, as on a
machine where it was never installed, and runs the command that needs it. The pip line is
the requirement pyproject.toml declares (core or extra), read here from pyproject.toml itself.
"""

from __future__ import annotations

import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from cips_verify.cli import main as cli
from cips_verify.foundation.errors import ExitCode, MissingModule, optional, requirement

ROOT = Path(__file__).resolve().parents[2]
PROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
DECLARED = [*PROJECT["dependencies"], *(r for extra in PROJECT["optional-dependencies"].values() for r in extra)]

BLOCKED = """
import importlib.machinery, sys
class Absent(importlib.machinery.PathFinder):
    @classmethod
    def find_spec(cls, name, path=None, target=None):
        if name.split(".")[0] == {package!r}:
            return None
        return super().find_spec(name, path, target)
sys.meta_path[:] = [Absent if f is importlib.machinery.PathFinder else f for f in sys.meta_path]
{body}
"""  # the path finder with one package gone: import fails and find_spec says None, as without it


def declared(package: str) -> str:
    """pyproject.toml's requirement for `package`, spaces removed (`cvc5==1.4.2`)."""
    return next(r.split(";")[0].replace(" ", "") for r in DECLARED if r.startswith(package))


def without(package: str, *argv: str, body: str | None = None) -> subprocess.CompletedProcess:
    body = body or f"from cips_verify.cli.main import main\nraise SystemExit(main({list(argv)!r}))"
    return subprocess.run(
        [sys.executable, "-c", BLOCKED.format(package=package, body=body)], cwd=ROOT, capture_output=True, text=True, timeout=300
    )


def said(done: subprocess.CompletedProcess, purpose: str, package: str) -> None:
    """Exit 3, the one line naming what needs the package and the pip command, no traceback."""
    text = done.stdout + done.stderr
    assert done.returncode == ExitCode.INVALID, text
    line = f"{purpose} needs {package}, which is not installed: pip install '{declared(package)}'"
    assert line in text, text
    assert "Traceback" not in text and "internal error" not in text, text


def test_the_pip_line_is_the_requirement_pyproject_declares():
    """cvc5 is pinned (==1.4.2) for the re-checker; matplotlib is the plots extra (>=3.8)."""
    assert requirement("cvc5") == declared("cvc5") == "cvc5==1.4.2"
    assert requirement("matplotlib") == declared("matplotlib")
    assert requirement("not-a-dependency") == "not-a-dependency"


def test_optional_names_the_package_and_the_purpose():
    with pytest.raises(MissingModule) as caught:
        optional("no_such_package_here.sub", "a test")
    assert str(caught.value) == ("a test needs no_such_package_here, which is not installed: pip install 'no_such_package_here'")
    assert optional("json", "a test") is sys.modules["json"]


def test_a_missing_module_of_our_own_is_a_bug_not_a_missing_package():
    with pytest.raises(ModuleNotFoundError):
        optional("cips_verify.no_such_module", "a test")


@pytest.mark.parametrize(("name", "code"), [("yaml", ExitCode.INVALID), ("cips_verify.gone", ExitCode.INTERNAL)])
def test_an_import_outside_optional_is_caught_by_the_command_line(monkeypatch, capsys, name, code):
    """A package missing anywhere (here raised where the command starts) is exit 3 with its pip
    line; a module of cips-verify missing is a bug of ours, exit 4."""

    def dispatch(argv, debug):
        raise ModuleNotFoundError(f"No module named {name!r}", name=name)

    monkeypatch.setattr(cli, "_dispatch", dispatch)
    assert cli.main(["check", "specs/v2v_platoon.yaml"]) == code
    err = capsys.readouterr().err
    if code == ExitCode.INVALID:
        assert err == f"cips-verify: check needs yaml, which is not installed: pip install '{declared('pyyaml')}'\n"
    else:
        assert "internal error" in err


@pytest.mark.slow  # sympy and the spec's first SOS program: about 3 s
def test_check_of_a_non_convex_set_without_clarabel():
    said(without("clarabel", "check", "specs/cassini_peanut.yaml"), "the SOS solve (a bounded non-convex A)", "clarabel")


@pytest.mark.slow  # the whole SOS check, then the volume: about 6 s
def test_check_volume_without_casadi():
    said(without("casadi", "check", "specs/cassini_peanut.yaml", "--volume"), "check --volume", "casadi")


def test_recheck_without_cvc5_from_the_api():
    body = (
        "import cips_verify\ntry:\n    cips_verify.recheck('certificates/v2v_platoon.json')\n"
        "except cips_verify.foundation.errors.MissingModule as exc:\n    print(exc)\n    raise SystemExit(3)"
    )
    said(without("cvc5", body=body), "recheck (the second solver)", "cvc5")


@pytest.mark.slow  # a simulation of v2v_platoon: about 3 s
def test_simulate_plot_without_matplotlib(tmp_path):
    said(
        without("matplotlib", "simulate", "specs/v2v_platoon.yaml", "--plot", str(tmp_path / "figures")),
        "simulate --plot",
        "matplotlib",
    )
    assert not (tmp_path / "figures").exists() or not any((tmp_path / "figures").iterdir())


def test_recheck_without_cvc5_from_the_command_line():
    """The re-checker (cips_kernel, which imports nothing of cips_verify) says it in the same words."""
    said(without("cvc5", "recheck", "certificates/v2v_platoon.json"), "recheck (the second solver)", "cvc5")
