"""The exact linear programs behind distances inside a domain (horizon.linear_program).

sympy 1.14's `lpmin` answered the first two LPs below wrongly (0 for a sum-norm distance of 3,
"Oscillating system" for a feasible max-norm one); they stay here as regressions. The property
compares every small random LP with z3's exact optimiser, which shares no code with ours.
"""

from __future__ import annotations

import sympy
import z3
from hypothesis import given, settings
from hypothesis import strategies as st

from cips_verify.quantities.horizon import InexactDistance, linear_program, polyhedron_distance
from cips_verify.model.norms import Norm

R = sympy.Rational


def test_sum_norm_distance_to_a_quadrant_corner() -> None:
    # from (0, 0) to {y0 >= 2, y1 >= 1}: the nearest point is (2, 1), at sum-distance 3
    assert polyhedron_distance(Norm("sum", 2), (R(0), R(0)), [((1, 0), -2), ((0, 1), -1)]) == 3
    assert polyhedron_distance(Norm("max", 2), (R(0), R(0)), [((1, 0), -2), ((0, 1), -1)]) == 2


def test_max_norm_distance_with_a_flat_domain() -> None:
    # y0 >= 0 and -y0 >= 0 pin y0 = 0; 2 y0 + 2 y1 >= 0 leaves y1 >= 0: from (3, 1) the max-norm
    # distance is |3 - 0| = 3, attained at (0, y1) for every y1 in [0, 4]
    rows = [((1, 0), 0), ((-1, 0), 0), ((2, 2), 0)]
    assert polyhedron_distance(Norm("max", 2), (R(3), R(1)), rows) == 3
    assert polyhedron_distance(Norm("sum", 2), (R(3), R(1)), rows) == 3


def test_status_of_infeasible_and_unbounded_programs() -> None:
    assert linear_program((1,), [((1,), -2), ((-1,), 1)]) == ("infeasible", None)  # y >= 2 and y <= 1
    assert linear_program((1, 0), [((0, 1), 0)]) == ("unbounded", None)  # min y0 with only y1 >= 0
    assert linear_program((0, 1), [((0, 1), -5)]) == ("optimal", 5)  # a line of minimisers
    assert polyhedron_distance(Norm("max", 1), (R(0),), [((1,), -2), ((-1,), 1)]) == sympy.oo


def test_irrational_data_is_refused_not_approximated() -> None:
    try:
        linear_program((1,), [((sympy.sqrt(2),), -1)])
    except InexactDistance as why:
        assert "irrational" in str(why)
    else:
        raise AssertionError("an irrational coefficient was accepted")


def _z3_optimum(cost, rows) -> tuple[str, sympy.Rational | None]:
    y = [z3.Real(f"y{i}") for i in range(len(cost))]
    feasible = z3.Solver()
    for normal, offset in rows:
        feasible.add(z3.Sum([a * v for a, v in zip(normal, y)] + [z3.RealVal(offset)]) >= 0)
    if feasible.check() == z3.unsat:
        return "infeasible", None
    opt = z3.Optimize()
    opt.add(*feasible.assertions())
    handle = opt.minimize(z3.Sum([a * v for a, v in zip(cost, y)] + [z3.RealVal(0)]))
    assert opt.check() == z3.sat
    low = z3.simplify(opt.lower(handle))
    if z3.is_int_value(low):
        return "optimal", R(low.as_long())
    if z3.is_rational_value(low):
        return "optimal", R(low.numerator_as_long(), low.denominator_as_long())
    return "unbounded", None  # z3 gives -oo (or an epsilon term) for an unbounded objective


small = st.integers(-3, 3)


@settings(max_examples=150, deadline=None)
@given(
    st.integers(1, 3).flatmap(
        lambda n: st.tuples(st.tuples(*[small] * n), st.lists(st.tuples(st.tuples(*[small] * n), small), min_size=1, max_size=6))
    )
)
def test_agrees_with_z3_optimize(problem) -> None:
    cost, rows = problem
    assert linear_program(cost, rows) == _z3_optimum(cost, rows)
