"""An independent reading of a spec's true semantics, to re-check refutations with.

Written from the README's spec format alone, sharing no code with cips_verify: the YAML is read
with every scalar kept as text (so 0.3 is never a float), and each expression by the small
parser below into exact sympy objects (a decimal is the Rational it spells). Every judgement is
an exact sign, decided by the tests' `exact` helper (minimal polynomials and isolating
intervals), so that a wrong refutation cannot pass for rounding reasons.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import sympy
import yaml

H = sympy.Symbol("h", nonnegative=True)  # the elapsed time of a modulus w(h)
S = sympy.Symbol("s", nonnegative=True)  # the time since the reset, in trajectories
FUNCTIONS = {"sqrt": sympy.sqrt, "abs": sympy.Abs, "min": sympy.Min, "max": sympy.Max}
TOKEN = re.compile(
    r"\s*(?:(\d+(?:\.\d*)?(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)|([A-Za-z_][A-Za-z0-9_]*)|(\*\*|<=|>=|==|[-+*/(),]))"
)


def parse(text: str, names: dict[str, sympy.Symbol]) -> sympy.Expr:
    """The expression `text` over `names` (plus sqrt, abs, min, max), exactly."""
    tokens, pos = [], 0
    while pos < len(text.rstrip()):
        m = TOKEN.match(text, pos)
        assert m, f"cannot read {text!r} at {pos}"
        tokens.append(m.group(1) or m.group(2) or m.group(3))
        pos = m.end()
    expr, rest = _sum(tokens, names)
    assert not rest, f"left over in {text!r}: {rest}"
    return expr


def _sum(t, names):
    left, t = _product(t, names)
    while t and t[0] in "+-":
        op, (right, t) = t[0], _product(t[1:], names)
        left = left + right if op == "+" else left - right
    return left, t


def _product(t, names):
    left, t = _unary(t, names)
    while t and t[0] in ("*", "/"):
        op, (right, t) = t[0], _unary(t[1:], names)
        left = left * right if op == "*" else left / right
    return left, t


def _unary(t, names):
    if t[0] in ("-", "+"):
        value, rest = _unary(t[1:], names)
        return (-value if t[0] == "-" else value), rest
    base, t = _atom(t, names)
    if t and t[0] == "**":
        exponent, t = _unary(t[1:], names)
        return base**exponent, t
    return base, t


def _atom(t, names):
    head, t = t[0], t[1:]
    if head == "(":
        value, t = _sum(t, names)
        assert t[0] == ")"
        return value, t[1:]
    if head[0].isdigit() or head[0] == ".":
        return sympy.Rational(head), t
    if head in FUNCTIONS:
        assert t[0] == "("
        args, t = [], t[1:]
        while True:
            value, t = _sum(t, names)
            args.append(value)
            if t[0] == ")":
                return FUNCTIONS[head](*args), t[1:]
            assert t[0] == ","
            t = t[1:]
    return names[head], t


def constraint(text: str, names) -> tuple[sympy.Expr, str]:
    """'lhs <= rhs' as (g, '>=') with g >= 0, or (g, '==')."""
    for op in ("<=", ">=", "=="):
        if op in text:
            lhs, rhs = (parse(side, names) for side in text.split(op))
            return {"<=": (rhs - lhs, ">="), ">=": (lhs - rhs, ">="), "==": (lhs - rhs, "==")}[op]
    raise AssertionError(f"not a constraint: {text!r}")


def modulus(drift: dict) -> sympy.Expr:
    """w(h) of a drift mapping: lipschitz, modulus or a combination of sources."""
    if "lipschitz" in drift:
        return sympy.Rational(drift["lipschitz"]) * H
    if "modulus" in drift:
        return parse(drift["modulus"], {"h": H})
    parts = [modulus(source) for source in drift["sources"]]
    return {"sum": sympy.Add, "max": sympy.Max}.get(drift["combine"], lambda *w: sympy.sqrt(sum(v**2 for v in w)))(*parts)


@dataclass
class Semantics:
    """A spec as the README defines it: the space and norm, A, the drift, timing, reset, claims."""

    exact: type
    coordinates: tuple[sympy.Symbol, ...]
    norm: object  # "euclidean" | "max" | "sum" | a weights matrix
    admissible: list[tuple[sympy.Expr, sympy.Expr]]  # (g with g >= 0, its modulus w(h))
    domain: list[sympy.Expr]
    sample_period: sympy.Rational
    latency: sympy.Rational  # effective: rounded up to a tick when regenerations land on the next sample
    reset: tuple[sympy.Rational, ...] | None
    reset_set: list[tuple[sympy.Expr, str]]
    claimed_region: list[sympy.Expr] = field(default_factory=list)
    trajectory: tuple[sympy.Expr, ...] | None = None
    drift: sympy.Expr | None = None  # the global w(h), if the spec has one
    completion: sympy.Rational = sympy.Integer(0)  # the latency as written: a request completes after it
    next_sample: bool = False  # a completed regeneration waits for the first tick at or after it
    claimed_trigger: sympy.Rational | None = None

    @staticmethod
    def read(text: str, exact: type) -> "Semantics":
        data = yaml.load(text, Loader=yaml.BaseLoader)
        space = data["space"]
        xs = tuple(sympy.Symbol(n, real=True) for n in space["coordinates"])
        names = dict(zip(space["coordinates"], xs))
        norm = space.get("norm", "euclidean")
        if isinstance(norm, dict):
            norm = sympy.Matrix([[sympy.Rational(v) for v in row] for row in norm["weighted"]])
        w = modulus(data["drift"]) if "drift" in data else None  # else every constraint has its own
        admissible = []
        for item in data["admissible"]:
            own = item if isinstance(item, dict) else {"constraint": item}
            g, _ = constraint(own["constraint"], names)
            admissible.append((g, modulus(own["drift"]) if "drift" in own else w))
        timing = data["timing"]
        dt, completion = sympy.Rational(timing["sample_period"]), sympy.Rational(timing["latency"])
        next_sample = timing.get("takes_effect") == "next_sample"
        latency = sympy.ceiling(completion / dt) * dt if next_sample else completion
        reset = data["regeneration"]["reset"]
        point = tuple(sympy.Rational(reset[n]) for n in space["coordinates"]) if isinstance(reset, dict) else None
        reset_set = [] if point else [constraint(c, names) for c in reset]
        claims = data.get("claims", {})
        region = [constraint(c, names)[0] for c in claims.get("robust_region", [])]
        trigger = sympy.Rational(claims["trigger_time"]) if "trigger_time" in claims else None
        trajectory = data.get("trajectory")
        path = tuple(parse(trajectory[n], {**names, "s": S}) for n in space["coordinates"]) if trajectory else None
        return Semantics(
            exact,
            xs,
            norm,
            admissible,
            [constraint(d, names)[0] for d in space.get("domain", [])],
            dt,
            latency,
            point,
            reset_set,
            region,
            path,
            w,
            completion,
            next_sample,
            trigger,
        )

    # -- exact judgements ----------------------------------------------------------------------

    def at(self, expr: sympy.Expr, point) -> sympy.Expr:
        return expr.subs(dict(zip(self.coordinates, point)))

    def within(self, u, bound) -> bool:
        """|u| <= bound in the spec's norm."""
        le = self.exact.le
        if self.norm == "max":
            return all(le(sympy.Abs(c), bound) for c in u)
        if self.norm == "sum":
            return le(sum(sympy.Abs(c) for c in u), bound)
        v = sympy.Matrix(u)
        m = sympy.eye(len(u)) if self.norm == "euclidean" else self.norm
        return le(0, bound) and le((v.T * m * v)[0, 0], sympy.expand(bound**2))

    def norm_of_difference_exceeds(self, a, b, bound) -> bool:
        return not self.within(tuple(x - y for x, y in zip(a, b)), bound)

    def in_domain(self, point, strict: bool = False) -> bool:
        sign = self.exact.sign
        return all(sign(self.at(d, point)) > (0 if strict else -1) for d in self.domain)

    def in_admissible(self, point) -> bool:
        return all(self.exact.sign(self.at(g, point)) >= 0 for g, _ in self.admissible)

    def outside(self, index: int, point) -> bool:
        """In the space, strictly outside constraint `index`."""
        return self.in_domain(point) and self.exact.sign(self.at(self.admissible[index][0], point)) < 0

    def touches_outside(self, index: int, point) -> bool:
        """Outside constraint `index`, or on its boundary where its gradient is not zero (and
        strictly inside the domain): points outside A then come arbitrarily close."""
        g = self.admissible[index][0]
        if self.outside(index, point):
            return True
        gradient = [self.at(sympy.diff(g, x), point) for x in self.coordinates]
        return (
            self.exact.sign(self.at(g, point)) == 0
            and any(self.exact.sign(d) != 0 for d in gradient)
            and self.in_domain(point, strict=True)
        )

    def effect(self, request: sympy.Rational) -> sympy.Rational:
        """When a regeneration requested `request` seconds after the reset takes effect: at its
        completion, or with next_sample at the first tick at or after it."""
        done = request + self.completion
        return sympy.ceiling(done / self.sample_period) * self.sample_period if self.next_sample else done

    def radius(self, index: int) -> sympy.Expr:
        """r_i = w_i(dt + L_reg)."""
        return self.admissible[index][1].subs(H, self.sample_period + self.latency)

    def in_reset(self, point) -> bool:
        if self.reset is not None:
            return tuple(point) == self.reset
        sign = self.exact.sign
        return all(sign(self.at(c, point)) >= 0 if rel == ">=" else sign(self.at(c, point)) == 0 for c, rel in self.reset_set)
