"""`check --format html`: one self-contained page (no script, nothing from the network) with
the obligations, the quantities, the counterexample and a figure whose marks are the report's
exact numbers; rendered in headless Chromium, the page is not blank and logs no console error.

Chromium is Debian's `chromium` package; without it the rendering tests are skipped with a
message saying so (the rest still runs)."""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from html import escape
from pathlib import Path

import pytest

import cips_verify
from cips_verify.cli import main as cli
from cips_verify.foundation.numbers import show
from cips_verify.report.html import render
from cips_verify.report.quantities import readable

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
needs_chromium = pytest.mark.skipif(
    CHROMIUM is None, reason="CHROMIUM IS NOT INSTALLED: the HTML report was not rendered (Debian: apt-get install -y chromium)"
)


def _page(tmp_path: Path, *specs: str) -> str:
    target = tmp_path / "report.html"
    cli.main(["check", *(str(SPECS / s) for s in specs), "--format", "html", "-o", str(target), "--timeout", "60"])
    return target.read_text()


def _self_contained(page: str) -> None:
    assert page.startswith("<!DOCTYPE html>")
    assert not re.search(r"<script|<link|<iframe|<img|@import|url\(|\bsrc=", page, re.I)
    assert set(re.findall(r"https?://[^\s\"']+", page)) <= {"http://www.w3.org/2000/svg"}
    for svg in re.findall(r"<svg.*?</svg>", page, re.S):
        ET.fromstring(svg)  # well-formed


def test_the_page_has_every_obligation_quantity_and_counterexample(tmp_path: Path) -> None:
    page = _page(tmp_path, "v2v_platoon_published.yaml")
    _self_contained(page)
    report = cips_verify.check(SPECS / "v2v_platoon_published.yaml", timeout=60)
    for r in report.obligations:
        assert f"<code>{r.id}</code>" in page
    for label, text in readable(report.checked):
        assert escape(text) in page, label
    assert escape(report.counterexamples["claims.robust_region"]) in page


@pytest.mark.slow
def test_the_1d_figure_marks_the_exact_trigger_landing_and_horizon(tmp_path: Path) -> None:
    report = cips_verify.check(SPECS / "uav_slam.yaml", timeout=60)
    page = render([report.checked])
    _self_contained(page)
    q = report.checked.quantities
    from cips_verify.quantities.derive import takes_effect

    landing = takes_effect(report.checked.model, q.trigger_time)
    for text in (
        f"trigger t_r = {show(q.trigger_time)} s",
        f"lands at e(t_r) = {show(landing)} s",
        f"tau* = {show(q.tau_star.crossing.exact)} s",
    ):
        assert escape(text) in page
    assert page.count("<svg") == 1 and "trajectory" in page


@pytest.mark.slow
def test_2d_draws_the_plane_and_higher_dimensions_a_slice_and_a_table(tmp_path: Path) -> None:
    page = _page(tmp_path, "disk_obstacle.yaml", "ball_6d.yaml")
    _self_contained(page)
    assert page.count("<svg") == 2  # the disk's plane; a slice of the 6-D ball through its reset
    assert page.count('<table class="figure">') == 1 and "6-D: the reset, the regions" in page
    disk = cips_verify.check(SPECS / "disk_obstacle.yaml", timeout=60)
    assert escape(f"trigger t_r = {show(disk.checked.quantities.trigger_time)} s") in page


def test_an_invalid_spec_is_listed_with_its_error(tmp_path: Path) -> None:
    target = tmp_path / "r.html"
    code = cli.main(["check", str(ROOT / "tests" / "corpus" / "strict_inequality.yaml"), "--format", "html", "-o", str(target)])
    page = target.read_text()
    assert code == 3 and "invalid" in page and "strict" in page


def _chromium(page: Path, shot: Path) -> str:
    """Render page in a fresh headless Chromium; its stderr log (console messages included)."""
    with tempfile.TemporaryDirectory() as profile:
        done = subprocess.run(
            [
                CHROMIUM,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                f"--user-data-dir={profile}",
                "--enable-logging=stderr",
                "--v=0",
                "--window-size=1000,900",
                f"--screenshot={shot}",
                page.as_uri(),
            ],
            capture_output=True,
            text=True,
            timeout=180,
        )
    assert shot.exists(), done.stderr[-2000:]
    return done.stderr


def _console_errors(log: str) -> list[str]:
    return [line for line in log.splitlines() if "Uncaught" in line or "ERROR:CONSOLE" in line or ":CONSOLE(" in line]


def _not_blank(shot: Path) -> None:
    from matplotlib import image

    pixels = image.imread(shot)[..., :3]
    white = (pixels > 0.97).all(axis=-1)
    colours = {tuple(p) for p in (pixels[::7, ::7] * 255).astype(int).reshape(-1, 3)}
    assert white.mean() < 0.98 and len(colours) > 20, f"{shot.name} looks blank"


@pytest.mark.slow
@needs_chromium
def test_the_console_check_sees_errors(tmp_path: Path) -> None:
    """The detector itself: a page whose script throws is caught."""
    bad = tmp_path / "bad.html"
    bad.write_text("<!DOCTYPE html><html><body><p>x</p><script>throw new Error('seen')</script></body></html>")
    assert _console_errors(_chromium(bad, tmp_path / "bad.png"))


@needs_chromium
@pytest.mark.slow
@pytest.mark.parametrize("spec", ["v2v_platoon.yaml", "uav_slam.yaml", "cassini_peanut.yaml"])
def test_the_report_renders_in_chromium(tmp_path: Path, spec: str) -> None:
    page = tmp_path / f"{Path(spec).stem}.html"
    page.write_text(_page(tmp_path, spec))
    shot = tmp_path / f"{Path(spec).stem}.png"
    log = _chromium(page, shot)
    assert _console_errors(log) == []
    _not_blank(shot)
