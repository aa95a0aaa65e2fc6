"""The 2-D picture is drawn; other dimensions are refused with the reason."""

from __future__ import annotations

import pytest

from cips_verify.sos.plot import plot_2d


@pytest.mark.slow
def test_plot_2d_writes_a_png(peanut_2d, tmp_path):
    out = plot_2d(peanut_2d.certificate, tmp_path / "peanut.png", resolution=60)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_plot_2d_refuses_3d(peanut_3d, tmp_path):
    with pytest.raises(ValueError, match="3 coordinates"):
        plot_2d(peanut_3d.certificate, tmp_path / "x.png")
