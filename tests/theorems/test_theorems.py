"""The machine-checked theorems: verdicts, exact re-checks, SMT-LIB2 files, CLI.

The re-checkers below use only the counterexample text and `fractions.Fraction`; they do not
import the modules that built the formulas (the solver proposes, a small
checker decides).
"""

from __future__ import annotations

import re

import time
from collections.abc import Callable
from fractions import Fraction
from pathlib import Path

import pytest
import z3

from cips_verify.cli.theorems import exit_code, format_table, prove_main
from cips_verify.theorems import (
    BY_ID,
    THEOREMS,
    TheoremResult,
    run_all,
    run_theorem,
    write_smt2,
)
from cips_verify.theorems.readme import render_readme
from cips_verify.theorems.smt2 import smt2_text

PROOFS = Path(__file__).resolve().parents[2] / "proofs"
F = Fraction

STABLE_IDS = (
    "thm-4.1",
    "lem-4.2",
    "lem-4.3",
    "lem-4.4",
    "thm-4.5",
    "thm-4.7",
    "thm-4.8",
    "thm-4.9",
    "thm-4.10.1",
    "thm-4.10.2",
    "thm-4.10.3",
    "alg-2",
)


@pytest.fixture(scope="module")
def results() -> dict[str, TheoremResult]:
    start = time.perf_counter()
    out = {r.id: r for r in run_all(timeout_s=10.0)}
    assert time.perf_counter() - start < 60.0, "the whole theorem suite must stay under a minute"
    return out


# ---------------------------------------------------------------- registry and verdicts


def test_stable_ids_are_corrected_and_proved() -> None:
    for tid in STABLE_IDS:
        t = BY_ID[tid]
        assert (t.form, t.expect) == ("corrected", "proved"), tid
    assert BY_ID["lem-4.2"].erratum == "E1"


def test_id_conventions() -> None:
    for t in THEOREMS:
        if t.form == "mutation":
            base, _, what = t.id.partition(".mutation-")
            assert what and base in BY_ID, f"{t.id}: a mutation names its corrected form"
            assert BY_ID[base].form == "corrected" and t.expect == "refuted"
        if t.form == "published" and t.expect == "refuted":
            assert ".published" in t.id, t.id
        assert t.paper and t.note.strip() and t.scope


@pytest.mark.parametrize("tid", [t.id for t in THEOREMS])
def test_expected_verdict_within_10_s(results: dict[str, TheoremResult], tid: str) -> None:
    r = results[tid]
    assert r.verdict == BY_ID[tid].expect, f"{tid}: {r.verdict}: {r.detail}"
    assert r.seconds < 10.0
    assert (r.counterexample is not None) == (r.verdict == "refuted")


@pytest.mark.parametrize("tid", [t.id for t in THEOREMS if t.expect == "proved"])
def test_hypotheses_of_proofs_are_satisfiable(tid: str) -> None:
    """A proof from contradictory hypotheses would be vacuous."""
    t = BY_ID[tid]
    assert t.query is not None
    s = z3.Solver()
    s.set("timeout", 10_000)
    s.add(*t.query().hypotheses)
    assert s.check() == z3.sat


@pytest.mark.parametrize(
    "tid",
    [
        "lem-4.2.mutation-no-latency",  # drop the latency term from the erosion radius
        "lem-4.3.mutation-no-subadditive",  # drop the subadditivity of the modulus
        "thm-4.8.mutation-no-subadditive",
        "thm-4.1.mutation-no-initial",  # drop C(0) in A from Thm 4.1
        "alg-2.mutation-no-latency",
        "alg-2.mutation-next-tick",
    ],
)
def test_named_mutations_are_refuted(results: dict[str, TheoremResult], tid: str) -> None:
    assert BY_ID[tid].form == "mutation"
    assert results[tid].verdict == "refuted"


def test_every_mutation_is_refuted(results: dict[str, TheoremResult]) -> None:
    mutations = [t for t in THEOREMS if t.form == "mutation"]
    assert len(mutations) >= 12
    assert all(results[t.id].verdict == "refuted" for t in mutations)


# ---------------------------------------------------------------- exact re-checks of counterexamples


def v(cex: dict[str, str], key: str) -> Fraction:
    return Fraction(cex[key])


def samples(cex: dict[str, str], fn: str = "c") -> list[tuple[Fraction, Fraction]]:
    """The points (t, c(t)) of the model, sorted by time."""
    pts = [(Fraction(k[len(fn) + 1 : -1]), Fraction(val)) for k, val in cex.items() if k.startswith(fn + "(")]
    return sorted(pts)


def pl(points: list[tuple[Fraction, Fraction]], t: Fraction) -> Fraction:
    """The piecewise-linear extension of the points (constant outside them)."""
    if t <= points[0][0]:
        return points[0][1]
    for (a, va), (b, vb) in zip(points, points[1:]):
        if a <= t <= b:
            return va + (vb - va) * (t - a) / (b - a)
    return points[-1][1]


def lipschitz(points: list[tuple[Fraction, Fraction]], L: Fraction) -> bool:
    return all(abs(vb - va) <= L * (b - a) for (a, va), (b, vb) in zip(points, points[1:]))


def first_exit_below(points: list[tuple[Fraction, Fraction]], threshold: Fraction) -> Fraction | None:
    """inf{t : C(t) < threshold} for the piecewise-linear C (None if C never goes below)."""
    if points[0][1] < threshold:
        return points[0][0]
    for (a, va), (b, vb) in zip(points, points[1:]):
        if vb < threshold:
            return a + (va - threshold) / (va - vb) * (b - a)
    return None


def run_engine(points: list[tuple[Fraction, Fraction]], threshold: Fraction) -> tuple[Fraction, Fraction]:
    """The closed-loop engine on the piecewise-linear gap: ticks every 0.3 s, trigger when the
    sample is below `threshold`, regeneration lands 0.1 s later. Returns (trigger, landing)."""
    dt, lreg = F(3, 10), F(1, 10)
    tick = F(0)
    while tick <= points[-1][0]:
        if pl(points, tick) < threshold:
            return tick, tick + lreg
        tick += dt
    raise AssertionError("the engine never triggers on this trajectory")


def check_v2v_run(cex: dict[str, str], threshold: Fraction, gaps: list[Fraction], landing_gap: Fraction) -> None:
    pts = samples(cex)
    assert lipschitz(pts, F(17, 2))
    assert pl(pts, F(0)) > threshold  # Axiom 1: the reset point is inside the robust region
    assert [pl(pts, t) for t in (F(0), F(3, 10), F(3, 5))] == gaps
    trigger, landing = run_engine(pts, threshold)
    assert (trigger, landing) == (F(3, 5), F(7, 10))
    assert pl(pts, landing) == landing_gap < 3  # the old gap when the packet lands
    assert first_exit_below(pts, F(3)) is not None and first_exit_below(pts, F(3)) < landing


def recheck_thm_4_1(cex: dict[str, str]) -> None:
    c0, c1, m2 = v(cex, "c0"), v(cex, "c1"), v(cex, "m2")
    assert (c0, c1, m2) == (4, 3, 1)  # C(t) = 3 + |t - 1|

    def C(t: Fraction) -> Fraction:
        return c0 + (c1 - c0) * t if t <= 1 else c1 + m2 * (t - 1)

    assert abs(c1 - c0) <= 1 and abs(m2) <= 1  # L = 1
    assert c0 >= 3 and c1 >= 3 and m2 >= 0  # never leaves A = [3, inf): tau = inf
    for m in range(1, 41):
        dt = F(1, m)
        k = next(k for k in range(10 * m) if C(k * dt) < 3 + dt)  # first sample outside A (-) L dt
        assert k * dt == 1  # tau_dt = 1 for every dt = 1/m


def recheck_lem_4_2(cex: dict[str, str]) -> None:
    x, y = v(cex, "c(3/10)"), v(cex, "c(7/10)")
    assert (x, y) == (F(111, 20), F(43, 20))  # 5.55 -> 2.15
    assert x >= 3 + F(17, 2) * F(3, 10)  # in the published robust region
    assert abs(y - x) <= F(17, 2) * F(2, 5)
    assert y < 3


def recheck_lem_4_3(cex: dict[str, str]) -> None:
    assert v(cex, "c(0)") == v(cex, "c(1)") == 4  # the constant C = 4
    assert 4 < 3 + F(17, 2) * F(3, 10)  # tau_dt = 0
    assert 4 >= 3  # never leaves A: tau = inf, deferring R is safe


def recheck_lem_4_4(cex: dict[str, str]) -> None:
    t = v(cex, "t")
    u0, ut, c0, ct = v(cex, "u(0)"), v(cex, f"u({cex['t']})"), v(cex, "c(0)"), v(cex, f"c({cex['t']})")
    assert u0 == ut >= 3  # a constant surrogate inside A = A_0: tau_surr = inf

    def dist_c(x: Fraction) -> Fraction:  # dist(x, A^c) for A = [3, inf)
        return max(F(0), x - 3)

    assert t > 0 and c0 >= 3 and abs(ct - c0) <= t  # the true certificate: 1-Lipschitz from A
    assert dist_c(u0) <= dist_c(min(c0, ct))  # dominance at every time of the linear segment
    assert ct < 3  # ... yet it has left A
    assert (t, u0, c0, ct) == (1, 3, 3, 2)


def recheck_lem_4_4_latency(cex: dict[str, str]) -> None:
    check_v2v_run(cex, F(111, 20), [F(81, 10), F(111, 20), F(3)], F(43, 20))


def recheck_thm_4_5(cex: dict[str, str]) -> None:
    pts = samples(cex)
    assert [val for _, val in pts] == [5, 4, 5]  # C(t) = 4 + |t - 1| at t = 0, 1, 2
    assert lipschitz(pts, F(1)) and min(val for _, val in pts) >= 3  # the action at t = 2 is safe
    threshold = 3 + (pl(pts, F(2)) - 3)  # A_pi = {x : x - 3 >= dist(c_pi, dA*)} = [5, inf)
    assert threshold == 5
    assert first_exit_below(pts, threshold) == 0  # A_pi is exited at 0, not at t_pi = 2


def recheck_thm_4_9(cex: dict[str, str]) -> None:
    def h(x: Fraction) -> Fraction:
        return v(cex, f"h({x})")

    tau0, T, lreg = F(2), F(10), F(1, 2)
    l1, l2 = v(cex, "alt_l1"), v(cex, "alt_l2")
    assert lreg <= l1 <= tau0 and l1 <= l2 - lreg and l2 <= l1 + h(l1) and l2 + h(l2) >= T
    g1 = tau0
    g2 = g1 + h(g1)
    assert g2 + h(g2) < T  # greedy's two regenerations do not cover [0, T]: greedy needs more
    assert all(h(x) >= lreg for x in (l1, l2, g1, g2))
    pts = sorted({l1, l2, g1, g2})
    expiry = [x + h(x) for x in pts]
    assert any(a > b for a, b in zip(expiry, expiry[1:]))  # E11: the expiry is not monotone


def recheck_thm_4_10_1(cex: dict[str, str]) -> None:
    a, b, d = F(11, 20), F(19, 20), F(3, 2)
    assert v(cex, "tau_det") == F(30, 11) and a * F(30, 11) == d
    assert v(cex, "tau_stoch") == F(900, 361) and b * F(30, 19) == d and F(30, 19) ** 2 == F(900, 361)
    assert v(cex, "tau_sum") == 1 and a * 1 + b * 1 == d  # 0.55 t + 0.95 sqrt(t) = 1.5 at t = 1
    tv, sv = v(cex, "t_violation"), v(cex, "sqrt_t_violation")
    bias, noise = v(cex, "bias"), v(cex, "noise")
    assert sv >= 0 and sv * sv == tv and 1 < tv <= min(F(30, 11), F(900, 361))
    assert abs(bias) <= a * tv and abs(noise) <= b * sv and abs(bias + noise) > d


def recheck_thm_4_10_2(cex: dict[str, str]) -> None:
    p, m, kappa = v(cex, "c1_0"), v(cex, "c1_slope"), v(cex, "kappa")
    assert (p, m, kappa) == (10, -1, F(1, 10))  # c1 = 10 - s, c2 = 1 - s/10

    def first_sample_outside(c: Callable[[Fraction], Fraction]) -> int:
        return next(k for k in range(100) if c(F(k)) < 1)  # A (-) L dt = [1, inf), dt = 1

    def c1(s: Fraction) -> Fraction:
        return p + m * s

    def c2(s: Fraction) -> Fraction:
        return kappa * c1(s)

    assert abs(m) <= 1 and abs(kappa * m) <= 1
    assert all((c1(F(s, 4)) >= 0) == (c2(F(s, 4)) >= 0) for s in range(0, 200))  # the dependence
    assert (first_sample_outside(c1), first_sample_outside(c2)) == (10, 1)
    assert (v(cex, "K1"), v(cex, "K2")) == (10, 1)


def recheck_alg_2(cex: dict[str, str]) -> None:
    check_v2v_run(cex, F(111, 20), [F(81, 10), F(111, 20), F(3)], F(43, 20))


def recheck_alg_2_etc(cex: dict[str, str]) -> None:
    check_v2v_run(cex, F(31, 5), [F(35, 4), F(31, 5), F(73, 20)], F(14, 5))


RECHECKS: dict[str, Callable[[dict[str, str]], None]] = {
    "thm-4.1.published": recheck_thm_4_1,
    "lem-4.2.published": recheck_lem_4_2,
    "lem-4.3.published": recheck_lem_4_3,
    "lem-4.4.published": recheck_lem_4_4,
    "lem-4.4.published-latency": recheck_lem_4_4_latency,
    "thm-4.5.2.published": recheck_thm_4_5,
    "thm-4.9.published": recheck_thm_4_9,
    "thm-4.10.1.published": recheck_thm_4_10_1,
    "thm-4.10.2.published": recheck_thm_4_10_2,
    "alg-2.published": recheck_alg_2,
    "alg-2.published-etc": recheck_alg_2_etc,
}


def test_every_published_refutation_has_an_exact_recheck() -> None:
    published = {t.id for t in THEOREMS if t.form == "published" and t.expect == "refuted"}
    assert published == set(RECHECKS)


@pytest.mark.parametrize("tid", sorted(RECHECKS))
def test_published_counterexample_rechecked_exactly(results: dict[str, TheoremResult], tid: str) -> None:
    r = results[tid]
    assert r.verdict == "refuted" and r.counterexample is not None
    RECHECKS[tid](r.counterexample)


def test_recheck_rejects_a_tampered_counterexample(results: dict[str, TheoremResult]) -> None:
    cex = dict(results["alg-2.published"].counterexample or {})
    cex["c(7/10)"] = "3"  # the landing gap no longer violates d_min
    with pytest.raises(AssertionError):
        recheck_alg_2(cex)


# ---------------------------------------------------------------- SMT-LIB2 files


def test_smt2_files_are_up_to_date(tmp_path: Path) -> None:
    written = write_smt2(tmp_path)
    assert {p.name for p in written} == {f"{t.id}.smt2" for t in THEOREMS}
    on_disk = {p.name for p in PROOFS.glob("*.smt2")}
    assert on_disk == {p.name for p in written}, "proofs/ has missing or stale .smt2 files"
    for p in written:
        assert (PROOFS / p.name).read_bytes() == p.read_bytes(), f"proofs/{p.name} is out of date"


@pytest.mark.parametrize("tid", [t.id for t in THEOREMS])
def test_smt2_text_alone_gives_the_same_verdict(tid: str) -> None:
    text = (PROOFS / f"{tid}.smt2").read_text(encoding="utf-8")
    t = BY_ID[tid]
    assert f"; expected answer: {'unsat' if t.expect == 'proved' else 'sat'}" in text
    assert "(set-logic " in text and "(check-sat)" in text
    s = z3.Solver()
    s.set("timeout", 10_000)
    s.add(z3.parse_smt2_string(text))
    assert s.check() == (z3.unsat if t.expect == "proved" else z3.sat)


def test_smt2_text_is_deterministic() -> None:
    t = BY_ID["alg-2"]
    assert smt2_text(t) == smt2_text(t)


def test_readme_is_up_to_date_and_covers_every_result() -> None:
    text = (PROOFS / "README.md").read_text(encoding="utf-8")
    assert text == render_readme(), "regenerate with: python -m cips_verify.theorems.readme proofs/README.md"
    for t in THEOREMS:
        assert f"`{t.id}`" in text
    assert not re.search(r"(?<![\w.])/[A-Za-z_][\w.-]*/", text), "the notes name an absolute path"


# ---------------------------------------------------------------- runner and CLI


def test_unknown_is_reported_not_passed() -> None:
    t = BY_ID["thm-4.1"]
    r = run_theorem(t, timeout_s=1e-9)
    assert r.verdict in ("proved", "unknown")  # a tiny formula may still be decided in time
    fake = TheoremResult("x", "Lem 4.2", "corrected", "proved", "unknown", 0.0, None, "timeout")
    assert not fake.ok
    assert exit_code([fake]) == 2


def test_exit_codes() -> None:
    good = TheoremResult("a", "Lem 4.2", "corrected", "proved", "proved", 0.1, None, "")
    wrong = TheoremResult("b", "Lem 4.2", "published", "refuted", "proved", 0.1, None, "")
    err = TheoremResult("c", "Lem 4.2", "mutation", "refuted", "error", 0.1, None, "boom")
    assert exit_code([good]) == 0
    assert exit_code([good, wrong]) == 1
    assert exit_code([good, wrong, err]) == 2


def test_format_table_columns() -> None:
    r = TheoremResult("lem-4.2", "Lem 4.2", "corrected", "proved", "proved", 0.25, None, "")
    table = format_table([r])
    header = table.splitlines()[0]
    for col in ("result", "statement form", "expected", "verdict", "seconds"):
        assert col in header
    assert "lem-4.2" in table and "0.250" in table


def test_prove_main_only_prefix(capsys: pytest.CaptureFixture[str]) -> None:
    assert prove_main(["--only", "lem-4.2", "--timeout", "10"]) == 0
    out = capsys.readouterr().out
    assert "lem-4.2.mutation-no-latency" in out and "thm-4.1" not in out


def test_prove_main_writes_smt2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert prove_main(["--only", "alg-2.v2v", "--write-smt2", str(tmp_path)]) == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["alg-2.v2v.mutation-no-latency.smt2", "alg-2.v2v.smt2"]
    capsys.readouterr()


def test_prove_main_usage_errors(capsys: pytest.CaptureFixture[str]) -> None:
    assert prove_main(["--only", "no-such-theorem"]) == 3
    assert prove_main(["--timeout", "-1"]) == 3
    assert prove_main(["--bogus"]) == 3
    assert "cips-verify prove" in capsys.readouterr().err


def _logic(tid: str) -> str:
    """Read from the committed file (test_smt2_files_are_up_to_date holds it to smt2_text):
    building the 62 texts at collection cost each test process 1.2 s."""
    path = PROOFS / f"{tid}.smt2"
    text = path.read_text(encoding="utf-8") if path.exists() else smt2_text(BY_ID[tid])
    return text.split("(set-logic ", 1)[1].split(")", 1)[0]


NONLINEAR = [t.id for t in THEOREMS if _logic(t.id) in ("QF_NRA", "QF_UFNRA", "QF_NIRA", "ALL")]


@pytest.mark.parametrize("tid", NONLINEAR)
def test_nonlinear_smt2_robust_to_declaration_order(tid: str) -> None:
    """Another solver may order the variables differently; nlsat is sensitive to that order."""
    import random

    lines = (PROOFS / f"{tid}.smt2").read_text(encoding="utf-8").splitlines()
    funs = [ln for ln in lines if ln.startswith("(declare-fun")]
    sorts = [ln for ln in lines if ln.startswith("(declare-sort")]
    rest = [ln for ln in lines if not ln.startswith("(declare-")]
    want = z3.unsat if BY_ID[tid].expect == "proved" else z3.sat
    for seed in range(3):
        shuffled = funs[:]
        random.Random(seed).shuffle(shuffled)
        s = z3.Solver()
        s.set("timeout", 10_000)
        s.add(z3.parse_smt2_string("\n".join(sorts + shuffled + rest)))
        assert s.check() == want, f"{tid} with declaration order #{seed}"


def test_prove_main_accepts_a_leading_separator(capsys: pytest.CaptureFixture[str]) -> None:
    """`cips-verify prove -- --only ID`: the main parser passes the `--` through."""
    assert prove_main(["--", "--only", "thm-4.10.3"]) == 0
    assert "thm-4.10.3.mutation-no-inclusion" in capsys.readouterr().out
