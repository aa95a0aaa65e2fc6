"""One value checked (`trial`), and the fallback search for a proving value by bisection.

`check` decides a spec at one value of the parameter (`with_value`). Where the proving set
cannot be found exactly (`proving`), `a_proving_value` brackets a change of verdict: doubling
(halving) from the spec's own value until one value proves and another fails, then bisection in
exact rationals to a width of 1e-12. The proving values need not be an interval (the sample
grid enters through floor and ceil), so the value found is a proving value next to a failing
one, not shown to be the extreme: nothing above it is claimed either way.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from fractions import Fraction

import sympy

from ..backends.base import Backend
from ..pipeline import Report, check
from ..foundation.errors import SpecError
from ..obligations import Verdict
from ..spec.types import Drift, H, Spec

PARAMETERS = ("dt", "latency", "lipschitz", "threshold")
WIDTH = Fraction(1, 10**12)  # the bracket's width before the exact value is read off it
PAST = Fraction(1, 10**9)  # how far past the proving value the failing one is shown
MAX_STEPS = 80


def with_value(spec: Spec, parameter: str, value: Fraction) -> Spec:
    """The spec with one parameter replaced; the rest untouched."""
    if parameter == "dt":
        return dataclasses.replace(spec, timing=dataclasses.replace(spec.timing, sample_period=value))
    if parameter == "latency":
        return dataclasses.replace(spec, timing=dataclasses.replace(spec.timing, latency=value))
    if parameter == "lipschitz":
        rate = sympy.Rational(value.numerator, value.denominator)
        return dataclasses.replace(
            spec, drift=Drift(rate * H, value, f"lipschitz {rate}", spec.location_of("drift")), stated_drift=True
        )
    claim = threshold_claim(spec)
    constraint = claim.constraints[0]
    x = next(iter(constraint.expr.free_symbols))
    moved = dataclasses.replace(
        constraint, expr=x - sympy.Rational(value.numerator, value.denominator), text=f"{x.name} >= {value}"
    )
    claims = tuple(dataclasses.replace(c, constraints=(moved,)) if c is claim else c for c in spec.claims)
    return dataclasses.replace(spec, claims=claims)


def threshold_claim(spec: Spec):
    for claim in spec.claims:
        if claim.kind == "robust_region" and len(claim.constraints) == 1:
            c = claim.constraints[0]
            poly = sympy.Poly(c.expr, *c.expr.free_symbols)
            if c.relation == ">=" and poly.total_degree() == 1 and len(c.expr.free_symbols) == 1 and poly.coeffs()[0] == 1:
                return claim
    raise SpecError(
        "--for threshold needs a claimed robust region of one constraint 'x >= threshold'",
        spec.location_of("claims"),
        "claims.robust_region",
        "Add e.g. 'claims: {robust_region: [gap >= 6.4]}'.",
    )


def current(spec: Spec, parameter: str) -> Fraction:
    if parameter == "dt":
        return spec.timing.sample_period
    if parameter == "latency":
        return spec.timing.latency
    if parameter == "lipschitz":
        if spec.drift is None or spec.drift.lipschitz is None:
            raise SpecError(
                f"--for lipschitz needs a drift given as a Lipschitz constant; this spec's drift is {_drift_text(spec)}",
                spec.location_of("drift"),
                "drift",
                _lipschitz_fix(spec),
            )
        return spec.drift.lipschitz
    c = threshold_claim(spec).constraints[0]
    return Fraction(-int(sympy.Poly(c.expr).coeff_monomial(1).p), int(sympy.Poly(c.expr).coeff_monomial(1).q))


def _drift_text(spec: Spec) -> str:
    if spec.drift is None:
        return "given per constraint only"
    return f"'{spec.drift.text}'" if spec.drift.text else f"the modulus '{spec.drift.modulus}'"


def _lipschitz_fix(spec: Spec) -> str:
    """A fix that starts from the spec's own drift: its rate when the modulus is L*h, else why
    it has none."""
    if spec.drift is None:
        return "Add a top-level 'drift: {lipschitz: L}' bounding the whole certificate, or search --for dt or latency"
    modulus = spec.drift.modulus
    if modulus.is_polynomial(H) and sympy.Poly(modulus, H).degree() == 1 and sympy.Poly(modulus, H).coeff_monomial(1) == 0:
        return f"Write 'drift: {{lipschitz: {sympy.Poly(modulus, H).coeff_monomial(H)}}}', the same bound"
    if modulus.has(sympy.sqrt(H)) or any(isinstance(p, sympy.Pow) and 0 < p.exp < 1 for p in sympy.preorder_traversal(modulus)):
        return (
            "Its square-root part has unbounded slope at h = 0, so no Lipschitz constant bounds it; "
            "search --for dt or --for latency instead"
        )
    return "Write the drift as 'drift: {lipschitz: L}' with L bounding its slope, or search --for dt or latency"


@dataclass(frozen=True, slots=True)
class Trial:
    value: Fraction
    report: Report | None  # None: the spec is invalid at this value (e.g. a latency beyond tau*)
    error: str = ""

    @property
    def proved(self) -> bool:
        return self.report is not None and self.report.verdict is Verdict.PROVED


def trial(spec: Spec, parameter: str, value: Fraction, backend: Backend, timeout: float) -> Trial:
    try:
        return Trial(value, check(with_value(spec, parameter, value), backend, timeout))
    except SpecError as why:
        return Trial(value, None, str(why))


def simplest(lo: Fraction, hi: Fraction) -> Fraction:
    """The rational of least denominator in [lo, hi] (Stern-Brocot descent)."""
    if lo.denominator == 1 or lo == hi:
        return lo
    floor = lo.numerator // lo.denominator
    if floor + 1 <= hi:
        return Fraction(floor + 1)
    inner = simplest(1 / (hi - floor), 1 / (lo - floor))
    return floor + 1 / inner


@dataclass(frozen=True, slots=True)
class ProvingValue:
    parameter: str
    exact: Fraction
    proved: Trial  # at exact
    past: Trial  # at exact + 1e-9 (threshold: exact - 1e-9)
    bracket: tuple[Fraction, Fraction]  # proved end, refuted end
    checks: int


def a_proving_value(spec: Spec, parameter: str, backend: Backend, timeout: float) -> ProvingValue | None:
    """A proving dt, latency or Lipschitz constant (threshold) with a failing one 1e-12 past it,
    by doubling (halving) from the spec's own value and then bisection: not shown to be the
    extreme (`proving` is what finds that). None when MAX_STEPS steps found no proving value,
    or no failing one."""
    sign = -1 if parameter == "threshold" else 1
    runs = 0

    def run(value: Fraction) -> Trial:
        nonlocal runs
        runs += 1
        return trial(spec, parameter, value, backend, timeout)

    def step(value: Fraction, better: bool) -> Fraction:
        """Toward the better end (larger; a threshold smaller) or the worse one: dt, latency and
        a Lipschitz constant double or halve (staying above 0), a threshold moves by 2|t| + 1."""
        if sign < 0:
            return value - (abs(value) + 1) if better else value + (abs(value) + 1)
        return (value * 2 if value else Fraction(1)) if better else value / 2

    good, bad = None, None
    probe = current(spec, parameter)
    for _ in range(MAX_STEPS):  # find one proving and one failing value
        if run(probe).proved:
            good = probe
        else:
            bad = probe
        if good is not None and bad is not None:
            break
        probe = step(probe, bad is None)
    if good is None or bad is None:
        return None
    while abs(bad - good) > WIDTH:
        mid = (good + bad) / 2
        if run(mid).proved:
            good = mid
        else:
            bad = mid
    lo, hi = sorted((good, bad))
    exact = simplest(lo, hi)
    at = run(exact)
    if not at.proved:
        exact, at = good, run(good)
    past = run(exact + sign * PAST)
    return ProvingValue(parameter, exact, at, past, (good, bad), runs)
