"""`cips-verify export`: exit codes as for check, nothing written unless everything is proved, one
line on stderr for bad input, and a manifest that states the margins and hashes the files."""

from __future__ import annotations

import hashlib
import json
from fractions import Fraction

import pytest

from cips_verify.cli import main as cli
from cips_verify.cli.export import main

from .conftest import ROOT, STRICT, run

SPECS = ROOT / "specs"


def test_a_proved_spec_exports_a_header_and_its_manifest(tmp_path, capsys, gcc):
    out = tmp_path / "out"
    assert main([str(SPECS / "polytope_corridor.yaml"), "--lang", "c", "-o", str(out), "--input-bound", "100"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["polytope_corridor.h", "polytope_corridor.manifest.json"]
    assert "exported polytope-corridor (c, double)" in capsys.readouterr().out
    document = json.loads((out / "polytope_corridor.manifest.json").read_text())
    assert document["schema"] == "cips-verify/export/1" and document["real"] == "double"
    assert Fraction(document["input_bound"]["exact"]) == 100 and document["input_bound"]["used"]
    for name, entry in document["files"].items():
        assert hashlib.sha256((out / name).read_bytes()).hexdigest() == entry["sha256"]
    robust = next(t for t in document["tests"] if t["function"] == "polytope_corridor_in_robust_region")
    wall = next(c for c in robust["conjuncts"] if c["constraint"] == "3*x + 4*y <= 22.5")
    margin = wall["margin"]
    assert margin["box"]["x"] == ["-100", "100"] and Fraction(margin["error"]) > 0
    # the threshold is tau - E rounded down: below 22.5 by at least the stated margin
    assert Fraction(wall["threshold"]["exact"]) <= Fraction(45, 2) - Fraction(margin["error"])
    assert "0x1.9p+6" in (out / "polytope_corridor.h").read_text()  # the bound 100, as the filter compares it
    (out / "user.c").write_text(
        '#include "polytope_corridor.h"\nbool user(double x, double y);\n'
        "bool user(double x, double y) { return polytope_corridor_in_robust_region(x, y); }\n"
    )
    run([gcc, *STRICT, "-c", str(out / "user.c"), "-o", str(tmp_path / "corridor.o")])


def test_float_export_declares_float_inputs(tmp_path):
    assert main([str(SPECS / "v2v_platoon.yaml"), "-o", str(tmp_path), "--real", "float"]) == 0
    header = (tmp_path / "v2v_platoon.h").read_text()
    assert "static inline bool v2v_platoon_in_robust_region(float gap)" in header
    assert "#define V2V_PLATOON_ROBUST_0 0x1.99999ap+2f" in header  # 6.4 rounded up in binary32


def test_a_refuted_spec_exports_nothing_and_exits_1_with_the_reason(tmp_path, capsys):
    out = tmp_path / "out"
    assert main([str(SPECS / "v2v_platoon_published.yaml"), "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert "nothing exported" in err and "claims.robust_region refuted" in err and "5.55" in err
    assert not out.exists()


def test_an_unknown_obligation_exports_nothing_and_exits_2(tmp_path, capsys, spec_text):
    spec = tmp_path / "reset_set.yaml"
    # horizons from a quartic reset set in 2-D are unknown
    spec.write_text(spec_text(coordinates=["x", "y"], admissible=["x <= 5"], lipschitz=1, reset=["x**4 + y**4 <= 1"]))
    out = tmp_path / "out"
    assert main([str(spec), "-o", str(out)]) == 2
    assert "unknown" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.parametrize(
    "argv, message",
    [
        (["missing.yaml", "-o", "out"], "missing.yaml: no such file"),
        (["{spec}", "-o", "out", "--input-bound", "-3"], "--input-bound '-3'"),
        (["{spec}", "-o", "out", "--input-bound", "lots"], "--input-bound 'lots'"),
        (["{spec}", "-o", "out", "--real", "half"], "invalid choice: 'half'"),
        (["{spec}", "-o", "out", "--lang", "ada"], "invalid choice: 'ada'"),
        (["{spec}"], "the following arguments are required: -o/--output"),
    ],
)
def test_bad_usage_exits_3_with_one_line(argv, message, tmp_path, capsys):
    argv = [a.format(spec=SPECS / "v2v_platoon.yaml") for a in argv]
    assert main(argv) == 3
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert len([line for line in err.splitlines() if line.startswith("cips-verify")]) == 1


def test_an_invalid_spec_exits_3_with_its_location(tmp_path, capsys):
    spec = tmp_path / "bad.yaml"
    text = (SPECS / "v2v_platoon.yaml").read_text()
    line = text[: text.index("- gap >= 3")].count("\n") + 1  # where the spec has it, 1-based
    spec.write_text(text.replace("- gap >= 3", "- gap > 3"))
    assert main([str(spec), "-o", str(tmp_path / "out")]) == 3
    err = capsys.readouterr().err.strip()
    assert f"bad.yaml:{line}:5:" in err and "strict" in err and len(err.splitlines()) == 1


def test_the_top_level_command_delegates_with_the_same_exit_codes(tmp_path):
    assert cli.main(["export", str(SPECS / "v2v_platoon.yaml"), "--lang", "c", "-o", str(tmp_path)]) == 0
    assert (tmp_path / "v2v_platoon.h").exists()
    assert cli.main(["export", str(SPECS / "v2v_platoon_published.yaml"), "-o", str(tmp_path / "no")]) == 1
    assert cli.main(["export", str(tmp_path / "missing.yaml"), "-o", str(tmp_path)]) == 3


def test_rust_export_writes_a_crate_and_its_manifest(tmp_path, capsys):
    out = tmp_path / "crate"
    assert main([str(SPECS / "v2v_platoon.yaml"), "--lang", "rust", "-o", str(out), "--real", "float"]) == 0
    assert sorted(str(p.relative_to(out)) for p in out.rglob("*") if p.is_file()) == [
        "Cargo.toml",
        "src/lib.rs",
        "v2v_platoon.manifest.json",
    ]
    assert "exported v2v-platoon (rust, float)" in capsys.readouterr().out
    lib = (out / "src" / "lib.rs").read_text()
    assert "#![no_std]" in lib and "pub fn in_robust_region(gap: f32) -> bool" in lib
    assert "pub const ROBUST_0: f32 = f32::from_bits(0x40cccccd);" in lib  # 6.4 rounded up in binary32, as in C
    document = json.loads((out / "v2v_platoon.manifest.json").read_text())
    assert hashlib.sha256((out / "src" / "lib.rs").read_bytes()).hexdigest() == document["files"]["src/lib.rs"]["sha256"]
