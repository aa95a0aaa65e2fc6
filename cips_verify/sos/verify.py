"""The exact checker of erosion certificates: rational polynomial arithmetic, nothing else.

`verify(certificate)` decides, without any solver or floating point, that the certificate's
identity holds coefficient by coefficient and that every Gram block is positive semidefinite.
Then its claim is a theorem: for x in the region and |u| <= r, the identity evaluates g(x + u)
as a sum of products of nonnegative factors (a numeric SOS solution is only
a candidate until this check accepts it).

The premises are rebuilt here from the claim (the region's polynomials, and the displacement
ball of the norm), so a certificate cannot smuggle in a premise of its own. For the sum norm
the checker uses the euclidean ball, which contains the sum-norm ball of the same radius:
the claim proved is then stronger than needed.

Trusted and small on purpose: it imports only `fractions`, `hashlib` and the format module,
never the code that produced the certificate: a checker that trusted it would inherit its bugs.

One certificate is checked once: the tau* bracket's certificate is checked where it is found
and again by every horizon obligation that rests on it (continuous, trigger, sampled), each an
exact identity over thousands of rational coefficients. The verdict is a function of the
certificate's canonical bytes (`Certificate.to_json`, which `from_json` inverts), so it is kept
under their SHA-256 digest and answered again without a second check; the memory holds the
last MEMORY digests of the process (a few of them per spec), never a certificate.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from fractions import Fraction
from math import lcm

from .certificate import Block, Certificate, ErosionClaim, Monomial

Poly = dict[Monomial, Fraction]
MEMORY = 4096  # verdicts kept, least recently used dropped first
_verdicts: OrderedDict[bytes, str | None] = OrderedDict()


def verify(certificate: Certificate) -> bool:
    """True only when the certificate proves its claim exactly."""
    return failure(certificate) is None


def failure(certificate: Certificate) -> str | None:
    """Why the certificate does not prove its claim, or None when it does (checked once per
    canonical form: `check` decides, the digest only remembers its answer)."""
    key = _digest(certificate)
    if key is not None and key in _verdicts:
        _verdicts.move_to_end(key)
        return _verdicts[key]
    why = check(certificate)
    if key is not None:
        _verdicts[key] = why
        while len(_verdicts) > MEMORY:
            _verdicts.popitem(last=False)
    return why


def _digest(certificate: Certificate) -> bytes | None:
    """SHA-256 of the canonical bytes; None when the certificate has no canonical form (a
    number that is not rational): then it is checked every time."""
    try:
        text = certificate.to_json()
    except (AttributeError, TypeError, ValueError):
        return None
    return hashlib.sha256(text.encode()).digest()


def check(certificate: Certificate) -> str | None:
    """The exact check itself, without the memory of verdicts."""
    c, claim = certificate, certificate.claim
    n = len(claim.coordinates)
    shape = _shape_error(c, n)
    if shape:
        return shape
    premises = [_substitute(dict(t), _x_map(c, n)) for t in claim.region] + _displacement(c, n)
    lhs = _scaled(_substitute(dict(claim.constraint), _sum_map(c, n)), c.scale)
    rhs: Poly = {}
    for index, m in enumerate(c.multipliers):
        if any(not 0 <= p < len(premises) for p in m.premises):
            return f"multiplier {index} names a premise that does not exist"
        factor: Poly = {(0,) * (2 * n): Fraction(1)}
        for p in m.premises:
            factor = _mul(factor, premises[p])
        _add_into(rhs, _mul(factor, _gram_poly(m.blocks)))
    _add_into(rhs, _gram_poly(c.sigma))
    for mono, coeff in lhs.items():
        rhs[mono] = rhs.get(mono, Fraction(0)) - coeff
    residual = {m: v for m, v in rhs.items() if v != 0}
    if residual:
        mono = min(residual)
        return f"the identity fails: {len(residual)} coefficients differ (e.g. monomial {mono} by {residual[mono]})"
    blocks = [b for m in c.multipliers for b in m.blocks] + list(c.sigma)
    for i, b in enumerate(blocks):
        if not is_psd(b.gram):
            return f"Gram block {i} (size {len(b.basis)}) is not positive semidefinite"
    return None


def _shape_error(c: Certificate, n: int) -> str | None:
    if len(c.center) != n or len(c.halfwidth) != n:
        return "the scaling does not match the number of coordinates"
    if any(h == 0 for h in c.halfwidth) or c.displacement == 0:
        return "a zero scale factor: the change of variables must be invertible"
    if c.scale <= 0:
        return "the scale of the constraint must be positive"
    if c.claim.radius < 0:
        return "a negative radius"
    for term in (*c.claim.constraint, *(t for r in c.claim.region for t in r)):
        if len(term[0]) != n:
            return "a polynomial of the claim has the wrong number of variables"
    if c.claim.norm == "weighted" and (c.claim.weights is None or len(c.claim.weights) != n):
        return "the weighted norm needs an n x n weight matrix"
    if c.claim.norm not in ("euclidean", "weighted", "max", "sum"):
        return f"unknown norm {c.claim.norm!r}"
    for b in [b for m in c.multipliers for b in m.blocks] + list(c.sigma):
        size = len(b.basis)
        if len(b.gram) != size or any(len(row) != size for row in b.gram):
            return "a Gram block does not match its basis"
        if any(b.gram[i][j] != b.gram[j][i] for i in range(size) for j in range(i)):
            return "a Gram block is not symmetric"
        if any(len(m) != 2 * n for m in b.basis):
            return "a basis monomial has the wrong number of variables"
    return None


def _x_map(c: Certificate, n: int) -> list[Poly]:
    """x_i = center_i + halfwidth_i * y_i over the 2n scaled variables (y, w)."""
    return [_linear(2 * n, c.center[i], {i: c.halfwidth[i]}) for i in range(n)]


def _sum_map(c: Certificate, n: int) -> list[Poly]:
    """x_i + u_i = center_i + halfwidth_i * y_i + displacement * w_i."""
    return [_linear(2 * n, c.center[i], {i: c.halfwidth[i], n + i: c.displacement}) for i in range(n)]


def _displacement(c: Certificate, n: int) -> list[Poly]:
    """The closed ball |u| <= r as polynomial premises in w (u = displacement * w)."""
    claim: ErosionClaim = c.claim
    r, s = claim.radius, c.displacement
    zero = (0,) * (2 * n)

    def w_power(i: int, j: int, coeff: Fraction) -> tuple[Monomial, Fraction]:
        e = [0] * (2 * n)
        e[n + i] += 1
        e[n + j] += 1
        return tuple(e), coeff

    if claim.norm == "max":  # r - u_i >= 0 and r + u_i >= 0
        out = []
        for i in range(n):
            for sign in (-1, 1):
                out.append(_linear(2 * n, r, {n + i: sign * s}))
        return out
    weights = (
        claim.weights if claim.norm == "weighted" else tuple(tuple(Fraction(int(i == j)) for j in range(n)) for i in range(n))
    )
    if weights is None:  # `_shape_error` refuses a weighted claim without its matrix before this
        raise ValueError("a weighted claim without its weight matrix")
    ball: Poly = {zero: r * r}
    for i in range(n):
        for j in range(n):
            if weights[i][j] != 0:
                mono, coeff = w_power(i, j, -weights[i][j] * s * s)
                ball[mono] = ball.get(mono, Fraction(0)) + coeff
    return [ball]


def _linear(nvars: int, constant: Fraction, coeffs: dict[int, Fraction]) -> Poly:
    out: Poly = {(0,) * nvars: Fraction(constant)} if constant != 0 else {}
    for i, a in coeffs.items():
        if a != 0:
            e = [0] * nvars
            e[i] = 1
            out[tuple(e)] = Fraction(a)
    return out


def _mul(a: Poly, b: Poly) -> Poly:
    out: Poly = {}
    for ma, ca in a.items():
        for mb, cb in b.items():
            m = tuple(x + y for x, y in zip(ma, mb))
            out[m] = out.get(m, Fraction(0)) + ca * cb
    return out


def _add_into(acc: Poly, p: Poly) -> None:
    for m, c in p.items():
        acc[m] = acc.get(m, Fraction(0)) + c


def _scaled(p: Poly, k: Fraction) -> Poly:
    return {m: c * k for m, c in p.items()}


def _substitute(p: Poly, images: list[Poly]) -> Poly:
    """p(images[0], ..., images[n-1]) with powers of each image computed once."""
    if not p:
        return {}
    nvars = len(next(iter(images[0]))) if images[0] else 0
    one: Poly = {(0,) * nvars: Fraction(1)}
    powers: list[list[Poly]] = [[one] for _ in images]
    out: Poly = {}
    for mono, coeff in p.items():
        term = {k: v * coeff for k, v in one.items()}
        for i, e in enumerate(mono):
            while len(powers[i]) <= e:
                powers[i].append(_mul(powers[i][-1], images[i]))
            if e:
                term = _mul(term, powers[i][e])
        _add_into(out, term)
    return out


def _gram_poly(blocks: tuple[Block, ...]) -> Poly:
    out: Poly = {}
    for b in blocks:
        for i, mi in enumerate(b.basis):
            for j, mj in enumerate(b.basis):
                v = b.gram[i][j]
                if v != 0:
                    m = tuple(x + y for x, y in zip(mi, mj))
                    out[m] = out.get(m, Fraction(0)) + v
    return out


def is_psd(matrix) -> bool:
    """Exact positive semidefiniteness of a symmetric rational matrix.

    The matrix is scaled to integers (a positive factor keeps the signs) and reduced by
    fraction-free symmetric elimination (Bareiss): each pivot is a ratio of leading minors of
    positive pivots, so a negative pivot refutes; a zero pivot is allowed only with a zero row
    (its index then drops out, as in an LDL^T of a semidefinite matrix).
    """
    n = len(matrix)
    if n == 0:
        return True
    den = lcm(*(Fraction(v).denominator for row in matrix for v in row))
    a = [[int(Fraction(v) * den) for v in row] for row in matrix]
    prev = 1
    rest = list(range(n))
    while rest:
        k, rest = rest[0], rest[1:]
        p = a[k][k]
        if p < 0:
            return False
        if p == 0:
            if any(a[k][j] for j in rest):
                return False
            continue
        row_k = a[k]
        for ii, i in enumerate(rest):
            aik = a[i][k]
            row_i = a[i]
            for j in rest[ii:]:
                value = (p * row_i[j] - aik * row_k[j]) // prev
                row_i[j] = value
                a[j][i] = value
        prev = p
    return True
