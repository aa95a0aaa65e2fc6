"""The memory guard: an SDP whose estimate is above the limit is not built into the solver, and
the answer is UNKNOWN with the estimate and what would shrink it, never a crash.

The estimate's dense part is exact arithmetic on the sizes: a PSD block of s monomials has
svec length t = s(s + 1)/2 and costs 8 * DENSE_COPIES * t^2 bytes; blocks of 1 and 2 go to the
nonnegative and second-order cones and cost no dense matrix.
"""

from __future__ import annotations

from fractions import Fraction as F

import pytest
import sympy

from cips_verify.model import build
from cips_verify.obligations import Context, Verdict, horizons, sos_erosion
from cips_verify.quantities.derive import derive
from cips_verify.sos import blocks
from cips_verify.sos.blocks import DENSE_COPIES, SPARSE, estimate, refusal
from cips_verify.sos.distance import Space, bracket
from cips_verify.sos.inner import inner_set
from cips_verify.sos.polys import to_terms
from cips_verify.spec import load_spec
from tests.conftest import SPECS

from .conftest import peanut


def test_the_estimate_of_the_24_d_dense_block_is_the_allocation_that_failed():
    """The one 325-monomial Gram block of the 24-D peanut: t = 325 * 326 / 2 = 52975, and the
    allocation that aborted the process was 8 t^2 = 22450805000 bytes, one of the copies."""
    size = estimate((325,), 0)
    assert size.bytes == 8 * DENSE_COPIES * 52975**2 + SPARSE * 2 * 52975
    assert 8 * 52975**2 == 22450805000


def test_small_cones_cost_no_dense_matrix():
    """Blocks of 1 and 2 (svec 1 and 3): only the sparse part, SPARSE * (rows + 2 svec)."""
    assert estimate((1, 2, 2), 10).bytes == SPARSE * (10 + 2 * (1 + 3 + 3))


def test_the_refusal_names_the_estimate_and_the_limit():
    why = refusal(estimate((30,), 100), memory=1000)
    assert why is not None and "GiB" in why and "Gram blocks up to 30 monomials" in why and "100 equations" in why
    assert refusal(estimate((30,), 100), memory=10**12) is None


def test_a_tiny_limit_gives_no_bracket_lower_end_with_the_reason():
    """The 2-D peanut from (1, 0): the witness above needs no SDP and is still found; the lower
    end is refused before any solve, and the reason carries the estimate and the remedy."""
    x = sympy.symbols("x0:2")
    g = to_terms(sympy.Rational(3, 2) - ((x[0] - 1) ** 2 + x[1] ** 2) * ((x[0] + 1) ** 2 + x[1] ** 2), x)
    found = bracket(g, (F(1), F(0)), Space(("x0", "x1"), "euclidean"), 4, 6.0, memory=100)
    assert found.inside is None and found.outside is not None
    assert "above the memory limit" in found.refused and "GiB" in found.refused and "sos.degree" in found.refused


def test_a_tiny_limit_gives_no_inner_set_with_the_reason():
    found = inner_set(peanut(2), memory=100)
    assert found.certificate is None
    assert len(found.attempts) == 1  # a larger margin is the same size: not tried
    assert "above the memory limit" in found.reason and "GiB" in found.reason and "sos.degree than 4" in found.reason


def test_a_spec_whose_programs_do_not_fit_is_unknown_not_a_crash(monkeypatch, backend):
    """specs/peanut_3d.yaml with a 1 kB ceiling (the default read from /proc/meminfo, patched):
    the erosion and the horizons are UNKNOWN, each with the estimate in its reason."""
    monkeypatch.setattr(blocks, "memory_limit", lambda: 1000)
    model = build(load_spec(SPECS / "peanut_3d.yaml"))
    q = derive(model)
    ctx = Context(model, q, backend, 60.0)
    erosion = sos_erosion.check(ctx)
    assert erosion.verdict is Verdict.UNKNOWN and "above the memory limit" in erosion.summary
    (sos_horizon,) = q.sos_horizons
    assert isinstance(sos_horizon.admissible, str) and "above the memory limit" in sos_horizon.admissible
    assert horizons.check_continuous(ctx).verdict is Verdict.UNKNOWN


@pytest.mark.parametrize("sizes", [(153,), (325,)])
def test_the_dense_peanut_blocks_are_refused_under_4_gib(sizes):
    """The 16-D and 24-D dense blocks (7.3 GB held, 22 GB asked for) are above 4 GiB."""
    assert refusal(estimate(sizes, 0), memory=4 * 2**30) is not None


def test_a_tiny_limit_gives_no_reset_set_lower_end_with_the_reason():
    """The 3-D peanut from the ball |x - (1, 0, 0)|^2 <= 1/100 (tests/sos/test_region_distance.py):
    the reset and the witness drift are still found (numeric search, exact check), the
    certificate's SDP is refused with its estimate."""
    from cips_verify.sos.region_distance import bracket as set_bracket

    x = sympy.symbols("x y z")
    g = sympy.Rational(3, 2) - ((x[0] - 1) ** 2 + x[1] ** 2 + x[2] ** 2) * ((x[0] + 1) ** 2 + x[1] ** 2 + x[2] ** 2)
    ball = sympy.Rational(1, 100) - (x[0] - 1) ** 2 - x[1] ** 2 - x[2] ** 2
    box = ((F(-3, 2), F(3, 2)), (F(-13, 20), F(13, 20)), (F(-13, 20), F(13, 20)))
    found = set_bracket(to_terms(g, x), (to_terms(ball, x),), Space(("x", "y", "z"), "euclidean"), box, 4, 6.0, memory=100)
    assert found.inside is None and found.pair is not None
    assert "above the memory limit" in found.refused and "GiB" in found.refused
