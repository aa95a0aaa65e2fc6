"""The `--format html` report: one self-contained page a reviewer opens in a browser.

Several specs open with a summary table linking to each one's section. Per spec: the verdict,
each counterexample with its trace drawn instant by instant (`report/trace_figure.py`), the
obligations table, the exact quantities, and a figure (`report/figure.py`): inline SVG of A, the
robust region, the reset and the worst-case path from it with the trigger and the landing marked
(above 2-D in the slice through the reset the worst case leaves along, with a table of the
numbers). No script, no style sheet or font from the network: the file is read
where it is saved. `fragment` is the same body for a notebook (`Report._repr_html_`).
"""

from __future__ import annotations

from html import escape

from ..pipeline import Report
from ..obligations import Verdict
from ..version import __version__
from . import links
from .quantities import readable
from .unchecked import Unchecked

COLOURS = {
    "proved": "#1a7f37",
    "refuted": "#cf222e",
    "unknown": "#9a6700",
    "error": "#8250df",
    "invalid": "#cf222e",
    "internal-error": "#8250df",
}

CSS = """
body { font: 14px/1.45 system-ui, sans-serif; margin: 1.5em; max-width: 72em; color: #1f2328; }
h1 { font-size: 1.4em; } h2 { font-size: 1.2em; margin-top: 2em; border-bottom: 1px solid #d0d7de; }
table { border-collapse: collapse; margin: 0.8em 0; }
th, td { border: 1px solid #d0d7de; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #f6f8fa; }
.verdict { font-weight: 600; text-transform: uppercase; }
.cx { background: #fff1f0; border-left: 4px solid #cf222e; padding: 0.4em 0.8em; margin: 0.6em 0; }
code, .num { font-family: ui-monospace, monospace; }
figure { margin: 1em 0; } figcaption { color: #59636e; font-size: 0.9em; }
"""


def _verdict(text: str) -> str:
    return f'<span class="verdict" style="color:{COLOURS.get(text, "#1f2328")}">{escape(text)}</span>'


def _link(text: str, url: str | None) -> str:
    return f'<a href="{escape(url)}">{text}</a>' if url else text


def _obligations(report: Report, docs: str | None) -> str:
    def erratum(r) -> str:
        if not r.erratum:
            return ""
        ids = [_link(escape(e), links.correction(docs, e) if docs else None) for e in links.corrections(r.erratum)]
        return f"; correction {', '.join(ids)}"

    rows = "".join(
        f"<tr><td>{_verdict(str(r.verdict))}</td>"
        f"<td>{_link(f'<code>{escape(r.id)}</code>', links.obligation(docs, r.id) if docs else None)}</td>"
        f"<td>{escape(r.summary)}</td><td>{escape(r.paper)}{erratum(r)}</td></tr>"
        for r in report.results
    )
    return (
        '<table class="obligations"><tr><th>verdict</th><th>obligation</th><th>what was shown</th>'
        f"<th>paper</th></tr>{rows}</table>"
    )


def _quantities(report: Report) -> str:
    rows = "".join(f'<tr><td>{escape(label)}</td><td class="num">{escape(text)}</td></tr>' for label, text in readable(report))
    return f'<table class="quantities"><tr><th>quantity</th><th>exact value</th></tr>{rows}</table>'


def _counterexamples(report: Report) -> str:
    return "".join(
        f'<div class="cx"><b>{_verdict(str(r.verdict))} <code>{escape(r.id)}</code></b>: '
        f"{escape(r.counterexample)}{f' (at {escape(str(r.location))})' if r.location else ''}</div>"
        for r in report.results
        if r.counterexample and r.verdict is not Verdict.PROVED
    )


def fragment(report: Report, docs: str | None = None) -> str:
    """The body of one spec's section, without the page around it."""
    from .figure import figure
    from .trace_figure import trace_figures

    return (
        f'<section class="spec" id="{_anchor(report.spec.source)}"><h2>{escape(report.spec.name)} '
        f"{_verdict(str(report.verdict))}</h2><p><code>{escape(report.spec.source)}</code></p>"
        f"{_counterexamples(report)}{trace_figures(report)}{figure(report)}<h3>Obligations</h3>{_obligations(report, docs)}"
        f"<h3>Quantities</h3>{_quantities(report)}</section>"
    )


def _unchecked(u: Unchecked) -> str:
    return (
        f'<section class="spec" id="{_anchor(u.source)}"><h2>{escape(u.source)} {_verdict(u.verdict)}</h2>'
        f'<div class="cx">{escape(u.message)}</div></section>'
    )


def _anchor(source: str) -> str:
    """A section's id: the spec's path with every character outside [A-Za-z0-9_-] as '-'."""
    return "spec-" + "".join(c if c.isascii() and (c.isalnum() or c in "_-") else "-" for c in source)


def _summary(outcomes: list[Report | Unchecked]) -> str:
    """The table a multi-spec page opens with: each spec, its verdict, what failed, its time,
    linked to its section."""
    rows = []
    for o in outcomes:
        source = o.source if isinstance(o, Unchecked) else o.spec.source
        verdict = o.verdict if isinstance(o, Unchecked) else str(o.verdict)
        failing = "" if isinstance(o, Unchecked) else ", ".join(r.id for r in o.results if r.verdict != "proved")
        seconds = "" if isinstance(o, Unchecked) else f"{o.seconds:.2f} s"
        rows.append(
            f'<tr><td><a href="#{_anchor(source)}"><code>{escape(source)}</code></a></td><td>{_verdict(verdict)}</td>'
            f'<td>{escape(failing)}</td><td class="num">{seconds}</td></tr>'
        )
    return f'<table class="summary"><tr><th>spec</th><th>verdict</th><th>not proved</th><th>time</th></tr>{"".join(rows)}</table>'


def render(outcomes: list[Report | Unchecked], strict: bool = True, docs: str | None = None) -> str:
    """The whole page: every spec of the run, an unchecked one with its error line; `strict`
    (`--fail-on unknown`) says whether an unknown fails the run; `docs`, the docs site's
    address, links each obligation and correction id to its page (`links`)."""
    body = (_summary(outcomes) if len(outcomes) > 1 else "") + "".join(
        _unchecked(o) if isinstance(o, Unchecked) else fragment(o, docs) for o in outcomes
    )
    rule = "anything not proved fails the run" if strict else "only refutations fail the run (--fail-on refuted)"
    title = ", ".join(o.source if isinstance(o, Unchecked) else o.spec.name for o in outcomes)
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>cips-verify: {escape(title)}</title><style>{CSS}</style></head>"
        f"<body><h1>cips-verify {escape(__version__)} report</h1><p>{escape(rule)}.</p>{body}</body></html>\n"
    )
