"""A spec that has no report: invalid input (exit 3) or an internal error (exit 4).

Every report format lists these beside the checked specs, so that a CI reader of `gate.xml`
or of the SARIF log sees every spec of the run, and sees it fail, not only the specs that
could be checked.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..foundation.errors import ExitCode, Location


@dataclass(frozen=True, slots=True)
class Unchecked:
    source: str  # the spec's path as given
    message: str  # one line that names the file and the failure
    exit_code: ExitCode  # INVALID or INTERNAL
    location: Location | None = None  # where in the spec, when the error knows

    @property
    def verdict(self) -> str:
        """`invalid` or `internal-error`: never one of an obligation's verdicts."""
        return "invalid" if self.exit_code == ExitCode.INVALID else "internal-error"

    @property
    def rule(self) -> str:
        """The id a JUnit testcase and a SARIF rule carry for this failure."""
        return "spec.invalid" if self.exit_code == ExitCode.INVALID else "cips-verify.internal-error"
