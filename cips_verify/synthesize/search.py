"""The extreme value of one parameter for which every obligation still proves.

Every quantity of a spec depends on dt and L_reg through r = w(dt + L_reg) and the sample grid,
and on the drift through w; more of any of them only makes an obligation harder, so the proving
values form an interval [0, p*] (checked at its ends, not assumed: p* proves and the value just
past it is refuted with a counterexample). p* is bracketed by bisection in exact rationals,
each step a full `check`; the exact value reported is the simplest rational in the final
bracket, and it is reported exact only because `check` proves it and refutes the bracket's upper
end (so no larger value in the bracket but below that end is claimed).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

import sympy

from ..backends.base import Backend
from ..check import Report, check
from ..errors import SpecError
from ..obligations import Verdict
from ..spec.types import Drift, H, Spec

PARAMETERS = ("dt", "latency", "lipschitz", "threshold")
WIDTH = Fraction(1, 10**12)  # the bracket's width before the exact value is read off it
PAST = Fraction(1, 10**9)  # how far past the extreme the refutation is shown
MAX_STEPS = 80


def with_value(spec: Spec, parameter: str, value: Fraction) -> Spec:
    """The spec with one parameter replaced; the rest untouched."""
    if parameter == "dt":
        return dataclasses.replace(spec, timing=dataclasses.replace(spec.timing, sample_period=value))
    if parameter == "latency":
        return dataclasses.replace(spec, timing=dataclasses.replace(spec.timing, latency=value))
    if parameter == "lipschitz":
        rate = sympy.Rational(value.numerator, value.denominator)
        return dataclasses.replace(spec, drift=Drift(rate * H, value, f"lipschitz {rate}", spec.location_of("drift")),
                                   stated_drift=True)
    claim = _threshold_claim(spec)
    constraint = claim.constraints[0]
    x = next(iter(constraint.expr.free_symbols))
    moved = dataclasses.replace(constraint, expr=x - sympy.Rational(value.numerator, value.denominator),
                                text=f"{x.name} >= {value}")
    claims = tuple(dataclasses.replace(c, constraints=(moved,)) if c is claim else c for c in spec.claims)
    return dataclasses.replace(spec, claims=claims)


def _threshold_claim(spec: Spec):
    for claim in spec.claims:
        if claim.kind == "robust_region" and len(claim.constraints) == 1:
            c = claim.constraints[0]
            poly = sympy.Poly(c.expr, *c.expr.free_symbols)
            if c.relation == ">=" and poly.total_degree() == 1 and len(c.expr.free_symbols) == 1 and poly.coeffs()[0] == 1:
                return claim
    raise SpecError("--for threshold needs a claimed robust region of one constraint 'x >= threshold'",
                    spec.location_of("claims"), "claims.robust_region", "Add e.g. 'claims: {robust_region: [gap >= 6.4]}'.")


def current(spec: Spec, parameter: str) -> Fraction:
    if parameter == "dt":
        return spec.timing.sample_period
    if parameter == "latency":
        return spec.timing.latency
    if parameter == "lipschitz":
        if spec.drift is None or spec.drift.lipschitz is None:
            raise SpecError("--for lipschitz needs a drift given as a Lipschitz constant", spec.location_of("drift"),
                            "drift", "Write 'drift: {lipschitz: 8.5}'.")
        return spec.drift.lipschitz
    c = _threshold_claim(spec).constraints[0]
    return Fraction(-int(sympy.Poly(c.expr).coeff_monomial(1).p), int(sympy.Poly(c.expr).coeff_monomial(1).q))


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
class Extreme:
    parameter: str
    exact: Fraction
    proved: Trial  # at exact
    past: Trial  # at exact + 1e-9 (threshold: exact - 1e-9)
    bracket: tuple[Fraction, Fraction]  # proved end, refuted end
    checks: int


def synthesize(spec: Spec, parameter: str, backend: Backend, timeout: float,
               progress: Callable[[Trial], None] | None = None) -> Extreme:
    """The largest dt, latency or Lipschitz constant (the smallest threshold) that proves."""
    lower_is_better = parameter == "threshold"
    sign = -1 if lower_is_better else 1
    runs = 0

    def run(value: Fraction) -> Trial:
        nonlocal runs
        runs += 1
        found = trial(spec, parameter, value, backend, timeout)
        if progress:
            progress(found)
        return found

    start = current(spec, parameter)
    good, bad = None, None
    probe = start
    for _ in range(MAX_STEPS):  # find one proving and one failing value
        t = run(probe)
        if t.proved:
            good = probe
            if bad is not None:
                break
            probe = probe * 2 if sign > 0 else probe / 2
        else:
            bad = probe
            if good is not None:
                break
            probe = probe / 2 if sign > 0 else probe * 2
    if good is None or bad is None:
        raise SpecError(f"no value of {parameter} between the tried ones {'proves' if good is None else 'fails'}",
                        None, None, "Check the spec at its own values first.")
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
    return Extreme(parameter, exact, at, past, (good, bad), runs)
