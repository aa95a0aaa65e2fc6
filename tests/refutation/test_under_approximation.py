"""From an under-approximation nothing can be refuted (refutations only from checked witnesses).

The Cassini peanut (x^2 + y^2)^2 - 2(x^2 - y^2) <= 1 with L = 1.3, dt = 0.5, L_reg = 0 has
r = 0.65. Its waist is at y^2 = sqrt(2) - 1 (y ~ 0.6436 < r), so a reset at the origin is
outside the true erosion; from (0.7, 0) every point within 0.69 is inside A, so (0.7, 0) is an
interior point of A (-) 0.65 whatever SOS inner set is computed. The robust region is replaced
here by sets with no interior (what an SOS solve with a low degree or a large back-off gives),
and the solver's answers by ones it could give, so that no test depends on an SDP's numbers.
"""

from __future__ import annotations

import dataclasses
import functools
from decimal import Decimal

import pytest
import sympy

from cips_verify.backends.base import Answer, Query
from cips_verify.model import build
from cips_verify.obligations import Context, Verdict, erosion, regeneration
from cips_verify.quantities.derive import derive
from cips_verify.spec import load_spec_text

from .semantics import Semantics
from .witnesses import axiom
from tests.conftest import quartic_text

PEANUT = """\
cips: 1
name: peanut-small
space: {{coordinates: [x, y]}}
admissible: ["(x**2 + y**2)**2 - 2*(x**2 - y**2) <= 1"]
drift: {{lipschitz: 1.3}}
timing: {{sample_period: 0.5, latency: 0}}
regeneration: {{reset: {{x: {x}, y: {y}}}}}
window: 10
{sos}"""
SOS = "sos: {degree: 4, box: {x: [-1.6, 1.6], y: [-0.6, 0.6]}}"


@functools.cache
def _derived(x: str, y: str):
    """The model and quantities of the peanut reset at (x, y): immutable, so derived once (0.2 s)."""
    model = build(load_spec_text(PEANUT.format(x=x, y=y, sos=""), "<peanut>"))
    return model, derive(model)


def context(backend, *, x="0.7", y="0", inner: tuple[sympy.Expr, ...] | None = None) -> Context:
    """The peanut without an SOS solve; `inner` stands in for the inner set we would compute."""
    model, q = _derived(x, y)
    if inner is not None:
        q = dataclasses.replace(q, robust_region=inner)
    return Context(model, q, backend, 30.0)


def empty_inner(model) -> tuple[sympy.Expr, ...]:
    x, y = model.symbols
    return (-(x**2) - y**2,)  # the single point 0: no interior, and it does not contain (0.7, 0)


@dataclasses.dataclass
class Stub:
    """The real solver, except for the queries about the reset's r-ball (`regeneration`'s probes)."""

    inner: object
    answer: Answer | None = None  # the answer those get; None: ask the real solver
    name: str = "stub"
    asked: list = dataclasses.field(default_factory=list)

    def solve(self, query: Query, timeout_s: float) -> Answer:
        if "from the reset reaches" in query.name and self.answer is not None:
            self.asked.append(query)
            return dataclasses.replace(self.answer, smt2=f"; {query.name}")
        return self.inner.solve(query, timeout_s)

    def close(self) -> None:
        pass


def test_an_inner_set_with_no_interior_proves_the_interior_through_the_reset(backend):
    ctx = context(backend, inner=empty_inner(context(backend).model))
    interior, axiom_ = erosion.check_interior(ctx), regeneration.check_axiom(ctx)
    assert interior.verdict is Verdict.PROVED, interior.summary
    assert axiom_.verdict is Verdict.PROVED, axiom_.summary
    assert "outside the robust region we computed" in axiom_.summary
    assert all(s.status == s.expect for s in axiom_.sent)  # the evidence is the direct proof alone


CROSS = PEANUT.replace('"(x**2 + y**2)**2 - 2*(x**2 - y**2) <= 1"', '"x**2*y**2 <= 1"').replace("peanut-small", "cross")


def test_without_an_inner_set_the_reset_is_still_proved_directly(backend):
    # |x y| <= 1 is unbounded, so no SOS box is chosen for it and the robust region is unknown;
    # within r = 0.65 of (0.7, 0), |x y| <= (0.7 + 0.65) * 0.65 = 0.8775 < 1: strictly inside A
    model = build(load_spec_text(CROSS.format(x="0.7", y="0", sos=""), "<cross>"))
    ctx = Context(model, derive(model), backend, 30.0)
    assert ctx.quantities.robust_region is None and ctx.quantities.sos == ()
    assert regeneration.check_axiom(ctx).verdict is Verdict.PROVED
    assert erosion.check_interior(ctx).verdict is Verdict.PROVED


def test_an_undecided_direct_query_leaves_both_unknown_never_refuted(backend):
    stub = Stub(backend, Answer("unknown", 0.0, "", "stub", (), "timeout"))
    base = context(backend)
    ctx = dataclasses.replace(context(backend, inner=empty_inner(base.model)), backend=stub)
    interior, axiom_ = erosion.check_interior(ctx), regeneration.check_axiom(ctx)
    assert stub.asked
    assert interior.verdict is Verdict.UNKNOWN
    assert "refutes nothing" in interior.summary
    assert axiom_.verdict is Verdict.UNKNOWN
    assert axiom_.counterexample is None and axiom_.witness == ()


@pytest.mark.parametrize(
    "model",
    [
        (("u_x", "-1/100"), ("u_y", "0")),  # a drift that stays inside A
        (("u_x", "-13/20"),),  # a value missing
        (("u_x", "-1"), ("u_y", "0")),
    ],
)  # outside A, but longer than r
def test_a_solver_model_that_fails_the_exact_recheck_is_unknown_with_the_reason(backend, model):
    stub = Stub(backend, Answer("sat", 0.0, "", "stub", model))
    ctx = dataclasses.replace(context(backend, inner=empty_inner(context(backend).model)), backend=stub)
    result = regeneration.check_axiom(ctx)
    assert result.verdict is Verdict.UNKNOWN, result.summary
    assert "exact re-check" in result.summary or "no value" in result.summary
    assert result.witness == ()


def test_a_reset_outside_the_true_erosion_is_refuted_with_a_checked_witness(backend, exact):
    ctx = context(backend, x="0", y="0", inner=empty_inner(context(backend).model))
    result = regeneration.check_axiom(ctx)
    assert result.verdict is Verdict.REFUTED, result.summary
    witness = dict(result.witness)
    axiom(Semantics.read(PEANUT.format(x="0", y="0", sos=""), exact), witness, exact)
    drift = ", ".join(str(Decimal(v.p) / Decimal(v.q)) for v in (sympy.Rational(witness[k]) for k in ("u_x", "u_y")))
    assert f"u = ({drift})" in result.counterexample  # the witness is printed
    interior = erosion.check_interior(ctx)
    assert interior.verdict is Verdict.UNKNOWN  # the true erosion has interior (near (0.8, 0)); not ours to refute


@pytest.mark.slow
@pytest.mark.parametrize(
    ("x", "y", "axiom_verdicts"), [("0.7", "0", {Verdict.PROVED, Verdict.UNKNOWN}), ("0", "0", {Verdict.REFUTED})]
)
def test_the_peanut_end_to_end_with_its_sos_inner_set(run_check, exact, x, y, axiom_verdicts):
    text = PEANUT.format(x=x, y=y, sos=SOS)
    report = run_check(text, timeout_s=30.0)
    v = {r.id: r for r in report.results}
    assert v["erosion.interior"].verdict in (Verdict.PROVED, Verdict.UNKNOWN), v["erosion.interior"].summary
    assert v["regeneration.axiom"].verdict in axiom_verdicts, v["regeneration.axiom"].summary
    refuted = [r for r in report.results if r.verdict is Verdict.REFUTED]
    assert [r.id for r in refuted] == (["regeneration.axiom"] if x == "0" else [])
    for r in refuted:
        axiom(Semantics.read(text, exact), dict(r.witness), exact)


@pytest.mark.parametrize(("x", "want"), [("1.5", Verdict.PROVED), ("1.01", Verdict.REFUTED), ("1.02", Verdict.REFUTED)])
def test_the_axiom_is_decided_without_sos_by_the_reset_ball(run_check, exact, x, want):
    # A = [-2, -1] u [1, 2] as one quartic, r = 0.02: no exact erosion rule and no SOS key, yet
    # the reset's r-ball against A itself decides the axiom; 1.02 is on the erosion's boundary
    text = quartic_text(x)
    result = {r.id: r for r in run_check(text, timeout_s=30.0).results}["regeneration.axiom"]
    assert result.verdict is want, result.summary
    if want is Verdict.REFUTED:
        axiom(Semantics.read(text, exact), dict(result.witness), exact)
