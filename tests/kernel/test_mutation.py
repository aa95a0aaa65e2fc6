"""Mutation test of the kernel's statement builders: every single flipped
comparison, dropped unary minus or swapped norm kind in the statement builders (`MUTATED`) must make the
kernel judge at least one certificate differently (a refusal, a lost re-derivation, another
reason, or a crash): the true certificates of specs/, tests/certificates/specs/ and the specs
written below, and the same certificates forged (every verdict flipped, the binding renamed),
whose refusals carry the kernel's own reasons. So no line of the builders is unexercised.

The certificates are written at test time by `check` (so the test does not depend on the
committed ones being fresh); each mutant is a copy of the kernel package under a new name with
one node of one builder module changed, imported with importlib and run in this process.
"""

from __future__ import annotations

import ast
import copy
import importlib
import json
import shutil
import signal
import sys

import pytest

from .conftest import ROOT, SPECS, cli
from .test_rules_claims import CASES as CLAIMS, text as claim_text

KERNEL = ROOT / "cips_kernel"
# the statement builders: what the kernel derives from a spec and how it decides it
MUTATED = ("statements.py", "shapes.py", "rules.py", "horizons.py", "trajectory.py", "claims.py", "resets.py")
FLIP = {
    ast.Lt: ast.GtE,
    ast.GtE: ast.Lt,
    ast.Gt: ast.LtE,
    ast.LtE: ast.Gt,
    ast.Eq: ast.NotEq,
    ast.NotEq: ast.Eq,
    ast.In: ast.NotIn,
    ast.NotIn: ast.In,
    ast.Is: ast.IsNot,
    ast.IsNot: ast.Is,
}
NORMS = ("euclidean", "max", "sum", "weighted")
KNOWN_SURVIVORS = 0  # every mutant is caught (29 of 199 survived before the specs and forgeries below)
TEST_SPECS = ROOT / "tests" / "certificates" / "specs"  # weighted norms; a euclidean disk under max and sum
V2V = (SPECS / "v2v_platoon.yaml").read_text()  # r = 3.4, sound region gap >= 6.4, tau* = 2 s
UAV = (SPECS / "uav_slam_published.yaml").read_text()
UPPER = """cips: 1
name: upper-{tag}
space: {{coordinates: [x], norm: {norm}}}
admissible: [x <= 5, x >= -5]
drift: {{lipschitz: 2}}
timing: {{sample_period: 0.1, latency: 0.1, takes_effect: {effect}}}
regeneration: {{reset: {{x: 1}}}}
window: 10
claims: {{robust_region: [{region}], trigger_time: {trigger}}}
"""
# a linear trajectory from (0, 0) under L = 1: |(vx, vy)| is 0.8 under max (proved), 0.8 sqrt(2) under
# the euclidean norm and 1.2 under sum (refuted); the faces x + y <= 4, x - y >= -3 are 4 and 3 away
# in dual-norm units: tau* = 3/2 (max), 3 sqrt(2)/2 (euclidean), 3 (sum)
LINEAR = """cips: 1
name: linear-{norm}
space: {{coordinates: [x, y], norm: {norm}}}
admissible: [x + y <= 4, x - y >= -3]
drift: {{lipschitz: 1}}
timing: {{sample_period: 0.1, latency: 0.1}}
regeneration: {{reset: {{x: 0, y: 0}}}}
trajectory: {{x: {vx}*s, y: {vy}*s}}
window: 10
"""

DOMAIN = """cips: 1
name: {tag}
space: {{coordinates: [x, y], norm: {norm}, domain: [{domain}]}}
admissible: [{admissible}]
drift: {{lipschitz: 1}}
timing: {{sample_period: 0.1, latency: 0.1}}
regeneration: {{reset: {{x: 0, y: 0}}}}
window: 10
"""


def generated() -> dict[str, str]:
    """Specs written at test time so the mutants meet each branch's both sides: 1-D claims at
    and just past the bound (lower and upper faces, both takes_effect rules), an envelope
    trajectory refuted by an exact witness (and its exit through the upper face of two), a sum of
    two moduli, linear 2-D trajectories under each polyhedral and the euclidean norm, an SOS
    bracket with a second constraint that does not bind, a 1-D ball whose claim is not read, a
    slab, and faces and a disk inside domains (the slab complement and a face the domain never
    violates are in tests/certificates/specs/)."""
    out = {
        "v2v_at_bound": V2V,
        "v2v_past_region": V2V.replace("robust_region: [gap >= 6.4]", "robust_region: [gap >= 6.39]"),
        "v2v_past_trigger": V2V.replace("trigger_time: 1.9", "trigger_time: 1.91"),
        "uav_refuted_envelope": UAV.replace("lipschitz: 0.55", 'modulus: "max(0.5*h, 0.9*sqrt(h))"'),
        "peanut_waist": (SPECS / "cassini_peanut.yaml")
        .read_text()
        .replace("reset: {x: 1, y: 0}", "reset: {x: 0, y: 0}")
        .replace("lipschitz: 0.4", "lipschitz: 2"),  # Axiom 1 refuted through an SOS share by a recorded drift
        "uav_sum": UAV.replace("lipschitz: 0.55", "combine: sum\n  sources: [{lipschitz: 0.55}, {modulus: 0.95*sqrt(h)}]"),
        # max(0.5 h, 0.9 sqrt(h)) reaches e = -1 at 100/81 (tau*), C reaches 1.5 at (30/19)^2 = 900/361
        "uav_two_faces": UAV.replace("lipschitz: 0.55", 'modulus: "max(0.5*h, 0.9*sqrt(h))"')
        .replace("  - e <= 1.5\n", "  - e <= 1.5\n  - e >= -1\n")
        .replace("  domain: [e >= 0]\n", ""),
        # the wall x <= 3 is 2 away: the peanut's bracket (tau* ~ 1.12 s) binds
        "peanut_wall": (SPECS / "cassini_peanut.yaml").read_text().replace("<= 1.21\n", "<= 1.21\n  - x <= 3\n"),
        # r = 0.4 shrinks x^2 <= 25 to x^2 <= 21.16: the claim x <= 100 is refuted by check, not read here
        "ball_1d": UPPER.format(tag="ball", norm="euclidean", effect="on_completion", region="x <= 100", trigger="1.9").replace(
            "[x <= 5, x >= -5]", "[x**2 <= 25]"
        ),
    }
    out["slab_corpus"] = (ROOT / "tests" / "corpus" / "slab_from_quadric.yaml").read_text()
    # a 1-D SOS constraint: tau* = 5 s from the kernel's own distance on the line (`_below`), the
    # trigger 4.9 s on the grid re-derived only with it
    out["quartic_corpus"] = (ROOT / "tests" / "corpus" / "nonconvex_quartic.yaml").read_text()
    # the same under the max norm (|x| on the line): no held query reads a polyhedral norm's ball,
    # so the lower end is the kernel's Sturm bound alone
    out["quartic_max"] = out["quartic_corpus"].replace("  coordinates: [x]\n", "  coordinates: [x]\n  norm: max\n")
    # A = [0, 1] eroded by 0.6 is empty: tau_dt = 0, refuted by the reset 0.5 being 0.5 < 0.6 from outside
    out["empty_erosion_corpus"] = (ROOT / "tests" / "corpus" / "empty_interior_erosion.yaml").read_text()
    # faces inside domains: x + y <= 4's nearest direction recedes in the cone around (1, 1) under max
    # (-sign(a)) and along e_x in the strip y <= 10 under sum; 2x + y <= 8's only one, e_x under sum,
    # recedes in x - y >= -10 (e_y and -e_x do not); x + y >= -1's, (-1, -1) under max, leaves x >= 0
    # (not re-derived), nor is that face never violated there; a disk's 5-ball stays in x >= -10 and
    # leaves x >= -1 (check's horizon is then unknown)
    for tag, norm, domain, admissible in [
        ("max_cone", "max", "-x + 2*y >= -10, 2*x - y >= -10", "x + y <= 4"),
        ("sum_strip", "sum", "y <= 10", "x + y <= 4"),
        ("sum_tilted", "sum", "x - y >= -10", "2*x + y <= 8"),
        ("max_cut", "max", "x >= 0", "x + y >= -1"),
        ("disk_domain", "euclidean", "x >= -10", "x**2 + y**2 <= 25"),
        ("disk_cut", "euclidean", "x >= -1", "x**2 + y**2 <= 25"),
    ]:
        out[tag] = DOMAIN.format(tag=tag, norm=norm, domain=domain, admissible=admissible)
    # claimed regions above 1-D (the hand-derived cases of test_rules_claims), then a box claim in
    # the square |x|, |y| <= 5 (share |x|, |y| <= 4) inside the domain x >= 0: the vertex (4.5, 1)
    # refutes, while (-4.5, 1) is outside the domain (x >= -5 is redundant there: proved); and
    # against the peanut's SOS share, which proves only
    for i, (admissible, claim, norm, n, _) in enumerate(CLAIMS):
        out[f"claim_{i}"] = claim_text(admissible, claim, norm, n)
    for tag, claim in [("inside", "x >= 1, x <= 4.5, y >= -1, y <= 1"), ("outside", "x >= -4.5, x <= 1, y >= -1, y <= 1")]:
        out[f"claim_domain_{tag}"] = (
            claim_text("x <= 5, x >= -5, y <= 5, y >= -5", claim)
            .replace("norm: euclidean", "norm: euclidean, domain: [x >= 0]")
            .replace("{x: 0, y: 0}", "{x: 0.5, y: 0}")
        )
    peanut = (SPECS / "cassini_peanut.yaml").read_text()
    for tag, claim in [("small", "x >= 0.9, x <= 1.1, y >= -0.05, y <= 0.05"), ("large", "x >= -1, x <= 1, y >= -1, y <= 1")]:
        out[f"claim_sos_{tag}"] = peanut.replace("window:", f"claims: {{robust_region: [{claim}]}}\nwindow:", 1)
    for norm, vx, vy in [("max", "0.8", "-0.8"), ("euclidean", "0.8", "0.8"), ("sum", "0.6", "0.6")]:
        out[f"linear_{norm}"] = LINEAR.format(norm=norm, vx=vx, vy=vy)
    # x <= 5 from x = 1 under L = 2: r = 0.4, the share [-4.6, 4.6], tau* = 2 s, trigger 1.9 s
    for tag, norm, effect, region, trigger in [
        ("at", "euclidean", "on_completion", "x <= 4.6, x >= -4.6", "1.9"),
        ("past_hi", "max", "on_completion", "x <= 4.61, x >= -4.6", "1.9"),
        ("past_lo", "sum", "next_sample", "x <= 4.6, x >= -4.61", "1.95"),
        ("next", "euclidean", "next_sample", "x <= 4.5", "1.8"),
    ]:
        out[f"upper_{tag}"] = UPPER.format(tag=tag, norm=norm, effect=effect, region=region, trigger=trigger)
    out.update(_reset_sets())
    return out


RESET = """cips: 1
name: reset-{tag}
space: {{coordinates: [{names}], norm: {norm}}}
admissible: [{admissible}]
drift: {{lipschitz: 1}}
timing: {{sample_period: 0.1, latency: 0.1}}
regeneration: {{reset: [{reset}]}}
window: 10
"""


def _reset_sets() -> dict[str, str]:
    """Reset sets of each shape the kernel reads (r = 1/5): the triangle (0,0), (2,0), (0,2)
    against x + 2y <= 10 is worst at (0, 2), d = 6 / ||(1, 2)||_* under each norm; its vertex (2, 0)
    is outside the share x <= 17/10 of x <= 19/10 (refuted); a box in a disk is worst at its corner
    (5 - sqrt(2)); a cube listed y first in a ball (its minors need a row exchange), 5 - sqrt(3);
    the disk x^2 + y^2 <= 1 of the norm, 2 sqrt(5) - 1; a segment outside the unit disk (not
    convex: no vertex rule); a point reset on A's boundary (no horizon); the peanut under the sum
    norm (an SOS query with |u|_1 written by ite)."""
    triangle = "x >= 0, y >= 0, x + y <= 2"
    out = {
        f"reset_triangle_{norm}": RESET.format(
            tag=f"triangle-{norm}", names="x, y", norm=norm, admissible="x + 2*y <= 10", reset=triangle
        )
        for norm in ("euclidean", "max", "sum")
    }
    out["reset_vertex_out"] = RESET.format(tag="out", names="x, y", norm="max", admissible="x <= 1.9", reset=triangle)
    out["reset_box_disk"] = RESET.format(
        tag="box", names="x, y", norm="euclidean", admissible="x**2 + y**2 <= 25", reset="x >= -1, x <= 1, y >= -1, y <= 1"
    )
    out["reset_cube"] = RESET.format(
        tag="cube",
        names="x, y, z",
        norm="euclidean",
        admissible="x**2 + y**2 + z**2 <= 25",
        reset="y >= -1, x >= -1, z >= -1, y <= 1, x <= 1, z <= 1",
    )
    out["reset_disk"] = RESET.format(
        tag="disk", names="x, y", norm="euclidean", admissible="x + 2*y <= 10", reset="x**2 + y**2 <= 1"
    )
    out["reset_segment_ring"] = RESET.format(
        tag="ring", names="x, y", norm="euclidean", admissible="x**2 + y**2 >= 1", reset="x >= -2, x <= 2, y >= 2, y <= 2"
    )
    out["reset_on_boundary"] = RESET.format(tag="edge", names="x", norm="euclidean", admissible="x >= 0", reset="x >= 0, x <= 0")
    # an empty A (x >= 1 and x <= 0 combine to -1) and a thin one whose share x >= 1/5, x <= 0 has
    # no interior (they combine to -1/5): Farkas and Gordan
    out["empty_a"] = RESET.format(tag="empty", names="x", norm="euclidean", admissible="x >= 1, x <= 0", reset="x >= 0, x <= 0")
    out["thin_a"] = RESET.format(
        tag="thin", names="x", norm="euclidean", admissible="x >= 0, x <= 0.2", reset="x >= 0.1, x <= 0.1"
    )
    # the reset set x <= -1, 1 <= y <= 2 is unbounded along -e_x (a ray found only with the sign -1)
    # and leaves x >= -10: no vertex rule; a ball of W = diag(4, 1), 4x^2 + y^2 <= 1, is 5 / (1/2) - 1 = 9
    # from x <= 5; a reset 0.49 outside the share [0.4999, 0.5001] of [0, 1] (r = 0.4999), whose interior
    # is not empty (it combines to 2/10000 > 0), though no point is found near the reset
    out["reset_unbounded"] = RESET.format(
        tag="unbounded", names="x, y", norm="max", admissible="x >= -10", reset="x <= -1, y >= 1, y <= 2"
    )
    # the strip x <= y <= x + 1 cut by x <= -1 is unbounded along (-1, -1), a ray with two non-zero
    # components (from the face y - x >= 0: u = (1, 1), either way along it)
    out["reset_diagonal"] = RESET.format(
        tag="diagonal", names="x, y", norm="max", admissible="x + y >= -100", reset="y >= x, y <= x + 1, x <= -1"
    )
    out["reset_weighted_ball"] = RESET.format(
        tag="weighted", names="x, y", norm="{weighted: [[4, 0], [0, 1]]}", admissible="x <= 5", reset="4*x**2 + y**2 <= 1"
    )
    out["narrow_share"] = (
        UPPER.format(tag="narrow", norm="euclidean", effect="on_completion", region="x >= 0.4", trigger="0")
        .replace("[x <= 5, x >= -5]", "[x >= 0, x <= 1]")
        .replace("lipschitz: 2", "lipschitz: 1")
        .replace("latency: 0.1", "latency: 0.3999")
        .replace("{x: 1}", "{x: 0.49}")
        .replace("claims: {robust_region: [x >= 0.4], trigger_time: 0}\n", "")
    )
    out["peanut_sum"] = (
        (SPECS / "cassini_peanut.yaml").read_text().replace("  coordinates: [x, y]\n", "  coordinates: [x, y]\n  norm: sum\n")
    )
    return out


def mutants(tree: ast.Module) -> list[tuple[str, ast.Module]]:
    """One (description, tree) per flipped comparison, dropped unary minus, swapped norm kind."""
    sites = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Compare):
            sites += [("compare", node, i) for i, op in enumerate(node.ops) if type(op) in FLIP]
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            sites.append(("minus", node, 0))
        elif isinstance(node, ast.Constant) and node.value in NORMS:
            sites.append(("norm", node, 0))
    out = []
    for index, (kind, _, i) in enumerate(sites):
        mutant = copy.deepcopy(tree)
        node = _same(mutant, sites[index][1], tree)
        if kind == "compare":
            node.ops[i] = FLIP[type(node.ops[i])]()
            what = f"line {node.lineno}: {type(sites[index][1].ops[i]).__name__} -> {type(node.ops[i]).__name__}"
        elif kind == "minus":
            node.op = ast.UAdd()
            what = f"line {node.lineno}: -x -> +x"
        else:
            node.value = NORMS[(NORMS.index(node.value) + 1) % len(NORMS)]
            what = f"line {node.lineno}: norm {sites[index][1].value!r} -> {node.value!r}"
        out.append((what, ast.fix_missing_locations(mutant)))
    return out


def _same(mutant: ast.Module, node: ast.AST, tree: ast.Module) -> ast.AST:
    """The node of the mutant's copy at the position of `node` in the original tree."""
    position = next(i for i, n in enumerate(ast.walk(tree)) if n is node)
    return next(n for i, n in enumerate(ast.walk(mutant)) if i == position)


def _judgement(judge, certificate: dict, text: str) -> tuple:
    verdict = judge.judge(certificate, text)
    return sorted(verdict.refused), sorted(verdict.undecided), sorted(verdict.rederived)


def _judgements(package: str, cases: list[tuple[dict, str]]) -> list[tuple]:
    judge = importlib.import_module(f"{package}.judge")
    return [_judgement(judge, certificate, text) for certificate, text in cases]


def _caught(package: str, cases: list[tuple[dict, str]], truth: list[tuple], order: list[int]) -> bool:
    """Whether some case is judged otherwise than by the true kernel; the cases are tried in
    `order`, and the one that catches goes to its front (mutants of one line tend to be caught
    by the same certificate), so most mutants cost one or two judgements instead of all."""
    judge = importlib.import_module(f"{package}.judge")
    for position, i in enumerate(order):
        if _judgement(judge, *cases[i]) != truth[i]:
            order.insert(0, order.pop(position))
            return True
    return False


def forged(certificate: dict) -> dict:
    """Every recorded verdict flipped (proved <-> refuted) and the binding constraint renamed: the
    kernel refuses each flip with its own statement and reason, so a mutant that changes a reason
    (a witness point, a shown interval) or stops naming the binding is caught too."""
    out = copy.deepcopy(certificate)
    for ob in out["obligations"]:
        ob["verdict"] = {"proved": "refuted", "refuted": "proved"}.get(ob["verdict"], ob["verdict"])
    if "binding" in out["body"]["quantities"].get("tau_star", {}):
        out["body"]["quantities"]["tau_star"]["binding"] = "a constraint of another spec"
    return out


def _timeout(signum, frame):
    raise TimeoutError("the mutant does not terminate")


@pytest.mark.slow
def test_every_mutant_of_the_statement_builders_is_caught(tmp_path):
    (tmp_path / "specs").mkdir()
    for stem, text in generated().items():
        (tmp_path / "specs" / f"{stem}.yaml").write_text(text)
    written = cli(
        "check",
        "specs/",
        str(TEST_SPECS),
        str(tmp_path / "specs"),
        "--jobs",
        "2",
        "--timeout",
        "5",
        "--certificates",
        str(tmp_path / "certs"),
    )
    assert written.returncode in (0, 1, 2), written.stdout + written.stderr
    cases = []
    for path in sorted((tmp_path / "certs").glob("*.json")):
        certificate = json.loads(path.read_text())
        cases.append((certificate, (ROOT / certificate["body"]["spec"]["file"]).read_text()))
    stems = {p.stem for p in (tmp_path / "certs").glob("*.json")}
    assert {p.stem for p in TEST_SPECS.glob("*.yaml")} | set(generated()) <= stems and len(stems) >= 20, stems
    weighted = next(c for c, text in cases if c["body"]["spec"]["name"] == "weighted-obstacle")
    obstacle = (TEST_SPECS / "weighted_obstacle.yaml").read_text()
    indefinite = obstacle.replace("[[4, 0], [0, 1]]", "[[4, 0], [0, -1]]")
    last_pivot = (
        obstacle.replace("[x, y]", "[x, y, z]")
        .replace("[[4, 0], [0, 1]]", "[[4, 0, 0], [0, 1, 0], [0, 0, -1]]")
        .replace("{x: 0, y: 0}", "{x: 0, y: 0, z: 0}")
    )  # pivots 4, 1, -1
    sys.path.insert(0, str(tmp_path))
    try:
        shutil.copytree(KERNEL, tmp_path / "original")
        truth = _judgements("original", cases)
        # a chance-constrained spec (a `risk:` key) is not read by the kernel yet: its true
        # certificate is refused as a whole, the same for every mutant, so it is no target here
        unread = [i for i, (refused, _, _) in enumerate(truth) if [s for s, _ in refused] == ["spec"]]
        assert all("\nrisk:" in cases[i][1] for i in unread), [cases[i][0]["body"]["spec"]["name"] for i in unread]
        cases = [c for i, c in enumerate(cases) if i not in unread]
        truth = [t for i, t in enumerate(truth) if i not in unread]
        assert all(not refused for refused, _, _ in truth), truth  # the true certificates pass
        # then held against W that are not positive definite, and every certificate forged
        held = [(weighted, indefinite), (weighted, last_pivot)] + [(forged(c), text) for c, text in cases]
        cases += held
        truth = _judgements("original", cases)
        assert all(refused for refused, _, _ in truth[-len(held) :]), truth
        found = [
            (module, f"{module}: {what}", mutant)
            for module in MUTATED
            for what, mutant in mutants(ast.parse((KERNEL / module).read_text()))
        ]
        survivors = []
        signal.signal(signal.SIGALRM, _timeout)
        order = list(range(len(cases)))
        for i, (module, what, mutant) in enumerate(found):
            package = f"mutant{i}"
            shutil.copytree(KERNEL, tmp_path / package)
            (tmp_path / package / module).write_text(ast.unparse(mutant))
            signal.alarm(20)
            try:
                caught = _caught(package, cases, truth, order)
            except Exception:  # noqa: BLE001 - a mutant that crashes the kernel is caught
                caught = True
            finally:
                signal.alarm(0)
            if not caught:
                survivors.append(what)
    finally:
        sys.path.remove(str(tmp_path))
    print(f"kernel mutation test: {len(found)} mutants of the rule modules, {len(found) - len(survivors)} killed")
    print("\n".join(survivors))
    assert len(found) >= 50
    # none survives: a ratchet, never raised
    assert len(survivors) <= KNOWN_SURVIVORS, f"{len(survivors)} of {len(found)} mutants survive: {survivors}"
