"""`export --lang rust`: the no_std crate, its golden files, and `cargo test` on the boundary points.

The crate gets one more test file here, tests/boundary.rs: the same fixed batch of points near
every boundary that the ARM build runs under qemu (boundary.sample), each with the answer a
sound and tight build must give (boundary.Judge.expected: outside exactly -> false; inside and
farther than 2E + ulp from every boundary -> true; the points in between may go either way and
are left out). `cargo test --offline` then runs it with the crate's own unit tests. Golden files
of the crates are in tests/golden/rust/; regenerate them as the C ones:

    CIPS_UPDATE_GOLDEN=1 .venv/bin/python -m pytest tests/codegen/test_rust.py -k golden
"""

from __future__ import annotations

import dataclasses
import os
import re
import shutil
import struct
import subprocess

import pytest

from cips_verify.codegen import rust_printer

from .boundary import Judge, sample
from .conftest import PER_SPEC, PROVED, ROOT, as_golden

GOLDEN = ROOT / "tests" / "golden" / "rust"
REALS = ("double", "float")
EXAMPLES = 40
RESULT = re.compile(r"test result: ok\. (\d+) passed; 0 failed")


@pytest.mark.parametrize("real", REALS)
@pytest.mark.parametrize("name", PER_SPEC)
def test_crate_matches_its_golden_files(name, real, plan_of, report_of):
    for filename, text in rust_printer.files(plan_of(name, real)).items():
        path = GOLDEN / real / name / filename
        if os.environ.get("CIPS_UPDATE_GOLDEN"):
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
            continue
        assert path.exists() and as_golden(report_of(name), path.read_text()) == as_golden(report_of(name), text), (
            f"the generated {filename} ({real}) differs from {path.relative_to(ROOT)}; if intended, regenerate with: "
            "CIPS_UPDATE_GOLDEN=1 .venv/bin/python -m pytest tests/codegen/test_rust.py -k golden"
        )


def test_rust_names_avoid_rust_keywords(plan_of):
    p = plan_of("v2v_platoon")
    renamed = dataclasses.replace(p, coordinates=("fn",))
    assert rust_printer.rust_names(renamed).parameters == ("fn_",)
    assert "pub fn in_robust_region(fn_: f64) -> bool" in rust_printer.lib_rs(renamed)


def _boundary_rs(p, judge: Judge, points) -> tuple[str, int]:
    rust = rust_printer.rust_names(p)
    ty = "f64" if p.fmt.c_type == "double" else "f32"
    code = "d" if ty == "f64" else "f"
    rows = []
    for test, point in points:
        expected = judge.expected(test, point)
        if expected is not None:
            values = ", ".join(f"{ty}::from_bits(0x{struct.pack(f'>{code}', x).hex()})" for x in point)
            rows.append(f"    ({[m.name for m in p.tests].index(test)}, [{values}], {str(expected).lower()}),")
    args = ", ".join(f"x[{i}]" for i in range(len(p.coordinates)))
    arms = "\n".join(f"            {k} => in_{m.name}({args})," for k, m in enumerate(p.tests))
    text = f"""use {rust.prefix}::*;

const CASES: &[(usize, [{ty}; {len(p.coordinates)}], bool)] = &[
{chr(10).join(rows)}
];

#[test]
fn boundary_points_are_sound_and_tight() {{
    for (test, x, expected) in CASES {{
        let says = match test {{
{arms}
            _ => unreachable!(),
        }};
        assert_eq!(says, *expected, "test {{test}} at {{x:?}}");
    }}
}}
"""
    return text, len(rows)


@pytest.mark.slow
@pytest.mark.parametrize("real", REALS)
@pytest.mark.parametrize("name", PROVED)
def test_cargo_test_passes_on_the_boundary_points(name, real, report_of, plan_of, exact, tmp_path_factory):
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.skip("cargo is not installed: the Rust export's tests did NOT run (install a Rust toolchain)")
    report, p = report_of(name), plan_of(name, real)
    crate = tmp_path_factory.mktemp(f"{name}_{real}")
    for filename, text in rust_printer.files(p).items():
        (crate / filename).parent.mkdir(parents=True, exist_ok=True)
        (crate / filename).write_text(text)
    judge = Judge(report, p, exact)
    boundary, checked = _boundary_rs(p, judge, sample(judge, EXAMPLES))
    assert checked > 0
    (crate / "tests").mkdir()
    (crate / "tests" / "boundary.rs").write_text(boundary)
    target = tmp_path_factory.getbasetemp() / "cargo-target"  # shared: the crates have no dependencies to rebuild
    done = subprocess.run(
        [cargo, "test", "--offline", "--quiet"],
        cwd=crate,
        capture_output=True,
        text=True,
        timeout=600,
        env={**os.environ, "CARGO_TARGET_DIR": str(target), "RUSTFLAGS": "-D warnings"},
    )
    assert done.returncode == 0, f"cargo test failed for {name} ({real}):\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}"
    passed = [int(n) for n in RESULT.findall(done.stdout)]
    assert sum(passed) >= 3, f"expected the unit tests and the boundary test to run: {done.stdout[-2000:]}"
