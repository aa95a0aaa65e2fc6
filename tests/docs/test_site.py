"""The documentation site builds with every warning an error, and every id the tool prints has its page.

- `mkdocs build --strict` (mkdocs.yml: broken links and anchors are warnings, so errors here) into a
  temporary directory; the built HTML is then read again by this test's own link check, so a
  link to a missing page or anchor fails even if MkDocs stopped validating one kind of link.
- Every correction id the code names (the reports print 'correction E6' from an obligation's or a
  theorem's label; docstrings and messages say 'correction E5') resolves to its page,
  the page corrections/eN.md, whose title carries the stable anchor #eN.
- Every obligation id the code uses (the `Meta` labels, and any "family.name" string of
  cips_verify and cips_kernel that is not a spec key) has the anchor #<id> on the obligations page,
  and the page's hand-written list says what each proves.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urldefrag

import pytest

from .examples import ROOT

CODE = [*sorted((ROOT / "cips_verify").rglob("*.py")), *sorted((ROOT / "cips_kernel").rglob("*.py"))]


def _hooks():
    """docs/hooks.py, loaded by path: the same functions that generate the pages' tables."""
    spec = importlib.util.spec_from_file_location("cips_docs_hooks", ROOT / "docs" / "hooks.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


HOOKS = _hooks()


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    pytest.importorskip("mkdocs", reason="the docs build needs mkdocs: pip install -e '.[test]' installs it")
    pytest.importorskip("material", reason="the docs build needs mkdocs-material: pip install -e '.[test]'")
    pytest.importorskip("mkdocstrings", reason="the docs build needs mkdocstrings[python]: pip install -e '.[test]'")
    out = tmp_path_factory.mktemp("site")
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    done = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--config-file", str(ROOT / "mkdocs.yml"), "--site-dir", str(out)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, f"mkdocs build --strict failed:\n{done.stderr}"
    assert "WARNING" not in done.stderr, done.stderr
    return out


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.ids: set[str] = set()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if attrs.get("id"):
            self.ids.add(attrs["id"])
        if tag == "a" and attrs.get("href"):
            self.links.append(attrs["href"])


def _read(page: Path) -> _Page:
    parsed = _Page()
    parsed.feed(page.read_text(encoding="utf-8"))
    return parsed


def _ids(site: Path, page: str) -> set[str]:
    return _read(site / page / "index.html").ids


def test_every_link_of_the_built_site_reaches_its_page_and_anchor(site):
    # An internal link is relative ('../corrections/e6/#e6'); the file it names must exist and hold the id.
    # 404.html links from the site's root ('/tutorial/'): it is served at any depth, so it cannot be relative
    pages = {p: _read(p) for p in site.rglob("*.html") if "assets" not in p.parts and p.name != "404.html"}
    broken = []
    for page, parsed in pages.items():
        for href in parsed.links:
            if re.match(r"^[a-z]+:|^//", href):
                continue
            path, fragment = urldefrag(href)
            target = (page.parent / unquote(path)).resolve() if path else page
            if target.is_dir():
                target = target / "index.html"
            if target not in pages and not target.exists():
                broken.append(f"{page.relative_to(site)}: {href} (no such page)")
            elif fragment and target in pages and unquote(fragment) not in pages[target].ids:
                broken.append(f"{page.relative_to(site)}: {href} (no such anchor)")
    assert len(pages) > 30
    assert not broken, "\n".join(broken)


def test_the_site_needs_nothing_from_the_network(site):
    # font: false in mkdocs.yml; no page loads a font, script or style from another host.
    remote = []
    for page in site.rglob("*.html"):
        for match in re.finditer(r'<(?:link|script)[^>]+(?:href|src)="((?:https?:)?//[^"]+)"', page.read_text("utf-8")):
            remote.append(f"{page.relative_to(site)}: {match.group(1)}")
    assert not remote, "\n".join(remote[:10])


def _code_corrections() -> dict[str, str]:
    """Every correction id named in the code, with one place that names it."""
    found: dict[str, str] = {}
    said = re.compile(r"\bcorrections?\s+(E\d+(?:(?:,\s*|\s+and\s+|\s*/\s*)E\d+)*)")
    labelled = re.compile(r"\berratum\s*=\s*\"([^\"]*)\"")
    for path in CODE:
        text = path.read_text(encoding="utf-8")
        for match in [*said.finditer(text), *labelled.finditer(text)]:
            for eid in re.findall(r"E\d+", match.group(1)):
                found.setdefault(eid, f"{path.relative_to(ROOT)}:{text.count(chr(10), 0, match.start()) + 1}")
    for label in [*HOOKS.obligations(), *HOOKS.theorems()]:
        for eid in HOOKS.correction_ids(label.erratum):
            found.setdefault(eid, f"the label of {label.id}")
    return found


def test_the_code_names_the_corrections_the_reports_print():
    # The reports print 'correction ' + an obligation's erratum label: E1, E3, E5..E10 at least
    # label obligations (v2v_platoon's report alone prints E1, E2, E3, E6..E10), E4, E11, E12 theorems.
    found = _code_corrections()
    assert {f"E{n}" for n in range(1, 13)} <= set(found), sorted(found)


@pytest.mark.parametrize("eid", sorted(_code_corrections(), key=lambda e: int(e[1:])))
def test_every_correction_the_code_names_has_its_page_and_anchor(eid, site):
    page, anchor = HOOKS.correction_page(eid).split("#")
    source = ROOT / "docs" / page
    assert source.exists(), f"{eid} ({_code_corrections()[eid]}) has no page {page}"
    title = source.read_text(encoding="utf-8").splitlines()[0]
    assert title.startswith(f"# {eid}: ") and title.endswith(f"{{#{anchor}}}"), title
    assert anchor in _ids(site, page.removesuffix(".md")), f"the built {page} has no #{anchor}"


def _spec_keys() -> set[str]:
    """Every dotted key path of the spec's JSON Schema ('regeneration.reset', 'timing.latency', ...)."""
    schema = json.loads((ROOT / "schemas" / "spec.schema.json").read_text(encoding="utf-8"))
    keys: set[str] = set()

    def walk(node: dict, path: str) -> None:
        for key, child in node.get("properties", {}).items():
            here = f"{path}.{key}" if path else key
            keys.add(here)
            walk(child, here)

    walk(schema, "")
    return keys


def _code_obligations() -> dict[str, str]:
    families = "|".join(HOOKS.FAMILIES)
    literal = re.compile(rf"[\"']((?:{families})(?:\.[a-z_]+)+)[\"']")  # a string, not `module.function` of a docstring
    found = {m.id: "its Meta label" for m in HOOKS.obligations()}
    keys = _spec_keys()
    for path in CODE:
        text = path.read_text(encoding="utf-8")
        for match in literal.finditer(text):
            if match.group(1) not in keys:
                found.setdefault(match.group(1), f"{path.relative_to(ROOT)}:{text.count(chr(10), 0, match.start()) + 1}")
    return found


def test_the_obligation_ids_are_the_labelled_ones():
    # A string of the form family.name in the code is a labelled obligation or a spec key: one that
    # is neither would be an id the reports could print with no row on the obligations page.
    labelled = {m.id for m in HOOKS.obligations()}
    assert set(_code_obligations()) == labelled
    assert {"regeneration.axiom", "horizon.trigger", "claims.robust_region", "erosion.sos"} <= labelled


def test_every_obligation_has_its_anchor_and_its_entry(site):
    ids = _ids(site, "reference/obligations")
    text = (ROOT / "docs" / "reference" / "obligations.md").read_text(encoding="utf-8")
    detailed = set(re.findall(r"^- \*\*`([a-z_]+(?:\.[a-z_]+)+)`\*\*", text, re.MULTILINE))
    for oid, where in _code_obligations().items():
        page, anchor = HOOKS.obligation_anchor(oid).split("#")
        assert page == "reference/obligations.md" and anchor in ids, f"{oid} ({where}) has no anchor on {page}"
        assert oid in detailed, f"{oid} is not in the obligations page's list of what each proves"
    assert detailed <= set(_code_obligations()), detailed - set(_code_obligations())


def test_every_docs_page_the_repository_names_exists():
    # Code, schemas, specs and tests cite pages ('docs/how-to/stochastic.md'); a cited page that
    # does not exist is a reference a reader cannot follow.
    cited = re.compile(r"(?<![\w/.])docs/[\w/.-]+?\.(?:md|py)\b")
    places = [
        *CODE,
        ROOT / "schemas" / "spec.schema.json",
        *sorted((ROOT / "specs").glob("*.yaml")),
        *sorted((ROOT / "tests").rglob("*.py")),
    ]
    missing = sorted(
        {
            f"{m.group(0)} ({path.relative_to(ROOT)})"
            for path in places
            for m in cited.finditer(path.read_text(encoding="utf-8"))
            if not (ROOT / m.group(0)).exists()
        }
    )
    assert not missing, missing


def _pages_text() -> dict[str, str]:
    return {
        str(p.relative_to(ROOT)): p.read_text(encoding="utf-8")
        for p in [*sorted((ROOT / "docs").rglob("*.md")), ROOT / "README.md"]
    }


def test_every_theorem_and_obligation_a_page_names_exists():
    # A page that names `thm-4.1.mutation-discontinuous-modulus` or `regeneration.latency` names
    # something `prove` or `check` prints; a renamed one would leave the page pointing at nothing.
    theorems = {t.id for t in HOOKS.theorems()}
    obligations = {m.id for m in HOOKS.obligations()}
    families = "|".join(HOOKS.FAMILIES)
    unknown = []
    for page, text in _pages_text().items():
        unknown += [
            f"{page}: {m.group(1)}"
            for m in re.finditer(r"`((?:lem|thm|def|alg|cor|rem)-[\w.-]+)`", text)
            if m.group(1) not in theorems
        ]
        unknown += [
            f"{page}: {m.group(1)}"
            for m in re.finditer(rf"`((?:{families})(?:\.[a-z_]+)+)`", text)
            if m.group(1) not in obligations | _spec_keys() and not m.group(1).endswith(".py")
        ]
    assert len(theorems) > 40 and len(obligations) > 20
    assert not unknown, unknown


def test_the_reports_links_land_on_a_page_and_anchor_of_the_built_site(site):
    """check --docs-url: the HTML and SARIF reports link each obligation and correction id to
    the site's page and anchor (cips_verify/report/links.py); each lands on one that exists."""
    from cips_verify.report import links

    targets = [links.obligation("", oid) for oid in _code_obligations()]
    targets += [links.correction("", eid) for eid in _code_corrections()]
    for url in targets:
        page, anchor = url.lstrip("/").split("/#")
        assert anchor in _ids(site, page), f"{url}: the built site has no #{anchor} on {page}"
