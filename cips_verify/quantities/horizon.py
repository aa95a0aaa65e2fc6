"""Exact first-crossing times: the arithmetic behind every horizon (Def 3.4, with the semantics of docs/theory.md).

All horizons are one question, inf{ t >= 0 : f(t) < 0 }, for a function f of one variable built
from polynomials, sqrt of the variable, max, min and abs:
  - the worst-case horizon tau*(x0): f(s) = the reset point's slack in A (-) w(s);
  - the sampled horizon tau_dt(x0): f(s) = its slack in A (-) (r + w(s)), then the next sample;
  - an explicit trajectory's exit time: f(s) = min over constraints of g_i(C(s)).
`first_crossing` answers it exactly (rationals, radicals or sympy root objects from exact root
isolation) with a rational bracket [lo, hi] of width <= 1e-12. The numbers it uses to order
roots are hints only: every bracket is then proved by the solver before anything is reported.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING

import sympy

if TYPE_CHECKING:
    from ..model.norms import Norm

PRECISION = 60  # digits used to order candidate roots (a hint; brackets are proved by z3)
ZERO = sympy.Rational(1, 10**45)
BRACKET = sympy.Rational(1, 10**13)


@dataclass(frozen=True, slots=True)
class Crossing:
    """inf{t >= 0 : f(t) < 0}: exact value and a rational bracket, or infinite."""

    exact: sympy.Expr | None  # None when infinite
    lo: sympy.Rational | None  # lo <= exact <= hi, hi - lo <= 1e-12
    hi: sympy.Rational | None

    @property
    def infinite(self) -> bool:
        return self.exact is None

    def order(self) -> sympy.Float:
        """The exit time to 60 digits, the key that orders finite crossings. An infinite crossing
        has none: asking it raises (test `infinite` first)."""
        if self.exact is None:
            raise ValueError("an infinite crossing has no time to order by")
        return self.exact.evalf(60)

    @staticmethod
    def at(value: sympy.Expr) -> "Crossing":
        lo, hi = bracket(value)
        return Crossing(value, lo, hi)


INFINITE = Crossing(None, None, None)


def bracket(value: sympy.Expr) -> tuple[sympy.Rational, sympy.Rational]:
    """Decimal rationals lo <= value <= hi, hi - lo = 1e-13, readable in reports.

    The floor is taken from a 60-digit approximation and then checked exactly where sympy can
    (rationals always); either way the bracket is proved by the solver before it is reported.
    """
    approx = value if isinstance(value, sympy.Rational) else sympy.Float(value.evalf(PRECISION), PRECISION)
    lo = sympy.Rational(math.floor(approx * 10**13), 10**13)
    return lo, lo + BRACKET


def first_crossing(f: sympy.Expr, var: sympy.Symbol) -> Crossing | None:
    """inf{t >= 0 : f(t) < 0} exactly, or None when f is outside the supported class."""
    line = _rational_line(f, var)
    return _line_crossing(*line) if line is not None else general_crossing(f, var)


def general_crossing(f: sympy.Expr, var: sympy.Symbol) -> Crossing | None:
    """`first_crossing` by exact root isolation, for every f of the class (lines included)."""
    u = sympy.Symbol("u", nonnegative=True)
    power = _root_degree(f, var)
    g = sympy.expand(f.subs(var, u**power))
    radicands = _radicands(g, u)
    if (
        len(radicands) > 1
        or not all(_nonnegative(q, u) for q in radicands)
        or any(
            isinstance(p, sympy.Pow) and not isinstance(p.exp, sympy.Integer) and p.base.has(u) and p.exp.q != 2
            for p in sympy.preorder_traversal(g)
        )
    ):
        return None
    folded = sympy.piecewise_fold(g.rewrite(sympy.Piecewise))
    pieces = folded.args if isinstance(folded, sympy.Piecewise) else ((folded, sympy.true),)
    candidates: list[sympy.Expr] = [sympy.Integer(0)]
    for expr, cond in pieces:
        found = _roots(expr, u)
        if found is None:
            return None
        candidates.extend(found)
        for rel in _relations(cond):
            found = _roots(rel.lhs - rel.rhs, u)
            if found is None:
                return None
            candidates.extend(found)
    points = _sorted_unique(candidates)
    if _sign(g, sympy.Integer(0)) < 0:
        return Crossing.at(sympy.Integer(0))
    for left, right in zip(points, points[1:] + [None]):
        probe = _between(left, right)
        if _sign(g, probe) < 0:
            value = sympy.expand(left**power)
            return Crossing.at(sympy.radsimp(value) if value.has(sympy.Pow) else value)
    return INFINITE


def _root_degree(f: sympy.Expr, var: sympy.Symbol) -> int:
    """The q with var = u^q making every root of var in f a power of u: the least common multiple
    of the denominators of var's own exponents (2 for sqrt(s), 4 for s^(1/4), 1 for none), and 2
    for a sqrt of a polynomial in var (the one radicand `_squared_away` removes). With s = u^q
    and u >= 0 the crossing is the polynomial statement's, s = u^q at its root."""
    own = [
        p.exp.q
        for p in sympy.preorder_traversal(f)
        if isinstance(p, sympy.Pow) and isinstance(p.exp, sympy.Rational) and p.base == var
    ]
    inner = [
        2
        for p in sympy.preorder_traversal(f)
        if isinstance(p, sympy.Pow) and p.exp == sympy.Rational(1, 2) and p.base.has(var) and p.base != var
    ]
    return math.lcm(1, *own, *inner[:1]) if own else (2 if inner else 1)


def _rational_line(f: sympy.Expr, var: sympy.Symbol) -> tuple[sympy.Rational, sympy.Rational] | None:
    """(c0, c1) when f = c0 + c1 var with rational c0, c1 (a halfspace's slack under a
    Lipschitz bound, every facet of a polytope); None otherwise (the general road)."""
    try:
        poly = sympy.Poly(f, var)
    except sympy.PolynomialError:
        return None
    if poly.degree() > 1 or not (poly.domain.is_QQ or poly.domain.is_ZZ):
        return None
    return poly.coeff_monomial(1), poly.coeff_monomial(var)


def _line_crossing(c0: sympy.Rational, c1: sympy.Rational) -> Crossing:
    """inf{t >= 0 : c0 + c1 t < 0}: 0 when already negative, never when it does not fall, else
    its root -c0/c1; what the general road finds for a line, without root isolation (linear cost:
    one per constraint and horizon)."""
    if c0 < 0 or (c0 == 0 and c1 < 0):
        return Crossing.at(sympy.Integer(0))
    if c1 >= 0:
        return INFINITE
    return Crossing.at(-c0 / c1)


def _relations(cond: sympy.Basic) -> list[sympy.core.relational.Relational]:
    if isinstance(cond, sympy.core.relational.Relational):
        return [cond]
    if isinstance(cond, (sympy.And, sympy.Or, sympy.Not)):
        return [r for a in cond.args for r in _relations(a)]
    return []


def _radicands(g: sympy.Expr, u: sympy.Symbol) -> set[sympy.Expr]:
    """The Q(u) of every sqrt(Q(u)) (and Q**(k/2)) in g."""
    return {
        p.base
        for p in sympy.preorder_traversal(g)
        if isinstance(p, sympy.Pow) and isinstance(p.exp, sympy.Rational) and p.exp.q == 2 and p.base.has(u)
    }


def _nonnegative(q: sympy.Expr, u: sympy.Symbol) -> bool:
    """Q(u) >= 0 for every u >= 0, by its coefficients (as in sqrt(L^2 h^2 + sigma^2 h)); a
    radicand that may be negative (sqrt(s - 1)) is outside the class."""
    try:
        poly = sympy.Poly(sympy.expand(q), u)
    except sympy.PolynomialError:
        return False
    return all(c.is_number and exact_sign(c) >= 0 for c in poly.coeffs())


def _squared_away(expr: sympy.Expr, u: sympy.Symbol) -> sympy.Expr:
    """For expr = A(u) + B(u) sqrt(Q(u)) (one radicand, as a modulus sqrt(a h^2 + b h) gives),
    A^2 - B^2 Q: a polynomial whose roots include every root of expr (candidates only; the
    caller decides each interval by the sign of expr itself)."""
    (q,) = _radicands(expr, u)
    t = sympy.Dummy("t")
    poly = sympy.Poly(
        expr.replace(
            lambda e: isinstance(e, sympy.Pow) and e.base == q and isinstance(e.exp, sympy.Rational) and e.exp.q == 2,
            lambda e: t ** (2 * e.exp),
        ),
        t,
    )
    a = sympy.Add(*[c * q ** (k // 2) for (k,), c in poly.terms() if k % 2 == 0])
    b = sympy.Add(*[c * q ** (k // 2) for (k,), c in poly.terms() if k % 2 == 1])
    return sympy.expand(a**2 - b**2 * q)


def _roots(expr: sympy.Expr, u: sympy.Symbol) -> list[sympy.Expr] | None:
    """Non-negative real roots of a polynomial in u, exactly; None if not a polynomial.

    One radicand sqrt(Q(u)) is squared away first (`_squared_away`); coefficients in an
    algebraic extension (an irrational erosion radius) go through the field norm, a rational
    polynomial whose real roots include the original's."""
    expr = sympy.expand(expr)
    if not expr.has(u):
        return []
    if _radicands(expr, u):
        expr = _squared_away(expr, u)
    try:
        poly = sympy.Poly(expr, u)
    except sympy.PolynomialError:
        return None
    if not all(c.is_number for c in poly.all_coeffs()):
        return None
    if poly.domain.is_QQ or poly.domain.is_ZZ:
        found = poly.real_roots()
    elif poly.degree() <= 2:
        found = _low_degree_roots(poly)
    else:
        try:
            algebraic = sympy.Poly(expr, u, extension=True)
        except (sympy.PolynomialError, NotImplementedError):  # no exact roots: the caller reports unknown
            return None
        if not algebraic.domain.is_AlgebraicField:
            return None
        found = list(dict.fromkeys(algebraic.norm().real_roots()))
    return [r for r in found if r.evalf(PRECISION) >= -ZERO]


def _low_degree_roots(poly: sympy.Poly) -> list[sympy.Expr]:
    """The real roots of a linear or quadratic polynomial with algebraic coefficients, by the
    formula. sympy.roots gives the same numbers but simplifies each, and the first simplify
    imports sympy.physics (0.37 s of every check with an irrational radius; for speed)."""
    if poly.degree() == 1:
        return [sympy.radsimp(-poly.nth(0) / poly.nth(1))]
    a, b, c = poly.all_coeffs()
    discriminant = sympy.expand(b**2 - 4 * a * c)
    sign = exact_sign(discriminant)
    if sign < 0:
        return []
    if sign == 0:
        return [sympy.radsimp(-b / (2 * a))]
    root = sympy.sqrt(discriminant)
    return [sympy.radsimp((-b - root) / (2 * a)), sympy.radsimp((-b + root) / (2 * a))]


def _sorted_unique(values: list[sympy.Expr]) -> list[sympy.Expr]:
    keyed = sorted(((v.evalf(PRECISION), v) for v in values), key=lambda p: p[0])
    out: list[tuple[sympy.Float, sympy.Expr]] = []
    for num, v in keyed:
        if num < -ZERO:
            continue
        if out and abs(num - out[-1][0]) < ZERO and not (v.is_Rational and out[-1][1].is_Rational and v != out[-1][1]):
            continue
        out.append((num, v))
    return [v for _, v in out]


def _between(left: sympy.Expr, right: sympy.Expr | None) -> sympy.Rational:
    if left.is_Rational and (right is None or right.is_Rational):  # exact: roots may be closer than 1e-60
        return left + 1 if right is None else (left + right) / 2
    a = left.evalf(PRECISION)
    if right is None:
        return sympy.Rational(str(sympy.Float(a, PRECISION))) + 1
    b = right.evalf(PRECISION)
    return sympy.Rational(str(sympy.Float((a + b) / 2, PRECISION)))


def _sign(g: sympy.Expr, at: sympy.Rational) -> int:
    value = g.subs(next(iter(g.free_symbols)), at) if g.free_symbols else g
    if value.is_Rational:  # exact: a tiny non-zero value is not zero
        return int(value.p > 0) - int(value.p < 0)
    num = sympy.N(value, PRECISION)
    if abs(num) < ZERO:
        return 0
    return 1 if num > 0 else -1


# -- distances to polyhedra: horizons inside a domain -------------------------------------------

Row = tuple[tuple[sympy.Expr, ...], sympy.Expr]  # normal . y + offset >= 0


class InexactDistance(Exception):
    """A distance this module cannot compute exactly; the message says why."""


def exact_sign(value: sympy.Expr) -> int:
    """The sign of a closed-form number: exact for rationals, from 60 digits otherwise (a value
    within 1e-45 of 0 counts as 0, which every caller treats as the conservative case)."""
    value = sympy.nsimplify(value) if isinstance(value, sympy.Float) else value
    if value.is_Rational:
        return int(value.p > 0) - int(value.p < 0)
    num = sympy.N(value, PRECISION)
    if not num.is_real:
        raise InexactDistance(f"{value} is not a real number")
    if abs(num) < ZERO:
        return 0
    return 1 if num > 0 else -1


def polyhedron_distance(norm: Norm, x0: tuple[sympy.Expr, ...], rows: list[Row]) -> sympy.Expr:
    """min |y - x0| over the polyhedron {y : normal . y + offset >= 0 for every row}, exactly;
    `sympy.oo` when the polyhedron is empty.

    A quadratic norm (x' M x) is minimised by enumerating active sets: the minimiser is the
    unique KKT point, M z = C_S' mu with mu >= 0, C_S (x0 + z) = b_S and every row feasible,
    for some set S of independent rows; then |z|^2 = mu . (b_S - C_S x0). A polyhedral norm
    (max, sum) is a linear program in (y, t): the max norm min t with -t <= y_i - x0_i <= t,
    the sum norm min sum(t_i) with -t_i <= y_i - x0_i <= t_i, solved by `linear_program`.
    """
    epigraph = norm.linear_epigraph()
    if epigraph is not None:
        return _polyhedral_distance(epigraph, x0, rows)
    from ..model.norms import Quadratic  # here: the model imports this module (through the spec's drift)

    if not isinstance(norm, Quadratic):  # not one of ours: each norm has a linear epigraph or a quadratic form
        raise InexactDistance(f"the distance to a polyhedron under the {norm.kind} norm is not computed exactly")
    return _quadratic_distance(norm.matrix, x0, rows)


def _quadratic_distance(m: sympy.ImmutableMatrix, x0: tuple[sympy.Expr, ...], rows: list[Row]) -> sympy.Expr:
    n = len(x0)
    inverse = m.inv()
    point = sympy.Matrix(x0)
    for size in range(0, min(n, len(rows)) + 1):
        for active in itertools.combinations(range(len(rows)), size):
            if not active:
                if all(exact_sign(row_value(r, x0)) >= 0 for r in rows):
                    return sympy.Integer(0)
                continue
            c = sympy.Matrix([list(rows[i][0]) for i in active])
            b = sympy.Matrix([-rows[i][1] for i in active])
            gram = c * inverse * c.T
            if gram.det() == 0:
                continue
            slack = b - c * point
            mu = gram.LUsolve(slack).applyfunc(sympy.radsimp)
            if any(exact_sign(v) < 0 for v in mu):
                continue
            y = tuple(point + inverse * c.T * mu)
            if all(exact_sign(row_value(r, y)) >= 0 for r in rows):
                return sympy.sqrtdenest(sympy.sqrt(sympy.radsimp(sympy.expand((mu.T * slack)[0, 0]))))
    return sympy.oo


def _polyhedral_distance(epigraph: tuple[int, ...], x0: tuple[sympy.Expr, ...], rows: list[Row]) -> sympy.Expr:
    """The max- or sum-norm distance as a linear program over (y, t), t the bounds on |y_i - x0_i|:
    coordinate i is bounded by t_(epigraph[i]) (`Norm.linear_epigraph`) and sum(t) is minimised."""
    n = len(x0)
    width = max(epigraph) + 1
    lifted: list[Row] = [(tuple(normal) + (0,) * width, offset) for normal, offset in rows]
    for i in range(n):
        for sign in (1, -1):  # t_j - sign * (y_i - x0_i) >= 0
            normal = [0] * (n + width)
            normal[i] = -sign
            normal[n + epigraph[i]] = 1
            lifted.append((tuple(normal), sign * x0[i]))
    status, value = linear_program((0,) * n + (1,) * width, lifted)
    return sympy.oo if status == "infeasible" else value


# -- exact linear programs: basic solutions with a primal-dual certificate -------------------------

MAX_BASES = 20000  # candidate bases enumerated before an LP is refused as too large


def _fraction(value: sympy.Expr) -> Fraction:
    value = sympy.sympify(value, strict=True)  # internal LP data (numbers we built), never a user string
    if not value.is_Rational:
        raise InexactDistance(f"{value} is irrational: exact linear programs take rational data only")
    return Fraction(int(value.p), int(value.q))


def _solve(matrix: list[list[Fraction]], rhs: list[Fraction]) -> list[Fraction] | None:
    """One solution of matrix . z = rhs (free unknowns 0) by Gauss-Jordan elimination, or None."""
    rows = [list(r) + [b] for r, b in zip(matrix, rhs)]
    width = len(matrix[0]) if matrix else 0
    pivots: list[int] = []
    for col in range(width):
        pick = next((i for i in range(len(pivots), len(rows)) if rows[i][col] != 0), None)
        if pick is None:
            continue
        top = len(pivots)
        rows[top], rows[pick] = rows[pick], rows[top]
        lead = rows[top][col]
        rows[top] = [v / lead for v in rows[top]]
        for i, other in enumerate(rows):
            if i != top and other[col] != 0:
                k = other[col]
                rows[i] = [a - k * b for a, b in zip(other, rows[top])]
        pivots.append(col)
    if any(all(v == 0 for v in r[:-1]) and r[-1] != 0 for r in rows):
        return None
    z = [Fraction(0)] * width
    for i, col in enumerate(pivots):
        z[col] = rows[i][-1]
    return z


def _row_rank(matrix: list[list[Fraction]]) -> int:
    rows = [list(r) for r in matrix]
    rank = 0
    for col in range(len(rows[0]) if rows else 0):
        pick = next((i for i in range(rank, len(rows)) if rows[i][col] != 0), None)
        if pick is None:
            continue
        rows[rank], rows[pick] = rows[pick], rows[rank]
        for i in range(rank + 1, len(rows)):
            k = rows[i][col] / rows[rank][col]
            rows[i] = [a - k * b for a, b in zip(rows[i], rows[rank])]
        rank += 1
    return rank


def linear_program(cost: tuple[sympy.Expr, ...], rows: list[Row]) -> tuple[str, sympy.Rational | None]:
    """min cost . y over {y : normal . y + offset >= 0 for every row}, exactly: ("optimal", value),
    ("unbounded", None) or ("infeasible", None); rational data only.

    Every basis (rank(A) independent rows S) gives a primal candidate (A_S y = -offset_S) and a
    dual one (A_S' lambda = cost, lambda >= 0 being the dual's feasibility). A non-empty
    polyhedron holds every point of one of its minimal faces, so no feasible primal candidate
    means infeasible; a pointed dual has a basic feasible solution when it has any, so none means
    unbounded. An optimum is reported only with its certificate: a feasible y and a feasible
    lambda of equal value (weak duality makes both optimal), checked exactly; a mismatch, which
    would be a bug here, raises instead of returning a number. Replaces sympy's `lpmin`, which
    (sympy 1.14) answers some of these small LPs wrongly (tests/quantities/test_linear_program.py).
    """
    a = [[_fraction(v) for v in normal] for normal, _ in rows]
    b = [-_fraction(offset) for _, offset in rows]
    c = [_fraction(v) for v in cost]
    n = len(c)
    if not rows:
        return ("optimal", sympy.Integer(0)) if all(v == 0 for v in c) else ("unbounded", None)
    k = _row_rank(a)
    if math.comb(len(rows), k) > MAX_BASES:
        raise InexactDistance(f"a linear program with {len(rows)} rows in {n} unknowns is too large to solve exactly here")
    best: Fraction | None = None
    dual: Fraction | None = None
    for basis in itertools.combinations(range(len(rows)), k):
        sub = [a[i] for i in basis]
        if k and _row_rank(sub) < k:
            continue
        y = _solve(sub, [b[i] for i in basis]) if k else [Fraction(0)] * n
        if y is not None and all(sum(p * q for p, q in zip(row, y)) >= rhs for row, rhs in zip(a, b)):
            value = sum((p * q for p, q in zip(c, y)), Fraction(0))
            best = value if best is None else min(best, value)
        transposed = [[sub[j][i] for j in range(k)] for i in range(n)]
        lam = _solve(transposed, c) if k else ([] if all(v == 0 for v in c) else None)
        if lam is not None and all(v >= 0 for v in lam):
            value = sum((v * b[i] for v, i in zip(lam, basis)), Fraction(0))
            dual = value if dual is None else max(dual, value)
    if best is None:
        return "infeasible", None
    if dual is None:
        return "unbounded", None
    if best != dual:
        raise InexactDistance(f"the linear program's primal value {best} and dual value {dual} differ (a bug here)")
    return "optimal", sympy.Rational(best.numerator, best.denominator)


def row_value(row: Row, point: tuple[sympy.Expr, ...]) -> sympy.Expr:
    normal, offset = row
    return sympy.expand(sum(a * p for a, p in zip(normal, point)) + offset)


def meets_open(rows: list[Row], strict: Row) -> bool:
    """Whether {rows} n {strict < 0} is non-empty; then the closure of that set is
    {rows} n {strict <= 0} (a convex set meeting an open halfspace), so distances to the closed
    set are distances to the open one."""
    normal, offset = strict
    status, low = linear_program(normal, rows)
    if status != "optimal":
        return status == "unbounded"
    return exact_sign(low + offset) < 0


def vertices(rows: list[Row], n: int) -> list[tuple[sympy.Rational, ...]]:
    """The vertices of the bounded polytope {rows}: every feasible solution of n independent
    active rows, exactly (the finitely many candidates a convex maximum is among)."""
    if math.comb(len(rows), n) > MAX_BASES:
        raise InexactDistance(f"a reset set of {len(rows)} constraints in {n} unknowns has too many candidate vertices")
    found: list[tuple[sympy.Rational, ...]] = []
    for active in itertools.combinations(rows, n):
        a = sympy.Matrix([list(normal) for normal, _ in active])
        if a.det() == 0:
            continue
        point = tuple(a.LUsolve(sympy.Matrix([-offset for _, offset in active])))
        if all(sum(c * p for c, p in zip(normal, point)) + offset >= 0 for normal, offset in rows) and point not in found:
            found.append(point)
    return found


# -- distances to a ball's boundary inside a polyhedron: curved constraints inside a domain ----------


def sphere_distance(
    norm: Norm, x0: tuple[sympy.Expr, ...], centre: tuple[sympy.Expr, ...], radius: sympy.Expr, rows: list[Row], leaving: bool
) -> sympy.Expr:
    """The distance from x0 to the points of the polyhedron D = {rows} where the quadratic norm's
    ball B(c, R) is left (`leaving`: the closure of D n {|y - c| > R}) or entered (the closure of
    D n {|y - c| < R}), exactly; `sympy.oo` when there are none. x0 is in D, strictly inside
    the ball when leaving and strictly outside when entering.

    The nearest point y* is on the sphere (nearer points of D are all on x0's side of it). It
    lies on the sphere within F = {the rows active at y*}, a sphere of centre c_F (c projected
    on F) and radius R_F^2 = R^2 - |c - c_F|^2, and it is stationary there for |y - x0|: on the
    line from c_F through x0_F (x0 projected), at c_F +- R_F (x0_F - c_F)/|x0_F - c_F|, or
    anywhere when x0_F = c_F (every point then at sqrt(|x0 - x0_F|^2 + R_F^2)), or c_F itself
    when R_F = 0. So the answer is the least distance among those candidates that are points of
    the set, enumerated over the independent subsets of rows (`_sphere_candidates`).

    Leaving, a candidate on the sphere is a limit of points of D outside the ball unless D's
    cone at it is pointed and inside the ball's open tangent halfspace; a pointed cone is a
    vertex of D (rational), decided by a linear program (`_leaves_at`). Entering, the set is
    D n B(c, R) whenever D meets the open ball (convex sets), and empty otherwise.
    """
    from ..model.norms import Quadratic  # here: the model imports this module (through the spec's drift)

    if not isinstance(norm, Quadratic):  # its callers ask only for a ball of a quadratic norm (`norm_ball`)
        raise InexactDistance(f"the distance to a ball's boundary under the {norm.kind} norm is not computed exactly")
    m = norm.matrix
    if not leaving and exact_sign(sympy.expand(polyhedron_distance(norm, centre, rows) - radius)) >= 0:
        return sympy.oo
    best = sympy.oo
    for point, value in _sphere_candidates(m, x0, centre, radius, rows, leaving):
        if point is not None and not _feasible(rows, point):
            continue
        if point is not None and leaving and not _leaves_at(m, centre, rows, point):
            continue
        if best == sympy.oo or exact_sign(sympy.expand(value - best)) < 0:
            best = value
    return best


def _sphere_candidates(m: sympy.ImmutableMatrix, x0, centre, radius, rows: list[Row], leaving: bool):
    """(point, distance) for each stationary point of |y - x0| on the sphere within each face F
    of independent rows; (None, distance) for a whole sphere of equal distance that is known
    to hold a point of the set (`_sphere_meets`)."""
    n = len(x0)
    inverse = m.inv()
    for size in range(min(n, len(rows)) + 1):
        for active in itertools.combinations(range(len(rows)), size):
            c = sympy.Matrix([list(rows[i][0]) for i in active]) if active else sympy.zeros(0, n)
            b = sympy.Matrix([-rows[i][1] for i in active]) if active else sympy.zeros(0, 1)
            if active and (c * inverse * c.T).det() == 0:
                continue
            c_f, x_f = (_project(inverse, c, b, sympy.Matrix(p)) for p in (centre, x0))
            r2 = sympy.radsimp(sympy.expand(radius**2 - _square(m, sympy.Matrix(centre) - c_f)))
            sign = exact_sign(r2)
            if sign < 0:
                continue
            height = _square(m, sympy.Matrix(x0) - x_f)
            if sign == 0 or size == n:
                if sign == 0:
                    yield tuple(c_f), sympy.sqrt(_square(m, c_f - sympy.Matrix(x0)))
                continue
            directions = _line_directions(m, c, x_f - c_f, n)
            if directions is None:  # a sphere of dimension >= 1 in F, every point as far
                if _sphere_meets(m, c, b, rows, c_f, r2, leaving):
                    yield None, sympy.sqrt(sympy.expand(height + r2))
                continue
            r_f = sympy.sqrt(r2)
            for unit in directions:
                y = (c_f + r_f * unit).applyfunc(sympy.radsimp)
                yield tuple(y), sympy.sqrt(sympy.radsimp(sympy.expand(_square(m, y - sympy.Matrix(x0)))))


def _line_directions(m, c, towards, n):
    """The two unit directions of the stationary points on a sphere in F: towards x0_F when it
    is off the centre; else, for a line F, its two unit directions; None for a larger F with
    x0_F at the centre (every point of that sphere is as far)."""
    apart = _square(m, towards)
    if exact_sign(apart) != 0:
        unit = towards / sympy.sqrt(apart)
        return [unit, -unit]
    if c.shape[0] != n - 1:
        return None
    along = c.nullspace()[0] if c.shape[0] else sympy.Matrix([1])
    unit = along / sympy.sqrt(_square(m, along))
    return [unit, -unit]


def _sphere_meets(m, c, b, rows: list[Row], c_f, r2, leaving: bool) -> bool:
    """Whether the sphere |y - c_F| = R_F within F holds a point of the set: D n F (convex, so
    connected) has a point within R_F of c_F and one beyond it. Leaving, a point strictly beyond
    makes the last sphere point on the segment to it a limit of points outside the ball; D n F
    only touching the sphere from inside is not decided here."""
    flat = [
        *rows,
        *[(tuple(c.row(i)), -b[i]) for i in range(c.shape[0])],
        *[(tuple(-v for v in c.row(i)), b[i]) for i in range(c.shape[0])],
    ]
    near = _quadratic_distance(m, tuple(c_f), flat)
    if near == sympy.oo or exact_sign(sympy.expand(near**2 - r2)) > 0:
        return False
    n = c_f.shape[0]
    unbounded = any(
        linear_program(tuple(s * int(i == j) for j in range(n)), flat)[0] == "unbounded" for i in range(n) for s in (1, -1)
    )
    if unbounded:
        return True
    far = max((sympy.expand(_square(m, sympy.Matrix(v) - c_f)) for v in vertices(flat, n)), key=lambda v: v.evalf(PRECISION))
    sign = exact_sign(sympy.expand(far - r2))
    if leaving and sign == 0:
        raise InexactDistance("the domain only touches the constraint's sphere from inside along a face")
    return sign >= 0


def _leaves_at(m, centre, rows: list[Row], point) -> bool:
    """Whether points of D outside the ball come arbitrarily close to `point` on its sphere: yes
    when the rows active there do not span R^n (a line of D through it, one side outside);
    at a vertex of D, yes iff D's cone there has a direction v != 0 with (point - c)' M v >= 0
    (a linear program in v over the active rows, normalised by their sum)."""
    n = len(point)
    active = [r for r in rows if _strict_sign(row_value(r, point)) == 0]
    if not active or sympy.Matrix([list(r[0]) for r in active]).rank() < n:
        return True
    vertex = sympy.Matrix([list(r[0]) for r in active]).solve_least_squares(sympy.Matrix([-r[1] for r in active]))
    if not all(v.is_Rational for v in vertex):
        raise InexactDistance(f"a vertex of the domain on the constraint's sphere, {tuple(point)}, is not rational")
    gradient = tuple(m * (vertex - sympy.Matrix(centre)))
    cone: list[Row] = [(r[0], 0) for r in active]
    cone.append((gradient, 0))
    cone.append((tuple(sum(r[0][j] for r in active) for j in range(n)), -1))
    return linear_program((0,) * n, cone)[0] != "infeasible"


def _feasible(rows: list[Row], point) -> bool:
    return all(_strict_sign(row_value(r, point)) >= 0 for r in rows)


def _strict_sign(value: sympy.Expr) -> int:
    """`exact_sign`, with a value that 60 digits cannot tell from 0 proved to be 0 (its minimal
    polynomial is x) or refused: a membership decided by rounding could make a distance wrong."""
    sign = exact_sign(value)
    if sign != 0 or value.is_Rational:
        return sign
    if sympy.minimal_polynomial(value, sympy.Dummy("t")).is_Symbol:
        return 0
    raise InexactDistance(f"the sign of {value} is not decided exactly")


def _project(inverse, c, b, p):
    """p projected M-orthogonally onto F = {y : C y = b} (p itself when F is the space)."""
    if c.shape[0] == 0:
        return p
    mu = (c * inverse * c.T).LUsolve(b - c * p)
    return (p + inverse * c.T * mu).applyfunc(sympy.radsimp)


def _square(m, z) -> sympy.Expr:
    return sympy.radsimp(sympy.expand((z.T * m * z)[0, 0]))
