"""Certificates: a file per spec that anyone can re-check without the code that wrote it.

    format.py   the file format (version 1), canonical JSON and digests
    writer.py   check.Report -> certificate file (`cips-verify check --certificate(s)`)
    evidence.py closed facts for obligations decided by exact arithmetic
    recheck.py  the independent re-checker (`cips-verify recheck`), with smtlib.py (exact
                evaluation of SMT-LIB2 over the rationals), exact.py (its own exact checker of
                SOS and identity certificates) and solvers.py (z3 and cvc5 in killable workers)

This file imports nothing, so that importing the re-checker pulls in nothing else of
cips_verify (STYLE principle 5; tests/certificates asserts it).
"""
