"""The generated header builds cleanly, links at -O0 with nothing but itself (static inline), runs
clean under sanitizers, and depends on nothing: no libc or libm symbol, no writable static data (all state is in the caller's
struct; read-only data is the pool of float literals).
"""

from __future__ import annotations

import itertools
import os
import random
import shutil
import subprocess

from fractions import Fraction

import pytest

from cips_verify.codegen.c_printer import threshold_macro
from cips_verify.codegen.floats import hex_literal, round_to

from .conftest import PER_SPEC, STRICT, a_reset, run, write, write_shim

EXTRA = ["-Wshadow", "-Wconversion", "-Wdouble-promotion", "-Wcast-qual", "-Wstrict-prototypes"]

# each coordinate takes every one of these; the thresholds and bounds are added per plan
SPECIAL = [
    "NAN",
    "-NAN",
    "INFINITY",
    "-INFINITY",
    "0.0",
    "-0.0",
    "{min}",
    "-{min}",
    "{true_min}",
    "{max}",
    "-{max}",
    "1e30{suffix}",
    "-1e30{suffix}",
]

HARNESS = """#include <float.h>
#include <math.h>
#include <stdio.h>
#include "{prefix}.h"

int main(void)
{{
    const {real} values[] = {{ {values} }};
    static const unsigned char picks[][{n}] = {{ {picks} }};
    unsigned long inside = 0, requests = 0;
    {prefix}_engine engine;
    size_t k;
    {prefix}_engine_init(&engine);
    for (k = 0; k < sizeof picks / sizeof picks[0]; ++k) {{
{unpack}
        inside += {tests};
        requests += {prefix}_engine_step(&engine, {args});
    }}
{schedule}    printf("%lu %lu\\n", inside, requests);
    return 0;
}}
"""
MAX_PICKS = 4000  # every combination in 1-D and 2-D; a fixed random sample of them above


def _values(p) -> list[str]:
    limits = {"double": ("DBL_MIN", "0x1p-1074", "DBL_MAX"), "float": ("FLT_MIN", "0x1p-149f", "FLT_MAX")}[p.fmt.c_type]
    suffix = "f" if p.fmt.c_type == "float" else ""
    values = [v.format(min=limits[0], true_min=limits[1], max=limits[2], suffix=suffix) for v in SPECIAL]
    for m in p.tests:
        for k, _ in enumerate(m.conjuncts):
            macro = threshold_macro(m, k, p)
            values += [macro, f"nextafter{suffix}({macro}, INFINITY)", f"nextafter{suffix}({macro}, -INFINITY)"]
    if p.filtered:
        bound = p.names.constant("INPUT_BOUND")
        values += [bound, f"-{bound}", f"nextafter{suffix}({bound}, INFINITY)"]
    return values


def _picks(count: int, n: int) -> list[tuple[int, ...]]:
    if count**n <= MAX_PICKS:
        return list(itertools.product(range(count), repeat=n))
    rng = random.Random(n)
    return [tuple(rng.randrange(count) for _ in range(n)) for _ in range(MAX_PICKS)]


def _harness(p, reset) -> str:
    n = len(p.coordinates)
    values = _values(p)
    rows = _picks(len(values), n) + [tuple(range(len(values), len(values) + n))]  # and the reset point itself
    values += [hex_literal(round_to(Fraction(int(r.p), int(r.q)), p.fmt, "nearest"), p.fmt) for r in reset]
    picks = ", ".join("{" + ", ".join(map(str, row)) + "}" for row in rows)
    unpack = "\n".join(f"        const {p.fmt.c_type} x{i} = values[picks[k][{i}]];" for i in range(n))
    schedule = ""
    if any(c.name == "TRIGGER_TICKS" for c in p.constants):
        schedule = f"    requests += {p.names.prefix}_next_request_tick(0xFFFFFFFFu) < {p.names.prefix}_next_request_tick(0u);\n"
    args = ", ".join(f"x{i}" for i in range(n))
    tests = " + ".join(f"(unsigned long){p.names.prefix}_in_{m.name}({args})" for m in p.tests)
    return HARNESS.format(
        prefix=p.names.prefix,
        real=p.fmt.c_type,
        values=", ".join(values),
        n=n,
        picks=picks,
        tests=tests,
        unpack=unpack,
        args=args,
        schedule=schedule,
    )


@pytest.mark.parametrize("real", ["double", "float"])
@pytest.mark.parametrize("name", PER_SPEC)
def test_builds_strictly_links_from_the_header_alone_and_runs_under_sanitizers(name, real, gcc, report_of, plan_of, tmp_path):
    p = plan_of(name, real)
    directory = write(p, tmp_path)
    (directory / "main.c").write_text(_harness(p, a_reset(report_of(name))))
    sources = [str(directory / "main.c")]  # the harness includes only the header
    flags = [*STRICT, *EXTRA]
    # -O0 inlines nothing: every call goes to the translation unit's own static definitions
    run([gcc, *flags, "-O0", *sources, "-lm", "-o", str(directory / "plain")])
    run([gcc, *flags, "-O2", *sources, "-lm", "-o", str(directory / "optimised")])
    sanitized = ["-g", "-O1", "-fsanitize=undefined,address", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer"]
    run([gcc, *flags, *sanitized, *sources, "-lm", "-o", str(directory / "sanitized")])
    outputs = {
        run([str(directory / exe)], env={"ASAN_OPTIONS": "detect_leaks=1"}).stdout for exe in ("plain", "optimised", "sanitized")
    }
    assert len(outputs) == 1, f"optimisation or sanitizers changed the results: {outputs}"
    inside, requests = map(int, outputs.pop().split())
    assert inside > 0 and requests > 0  # the harness reached both answers


@pytest.mark.parametrize("name", PER_SPEC)
def test_object_has_no_dependencies_and_no_static_state(name, gcc, plan_of, tmp_path):
    p = plan_of(name)
    source = write_shim(p, tmp_path)
    obj = tmp_path / f"{p.names.prefix}.o"
    run([gcc, *STRICT, "-O2", "-c", str(source), "-o", str(obj)])
    symbols = run([shutil.which("nm") or "nm", str(obj)]).stdout.split("\n")  # binutils come with gcc
    undefined = [s for s in symbols if s.strip().startswith("U ")]
    assert undefined == [], f"the object needs outside symbols (libc, libm?): {undefined}"
    kinds = {line.split()[-2] for line in symbols if len(line.split()) == 3}
    assert kinds <= {"T", "t", "r"}, f"the object has writable data or bss: {kinds}"  # r: the literal pool


def _assembly(gcc, source, flags) -> str:
    done = subprocess.run([gcc, *STRICT, *flags, "-S", "-o", "-", str(source)], capture_output=True, text=True, check=True)
    return done.stdout


def test_fma_contraction_really_happens_in_the_contracted_build(gcc, plan_of, tmp_path):
    # the differential tests claim the margins hold under contraction: make sure it occurs
    source = write_shim(plan_of("disk_obstacle"), tmp_path)
    contracted = _assembly(gcc, source, ["-O3", "-march=haswell", "-ffp-contract=fast"])
    plain = _assembly(gcc, source, ["-O3", "-march=haswell", "-ffp-contract=off"])
    assert "vfmadd" in contracted and "vfmadd" not in plain


def test_fast_math_is_refused_at_compile_time(gcc, plan_of, tmp_path):
    source = write_shim(plan_of("v2v_platoon"), tmp_path)
    done = subprocess.run([gcc, *STRICT, "-ffast-math", "-c", str(source), "-o", os.devnull], capture_output=True, text=True)
    assert done.returncode != 0 and "-ffast-math reorders the evaluation" in done.stderr
