"""The trusted package imports nothing of the code that writes certificates: `cips_kernel` reads
the spec and the certificate with the standard library, pyyaml and the solvers alone, so a bug in
`cips_verify` cannot also pass the re-check (docs: the trust boundary)."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

from .conftest import ROOT

KERNEL = ROOT / "cips_kernel"
MODULES = tuple(sorted(p.stem for p in KERNEL.glob("*.py") if p.stem != "__init__"))
STDLIB = set(sys.stdlib_module_names)
OUTSIDE = ("yaml", "z3", "cvc5")  # the only third-party imports the trusted package may make


def _imports(path: Path) -> list[tuple[int, str]]:
    """(level, module) of every import: level 0 absolute, 1 for `from . import x`."""
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found += [(0, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            names = [node.module] if node.module else [alias.name for alias in node.names]
            found += [(node.level, name) for name in names]
    return found


def test_the_trusted_package_imports_only_the_stdlib_pyyaml_the_solvers_and_itself():
    for name in MODULES:
        for level, module in _imports(KERNEL / f"{name}.py"):
            top = module.split(".")[0]
            if level == 0:
                assert top in STDLIB or top in OUTSIDE, f"cips_kernel/{name}.py imports {module}"
            else:
                assert level == 1 and top in MODULES, f"cips_kernel/{name}.py imports {'.' * level}{module}"
    assert _imports(KERNEL / "__init__.py") == []


def test_the_certificates_package_init_imports_nothing():
    assert _imports(ROOT / "cips_verify" / "certificates" / "__init__.py") == []


BLOCKER = """
import importlib.abc, sys
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in ("cips_verify", "sympy", "numpy"):
            raise ImportError(f"the re-checker tried to import {name}")
        return None
sys.meta_path.insert(0, Block())
from cips_kernel import recheck
code = recheck.main(["certificates/v2v_platoon_published.json", "certificates/cassini_peanut.json"])
print(sorted(m for m in sys.modules if m.startswith("cips_verify")))
raise SystemExit(code)
"""


def test_recheck_runs_with_the_rest_of_the_project_unimportable():
    done = subprocess.run([sys.executable, "-c", BLOCKER], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.count("RE-VERIFIED") == 2
    assert done.stdout.count("re-derived from the spec by the kernel") == 2
    assert ast.literal_eval(done.stdout.strip().splitlines()[-1]) == []  # nothing of cips_verify was loaded
