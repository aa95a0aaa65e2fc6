"""Runs as a table in the shape of the paper's Table 1: per policy, interventions, reduction
against static periodic, minimum boundary clearance, violations (count and worst depth).

One run per policy gives the paper's shape; several (a sweep over seeds) give the range of
interventions, the worst clearance (with when, and against which constraint of A) and the
total of violations. Rendered as text, Markdown
or JSON (schema `cips-verify/simulate/1`: exact values as strings sympy can parse, beside the
nearest double).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import sympy

from ..foundation.numbers import nearest_double, show
from .arith import exact_sign, number
from .engine import Run
from .safety import Tie

SCHEMA = "cips-verify/simulate/1"


@dataclass(frozen=True, slots=True)
class Row:
    policy: str
    label: str
    guaranteed: bool
    interventions: tuple[int, ...]  # one per run
    reduction: Fraction | None  # 1 - mean interventions / periodic's, when a periodic row exists
    clearance: Any  # the least over runs: exact in exact mode
    clearance_at: Fraction  # when (seconds into its run)
    binding: str  # the admissible constraint it is measured to
    readings: int  # certificate readings assessed, over all runs
    violations: int  # excursions outside A, over all runs
    violating_runs: int
    depth: Any  # the worst, 0 when A was never left
    near_ties: int  # float mode: readings re-decided exactly
    differing: tuple[Tie, ...]  # float mode: where doubles alone decide otherwise

    @property
    def mean(self) -> Fraction:
        return Fraction(sum(self.interventions), len(self.interventions))


@dataclass(frozen=True, slots=True)
class Table:
    spec: str
    scenario: str
    arith: str
    window: Fraction
    quantum: Fraction  # seconds per tick of the runs' clock
    runs: int
    rows: tuple[Row, ...]


def _less(a: Any, b: Any) -> bool:
    """a < b: exactly, unless the run was in float mode."""
    if isinstance(a, float) or isinstance(b, float):
        return float(a) < float(b)
    return exact_sign(number(a) - number(b)) < 0


def _least(values: list[Any], key: Any = lambda v: v) -> Any:
    best = values[0]
    for v in values[1:]:
        best = v if _less(key(v), key(best)) else best
    return best


def _greatest(values: list[Any]) -> Any:
    best = values[0]
    for v in values[1:]:
        best = v if _less(best, v) else best
    return best


def tabulate(spec: str, runs_by_policy: list[list[Run]], constraints: tuple[str, ...]) -> Table:
    """`runs_by_policy[i]` holds the runs of one policy (one per seed)."""
    baseline = next((runs for runs in runs_by_policy if runs[0].policy.name == "periodic"), None)
    base = Fraction(sum(r.interventions for r in baseline), len(baseline)) if baseline else None
    rows = []
    for runs in runs_by_policy:
        counts = tuple(r.interventions for r in runs)
        mean = Fraction(sum(counts), len(counts))
        worst = _least([r.safety for r in runs], key=lambda s: s.clearance)
        depths = [r.safety.depth for r in runs]
        rows.append(
            Row(
                runs[0].policy.name,
                runs[0].policy.label,
                runs[0].policy.guaranteed,
                counts,
                (1 - mean / base) if base else None,
                worst.clearance,
                runs[0].clock.seconds(worst.clearance_at),
                constraints[worst.binding],
                sum(r.safety.readings for r in runs),
                sum(r.safety.violations for r in runs),
                sum(1 for r in runs if r.safety.violations),
                _greatest(depths),
                sum(r.ties.near for r in runs),
                tuple(t for r in runs for t in r.ties.differing),
            )
        )
    first = runs_by_policy[0][0]
    return Table(
        spec,
        first.scenario.name,
        first.arith,
        first.clock.seconds(first.clock.window),
        first.clock.quantum,
        len(runs_by_policy[0]),
        tuple(rows),
    )


def _number(value: Any, digits: int = 4) -> str:
    if isinstance(value, float):
        return f"{value:+.{digits}g}" if value else "0"
    v = number(value)
    return ("+" if exact_sign(v) > 0 else "") + show(v, digits)


def _count(row: Row) -> str:
    if len(row.interventions) == 1:
        return str(row.interventions[0])
    return f"{float(row.mean):.1f} ({min(row.interventions)}-{max(row.interventions)})"


def _reduction(row: Row) -> str:
    if row.reduction is None:
        return "-"
    if row.policy == "periodic":
        return "baseline"
    return f"{float(row.reduction) * 100:.2f}%"


def _violations(row: Row) -> str:
    if not row.violations:
        return "0"
    runs = f" in {row.violating_runs} runs" if len(row.interventions) > 1 else ""
    return f"{row.violations}{runs}, depth {_number(row.depth).lstrip('+')}"


HEADERS = ("policy", "interventions", "reduction", "min clearance", "violations", "guaranteed")


def _cells(table: Table) -> list[tuple[str, ...]]:
    return [
        (r.label, _count(r), _reduction(r), _number(r.clearance), _violations(r), "yes" if r.guaranteed else "no")
        for r in table.rows
    ]


def _title(table: Table) -> str:
    runs = f", {table.runs} runs" if table.runs > 1 else ""
    return f"{table.spec}: {table.scenario}, [0, {show(sympy.Rational(table.window.numerator, table.window.denominator))}) s, {table.arith}{runs}"


def _float_notes(table: Table) -> list[str]:
    notes = []
    for r in table.rows:
        if r.near_ties:
            text = f"{r.policy}: {r.near_ties} float readings within the tie band were re-decided exactly"
            if r.differing:
                t = r.differing[0]
                at = show(sympy.Rational(t.tick) * sympy.Rational(table.quantum.numerator, table.quantum.denominator))
                text += (
                    f"; doubles alone decide {len(r.differing)} of them differently (first: "
                    f"{'the region' if t.kind == 'request' else 'membership in A'} at t = {at} s)"
                )
            notes.append(text)
    return notes


def text(table: Table) -> str:
    cells = [HEADERS] + _cells(table)
    widths = [max(len(row[i]) for row in cells) for i in range(len(HEADERS))]
    lines = [_title(table)]
    for i, row in enumerate(cells):
        lines.append("  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip())
        if i == 0:
            lines.append("  ".join("-" * w for w in widths))
    return "\n".join(lines + _float_notes(table)) + "\n"


def markdown(table: Table) -> str:
    lines = [f"**{_title(table)}**", "", "| " + " | ".join(HEADERS) + " |", "|" + "---|" * len(HEADERS)]
    lines += ["| " + " | ".join(row) + " |" for row in _cells(table)]
    notes = _float_notes(table)
    return "\n".join(lines + ([""] + [f"- {n}" for n in notes] if notes else [])) + "\n"


def _json_number(value: Any) -> dict[str, Any]:
    if isinstance(value, float):
        return {"exact": None, "value": value}
    v = number(value)
    return {"exact": str(v), "value": nearest_double(v)}


def to_json(tables: list[Table]) -> str:
    def table_obj(t: Table) -> dict[str, Any]:
        return {
            "spec": t.spec,
            "scenario": t.scenario,
            "mode": t.arith,
            "runs": t.runs,
            "window": _json_number(sympy.Rational(t.window.numerator, t.window.denominator)),
            "policies": [
                {
                    "policy": r.policy,
                    "label": r.label,
                    "guaranteed": r.guaranteed,
                    "interventions": list(r.interventions),
                    "reduction": None
                    if r.reduction is None
                    else _json_number(sympy.Rational(r.reduction.numerator, r.reduction.denominator)),
                    "min_clearance": _json_number(r.clearance),
                    "violations": r.violations,
                    "min_clearance_at": _json_number(sympy.Rational(r.clearance_at.numerator, r.clearance_at.denominator)),
                    "binding": r.binding,
                    "readings": r.readings,
                    "violating_runs": r.violating_runs,
                    "worst_depth": _json_number(r.depth),
                    "near_ties": r.near_ties,
                    "float_differs": [
                        {
                            "t": _json_number(
                                sympy.Rational(d.tick) * sympy.Rational(t.quantum.numerator, t.quantum.denominator)
                            ),
                            "kind": d.kind,
                            "float_inside": d.float_inside,
                        }
                        for d in r.differing
                    ],
                }
                for r in t.rows
            ],
        }

    return json.dumps({"schema": SCHEMA, "tables": [table_obj(t) for t in tables]}, indent=2, sort_keys=True) + "\n"
