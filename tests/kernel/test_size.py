"""The trusted kernel stays small enough to read in a sitting.

The rule: the code lines of cips_kernel/*.py, not counting the four modules that only run,
print or store what the kernel decides (recheck: the command line and its report; solvers: the
z3 and cvc5 runners; format: the file format and digests; meaning: freshness), stay under 3,200.
A code line is one that is not blank, not a comment and not part of a docstring: docstrings
carry the arguments a reader checks the code against and are not held down. The count was 2,836
when the rule was set at 3,000; the re-derivation of chance constraints (envelopes, about 190
lines) took it to 3,061 and held queries as bracket evidence (`brackets._held`) to 3,109; the
limit is 3,200.
"""

from __future__ import annotations

import ast
from pathlib import Path

KERNEL = Path(__file__).resolve().parents[2] / "cips_kernel"
NOT_COUNTED = {"recheck", "solvers", "format", "meaning"}
LIMIT = 3200


def code_lines(source: str) -> int:
    """Lines that are not blank, not comments and not inside a docstring."""
    docstrings = set()
    for node in ast.walk(ast.parse(source)):
        body = getattr(node, "body", None)
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef) and body and \
                isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) and \
                isinstance(body[0].value.value, str):
            docstrings.update(range(body[0].lineno, body[0].end_lineno + 1))
    return sum(1 for number, line in enumerate(source.splitlines(), 1)
               if line.strip() and not line.strip().startswith("#") and number not in docstrings)


def test_code_lines_counts_by_hand():
    """A docstring of two lines, a comment, a blank line and two statements: 2 code lines."""
    source = 'def f():\n    """One.\n\n    Two."""\n    # why\n\n    return 1\n'
    assert code_lines(source) == 2


def test_the_kernel_has_fewer_than_3200_code_lines():
    counted = {p.name: code_lines(p.read_text(encoding="utf-8")) for p in sorted(KERNEL.glob("*.py"))
               if p.stem not in NOT_COUNTED}
    assert sum(counted.values()) < LIMIT, sorted(counted.items(), key=lambda item: -item[1])
