"""The quantities of a Report as plain data: exact strings sympy can parse, nearest doubles.

Shared by the JSON report and the console table so both say the same numbers.
"""

from __future__ import annotations

import sympy

from ..pipeline import Report
from ..model.dynamics import DriftBound, bound_of
from ..foundation.numbers import constraint_text, listing, nearest_double, show
from ..quantities.derive import trigger_rule


def exact(value: sympy.Expr | None, unit: str | None = None) -> dict:
    """{"exact": "900/361", "value": 2.4930747922437675}; infinity is "oo" with value null."""
    out = {"exact": "oo" if value is None else sympy.sstr(value), "value": nearest_double(value)}
    if unit:
        out["unit"] = unit
    return out


def quantities(report: Report) -> dict:
    q, model = report.quantities, report.model
    units = dict(model.spec.space.units)
    length = units.get(model.symbols[0].name) if len(model.symbols) == 1 else None
    out: dict = {}
    if len(set(q.radii)) == 1:
        out["erosion_radius"] = exact(q.radii[0], length)
    out["erosion_radii"] = [{"constraint": p.constraint.text, **exact(r, length)} for p, r in zip(model.pieces, q.radii)]
    if q.robust_region is not None:
        out["robust_region"] = {
            "constraints": [{"exact": f"{sympy.sstr(e)} >= 0", "text": constraint_text(e)} for e in q.robust_region]
        }
    if q.tau_star is not None:
        out["tau_star"] = exact(q.tau_star.crossing.exact, "s")
        if q.tau_star.piece is not None:
            out["tau_star"]["binding"] = model.pieces[q.tau_star.piece].constraint.text
    if q.tau_robust is not None:
        out["tau_dt"] = exact(q.tau_dt, "s")
    if q.trigger_time is not None:
        out["trigger_time"] = exact(q.trigger_time, "s")
        out["trigger_sample"] = exact(q.trigger_sample, "s")
    if q.min_inter_request is not None:
        out["min_inter_request"] = exact(q.min_inter_request, "s")
    if q.trajectory_exit is not None:
        out["trajectory_exit"] = exact(q.trajectory_exit.crossing.exact, "s")
    bound = bound_of(model.spec)
    if bound is not None:
        out["drift_bound"] = drift_bound(bound, report, f"{length}/s" if length else None)
    return out


def drift_bound(bound: DriftBound, report: Report, unit: str | None) -> dict:
    """sup |DC(x) f| derived from the dynamics: the proved upper end as `exact`, the
    bracket [lower, upper], the witness (state, inputs, disturbances) reaching the lower end,
    whether that drift is the one used (derived) or a stated one was held against it."""
    from ..obligations.dynamics import operating

    out = exact(bound.upper, unit)
    out["bracket"] = [exact(bound.lower), exact(bound.upper)] if bound.lower is not None else [None, exact(bound.upper)]
    out["witness"] = {name: sympy.sstr(sympy.Rational(v.numerator, v.denominator)) for name, v in bound.witness}
    out["operating_set"] = operating(bound, report.model.spec)
    out["used_as_drift"] = not report.model.spec.stated_drift
    return out


def readable(report: Report) -> list[tuple[str, str]]:
    """(label, text) rows for the console."""
    q, model = report.quantities, report.model
    units = dict(model.spec.space.units)
    unit = f" {units[model.symbols[0].name]}" if len(model.symbols) == 1 and model.symbols[0].name in units else ""
    chance = model.spec.risk is not None  # a brownian source: the radii and tau* are chance-constrained
    radius = "chance radius rho (P <= risk/N a window)" if chance else "erosion radius r = w(dt + L_reg)"
    rows = [(radius, ", ".join(f"{show(r)}{unit}" for r in sorted(set(q.radii), key=sympy.default_sort_key)))] if q.radii else []
    if q.robust_region is not None:
        empty = any(e.is_number and e < 0 for e in q.robust_region)  # a constraint no point meets
        rows.append(("robust region", "empty: no point of A is that far inside" if empty else listing(q.robust_region)))
    if q.tau_star is not None:
        label = "tau* (P(leave A) <= risk)" if chance else "tau* (worst case from reset)"
        rows.append((label, f"{show(q.tau_star.crossing.exact)} s"))
    if q.tau_robust is not None:
        rows.append(("tau_dt (sampled)", f"{show(q.tau_dt)} s"))
    if q.trigger_time is not None and q.trigger_time < 0:
        rows.append(
            (
                f"trigger time {trigger_rule(model)}",
                f"none: {show(q.trigger_time)} s is before the reset, so no request lands in time",
            )
        )
    elif q.trigger_time is not None:
        rows.append(
            (f"trigger time {trigger_rule(model)}", f"{show(q.trigger_time)} s (latest sample {show(q.trigger_sample)} s)")
        )
    if q.min_inter_request is not None:
        rows.append(("min time between requests", f"{show(q.min_inter_request)} s"))
    if q.trajectory_exit is not None:
        rows.append(("trajectory leaves A at", f"{show(q.trajectory_exit.crossing.exact)} s"))
    bound = bound_of(model.spec)
    if bound is not None:
        ends = (
            "exact" if bound.exact else f"bracket [{show(bound.lower) if bound.lower is not None else '?'}, {show(bound.upper)}]"
        )
        used = "used as the drift" if not model.spec.stated_drift else "the stated drift is held against it"
        rows.append(("drift bound sup |DC f| (dynamics)", f"{show(bound.upper)}{unit}/s ({ends}; {used})"))
    return rows
