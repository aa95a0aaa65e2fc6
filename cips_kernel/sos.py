"""The re-checker's own exact checker of erosion (SOS and identity) certificates.

A query that `check` decided by an exact certificate (`erosion.sos`, and above 2-D the identity
certificates of `erosion.soundness` and `sampling.latency_safety`) carries the certificate in
the certificate file: a claim

    for every x with region_k(x) >= 0 (all k) and every u in the closed ball |u| <= radius
    of the claim's norm:  constraint(x + u) >= 0

and its evidence, an identity in scaled variables x = center + halfwidth * y, u = displacement * w,

    scale * constraint(x + u) = sum_m prod(premises of m) * SOS_m + SOS_0,

each SOS given by exact Gram matrices over monomial bases. `failure` decides, with
`fractions.Fraction` only, that the identity holds coefficient by coefficient and that every
Gram matrix is positive semidefinite; the premises (the region's polynomials, then the
displacement ball: 2n halfspaces for the max norm, u' W u <= r^2 for the weighted norm, and the
euclidean ball for the euclidean and the sum norms: the sum-norm ball lies inside it) are
rebuilt here from the claim, never read from the certificate. The claim is then a theorem.

`cover` ties a certificate to the query it is attached to: the query must ask for a point with
g(x + u) < 0 for the claim's g and entail each premise (exactly, or by a small residual query
that z3 and cvc5 must answer unsat), so one for another constraint, region, radius or norm is
not accepted.

This deliberately duplicates `cips_verify/sos/verify.py`: it is a second, independent
implementation (its own polynomial arithmetic and its own PSD test, an exact LDL^T rather than
fraction-free Bareiss elimination), so that a bug in the code that produced or first checked a
certificate does not also pass here. It imports only the standard library and
the kernel's own polynomial arithmetic (`reader`).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from fractions import Fraction

from .poly import Mono, Poly, compose, const, evaluate, identity, interval, multiple, plus, times, total, var
from .smtlib import Term, literal

FORMAT = "cips-verify/erosion-certificate/1"
NORMS = ("euclidean", "weighted", "max", "sum")


class ExactError(ValueError):
    """The embedded certificate is not one this checker can read."""


@dataclass(frozen=True, slots=True)
class Gram:
    basis: tuple[Mono, ...]
    matrix: tuple[tuple[Fraction, ...], ...]


@dataclass(frozen=True, slots=True)
class Embedded:
    """An erosion certificate as read from the certificate file (all numbers exact)."""

    coordinates: tuple[str, ...]
    constraint: Poly
    region: tuple[Poly, ...]
    norm: str
    radius: Fraction
    weights: tuple[tuple[Fraction, ...], ...] | None
    center: tuple[Fraction, ...]
    halfwidth: tuple[Fraction, ...]
    displacement: Fraction
    scale: Fraction
    multipliers: tuple[tuple[tuple[int, ...], tuple[Gram, ...]], ...]
    sigma: tuple[Gram, ...]


# -- reading ----------------------------------------------------------------------------------


def _q(value: object) -> Fraction:
    if not isinstance(value, str | int) or isinstance(value, bool):
        raise ExactError(f"{value!r} is not an exact number (a string like '3/5')")
    try:
        return Fraction(value)
    except (ValueError, ZeroDivisionError):
        raise ExactError(f"{value!r} is not an exact number") from None


def _mono(data: object, size: int) -> Mono:
    if not isinstance(data, list) or len(data) != size or any(type(e) is not int or e < 0 for e in data):
        raise ExactError(f"{data!r} is not a monomial of {size} non-negative integer exponents")
    return tuple(data)


def _poly(data: object, size: int) -> Poly:
    if not isinstance(data, list):
        raise ExactError("a polynomial is not a list of [exponents, coefficient]")
    out: Poly = {}
    for term in data:
        if not isinstance(term, list) or len(term) != 2:
            raise ExactError(f"{term!r} is not a term [exponents, coefficient]")
        mono = _mono(term[0], size)
        out[mono] = out.get(mono, Fraction(0)) + _q(term[1])
    return {m: c for m, c in out.items() if c}


def _matrix(data: object, size: int) -> tuple[tuple[Fraction, ...], ...]:
    if not isinstance(data, list) or len(data) != size or any(not isinstance(r, list) or len(r) != size for r in data):
        raise ExactError(f"a matrix is not {size} x {size}")
    return tuple(tuple(_q(v) for v in row) for row in data)


def _grams(data: object, nvars: int) -> tuple[Gram, ...]:
    if not isinstance(data, list):
        raise ExactError("Gram blocks are not a list")
    out = []
    for block in data:
        if not isinstance(block, dict) or not isinstance(block.get("basis"), list):
            raise ExactError("a Gram block has no basis")
        basis = tuple(_mono(m, nvars) for m in block["basis"])
        out.append(Gram(basis, _matrix(block.get("gram"), len(basis))))
    return tuple(out)


def read(data: object) -> Embedded:
    """The certificate embedded in a query, validated in shape (not yet in substance)."""
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ExactError(f"not an erosion certificate of format {FORMAT!r}")
    try:
        claim = data["claim"]
        coordinates = claim["coordinates"]
        if not isinstance(coordinates, list) or not coordinates or any(not isinstance(c, str) for c in coordinates):
            raise ExactError("claim.coordinates is not a non-empty list of names")
        n = len(coordinates)
        if claim["norm"] not in NORMS:
            raise ExactError(f"unknown norm {claim['norm']!r}")
        weights = None if claim.get("weights") is None else _matrix(claim["weights"], n)
        if claim["norm"] == "weighted" and weights is None:
            raise ExactError("the weighted norm needs its weight matrix")
        multipliers = []
        for m in data["multipliers"]:
            premises = m["premises"]
            if not isinstance(premises, list) or any(type(p) is not int for p in premises):
                raise ExactError("a multiplier's premises are not a list of indices")
            multipliers.append((tuple(premises), _grams(m["blocks"], 2 * n)))
        center, halfwidth = data["center"], data["halfwidth"]
        if not isinstance(center, list) or not isinstance(halfwidth, list) or len(center) != n or len(halfwidth) != n:
            raise ExactError("the change of variables does not match the coordinates")
        return Embedded(
            coordinates=tuple(coordinates),
            constraint=_poly(claim["constraint"], n),
            region=tuple(_poly(r, n) for r in claim["region"]),
            norm=claim["norm"],
            radius=_q(claim["radius"]),
            weights=weights,
            center=tuple(_q(v) for v in center),
            halfwidth=tuple(_q(v) for v in halfwidth),
            displacement=_q(data["displacement"]),
            scale=_q(data["scale"]),
            multipliers=tuple(multipliers),
            sigma=_grams(data["sigma"], 2 * n),
        )
    except (KeyError, TypeError) as exc:
        raise ExactError(f"a part of the certificate is missing or malformed ({exc!r})") from None


def _sos(blocks: tuple[Gram, ...], nvars: int) -> Poly:
    """sum over blocks of basis' G basis."""
    out: Poly = {}
    for b in blocks:
        for i, mi in enumerate(b.basis):
            for j, mj in enumerate(b.basis):
                if b.matrix[i][j]:
                    m = tuple(p + q for p, q in zip(mi, mj))
                    out[m] = out.get(m, Fraction(0)) + b.matrix[i][j]
    return out


def psd(matrix: tuple[tuple[Fraction, ...], ...]) -> bool:
    """Exact positive semidefiniteness of a symmetric rational matrix, by LDL^T in Fractions.

    Eliminate one index at a time: a negative diagonal entry refutes; a zero diagonal entry is
    allowed only when the rest of its row is zero (the index then drops out); a positive one is
    pivoted on, leaving the Schur complement, which is PSD exactly when the matrix is.
    """
    a = [list(row) for row in matrix]
    n = len(a)
    if any(a[i][j] != a[j][i] for i in range(n) for j in range(i)):
        return False
    live = list(range(n))
    while live:
        k = live.pop(0)
        pivot = a[k][k]
        if pivot < 0:
            return False
        if pivot == 0:
            if any(a[k][j] != 0 for j in live):
                return False
            continue
        for i in live:
            factor = a[i][k] / pivot
            if factor:
                for j in live:
                    a[i][j] -= factor * a[k][j]
    return True


# -- the checks -------------------------------------------------------------------------------


def premises(c: Embedded) -> list[Poly]:
    """The claim's premises in the scaled variables (y_1..y_n, w_1..w_n), rebuilt from the claim."""
    n = len(c.coordinates)
    nv = 2 * n
    x = [plus(const(nv, c.center[i]), var(nv, i, c.halfwidth[i])) for i in range(n)]
    u = [var(nv, n + i, c.displacement) for i in range(n)]
    return [compose(r, x, nv) for r in c.region] + [p for _, p in _displacement(c, u, nv)]


def _displacement(c: Embedded, u: list[Poly], nv: int) -> list[tuple[str, Poly]]:
    """The premises on u (labelled): 2n halfspaces r -+ u_i >= 0 for the max norm, r^2 - u' W u >= 0
    for the weighted one, and the euclidean ball for the euclidean and the sum norms."""
    if c.norm == "max":
        return [
            (f"|u_{name}| <= {c.radius}", plus(const(nv, c.radius), u[i], Fraction(sign)))
            for i, name in enumerate(c.coordinates)
            for sign in (-1, 1)
        ]
    w = c.weights if c.norm == "weighted" and c.weights is not None else identity(len(u))  # `failure`: weighted has W
    ball = plus(
        const(nv, c.radius * c.radius),
        total({m: v * w[i][j] for m, v in times(u[i], u[j]).items()} for i in range(len(u)) for j in range(len(u))),
        Fraction(-1),
    )
    return [(f"|u| <= {c.radius} ({'weighted' if c.norm == 'weighted' else 'euclidean'} ball)", ball)]


_FAILURES: dict[str, str | None] = {}


def failure(c: Embedded) -> str | None:
    """Why the certificate does not prove its claim, or None when it does (exactly).

    Decided once per certificate: the kernel (a share, a ball) and recheck's evidence pass ask
    about the same embedded certificates. The key is the certificate's full exact repr, so two
    keys are equal only for equal certificates; the cache is bounded."""
    key = repr(c)
    if key not in _FAILURES:
        if len(_FAILURES) >= 512:
            _FAILURES.clear()
        _FAILURES[key] = _failure(c)
    return _FAILURES[key]


def _failure(c: Embedded) -> str | None:
    n = len(c.coordinates)
    nv = 2 * n
    if any(len(m) != n for p in (c.constraint, *c.region) for m in p):
        return "a polynomial of the claim has the wrong number of variables"
    if c.radius < 0:
        return f"the radius {c.radius} is negative"
    if c.scale <= 0:
        return f"the scale {c.scale} is not positive"
    if c.displacement == 0 or any(h == 0 for h in c.halfwidth):
        return "the change of variables is not invertible (a zero scale factor)"
    if c.norm == "weighted" and (c.weights is None or not psd(c.weights)):
        return "the weight matrix of the norm is not positive semidefinite"
    facts = premises(c)
    shifted = [plus(plus(const(nv, c.center[i]), var(nv, i, c.halfwidth[i])), var(nv, n + i, c.displacement)) for i in range(n)]
    difference = {m: v * c.scale for m, v in compose(c.constraint, shifted, nv).items()}
    for index, (used, blocks) in enumerate(c.multipliers):
        if any(not 0 <= p < len(facts) for p in used):
            return f"multiplier {index} names premise {used}, but the claim has {len(facts)} premises"
        product = const(nv, Fraction(1))
        for p in used:
            product = times(product, facts[p])
        difference = plus(difference, times(product, _sos(blocks, nv)), Fraction(-1))
    difference = plus(difference, _sos(c.sigma, nv), Fraction(-1))
    residue = sorted(m for m, v in difference.items() if v)
    if residue:
        return (
            f"the polynomial identity fails at {len(residue)} monomials (e.g. exponents {list(residue[0])}: "
            f"the two sides differ by {difference[residue[0]]})"
        )
    grams = [(f"multiplier {i} block {j}", b) for i, (_, bs) in enumerate(c.multipliers) for j, b in enumerate(bs)]
    grams += [(f"sigma block {j}", b) for j, b in enumerate(c.sigma)]
    for where, b in grams:
        if not psd(b.matrix):
            return f"the Gram matrix of {where} (size {len(b.basis)}) is not positive semidefinite"
    return None


# -- does the proved claim cover the query it is attached to? ---------------------------------
#
# The query is read as a conjunction of polynomial atoms `P > 0` / `P >= 0` over its constants
# (lets expanded; any other top-level conjunct is set aside, which only weakens the query, so
# it is sound). With x the claim's coordinates and u their `u_` displacements, the claim makes
# the query unsat when (1) one atom is g(x + u) < 0 (a positive multiple of -g(x+u) > 0) and
# (2) the query entails every premise at x and u. A premise that is an atom of the query (up to
# a positive factor) is entailed outright; any other is left to z3 and cvc5 as a small residual
# query: the query's atoms over x alone (for a region premise) or without x (for the ball),
# and the premise negated, which must be unsat.

Atom = tuple[Poly, str]  # (P, ">") or (P, ">="): P > 0, P >= 0
Env = dict[str, Poly | list[Atom]]  # a let-bound name: its polynomial, or the atoms its formula asserts


def _as_poly(term: Term, env: Env, index: dict[str, int], nv: int) -> Poly | None:
    if isinstance(term, Fraction):
        return const(nv, term) if term else {}
    if isinstance(term, str):
        if term in env:
            value = env[term]
            return value if isinstance(value, dict) else None
        return var(nv, index[term]) if term in index else None
    head, args = term[0], term[1:]
    if head == "let":
        return _as_poly(args[1], _bind(args[0], env, index, nv), index, nv)
    parts = [_as_poly(a, env, index, nv) for a in args]
    values = [v for v in parts if v is not None]
    if len(values) < len(parts) or not values:
        return None
    if head == "+":
        return total(values)
    if head == "-":
        return plus({}, values[0], Fraction(-1)) if len(values) == 1 else plus(values[0], total(values[1:]), Fraction(-1))
    if head == "*":
        out = const(nv, Fraction(1))
        for v in values:
            out = times(out, v)
        return out
    if head == "/":
        out = values[0]
        for v in values[1:]:
            if set(v) - {(0,) * nv} or not v:
                return None  # division by a non-constant or by zero: not a polynomial
            out = {m: c / v[(0,) * nv] for m, c in out.items()}
        return out
    return None


def _bind(bindings: Term, env: Env, index: dict[str, int], nv: int) -> Env:
    inner = dict(env)
    for binding in bindings if isinstance(bindings, tuple) else ():  # parallel binding
        match binding:
            case (str() as name, bound):  # anything else binds nothing: its name then reads as no polynomial
                value = _as_poly(bound, env, index, nv)
                inner[name] = value if value is not None else as_atoms(bound, env, index, nv)
    return inner


_REL = {">": (">", 1), ">=": (">=", 1), "<": (">", -1), "<=": (">=", -1)}


def as_atoms(term: Term, env: Env, index: dict[str, int], nv: int) -> list[Atom]:
    """The atoms a conjunct asserts (an unreadable conjunct asserts none we use)."""
    if isinstance(term, str):
        value = env.get(term)
        return value if isinstance(value, list) else []
    if not isinstance(term, tuple) or not term:
        return []
    head, args = term[0], term[1:]
    if head == "let":
        return as_atoms(args[1], _bind(args[0], env, index, nv), index, nv)
    if head == "and":
        return [a for arg in args for a in as_atoms(arg, env, index, nv)]
    if isinstance(head, str) and head in _REL and len(args) >= 2:
        rel, sign = _REL[head]
        read = [_as_poly(a, env, index, nv) for a in args]
        sides = [s for s in read if s is not None]
        if len(sides) < len(read) and len(args) == 2:
            small, big = args if sign < 0 else args[::-1]
            return _bounded_sum(small, big, rel, env, index, nv)
        if len(sides) < len(read):
            return []
        return [({m: c * sign for m, c in plus(a, b, Fraction(-1)).items() if c}, rel) for a, b in zip(sides, sides[1:])]
    return []


def _absolute(term: Term, env: Env, index: dict[str, int], nv: int) -> Poly | None:
    """v for the term (ite (>= v 0) v (- v)), i.e. |v| as a query writes it (the sum norm); else None."""
    if not (isinstance(term, tuple) and len(term) == 4 and term[0] == "ite"):
        return None
    test, yes, no = term[1:]
    if test == (">=", yes, Fraction(0)) and no == ("-", yes):
        return _as_poly(yes, env, index, nv)
    return None


def _bounded_sum(small: Term, big: Term, rel: str, env: Env, index: dict[str, int], nv: int) -> list[Atom]:
    """Atoms implied by small <= big (or <) where small is a sum of terms |v_i| and polynomials:
    s.v + rest <= big for every sign vector s, since s_i v_i <= |v_i|. Together they are the same
    set (|u|_1 <= r is the meet of the 2^n halfspaces s.u <= r), so the sum norm's ball is read
    exactly; any other term that is not a polynomial asserts no atom."""
    bound = _as_poly(big, env, index, nv)
    parts = small[1:] if isinstance(small, tuple) and small[:1] == ("+",) else (small,)
    absolutes = [v for v in (_absolute(t, env, index, nv) for t in parts) if v is not None]
    others = [_as_poly(t, env, index, nv) for t in parts if _absolute(t, env, index, nv) is None]
    rest = [p for p in others if p is not None]
    if bound is None or len(rest) < len(others) or not absolutes or len(absolutes) > 8:
        return []
    base = plus(bound, total(rest), Fraction(-1))
    out = []
    for signs in itertools.product((1, -1), repeat=len(absolutes)):
        atom = base
        for s, v in zip(signs, absolutes):
            atom = plus(atom, v, Fraction(-s))
        out.append(({m: c for m, c in atom.items() if c}, rel))
    return out


def _smt(p: Poly, args: list[str] | tuple[str, ...]) -> str:
    """A polynomial of the coordinates, evaluated at SMT-LIB2 terms `args`."""
    terms = []
    for mono, coeff in sorted(p.items()):
        factors = [literal(coeff)] + [a for a, e in zip(args, mono) for _ in range(e)]
        terms.append(factors[0] if len(factors) == 1 else f"(* {' '.join(factors)})")
    if not terms:
        return "0.0"
    return terms[0] if len(terms) == 1 else f"(+ {' '.join(terms)})"


@dataclass(frozen=True, slots=True)
class Cover:
    mismatch: str | None  # the certificate is for another claim (or the query cannot be read)
    residuals: tuple[tuple[str, str], ...]  # (premise, SMT-LIB2 text that must be unsat)


def holds_at(c: Embedded, point: tuple[Fraction, ...]) -> bool:
    """Is the point in the claim's region (every region polynomial >= 0 there, exactly)?"""
    return all(evaluate(r, point) >= 0 for r in c.region)


def _implied(premise: Poly, atoms: list[tuple[Poly, str]], nv: int) -> bool:
    """Does premise >= 0 follow exactly from one atom p >= 0 with p = a (rest + L), a > 0, rest the
    premise's non-constant part: premise >= const - L, and const - L >= 0 where L is a constant
    or k v^e (e = 1, 2) bounded by v's own atoms (|u|^2 <= delta^2 with 0 <= delta <= rho)."""
    zero = (0,) * nv
    constant = premise.get(zero, Fraction(0))
    rest = {m: c for m, c in premise.items() if m != zero}
    if not rest:
        return constant >= 0
    m0 = next(iter(rest))
    for p, rel in atoms:
        if rel not in (">=", ">") or not p.get(m0) or p[m0] / rest[m0] <= 0:
            continue
        a = p[m0] / rest[m0]
        if any(p.get(m) != a * c for m, c in rest.items()):
            continue
        left = {m: c / a for m, c in p.items() if m not in rest}
        if set(left) <= {zero}:
            if constant - left.get(zero, Fraction(0)) >= 0:
                return True
            continue
        if len(left) != 1:
            continue
        [(mono, k)] = left.items()
        used = [i for i in range(nv) if mono[i]]
        if len(used) != 1 or mono[used[0]] > 2:
            continue
        lo, hi = interval([p for p, _ in atoms], used[0], nv)
        e = mono[used[0]]
        if e == 1:
            top = k * hi if k > 0 and hi is not None else k * lo if k < 0 and lo is not None else None
        else:
            top = Fraction(0) if k < 0 else k * max(lo * lo, hi * hi) if lo is not None and hi is not None else None
        if top is not None and top <= constant:
            return True
    return False


def _used(p: Poly, nv: int) -> set[int]:
    return {i for m in p for i in range(nv) if m[i]}


def cover(
    c: Embedded, constants: tuple[str, ...], assertions: tuple[Term, ...], reset: tuple[Fraction, ...] | None = None
) -> Cover:
    """How the proved claim makes the query (its parsed SMT-LIB2) unsat, or why it does not.

    A query from the reset point has no coordinate constants: x is the spec's reset (`reset`, read
    by the kernel from the spec, never from the certificate), and the claim applies when the reset
    lies in its region (checked exactly), e.g. a region that pins x to it (Def 3.4 from the reset)."""
    index = {name: i for i, name in enumerate(constants)}
    nv = len(constants)
    n = len(c.coordinates)
    # a coordinate `x` is the constant c!x in every query, its displacement u_x (cips_verify.foundation.names)
    xs, us = [f"c!{name}" for name in c.coordinates], [f"u_{name}" for name in c.coordinates]
    pinned = reset is not None and len(reset) == n and not any(name in index for name in xs)
    missing = [name for name in (us if pinned else xs + us) if name not in index]
    if missing:
        return Cover(
            f"the certificate's claim is over {', '.join(xs)} (and displacements u_...), but the query "
            f"has no constant {', '.join(missing)}: it is a certificate of another claim",
            (),
        )
    if pinned and reset is not None and not holds_at(c, reset):
        return Cover(
            f"the query starts at the spec's reset {tuple(map(str, reset))}, which is outside the "
            "certificate's region: it is a certificate about another point",
            (),
        )
    atoms = [a for t in assertions for a in as_atoms(t, {}, index, nv)]
    x = [const(nv, v) for v in reset] if pinned and reset is not None else [var(nv, index[name]) for name in xs]
    u = [var(nv, index[name]) for name in us]
    target = compose(c.constraint, [plus(a, b) for a, b in zip(x, u)], nv)
    negated = {m: -v for m, v in target.items()}
    if not any(rel == ">" and multiple(p, negated) for p, rel in atoms):
        return Cover(
            "the query asks for no point with g(x + u) < 0 for the certificate's constraint g: it is a "
            "certificate of another constraint (or space)",
            (),
        )
    wanted: list[tuple[str, Poly, bool]] = (
        [] if pinned else [(f"region premise {k}", compose(r, x, nv), True) for k, r in enumerate(c.region)]
    )
    wanted += [(label, p, False) for label, p in _displacement(c, u, nv)]
    xvars = set() if pinned else {index[name] for name in xs}
    residuals = []
    for label, premise, over_x in wanted:
        premise = {m: v for m, v in premise.items() if v}
        if not premise or (set(premise) == {(0,) * nv} and premise[(0,) * nv] > 0) or any(multiple(p, premise) for p, _ in atoms):
            continue  # trivially true, or an atom of the query
        # a region premise keeps the atoms over x alone, the ball's those without x
        kept = [(p, rel) for p, rel in atoms if (_used(p, nv) <= xvars if over_x else not _used(p, nv) & xvars)]
        if _implied(premise, kept, nv):
            continue  # follows from one atom and a variable's bounds, exactly
        used = sorted(set().union(*(_used(p, nv) for p, _ in kept + [(premise, "")])))
        lines = [f"(declare-fun {constants[i]} () Real)" for i in used]
        lines += [f"(assert ({rel} {_smt(p, constants)} 0.0))" for p, rel in kept]
        lines += [f"(assert (< {_smt(premise, constants)} 0.0))", "(check-sat)"]
        residuals.append((label, "\n".join(lines) + "\n"))
    return Cover(None, tuple(residuals))
