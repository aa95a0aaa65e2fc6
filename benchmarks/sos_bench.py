"""SOS under-approximation: solve + exact check times, volume ratios, and a peer toolkit.

Targets (this 2-core machine, solve plus exact check, cvxpy already imported):
2-D degree 4 under 0.5 s with volume ratio >= 0.95; 3-D degree 4 under 2 s with >= 0.90;
4-D degree 4 under 20 s; 3-D degree 6 under 60 s. The sets are the Cassini peanuts of
specs/peanut_3d.yaml (product of squared distances to (+-1, 0, ...) at most 1.5, r = 0.1, the
tight box [-1.5, 1.5] x [-0.65, 0.65]^(n-1)). Also: the 6-D ball's exact identity certificate,
and the same 2-D and 3-D degree-4 programs in the `SumOfSquares` package (picos + cvxopt),
a peer toolkit installed for this benchmark only (`pip install SumOfSquares`; skipped with a
message when missing). Medians of RUNS runs.

    .venv/bin/python benchmarks/sos_bench.py [--samples 20000]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from fractions import Fraction as F
from pathlib import Path

import sympy

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cips_verify.sos.inner import inner_set  # noqa: E402
from cips_verify.sos.polys import to_terms  # noqa: E402
from cips_verify.sos.problem import ErosionProblem  # noqa: E402
from cips_verify.sos.volume import volume_ratio  # noqa: E402

RUNS = 3
B4, RADIUS, HALF_X, HALF_Y = F(3, 2), F(1, 10), F(3, 2), F(13, 20)
TARGETS = [(2, 4, 0.5, 0.95), (3, 4, 2.0, 0.90), (4, 4, 20.0, None), (3, 6, 60.0, None)]


def peanut_expr(xs):
    rest = sum(x**2 for x in xs[1:])
    return sympy.Rational(B4.numerator, B4.denominator) - ((xs[0] - 1) ** 2 + rest) * ((xs[0] + 1) ** 2 + rest)


def problem(n: int, degree: int) -> ErosionProblem:
    xs = sympy.symbols(f"x0:{n}")
    lo = (-HALF_X,) + (-HALF_Y,) * (n - 1)
    return ErosionProblem(
        tuple(x.name for x in xs), to_terms(peanut_expr(xs), xs), "euclidean", RADIUS, lo, tuple(-v for v in lo), degree
    )


def ours(samples: int) -> list[str]:
    from cips_verify.backends.z3_backend import Z3Backend

    backend = Z3Backend()  # decides the samples the volume optimiser leaves open
    try:
        return _ours(samples, backend.solve)
    finally:
        backend.close()


def _ours(samples: int, solve) -> list[str]:
    rows = [
        "| n, degree | SDP (CLARABEL) | exact check | total | target | volume ratio (95% CI) | blocks |",
        "|---|---|---|---|---|---|---|",
    ]
    inner_set(problem(2, 4))  # warm-up: cvxpy import and first canonicalisation
    for n, degree, limit, ratio_target in TARGETS:
        runs = [inner_set(problem(n, degree)) for _ in range(RUNS)]
        solve = statistics.median(sum(a.solve_seconds for a in r.attempts) for r in runs)
        exact = statistics.median(sum(a.check_seconds for a in r.attempts) for r in runs)
        total = statistics.median(r.seconds for r in runs)
        cert = runs[0].certificate
        v = volume_ratio(cert, solve, samples=samples) if cert is not None else None
        ratio = f"{v.ratio:.3f} ({v.low:.3f}-{v.high:.3f})" if v else "no certificate"
        ok = total < limit and (ratio_target is None or (v is not None and v.ratio >= ratio_target))
        target = f"< {limit:g} s" + (f", >= {ratio_target}" if ratio_target else "")
        blocks = sorted((len(b) for b in runs[0].program.sigma), reverse=True)
        rows.append(
            f"| {n}, {degree} | {solve:.3f} s | {exact:.3f} s | {total:.3f} s | {target} {'ok' if ok else 'MISSED'} "
            f"| {ratio} | {blocks} |"
        )
    return rows


def ball_6d() -> str:
    from cips_verify.model import build
    from cips_verify.sos.identity import identity_certificate
    from cips_verify.sos.verify import verify
    from cips_verify.spec import load_spec

    model = build(load_spec(ROOT / "specs" / "ball_6d.yaml"))
    piece = model.pieces[0]
    radius = model.radius(piece)
    times = []
    for _ in range(RUNS):
        start = time.perf_counter()
        cert = identity_certificate(piece.shape, model.norm, model.symbols, piece.expr, piece.eroded(radius), radius)
        assert cert is not None and verify(cert)
        times.append(time.perf_counter() - start)
    return f"6-D ball erosion, exact identity certificate (build + verify): {statistics.median(times) * 1000:.1f} ms"


def peer(n: int, degree: int) -> tuple[float, str]:
    """The same scaled program (no symmetry reduction, no exact check) in SumOfSquares + picos/cvxopt.

    It gets our scaling (y in [-1, 1]^n, w in the unit ball, coefficients <= 1): unscaled,
    cvxopt stops with an unknown primal state.
    """
    from SumOfSquares import SOSProblem, poly_variable

    from cips_verify.sos.problem import compile_program

    program = compile_program(problem(n, degree))
    ys, ws = sympy.symbols(f"y0:{n}"), sympy.symbols(f"w0:{n}")
    variables = [*ys, *ws]
    target = sum(
        sympy.Rational(c.numerator, c.denominator) * sympy.Mul(*[v**e for v, e in zip(variables, m)])
        for m, c in program.target.items()
    )
    start = time.perf_counter()
    prob = SOSProblem()
    q = poly_variable("q", list(ys), program.degree)
    expr = target - q
    s0 = poly_variable("s0", variables, program.degree - 2)
    prob.add_sos_constraint(s0, variables)
    expr -= s0 * (1 - sum(w**2 for w in ws))
    for i, y in enumerate(ys):
        s = poly_variable(f"s{i + 1}", variables, program.degree - 2)
        prob.add_sos_constraint(s, variables)
        expr -= s * (1 - y**2)
    prob.add_sos_constraint(sympy.expand(expr), variables)
    moment = 0
    for mono, coeff in sympy.Poly(q, *ys).terms():
        m = coeff
        for e in mono:
            m *= 0 if e % 2 else sympy.Rational(2, e + 1)
        moment += m
    prob.set_objective("max", prob.sym_to_var(moment))
    solution = prob.solve(solver="cvxopt", primals=None)  # report its state rather than stop on it
    return time.perf_counter() - start, str(solution.claimedStatus)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=20000, help="Monte Carlo samples per volume ratio")
    args = parser.parse_args()
    print("\n".join(ours(args.samples)))
    print()
    print(ball_6d())
    print()
    try:
        import SumOfSquares  # noqa: F401
    except ImportError:
        print("peer: SumOfSquares is not installed (pip install SumOfSquares); comparison skipped")
        return 0
    print("| n, degree | cips-verify SDP + exact check | SumOfSquares (picos, cvxopt), no exact check | its state | ratio |")
    print("|---|---|---|---|---|")
    for n, degree in ((2, 4), (3, 4)):
        mine = statistics.median(inner_set(problem(n, degree)).seconds for _ in range(RUNS))
        answers = [peer(n, degree) for _ in range(RUNS)]
        theirs = statistics.median(t for t, _ in answers)
        print(f"| {n}, {degree} | {mine:.3f} s | {theirs:.3f} s | {answers[0][1]} | {theirs / mine:.1f}x |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
