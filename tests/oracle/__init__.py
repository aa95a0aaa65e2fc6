"""An independent exact oracle for `cips-verify check`.

The oracle (`specs`, `exact`, `lp`, `semantics`) is written from docs/theory.md ("What cips-verify proves") and the spec
reference (docs/reference/spec.md) only, in Fractions and sympy: it imports nothing
of cips_verify, so a bug in the checker cannot hide in the code that judges it. `tool` is the
one module that runs the checker (its JSON report, as `--format json` prints it); `compare`
lists every disagreement between the two.
"""
