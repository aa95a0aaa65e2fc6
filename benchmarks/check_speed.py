"""End-to-end speed of `cips-verify check` on the V2V spec, against the import floor.

Prints the median of 5 process runs of `cips-verify check specs/v2v_platoon.yaml` and of
`python -c "import z3, sympy"`, their ratio, and whether cvxpy or casadi were imported on the
check path (they must not be). Targets: under 1.5 s, within 2x of the import floor.

    .venv/bin/python benchmarks/check_speed.py
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RUNS = 5


def median_seconds(argv: list[str]) -> float:
    times = []
    for _ in range(RUNS):
        start = time.perf_counter()
        subprocess.run(argv, cwd=ROOT, check=False, capture_output=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def heavy_imports() -> list[str]:
    code = (
        "import sys; from cips_verify.cli import main; main(['check', 'specs/v2v_platoon.yaml']);"
        "print(' '.join(m for m in ('cvxpy', 'casadi') if m in sys.modules), file=sys.stderr)"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    return out.stderr.split()


def main() -> None:
    check = median_seconds([sys.executable, "-m", "cips_verify.cli", "check", "specs/v2v_platoon.yaml"])
    floor = median_seconds([sys.executable, "-c", "import z3, sympy"])
    print(f"check specs/v2v_platoon.yaml   median {check:.3f} s over {RUNS} runs (target < 1.5 s)")
    print(f"python -c 'import z3, sympy'   median {floor:.3f} s")
    print(f"ratio                          {check / floor:.2f}x (target <= 2x)")
    heavy = heavy_imports()
    print(f"cvxpy/casadi imported by check: {', '.join(heavy) if heavy else 'none'}")


if __name__ == "__main__":
    main()
