"""MkDocs hooks: the reference pages' tables are generated from the code and the JSON Schema at
build time, so that they cannot drift from what the tool does.

A page asks for a table with a marker comment on a line of its own:

    <!-- generated: obligations -->        every obligation: id, what it proves, paper result, corrections
    <!-- generated: obligations E6 -->     the obligations and theorems that implement correction E6
    <!-- generated: theorems -->           every machine-checked theorem of `cips-verify prove`
    <!-- generated: spec-keys -->          every key of schemas/spec.schema.json
    <!-- generated: cli -->                the --help text of every subcommand
    <!-- generated: kernel -->             the trusted kernel's size: its lines and its modules

The obligations are found by walking `cips_verify.obligations` for module-level `Meta` labels (the
one place each obligation's id, paper result and correction are written), so a new obligation
appears here without editing the docs. `tests/docs/test_site.py` builds the site with `--strict`.
"""

from __future__ import annotations

import importlib
import json
import os
import pkgutil
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MARKER = re.compile(r"^<!-- generated: ([a-z-]+)(?: (E\d+))? -->$", re.MULTILINE)
FAMILIES = ("wellformed", "drift", "erosion", "sampling", "regeneration", "horizon", "composition", "claims", "chance")


def correction_ids(erratum: str | None) -> list[str]:
    """'E1, E10' -> ['E1', 'E10']: the correction ids one label names."""
    return re.findall(r"E\d+", erratum or "")


def obligations() -> list:
    """Every obligation's `Meta`, in the order of the pipeline's families (then by module and name)."""
    from cips_verify import obligations as package
    from cips_verify.obligations.base import Meta

    found = {}
    for info in pkgutil.iter_modules(package.__path__):
        module = importlib.import_module(f"{package.__name__}.{info.name}")
        for value in vars(module).values():
            if isinstance(value, Meta):
                found[value.id] = value
    family = {name: i for i, name in enumerate(FAMILIES)}
    return sorted(found.values(), key=lambda m: (family.get(m.id.split(".")[0], len(FAMILIES)), m.id))


def theorems() -> tuple:
    from cips_verify.theorems import THEOREMS

    return THEOREMS


def correction_page(erratum: str) -> str:
    """'E6' -> 'corrections/e6.md#e6': the page of a correction and the anchor its title carries.

    The anchor is set by hand on each page's title (`# E6: ... {#e6}`), so it does not change when
    the title's wording does; tests/docs holds every id the tool prints to it."""
    return f"corrections/{erratum.lower()}.md#{erratum.lower()}"


def obligation_anchor(obligation_id: str) -> str:
    """'regeneration.axiom' -> 'reference/obligations.md#regeneration.axiom': the id is its own anchor."""
    return f"reference/obligations.md#{obligation_id}"


def _links(erratum: str | None, prefix: str) -> str:
    return ", ".join(f"[{e}]({prefix}{correction_page(e)})" for e in correction_ids(erratum))


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def obligations_table(prefix: str) -> str:
    rows = ["| id | proves | paper | corrections | theorem |", "|---|---|---|---|---|"]
    for m in obligations():
        theorem = f"[`{m.proof}`]({prefix}reference/theorems.md#{m.proof.replace('.', '')})" if m.proof else ""
        rows.append(
            f'| <span id="{m.id}"></span>`{m.id}` | {_cell(m.title)} | {m.paper} | {_links(m.erratum, prefix)} | {theorem} |'
        )
    return "\n".join(rows)


def implementing(erratum: str, prefix: str) -> str:
    """The obligations and machine-checked theorems whose label names this correction."""
    metas = [m for m in obligations() if erratum in correction_ids(m.erratum)]
    proved = [t for t in theorems() if erratum in correction_ids(t.erratum)]
    lines = []
    if metas:
        lines.append("Obligations that `check` reports with this correction:\n")
        lines += [f"- [`{m.id}`]({prefix}{obligation_anchor(m.id)}): {_cell(m.title)} ({m.paper})" for m in metas]
    else:
        lines.append("No obligation of `check` carries this correction's label.")
    lines.append("")
    if proved:
        lines.append("Machine-checked statements of `cips-verify prove` (see [the theorems](../reference/theorems.md)):\n")
        lines += [f"- `{t.id}` ({t.paper}, {t.form}, expected {t.expect}; {t.scope or 'as stated'})" for t in proved]
    else:
        lines.append("No machine-checked statement of `cips-verify prove` carries it.")
    return "\n".join(lines)


def theorems_table(prefix: str) -> str:
    rows = ["| id | paper | correction | form | expected | scope |", "|---|---|---|---|---|---|"]
    for t in theorems():
        anchor = t.id.replace(".", "")
        rows.append(
            f'| <span id="{anchor}"></span>`{t.id}` | {t.paper} | {_links(t.erratum, prefix)} | {t.form} | '
            f"{t.expect} | {_cell(t.scope)} |"
        )
    return "\n".join(rows)


def _kind(node: dict, defs: dict) -> str:
    if "$ref" in node:
        name = node["$ref"].rsplit("/", 1)[-1]
        return f"[{name}](#{name})" if name in defs else name
    if "enum" in node:
        return " \\| ".join(f"`{v}`" for v in node["enum"])
    if "const" in node:
        return f"`{node['const']}`"
    for key in ("oneOf", "anyOf"):
        if key in node:
            return " or ".join(_kind(option, defs) for option in node[key])
    kind = node.get("type", "")
    if kind == "array" and "items" in node:
        return f"list of {_kind(node['items'], defs)}"
    return " or ".join(kind) if isinstance(kind, list) else kind


def _keys(node: dict, path: str, required: set, defs: dict, rows: list) -> None:
    for key, child in node.get("properties", {}).items():
        here = f"{path}.{key}" if path else key
        rows.append(
            f"| `{here}` | {'yes' if key in required else ''} | {_kind(child, defs)} | {_cell(child.get('description', ''))} |"
        )
        if "properties" in child:
            _keys(child, here, set(child.get("required", ())), defs, rows)


def spec_keys_table() -> str:
    schema = json.loads((ROOT / "schemas" / "spec.schema.json").read_text(encoding="utf-8"))
    defs = schema.get("$defs", {})
    head = ["| key | required | value | meaning |", "|---|---|---|---|"]
    rows: list[str] = []
    _keys(schema, "", set(schema.get("required", ())), defs, rows)
    out = ["\n".join(head + rows)]
    for name, node in defs.items():
        out.append(
            f"\n### `{name}` {{#{name}}}\n\n{_cell(node.get('description', ''))}\n\nValue: {_kind(node, defs) or 'object'}."
        )
        if "properties" in node:
            sub: list[str] = []
            _keys(node, "", set(node.get("required", ())), defs, sub)
            out.append("\n" + "\n".join(head + sub))
    return "\n".join(out)


def cli_help() -> str:
    os.environ["COLUMNS"] = "100"  # argparse wraps help to the terminal; a fixed width keeps the page stable
    from cips_verify.cli.main import _parser

    parser = _parser()
    parser.prog = "cips-verify"
    blocks = [f"## `cips-verify`\n\n```text\n{parser.format_help()}```"]
    (commands,) = [a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction"]
    for name, sub in commands.choices.items():
        sub.prog = f"cips-verify {name}"
        blocks.append(f"## `cips-verify {name}`\n\n```text\n{sub.format_help()}```")
    return "\n\n".join(blocks)


def kernel_size() -> str:
    """The kernel's lines and modules, counted at build time (a number written by hand went stale)."""
    modules = sorted(p for p in (ROOT / "cips_kernel").glob("*.py") if p.name != "__init__.py")
    lines = sum(len(p.read_text(encoding="utf-8").splitlines()) for p in [*modules, ROOT / "cips_kernel" / "__init__.py"])
    names = ", ".join(f"`{p.stem}`" for p in modules)
    return f"The kernel is {lines:,} lines in {len(modules)} modules: {names}."


def on_page_markdown(markdown: str, page, config, files) -> str:
    depth = page.file.src_uri.count("/")
    prefix = "../" * depth

    def replace(match: re.Match) -> str:
        what, erratum = match.group(1), match.group(2)
        if what == "obligations":
            return implementing(erratum, prefix) if erratum else obligations_table(prefix)
        return {"theorems": lambda: theorems_table(prefix), "spec-keys": spec_keys_table, "cli": cli_help, "kernel": kernel_size}[
            what
        ]()

    return MARKER.sub(replace, markdown)
