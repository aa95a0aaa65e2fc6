"""SOS inner sets: exact certificates, symmetry detected not assumed, empty erosions stay empty."""

from __future__ import annotations

import dataclasses
from fractions import Fraction as F

import numpy as np
import sympy
from hypothesis import given, settings, assume
from hypothesis import strategies as st

from cips_verify.sos.certificate import Certificate
from cips_verify.sos.inner import inner_set
from cips_verify.sos.polys import to_terms
from cips_verify.sos.problem import ErosionProblem, compile_program
from cips_verify.sos.verify import failure, verify
from cips_verify.sos.volume import evaluator

from .conftest import peanut


def value(terms, point) -> F:
    total = F(0)
    for mono, coeff in terms:
        term = coeff
        for v, e in zip(point, mono):
            term *= v**e
        total += term
    return total


def test_peanut_certificates_verify_from_json_alone(peanut_2d, peanut_3d):
    for result in (peanut_2d, peanut_3d):
        assert result.certificate is not None, result.describe()
        assert verify(Certificate.from_json(result.certificate.to_json()))


def test_a_perturbed_sos_gram_matrix_is_rejected(peanut_2d):
    cert = peanut_2d.certificate
    block = cert.sigma[0]
    gram = [list(row) for row in block.gram]
    gram[1][2] += F(1, 2**40)
    gram[2][1] += F(1, 2**40)
    tampered = dataclasses.replace(cert, sigma=(dataclasses.replace(block, gram=tuple(map(tuple, gram))),) + cert.sigma[1:])
    assert "identity fails" in failure(tampered)


def test_a_shifted_q_is_rejected(peanut_2d):
    """Claiming a bigger inner set (q + 1/1000) breaks the identity."""
    cert = peanut_2d.certificate
    q = dict(cert.claim.region[0])
    zero = (0, 0)
    q[zero] = q.get(zero, F(0)) + F(1, 1000)
    region = (tuple(sorted(q.items())),) + cert.claim.region[1:]
    assert not verify(dataclasses.replace(cert, claim=dataclasses.replace(cert.claim, region=region)))


def test_the_inner_set_covers_most_of_the_eroded_peanut(peanut_2d):
    """Dense grid: the certified set is not trivially small (the volume benchmark measures it)."""
    cert = peanut_2d.certificate
    q = evaluator(cert.claim.region[0])
    xs, ys = np.meshgrid(np.linspace(-1.5, 1.5, 61), np.linspace(-0.65, 0.65, 27))
    grid = np.column_stack([xs.ravel(), ys.ravel()])
    assert (q(grid) >= 0).mean() > 0.3


def test_symmetry_is_detected_not_assumed():
    assert len(compile_program(peanut(2)).group) == 2  # x -> -x and y -> -y
    shifted = dataclasses.replace(peanut(2), lo=(F(-1), F(-13, 20)), hi=(F(2), F(13, 20)))
    assert len(compile_program(shifted).group) == 1  # the box breaks the x flip; y survives
    xs = sympy.symbols("x0:2")
    tilted = ErosionProblem(
        ("x0", "x1"),
        to_terms(1 - xs[0] ** 4 - xs[1] ** 4 - xs[0] * xs[1] ** 2, xs),
        "euclidean",
        F(1, 10),
        (F(-1), F(-1)),
        (F(1), F(1)),
        4,
    )
    assert len(compile_program(tilted).group) == 1  # x1 -> -x1 only
    point = ErosionProblem(
        ("x0", "x1"),
        to_terms(1 - xs[0] ** 4 - xs[1] ** 4 - xs[0] * xs[1], xs),
        "euclidean",
        F(1, 10),
        (F(-1), F(-1)),
        (F(1), F(1)),
        4,
    )
    assert compile_program(point).group == ((1, 1),)  # only the joint flip (x, y) -> (-x, -y)


def test_an_empty_erosion_gives_no_inner_set():
    """A ring 1 <= |x|^2 <= 1.21 eroded by 0.2 is empty: no box point may be certified."""
    xs = sympy.symbols("x0:2")
    rho2 = xs[0] ** 2 + xs[1] ** 2
    ring = ErosionProblem(
        ("x0", "x1"),
        to_terms((rho2 - 1) * (sympy.Rational(121, 100) - rho2), xs),
        "euclidean",
        F(1, 5),
        (F(-6, 5), F(-6, 5)),
        (F(6, 5), F(6, 5)),
        4,
    )
    result = inner_set(ring)
    if result.certificate is None:
        return  # no certificate at all is an honest answer too
    assert verify(result.certificate)
    q = evaluator(result.certificate.claim.region[0])
    grid = np.random.default_rng(0).uniform(-1.2, 1.2, (20000, 2))
    assert not np.any(q(grid) >= 0)


@settings(max_examples=60, deadline=None)
@given(data=st.data())
def test_points_of_the_inner_set_stay_in_a_under_any_admissible_displacement(peanut_2d, data):
    cert = peanut_2d.certificate
    claim = cert.claim
    frac = st.fractions(min_value=-1, max_value=1, max_denominator=1000)
    x = (data.draw(frac) * F(3, 2), data.draw(frac) * F(13, 20))
    assume(all(value(t, x) >= 0 for t in claim.region))
    r = claim.radius
    u = (data.draw(frac) * r, data.draw(frac) * r)
    assume(u[0] ** 2 + u[1] ** 2 <= r * r)
    assert value(claim.constraint, (x[0] + u[0], x[1] + u[1])) >= 0
