"""The kernel's own reader of a spec: YAML text -> `Spec`, exact numbers, polynomials.

Independent of `cips_verify.spec` on purpose (a second reading, STYLE principle 10): pyyaml's
BaseLoader gives every scalar as the text the user wrote, so `5.55` becomes Fraction(111, 20)
without a float ever existing; expressions are read by a small whitelisting parser of this
module (numbers, coordinate names, `+ - * /` with division by numbers, `**` with a
non-negative integer exponent, parentheses) into polynomials over the rationals. Anything
else (sqrt, max, a modulus of continuity, an equality constraint) raises
`Unsupported`: the kernel then says which statements it cannot build, never guesses.

A polynomial is {exponents: coefficient}, one exponent per coordinate; the names of the
spec are data here, never identifiers of the kernel.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

import yaml

Mono = tuple[int, ...]
Poly = dict[Mono, Fraction]


class Unsupported(ValueError):
    """A part of the spec the kernel does not read (it then builds no statement from it)."""


_TOKEN = re.compile(r"\s*(?:(\d+(?:\.\d*)?|\.\d+)|([A-Za-z_][A-Za-z_0-9]*)|(\*\*|<=|>=|==|[-+*/(),]))")


def number(text: object) -> Fraction:
    """A YAML scalar as an exact rational: '5.55' -> 111/20 (never through a float)."""
    if not isinstance(text, str) or not re.fullmatch(r"[-+]?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?", text.strip()):
        raise Unsupported(f"{text!r} is not a number")
    return Fraction(text.strip())


class Tokens:
    """The tokens of an expression (numbers, names, operators), read left to right; shared by the
    spec's expressions and the moduli (`modulus`)."""

    def __init__(self, text: str):
        self.tokens, self.at, pos = [], 0, 0
        text = text.strip()
        while pos < len(text):
            match = _TOKEN.match(text, pos)
            if match is None or match.end() == pos:
                raise Unsupported(f"cannot read {text!r} at {text[pos:]!r}")
            self.tokens.append(match.group(match.lastindex))
            pos = match.end()

    def peek(self) -> str | None:
        return self.tokens[self.at] if self.at < len(self.tokens) else None

    def take(self, wanted: str | None = None) -> str:
        token = self.peek()
        if token is None or (wanted is not None and token != wanted):
            raise Unsupported(f"expected {wanted!r}" if wanted else "the expression ends early")
        self.at += 1
        return token


class _Parser(Tokens):
    """expr := term (('+'|'-') term)*; term := unary (('*'|'/') unary)*;
    unary := '-' unary | power; power := atom ('**' integer)?; atom := number | name | '(' expr ')'."""

    def __init__(self, text: str, names: tuple[str, ...]):
        super().__init__(text)
        self.names = names

    def expr(self) -> Poly:
        out = self.term()
        while self.peek() in ("+", "-"):
            sign = Fraction(1 if self.take() == "+" else -1)
            out = plus(out, self.term(), sign)
        return out

    def term(self) -> Poly:
        out = self.unary()
        while self.peek() in ("*", "/"):
            if self.take() == "*":
                out = times(out, self.unary())
            else:
                divisor = self.unary()
                if set(divisor) - {self.zero} or not divisor:
                    raise Unsupported("division by something other than a non-zero number")
                out = {m: c / divisor[self.zero] for m, c in out.items()}
        return out

    @property
    def zero(self) -> Mono:
        return (0,) * len(self.names)

    def unary(self) -> Poly:
        if self.peek() == "-":
            self.take()
            return {m: -c for m, c in self.unary().items()}
        return self.power()

    def power(self) -> Poly:
        base = self.atom()
        if self.peek() == "**":
            self.take()
            exponent = self.take()
            if not exponent.isdigit():
                raise Unsupported(f"the exponent {exponent!r} is not a non-negative integer")
            out = {self.zero: Fraction(1)}
            for _ in range(int(exponent)):
                out = times(out, base)
            return out
        return base

    def atom(self) -> Poly:
        token = self.take()
        if token == "(":
            out = self.expr()
            self.take(")")
            return out
        if token[0].isdigit() or token[0] == ".":
            return {self.zero: Fraction(token)} if Fraction(token) else {}
        if token in self.names:
            return {tuple(int(n == token) for n in self.names): Fraction(1)}
        if token == "sqrt" and self.peek() == "(":  # sqrt of a number: an exact `surd.Surd`
            from .surd import Nested

            inner = self.atom()
            if set(inner) - {self.zero}:
                raise Unsupported("sqrt of something other than a number")
            radicand = inner.get(self.zero, Fraction(0))
            if self.names and not isinstance(radicand, Fraction):
                raise Unsupported("a nested radical in an expression of the coordinates")
            value = Nested.sqrt(radicand)  # a recorded number may be a nested radical
            return {self.zero: value} if value else {}
        raise Unsupported(f"{token!r} is not a coordinate, a number or an operator the kernel reads")


def polynomial(text: str, names: tuple[str, ...]) -> Poly:
    parser = _Parser(text, names)
    out = parser.expr()
    if parser.peek() is not None:
        raise Unsupported(f"unexpected {parser.peek()!r} in {text!r}")
    return {m: c for m, c in out.items() if c}


def constraint(text: str, names: tuple[str, ...]) -> Poly:
    """'lhs <= rhs' or 'lhs >= rhs' as g with the constraint g >= 0."""
    for op, sign in (("<=", -1), (">=", 1)):
        if text.count(op) == 1 and "==" not in text:
            lhs, rhs = text.split(op)
            return {m: c * sign for m, c in plus(polynomial(lhs, names), polynomial(rhs, names), Fraction(-1)).items() if c}
    raise Unsupported(f"{text!r} is not one closed inequality")


# -- polynomial arithmetic, shared by the whole kernel (zero coefficients are dropped) -----------


def unit(n: int, i: int) -> Mono:
    return tuple(int(j == i) for j in range(n))


def const(n: int, c: Fraction) -> Poly:
    return {(0,) * n: Fraction(c)} if c else {}


def var(n: int, i: int, c: Fraction = Fraction(1)) -> Poly:
    return {unit(n, i): Fraction(c)}


def identity(n: int) -> tuple[tuple[Fraction, ...], ...]:
    """The euclidean norm's form (its weight matrix)."""
    return tuple(tuple(Fraction(int(i == j)) for j in range(n)) for i in range(n))


def plus(a: Poly, b: Poly, k: Fraction = Fraction(1)) -> Poly:
    out = dict(a)
    for m, c in b.items():
        out[m] = out.get(m, Fraction(0)) + k * c
    return {m: c for m, c in out.items() if c}


def total(polys) -> Poly:
    out: Poly = {}
    for p in polys:
        out = plus(out, p)
    return out


def times(a: Poly, b: Poly) -> Poly:
    out: Poly = {}
    for ma, ca in a.items():
        for mb, cb in b.items():
            m = tuple(i + j for i, j in zip(ma, mb))
            out[m] = out.get(m, Fraction(0)) + ca * cb
    return {m: c for m, c in out.items() if c}


def compose(p: Poly, images: list[Poly] | tuple[Poly, ...], n: int) -> Poly:
    """p(images): each variable of p replaced by a polynomial in n variables."""
    cache: dict[tuple[int, int], Poly] = {}

    def power(i: int, e: int) -> Poly:
        if e == 0:
            return const(n, Fraction(1))
        if (i, e) not in cache:
            cache[(i, e)] = times(power(i, e - 1), images[i])
        return cache[(i, e)]

    out: Poly = {}
    for mono, coeff in p.items():
        term = const(n, coeff)
        for i, e in enumerate(mono):
            if e:
                term = times(term, power(i, e))
        out = plus(out, term)
    return out


def multiple(p: Poly, q: Poly) -> bool:
    """p = lam q for some lam > 0 (q non-zero): the same constraint p >= 0 (or atom p > 0)."""
    p, q = {m: c for m, c in p.items() if c}, {m: c for m, c in q.items() if c}
    if not q or set(p) != set(q):
        return False
    m0 = next(iter(q))
    ratio = p[m0] / q[m0]
    return ratio > 0 and all(p[m] == ratio * q[m] for m in q)


def interval(polys, i: int, n: int, lo: Fraction | None = None,
             hi: Fraction | None = None) -> tuple[Fraction | None, Fraction | None]:
    """[lo, hi] narrowed by each p >= 0 of `polys` that is a + b v_i (b != 0) in the variable i alone
    (None: unbounded on that side)."""
    zero, u = (0,) * n, unit(n, i)
    for p in polys:
        b = p.get(u, Fraction(0))
        if b and set(p) <= {zero, u}:
            edge = -p.get(zero, Fraction(0)) / b
            if b > 0:
                lo = edge if lo is None else max(lo, edge)
            else:
                hi = edge if hi is None else min(hi, edge)
    return lo, hi


def evaluate(p: Poly, point: tuple[Fraction, ...]) -> Fraction:
    out = Fraction(0)
    for mono, coeff in p.items():
        term = coeff
        for x, e in zip(point, mono):
            term *= x ** e
        out += term
    return out


@dataclass(frozen=True, slots=True)
class Constraint:
    text: str
    g: Poly  # the constraint is g >= 0
    drift: tuple | None  # its own drift bound (ERRATA E5) as a `modulus.Form`; None: the spec's, or unread
    own: bool = False  # the entry has a drift of its own (then a None `drift` is one the kernel does not read)


@dataclass(frozen=True, slots=True)
class Spec:
    name: str
    coordinates: tuple[str, ...]
    norm: str  # euclidean | max | sum | weighted
    weights: tuple[tuple[Fraction, ...], ...] | None
    domain: tuple[Poly, ...]
    constraints: tuple[Constraint, ...]
    drift: tuple | None  # a `modulus.Form`; None: per constraint (E5) or not read by the kernel
    several_drifts: bool
    dt: Fraction
    latency: Fraction
    next_sample: bool
    reset: tuple[Fraction, ...] | None
    reset_set: tuple[Poly, ...] | None  # a reset set's constraints (each p >= 0), when the reset is not a point
    trajectory: tuple[Poly, ...] | None  # each coordinate as a polynomial in s (one variable)
    trajectory_forms: tuple[tuple, ...] | None  # or each as a `modulus.Form` in s (C(0) = 0)
    has_trajectory: bool
    claimed_region: tuple[str, ...] | None
    claimed_trigger: Fraction | None
    dynamics: object = None  # a `dynamics.Dynamics`: the drift bound is derived from it (check's drift.dynamics)


def _drift(drift: object) -> tuple | None:
    """A drift bound as a `modulus.Form` (None: a form the kernel does not read)."""
    from . import modulus

    try:
        if isinstance(drift, dict) and set(drift) == {"lipschitz"}:
            return ((number(drift["lipschitz"]), Fraction(0)),)
        if isinstance(drift, dict) and set(drift) == {"modulus"}:
            return modulus.parse(drift["modulus"])
        if isinstance(drift, dict) and set(drift) == {"combine", "sources"} and isinstance(drift["sources"], list):
            sources = [_drift(source) for source in drift["sources"]]
            return None if None in sources else modulus.combine(_word(drift["combine"]), sources)
    except Unsupported:
        return None
    return None


def _word(value: object, allowed: tuple[str, ...] | None = None) -> str:
    """A name or keyword as check reads it (spec/schema: the scalar's text, stripped): a
    quoted ' next_sample ' is next_sample to check, so it must be to the kernel too (read as
    written, it was on_completion: the kernel derived the statements of the other semantics, a
    true certificate failed and one forged with the smaller radius would have re-verified)."""
    if not isinstance(value, str):
        raise Unsupported(f"{value!r} is not a name")
    text = value.strip()
    if allowed is not None and text not in allowed:
        raise Unsupported(f"{text!r} is none of {', '.join(allowed)}")
    return text


def read(text: str) -> Spec:
    """The spec's text as the kernel reads it (raises Unsupported or ValueError on what it cannot)."""
    # BaseLoader constructs no objects (no tags, no Python types): every scalar stays a string,
    # which the kernel reads with its own exact number and expression parsers
    data = yaml.load(text, Loader=yaml.BaseLoader)
    if not isinstance(data, dict):
        raise Unsupported("the spec is not a mapping")
    space = data["space"]
    names = tuple(_word(n) for n in space["coordinates"])
    norm, weights = space.get("norm", "euclidean"), None
    norm = _word(norm) if isinstance(norm, str) else norm
    if isinstance(norm, dict) and set(norm) == {"weighted"}:
        weights = tuple(tuple(number(v) for v in row) for row in norm["weighted"])
        norm = "weighted"
    if norm not in ("euclidean", "max", "sum", "weighted"):
        raise Unsupported(f"the norm {norm!r}")
    constraints = []
    for entry in data["admissible"]:
        if isinstance(entry, dict):
            constraints.append(Constraint(entry["constraint"], constraint(entry["constraint"], names),
                                          _drift(entry.get("drift")) if "drift" in entry else None, "drift" in entry))
        else:
            constraints.append(Constraint(entry, constraint(entry, names), None))
    timing = data["timing"]
    reset = data["regeneration"]["reset"]
    trajectory, forms, has_trajectory = None, None, "trajectory" in data
    if has_trajectory:
        try:
            trajectory = tuple(polynomial(data["trajectory"][n], ("s",)) for n in names)
        except Unsupported:
            forms = _forms([data["trajectory"][n] for n in names])
    claims = data.get("claims", {}) or {}
    system = None
    if "dynamics" in data:
        from . import dynamics

        system = dynamics.read(data["dynamics"], names, tuple(c.g for c in constraints))
    return Spec(
        name=_word(data["name"]), coordinates=names, norm=norm, weights=weights,
        domain=tuple(constraint(c, names) for c in space.get("domain", []) or []),
        constraints=tuple(constraints),
        drift=_drift(data["drift"]) if "drift" in data else None,
        several_drifts=any(c.own for c in constraints) or not {"drift", "dynamics"} & set(data),
        dt=number(timing["sample_period"]), latency=number(timing["latency"]),
        next_sample=_word(timing.get("takes_effect", "on_completion"), ("on_completion", "next_sample")) == "next_sample",
        reset=tuple(number(reset[n]) for n in names) if isinstance(reset, dict) else None,
        reset_set=tuple(constraint(c, names) for c in reset) if isinstance(reset, list) else None,
        trajectory=trajectory, trajectory_forms=forms, has_trajectory=has_trajectory,
        claimed_region=tuple(claims["robust_region"]) if "robust_region" in claims else None,
        claimed_trigger=number(claims["trigger_time"]) if "trigger_time" in claims else None,
        dynamics=system,
    )


def _forms(texts: list[str]) -> tuple[tuple, ...] | None:
    from . import modulus

    try:
        return tuple(modulus.parse(t, "s") for t in texts)
    except Unsupported:
        return None
