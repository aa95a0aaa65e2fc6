"""The two roads to the same block SDP agree (`sos/sdp.py`): Clarabel handed the blocks directly
(the default, no modelling layer) and cvxpy (the readable fallback) reach the same optimum and
both answers are feasible for the coefficient matching; and the small-block cones Clarabel is
given (1x1 nonnegative, 2x2 second-order) accept exactly the PSD matrices."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cips_verify.sos import sdp
from cips_verify.sos.blocks import _cone
from cips_verify.sos.problem import compile_program

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
from sos_bench import problem  # noqa: E402  (the Cassini peanuts of specs/peanut_3d.yaml)


def _residual(s, answer: sdp.Numeric) -> float:
    """max |A x - b| of the coefficient matching for a numeric answer."""
    grams = [g for blocks in answer.multipliers for g in blocks] + list(answer.sigma)
    lhs = np.zeros(s.rows)
    for row, k, i, j, c in s.entries:
        lhs[row] += c * grams[k][i, j]
    for row, v, c in s.free:
        lhs[row] += c * answer.q[v]
    return float(np.max(np.abs(lhs - s.b)))


@pytest.mark.slow
@pytest.mark.parametrize("n", [2, 3])
def test_clarabel_direct_and_cvxpy_agree(n):
    program = compile_program(problem(n, 4))
    s = sdp.block_sdp(program, 1e-6)
    direct = sdp._clarabel(program, s)
    modelled = sdp._cvxpy(program, s, "CLARABEL")
    assert direct.ok and modelled.ok
    assert abs(direct.objective - modelled.objective) <= 1e-6 * max(1.0, abs(direct.objective))
    for answer in (direct, modelled):
        assert _residual(s, answer) <= 1e-6
        assert all(np.linalg.eigvalsh((g + g.T) / 2).min() >= 1e-6 - 1e-7 for blocks in answer.multipliers for g in blocks)


small = st.floats(-10, 10, allow_nan=False, allow_infinity=False)


@given(small, small, small)
def test_small_block_cones_accept_exactly_the_psd_matrices(a, b, c):
    """The rows `blocks._cone` maps a block's svec through (diagonal as is, off-diagonal times
    sqrt 2) land in its cone exactly when the block is PSD (away from the boundary, in floats)."""
    pytest.importorskip("clarabel")
    x = np.array([[a, b], [b, c]])
    least = np.linalg.eigvalsh(x).min()
    svec = {(i, j): x[i, j] * (1.0 if i == j else np.sqrt(2.0)) for i in range(2) for j in range(2)}
    rows, _ = _cone(2)
    t, *rest = (sum(k * svec[(i, j)] for i, j, k in row) for row in rows)
    if abs(least) > 1e-6:
        assert (t >= np.hypot(*rest)) == (least > 0)
    rows, _ = _cone(1)
    assert (sum(k * a for _, _, k in rows[0]) >= 0) == (a >= 0)


@pytest.mark.parametrize("n", [2, 6, 24])
def test_the_objective_is_the_box_integral_over_a_power_of_two_at_most_1(n):
    """The moments over [-1, 1]^n are those of `problem._moment` (the constant's is 2^n, the
    largest): the objective is exactly moments / 2^n, so its largest entry is 1 in any
    dimension (at 24-D, 2^24 left Clarabel without a solution)."""
    program = compile_program(problem(n, 4))
    s = sdp.block_sdp(program, 1e-6)
    assert max(abs(s.objective)) == 1.0
    assert all(o == float(m / 2**n) for o, m in zip(s.objective, program.moments))
