"""The trusted kernel stays small enough to read in a sitting.

The rule: the statements of cips_kernel/*.py, not counting the four modules that only run,
print or store what the kernel decides (recheck: the command line and its report; solvers: the
z3 and cvc5 runners; format: the file format and digests; meaning: freshness), stay under 3,000.
A statement is a node of Python's grammar (an assignment, a return, an if, a def ...), however
the formatter lays it out over lines; docstrings carry the arguments a reader checks the code
against and are not counted. The rule counted code lines (at most 3,200, 3,109 used) until the
code was formatted with ruff, which lays long statements over several lines; the same code has
2,872 statements.
"""

from __future__ import annotations

import ast
from pathlib import Path

KERNEL = Path(__file__).resolve().parents[2] / "cips_kernel"
NOT_COUNTED = {"recheck", "solvers", "format", "meaning"}
LIMIT = 3000


def statements(source: str) -> int:
    """The statements of a module, its docstrings (a string expression on its own) left out."""
    return sum(
        1
        for node in ast.walk(ast.parse(source))
        if isinstance(node, ast.stmt)
        and not (isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant) and isinstance(node.value.value, str))
    )


def test_statements_count_by_hand():
    """A def with a docstring, a comment, an assignment laid over three lines and a return: 3
    statements (the def, the assignment, the return)."""
    source = 'def f():\n    """One.\n\n    Two."""\n    # why\n    x = (\n        1\n    )\n    return x\n'
    assert statements(source) == 3


def test_the_kernel_has_fewer_than_3000_statements():
    counted = {
        p.name: statements(p.read_text(encoding="utf-8")) for p in sorted(KERNEL.glob("*.py")) if p.stem not in NOT_COUNTED
    }
    assert sum(counted.values()) < LIMIT, sorted(counted.items(), key=lambda item: -item[1])
