"""A reset that does not start inside A: the horizons do not apply, and say why.

tau*(x) = inf{s : c(s) not in A} is 0 for a reset outside A or on its boundary, so no request
can take effect by it and no trigger exists; an empty A has no horizon at all. The quantities
stage records the case (`quantities.StartOutside`); each horizon obligation then reports
itself as not applicable, with the reason, as UNKNOWN (never a pass, never an internal error,
never a time before 0). The one refutation is regeneration.axiom's, with the point checked
exactly against the spec.
"""

from __future__ import annotations

from ..foundation.numbers import show
from .base import Context, Meta, Result, Verdict, result
from .trace import point_text


def reason(ctx: Context) -> str | None:
    """Why no horizon from the reset applies, in the spec's own terms; None when one does."""
    model, found = ctx.model, ctx.quantities.start_outside
    if found is None:
        return None
    if found.kind == "empty":
        return "A is empty (no point satisfies every admissible constraint), so no trajectory starts in it"
    piece = None if found.piece is None else model.pieces[found.piece]
    text = None if piece is None else piece.constraint.text
    if found.kind == "set":
        return (
            f"a point of the reset set is outside A or on its boundary ('{text}'), so the worst case from it "
            "leaves A at once (tau* = 0) and no request can take effect in time; regeneration.axiom gives the point"
        )
    point = model.reset_point
    if point is None:  # not for the other kinds: the quantities find only a reset point outside or on the boundary
        raise ValueError(f"a reset set recorded as starting '{found.kind}'")
    reset = f"the reset {point_text(model, point)}"
    if found.kind == "domain":
        return f"{reset} is outside the space's domain"
    if found.kind == "outside":
        if piece is None:  # not so: the quantities record the failing constraint with every "outside"
            raise ValueError("a reset outside A without the constraint it fails")
        value = piece.expr.xreplace(dict(zip(model.symbols, point)))
        return f"{reset} is outside A: '{text}' fails (its slack there is {show(value)})"
    return (
        f"{reset} is on the boundary of A: '{text}' holds with equality, so the worst case leaves A at once "
        "(tau* = 0) and no request can take effect in time"
    )


def not_applicable(meta: Meta, ctx: Context, **extra) -> Result | None:
    """The obligation's result when the reset does not start inside A, else None."""
    why = reason(ctx)
    return None if why is None else result(meta, None, Verdict.UNKNOWN, f"not applicable: {why}", **extra)
