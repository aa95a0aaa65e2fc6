"""cips-verify: formal verification of Certified Information Persistence Systems.

The pipeline, one package per stage:
    spec/         YAML text -> Spec (validated, exact numbers, parsed expressions)
    model/        Spec -> Model (space, norm, regions, drift moduli, exact erosion)
    obligations/  Model -> labelled queries, each traced to a paper result and an erratum
    backends/     queries -> answers (z3 in a killable worker; exact rational checks)
    report/       results -> terminal table, JSON, JUnit, SARIF, HTML
    cli.py        the `cips-verify` command
    api.py        the same as Python functions (docs/reference/api.md)

The Python API is `cips_verify.check`, `recheck`, `export` and `simulate` (and the `Report`,
`Quantity`, `Rechecked` and `Simulation` views they return). It is imported on first use, so
`import cips_verify` (and the command line's start-up) loads neither sympy nor z3.
"""

import sys
import types

from .version import __version__

API = ("check", "recheck", "export", "simulate", "Report", "Quantity", "Rechecked", "Simulation")
__all__ = ["__version__", *API]  # noqa: PLE0604 - the API names are written once, in API


def _api(name: str) -> property:
    def get(package: types.ModuleType) -> object:
        from . import api

        return getattr(api, name)

    def keep(package: types.ModuleType, submodule: object) -> None:
        """Importing `cips_verify.check` (the pipeline module) sets it as an attribute of the
        package; the API function keeps the name, and the module stays in sys.modules."""

    return property(get, keep)


class _Package(types.ModuleType):
    """The package's module type: `check`, `export` and `simulate` are the API functions, though
    submodules of those names exist (`check.py`, `export/`, `simulate/`)."""

    def __dir__(self) -> list[str]:
        return sorted({*super().__dir__(), *API})


for _name in API:
    setattr(_Package, _name, _api(_name))
sys.modules[__name__].__class__ = _Package
del _name
