"""The re-checker imports nothing of the code that writes certificates (STYLE principle 5)."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

from .conftest import ROOT

PACKAGE = ROOT / "cips_verify" / "certificates"
KERNEL = ROOT / "cips_verify" / "kernel"
TRUSTED = ("recheck", "format", "meaning", "solvers")  # the re-checker and what it may import, besides the kernel
KERNEL_MODULES = tuple(sorted(p.stem for p in KERNEL.glob("*.py") if p.stem != "__init__"))
STDLIB = set(sys.stdlib_module_names)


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


def test_trusted_modules_import_only_the_stdlib_the_solvers_and_each_other():
    for name in TRUSTED:
        for level, module in _imports(PACKAGE / f"{name}.py"):
            top = module.split(".")[0]
            if level == 0:
                assert top in STDLIB or top in ("z3", "cvc5"), f"{name}.py imports {module}"
            else:
                assert (level == 1 and top in TRUSTED) or (level == 2 and module.startswith("kernel")), \
                    f"{name}.py imports {'.' * level}{module}"


def test_the_kernel_imports_only_the_stdlib_pyyaml_and_itself():
    for name in KERNEL_MODULES:
        for level, module in _imports(KERNEL / f"{name}.py"):
            top = module.split(".")[0]
            if level == 0:
                assert top in STDLIB or top == "yaml", f"kernel/{name}.py imports {module}"
            else:
                assert level == 1 and top in KERNEL_MODULES, f"kernel/{name}.py imports {'.' * level}{module}"
    assert _imports(KERNEL / "__init__.py") == []


def test_the_package_init_imports_nothing():
    assert _imports(PACKAGE / "__init__.py") == []


BLOCKER = """
import importlib.abc, sys
ALLOWED = {"cips_verify", "cips_verify.certificates", "cips_verify.kernel",
           *(f"cips_verify.certificates.{m}" for m in %r), *(f"cips_verify.kernel.{m}" for m in %r)}
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in ("cips_verify", "sympy", "numpy") and name not in ALLOWED:
            raise ImportError(f"the re-checker tried to import {name}")
        return None
sys.meta_path.insert(0, Block())
from cips_verify.certificates import recheck
code = recheck.main(["certificates/v2v_platoon_published.json", "certificates/cassini_peanut.json"])
loaded = sorted(m for m in sys.modules if m.startswith("cips_verify"))
print(loaded)
raise SystemExit(code)
"""


def test_recheck_runs_with_the_rest_of_the_package_unimportable():
    done = subprocess.run([sys.executable, "-c", BLOCKER % (TRUSTED, KERNEL_MODULES)], cwd=ROOT, capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.count("RE-VERIFIED") == 2
    assert done.stdout.count("re-derived from the spec by the kernel") == 2
    loaded = ast.literal_eval(done.stdout.strip().splitlines()[-1])  # the list printed above
    assert set(loaded) <= {"cips_verify", "cips_verify.certificates", "cips_verify.kernel",
                           *(f"cips_verify.certificates.{m}" for m in TRUSTED), *(f"cips_verify.kernel.{m}" for m in KERNEL_MODULES)}
