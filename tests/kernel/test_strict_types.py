"""mypy in strict mode finds nothing in the trusted kernel: every function typed, no implicit Any
from an untyped call, generic types with their parameters, no None reaching a value's place.

The kernel's numbers are `Fraction` or `surd.Surd` (`surd.Exact` with nested radicals), its
polynomials `poly.Poly`, its SMT-LIB2 terms `smtlib.Term`; a wrong member of a union there fails
here, not in a certificate that reaches that line. The project's [tool.mypy] (third-party
packages without types read as Any) is used as it is; --strict is passed on the command line.
Every module of cips_kernel is checked in full.
"""

from __future__ import annotations

import pytest

from tests.test_types import findings_under, mypy_findings


def test_the_filter_keeps_the_kernel_s_errors_only():
    """By hand: an error in a kernel module counts (with or without a column); a note, an error
    outside the kernel and the summary line do not."""
    output = "\n".join(
        [
            "cips_kernel/poly.py:12: error: Argument 1 has incompatible type  [arg-type]",
            "cips_kernel/poly.py:12: note: see the overload",
            "cips_kernel/surd.py:7:5: error: Returning Any  [no-any-return]",
            "cips_verify/sos/identity.py:7:5: error: Unsupported operand  [operator]",
            "Found 3 errors in 3 files (checked 27 source files)",
        ]
    )
    assert findings_under(output, "cips_kernel/") == [
        "cips_kernel/poly.py:12: error: Argument 1 has incompatible type  [arg-type]",
        "cips_kernel/surd.py:7:5: error: Returning Any  [no-any-return]",
    ]


@pytest.mark.slow  # a mypy run of its own, without a cache: about 2 s of CPU, 6 s on a shared machine
def test_mypy_strict_finds_nothing_in_the_kernel(tmp_path):
    findings = mypy_findings(tmp_path, "cips_kernel/", "--strict", "cips_kernel")
    assert not findings, f"{len(findings)} mypy --strict finding(s) in the kernel:\n" + "\n".join(findings)
