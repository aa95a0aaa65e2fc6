"""The oracle against numbers derived by hand (the case studies of docs/case-studies.md, the README's examples and
small geometry), so that a wrong oracle cannot pass for a wrong checker."""

from __future__ import annotations

from fractions import Fraction as F
from itertools import combinations

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from . import exact
from .lp import minimum
from .semantics import Truth, dual, lp_dist, point_halves, projection_dist2
from .specs import Ball, Entry, Half, Norm, OSpec, identity

Q = sympy.Rational


def v2v(**change) -> OSpec:
    """correction E1's V2V platoon: gap >= 3, L = 8.5, dt = 0.3, L_reg = 0.1, reset 20."""
    base = dict(
        coords=("gap",),
        norm=Norm("euclidean"),
        entries=(Entry(Half((F(1),), F(-3))),),
        lipschitz=F(17, 2),
        dt=F(3, 10),
        latency=F(1, 10),
        takes_effect="on_completion",
        reset=(F(20),),
    )
    return OSpec(**{**base, **change})


def test_v2v_on_completion_gives_errata_e1_numbers() -> None:
    t = Truth(v2v())
    assert t.radius(t.spec.entries[0]) == Q(17, 5)  # 8.5 * 0.4 = 3.4: boundary 6.4 m
    assert t.in_robust((Q(32, 5),)) and not t.in_robust((Q(32, 5) - Q(1, 10**9),))
    assert t.tau_star == 2 and t.trigger_time == Q(19, 10) and t.trigger_sample == Q(9, 5)
    assert t.tau_dt == Q(9, 5)  # leaves gap >= 6.4 after 1.6 s; the next sample is 1.8 s
    assert t.region_sound((Half((F(1),), F(-111, 20)),)) is False  # the published 5.55 m
    assert t.region_sound((Half((F(1),), F(-32, 5)),)) is True
    assert t.trigger_sound(F(19, 10)) and not t.trigger_sound(F(19, 10) + F(1, 10**9))


def test_alg2_as_printed_erodes_to_8_1_and_lands_on_the_next_tick() -> None:
    t = Truth(v2v(takes_effect="next_sample"))
    assert t.in_robust((Q(81, 10),)) and not t.in_robust((Q(81, 10) - Q(1, 10**9),))
    # the example: L_reg = 0.3, a request at 1.7 completes at 2.0 = tau*, but takes effect
    # at the first tick at or after it, 2.1 (7 ticks): the worst case is then at 2.15 m
    t = Truth(v2v(takes_effect="next_sample", latency=F(3, 10)))
    assert t.lands(Q(17, 10)) == Q(21, 10) and not t.trigger_sound(F(17, 10))
    assert t.trigger_time == Q(3, 2)  # floor(2/0.3)*0.3 - 0.3 = 1.8 - 0.3
    assert t.trigger_sound(F(3, 2)) and not t.trigger_sound(F(3, 2) + F(1, 10**9))


def test_domain_half_disk_horizon_is_one() -> None:
    """The semantics of time and domains: domain x >= 0, A = {y - x <= 1}, euclidean, L 1, reset (0, 0): the nearest
    point of D minus A is (0, 1), so tau* = 1 (not sqrt(2)/2, the distance in R^2)."""
    spec = OSpec(
        ("x", "y"),
        Norm("euclidean"),
        (Entry(Half((F(1), F(-1)), F(1))),),
        F(1),
        F(1, 10),
        F(1, 10),
        "on_completion",
        (F(0), F(0)),
        domain=(Half((F(1), F(0)), F(0)),),
    )
    t = Truth(spec)
    assert t.tau_star == 1
    assert t.tau_dt == Q(9, 10)  # tau_rob = 1 - 0.2 = 0.8: the sample after it is 0.9
    assert (
        Truth(spec.__class__(**{**{f: getattr(spec, f) for f in spec.__dataclass_fields__}, "domain": ()})).tau_star
        == sympy.sqrt(2) / 2
    )


def test_composition_takes_the_least_per_constraint_horizon() -> None:
    """tests/corpus/composition.yaml: tau = min(10/0.5, 5/3), binding c2 <= 5 (correction E5)."""
    spec = OSpec(
        ("c1", "c2"),
        Norm("max"),
        (Entry(Half((F(1), F(0)), F(0)), F(1, 2)), Entry(Half((F(0), F(-1)), F(5)), F(3))),
        None,
        F(1, 10),
        F(1, 20),
        "on_completion",
        (F(10), F(0)),
    )
    t = Truth(spec)
    assert t.tau_pieces == (20, Q(5, 3)) and t.tau_star == Q(5, 3) and t.binding == (1,)


def test_dual_norms() -> None:
    a = (F(3), F(-4))
    assert dual(Norm("euclidean"), a) == 5 and dual(Norm("max"), a) == 7 and dual(Norm("sum"), a) == 4
    assert dual(Norm("weighted", ((F(2), F(0)), (F(0), F(1)))), (F(1), F(0))) == sympy.sqrt(2) / 2


def ball_spec(norm: str, reset) -> OSpec:
    return OSpec(
        ("x", "y"),
        Norm(norm),
        (Entry(Ball((F(0), F(0)), F(25), True, identity(2))),),
        F(1),
        F(1, 10),
        F(0),
        "on_completion",
        reset,
    )


def test_ball_distances_under_polyhedral_norms_touch_at_a_vertex() -> None:
    # max norm from (1, 0): the square of half-side 3 has its vertex (4, 3) on the circle of radius 5
    assert exact.eq(Truth(ball_spec("max", (F(1), F(0)))).tau_star, 3)
    # sum norm from (3, 0): the diamond of radius 2 has its vertex (5, 0) on the circle
    assert exact.eq(Truth(ball_spec("sum", (F(3), F(0)))).tau_star, 2)
    assert exact.eq(Truth(ball_spec("euclidean", (F(3), F(0)))).tau_star, 2)


def test_ball_claims() -> None:
    t = Truth(ball_spec("max", (F(0), F(0))))  # r = 0.1; the square of half-side r at x fits iff |x| <= 5 - 0.1 sqrt 2
    sound = (5 - Q(1, 10) * sympy.sqrt(2)) ** 2
    below, above = exact.rational_below(sound) - F(1, 10**9), exact.rational_above(sound) + F(1, 10**9)
    assert t.region_sound((Ball((F(0), F(0)), below, True, identity(2)),)) is True
    assert t.region_sound((Ball((F(0), F(0)), above, True, identity(2)),)) is False


def test_distances_to_polyhedra() -> None:
    # from the origin to {x >= 0, y >= 1}: (0, 1) at distance 1 in every norm
    rows = [((F(-1), F(0)), F(0)), ((F(0), F(-1)), F(-1))]
    assert projection_dist2(sympy.eye(2), (Q(0), Q(0)), [(tuple(map(Q, g)), Q(h)) for g, h in rows]) == 1
    box = [Half((F(1), F(0)), F(-2)), Half((F(0), F(1)), F(-1))]  # x >= 2, y >= 1
    origin = point_halves((Q(0), Q(0)))
    assert lp_dist(Norm("max"), origin, box, 2) == 2 and lp_dist(Norm("sum"), origin, box, 2) == 3


def test_escape_witness_recheck() -> None:
    t = Truth(v2v())
    claim = (Half((F(1),), F(-111, 20)),)
    inside = lambda p: all(exact.sign(p[0] - Q(111, 20)) >= 0 for _ in claim)  # noqa: E731
    # correction E1's trace: 5.55 at a sample, drift -3.4 over 0.4 s: 2.15 < 3
    assert t.escapes(inside, (Q(111, 20),), (Q(-17, 5),), Q(2, 5)) == (0,)
    assert t.escapes(inside, (Q(111, 20),), (Q(-17, 5),), Q(3, 10)) == ()  # too far for 0.3 s
    assert t.escapes(inside, (Q(32, 5),), (Q(-17, 5),), Q(2, 5)) == ()  # from 6.4 it stays in A


@pytest.mark.slow
@settings(max_examples=200)
@given(
    rows=st.lists(st.tuples(st.integers(-3, 3), st.integers(-3, 3), st.integers(-6, 6)), max_size=5),
    c=st.tuples(st.integers(-3, 3), st.integers(-3, 3)),
)
def test_simplex_agrees_with_vertex_enumeration(rows, c) -> None:
    """The oracle's exact LP against brute force on boxed 2-D programs: every vertex is the
    intersection of two constraint lines; the least objective over the feasible ones."""
    box = [(1, 0, 10), (-1, 0, 10), (0, 1, 10), (0, -1, 10)]
    lines = [(F(a), F(b), F(g)) for a, b, g in [*rows, *box] if a or b]  # a x + b y <= g
    x, y = sympy.symbols("x y", real=True)
    got = minimum(c[0] * x + c[1] * y, [a * x + b * y <= g for a, b, g in lines])
    best = None
    for (a1, b1, g1), (a2, b2, g2) in combinations(lines, 2):
        det = a1 * b2 - a2 * b1
        if det == 0:
            continue
        px, py = (g1 * b2 - g2 * b1) / det, (a1 * g2 - a2 * g1) / det
        if all(a * px + b * py <= g for a, b, g in lines):
            v = c[0] * px + c[1] * py
            best = v if best is None or v < best else best
    if best is None:
        assert got.status == "infeasible"
    else:
        assert got.status == "optimal" and got.value == best
