"""sampling.latency_safety refutes only with an exactly re-checked escape (refutations only from checked witnesses).

The robust region the tool derives is sound, so to reach the refutation path these tests hand
the obligation a region that is not: the paper's 5.55 m threshold in place of 6.4 m. A real
solver model then gives REFUTED with a witness that the test re-checks in Fractions against
the spec's own numbers; a backend that answers sat with a model that is no escape gives
UNKNOWN, never REFUTED.
"""

from __future__ import annotations

import dataclasses
from fractions import Fraction

import sympy

from cips_verify.backends.base import Answer
from cips_verify.model import build
from cips_verify.foundation.names import smt_name
from cips_verify.obligations import Verdict
from cips_verify.obligations.base import Context
from cips_verify.obligations.sampling import check
from cips_verify.quantities.derive import derive
from cips_verify.spec import load_spec_text


def _context(spec_text, backend, threshold: str) -> Context:
    model = build(load_spec_text(spec_text(), "<test>"))
    q = derive(model)
    (gap,) = model.symbols
    unsound = dataclasses.replace(q, robust_region=(gap - sympy.Rational(threshold),))
    return Context(model, unsound, backend, 20.0)


def test_an_unsound_region_is_refuted_with_an_exact_escape(spec_text, backend):
    ctx = _context(spec_text, backend, "5.55")
    result = check(ctx)
    assert result.verdict is Verdict.REFUTED
    w = {k: Fraction(v) for k, v in result.witness}
    gap, u, delta = w[smt_name(ctx.model.symbols[0])], w["u_gap"], w["delta"]
    # the spec's own numbers: A = {gap >= 3}, L = 8.5, dt + L_reg = 0.4
    assert gap >= Fraction(111, 20)  # a sample inside the (unsound) region: no request
    assert 0 <= delta <= Fraction(2, 5) and abs(u) <= Fraction(17, 2) * delta
    assert gap + u < 3  # outside A before the regeneration lands
    assert "outside A" in result.counterexample


class _Liar:
    """Answers every query sat, with a model that is no escape (the sample stays put)."""

    name = "liar"

    def solve(self, query, timeout_s):
        return Answer("sat", 0.0, "", "liar", tuple((smt_name(v), "10") for v in query.variables))

    def close(self) -> None:
        pass


def test_a_model_that_is_no_escape_gives_unknown(spec_text):
    result = check(_context(spec_text, _Liar(), "5.55"))
    assert result.verdict is Verdict.UNKNOWN
    assert "exact re-check" in result.summary and not result.witness
