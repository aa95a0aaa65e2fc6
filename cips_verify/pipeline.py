"""The main job: a Spec through model, quantities and obligations to a Report.

This is the one place the stages meet, in pipeline order; each stage only reads the output of
the one before it.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from .backends.base import Backend
from .foundation.errors import ExitCode, SpecError
from .quantities.horizon import exact_sign
from .model import Model, build
from .foundation.numbers import show
from .obligations import CHANCE_OBLIGATIONS, OBLIGATIONS, Context, Result, Verdict, run_all
from .quantities.derive import Quantities, derive, latest_request
from .spec.types import Spec


@dataclass(frozen=True, slots=True)
class Report:
    spec: Spec
    model: Model
    quantities: Quantities
    results: tuple[Result, ...]
    seconds: float
    # where the seconds went: building the model, deriving the quantities (the SOS solves and
    # their exact checks among them), the obligations
    stages: tuple[tuple[str, float], ...] = ()

    @property
    def verdict(self) -> Verdict:
        """Proved only if every obligation is proved; a refutation outranks unknown."""
        verdicts = {r.verdict for r in self.results}
        for v in (Verdict.REFUTED, Verdict.ERROR, Verdict.UNKNOWN):
            if v in verdicts:
                return v
        return Verdict.PROVED

    @property
    def exit_code(self) -> ExitCode:
        return {
            Verdict.PROVED: ExitCode.PROVED,
            Verdict.REFUTED: ExitCode.REFUTED,
            Verdict.UNKNOWN: ExitCode.UNKNOWN,
            Verdict.ERROR: ExitCode.UNKNOWN,
        }[self.verdict]


def require_feasible(model: Model, q: Quantities) -> None:
    """Bad input, not a verdict: a latency that outlasts the horizon leaves no safe policy.

    Refused only when that is proved: even tau*'s largest possible value (the exact value, or
    the upper end of a certified SOS bracket, `sos.horizons.Exit.upper`) leaves a negative
    trigger time. When only a bracket's lower end does, the trigger is unknown
    (`obligations.sos_horizons.check_trigger`), not the spec invalid: tau* = 0.1 = L_reg with
    a bracket from 0.09999998 is feasible (a request at the reset instant lands at tau*).
    A horizon of 0 (a reset outside A or on its boundary) is left to regeneration.axiom to
    refute: that is a property of the reset, not of the latency.
    """
    binding = q.tau_star  # known whenever a trigger time is, but said here rather than assumed
    if q.trigger_time is None or q.trigger_time >= 0 or binding is None or binding.crossing.exact is None:
        return
    exact = binding.crossing.exact
    if not exact > 0:
        return
    exits = {h.index: h.admissible for h in q.sos_horizons}
    found = exits.get(binding.piece) if binding.piece is not None else None
    upper = exact if found is None or isinstance(found, str) else found.upper  # a str: the exit's reason, no bracket
    if exact_sign(latest_request(model, upper)) >= 0:
        return
    shown = f"tau* = {show(upper)} s" if upper == exact else f"tau* <= {show(upper)} s"
    raise SpecError(
        f"the latency {show(model.effective_latency)} s exceeds the worst-case horizon "
        f"{shown} from the reset: even a request at the reset instant lands after the certificate can have left A",
        model.spec.location_of("timing.latency"),
        "timing.latency",
        "Reduce the latency, reset deeper inside A, or tighten the drift bound",
    )


def check(
    spec: Spec, backend: Backend, timeout_s: float, progress: Callable[[Result], None] | None = None, *, volume: bool = False
) -> Report:
    """Every obligation of `spec`, each within `timeout_s`; `volume` also measures what is not
    evidence (the SOS inner sets' volume ratios), which no verdict rests on."""
    start = time.monotonic()
    backend.begin()
    model = build(spec)
    built = time.monotonic()
    if spec.risk is not None:  # a brownian source: the chance-constrained quantities and obligations
        from .stochastic import model as chance

        quantities = chance.quantities(model, chance.chance_of(model))
        obligations = CHANCE_OBLIGATIONS
    else:
        quantities = derive(model)
        require_feasible(model, quantities)
        obligations = OBLIGATIONS
    derived = time.monotonic()
    results = run_all(Context(model, quantities, backend, timeout_s, volume), progress, obligations)
    done = time.monotonic()
    stages = (("model", built - start), ("quantities", derived - built), ("obligations", done - derived))
    return Report(spec, model, quantities, tuple(results), done - start, stages)
