"""cips_kernel: the trusted code of cips-verify, everything a RE-VERIFIED verdict rests on.

Entry points:
    recheck.main(argv)        `cips-verify recheck FILE...` (also `python -m cips_kernel.recheck`)
    judge.judge(text, cert)   the kernel's verdict on one certificate against its spec's text
    format                    the certificate file format (version 1), canonical JSON, digests
    meaning.still_fresh       whether a certificate still says what a fresh check would say

Rules: the kernel reads the spec itself (`reader`: pyyaml's text scalars, exact rationals, its own
whitelisting expression parser) and builds every obligation's statement itself (`statements`: A,
the norm, the drift bound, r = w(dt + L_reg_eff), the robust region by exact rules, tau*, tau_dt,
the trigger); `judge` holds the certificate against them. A certificate only brings evidence: SOS
and identity certificates checked exactly (`sos`, with `fractions` only), distance brackets
(`brackets`), Bernstein covers of a dynamics rate (`dynamics`), and queries evaluated exactly
where a model is given (`smtlib`) or re-solved by z3 and cvc5 (`solvers`). Where the kernel builds
no statement it says so: that obligation is not re-derived and counts as undecided, never passed.

Nothing here imports `cips_verify` (tests/kernel/test_isolation.py asserts it, statically and at
run time), so a bug in the code that wrote a certificate cannot also pass here.
"""
