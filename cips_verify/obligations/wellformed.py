"""Well-formedness (Def 3.1): the space and norm are consistent; A is closed, non-empty and
has a non-empty boundary (Thm 4.5 needs it).

Closedness holds by construction: the parser admits only `<=`, `>=` and `==` between
polynomials, and the model refuses equalities in A. The solver supplies witnesses: a point of
A and a point of the space outside A. Their failures are universal (no point at all), so a
refutation here is an `absence`: UNSAT of a query that is the spec's own definition of A.
"""

from __future__ import annotations

import sympy

from ..backends.base import Query
from ..model.logic import conjunction
from ..foundation.numbers import expr_text
from .base import Context, Meta, Result, Verdict, discharge, result
from .refutation import absence
from .witness import model_values

SPACE = Meta("wellformed.space", "space and norm are consistent", "Def 3.1(2)")
REGION = Meta("wellformed.region", "A is closed, non-empty, with non-empty boundary", "Def 3.1(3), Thm 4.5", "E6")


def _point(model, values) -> str:
    return ", ".join(f"{x.name} = {expr_text(values.get(x, 0))}" for x in model.symbols)


def check_space(ctx: Context) -> Result:
    model = ctx.model
    norm = f"{model.norm.describe()} norm on R^{len(model.symbols)}"
    if not model.domain:
        return result(SPACE, None, Verdict.PROVED, f"{norm}; the space is all of R^{len(model.symbols)}")
    interior = Query("domain interior", conjunction(*[d > 0 for d in model.domain]), "sat", model.symbols)
    outcome = discharge(ctx.backend, [interior], ctx.timeout_s)
    location = ctx.model.spec.location_of("space.domain")
    if outcome.verdict is Verdict.PROVED:
        values = model_values(outcome.answers[0], model.symbols)
        return result(SPACE, outcome, Verdict.PROVED, f"{norm}; the domain has interior points, e.g. {_point(model, values)}")
    if outcome.verdict is Verdict.REFUTED:
        return absence(
            SPACE,
            outcome,
            "the domain constraints leave no interior: boundaries relative to it are meaningless",
            location=location,
        )
    return result(
        SPACE, outcome, outcome.verdict, "the solver could not decide whether the domain has interior", location=location
    )


def check_region(ctx: Context) -> Result:
    model = ctx.model
    x = model.symbols
    in_a = conjunction(model.in_domain(x), model.in_admissible(x))
    out_a = conjunction(model.in_domain(x), sympy.Not(model.in_admissible(x)))
    queries = [Query("A is non-empty", in_a, "sat", x), Query("the space has points outside A", out_a, "sat", x)]
    outcome = discharge(ctx.backend, queries, ctx.timeout_s)
    location = model.spec.location_of("admissible")
    if outcome.verdict is Verdict.PROVED:
        inside, outside = (model_values(a, x) for a in outcome.answers)
        return result(
            REGION,
            outcome,
            Verdict.PROVED,
            f"closed by construction; a point of A: {_point(model, inside)}; outside A: {_point(model, outside)}"
            f"{_left_out(model)}",
            location=location,
        )
    if outcome.verdict is Verdict.REFUTED:
        failed = outcome.failure()[0].name
        why = (
            "A is empty: no point satisfies every constraint"
            if failed == queries[0].name
            else ("A is the whole space: it has no boundary, so no horizon is finite")
        )
        return absence(REGION, outcome, why, location=location)
    return result(REGION, outcome, outcome.verdict, "the solver could not decide whether A is non-empty", location=location)


def _left_out(model) -> str:
    """What model.redundant left out of A's description, said where A is shown non-empty."""
    if not model.implied:
        return ""
    left, by = model.implied[0]
    more = f" and {len(model.implied) - 1} more" if len(model.implied) > 1 else ""
    return (
        f"; {len(model.implied)} of {len(model.implied) + len(model.pieces)} constraints are implied by a parallel "
        f"tighter one and left out ('{left.text}' by '{by.text}'{more})"
    )
