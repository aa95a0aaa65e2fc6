"""Closed SMT-LIB2 facts for obligations that `check` decides by exact arithmetic alone.

`regeneration.latency` (Thm 4.8 (5), correction E6) compares two exact rationals, L_reg and
tau_dt(reset), and sends no query. Stated as a closed formula, the comparison goes into the
certificate like any query, so the re-checker decides it again (exactly, and with both
solvers) instead of taking the verdict on trust. Obligations that hold by construction
(`wellformed.space` on all of R^n) have nothing to restate and keep no queries.
"""

from __future__ import annotations

from fractions import Fraction

import sympy

from ..pipeline import Report
from ..obligations import Result, Verdict
from cips_kernel.smtlib import literal


def _fraction(value: sympy.Rational) -> Fraction:
    return Fraction(int(value.p), int(value.q))


def _latency(r: Result, report: Report) -> list[dict]:
    tau_dt = report.quantities.tau_dt
    if tau_dt is None or r.verdict not in (Verdict.PROVED, Verdict.REFUTED):
        return []
    latency, horizon = _fraction(report.model.effective_latency), _fraction(tau_dt)
    return [
        {
            "name": f"L_reg = {latency} <= tau_dt = {horizon}",
            "expect": "unsat",
            "status": "unsat" if latency <= horizon else "sat",
            "engine": "exact rational comparison",
            "reason": "",
            "smt2": f"(assert (not (<= {literal(latency)} {literal(horizon)})))\n(check-sat)\n",
        }
    ]


FACTS = {"regeneration.latency": _latency}


def exact_checks(r: Result, report: Report) -> list[dict]:
    """The closed facts behind a query-less result, as certificate queries (none if it has none)."""
    make = FACTS.get(r.id)
    return make(r, report) if make else []
