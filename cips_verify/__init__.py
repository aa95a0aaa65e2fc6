"""cips-verify: formal verification of Certified Information Persistence Systems.

The pipeline, one package per stage:
    spec/         YAML text -> Spec (validated, exact numbers, parsed expressions)
    model/        Spec -> Model (space, norm, regions, drift moduli, exact erosion)
    obligations/  Model -> labelled queries, each traced to a paper result and an erratum
    backends/     queries -> answers (z3 in a killable worker; exact rational checks)
    report/       results -> terminal table, JSON
    cli.py        the `cips-verify` command
"""

__version__ = "0.1.0"
