"""cips-verify: formal verification of Certified Information Persistence Systems.

The pipeline, one package per stage:
    spec/          YAML text -> Spec (validated, exact numbers, parsed expressions)
    model/         Spec -> Model (space, norm, regions, drift moduli, exact erosion)
    quantities/    Model -> the exact radii, robust region, horizons and trigger
    stochastic/    the same under Brownian noise, as chance constraints
    sos/           SOS programs and their exact checks, for sets without an exact rule
    obligations/   Model -> labelled queries, each traced to a paper result and a correction
    backends/      queries -> answers (z3 in a killable worker; exact rational checks)
    certificates/  verdicts -> certificate files that cips_kernel re-checks
    report/        results -> terminal table, JSON, JUnit, SARIF, HTML
    codegen/       the verified thresholds as C and Rust
    simulation/, synthesize/, theorems/   beside the pipeline
    pipeline.py    where the stages meet, in order: Spec -> Report
    foundation/    what every stage uses: errors and exit codes, files, names, numbers
    cli/           the `cips-verify` command; api.py the same as Python functions

The Python API is `cips_verify.check`, `recheck`, `export` and `simulate` (and the `Report`,
`Quantity`, `Rechecked` and `Simulation` views they return). It is imported on first use
(a module `__getattr__`), so `import cips_verify` (and the command line's start-up) loads
neither sympy nor z3. No submodule has one of these names, so importing a submodule never
shadows an API function.
"""

from .version import __version__

API = ("check", "recheck", "export", "simulate", "Report", "Quantity", "Rechecked", "Simulation")
__all__ = ["__version__", *API]  # noqa: PLE0604 - the API names are written once, in API


def __getattr__(name: str) -> object:
    if name in API:
        from . import api

        return getattr(api, name)
    raise AttributeError(f"module 'cips_verify' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *API})
