"""cips_kernel: the trusted code of cips-verify, everything a RE-VERIFIED verdict rests on.

Entry points:
    recheck.main(argv)        `cips-verify recheck FILE...` (also `python -m cips_kernel.recheck`)
    recheck.recheck(path, ..) one certificate re-checked: its digests, the kernel's judgement, its queries
    judge.judge(cert, text)   the kernel's verdict on one certificate against its spec's text
    statements.derive(spec, claims) every statement the kernel builds from a spec (`reader.read`), decided
    format                    the certificate file format (version 1), canonical JSON, digests
    meaning.still_fresh       whether a certificate still says what a fresh check would say

Rules: the kernel reads the spec itself (`reader`: pyyaml's text scalars, exact rationals, its own
whitelisting expression parser) and builds every obligation's statement itself (`statements`: A,
the norm, the drift bound (`modulus`, or `dynamics` from a flow), r = w(dt + L_reg_eff), each
constraint's share of the robust region by an exact rule (`shapes`, `rules`: Hoelder's dual
norm for a face, the triangle inequality for a ball of the norm, the vertex rule for a euclidean
ball under max or sum, a slab's faces), the worst reset of a reset set (`resets`: a bounded
polytope at its vertices for a convex constraint, a ball of the norm at d(c) - rho), tau*, tau_dt,
the trigger (`horizons`), a known trajectory (`trajectory`), the claims (`claims`), and under
Brownian noise the chance quantities (`envelopes`, on the rational tail bounds of `chance`:
each stated rho, tau* and tau_dt must be on check's grid, sound and tight)); `judge`
holds the certificate against them. A certificate only brings evidence: SOS and identity
certificates checked exactly (`sos`, with `fractions` only, and whether a query implies their
claim, the sum norm's |u|_1 read as its 2^n faces), distance brackets (`brackets`), on the line
the kernel's own Sturm bound (`line`), Bernstein covers of a dynamics rate (`dynamics`), and
queries evaluated exactly where a model is given (`smtlib`) or re-solved by z3 and cvc5
(`solvers`). Every number is a Fraction or a `surd` (one square root; signs decided exactly).
Where the kernel builds no statement it says so: that obligation is not re-derived and counts
as undecided, never passed.

Nothing here imports `cips_verify` (tests/kernel/test_isolation.py asserts it, statically and at
run time), so a bug in the code that wrote a certificate cannot also pass here. Its code stays
under 3,200 lines (tests/kernel/test_size.py states the count's rule).
"""
