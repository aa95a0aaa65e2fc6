"""A fully proved check Report -> the exact export Plan that the printers render.

The gate is here: a spec with any obligation refuted, unknown or errored exports nothing, and
the refusal carries the check's exit code. The tests are the regions exactly as the check
proved them, as sets of R^n; the space's own domain (the UAV's e >= 0) is a test of its own,
because a certificate lies in the space by definition (and the simulation's engine, like the
check, reads the robust region without it). Everything the C code states is decided in this
stage, exactly: the constraints proved (taken from the quantities the obligations proved, not
recomputed), their float thresholds and margins, the time constants and tick counts. The
printers only format.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from pathlib import PurePath

from ..pipeline import Report
from ..foundation.errors import ExitCode, ExportError
from ..obligations import Verdict
from .algebraic import round_exact
from .constants import Constant, engine_constants, timing_constants
from .floats import FloatFormat
from .membership import Membership, Source, accepts, build_membership
from .naming import Names, names

DEFAULT_INPUT_BOUND = Fraction(10**6)  # |x_i| for coordinates the region leaves unbounded
# the obligations that prove a robust-region constraint: an exact erosion, or an SOS inner set's
# polynomial or box face (correction E7: either is a subset of A (-) r, the robust region's only duty)
EXACT_PROOF = "proved by erosion.soundness and sampling.latency_safety"
SOS_PROOF = "proved by erosion.sos and sampling.latency_safety"


class NotProved(ExportError):
    """The spec has an obligation that is not proved: nothing is exported."""

    def __init__(self, message: str, exit_code: ExitCode) -> None:
        super().__init__(message)
        self.exit_code = exit_code


@dataclass(frozen=True, slots=True)
class Plan:
    spec_name: str
    spec_file: str  # the file name only: generated code carries no machine paths
    summary: str
    names: Names
    coordinates: tuple[str, ...]
    fmt: FloatFormat
    input_bound: Fraction  # the float the filters compare with (the requested bound, rounded down)
    tests: tuple[Membership, ...]  # 'space' (when the spec has a domain), 'admissible', 'robust_region'
    constants: tuple[Constant, ...]
    proved: tuple[str, ...]  # the ids of the obligations the check proved

    def test(self, name: str) -> Membership:
        return next(m for m in self.tests if m.name == name)

    @property
    def admissible(self) -> Membership:
        return self.test("admissible")

    @property
    def robust_region(self) -> Membership:
        return self.test("robust_region")

    @property
    def filtered(self) -> bool:
        """Whether some test compares an input with the input bound."""
        return any(c.filters for m in self.tests for c in m.conjuncts)


def gate(report: Report) -> None:
    if report.verdict is Verdict.PROVED:
        return
    failed = [r for r in report.results if r.verdict is not Verdict.PROVED]
    reasons = "; ".join(
        f"{r.id} {r.verdict.value}: {r.summary}" + (f" (counterexample: {r.counterexample})" if r.counterexample else "")
        for r in failed
    )
    raise NotProved(f"{report.spec.name}: nothing exported, {len(failed)} obligation(s) not proved: {reasons}", report.exit_code)


def plan(report: Report, fmt: FloatFormat, input_bound: Fraction = DEFAULT_INPUT_BOUND) -> Plan:
    gate(report)
    model, q = report.model, report.quantities
    if input_bound <= 0:
        raise ExportError(f"--input-bound {input_bound}: give a positive bound on the inputs")
    bound = round_exact(input_bound, fmt, "down")
    domain = [Source(f"space.domain[{i}]", "given", d) for i, d in enumerate(model.domain)]
    admissible = [Source(f"admissible[{p.index}]", "given", p.expr) for p in model.pieces]
    if q.robust_region is None:  # not after the gate: a spec with every obligation proved has its robust region
        raise ExportError(f"{model.name}: nothing exported, the robust region is not known")
    inner = {e for piece in q.sos for e in piece.constraints}
    robust = [Source(f"robust_region[{i}]", SOS_PROOF if e in inner else EXACT_PROOF, e) for i, e in enumerate(q.robust_region)]
    robust_test = build_membership("robust_region", robust, model.symbols, fmt, bound)
    tests: tuple[Membership, ...] = (build_membership("space", domain, model.symbols, fmt, bound),) if domain else ()
    tests += (build_membership("admissible", admissible, model.symbols, fmt, bound), robust_test)
    if model.reset_point is not None and not accepts(robust_test, model.reset_point, fmt):
        raise ExportError(
            f"{model.name}: with {fmt.c_type} and the input bound {bound}, the rounding margins push the reset "
            "point out of the exported robust region; the engine would request at every sample. "
            "Give a smaller --input-bound or use --real double"
        )
    return Plan(
        spec_name=model.name,
        spec_file=PurePath(report.spec.source).name,
        summary=report.spec.summary,
        names=names(model.name, report.spec.space.coordinates),
        coordinates=report.spec.space.coordinates,
        fmt=fmt,
        input_bound=bound,
        tests=tests,
        constants=timing_constants(model, q, fmt) + engine_constants(model),
        proved=tuple(r.id for r in report.results),
    )
