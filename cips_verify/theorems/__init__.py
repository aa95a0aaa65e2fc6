"""The paper's theorems, machine-checked: corrected forms, published counterexamples, mutations.

One module per result (Def 3.2, Thm 4.1, Lem 4.2, Lem 4.3, Lem 4.4, Thm 4.5, Thm 4.7, Thm 4.8,
Thm 4.9, Thm 4.10, Alg 2), each exposing `THEOREMS`. Ids are stable: the corrected forms are
`thm-4.1`, `lem-4.2`, `lem-4.3`, `lem-4.4`, `thm-4.5`, `thm-4.7`, `thm-4.8`, `thm-4.9`,
`thm-4.10.1`, `thm-4.10.2`, `thm-4.10.3`, `alg-2`; variants in other scopes append a suffix
(`.metric`, `.2d-euclid`, ...), false published statements append `.published`, mutations
`.mutation-<what>`.

    run_all(timeout_s)   decide every theorem (unknown is never a pass)
    write_smt2(dir)      one <id>.smt2 per theorem, re-checkable by any SMT-LIB2 solver

The `cips-verify prove` subcommand that runs them is cips_verify/cli/theorems.py.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from . import alg_2, def_3_2, lem_4_2, lem_4_3, lem_4_4, thm_4_1, thm_4_5, thm_4_7, thm_4_8, thm_4_9, thm_4_10
from .base import NegatedStatement, Theorem, TheoremResult
from .runner import run_many, run_theorem
from .smt2 import smt2_text, write_smt2_files

THEOREMS: tuple[Theorem, ...] = (
    *def_3_2.THEOREMS,
    *thm_4_1.THEOREMS,
    *lem_4_2.THEOREMS,
    *lem_4_3.THEOREMS,
    *lem_4_4.THEOREMS,
    *thm_4_5.THEOREMS,
    *thm_4_7.THEOREMS,
    *thm_4_8.THEOREMS,
    *thm_4_9.THEOREMS,
    *thm_4_10.THEOREMS,
    *alg_2.THEOREMS,
)

BY_ID: dict[str, Theorem] = {t.id: t for t in THEOREMS}
assert len(BY_ID) == len(THEOREMS), "theorem ids must be unique"


def select(ids: Iterable[str]) -> list[Theorem]:
    """The theorems named by `ids`: an exact id, or an id prefix ending at a dot boundary
    (`lem-4.2` selects `lem-4.2` and `lem-4.2.*`). Raises KeyError for a name that selects none."""
    chosen: list[Theorem] = []
    for name in ids:
        hits = [t for t in THEOREMS if t.id == name or t.id.startswith(name + ".")]
        if not hits:
            raise KeyError(name)
        chosen += [t for t in hits if t not in chosen]
    return chosen


def run_all(timeout_s: float = 10.0, theorems: Iterable[Theorem] | None = None) -> list[TheoremResult]:
    """Decide every theorem (or the given ones), reported in registry order (runner.run_many)."""
    return run_many(list(THEOREMS if theorems is None else theorems), timeout_s)


def write_smt2(directory: str | Path, theorems: Iterable[Theorem] | None = None) -> list[Path]:
    """Write `<id>.smt2` for every theorem (or the given ones) into `directory`."""
    return write_smt2_files(THEOREMS if theorems is None else theorems, directory)


__all__ = [
    "BY_ID",
    "NegatedStatement",
    "THEOREMS",
    "Theorem",
    "TheoremResult",
    "run_all",
    "run_theorem",
    "select",
    "smt2_text",
    "write_smt2",
]
