"""The code examples of the documentation, read from its Markdown (docs/**/*.md and README.md).

The convention (docs/reference/development.md, "Examples that are tested"):

- A fenced ```yaml block whose document is a mapping with a `cips` key is a full spec. It must be
  named by a marker comment on the line before the fence, `<!-- spec: NAME.yaml -->`; the test
  writes it under that name into the page's working directory, and some ```console command of
  the same page must read it (so its verdict and numbers are shown and compared). A YAML block
  that is not a full spec (a fragment, a workflow) is not run.
- A fenced ```console block holds commands, each on a line starting with `$ cips-verify `, and
  after each the output it prints. A command may end with a comment `# exits N`; without one it
  must exit 0. The page's console blocks run in order in one working directory that holds the
  page's named specs and `specs/` (the repository's). ```sh blocks are not run (installs, CI
  lines, commands without shown output).
- Output is compared line by line, with runs of blanks read as one blank and trailing blanks
  dropped. A shown line `...` stands for any number of lines; `...` inside a line for any text.
  Timings vary between runs, so an obligation's `0.003s` and a verdict line's closing `in 0.05 s`
  are compared as "a time"; every other number must be the one printed. Trailing blank lines
  of the output and of the block are left out.

Only `cips-verify` commands run, split like a shell would (no pipes, no redirection), so a page
cannot make the test run anything else.
"""

from __future__ import annotations

import re
import shlex
from dataclasses import dataclass
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
PAGES = sorted((ROOT / "docs").rglob("*.md")) + [ROOT / "README.md"]
FENCE = re.compile(r"^```(\w*)\n(.*?)^```$", re.MULTILINE | re.DOTALL)
SPEC_MARKER = re.compile(r"<!-- spec: ([\w.-]+\.yaml) -->\n$")
EXITS = re.compile(r"\s+#\s*exits?\s+(\d+)\s*$")
TIME = re.compile(r"\b\d+\.\d{3}s\b|(?<=\)) in \d+(?:\.\d+)? s$")  # an obligation's seconds; a verdict line's


@dataclass(frozen=True)
class Command:
    """One `$ cips-verify ...` line of a console block, the output shown under it, the exit expected."""

    page: Path
    line: int
    argv: tuple[str, ...]
    shown: tuple[str, ...]
    exit_code: int


@dataclass(frozen=True)
class SpecBlock:
    page: Path
    line: int
    name: str | None
    text: str


def where(page: Path) -> str:
    """The page as the repository names it (a page of a test's own may lie elsewhere)."""
    return str(page.relative_to(ROOT)) if page.is_relative_to(ROOT) else str(page)


def _blocks(page: Path):
    text = page.read_text(encoding="utf-8")
    for match in FENCE.finditer(text):
        yield match.group(1), match.group(2), text[: match.start()], text.count("\n", 0, match.start()) + 1


def spec_blocks(page: Path) -> list[SpecBlock]:
    """The full specs of a page: ```yaml blocks whose document has a `cips` key."""
    found = []
    for language, body, before, line in _blocks(page):
        if language != "yaml":
            continue
        document = yaml.safe_load(body)
        if isinstance(document, dict) and "cips" in document:
            marker = SPEC_MARKER.search(before)
            found.append(SpecBlock(page, line, marker.group(1) if marker else None, body))
    return found


def commands(page: Path) -> list[Command]:
    """Every command of the page's ```console blocks, in order."""
    found: list[Command] = []
    for language, body, _, line in _blocks(page):
        if language != "console":
            continue
        current: list | None = None
        for offset, text in enumerate(body.splitlines()):
            if text.startswith("$ "):
                if current:
                    found.append(_command(page, *current))
                current = [line + 1 + offset, text[2:], []]
            elif current is None:
                raise ValueError(f"{where(page)}:{line + 1 + offset}: output before any '$ ' command")
            else:
                current[2].append(text)
        if current:
            found.append(_command(page, *current))
    return found


def _command(page: Path, line: int, text: str, shown: list[str]) -> Command:
    exits = EXITS.search(text)
    command = text[: exits.start()] if exits else text
    argv = tuple(shlex.split(command))
    if not argv or argv[0] != "cips-verify" or any(a in {"|", ">", "<", "&&", ";"} for a in argv):
        raise ValueError(f"{where(page)}:{line}: only plain `cips-verify ...` commands run: {text!r}")
    return Command(page, line, argv, tuple(shown), int(exits.group(1)) if exits else 0)


def _normal(line: str) -> str:
    return TIME.sub("<time>", re.sub(r"\s+", " ", line.rstrip()))


def pattern(shown: tuple[str, ...]) -> re.Pattern:
    """The shown lines as one pattern over the whole normalised output (each line ends in a newline)."""
    parts = []
    for line in _trimmed(shown):
        if line.strip() == "...":
            parts.append(r"(?:[^\n]*\n)*?")
        else:
            pieces = [re.escape(piece) for piece in _normal(line).split("...")]
            parts.append("[^\n]*".join(pieces) + r"\n")
    return re.compile("".join(parts))


def _trimmed(shown: tuple[str, ...]) -> tuple[str, ...]:
    """Without the blank lines that end a block (as the output is without its trailing ones)."""
    end = len(shown)
    while end and not shown[end - 1].strip():
        end -= 1
    return shown[:end]


def matches(shown: tuple[str, ...], output: str) -> bool:
    actual = "".join(_normal(line) + "\n" for line in output.rstrip().splitlines())
    return pattern(shown).fullmatch(actual) is not None
