"""The Python API: what `cips-verify check`, `recheck`, `export` and `simulate` do, as functions
that return values instead of printing them (docs/reference/api.md).

Each function is a thin wrapper over the stages the command line composes (spec loader, model,
quantities, obligations, z3 backend; the certificate re-checker; the C exporter; the simulation
harness), so a notebook gets exactly the command line's verdicts and exact numbers. Invalid input
raises `CipsError` (a `SpecError` with file:line:col for a bad spec) instead of exiting 3.

A spec is given as a path or as its YAML text: a `str` that contains a newline is the text, any
other `str` or `os.PathLike` is a path.

    >>> import cips_verify
    >>> spec = '''
    ... cips: 1
    ... name: v2v-platoon
    ... space: {coordinates: [gap], units: {gap: m}, norm: euclidean}
    ... admissible: [gap >= 3]
    ... drift: {lipschitz: 8.5}
    ... timing: {sample_period: 0.3, latency: 0.1}
    ... regeneration: {reset: {gap: 20}}
    ... window: 100
    ... claims: {robust_region: [gap >= 5.55]}
    ... '''
    >>> report = cips_verify.check(spec)
    >>> report.verdict
    'refuted'
    >>> report.robust_region
    ('gap >= 6.4',)
    >>> report.quantities["tau_star"].exact, report.quantities["trigger_time"].value
    (2, 1.9)
    >>> print(report.counterexamples["claims.robust_region"])  # doctest: +ELLIPSIS
    gap = 8.1 m at t = 0; gap = 5.55 m at t = 0.3 ...
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any, Callable

import sympy

from . import pipeline
from .foundation.errors import MissingModule, UsageError
from .obligations import Result, Verdict
from .quantities.derive import Binding
from .spec import load_spec, load_spec_text
from .spec.types import Spec

SpecSource = str | os.PathLike[str]

# the exact value behind each scalar entry of the JSON report's `quantities` (docs/reference/outputs.md)
EXACT: dict[str, Callable[[pipeline.Report], sympy.Expr | None]] = {
    "erosion_radius": lambda c: c.quantities.radii[0],
    "tau_star": lambda c: _crossing(c.quantities.tau_star),
    "tau_dt": lambda c: c.quantities.tau_dt,
    "trigger_time": lambda c: c.quantities.trigger_time,
    "trigger_sample": lambda c: c.quantities.trigger_sample,
    "min_inter_request": lambda c: c.quantities.min_inter_request,
    "trajectory_exit": lambda c: _crossing(c.quantities.trajectory_exit),
    "drift_bound": lambda c: _drift_bound(c.model.spec),  # derived from the dynamics
}


def _crossing(binding: Binding | None) -> sympy.Expr | None:
    """A horizon's exact time (None: infinite). Asked only for a horizon the JSON report lists,
    which it does only when the horizon is known (`report.quantities`)."""
    if binding is None:
        raise ValueError("the exact value of a horizon that is not known")
    return binding.crossing.exact


def _drift_bound(spec: Spec) -> sympy.Expr | None:
    from .model.dynamics import bound_of

    bound = bound_of(spec)
    return None if bound is None else bound.upper


def read(spec: SpecSource, source: str = "<string>") -> Spec:
    """A spec from a path or from YAML text (a `str` with a newline in it); `source` names
    text in messages."""
    if isinstance(spec, str) and "\n" in spec:
        return load_spec_text(spec, source)
    return load_spec(spec)


@dataclass(frozen=True, slots=True)
class Quantity:
    """One derived quantity: the exact value (sympy; infinity is `sympy.oo`), the nearest
    double (None for infinity) and its unit."""

    exact: sympy.Expr
    value: float | None
    unit: str | None = None
    binding: str | None = None  # for tau*: the admissible constraint that binds (correction E5)

    def __str__(self) -> str:
        from .foundation.numbers import show

        text = "inf" if self.exact == sympy.oo else show(self.exact)
        return f"{text} {self.unit}" if self.unit else text


@dataclass(frozen=True, slots=True, eq=False)
class Report:
    """What `cips-verify check` found for one spec, for a notebook or a script.

    `verdict` is the spec's ('proved' only if every obligation is proved), `obligations` the
    results in the order they ran, `quantities` the exact numbers by their JSON names,
    `counterexamples` each refutation's hand-checkable numbers by obligation id.
    """

    checked: pipeline.Report

    @property
    def name(self) -> str:
        return self.checked.spec.name

    @property
    def verdict(self) -> str:
        return str(self.checked.verdict)

    @property
    def exit_code(self) -> int:
        """The exit code `cips-verify check` gives this spec (docs/reference/exit-codes.md)."""
        return int(self.checked.exit_code)

    @property
    def obligations(self) -> tuple[Result, ...]:
        return self.checked.results

    def obligation(self, id: str) -> Result:
        """The result of obligation `id`, e.g. 'horizon.trigger'."""
        found = [r for r in self.checked.results if r.id == id]
        if not found:
            known = ", ".join(r.id for r in self.checked.results)
            raise KeyError(f"{id!r}: this spec has no such obligation; it has {known}")
        return found[0]

    @property
    def quantities(self) -> Mapping[str, Quantity]:
        from .report.quantities import quantities

        out = {}
        for key, entry in quantities(self.checked).items():
            if key in EXACT:
                exact = EXACT[key](self.checked)
                out[key] = Quantity(sympy.oo if exact is None else exact, entry["value"], entry.get("unit"), entry.get("binding"))
        return out

    @property
    def robust_region(self) -> tuple[str, ...] | None:
        """The robust region A (-) r as constraint texts; None when it is not known exactly."""
        from .foundation.numbers import constraint_text

        region = self.checked.quantities.robust_region
        return None if region is None else tuple(constraint_text(e) for e in region)

    @property
    def counterexamples(self) -> dict[str, str]:
        return {r.id: r.counterexample for r in self.checked.results if r.counterexample and r.verdict is Verdict.REFUTED}

    def to_dict(self, formulas: bool = True) -> dict[str, Any]:
        """The `--format json` object (schema `cips-verify/check/1`)."""
        from .report.json_report import report_dict

        return report_dict(self.checked, formulas)

    def to_json(self, formulas: bool = True) -> str:
        """The text `cips-verify check --format json` prints for this spec."""
        from .report.json_report import render

        text = render([self.checked], self.exit_code, False)
        return text if formulas else _json(self.to_dict(False))

    def certify(self, path: SpecSource) -> Path:
        """Write this spec's certificate to `path` (as `check --certificate FILE`)."""
        from .certificates.writer import write

        target = Path(path)
        write(self.checked, target)
        return target

    def _repr_markdown_(self) -> str:
        rows = [f"**{self.name}**: {self.verdict}", "", "| verdict | obligation | summary |", "|---|---|---|"]
        rows += [f"| {r.verdict} | `{r.id}` | {_cell(r.summary)} |" for r in self.obligations]
        rows += ["", "| quantity | exact | value |", "|---|---|---|"]
        rows += [f"| {key} | {_cell(str(q))} | {q.value!r} |" for key, q in self.quantities.items()]
        rows += [f"\n**{id}** counterexample: {_cell(text)}" for id, text in self.counterexamples.items()]
        return "\n".join(rows) + "\n"

    def _repr_html_(self) -> str:
        from .report.html import fragment

        return fragment(self.checked)

    def __repr__(self) -> str:
        tally = ", ".join(
            f"{sum(r.verdict is v for r in self.obligations)} {v}"
            for v in Verdict
            if any(r.verdict is v for r in self.obligations)
        )
        return f"<cips_verify.Report {self.name}: {self.verdict} ({tally})>"


def _cell(text: str) -> str:
    """Text safe inside a Markdown table cell."""
    return " ".join(text.split()).replace("|", "\\|")


def _json(data: dict) -> str:
    import json

    return json.dumps(data, indent=2, sort_keys=True) + "\n"


def check(spec: SpecSource, *, timeout: float = 10.0, source: str = "<string>", volume: bool = False) -> Report:
    """Prove every obligation of a spec, as `cips-verify check SPEC --timeout TIMEOUT`.

    `timeout` is each obligation's budget in seconds, shared by its queries. `volume=True`, as
    `--volume`, also estimates each SOS inner set's volume ratio (a statistic shown in the
    `erosion.sos` summary, not evidence; off by default, since it samples for seconds).

    >>> import cips_verify
    >>> report = cips_verify.check("specs/uav_slam.yaml")
    >>> report.verdict, report.exit_code
    ('proved', 0)
    >>> report.quantities["tau_star"].exact
    900/361
    >>> report.obligation("horizon.trigger").verdict
    <Verdict.PROVED: 'proved'>
    """
    from .backends.z3_backend import Z3Backend

    if not (isinstance(timeout, (int, float)) and 0 < timeout <= 86400):
        raise UsageError(f"timeout={timeout!r}: give a number of seconds above 0 and at most 86400")
    if not isinstance(volume, bool):
        raise UsageError(f"volume={volume!r}: give True to estimate the SOS inner sets' volume ratios, or False")
    loaded = read(spec, source)
    backend = Z3Backend()
    try:
        return Report(pipeline.check(loaded, backend, float(timeout), volume=volume))
    finally:
        backend.close()


@dataclass(frozen=True, slots=True)
class Rechecked:
    """What `cips-verify recheck` found for one certificate file."""

    path: str
    outcome: str  # 're-verified', 'failed', 'undecided' or 'invalid'
    exit_code: int  # 0, 1, 2 or 3 (docs/how-to/ci-gate.md)
    findings: tuple[str, ...]  # one line per problem: where, and what
    text: str  # the lines `recheck` prints


def recheck(
    certificates: SpecSource | Iterable[SpecSource],
    *,
    root: SpecSource = ".",
    timeout: float = 20.0,
    spec: SpecSource | None = None,
) -> tuple[Rechecked, ...]:
    """Re-verify certificate files with z3 and cvc5, as `cips-verify recheck` (needs cvc5:
    the `recheck` extra). `spec` holds the one certificate against another spec file.

    >>> import tempfile, pathlib, cips_verify
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     written = cips_verify.check("specs/v2v_platoon.yaml").certify(pathlib.Path(tmp) / "v2v.json")
    ...     [done] = cips_verify.recheck(written)
    >>> done.outcome, done.exit_code
    ('re-verified', 0)
    """
    import importlib.util

    from cips_kernel import recheck as rechecker
    from cips_kernel.solvers import Pair

    if importlib.util.find_spec("cvc5") is None:
        raise MissingModule("cvc5", "recheck (the second solver)")
    files = [certificates] if isinstance(certificates, (str, os.PathLike)) else list(certificates)
    if spec is not None and len(files) != 1:
        raise UsageError(f"spec= takes one certificate, got {len(files)}")
    labels = {
        rechecker.OK: "re-verified",
        rechecker.REFUTED: "failed",
        rechecker.UNDECIDED: "undecided",
        rechecker.INVALID: "invalid",
    }
    pair, out = Pair(), []
    try:
        for name in (os.fspath(f) for f in files):
            found = rechecker.recheck(Path(name), Path(root), timeout, pair, name, Path(spec) if spec else None)
            out.append(
                Rechecked(
                    name,
                    labels[found.code],
                    found.code,
                    tuple(f"{f.where}: {f.message}" for f in found.findings),
                    rechecker.describe(found),
                )
            )
    finally:
        pair.close()
    return tuple(out)


def export(
    spec: SpecSource,
    output: SpecSource | None = None,
    *,
    real: str = "double",
    input_bound: int | str | Fraction | None = None,
    timeout: float = 10.0,
) -> dict[str, str]:
    """Check a spec and, only if every obligation is proved, generate its C code, as
    `cips-verify export SPEC --lang c -o OUTPUT` (one static-inline header `<name>.h` and
    `<name>.manifest.json`): file name -> text, written into the directory
    `output` when one is given. An obligation not proved raises `export.plan.NotProved` (its
    `exit_code` is 1 or 2). `input_bound` is exact: an int, a Fraction or a decimal string.

    >>> import cips_verify
    >>> files = cips_verify.export("specs/v2v_platoon.yaml")
    >>> "v2v_platoon.manifest.json" in files
    True
    >>> "v2v_platoon_engine_step" in files["v2v_platoon.h"]
    True
    """
    from .foundation import files as io
    from .codegen.c_printer import files as generate
    from .codegen.floats import FORMATS
    from .codegen.manifest import manifest
    from .codegen.plan import DEFAULT_INPUT_BOUND, plan

    if real not in FORMATS:
        raise UsageError(f"real={real!r}: choose from {', '.join(FORMATS)}")
    if isinstance(input_bound, float):
        raise UsageError(f"input_bound={input_bound!r}: give it exactly, as an int, a Fraction or a decimal string")
    bound = DEFAULT_INPUT_BOUND if input_bound is None else Fraction(input_bound)
    if bound <= 0:
        raise UsageError(f"input_bound={input_bound!r}: give a positive number")
    if output is not None:
        io.require_parent(Path(output), "output")
    exported = plan(check(spec, timeout=timeout).checked, FORMATS[real], bound)
    generated = generate(exported)
    generated[f"{exported.names.prefix}.manifest.json"] = manifest(exported, generated)
    if output is not None:
        out = Path(output)
        io.ensure_directory(out, "output")
        inputs = [] if isinstance(spec, str) and "\n" in spec else [Path(spec)]
        io.refuse_inputs([("output", out / name) for name in generated], inputs)
        for name, text in generated.items():
            io.write_text(out / name, text, "output")
    return generated


@dataclass(frozen=True, slots=True, eq=False)
class Simulation:
    """The table `cips-verify simulate` prints, with its rows as values."""

    table: Any  # simulate.table.Table

    @property
    def violations(self) -> dict[str, int]:
        """Excursions outside A, per policy name."""
        return {row.policy: row.violations for row in self.table.rows}

    @property
    def interventions(self) -> dict[str, tuple[int, ...]]:
        """Regenerations requested, per policy name (one count per run)."""
        return {row.policy: row.interventions for row in self.table.rows}

    def text(self) -> str:
        from .simulation.table import text

        return text(self.table)

    def to_json(self) -> str:
        """The `--format json` text (schema `cips-verify/simulate/1`)."""
        from .simulation.table import to_json

        return to_json([self.table])

    def _repr_markdown_(self) -> str:
        from .simulation.table import markdown

        return markdown(self.table)

    def __str__(self) -> str:
        return self.text()


def simulate(
    spec: SpecSource,
    *,
    scenario: str = "adversary",
    policies: Iterable[str] | None = None,
    rate: str | None = None,
    period: str | None = None,
    threshold: Iterable[str] = (),
    window: str | None = None,
    mode: str = "exact",
    seed: int = 0,
    seeds: int = 1,
    severity: str = "1",
) -> Simulation:
    """Run the runtime engine and the paper's policies on a scenario, as `cips-verify simulate`
    with the same options (numbers as exact strings: rate='25', threshold=['gap >= 6.2']).

    >>> import cips_verify
    >>> run = cips_verify.simulate("specs/v2v_platoon_published.yaml", policies=["canonical", "published"])
    >>> run.violations
    {'canonical': 0, 'published': 47}
    """
    from .cli import simulate as cli
    from .simulation.harness import SCENARIOS, prepare
    from .simulation.table import tabulate

    if scenario not in SCENARIOS:
        raise UsageError(f"scenario={scenario!r}: choose from {', '.join(SCENARIOS)}")
    if mode not in ("exact", "float"):
        raise UsageError(f"mode={mode!r}: choose exact or float")
    if rate is not None and period is not None:
        raise UsageError("give rate= or period=, not both")
    options = cli._parser().parse_args(["-"])  # the command's defaults; the spec is read below
    options.scenario, options.mode, options.seed, options.seeds, options.severity = scenario, mode, seed, seeds, severity
    options.policies = None if policies is None else ",".join(policies)
    options.rate, options.period, options.window, options.threshold = rate, period, window, list(threshold)
    setup = prepare(read(spec))
    chosen = cli._chosen(options, setup)
    runs = cli._runs(options, setup, chosen)
    return Simulation(tabulate(setup.model.name, runs, setup.admissible.texts))


__all__ = ["Quantity", "Rechecked", "Report", "Simulation", "check", "export", "recheck", "simulate"]
