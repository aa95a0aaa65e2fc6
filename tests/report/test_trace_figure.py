"""A refutation drawn and told as data: the counterexample trace in the JSON report, its figure
in the HTML report, the summary table of a multi-spec page, and round tick values.

Truth by hand for specs/v2v_platoon_published.yaml (gap >= 3, L = 8.5 m/s, dt = 0.3 s,
L_reg = 0.1 s, the claimed region gap >= 5.55): a sample at 5.55 requests nothing; closing at
8.5 m/s the gap is 5.55 - 2.55 = 3 at the next sample (0.3 s later: the request), and
5.55 - 3.4 = 2.15 when the regeneration lands 0.1 s after that, outside A. One period before the
first sample the path was at 5.55 + 2.55 = 8.1, inside the claimed region too.
"""

from __future__ import annotations

import json
import math
from fractions import Fraction
from pathlib import Path

from hypothesis import assume, given
from hypothesis import strategies as st

from cips_verify.cli.main import main
from cips_verify.report.figure import nice_ticks

ROOT = Path(__file__).resolve().parents[2]
PUBLISHED = str(ROOT / "specs" / "v2v_platoon_published.yaml")
BOX = """cips: 1
name: box-2d
space: {coordinates: [x, y], norm: max}
admissible: [x <= 5, x >= -5, y <= 5, y >= -5]
drift: {lipschitz: 2}
timing: {sample_period: 0.25, latency: 0.25}
regeneration: {reset: {x: 0, y: 0}}
window: 10
claims: {robust_region: [x <= 4.5, x >= -4, y <= 4, y >= -4]}
"""


def _trace(capsys, spec: str) -> list[dict]:
    assert main(["check", "--format", "json", spec]) == 1
    report = json.loads(capsys.readouterr().out)
    return next(o["trace"] for o in report["obligations"] if "trace" in o)


def test_the_published_v2v_counterexample_is_the_hand_derived_trace(capsys):
    trace = _trace(capsys, PUBLISHED)
    assert [(s["t"]["exact"], s["state"]["gap"]["exact"], s["outside_A"]) for s in trace] == [
        ("0", "81/10", False),
        ("3/10", "111/20", False),
        ("3/5", "3", False),
        ("7/10", "43/20", True),
    ]
    assert trace[2]["note"] == "request sent" and trace[3]["note"] == "when the regeneration lands"


def test_a_2d_trace_starts_in_the_claim_moves_within_the_drift_bound_and_ends_outside_a(tmp_path, capsys):
    """Whatever escape the solver picks: the first instant inside the claimed box, consecutive
    instants at most L * (time between them) apart in the max norm, the last outside the square."""
    spec = tmp_path / "box.yaml"
    spec.write_text(BOX)
    trace = _trace(capsys, str(spec))
    points = [(Fraction(s["state"]["x"]["exact"]), Fraction(s["state"]["y"]["exact"])) for s in trace]
    times = [Fraction(s["t"]["exact"]) for s in trace]
    x, y = points[0]
    assert -4 <= x <= Fraction(9, 2) and -4 <= y <= 4
    for (p, q), (a, b) in zip(zip(points, points[1:]), zip(times, times[1:])):
        assert max(abs(q[0] - p[0]), abs(q[1] - p[1])) <= 2 * (b - a)
    assert max(abs(points[-1][0]), abs(points[-1][1])) > 5 and trace[-1]["outside_A"]
    assert [s["outside_A"] for s in trace[:-1]] == [False] * (len(trace) - 1)


def test_the_html_page_draws_the_trace_and_opens_with_a_summary(tmp_path, capsys):
    spec = tmp_path / "box.yaml"
    spec.write_text(BOX)
    page = tmp_path / "r.html"
    main(["check", "--format", "html", "-o", str(page), PUBLISHED, str(spec)])
    text = page.read_text()
    assert text.index('<table class="summary">') < text.index('<section class="spec"')
    for anchor in ("spec-" + "".join(c if c.isalnum() or c in "_-" else "-" for c in s) for s in (PUBLISHED, str(spec))):
        assert f'href="#{anchor}"' in text and f'id="{anchor}"' in text
    assert text.count("the counterexample of claims.robust_region</title>") == 2  # one figure per refuted spec
    assert "2.15 at 0.7 s" in text and ">counterexample<" in text and ">outside A<" in text


@given(st.floats(-1e6, 1e6), st.floats(1e-6, 1e6))
def test_ticks_are_round_inside_the_range_and_few(lo, width):
    assume(width > 1e-6 * max(1.0, abs(lo)))  # an axis a double can still divide into steps
    hi = lo + width
    ticks = nice_ticks(lo, hi)
    assert 1 <= len(ticks) <= 7
    assert all(lo - 1e-9 * width <= t <= hi + 1e-9 * width for t in ticks)
    if len(ticks) >= 2:  # the step is 1, 2 or 5 times a power of ten (up to the doubles' cancellation)
        step = ticks[1] - ticks[0]
        mantissa = step / 10 ** math.floor(math.log10(step))
        assert min(abs(mantissa - m) for m in (1, 2, 5, 10)) < 1e-3


def test_labels_of_nearby_marks_do_not_overlap():
    """Three dots at the same spot: each label moves a line until it overlaps none before it."""
    from cips_verify.report.figure import LETTER, Canvas

    canvas = Canvas((0.0, 1.0), (0.0, 1.0), ("x", "y"))
    labels = ["trigger t_r = 1.9 s", "reset -3, 0", "lands at e(t_r) = 2 s"]
    for label in labels:
        canvas.dot(0.2, 0.5, "#000", label)
    boxes = canvas.taken
    assert len(boxes) == 3
    for i in range(3):
        assert abs(boxes[i][2] - boxes[i][0] - len(labels[i]) * LETTER) < 1e-9
        for j in range(i):
            a, b = boxes[i], boxes[j]
            assert not (a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]), (a, b)


def test_with_a_docs_address_the_reports_link_their_ids(tmp_path, capsys):
    """--docs-url: the HTML obligations table links each id and correction, SARIF's rules carry
    helpUri; without it neither report links anywhere (no guessed address)."""
    page, sarif = tmp_path / "r.html", tmp_path / "r.sarif"
    base = "https://docs.example.org/cips"
    main(["check", PUBLISHED, "--format", "html", "-o", str(page), "--docs-url", base])
    main(["check", PUBLISHED, "--format", "sarif", "-o", str(sarif), "--docs-url", base])
    text = page.read_text()
    assert f'href="{base}/reference/obligations/#claims.robust_region"' in text
    assert f'href="{base}/corrections/e1/#e1"' in text
    rules = json.loads(sarif.read_text())["runs"][0]["tool"]["driver"]["rules"]
    assert all(r["helpUri"] == f"{base}/reference/obligations/#{r['id']}" for r in rules)
    main(["check", PUBLISHED, "--format", "html", "-o", str(page)])
    assert "docs.example.org" not in page.read_text() and '<a href="http' not in page.read_text()
