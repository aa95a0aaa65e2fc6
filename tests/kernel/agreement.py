"""A corpus of specs whose truth is derived by hand, for holding `check` and `recheck` together.

Each `Case` is a spec text and the exact values a reader derives on paper from the semantics
(docs: the CIPS model): with a Lipschitz drift L and a regeneration that takes effect on
completion,

    r = L (dt + L_reg)                     the erosion radius (next_sample: L (dt + ceil(L_reg/dt) dt))
    tau* = d / L                           d = the distance, in the space's norm, from the reset to
                                           the complement of A (the least over a reset set)
    trigger = tau* - L_reg                 (next_sample: floor(tau*/dt) dt - L_reg)

and with a modulus sigma sqrt(h): r = sigma sqrt(dt + L_reg), tau* = (d / sigma)^2. The distance
to a halfspace a.x >= c is (a.x0 - c) / ||a||_*, the dual norm (euclidean <-> euclidean,
max <-> sum); the distance from the origin to the complement of the disk of radius R is R
(euclidean), R / sqrt(2) (max: the corner of the square reaches the circle first) and R (sum: the
vertex of the diamond). Claims are written at the sound value (proved) and 10^-9 past it
(refuted), so a tool that rounds is caught.

`tests/kernel/test_agreement.py` holds check to these truths and recheck to check's verdicts;
`benchmarks/recheck_agreement.py` prints the counts.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from dataclasses import dataclass
from fractions import Fraction as F

import sympy

EPS = F(1, 10**9)


@dataclass(frozen=True, slots=True)
class Case:
    name: str
    text: str
    verdict: str  # proved | refuted | invalid (refused, exit 3): check's verdict
    tau_star: sympy.Expr | None = None  # the exact horizon, where the family gives it
    radius: sympy.Expr | None = None  # the exact erosion radius (one drift for every constraint)


def _q(x: F | int) -> str:
    """An exact decimal or fraction as YAML text (the spec reads both exactly)."""
    x = F(x)
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def _spec(
    name: str,
    coords: list[str],
    admissible: list[str],
    drift: str,
    dt: F,
    lreg: F,
    reset: str,
    norm: str = "euclidean",
    claims: str = "",
    extra: str = "",
    takes: str = "on_completion",
) -> str:
    lines = [
        "cips: 1",
        f"name: {name}",
        f"space: {{coordinates: [{', '.join(coords)}], norm: {norm}{extra}}}",
        "admissible: [" + ", ".join(f"'{c}'" for c in admissible) + "]",
        f"drift: {drift}",
        f"timing: {{sample_period: {_q(dt)}, latency: {_q(lreg)}, takes_effect: {takes}}}",
        f"regeneration: {{reset: {reset}}}",
        "window: 100",
    ]
    if claims:
        lines.append(f"claims: {{{claims}}}")
    return "\n".join(lines) + "\n"


def _exact(x) -> sympy.Expr:
    return sympy.nsimplify(x) if not isinstance(x, F) else sympy.Rational(x.numerator, x.denominator)


def _trigger_claims(name: str, trigger: sympy.Expr, build) -> Iterator[Case]:
    """The trigger claimed at its sound value (proved) and 10^-9 past it (refuted), when rational."""
    if trigger.is_Rational and trigger > 0:
        t = F(int(trigger.p), int(trigger.q))
        yield Case(f"{name}-trigger", build(f"trigger_time: {_q(t)}"), "proved")
        yield Case(f"{name}-trigger-late", build(f"trigger_time: {_q(t + EPS)}"), "refuted")


def halfspaces_1d() -> Iterator[Case]:
    """x >= a, reset x0: d = x0 - a."""
    for a, x0, L, dt, lreg in [
        (3, 20, F(17, 2), F(3, 10), F(1, 10)),
        (0, 10, 1, F(1, 10), F(1, 10)),
        (-5, 7, 3, F(1, 4), F(1, 2)),
        (1, 2, F(1, 3), F(1, 5), F(1, 5)),
        (100, 250, 7, F(1, 2), F(3, 2)),
    ]:
        name = f"half1d-{a}-{x0}"
        r, tau = L * (dt + lreg), F(x0 - a) / L

        def build(claims: str, a=a, x0=x0, L=L, dt=dt, lreg=lreg, name=name) -> str:
            return _spec(name, ["x"], [f"x >= {a}"], f"{{lipschitz: {_q(L)}}}", dt, lreg, f"{{x: {x0}}}", claims=claims)

        yield Case(name, build(""), "proved", _exact(tau), _exact(r))
        yield from _trigger_claims(name, _exact(tau - lreg), build)
        bound = a + r
        yield Case(f"{name}-region", build(f"robust_region: ['x >= {_q(bound)}']"), "proved")
        yield Case(f"{name}-region-loose", build(f"robust_region: ['x >= {_q(bound - EPS)}']"), "refuted")


def intervals_1d() -> Iterator[Case]:
    """lo <= x <= hi: d = min(x0 - lo, hi - x0)."""
    for lo, hi, x0, L in [(15, 25, 20, 1), (0, 10, 3, 2), (-1, 1, F(1, 2), F(1, 4)), (20, 95, 80, 3)]:
        dt, lreg = F(1, 10), F(1, 10)
        name = f"interval-{lo}-{hi}-{_q(x0).replace('/', 'o')}"
        tau = min(F(x0) - lo, hi - F(x0)) / L

        def build(claims: str, lo=lo, hi=hi, x0=x0, L=L, dt=dt, lreg=lreg, name=name) -> str:
            return _spec(
                name, ["x"], [f"x >= {lo}", f"x <= {hi}"], f"{{lipschitz: {_q(L)}}}", dt, lreg, f"{{x: {_q(x0)}}}", claims=claims
            )

        yield Case(name, build(""), "proved", _exact(tau), _exact(L * (dt + lreg)))
        yield from _trigger_claims(name, _exact(tau - lreg), build)


DUAL = {
    "euclidean": lambda a: sympy.sqrt(sum(c * c for c in a)),
    "max": lambda a: sum(abs(c) for c in a),
    "sum": lambda a: max(abs(c) for c in a),
}


def halfspaces_2d() -> Iterator[Case]:
    """a.x >= c in the plane under each norm: d = (a.x0 - c) / ||a||_*."""
    for norm, (a, c) in itertools.product(DUAL, [((1, 0), -4), ((3, 4), -10), ((1, 2), -6), ((-2, 1), -3)]):
        x0 = (1, 1)
        name = f"half2d-{norm}-{a[0]}-{a[1]}".replace("--", "-m")
        tau = sympy.Rational(a[0] * x0[0] + a[1] * x0[1] - c) / DUAL[norm](a)
        text = f"{a[0]}*x + {a[1]}*y >= {c}".replace("+ -", "- ")

        def build(claims: str, text=text, norm=norm, name=name) -> str:
            return _spec(name, ["x", "y"], [text], "{lipschitz: 1}", F(1, 10), F(1, 10), "{x: 1, y: 1}", norm, claims)

        yield Case(name, build(""), "proved", tau, sympy.Rational(1, 5))
        yield from _trigger_claims(name, tau - sympy.Rational(1, 10), build)


def disks() -> Iterator[Case]:
    """x^2 + y^2 <= R^2, reset at the origin: d = R (euclidean, sum), R / sqrt(2) (max)."""
    for norm, R in itertools.product(DUAL, [2, 5]):
        name = f"disk-{norm}-{R}"
        d = R / sympy.sqrt(2) if norm == "max" else sympy.Integer(R)

        def build(claims: str, R=R, norm=norm, name=name) -> str:
            return _spec(
                name, ["x", "y"], [f"x**2 + y**2 <= {R * R}"], "{lipschitz: 1}", F(1, 10), F(1, 10), "{x: 0, y: 0}", norm, claims
            )

        yield Case(name, build(""), "proved", d, sympy.Rational(1, 5))
        yield from _trigger_claims(name, d - sympy.Rational(1, 10), build)


def boxes() -> Iterator[Case]:
    """|x| <= a, |y| <= b, reset (x0, y0): every face's normal is a unit vector of every norm,
    so d = min(a - |x0|, b - |y0|) under each."""
    for norm, (a, b, x0, y0) in itertools.product(DUAL, [(3, 2, 1, 0), (5, 5, -2, 3), (1, 4, 0, F(7, 2))]):
        name = f"box-{norm}-{a}-{b}"
        tau = _exact(min(a - abs(F(x0)), b - abs(F(y0))))

        def build(claims: str, a=a, b=b, x0=x0, y0=y0, norm=norm, name=name) -> str:
            return _spec(
                name,
                ["x", "y"],
                [f"x >= -{a}", f"x <= {a}", f"y >= -{b}", f"y <= {b}"],
                "{lipschitz: 1}",
                F(1, 10),
                F(1, 10),
                f"{{x: {_q(x0)}, y: {_q(y0)}}}",
                norm,
                claims,
            )

        yield Case(name, build(""), "proved", tau, sympy.Rational(1, 5))
        yield from _trigger_claims(name, tau - sympy.Rational(1, 10), build)


def square_roots() -> Iterator[Case]:
    """w(h) = sigma sqrt(h), x >= 0, reset x0: tau* = (x0 / sigma)^2, r = sigma sqrt(dt + L_reg)."""
    for sigma, x0, dt, lreg in [(1, 3, F(1, 10), F(3, 10)), (F(1, 2), 1, F(1, 4), F(1, 4)), (2, 10, F(1, 2), 1)]:
        name = f"sqrt-{_q(sigma).replace('/', 'o')}-{x0}"
        tau = (F(x0) / F(sigma)) ** 2

        def build(claims: str, sigma=sigma, x0=x0, dt=dt, lreg=lreg, name=name) -> str:
            return _spec(name, ["x"], ["x >= 0"], f"{{modulus: {_q(sigma)}*sqrt(h)}}", dt, lreg, f"{{x: {x0}}}", claims=claims)

        yield Case(name, build(""), "proved", _exact(tau), _exact(sigma) * sympy.sqrt(_exact(dt + lreg)))
        yield from _trigger_claims(name, _exact(tau - lreg), build)


def next_samples() -> Iterator[Case]:
    """takes_effect next_sample: r = L (dt + ceil(L_reg/dt) dt), trigger floor(tau*/dt) dt - L_reg."""
    for x0, L, dt, lreg in [(20, F(17, 2), F(3, 10), F(3, 10)), (10, 1, F(1, 3), F(1, 2)), (9, 2, F(1, 4), F(1, 10))]:
        name = f"next-{x0}-{_q(L).replace('/', 'o')}"
        tau = F(x0 - 3) / L
        trigger = math.floor(tau / dt) * dt - lreg
        r = L * (dt + math.ceil(lreg / dt) * dt)

        def build(claims: str, x0=x0, L=L, dt=dt, lreg=lreg, name=name) -> str:
            return _spec(
                name, ["x"], ["x >= 3"], f"{{lipschitz: {_q(L)}}}", dt, lreg, f"{{x: {x0}}}", claims=claims, takes="next_sample"
            )

        yield Case(name, build(""), "proved", _exact(tau), _exact(r))
        yield from _trigger_claims(name, _exact(trigger), build)


def reset_sets() -> Iterator[Case]:
    """A box reset set inside a box A (every norm): the worst reset point is the set's corner or
    face nearest a face of A, d = min over faces of the gap between the two boxes."""
    for norm, (a, s) in itertools.product(DUAL, [(5, 1), (3, F(1, 2))]):
        name = f"resetbox-{norm}-{a}-{_q(s).replace('/', 'o')}"
        tau = _exact(a - F(s))

        def build(claims: str, a=a, s=s, norm=norm, name=name) -> str:
            reset = f"['x >= -{_q(s)}', 'x <= {_q(s)}', 'y >= -{_q(s)}', 'y <= {_q(s)}']"
            return _spec(
                name,
                ["x", "y"],
                [f"x >= -{a}", f"x <= {a}", f"y >= -{a}", f"y <= {a}"],
                "{lipschitz: 1}",
                F(1, 10),
                F(1, 10),
                reset,
                norm,
                claims,
            )

        yield Case(name, build(""), "proved", tau, sympy.Rational(1, 5))
        yield from _trigger_claims(name, tau - sympy.Rational(1, 10), build)


def claimed_regions_2d() -> Iterator[Case]:
    """The disk of radius 5 eroded by r = 1/5 (euclidean) is the disk of radius 24/5: a disk claim
    of radius 4 is inside it (proved), one of radius 4.81 or of squared radius (24/5)^2 + 10^-9 is
    not (refuted); the square
    [-s, s]^2 is inside the radius-24/5 disk iff s sqrt(2) <= 24/5, i.e. s <= 3.3941...: 3.39 proved,
    3.4 refuted."""

    def build(claim: str, name: str) -> str:
        return _spec(
            name,
            ["x", "y"],
            ["x**2 + y**2 <= 25"],
            "{lipschitz: 1}",
            F(1, 10),
            F(1, 10),
            "{x: 0, y: 0}",
            claims=f"robust_region: [{claim}]",
        )

    yield Case("claim-disk-in", build("'x**2 + y**2 <= 16'", "claim-disk-in"), "proved")
    yield Case("claim-disk-out", build(f"'x**2 + y**2 <= {_q(F(481, 100) ** 2)}'", "claim-disk-out"), "refuted")
    yield Case("claim-disk-edge", build(f"'x**2 + y**2 <= {_q(F(24, 5) ** 2 + EPS)}'", "claim-disk-edge"), "refuted")
    for s, verdict in [(F(339, 100), "proved"), (F(34, 10), "refuted")]:
        box = f"'x >= -{_q(s)}', 'x <= {_q(s)}', 'y >= -{_q(s)}', 'y <= {_q(s)}'"
        yield Case(f"claim-box-{verdict}", build(box, f"claim-box-{verdict}"), verdict)


def reset_shapes() -> Iterator[Case]:
    """A reset set of every shape against the tilted face x + 2y <= 10 (every norm), L = 1,
    dt = L_reg = 1/10. The worst reset is where x + 2y is largest on the set, so d = (10 - m) /
    ||(1, 2)||_* with m that maximum: a point (1, 1) written as four faces, m = 3; the segment
    from (-1, 0) to (2, 0), m = 2; the triangle (0, 0), (2, 0), (0, 2), m = 4 at (0, 2); the disk
    x^2 + y^2 <= 1, m = sqrt(5) (Cauchy-Schwarz, at (1, 2)/sqrt(5)). ||(1, 2)||_* is sqrt(5)
    (euclidean), 3 (max: the dual is the sum), 2 (sum: the dual is the max)."""
    shapes = {
        "point": (["x >= 1", "x <= 1", "y >= 1", "y <= 1"], sympy.Integer(3)),
        "segment": (["x >= -1", "x <= 2", "y >= 0", "y <= 0"], sympy.Integer(2)),
        "triangle": (["x >= 0", "y >= 0", "x + y <= 2"], sympy.Integer(4)),
        "disk": (["x**2 + y**2 <= 1"], sympy.sqrt(5)),
    }
    for norm, (shape, (faces, m)) in itertools.product(DUAL, shapes.items()):
        name = f"resetshape-{norm}-{shape}"
        tau = (10 - m) / DUAL[norm]((1, 2))

        def build(claims: str, faces=faces, norm=norm, name=name) -> str:
            reset = "[" + ", ".join(f"'{f}'" for f in faces) + "]"
            return _spec(name, ["x", "y"], ["x + 2*y <= 10"], "{lipschitz: 1}", F(1, 10), F(1, 10), reset, norm, claims)

        yield Case(name, build(""), "proved", sympy.nsimplify(tau), sympy.Rational(1, 5))
        yield from _trigger_claims(name, sympy.nsimplify(tau - sympy.Rational(1, 10)), build)


def reset_sets_in_disk() -> Iterator[Case]:
    """A box reset set [-s, s]^2 inside the disk x^2 + y^2 <= 25 (euclidean, L = 1): the distance
    to the circle is concave on the disk, so the worst reset is a corner, at s sqrt(2) from the
    centre: d = 5 - s sqrt(2). s = 1: 5 - sqrt(2); s = 2: 5 - 2 sqrt(2)."""
    for s in (1, 2):
        name = f"resetbox-disk-{s}"
        tau = 5 - s * sympy.sqrt(2)

        def build(claims: str, s=s, name=name) -> str:
            reset = f"['x >= -{s}', 'x <= {s}', 'y >= -{s}', 'y <= {s}']"
            return _spec(name, ["x", "y"], ["x**2 + y**2 <= 25"], "{lipschitz: 1}", F(1, 10), F(1, 10), reset, claims=claims)

        yield Case(name, build(""), "proved", tau, sympy.Rational(1, 5))


def composite_drifts() -> Iterator[Case]:
    """Each constraint with its own drift (0 <= x <= 10, reset 4): x >= 0 with L = 1/2 leaves at
    4 / (1/2) = 8, x <= 10 with L = 3 at 6 / 3 = 2, tau* = 2. A combined modulus on x <= 3/2 from
    the reset 0 (the UAV of the case studies): max(0.55 h, 0.95 sqrt h) reaches 1.5 first by the
    square root, (1.5 / 0.95)^2 = 900/361; sum: 0.55 t + 0.95 sqrt t = 1.5 at t = 1
    (0.55 + 0.95 = 1.5), but there r = w(0.45) = 0.2475 + 0.95 sqrt(0.45) = 0.8848.. leaves the share
    0.615.. from the reset, which w(0.3) = 0.165 + 0.95 sqrt(0.3) = 0.685.. passes: tau_dt = 0.3 s <
    L_reg = 0.35 s, refuted (with max: r = 0.637.., w(k/10) passes 0.862.. first at k = 9)."""
    text = _spec("composite-own", ["x"], [], "{lipschitz: 1}", F(1, 10), F(1, 10), "{x: 4}")
    own = text.replace(
        "admissible: []",
        "admissible:\n  - {constraint: 'x >= 0', drift: {lipschitz: 1/2}}\n  - {constraint: 'x <= 10', drift: {lipschitz: 3}}",
    ).replace("drift: {lipschitz: 1}\n", "")
    yield Case("composite-own", own, "proved", sympy.Integer(2))
    for how, tau, verdict in (("max", sympy.Rational(900, 361), "proved"), ("sum", sympy.Integer(1), "refuted")):
        drift = f"{{combine: {how}, sources: [{{lipschitz: 0.55}}, {{modulus: 0.95*sqrt(h)}}]}}"
        name = f"composite-{how}"

        def build(claims: str, drift=drift, name=name) -> str:
            return _spec(name, ["e"], ["e <= 1.5"], drift, F(1, 10), F(35, 100), "{e: 0}", claims=claims)

        yield Case(name, build(""), verdict, tau)
        if verdict == "proved":
            yield from _trigger_claims(name, tau - sympy.Rational(35, 100), build)


def domains() -> Iterator[Case]:
    """A face cut by the domain x >= 0, y >= 0 (euclidean, L = 1, reset (1, 1)): x + y <= 10 is
    left along (1, 1), which the domain recedes along, d = 8 / sqrt(2) = 4 sqrt(2); y - x <= 4 is
    left nearest along (-1, 1) towards (-1, 3), out of the domain, so the nearest point of the
    complement inside it is on x = 0: (0, 4), the least (x - 1)^2 + (x + 3)^2 over x >= 0, d =
    sqrt(1 + 9) = sqrt(10). A face the domain never lets fail
    (x >= -1 in x >= 0) has no horizon; with it x <= 7 binds, d = 6."""
    for name, faces, tau in (
        ("domain-recedes", ["x + y <= 10"], 4 * sympy.sqrt(2)),
        ("domain-cut", ["y - x <= 4"], sympy.sqrt(10)),
        ("domain-never", ["x >= -1", "x <= 7"], sympy.Integer(6)),
    ):

        def build(claims: str, faces=faces, name=name) -> str:
            return _spec(
                name,
                ["x", "y"],
                faces,
                "{lipschitz: 1}",
                F(1, 10),
                F(1, 10),
                "{x: 1, y: 1}",
                claims=claims,
                extra=", domain: ['x >= 0', 'y >= 0']",
            )

        yield Case(name, build(""), "proved", tau, sympy.Rational(1, 5))
        yield from _trigger_claims(name, tau - sympy.Rational(1, 10), build)


def peanuts() -> Iterator[Case]:
    """The Cassini peanut ((x-1)^2 + y^2)((x+1)^2 + y^2) <= 1.21, reset (1, 0), L = 0.4, dt = 0.1,
    L_reg = 0.15 (r = 0.1): a point at euclidean distance s from (1, 0) has the product at most
    s^2 (2 + s)^2 (the other focus is at most 2 + s away), below 1.21 while s (2 + s) < 1.1, i.e.
    s < sqrt(2.1) - 1 = 0.449..., with equality on the x-axis: d = sqrt(2.1) - 1 (euclidean, and
    under the sum norm too, whose ball lies in the euclidean one and reaches the same axis
    point); under the max norm d >= (sqrt(2.1) - 1) / sqrt(2) = 0.317... Non-convex: SOS under
    every norm. tau* = d / 0.4 >= 0.79 s, so a trigger claim 0.5 s is proved under every norm; under
    the euclidean and the sum norm tau* = 1.1228..., so a request at 1 s (taking effect at 1.15 s)
    is refuted."""
    for norm in DUAL:
        name = f"peanut-{norm}"

        def build(claims: str, norm=norm, name=name) -> str:
            return _spec(
                name,
                ["x", "y"],
                ["((x - 1)**2 + y**2)*((x + 1)**2 + y**2) <= 1.21"],
                "{lipschitz: 0.4}",
                F(1, 10),
                F(15, 100),
                "{x: 1, y: 0}",
                norm,
                claims,
            ) + ("sos: {degree: 4, box: {x: [-1.5, 1.5], y: [-0.6, 0.6]}}\n")

        yield Case(name, build(""), "proved")
        yield Case(f"{name}-trigger", build("trigger_time: 0.5"), "proved")
        if norm != "max":
            yield Case(f"{name}-trigger-late", build("trigger_time: 1"), "refuted")


def quartic() -> Iterator[Case]:
    """x^4 - 6x^2 + 4 <= 0 on the line: x^2 = 3 -+ sqrt(5), so the positive part of A is
    [sqrt(3 - sqrt 5), sqrt(3 + sqrt 5)] = [0.874.., 2.288..]. From the reset 3/2 (L = 1) the
    lower end is nearer (0.626 < 0.788): tau* = 3/2 - sqrt(3 - sqrt(5)) = 0.6260..."""

    def build(claims: str) -> str:
        return _spec(
            "quartic", ["x"], ["x**4 - 6*x**2 + 4 <= 0"], "{lipschitz: 1}", F(1, 100), F(1, 100), "{x: 3/2}", claims=claims
        )

    yield Case("quartic", build(""), "proved", sympy.Rational(3, 2) - sympy.sqrt(3 - sympy.sqrt(5)))
    yield Case("quartic-trigger", build("trigger_time: 0.6"), "proved")
    yield Case("quartic-trigger-late", build("trigger_time: 0.62"), "refuted")


def claimed_regions_3d() -> Iterator[Case]:
    """The ball x^2 + y^2 + z^2 <= 25 eroded by r = 1/5 (euclidean) is the ball of radius 24/5: a
    ball claim of radius 4 is inside it, the cube [-s, s]^3 iff s sqrt(3) <= 24/5, s <= 2.7712..:
    2.7 proved, 2.8 refuted."""

    def build(claim: str, name: str) -> str:
        return _spec(
            name,
            ["x", "y", "z"],
            ["x**2 + y**2 + z**2 <= 25"],
            "{lipschitz: 1}",
            F(1, 10),
            F(1, 10),
            "{x: 0, y: 0, z: 0}",
            claims=f"robust_region: [{claim}]",
        )

    yield Case("claim3d-ball-in", build("'x**2 + y**2 + z**2 <= 16'", "claim3d-ball-in"), "proved")
    for s, verdict in [(F(27, 10), "proved"), (F(28, 10), "refuted")]:
        cube = ", ".join(f"'{v} >= -{_q(s)}', '{v} <= {_q(s)}'" for v in "xyz")
        yield Case(f"claim3d-cube-{verdict}", build(cube, f"claim3d-cube-{verdict}"), verdict)


def degenerate() -> Iterator[Case]:
    """Sets with no interior, or a reset on an edge (x >= 0, L = 1, dt = L_reg = 1/10, r = 1/5):
    A = {x == 0} has no interior, so no robust region exists: check refuses the spec (exit 3,
    one line naming correction E6), there is nothing to certify; an empty A (x >= 1 and
    x <= 0) is refuted; a reset at r = 1/5 is on the robust region's boundary, not strictly inside
    (refuted, Axiom 1); 10^-9 further in it is inside, tau* = 1/5 + 10^-9 (proved); a reset on
    the boundary of A itself, x0 = 0, is refuted."""
    one = lambda name, faces, x0: _spec(name, ["x"], faces, "{lipschitz: 1}", F(1, 10), F(1, 10), f"{{x: {x0}}}")  # noqa: E731
    yield Case("equality-1d", one("equality-1d", ["x == 0"], 0), "invalid")
    yield Case(
        "equality-2d",
        _spec("equality-2d", ["x", "y"], ["x == 0", "y <= 3"], "{lipschitz: 1}", F(1, 10), F(1, 10), "{x: 0, y: 0}"),
        "invalid",
    )
    yield Case("empty-a", one("empty-a", ["x >= 1", "x <= 0"], 0), "refuted")
    yield Case("reset-robust-edge", one("reset-robust-edge", ["x >= 0"], "1/5"), "refuted")
    yield Case("reset-inside-edge", one("reset-inside-edge", ["x >= 0"], _q(F(1, 5) + EPS)), "proved", _exact(F(1, 5) + EPS))
    yield Case("reset-on-a", one("reset-on-a", ["x >= 0"], 0), "refuted")


def cassini_off_axis() -> Iterator[Case]:
    """The Cassini oval with foci (1, 1), (-1, -1): ((x-1)^2 + (y-1)^2)((x+1)^2 + (y+1)^2) <= 9,
    which is (x^2 + y^2 + 2)^2 - 4 (x + y)^2 <= 9, reset (0, 0), L = 1/2, dt = L_reg = 1/10. On the
    circle |p| = t the product is largest where x + y = 0, so the euclidean distance is the t with
    (t^2 + 2)^2 = 9: t = 1, tau* = 2. The max norm's square of half-side s is worst at its corner
    (s, -s): (2 s^2 + 2)^2 = 9, s = 1/sqrt(2), tau* = sqrt(2). The sum norm's diamond is worst at
    the middle of an edge, (s/2, -s/2) (along the edge the product falls off while s < 2, and its
    vertex gives s^4 + 4 < 9): (s^2/2 + 2)^2 = 9, s = sqrt(2), tau* = 2 sqrt(2). Trigger claims
    a little below tau* - 1/10 are proved, those whose request takes effect past tau* refuted."""
    for norm, early, late in (("euclidean", "1.85", "1.95"), ("max", "1.3", "1.35"), ("sum", "2.7", "2.75")):
        name = f"cassini-off-{norm}"

        def build(claims: str, norm=norm, name=name) -> str:
            return _spec(
                name,
                ["x", "y"],
                ["((x - 1)**2 + (y - 1)**2)*((x + 1)**2 + (y + 1)**2) <= 9"],
                "{lipschitz: 1/2}",
                F(1, 10),
                F(1, 10),
                "{x: 0, y: 0}",
                norm,
                claims,
            ) + ("sos: {degree: 4, box: {x: [-2.5, 2.5], y: [-2.5, 2.5]}}\n")

        yield Case(name, build(""), "proved")
        yield Case(f"{name}-trigger", build(f"trigger_time: {early}"), "proved")
        yield Case(f"{name}-trigger-late", build(f"trigger_time: {late}"), "refuted")


FAMILIES = (
    halfspaces_1d,
    intervals_1d,
    halfspaces_2d,
    disks,
    boxes,
    square_roots,
    next_samples,
    reset_sets,
    claimed_regions_2d,
    reset_shapes,
    reset_sets_in_disk,
    composite_drifts,
    domains,
    peanuts,
    quartic,
    claimed_regions_3d,
    degenerate,
    cassini_off_axis,
)


def cases() -> list[Case]:
    return [case for family in FAMILIES for case in family()]


@dataclass(frozen=True, slots=True)
class Outcome:
    case: Case
    verdict: str  # check's verdict
    tau_star: str | None  # check's exact tau*, as it prints it
    radius: str | None  # check's exact erosion radius
    recheck: str  # RE-VERIFIED, UNDECIDED, FAILED, ...: the first word recheck prints after the path
    why: str  # recheck's line, for an outcome other than RE-VERIFIED
    details: tuple[str, ...] = ()  # recheck's UNDECIDED and FAILED lines, one per statement

    @property
    def decided(self) -> bool:
        return self.verdict in ("proved", "refuted")

    @property
    def reason(self) -> str:
        """The first statement recheck did not re-verify, without its obligation's name (a class)."""
        if not self.details:
            return self.why
        text = self.details[0].split(None, 1)[1] if " " in self.details[0] else self.details[0]
        return text.split(": ", 1)[1] if ": " in text else text

    @property
    def wrong(self) -> list[str]:
        """What check got wrong against the hand-derived truth (empty when nothing)."""
        found = []
        if self.verdict != self.case.verdict:
            found.append(f"verdict {self.verdict}, expected {self.case.verdict}")
        for what, truth, said in (("tau*", self.case.tau_star, self.tau_star), ("r", self.case.radius, self.radius)):
            if truth is not None and (said is None or sympy.simplify(sympy.sympify(said) - truth) != 0):
                found.append(f"{what} = {said}, expected {truth}")
        return found


def run(case: Case, where) -> Outcome:
    """check the case (JSON report and certificate in `where`), then recheck its certificate; both
    in this process. sympify reads only the tool's own exact output here, never a user's text."""
    import contextlib
    import io
    import json

    from cips_verify.cli.main import main

    spec, report, certs = where / f"{case.name}.yaml", where / f"{case.name}.json", where / "certs"
    spec.write_text(case.text, encoding="utf-8")
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()) as err:
        main(["check", "--format", "json", "--output", str(report), "--certificates", str(certs), "--timeout", "30", str(spec)])
    if not report.exists():
        return Outcome(case, "invalid", None, None, "-", err.getvalue().strip())
    data = json.loads(report.read_text(encoding="utf-8"))
    quantities = data.get("quantities") or {}
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
        main(["recheck", "--root", "/", str(certs / f"{case.name}.json")])
    lines = out.getvalue().strip().splitlines() or [""]
    word = lines[0].split(": ", 1)[1].split()[0] if ": " in lines[0] else "?"
    details = tuple(x.strip() for x in lines[1:] if x.strip().startswith(("UNDECIDED", "FAILED")))
    return Outcome(
        case,
        data["verdict"],
        (quantities.get("tau_star") or {}).get("exact"),
        (quantities.get("erosion_radius") or {}).get("exact"),
        word,
        "" if word == "RE-VERIFIED" else lines[0],
        details,
    )
