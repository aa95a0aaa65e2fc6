"""Erosion of the constraints without an exact rule, by certified SOS inner sets.

For each such constraint the robust region holds {x in box : q(x) >= 0} (quantities, via
`sos.pieces`). It is proved sound only by the exact certificate check (`sos.verify`: a rational
polynomial identity and exact PSD Gram matrices): no x in it and |u| <= r_i has x + u outside
the constraint. An irrational r_i is replaced by a rational bound the certificate uses, and the
solver proves the bound. Nothing that is not evidence runs by default: no z3 second
opinion on a verified certificate (nlsat times out on it even in 2-D) and no Monte Carlo volume
ratio. With `Context.volume` (`check --volume`) each verified inner set's volume ratio
(`sos.volume`) is measured after its evidence, its exact questions charged to this obligation's
budget, and shown in the summary; it is a statistic and changes no verdict.

`certified` is shared with `erosion.soundness`: balls and halfspaces above 2-D, where nlsat
times out, are discharged by their exact identity certificates in the same way.
"""

from __future__ import annotations

import time

import sympy

from ..backends.base import Query
from ..model.erosion import NotExact
from ..model.logic import conjunction
from ..foundation.numbers import show
from ..sos.certificate import Certificate
from ..sos.identity import identity_certificate
from ..sos.polys import to_terms
from ..sos.verify import failure
from .base import Budget, Context, Meta, Outcome, Result, Sent, Verdict, ask, decided, result, sent
from ..model.model import below
from .queries import displacement, holds, moved, shifted
from .refutation import sign

SOS = Meta("erosion.sos", "the SOS inner sets of the non-convex constraints are sound", "Def 3.2", "E1, E7", "lem-4.2")
NLSAT_DIMENSION = 2  # nlsat decides ball-in-ball inclusions up to 2-D and times out from 3-D (anchors)


def inclusion(ctx: Context, piece, region: tuple[sympy.Expr, ...], radius: sympy.Expr, name: str) -> Query:
    """No x in `region` and |u| <= radius with x + u outside `piece`: the erosion query."""
    model = ctx.model
    x, u = model.symbols, displacement(model)
    y = shifted(model, x, u)
    formula = conjunction(
        model.in_domain(x), holds(region, x, x), model.in_domain(y), model.norm.within(u, radius), below(moved(piece.expr, x, y))
    )
    return Query(name, formula, "unsat", (*x, *u))


def evidence(ctx: Context, piece, radius: sympy.Expr) -> tuple[Certificate, tuple[sympy.Expr, ...]] | None:
    """The exact certificate of a piece's erosion at r_i and the region it covers, if there is one:
    the SOS inner set of a piece without an exact rule, or above 2-D the identity certificate
    of a ball or halfspace (where nlsat would time out)."""
    if isinstance(piece.erosion, NotExact):
        for sp in ctx.quantities.sos:
            if sp.index == piece.index and sp.inner is not None and sp.inner.certificate is not None:
                return sp.inner.certificate, sp.constraints
        return None
    if len(ctx.model.symbols) <= NLSAT_DIMENSION:
        return None
    eroded = piece.eroded(radius)
    certificate = identity_certificate(piece.shape, ctx.model.norm, ctx.model.symbols, piece.expr, eroded, radius)
    return None if certificate is None else (certificate, tuple(e for e in eroded if e.free_symbols))


def certified(
    ctx: Context,
    piece,
    query: Query,
    certificate: Certificate,
    region: tuple[sympy.Expr, ...],
    radius: sympy.Expr,
    note: str = "",
    constraint: sympy.Expr | None = None,
) -> Sent:
    """The exact check of `certificate` for `query`, as the evidence of one query.

    The claim is compared with the piece first (constraint, norm, region, a radius at least r),
    so a certificate of some other statement cannot pass. `constraint` replaces the piece's own
    when the claim is about another polynomial of it (the q of its SOS inner set).
    """
    start = time.monotonic()
    expr = piece.expr if constraint is None else constraint
    why = _mismatch(ctx, expr, certificate, region, radius) or failure(certificate)
    return decided(
        query,
        "unsat" if why is None else "unknown",
        f"exact certificate: {certificate.method}{note}",
        time.monotonic() - start,
        why or "",
        certificate.to_json(),
    )


def _mismatch(ctx: Context, expr: sympy.Expr, certificate: Certificate, region, radius: sympy.Expr) -> str | None:
    claim, model = certificate.claim, ctx.model
    if claim.constraint != to_terms(expr, model.symbols):
        return "the certificate is for another constraint"
    if claim.norm != model.norm.kind or claim.coordinates != tuple(s.name for s in model.symbols):
        return "the certificate is for another space or norm"
    if claim.region != tuple(to_terms(e, model.symbols) for e in region):
        return "the certificate is for another region"
    bound = sympy.Rational(claim.radius.numerator, claim.radius.denominator)
    above = sign(bound - radius)
    if above is None or above < 0:
        return f"the certificate's radius {show(bound)} is not shown to be at least r = {show(radius)}"
    return None


def check(ctx: Context) -> Result | None:
    model, q = ctx.model, ctx.quantities
    pending = [p for p in model.pieces if isinstance(p.erosion, NotExact)]
    if not pending:
        return None
    if model.spec.sos is None:
        p = pending[0]
        why = p.erosion.reason if isinstance(p.erosion, NotExact) else ""  # always one: `pending` holds those pieces
        box = ", ".join(f"{s.name}: [-1, 1]" for s in model.symbols)
        return result(
            SOS,
            None,
            Verdict.UNKNOWN,
            f"admissible[{p.index}] '{p.constraint.text}': {why}; add e.g. "
            f"'sos: {{degree: 4, box: {{{box}}}}}' to the spec (a box around the part of A you use)",
            location=p.constraint.location,
        )
    budget = ctx.budget()
    outcome = Outcome(Verdict.PROVED)
    parts = []
    for sp in q.sos:
        piece = model.pieces[sp.index]
        name = f"admissible[{sp.index}] {piece.constraint.text}"
        if sp.inner is None or sp.inner.certificate is None:
            outcome.verdict = _worse(outcome.verdict, Verdict.UNKNOWN)
            detail = f" ({sp.inner.describe()})" if sp.inner is not None else ""
            parts.append(f"{name}: {sp.reason}{detail}")
            continue
        parts.append(_piece(ctx, sp, piece, name, outcome, budget))
    outcome.seconds = budget.spent()
    location = model.spec.location_of("sos")
    return result(SOS, outcome, outcome.verdict, "; ".join(parts), location=location)


def _piece(ctx: Context, sp, piece, name: str, outcome: Outcome, budget: Budget) -> str:
    """Prove one SOS piece into `outcome`; return its line of the summary."""
    certificate = sp.inner.certificate
    bound = sympy.Rational(sp.bound.numerator, sp.bound.denominator)
    texts = []
    if bound != sp.radius:  # an irrational radius: prove the rational bound the certificate uses
        rounded = Query(f"{name}: r = {show(sp.radius)} <= {show(bound)}", sp.radius > bound, "unsat")
        answer = ask(ctx.backend, rounded, budget)
        outcome.sent.append(sent(rounded, answer))
        if answer.status != "unsat":
            outcome.verdict = _worse(outcome.verdict, Verdict.UNKNOWN)
        texts.append(f"r = {show(sp.radius)} rounded up to {show(bound)} (proved)")
    query = inclusion(ctx, piece, sp.constraints, sp.radius, name)
    exact = certified(ctx, piece, query, certificate, sp.constraints, sp.radius)
    outcome.sent.append(exact)
    if exact.status != "unsat":
        outcome.verdict = _worse(outcome.verdict, Verdict.UNKNOWN)
    inner = sp.inner
    solved = sum(a.solve_seconds for a in inner.attempts)
    texts.append(
        f"inner set {{x in box : q(x) >= 0}}, {inner.describe()}; SDP {solved:.2f} s, "
        f"exact check {exact.seconds:.2f} s: {'verified' if exact.status == 'unsat' else exact.reason}"
    )
    if ctx.volume and exact.status == "unsat":
        from ..sos import volume  # numpy and casadi: only when the ratio is asked for

        texts.append(volume.volume_ratio(certificate, lambda query, most: ask(ctx.backend, query, budget, most)).describe())
    return f"{name}: " + "; ".join(texts)


def _worse(a: Verdict, b: Verdict) -> Verdict:
    order = (Verdict.PROVED, Verdict.UNKNOWN, Verdict.ERROR, Verdict.REFUTED)
    return max(a, b, key=order.index)
