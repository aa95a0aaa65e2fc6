"""Running cppcheck's MISRA C:2012 addon on a generated header and sorting its findings by category.

cppcheck 2.10 (Debian's `cppcheck`) reports rule numbers only (`misra-c2012-8.10`), not their
category, and without `-DFLT_EVAL_METHOD=0` it analyses no configuration of our headers at all
(every one stops at their `#error`) and reports nothing: so the caller always checks, on a
deliberately bad snippet, that the addon really reports. A rule missing from both tables below
counts as Required: an unknown finding fails, it is never waved through.

The addon of cppcheck 2.10 does not see Rule 10.1 on bool operands (`a & b` with a, b bool):
cppcheck's own inconclusive style check `bitwiseOnBoolean` does, so cppcheck's own style and
warning checks run too, and any finding of theirs counts as blocking ("cppcheck").
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from collections import Counter
from pathlib import Path

# MISRA C:2012 with Amendments 1 and 2: the Mandatory and the Advisory rules; every other rule is Required
MANDATORY = frozenset("9.1 12.5 13.6 17.3 17.4 17.6 19.1 21.13 21.17 21.18 21.19 21.20 22.2 22.5 22.6".split())
ADVISORY = frozenset(
    """1.2 2.3 2.4 2.5 2.6 2.7 4.2 5.9 8.7 8.9 8.11 8.13 10.5 11.4 11.5 12.1 12.3 12.4 13.3 13.4
                        15.1 15.4 15.5 17.5 17.8 18.4 18.5 19.2 20.1 20.5 20.10 21.12""".split()
)
FINDING = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+):(?P<id>\w[\w.-]*)$")
MISRA = "misra-c2012-"


def category(finding: str) -> str:
    """'mandatory', 'required' or 'advisory' for a MISRA rule ('8.10'), 'cppcheck' for cppcheck's own check ids."""
    if not finding.startswith(MISRA):
        return "cppcheck"
    rule = finding.removeprefix(MISRA)
    return "mandatory" if rule in MANDATORY else "advisory" if rule in ADVISORY else "required"


def cppcheck() -> str | None:
    return shutil.which("cppcheck")


def findings(source: Path) -> list[tuple[str, int, str]]:
    """(file name, line, id) for every finding in `source` and the headers it includes: 'misra-c2012-2.5', 'bitwiseOnBoolean'.

    The addon (a Python script) runs on this interpreter, not on whatever `python3` is first on
    PATH: the same on every machine, and a version manager's shim took half of each run here."""
    done = subprocess.run(
        [
            cppcheck() or "cppcheck",
            "--addon=misra",
            f"--addon-python={sys.executable}",
            "--enable=style,warning,portability",
            "--inconclusive",
            "--std=c99",
            "-DFLT_EVAL_METHOD=0",
            "-q",
            "--template={file}:{line}:{id}",
            str(source),
        ],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=source.parent,
    )
    assert done.returncode == 0, f"cppcheck failed ({done.returncode}): {done.stderr[-2000:]}"
    out = []
    for line in done.stderr.splitlines():
        match = FINDING.match(line.strip())
        if match:
            out.append((Path(match["file"]).name, int(match["line"]), match["id"]))
        else:
            assert not line.strip(), f"a cppcheck line this parser does not read: {line!r}"
    return out


def by_category(found: list[tuple[str, int, str]]) -> Counter:
    return Counter(category(rule) for _, _, rule in found)
