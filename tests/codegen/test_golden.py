"""Golden files: the generated C of every spec in specs/ that check fully proves, both formats.

A change in the printer, the rounding or the margins shows up here as a reviewable diff of the
C an engineer would drop into firmware. Regenerate (and read the diff before committing) with

    CIPS_UPDATE_GOLDEN=1 .venv/bin/python -m pytest tests/codegen/test_golden.py
"""

from __future__ import annotations

import os

import pytest

from cips_verify.codegen import files
from cips_verify.obligations import Verdict

from .conftest import PER_SPEC, PROVED, ROOT, as_golden
from .golden import structure

GOLDEN = ROOT / "tests" / "golden" / "c"
RUST_GOLDEN = ROOT / "tests" / "golden" / "rust"
MOVES = 1e-7  # relative: moves the 2^-30 rounding of the certificates (1e-12 and 1e-9 do not, measured)
REGENERATE = "CIPS_UPDATE_GOLDEN=1 .venv/bin/python -m pytest tests/codegen/test_golden.py"
REALS = ("double", "float")


@pytest.mark.slow  # checks every spec of specs/: about 30 s here
def test_the_golden_specs_are_exactly_those_that_prove(report_of):
    proved = {path.stem for path in (ROOT / "specs").glob("*.yaml") if report_of(path.stem).verdict is Verdict.PROVED}
    assert proved == set(PROVED), "update PROVED in tests/codegen/conftest.py, then regenerate: " + REGENERATE


@pytest.mark.parametrize("real", REALS)
@pytest.mark.parametrize("name", PER_SPEC)
def test_generated_code_matches_its_golden_file(name, real, plan_of, report_of):
    for filename, text in files(plan_of(name, real)).items():
        path = GOLDEN / real / filename
        if os.environ.get("CIPS_UPDATE_GOLDEN"):
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
            continue
        assert path.exists(), f"no golden file {path.relative_to(ROOT)}; create it with: {REGENERATE}"
        assert as_golden(report_of(name), path.read_text()) == as_golden(report_of(name), text), (
            f"the generated {filename} ({real}) differs from {path.relative_to(ROOT)}; if the change is intended, "
            f"regenerate with: {REGENERATE} and review the diff"
        )


@pytest.mark.slow  # plans every exporting spec
def test_no_stale_golden_files(plan_of):
    expected = {GOLDEN / real / f for real in REALS for name in PROVED for f in files(plan_of(name, real))}
    present = set(GOLDEN.glob("*/*"))
    assert present <= expected, (
        f"golden files without a spec that proves: {sorted(str(p.relative_to(ROOT)) for p in present - expected)}"
    )


# -- what the structure of an SDP-derived file pins, and what it leaves to the per-machine tests ----

# The inner set of cassini_peanut as two CPUs rounded it (the second is the first's SDP with other
# last bits): every rational, scaled integer, margin and literal differs, and so does the wrapping.
ONE_CPU = """\
/*
 * 406409705*x**4/2717908992 + 6455459425*x**2*y**2/21743271936 - 321054545*x**2/1207959552 +
 * 11340044375*y**4/86973087744 + 1111873625*y**2/3221225472 <= 0.004177601076662540435791015625
 * (robust_region[0], proved by erosion.sos and sampling.latency_safety): C computes
 * ((2601022112.0 * (((x * x) * x) * x)) + (25821837700.0 * (y * y))) - (23115927276.0 * (x * x))
 * with |computed - exact| <= E = 0x1.9fbb1055e6003p-14 for every input. Threshold tau - E.
 */
#define CASSINI_PEANUT_ROBUST_4 0x1.5a81c70fff981p+28

static inline bool cassini_peanut_in_robust_region(double x, double y)
{
    return ((uint32_t)(x >= CASSINI_PEANUT_ROBUST_0)
        & (uint32_t)(((2601022112.0 * (((x * x) * x) * x)) + (25821837700.0 * (y * y))) - (23115927276.0 * (x * x)) <= CASSINI_PEANUT_ROBUST_4)) == 1u;
}
"""
OTHER_CPU = """\
/*
 * 812819411*x**4/5435817984 + 6455459425*x**2*y**2/21743271936 - 71345461*x**2/268435456 +
 * 11340044375*y**4/86973087744 + 3335621075*y**2/9663676416 <=
 * 0.0041776010766625404357910156251 (robust_region[0], proved by erosion.sos and
 * sampling.latency_safety): C computes ((13005110576.0 * (((x * x) * x) * x)) + (25821838300.0 *
 * (y * y))) - (23115929364.0 * (x * x)) with |computed - exact| <= E = 0x1.9fbb10ec82003p-14 for
 * every input. Threshold tau - E.
 */
#define CASSINI_PEANUT_ROBUST_4 0x1.5a748ep+28

static inline bool cassini_peanut_in_robust_region(double x, double y)
{
    return ((uint32_t)(x >= CASSINI_PEANUT_ROBUST_0)
        & (uint32_t)((13005110576.0 * (((x * x) * x) * x)) - (23115929364.0 * (x * x)) <= CASSINI_PEANUT_ROBUST_4)) == 1u;
}
"""


def test_two_cpus_roundings_of_one_inner_set_have_one_structure():
    """ONE_CPU and OTHER_CPU differ in every solver-derived number, in the comment's line breaks
    (a longer rational wraps the threshold onto its own line) and even in the shape of the inner
    polynomial's evaluation (a coefficient rounded to 0 drops a term): all of it is the SDP's."""
    assert ONE_CPU != OTHER_CPU
    assert structure(ONE_CPU) == structure(OTHER_CPU)
    assert "<polynomial> <= # (robust_region[#], proved by erosion.sos" in structure(ONE_CPU)
    assert "(uint32_t)(<evaluation> <= CASSINI_PEANUT_ROBUST_4)" in structure(ONE_CPU)


@pytest.mark.parametrize(
    "change",
    [
        ("CASSINI_PEANUT_ROBUST_4 0x", "CASSINI_PEANUT_ROBUST_5 0x"),  # a constant renamed
        ("(x >= CASSINI_PEANUT_ROBUST_0)", "(x > CASSINI_PEANUT_ROBUST_0)"),  # a relation of an exact face
        ("proved by erosion.sos and sampling.latency_safety", "proved by erosion.sos"),  # the proof named
        ("(uint32_t)(x >= CASSINI_PEANUT_ROBUST_0)\n        & ", ""),  # a conjunct dropped
        ("double x, double y", "float x, float y"),  # the parameters' type
        ("<= 0.00417", ">= 0.00417"),  # the inner set's relation
    ],
)
def test_the_structure_still_sees_what_the_printer_decides(change):
    """Each change is the printer's, not the solver's (a name, a relation, a proof, a conjunct,
    a type): masking the numbers must not hide it."""
    old, new = change
    assert old in ONE_CPU
    assert structure(ONE_CPU.replace(old, new, 1)) != structure(ONE_CPU)


def test_a_given_polynomial_and_its_evaluation_stay_as_written():
    """The admissible set's polynomial is the user's (integer coefficients, no fraction): a
    changed sign or operator is a change of the printer's output, seen with the numbers masked.
    Its threshold comment says "given", not erosion.sos, so its evaluation is not masked either."""
    given = (
        "/* x**2 + y**2 <= 4 (admissible[0], given): C computes (x * x) + (y * y) with |computed - exact|"
        " <= E = 0x1p-50 for every input. */\n#define D_ADMISSIBLE_0 0x1p+2\n"
        "    return ((uint32_t)((x * x) + (y * y) <= D_ADMISSIBLE_0)) == 1u;\n"
    )
    assert structure(given) == structure(given.replace("0x1p-50", "0x1.8p-51"))
    assert structure(given.replace("x**2 + y**2", "x**2 - y**2")) != structure(given)
    assert structure(given.replace("(x * x) + (y * y) <=", "(x * x) - (y * y) <=")) != structure(given)
    assert "(x * x) + (y * y) <= D_ADMISSIBLE_0" in structure(given)


def test_rust_literals_and_doc_lines_are_masked_and_joined():
    """Rust writes a float constant as f64::from_bits(0x...) (its bits in hex) and wraps `///`
    doc lines: both follow the SDP's numbers."""
    one = (
        "/// 406409705*x**4/2717908992 + 6455459425*x**2*y**2/21743271936 <= 0.25 (robust_region[0], proved\n"
        "/// by erosion.sos and sampling.latency_safety): threshold moved by the proven margin E <= 0x1p-14.\n"
        "pub const ROBUST_4: f64 = f64::from_bits(0x41b5a81c70fff981);\n"
        "    (y <= ROBUST_3)\n        & ((2601022112.0 * (x * x)) - (23115927276.0 * y) <= ROBUST_4)\n"
    )
    other = (
        "/// 812819411*x**4/5435817984 + 6455459425*x**2*y**2/21743271936 <= 0.25 (robust_region[0],\n"
        "/// proved by erosion.sos and sampling.latency_safety): threshold moved by the proven margin E <=\n"
        "/// 0x1.8p-15.\n"
        "pub const ROBUST_4: f64 = 13005110576.0;\n"
        "    (y <= ROBUST_3)\n        & ((f64::from_bits(0x41e8000000000000) * (x * x)) <= ROBUST_4)\n"
    )
    assert structure(one) == structure(other)
    assert "(y <= ROBUST_3)" in structure(one)


@pytest.mark.slow  # one SOS check (about 4 s)
def test_an_sdp_moved_as_another_cpu_moves_it_changes_the_numbers_and_not_the_structure(backend, plan_of):
    """The point of the masks, measured: cassini_peanut checked again with every SDP answer
    moved by MOVES (relative; tests/perturb/sdp_noise.py). The rounding grid of the certificates
    is 2^-30, so a move of 1e-12 or 1e-9 leaves every exported byte as it was (measured); 1e-7
    lands the inner polynomial on other grid points, as another CPU did (406409705*x**4/2717908992
    became 812819411*x**4/5435817984). The spec is still proved, its exported C and Rust differ
    from this machine's in their numbers, and their structure is the golden files'."""
    from cips_verify.pipeline import check
    from cips_verify.codegen import FORMATS, plan, rust_printer
    from cips_verify.spec import load_spec

    import sdp_noise

    with sdp_noise.perturbed(MOVES):
        moved = check(load_spec(ROOT / "specs" / "cassini_peanut.yaml"), backend, 30.0)
    assert moved.verdict is Verdict.PROVED
    for real in REALS:
        here, there = plan_of("cassini_peanut", real), plan(moved, FORMATS[real])
        for printer, golden in ((files, GOLDEN / real), (rust_printer.files, RUST_GOLDEN / real / "cassini_peanut")):
            ours, theirs = printer(here), printer(there)
            assert ours != theirs, "the perturbation did not reach the exported numbers: the test proves nothing"
            for filename, text in theirs.items():
                assert structure(text) == structure((golden / filename).read_text()), (real, filename)


def test_the_perturbation_moves_each_sdp_answer_by_at_most_its_scale_and_is_undone():
    """sdp_noise's contract, on a 2x2 block SDP solved three times (plain, moved by 1e-3, plain
    again): X PSD with X[0][0] + X[1][1] = 2 and X[0][1] = 1/2, and the largest t with X >= t I.
    X = [[a, 1/2], [1/2, 2 - a]] has least eigenvalue 1 - sqrt((a - 1)^2 + 1/4), largest at a = 1:
    X = [[1, 1/2], [1/2, 1]], t = 1/2."""
    import numpy as np

    from cips_verify.sos import blocks

    import sdp_noise

    sdp = blocks.BlockSdp(
        2,
        (2,),
        ((0, 0, 0, 0, 1.0), (0, 0, 1, 1, 1.0), (1, 0, 0, 1, 0.5), (1, 0, 1, 0, 0.5)),
        (),
        0,
        np.array([2.0, 0.5]),
        np.zeros(0),
        None,
    )
    with sdp_noise.perturbed(0):  # the plain answers, also under a whole-run CIPS_PERTURB_SDP
        plain = blocks.solve_blocks(sdp, tolerance=1e-10)
    with sdp_noise.perturbed(1e-3):
        moved = blocks.solve_blocks(sdp, tolerance=1e-10)
    with sdp_noise.perturbed(0):
        again = blocks.solve_blocks(sdp, tolerance=1e-10)
    assert np.allclose(plain.blocks[0], [[1, 0.5], [0.5, 1]], atol=1e-6) and abs(plain.margin - 0.5) < 1e-6
    assert not np.array_equal(moved.blocks[0], plain.blocks[0])
    assert np.all(np.abs(moved.blocks[0] - plain.blocks[0]) <= 1e-3 * np.abs(plain.blocks[0]) + 1e-15)
    assert abs(moved.margin - plain.margin) <= 1e-3 * plain.margin
    assert np.array_equal(again.blocks[0], plain.blocks[0])  # undone
