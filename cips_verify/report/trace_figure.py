"""The figure of a refutation: the counterexample trace itself, where a reviewer sees the claim
fail (a drawing; the numbers beside the marks are the exact ones of the trace).

1-D: the coordinate against the trace's time, A and the region the escape starts in (the
claimed region, or the robust region) as bands, each instant of the trace a dot labelled with
its exact value, joined in order, the last one (outside A) in the colour the legend names. 2-D:
the same instants in the plane, over A and the region (each one traced path). Above 2-D the trace table of the report
says it all.
"""

from __future__ import annotations

from html import escape

import numpy as np
import sympy

from ..pipeline import Report
from ..foundation.numbers import show
from ..obligations import Result
from ..obligations.trace import Step, result_steps
from .figure import (
    FILL,
    GRID,
    Canvas,
    _equal_aspect,
    _field,
    _inside,
    _runs,
    axis_label,
)

INK = {"trace": "#0969da", "outside": "#cf222e"}


def _region(report: Report, r: Result) -> tuple[tuple[sympy.Expr, ...], str]:
    if r.id == "claims.robust_region":
        claim = next(c for c in report.model.spec.claims if c.kind == "robust_region")
        return tuple(c.expr for c in claim.constraints), "claimed region"
    return report.quantities.robust_region or (), "robust region"


def _float(v: sympy.Expr) -> float:
    return float(sympy.N(v, 20))


def _one_dim(report: Report, r: Result, steps: tuple[Step, ...]) -> str:
    model = report.model
    values = [_float(s.point[0]) for s in steps]
    spread = max(values) - min(values) or 1.0
    lo, hi = min(values) - 0.35 * spread, max(values) + 0.35 * spread
    end = 1.15 * _float(steps[-1].t) or 1.0
    ys = np.linspace(lo, hi, 1200)
    step = (hi - lo) / (len(ys) - 1)
    region, label = _region(report, r)
    canvas = Canvas((0.0, end), (lo, hi), ("time of the counterexample (s)", axis_label(model, 0)))
    bands = (("admissible", tuple(p.expr for p in model.pieces)), ("robust", region))
    for fill, exprs in bands:
        mask = _inside(exprs, model.symbols, ys)
        for i, j in _runs(mask) if mask is not None else ():
            canvas.rect(0.0, ys[i] - step / 2, end, ys[j - 1] + step / 2, FILL[fill])
    points = [(_float(s.t), v) for s, v in zip(steps, values)]
    canvas.line(points, INK["trace"])
    for k, (s, (t, v)) in enumerate(zip(steps, points)):
        text = f"{show(s.point[0])} at {show(s.t)} s"
        canvas.dot(t, v, INK["outside"] if s.outside else INK["trace"], text, above=k % 2 == 0)
    legend = [("A", FILL["admissible"]), (label, FILL["robust"]), ("counterexample", INK["trace"]), ("outside A", INK["outside"])]
    return canvas.svg(f"{model.name}: the counterexample of {r.id}", legend)


def _two_dim(report: Report, r: Result, steps: tuple[Step, ...]) -> str:
    model = report.model
    xs0 = [_float(s.point[0]) for s in steps]
    ys0 = [_float(s.point[1]) for s in steps]
    span = max(max(xs0) - min(xs0), max(ys0) - min(ys0), 1e-9)
    x0, x1, y0, y1 = _equal_aspect(min(xs0) - span, max(xs0) + span, min(ys0) - span, max(ys0) + span)
    xs, ys = np.meshgrid(np.linspace(x0, x1, GRID), np.linspace(y0, y1, GRID))
    region, label = _region(report, r)
    canvas = Canvas((x0, x1), (y0, y1), (axis_label(model, 0), axis_label(model, 1)))
    for fill, exprs in (("admissible", tuple(p.expr for p in model.pieces)), ("robust", region)):
        field = _field(exprs, model.symbols, xs, ys)
        if field is not None:
            canvas.region(field, (x0, x1), (y0, y1), FILL[fill])
    canvas.line(list(zip(xs0, ys0)), INK["trace"])
    for k, s in enumerate(steps):
        canvas.dot(xs0[k], ys0[k], INK["outside"] if s.outside else INK["trace"], f"t = {show(s.t)} s", above=k % 2 == 0)
    legend = [("A", FILL["admissible"]), (label, FILL["robust"]), ("counterexample", INK["trace"]), ("outside A", INK["outside"])]
    return canvas.svg(f"{model.name}: the counterexample of {r.id}", legend)


def trace_figures(report: Report) -> str:
    """One figure per refuted escape obligation of a 1-D or 2-D spec ('' where there is none)."""
    out = []
    for r in report.results:
        steps = result_steps(report.model, report.quantities.robust_region, r) if r.verdict == "refuted" else ()
        if not steps or len(report.model.symbols) > 2:
            continue
        svg = (_one_dim if len(report.model.symbols) == 1 else _two_dim)(report, r, steps)
        out.append(
            f"<figure>{svg}<figcaption>The counterexample of <code>{escape(r.id)}</code>, instant by instant: "
            f"{escape(r.counterexample or '')}</figcaption></figure>"
        )
    return "".join(out)
