"""SOS inner sets against Drake on the same programs: solve time and volume ratio.

For the Cassini peanuts of `sos_bench.py` (2-D, 3-D and 4-D at degree 4, 3-D at degree 6) this
compiles the project's SOS program (`cips_verify/sos/problem.py`: in y = scaled x and w = u / r,
find q maximising its integral over [-1, 1]^n such that

    g(x + u) / kappa - q(y) - sum_i s_i(y, w) (1 - y_i^2) - t(y, w) (1 - |w|^2)   is SOS,

s_i, t SOS on the program's own multiplier bases) and poses the same polynomials, the same q
monomials, the same multiplier bases and the same objective in Drake's MathematicalProgram
(NewSosPolynomial, AddSosConstraint, which picks the free SOS term's basis by its own Newton
polytope). A second variant hands Drake our Gram blocks too (sign-flip blocks, the pruned free
term; one SOS polynomial per block), to show how much of the lead is the program's structure
and how much the road to the solver. Drake is a benchmark peer only, never a dependency: its
half runs in another interpreter (`--drake-python`, a venv with `pip install drake`) as
`sos_vs_drake.py --worker`, which imports numpy and pydrake only and answers JSON lines.

Timing is the solve alone, after a warm-up, median of RUNS alternating runs: ours is
`sdp.solve` (building Clarabel's arrays from the program and solving), Drake's is `Solve`
(its conversion to the solver's form and the solve); building either program is not timed.
Ours then has an exact check (`rounding.py`, `verify.py`), timed apart; Drake's answer stays
numeric. Volume ratios use the same Monte Carlo samples (same seed, same box) for every set:
ours is the verified certificate's set; Drake's is {x in box : q(x) >= 0} for Drake's numeric
q, taken as it is, so the ratios compare the programs' optima, not their soundness.

    .venv/bin/python benchmarks/sos_vs_drake.py --drake-python PATH [--runs 5] [--samples 5000]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DRAKE_SOLVERS = ("CSDP", "Clarabel", "SCS")
VARIANTS = {
    "own": "as a user writes it (its own bases: AddSosConstraint, one Gram matrix per multiplier)",
    "blocks": "given our Gram blocks (one SOS polynomial per block; where the lead is the structure)",
}
CASES = "2x4,3x4,4x4,3x6:CSDP"  # 3-D degree 6 in Drake's Clarabel took 577 s a solve, SCS 102 s, CSDP 16 s


# ---- Drake's half: runs in the Drake interpreter, imports numpy and pydrake only ----------------


def worker() -> int:
    """Answer JSON lines: {"op": "load", "program": ..., "variant": v} builds the program in
    that variant (VARIANTS), {"op": "solve", "variant": v, "solver": name} solves it once and
    returns the time, the status and q's coefficients."""
    from pydrake.solvers import ClarabelSolver, CsdpSolver, ScsSolver

    solvers = {"CSDP": CsdpSolver(), "Clarabel": ClarabelSolver(), "SCS": ScsSolver()}
    programs = {}
    for line in sys.stdin:
        request = json.loads(line)
        if request["op"] == "load":
            start = time.perf_counter()
            programs[request["variant"]] = _drake_program(request["program"], request["variant"] == "blocks")
            reply = {"build_seconds": time.perf_counter() - start}
        else:
            solver = solvers[request["solver"]]
            prog, coefficients = programs[request["variant"]]
            start = time.perf_counter()
            result = solver.Solve(prog, None, None)
            seconds = time.perf_counter() - start
            ok = result.is_success()
            reply = {
                "seconds": seconds,
                "status": str(result.get_solution_result()).split(".")[-1],
                "q": [float(v) for v in result.GetSolution(coefficients)] if ok else None,
            }
        print(json.dumps(reply), flush=True)
    return 0


def _drake_program(data: dict, blocks: bool):
    """As a Drake user writes it (one SOS polynomial per multiplier on its whole basis, the free
    term by AddSosConstraint), or with our blocks: one SOS polynomial per Gram block, the free
    term matched coefficient by coefficient to a sum of them."""
    import numpy as np
    from pydrake.solvers import MathematicalProgram
    from pydrake.symbolic import Monomial, Polynomial

    prog = MathematicalProgram()
    xs = prog.NewIndeterminates(data["nvars"], "z")

    def monomial(exponents) -> Monomial:
        return Monomial({x: e for x, e in zip(xs, exponents) if e})

    def poly(items) -> Polynomial:
        return Polynomial({monomial(m): c for m, c in items})

    coefficients = prog.NewContinuousVariables(len(data["q"]), "q")
    p = poly(data["target"]) - Polynomial({monomial(m): c for m, c in zip(data["q"], coefficients)})

    def sos(parts) -> Polynomial:
        return sum((prog.NewSosPolynomial(np.array([monomial(m) for m in basis]))[0] for basis in parts), Polynomial())

    for premise in data["premises"]:
        parts = premise["blocks"] if blocks else [[m for block in premise["blocks"] for m in block]]
        p -= sos(parts) * poly(premise["poly"])
    if blocks:
        prog.AddEqualityConstraintBetweenPolynomials(p, sos(data["sigma"]))
    else:
        prog.AddSosConstraint(p)
    prog.AddLinearCost(-np.array(data["moments"]), 0.0, coefficients)
    return prog, coefficients


@dataclass(frozen=True, slots=True)
class Row:
    """One case, measured: medians of the timed runs; Drake's entries keyed by (variant, solver)."""

    n: int
    degree: int
    margin: float  # the margin our timed solves use
    solve: float
    check: float
    objective: float  # the integral of our q (scaled program)
    drake: dict[tuple[str, str], tuple[float, str]]  # seconds, Drake's status
    drake_objectives: dict[tuple[str, str], float]
    drake_build: dict[str, float]  # per variant, not timed
    volumes: dict[str, object]  # "ours" and Drake solvers (its own bases): VolumeRatio


# ---- Our half ----------------------------------------------------------------------------------


def _exchange(program) -> dict:
    """The program's polynomials and bases as plain JSON (floats: Drake's side is numeric)."""
    return {
        "nvars": 2 * program.problem.n,
        "target": [[list(m), float(c)] for m, c in program.target.items()],
        "q": [list(m) for m in program.q_monomials],
        "moments": [float(m) for m in program.moments],
        "premises": [
            {"poly": [[list(m), float(c)] for m, c in p.poly.items()], "blocks": [[list(m) for m in block] for block in p.blocks]}
            for p in program.premises
        ],
        "sigma": [[list(m) for m in block] for block in program.sigma],
    }


class Drake:
    """The worker process in the Drake interpreter, one request at a time."""

    def __init__(self, python: str) -> None:
        self._process = subprocess.Popen(
            [python, str(Path(__file__).resolve()), "--worker"], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True
        )

    def ask(self, request: dict) -> dict:
        self._process.stdin.write(json.dumps(request) + "\n")
        self._process.stdin.flush()
        line = self._process.stdout.readline()
        if not line:
            raise RuntimeError(f"the Drake worker stopped (exit code {self._process.wait()})")
        return json.loads(line)

    def close(self) -> None:
        self._process.stdin.close()
        self._process.wait()


def _drake_region(program, coefficients: list[float]):
    """Drake's q over the original coordinates, x = centre + halfwidth y, exactly from its floats."""
    from fractions import Fraction

    import sympy

    from cips_verify.sos.certificate import terms

    problem = program.problem
    xs = sympy.symbols(f"x0:{problem.n}")
    ys = [(x - sympy.Rational(c)) / sympy.Rational(h) for x, c, h in zip(xs, problem.center, problem.halfwidth)]
    expr = sympy.Add(
        *[
            sympy.Rational(Fraction(v)) * sympy.Mul(*[y**e for y, e in zip(ys, m[: problem.n])])
            for m, v in zip(program.q_monomials, coefficients)
        ]
    )
    poly = sympy.Poly(sympy.expand(expr), *xs)
    return terms({tuple(m): Fraction(int(c.p), int(c.q)) for m, c in poly.terms()})


def _with_region(certificate, region):
    """The certificate's claim with another inner set: only for sampling its volume."""
    from dataclasses import replace

    return replace(certificate, claim=replace(certificate.claim, region=(region, *certificate.claim.region[1:])))


def case(n: int, degree: int, solvers: tuple[str, ...], drake: Drake, runs: int, samples: int, solve_exact: Callable) -> Row:
    from sos_bench import problem

    from cips_verify.sos.inner import inner_set
    from cips_verify.sos.rounding import candidate
    from cips_verify.sos.sdp import solve
    from cips_verify.sos.verify import failure
    from cips_verify.sos.volume import volume_ratio

    found = inner_set(problem(n, degree))  # also the warm-up of our side
    if found.certificate is None:
        raise RuntimeError(f"{n}-D degree {degree}: no certificate ({found.reason})")
    program, margin = found.program, found.attempts[-1].margin
    data = _exchange(program)
    build = {v: drake.ask({"op": "load", "program": data, "variant": v})["build_seconds"] for v in VARIANTS}
    peers = [(v, name) for v in VARIANTS for name in solvers]
    answers = {peer: drake.ask({"op": "solve", "variant": peer[0], "solver": peer[1]}) for peer in peers}  # warm-up
    ours, checks, theirs = [], [], {peer: [] for peer in peers}
    for _ in range(runs):  # alternating: ours, then each Drake variant and solver, in every run
        start = time.perf_counter()
        numeric = solve(program, margin)
        ours.append(time.perf_counter() - start)
        start = time.perf_counter()
        certificate, why = candidate(program, numeric)
        why = why or failure(certificate)
        if why:
            raise RuntimeError(f"{n}-D degree {degree}: a timed run's answer did not verify ({why})")
        checks.append(time.perf_counter() - start)
        for peer in peers:
            answers[peer] = drake.ask({"op": "solve", "variant": peer[0], "solver": peer[1]})
            theirs[peer].append(answers[peer]["seconds"])
    volumes = {"ours": volume_ratio(found.certificate, solve_exact, samples=samples)}
    for name in solvers:
        answer = answers[("own", name)]
        if answer["q"] is not None:
            drake_set = _with_region(found.certificate, _drake_region(program, answer["q"]))
            volumes[name] = volume_ratio(drake_set, solve_exact, samples=samples)
    moments = [float(m) for m in program.moments]
    objectives = {
        peer: sum(a * b for a, b in zip(moments, answer["q"])) for peer, answer in answers.items() if answer["q"] is not None
    }
    return Row(
        n,
        degree,
        margin,
        statistics.median(ours),
        statistics.median(checks),
        numeric.objective,
        {peer: (statistics.median(t), answers[peer]["status"]) for peer, t in theirs.items()},
        objectives,
        build,
        volumes,
    )


def _row(cells: list[str]) -> str:
    return "| " + " | ".join(cells) + " |"


def _header(cells: list[str]) -> list[str]:
    return [_row(cells), "|" + "---|" * len(cells)]


def timing_table(rows: list[Row], variant: str) -> list[str]:
    out = _header(
        [
            "n, degree",
            "ours: solve",
            "ours: exact check",
            *(f"Drake {s}" for s in DRAKE_SOLVERS),
            "Drake-best / ours (solve)",
            "Drake-best / ours (solve + check)",
        ]
    )
    for r in rows:
        drake = {s: found for (v, s), found in r.drake.items() if v == variant}
        best = min((t for t, status in drake.values() if status == "kSolutionFound"), default=None)
        cells = [f"{r.n}, {r.degree}", f"{r.solve * 1000:.1f} ms (margin {r.margin:g})", f"{r.check * 1000:.1f} ms"]
        cells += [_time(*drake[s]) if s in drake else "not run" for s in DRAKE_SOLVERS]
        cells += [f"{best / r.solve:.1f}x", f"{best / (r.solve + r.check):.1f}x"] if best else ["-", "-"]
        out.append(_row(cells))
    return out


def sets_table(rows: list[Row]) -> list[str]:
    out = _header(
        [
            "n, degree",
            "integral of q: ours",
            *(f"Drake {s}" for s in DRAKE_SOLVERS),
            "volume ratio: ours (verified)",
            *(f"Drake {s} (numeric)" for s in DRAKE_SOLVERS),
        ]
    )
    for r in rows:
        objectives = r.drake_objectives
        cells = [f"{r.n}, {r.degree}", f"{r.objective:.6f}"]
        cells += [f"{objectives[('own', s)]:.6f}" if ("own", s) in objectives else "-" for s in DRAKE_SOLVERS]
        cells += [_ratio(r.volumes.get(k)) for k in ("ours", *DRAKE_SOLVERS)]
        out.append(_row(cells))
    return out


def _time(seconds: float, status: str) -> str:
    shown = f"{seconds:.2f} s" if seconds >= 10 else f"{seconds * 1000:.1f} ms"
    return shown + ("" if status == "kSolutionFound" else f" ({status})")


def _ratio(v) -> str:
    return "-" if v is None else f"{v.ratio:.3f} ({v.low:.3f}-{v.high:.3f})"


def _parse_case(spec: str, parser: argparse.ArgumentParser) -> tuple[int, int, tuple[str, ...]]:
    """'3x6:CSDP+SCS' -> (3, 6, ("CSDP", "SCS")); without ':' every Drake solver."""
    size, _, names = spec.partition(":")
    try:
        n, degree = (int(v) for v in size.split("x"))
    except ValueError:
        parser.error(f"--cases {spec!r}: write n x degree, e.g. 3x6 or 3x6:CSDP")
    solvers = tuple(names.split("+")) if names else DRAKE_SOLVERS
    unknown = set(solvers) - set(DRAKE_SOLVERS)
    if unknown:
        parser.error(f"--cases {spec!r}: unknown Drake solver(s) {sorted(unknown)}; use {'+'.join(DRAKE_SOLVERS)}")
    return n, degree, solvers


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--drake-python",
        default=os.environ.get("DRAKE_PYTHON", "python3"),
        help="an interpreter that can import pydrake (default: $DRAKE_PYTHON, else python3)",
    )
    parser.add_argument("--runs", type=int, default=5, help="timed runs per tool, alternating (median)")
    parser.add_argument("--samples", type=int, default=5000, help="Monte Carlo samples per volume ratio")
    parser.add_argument(
        "--cases",
        default=CASES,
        help="n x degree pairs, each optionally with the Drake solvers to run, e.g. 2x4,3x6:CSDP+SCS "
        f"(default: all of {'+'.join(DRAKE_SOLVERS)})",
    )
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        return worker()
    sys.path[:0] = [str(ROOT), str(ROOT / "benchmarks")]
    probe = subprocess.run([args.drake_python, "-c", "import pydrake"], capture_output=True, text=True)
    if probe.returncode:
        print(f"{args.drake_python!r} cannot import pydrake; pass --drake-python with a venv that has `pip install drake`")
        return 2
    from cips_verify.backends.z3_backend import Z3Backend

    cases = [_parse_case(spec, parser) for spec in args.cases.split(",")]
    backend, drake = Z3Backend(), Drake(args.drake_python)
    rows = []
    try:
        for n, degree, solvers in cases:
            rows.append(case(n, degree, solvers, drake, args.runs, args.samples, backend.solve))
            built = ", ".join(f"{seconds:.2f} s" for seconds in rows[-1].drake_build.values())
            print(f"{n}-D degree {degree} done (Drake builds {built}, not timed)", file=sys.stderr, flush=True)
    finally:
        drake.close()
        backend.close()
    print(
        f"Solve times: median of {args.runs} alternating runs after a warm-up; ours solves at the first margin "
        "its exact check accepts, Drake at margin 0 (the same program otherwise). Drake's answer is numeric; ours "
        "is then checked exactly (column 3). Drake-best is the fastest Drake solver that ran. Volume ratios: "
        f"{args.samples} Monte Carlo samples, the same for every set, with 95% intervals; Drake's set is its "
        "numeric q >= 0, unchecked.\n"
    )
    for variant, label in VARIANTS.items():
        print(f"Drake {label}:\n")
        print("\n".join(timing_table(rows, variant)))
        print()
    print("The inner sets (Drake as a user writes it):\n")
    print("\n".join(sets_table(rows)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
