"""The trusted kernel: the soundness-critical code of `cips-verify recheck`.

A RE-VERIFIED verdict rests on this folder (and on z3 and cvc5 only for what it sends them).
It reads the spec itself (`reader`: pyyaml's text scalars, exact rationals, its own
whitelisting expression parser), builds every obligation's statement itself (`statements`:
A, the norm, the drift bound, r = w(dt + L_reg_eff), the robust region by exact rules,
tau*, tau_dt, the trigger) and holds the certificate against them (`judge`). A certificate
only brings evidence: SOS certificates checked exactly (`sos`, with `fractions` only) and
queries, evaluated exactly where a model is given (`smtlib`). Where the kernel builds no
statement it says so: that obligation is not re-derived and counts as undecided.

Nothing here imports the rest of cips_verify (tests/certificates/test_isolation.py asserts
it), so a bug in the code that wrote a certificate cannot also pass here (STYLE 5, 10).
"""
