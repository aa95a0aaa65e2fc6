"""Slabs in the simulation (a quadric that factors, `model.shapes.Slab`): the signed distance is
the nearer face's inside and the overshoot past the met face outside, so the worst-case run
meets the boundary exactly at tau* and the published A (-) L*dt region overshoots by the drift
over the latency. Truth by hand: L = 1, dt = L_reg = 0.1, so r = 0.2; the published region
erodes by 0.1 only and is crossed by 0.1."""

from __future__ import annotations

import json

import pytest

from cips_verify.cli.simulate import main

INSIDE = """cips: 1
name: slab-inside
space: {coordinates: [x, y]}
admissible: ['(x - 1)*(x + 2) <= 0']
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration: {reset: {x: -0.5, y: 3}}
window: 10
"""
# -2 <= x <= 1 from x = -0.5: 1.5 to either face, tau* = 1.5 s
OUTSIDE = (
    INSIDE.replace("slab-inside", "slab-outside")
    .replace("'(x - 1)*(x + 2) <= 0'", "'x**2 >= 1'")
    .replace("{x: -0.5, y: 3}", "{x: 3, y: 3}")
)
# x <= -1 or x >= 1 from x = 3: 2 to the face x = 1, tau* = 2 s


@pytest.mark.parametrize("text, tau", [(INSIDE, "3/2"), (OUTSIDE, "2")], ids=["inside", "outside"])
def test_slab_clearance_is_exact(tmp_path, capsys, text, tau):
    spec = tmp_path / "slab.yaml"
    spec.write_text(text)
    assert main([str(spec), "--format", "json", "--policies", "self-triggered,canonical,published"]) == 0
    rows = {r["policy"]: r for r in json.loads(capsys.readouterr().out)["tables"][0]["policies"]}
    assert rows["self-triggered"]["min_clearance"]["exact"] == "0"  # lands exactly when the worst case meets a face
    assert rows["self-triggered"]["min_clearance_at"]["exact"] == tau
    assert rows["canonical"]["min_clearance"]["exact"] == "0" and rows["canonical"]["violations"] == 0
    assert rows["published"]["worst_depth"]["exact"] == "1/10"  # correction E1: the latency's drift
