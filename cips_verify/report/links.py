"""Where a report's ids are documented: each obligation id is an anchor of the obligations
reference page, each correction E1..E12 a page of its own with an anchor of its name (the docs
site built from docs/ by MkDocs, which serves each page of docs/ at its path without .md, as a
directory). The site's address is the user's (`check --docs-url`): a report that links to a
guessed one would mislead, so without it the HTML and SARIF reports carry the ids, unlinked."""

from __future__ import annotations

import re

PAGES = {"obligation": "reference/obligations", "correction": "corrections/{id}"}


def obligation(base: str, oid: str) -> str:
    return f"{base.rstrip('/')}/{PAGES['obligation']}/#{oid}"


def correction(base: str, eid: str) -> str:
    name = eid.strip().lower()
    return f"{base.rstrip('/')}/{PAGES['correction'].format(id=name)}/#{name}"


def corrections(text: str) -> list[str]:
    """The correction ids of an obligation's erratum label ('E1, E2' -> ['E1', 'E2'])."""
    return re.findall(r"E\d+", text or "")
