"""The worst case a stochastic spec's chance proof assumes, in doubles (`monte_carlo.Worst`),
with its proved quantities and the face whose law is exact.

For a polyhedron the adversary d(s) = -L s u, k.u = -|k|_* (`Norm.dual_point`), drives at full
rate at the binding face (of the faces' exact laws the largest at tau*; for one face, the face),
so that face's value is g0 - mu s - sigma_k B_s: Lemma 1 of proofs/chance_pathwise.md with
equality, and its crossing has exactly the first-passage law F(mu, sigma_k, g0, t). For a
euclidean ball the adversary drives radially out from the centre through the reset (any
direction when the reset is the centre); its reference face is the tangent face at that
direction, crossed with exactly F(L, sigma, a0, t), the lower end of the ball's law.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy

from ..foundation.errors import UsageError
from ..foundation.numbers import show
from ..model import Model
from ..model.shapes import Ellipsoid, Halfspace, Shape
from ..quantities.derive import latest_request, takes_effect
from ..stochastic.envelope import Chance, largest_lower
from ..stochastic.laws import Ball as BallLaw, Line, interval
from ..stochastic.linear import lipschitz
from ..stochastic.model import Outside, chance_of, rational
from ..stochastic.passage import Enclosure, exit_by
from .bridge import Ball, Faces
from .monte_carlo import Worst

MEASURABLE = Fraction(1, 100)  # the exact law is checked where it is about this


@dataclass(frozen=True, slots=True)
class Reference:
    """The face with an exact law: crossing it by t has probability F(rate, scale, start, t)."""

    text: str
    rate: sympy.Expr
    scale: sympy.Expr
    start: sympy.Expr

    def law(self, t: Fraction) -> Enclosure:
        return exit_by(interval(self.rate), interval(self.scale), interval(self.start), t)


@dataclass(frozen=True, slots=True)
class Case:
    """A stochastic spec's worst case: its proved quantities, in doubles, and its reference face."""

    model: Model
    chance: Chance
    worst: Worst
    reference: Reference
    adversary: str  # how the report describes it
    sigma: Fraction  # the noise's scale


def _floats(values) -> np.ndarray:
    return np.array([float(sympy.N(v, 30)) for v in values], dtype=float)


def case(model: Model) -> Case:
    """The worst case of a stochastic spec, or a UsageError naming why there is none."""
    chance = chance_of(model)
    if isinstance(chance, Outside):
        raise UsageError(f"{model.spec.source}: no chance quantities to check by Monte Carlo: {chance.reason}")
    drift, reset = model.spec.drift, model.reset_point
    assert drift is not None and drift.brownian is not None and reset is not None  # chance_of derived a law
    rate, sigma = lipschitz(model), float(drift.brownian)
    law, x0 = chance.law, _floats(reset)
    if isinstance(law, BallLaw):
        shape = model.pieces[law.index].shape
        assert isinstance(shape, Ellipsoid)  # `linear.law` made a Ball of nothing else
        center = _floats(shape.center)
        away = x0 - center
        e = away / np.linalg.norm(away) if np.linalg.norm(away) > 0 else np.eye(len(x0))[0]
        radius = float(sympy.N(law.radius, 30))
        tangent = Faces(-e[None, :], np.array([radius + e @ center]), np.ones(1))
        worst = Worst(x0, float(rate) * e, sigma, tangent, Ball(center, radius), 0)
        ref = Reference(f"the tangent face of '{law.text}' at the reset's direction", law.rate, law.noise, law.start)
        return Case(model, chance, worst, ref, f"radially out of '{law.text}' at {show(rate)}", drift.brownian)
    tau = chance.horizon.proved.at
    j = max(range(len(law.lines)), key=lambda i: _line(law.lines[i]).law(tau).hi)
    pieces = [_halfspace(model.pieces[line.index].shape) for line in law.lines]
    faces = Faces(
        np.array([_floats(p.normal) for p in pieces]),
        _floats([p.offset for p in pieces]),
        _floats([line.dual for line in law.lines]),
    )
    toward = -_floats(model.norm.dual_point(pieces[j].normal))  # k.u = -|k|_*
    worst = Worst(x0, float(rate) * toward, sigma, faces, None, j)
    ref = _line(law.lines[j])
    return Case(model, chance, worst, ref, f"straight at '{ref.text}' at {show(rate)}", drift.brownian)


def _halfspace(shape: Shape) -> Halfspace:
    assert isinstance(shape, Halfspace)  # `linear.law` made a Line of nothing else
    return shape


def _line(line: Line) -> Reference:
    return Reference(line.text, line.rate, line.scale, line.start)


def open_loop_life(case_: Case) -> tuple[sympy.Expr, sympy.Expr, bool]:
    """The open loop's request and its effect: at the proved trigger, or at the reset when no
    request reaches tau* (then `reaches` is False: the proof refutes this loop)."""
    model = case_.model
    trigger = latest_request(model, rational(case_.chance.horizon.proved.at))
    reaches = trigger >= 0
    request = trigger if reaches else sympy.Integer(0)
    return request, takes_effect(model, request), reaches


def measurable_time(reference: Reference) -> tuple[Fraction, Enclosure]:
    """The largest grid time where the reference face's exact law is <= 1/100, and its enclosure."""
    point = largest_lower(reference.law, MEASURABLE, grow=True).proved
    return point.at, point.probability
