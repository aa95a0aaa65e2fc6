"""Speed and size of the generated C for the V2V and UAV specs, next to the physical limit.

For each spec: ns per membership test (`<name>_in_robust_region`, inlined from the header and
called through a function pointer to its external wrapper), ns per engine step (`<name>_engine_step`), and a
hand-written single comparison (`d >= 6.4` for V2V, `e <= 0.8627...` for UAV) as the floor. All
at -O2 over 2^20 inputs drawn around the threshold, in 15 passes. Each pass times the
hand-written comparison and the inlined test back to back, in an order that alternates from pass
to pass, and the ratio is the median over the passes of inline / hand within a pass: an unpaired
best-of in a fixed order puts a slow moment of a shared machine on one side only, and reported
"NOT met" for a test that compiles to the hand-written comparison. The ns columns are
medians over the passes. Then bytes of code and static data (`size`) of the unit of external
wrappers (c_printer.abi_unit: every function of the header, once) and of the engine state
(sizeof), also for every other spec in specs/ that exports. Target: the inlined test within 1.5x of the hand-written comparison.

    .venv/bin/python benchmarks/export_speed.py
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from cips_verify.backends.z3_backend import Z3Backend
from cips_verify.pipeline import check
from cips_verify.codegen import FORMATS, NotProved, files, plan
from cips_verify.codegen.c_printer import abi_unit
from cips_verify.spec import load_spec

ROOT = Path(__file__).resolve().parent.parent
SPECS = {"v2v_platoon": ("gap >= 6.4", "x >= 6.4"), "uav_slam": ("e <= 0.8627", "x <= 0.86272062641256")}
FLAGS = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic"]

BENCH = r"""#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "{prefix}.h"

#define N (1u << 20)
#define PASSES 15
static double inputs[N];
static volatile unsigned long sink;
bool abi_{prefix}_in_robust_region(double x);
static bool (*volatile called)(double) = abi_{prefix}_in_robust_region;

static double now(void)
{{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}}

/* one pass over the inputs: ns per input (each pass with an engine of its own, as a local) */
#define PASS(name, body) static double name(void) {{ \
        {prefix}_engine engine; unsigned long count = 0; unsigned i; double start; \
        {prefix}_engine_init(&engine); start = now(); \
        for (i = 0; i < N; ++i) {{ body; }} \
        start = now() - start; sink += count; return start / N; \
    }}
PASS(hand, count += inputs[i] {hand})
PASS(inlined, count += {prefix}_in_robust_region(inputs[i]))
PASS(call, count += called(inputs[i]))
PASS(step, count += {prefix}_engine_step(&engine, inputs[i]))

static int ascending(const void *a, const void *b)
{{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}}

static double median(double *v)
{{
    qsort(v, PASSES, sizeof v[0], ascending);
    return v[PASSES / 2];
}}

int main(void)
{{
    unsigned long state = 12345u;
    unsigned i;
    int pass;
    double h[PASSES], in[PASSES], ratio[PASSES], c[PASSES], s[PASSES];
    for (i = 0; i < N; ++i) {{
        state = state * 6364136223846793005ul + 1442695040888963407ul;
        inputs[i] = {scale} * (double)(state >> 11) / 9007199254740992.0;
    }}
    for (pass = 0; pass < PASSES; ++pass) {{
        if (pass % 2 == 0) {{ h[pass] = hand(); in[pass] = inlined(); }}
        else {{ in[pass] = inlined(); h[pass] = hand(); }}
        ratio[pass] = in[pass] / h[pass];
        c[pass] = call();
        s[pass] = step();
    }}
    printf("ratio %.3f\n", median(ratio));
    printf("hand %.3f\n", median(h));
    printf("inline %.3f\n", median(in));
    printf("call %.3f\n", median(c));
    printf("step %.3f\n", median(s));
    printf("state %u\n", (unsigned)sizeof({prefix}_engine));
    return (int)(sink & 0u);
}}
"""


def _object(p, gcc: str, work: Path) -> Path:
    """The header and its unit of external wrappers, compiled at -O2."""
    for filename, text in files(p).items():
        (work / filename).write_text(text)
    (work / "abi.c").write_text(abi_unit(p))
    obj = work / f"{p.names.prefix}.o"
    subprocess.run([gcc, *FLAGS, "-c", str(work / "abi.c"), "-o", str(obj)], check=True)
    return obj


def measure(name: str, hand: str, gcc: str, work: Path, backend: Z3Backend) -> dict[str, float]:
    p = plan(check(load_spec(ROOT / "specs" / f"{name}.yaml"), backend, 30.0), FORMATS["double"])
    obj = _object(p, gcc, work)
    threshold = float(hand.split()[-1])
    (work / "bench.c").write_text(BENCH.format(prefix=p.names.prefix, hand=hand.split(" ", 1)[1], scale=2 * threshold))
    subprocess.run([gcc, *FLAGS, str(work / "bench.c"), str(obj), "-o", str(work / "bench")], check=True)
    out = dict(
        line.split()
        for line in subprocess.run([str(work / "bench")], capture_output=True, text=True, check=True).stdout.splitlines()
    )
    text, data, bss = (
        subprocess.run(["size", str(obj)], capture_output=True, text=True, check=True).stdout.splitlines()[1].split()[:3]
    )
    return {**{k: float(v) for k, v in out.items()}, "text": int(text), "data": int(data), "bss": int(bss)}


def sizes(gcc: str, work: Path, backend: Z3Backend) -> list[tuple[str, int, int, int]]:
    """(spec, code bytes, data bytes, state bytes) for every spec in specs/ that exports."""
    rows = []
    for path in sorted((ROOT / "specs").glob("*.yaml")):
        try:
            p = plan(check(load_spec(path), backend, 30.0), FORMATS["double"])
        except NotProved:
            continue
        obj = _object(p, gcc, work)
        text, data, bss = (
            subprocess.run(["size", str(obj)], capture_output=True, text=True, check=True).stdout.splitlines()[1].split()[:3]
        )
        (work / "state.c").write_text(
            f'#include <stdio.h>\n#include "{p.names.prefix}.h"\n'
            f'int main(void) {{ printf("%u", (unsigned)sizeof({p.names.prefix}_engine)); return 0; }}\n'
        )
        subprocess.run([gcc, *FLAGS, str(work / "state.c"), str(obj), "-o", str(work / "state")], check=True)
        state = int(subprocess.run([str(work / "state")], capture_output=True, text=True, check=True).stdout)
        rows.append((path.stem, int(text), int(data) + int(bss), state))
    return rows


def main() -> int:
    gcc = shutil.which("gcc")
    if gcc is None:
        print("gcc is not installed", file=sys.stderr)
        return 1
    backend = Z3Backend()
    rows = []
    try:
        for name, (label, hand) in SPECS.items():
            with tempfile.TemporaryDirectory() as tmp:
                rows.append((name, label, measure(name, hand, gcc, Path(tmp), backend)))
        with tempfile.TemporaryDirectory() as tmp:
            table = sizes(gcc, Path(tmp), backend)
    finally:
        backend.close()
    print(
        f"{'spec':<13} {'hand-written':>20} {'in_robust_region':>17} {'ratio':>6} {'via call':>9} {'engine step':>12}"
        f" {'code B':>7} {'data B':>7} {'state B':>8}"
    )
    for name, label, m in rows:
        print(
            f"{name:<13} {label + ' ' + format(m['hand'], '.2f') + ' ns':>20} {m['inline']:>14.2f} ns {m['ratio']:>6.2f}"
            f" {m['call']:>6.2f} ns {m['step']:>9.2f} ns {m['text']:>7} {m['data'] + m['bss']:>7} {int(m['state']):>8}"
        )
    print(f"\n{'spec (-O2, double)':<22} {'code B':>7} {'data B':>7} {'state B':>8}")
    for name, code, data, state in table:
        print(f"{name:<22} {code:>7} {data:>7} {state:>8}")
    worst = max(m["ratio"] for _, _, m in rows)
    print(
        f"target: inlined test within 1.5x of the hand-written comparison: {'met' if worst <= 1.5 else 'NOT met'} "
        f"(worst {worst:.2f}x)"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
