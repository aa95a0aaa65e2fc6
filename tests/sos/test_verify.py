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


@pytest.mark.parametrize("matrix, psd", [
    ([[1, 0], [0, 0]], True),
    ([[0, 0], [0, 0]], True),
    ([[1, 1], [1, 1]], True),
    ([[0, 1], [1, 0]], False),  # a zero pivot with a non-zero row
    ([[1, 2], [2, 1]], False),
    ([[F(1, 3), F(1, 6), 0], [F(1, 6), F(1, 12), 0], [0, 0, F(1, 7)]], True),  # rank 2
    ([[F(1, 3), F(1, 6)], [F(1, 6), F(1, 12) - F(1, 10**30)]], False),
])
def test_exact_psd(matrix, psd):
    assert is_psd([[F(v) for v in row] for row in matrix]) is psd
