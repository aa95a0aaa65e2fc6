"""The exact checker: identity certificates pass, anything tampered with fails."""

from __future__ import annotations

import dataclasses
from fractions import Fraction as F

import pytest
import sympy

from cips_verify.model.norms import Norm
from cips_verify.model.erosion import erode
from cips_verify.model.model import R
from cips_verify.model.shapes import classify
from cips_verify.sos.certificate import Certificate
from cips_verify.sos.identity import identity_certificate
from cips_verify.sos.verify import failure, is_psd, verify
from cips_verify.spec.types import NormSpec


def certificate(expr_text: str, n: int, norm: NormSpec, radius: sympy.Expr):
    xs = sympy.symbols(f"x0:{n}", real=True)
    expr = sympy.sympify(expr_text, locals={f"x{i}": x for i, x in enumerate(xs)})
    model_norm = Norm.from_spec(norm, n)
    shape = classify(expr, xs)
    erosion = erode(shape, model_norm, xs, R)
    eroded = tuple(e.subs(R, radius) for e in erosion.constraints)
    return identity_certificate(shape, model_norm, xs, expr, eroded, radius)


EUCLIDEAN = NormSpec("euclidean")
CASES = [
    ("4 - x0**2 - x1**2 - x2**2", 3, EUCLIDEAN, sympy.Rational(1, 5)),
    ("x0**2 + x1**2 + x2**2 + x3**2 - 1", 4, EUCLIDEAN, sympy.Rational(1, 3)),  # ball complement
    ("9 - " + " - ".join(f"(x{i} - {i})**2" for i in range(6)), 6, EUCLIDEAN, sympy.Rational(1, 2)),
    ("24 - 3*x0 - 4*x1", 2, EUCLIDEAN, sympy.Rational(1, 10)),  # |a| = 5
    ("1 - x0 - 2*x1 + 2*x2", 3, EUCLIDEAN, sympy.Rational(3, 7)),  # |a| = 3
    ("1 - x0 + x1", 2, NormSpec("max"), sympy.Rational(1, 4)),
    ("9 - 2*x0**2 - x1**2", 2, NormSpec("weighted", ((F(2), F(0)), (F(0), F(1)))), sympy.Rational(1, 2)),
]


@pytest.mark.parametrize("case", CASES, ids=[c[0][:24] for c in CASES])
def test_identity_certificates_verify_from_their_json_alone(case):
    cert = certificate(*case)
    assert cert is not None
    assert verify(Certificate.from_json(cert.to_json()))


def test_no_identity_certificate_without_rational_numbers():
    assert certificate("2 - x0**2 - x1**2 - x2**2", 3, EUCLIDEAN, sympy.Rational(1, 5)) is None  # rho = sqrt(2)
    assert certificate("1 - x0 - x1", 2, EUCLIDEAN, sympy.Rational(1, 5)) is None  # |a| = sqrt(2)


def _perturbed(cert: Certificate, delta: F) -> Certificate:
    block = cert.sigma[0]
    gram = [list(row) for row in block.gram]
    gram[0][0] += delta
    return dataclasses.replace(cert, sigma=(dataclasses.replace(block, gram=tuple(map(tuple, gram))),) + cert.sigma[1:])


@pytest.mark.parametrize("delta", [F(1, 10**12), F(-1, 10**12)])
def test_a_perturbed_gram_matrix_is_rejected(delta):
    cert = certificate(*CASES[0])
    assert "identity fails" in failure(_perturbed(cert, delta))


def test_a_larger_radius_or_a_larger_region_is_rejected():
    cert = certificate(*CASES[0])
    assert not verify(dataclasses.replace(cert, claim=dataclasses.replace(cert.claim, radius=cert.claim.radius * 2)))
    (region,) = cert.claim.region
    bigger = tuple((m, c + 1 if sum(m) == 0 else c) for m, c in region)  # 3.24 - |x|^2 -> 4.24 - |x|^2
    assert not verify(dataclasses.replace(cert, claim=dataclasses.replace(cert.claim, region=(bigger,))))


def test_a_negative_multiplier_is_not_psd():
    cert = certificate(*CASES[0])
    m = cert.multipliers[1]
    negative = dataclasses.replace(m, blocks=(dataclasses.replace(m.blocks[0], gram=((-m.blocks[0].gram[0][0],),)),))
    assert not verify(dataclasses.replace(cert, multipliers=(cert.multipliers[0], negative)))


@pytest.mark.parametrize(
    "matrix, psd",
    [
        ([[1, 0], [0, 0]], True),
        ([[0, 0], [0, 0]], True),
        ([[1, 1], [1, 1]], True),
        ([[0, 1], [1, 0]], False),  # a zero pivot with a non-zero row
        ([[1, 2], [2, 1]], False),
        ([[F(1, 3), F(1, 6), 0], [F(1, 6), F(1, 12), 0], [0, 0, F(1, 7)]], True),  # rank 2
        ([[F(1, 3), F(1, 6)], [F(1, 6), F(1, 12) - F(1, 10**30)]], False),
    ],
)
def test_exact_psd(matrix, psd):
    assert is_psd([[F(v) for v in row] for row in matrix]) is psd


# -- one check per certificate: the verdict kept under its canonical bytes --------------------

from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from cips_verify.sos import verify as verify_module  # noqa: E402
from cips_verify.sos.certificate import Block, Multiplier  # noqa: E402
from cips_verify.sos.distance import Space, contained  # noqa: E402
from cips_verify.sos.polys import to_terms  # noqa: E402


@pytest.fixture(scope="module")
def ball_certificate() -> Certificate:
    """B((1, 0), 2/5) inside the 2-D peanut d1^2 d2^2 <= 3/2 (its distance from the focus is
    sqrt(1 + sqrt(3/2)) - 1 ~ 0.4916 along the axis): an SOS certificate with several blocks."""
    x = sympy.symbols("x0:2")
    g = to_terms(sympy.Rational(3, 2) - ((x[0] - 1) ** 2 + x[1] ** 2) * ((x[0] + 1) ** 2 + x[1] ** 2), x)
    found = contained(g, (F(1), F(0)), Space(("x0", "x1"), "euclidean"), F(2, 5), 4)
    assert found is not None
    return found.certificate


def _counting(monkeypatch) -> list[str]:
    calls: list[str] = []
    real = verify_module.check
    monkeypatch.setattr(verify_module, "check", lambda c: calls.append(c.to_json()) or real(c))
    return calls


def test_a_certificate_is_checked_once_and_its_copy_is_not_checked_again(monkeypatch, ball_certificate):
    """The copy through JSON is another object with the same canonical bytes: one check."""
    verify_module._verdicts.clear()
    calls = _counting(monkeypatch)
    assert failure(ball_certificate) is None
    assert failure(Certificate.from_json(ball_certificate.to_json())) is None
    assert len(calls) == 1


def _nudged(cert: Certificate, where: int, i: int, j: int, delta: F) -> Certificate:
    """One symmetric pair of entries of one Gram block (the multipliers' and S's, in order)
    moved by delta: the coefficient of basis[i] * basis[j] in the identity moves by delta (2
    delta off the diagonal) and nothing else compensates it, so the identity fails."""
    blocks = [(k, b) for k, m in enumerate(cert.multipliers) for b in range(len(m.blocks))]
    blocks += [(None, b) for b in range(len(cert.sigma))]
    k, b = blocks[where % len(blocks)]
    block = cert.multipliers[k].blocks[b] if k is not None else cert.sigma[b]
    size = len(block.basis)
    i, j = i % size, j % size
    gram = [list(row) for row in block.gram]
    gram[i][j] += delta
    if i != j:
        gram[j][i] += delta
    moved = Block(block.basis, tuple(tuple(row) for row in gram))
    if k is None:
        return dataclasses.replace(cert, sigma=tuple(moved if n == b else s for n, s in enumerate(cert.sigma)))
    m = cert.multipliers[k]
    changed = Multiplier(m.premises, tuple(moved if n == b else s for n, s in enumerate(m.blocks)))
    return dataclasses.replace(cert, multipliers=tuple(changed if n == k else s for n, s in enumerate(cert.multipliers)))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    st.integers(0, 10**6),
    st.integers(0, 50),
    st.integers(0, 50),
    st.fractions(F(-1, 10**6), F(1, 10**6), max_denominator=10**30).filter(lambda d: d != 0),
)
def test_a_nudged_certificate_is_refused_after_the_true_one_was_accepted(ball_certificate, where, i, j, delta):
    """The memory of verdicts must not carry the accepted certificate's verdict to a nudged one."""
    assert failure(ball_certificate) is None
    why = failure(_nudged(ball_certificate, where, i, j, delta))
    assert why is not None and "identity fails" in why


def test_the_horizon_obligations_reuse_the_verdicts_of_derive(monkeypatch, backend):
    """specs/peanut_3d.yaml: derive checks each bracket certificate where it finds it; then
    horizon.continuous, horizon.trigger and horizon.sampled, which rest on the same
    certificates, call the exact check not once. With the memory emptied, each certificate they
    rest on is checked once over all three (trigger and continuous share tau*'s)."""
    from cips_verify.model import build
    from cips_verify.obligations import Context, Verdict, horizons
    from cips_verify.quantities.derive import derive
    from cips_verify.spec import load_spec
    from tests.conftest import SPECS

    model = build(load_spec(SPECS / "peanut_3d.yaml"))
    q = derive(model)
    ctx = Context(model, q, backend, 60.0)
    calls = _counting(monkeypatch)
    obligations = (horizons.check_continuous, horizons.check_trigger, horizons.check_sampled)
    assert all(o(ctx).verdict is Verdict.PROVED for o in obligations)
    assert calls == []
    verify_module._verdicts.clear()
    assert all(o(ctx).verdict is Verdict.PROVED for o in obligations)
    assert calls and len(calls) == len(set(calls))
    checked = len(calls)
    assert horizons.check_trigger(ctx).verdict is Verdict.PROVED and len(calls) == checked
