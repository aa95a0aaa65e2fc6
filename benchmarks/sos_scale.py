"""How `check` scales with the dimension on the n-D Cassini peanut: wall time, peak memory and
the SOS block sizes of the distance program (the certified bracket of tau* and tau_dt).

The specs are those of specs/peanut_6d.yaml at other sizes: ((x0 - 1)^2 + R)((x0 + 1)^2 + R)
<= 1.5 with R the sum of the other squares, drift 0.25 (euclidean), dt 0.2, L_reg 0.2, reset
(1, 0, ..., 0), box [-1.5, 1.5] x [-0.65, 0.65]^(n-1); they are written into a temporary
directory. Each size is one `cips-verify check` child process, run once (the machine is
shared): its wall time, the peak resident set of the children so far (getrusage of
RUSAGE_CHILDREN: the largest child's, so give the sizes in increasing order) and its verdict
line are printed, with the distance program's Gram block sizes after the sign-flip
blocks and the Newton pruning next to the one dense block over every monomial of degree
<= d/2 that it replaces. A child still running after --timeout seconds is stopped.

    .venv/bin/python benchmarks/sos_scale.py 10 12 16 24 [--degree 4] [--timeout 600]
"""

from __future__ import annotations

import argparse
import os
import resource
import signal
import subprocess
import sys
import tempfile
import time
from fractions import Fraction
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cips_verify.sos.basis import monomials  # noqa: E402
from cips_verify.sos.distance import Space, ball_program  # noqa: E402
from cips_verify.sos.blocks import estimate  # noqa: E402
from cips_verify.sos.certificate import terms  # noqa: E402


def spec(n: int, degree: int) -> str:
    """The peanut of specs/peanut_6d.yaml in n coordinates x0..x(n-1)."""
    xs = [f"x{i}" for i in range(n)]
    rest = " + ".join(f"{x}**2" for x in xs[1:])
    box = ", ".join(f"{x}: [{'-1.5, 1.5' if i == 0 else '-0.65, 0.65'}]" for i, x in enumerate(xs))
    reset = ", ".join(f"{x}: {1 if i == 0 else 0}" for i, x in enumerate(xs))
    return (
        f"cips: 1\nname: peanut-{n}d\nsummary: The Cassini peanut in {n}-D.\n"
        f"space:\n  coordinates: [{', '.join(xs)}]\n"
        f"admissible:\n  - ((x0 - 1)**2 + {rest})*((x0 + 1)**2 + {rest}) <= 1.5\n"
        f"drift:\n  lipschitz: 0.25\ntiming:\n  sample_period: 0.2\n  latency: 0.2\n"
        f"regeneration:\n  reset: {{{reset}}}\nwindow: 60\n"
        f"sos:\n  degree: {degree}\n  box: {{{box}}}\n"
    )


def peanut_terms(n: int):
    """-(the peanut's left side) + 3/2 as exact terms: the g >= 0 of the distance program."""

    def square(i: int, shift: int) -> dict:
        out: dict = {}
        for j in range(n):
            e = tuple(2 * (k == j) for k in range(n))
            out[e] = out.get(e, 0) + 1
        if shift:
            out[tuple(int(k == 0) for k in range(n))] = -2 * shift
            out[(0,) * n] = out.get((0,) * n, 0) + 1
        return out

    a, b = square(0, 1), square(0, -1)
    g: dict = {(0,) * n: Fraction(3, 2)}
    for ma, ca in a.items():
        for mb, cb in b.items():
            m = tuple(x + y for x, y in zip(ma, mb))
            g[m] = g.get(m, 0) - Fraction(ca * cb)
    return terms(g)


def blocks(n: int, degree: int) -> str:
    """The distance program's Gram block sizes, and the dense block it replaces."""
    point = (Fraction(1),) + (Fraction(0),) * (n - 1)
    program = ball_program(peanut_terms(n), point, Space(tuple(f"x{i}" for i in range(n)), "euclidean"), degree)
    sizes = sorted(program.sizes, reverse=True)
    shown = ", ".join(f"{s}x{sizes.count(s)}" for s in sorted(set(sizes), reverse=True))
    dense = len(monomials(n, program.half))
    size = estimate(program.sizes, program.rows)
    return f"distance blocks {shown} (dense before: {dense}); {program.rows} rows, estimate {size.describe()}"


def run(n: int, degree: int, timeout: float, directory: Path) -> str:
    path = directory / f"peanut_{n}d.yaml"
    path.write_text(spec(n, degree))
    command = [str(ROOT / ".venv" / "bin" / "cips-verify"), "check", "--quiet", str(path)]
    start = time.perf_counter()
    child = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        out, _ = child.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(child.pid, signal.SIGKILL)
        out = f"no answer in {timeout:g} s"
        child.wait()
    wall = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 2**20  # KiB -> GiB
    line = next((t for t in out.splitlines() if "peanut" in t), out.strip().splitlines()[-1] if out.strip() else "")
    return f"{n}-D degree {degree}: {wall:.1f} s, peak RSS {peak:.2f} GiB, exit {child.returncode}: {line.strip()}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sizes", nargs="+", type=int)
    parser.add_argument("--degree", type=int, default=4)
    parser.add_argument("--timeout", type=float, default=600.0)
    parser.add_argument("--blocks-only", action="store_true", help="print the block sizes, run no check")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.sizes:
            print(blocks(n, args.degree), flush=True)
            if not args.blocks_only:
                print(run(n, args.degree, args.timeout, Path(tmp)), flush=True)


if __name__ == "__main__":
    main()
