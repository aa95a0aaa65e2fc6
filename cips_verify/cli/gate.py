"""The CI gate's manifest of expected outcomes (`--expect specs/EXPECTED`).

A directory of specs may hold specs that are meant to fail: the paper's published numbers
(corrections E1, E3) must be refuted, and a regression corpus keeps known failures on purpose. The
manifest says, per spec file (relative to the manifest's directory), the verdict `check`
must give and, optionally, what `recheck` of its certificate must give:

    # file                      check     recheck
    v2v_platoon_published.yaml  refuted               # the paper's 5.55 m (correction E1)
    disk_obstacle.yaml          proved    undecided   # cvc5 cannot decide one query

A spec that is not listed must be proved and its certificate re-verified: a new spec is held
to the strict default until someone writes down, in review, why it is not. Any outcome other
than the expected one fails the gate, including a refutation that has started to pass.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..foundation.errors import UsageError

CHECK = ("proved", "refuted", "unknown", "error")
RECHECK = ("re-verified", "failed", "undecided")


@dataclass(frozen=True, slots=True)
class Expected:
    check: str = "proved"
    recheck: str = "re-verified"
    where: str = "default"  # manifest file:line, for messages


@dataclass(frozen=True, slots=True)
class Manifest:
    entries: tuple[tuple[Path, Expected], ...]

    def expected(self, spec: Path) -> Expected:
        target = spec.resolve()
        for path, expected in self.entries:
            if path == target:
                return expected
        return Expected()


def load(path: str) -> Manifest:
    file = Path(path)
    try:
        lines = file.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise UsageError(f"{path}: cannot read the expectations manifest ({exc.strerror})") from None
    entries = []
    for number, line in enumerate(lines, 1):
        fields = line.split("#", 1)[0].split()
        if not fields:
            continue
        where = f"{path}:{number}"
        if len(fields) not in (2, 3) or fields[1] not in CHECK or (len(fields) == 3 and fields[2] not in RECHECK):
            raise UsageError(
                f"{where}: write 'FILE CHECK [RECHECK]' with CHECK one of {', '.join(CHECK)} and "
                f"RECHECK one of {', '.join(RECHECK)}; got {line.strip()!r}"
            )
        spec = (file.parent / fields[0]).resolve()
        if not spec.exists():
            raise UsageError(f"{where}: {fields[0]} does not exist next to {path}: remove the line or fix the name")
        entries.append((spec, Expected(fields[1], fields[2] if len(fields) == 3 else "re-verified", where)))
    return Manifest(tuple(entries))
