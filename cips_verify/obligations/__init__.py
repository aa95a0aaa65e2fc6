"""Stage 3: the proof obligations, cheapest first (well-formedness before horizons).

Each entry maps a Context to one Result, a list of Results, or None when it does not apply
(no trajectory, a single drift bound).
"""

from __future__ import annotations

from collections.abc import Callable

from . import chance, claims, drift, dynamics, erosion, horizons, regeneration, sampling, sos_erosion, wellformed
from .base import Context, Result, Verdict

OBLIGATIONS: tuple[Callable[[Context], Result | list[Result] | None], ...] = (
    wellformed.check_space,
    wellformed.check_region,
    drift.check_modulus,
    drift.check_trajectory,
    dynamics.check,
    erosion.check_soundness,
    sos_erosion.check,
    erosion.check_interior,
    sampling.check,
    regeneration.check_axiom,
    horizons.check_continuous,
    horizons.check_sampled,
    regeneration.check_latency,
    horizons.check_trigger,
    horizons.check_trajectory,
    horizons.check_composition,
    claims.check,
)


# a spec with a brownian drift source: the chance obligations replace those that read the drift
# as a sure bound (docs/how-to/stochastic.md)
CHANCE_OBLIGATIONS: tuple[Callable[[Context], Result | list[Result] | None], ...] = (
    wellformed.check_space,
    wellformed.check_region,
    drift.check_modulus,
    *chance.OBLIGATIONS,
)


def run_all(
    ctx: Context,
    progress: Callable[[Result], None] | None = None,
    obligations: tuple[Callable[[Context], Result | list[Result] | None], ...] = OBLIGATIONS,
) -> list[Result]:
    results: list[Result] = []
    for obligation in obligations:
        produced = obligation(ctx)
        for r in produced if isinstance(produced, list) else [produced] if produced is not None else []:
            results.append(r)
            if progress is not None:
                progress(r)
    return results


__all__ = ["Context", "Result", "Verdict", "OBLIGATIONS", "CHANCE_OBLIGATIONS", "run_all"]
