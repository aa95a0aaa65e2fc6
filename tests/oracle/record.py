"""Counts of the generated cases and of what they found, printed at the end of the session."""

from __future__ import annotations

import os
from collections import Counter

CASES: Counter[str] = Counter()  # family -> specs checked
VERDICTS: Counter[str] = Counter()  # "proved"/"refuted"/"unknown"/"invalid"/"crash" of whole runs
FOUND: Counter[str] = Counter()  # disagreement kind (known-open class in brackets)
UNDECIDED: Counter[str] = Counter()  # obligations the oracle leaves undecided, per id
FIRST: dict[str, str] = {}  # disagreement kind -> the first spec that showed it (ORACLE_SHOW=1 prints them)


def summary() -> list[str]:
    if not CASES:
        return []
    lines = [
        f"oracle: {sum(CASES.values())} generated specs checked ({', '.join(f'{k} {v}' for k, v in sorted(CASES.items()))})",
        f"oracle: run verdicts {dict(sorted(VERDICTS.items()))}",
    ]
    lines.append(f"oracle: disagreements {dict(sorted(FOUND.items())) or 'none'}")
    if UNDECIDED:
        lines.append(f"oracle: claims the oracle left undecided {dict(sorted(UNDECIDED.items()))}")
    if os.environ.get("ORACLE_SHOW"):
        for kind, source in sorted(FIRST.items()):
            lines += [f"oracle: first spec showing {kind}:", *source.splitlines()]
    return lines
