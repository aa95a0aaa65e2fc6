"""Test seam: relative noise on every numeric answer of the SDP solver, as another CPU gives.

Nothing a floating-point solve produced may be pinned byte for byte: on another CPU (other SIMD
paths, other BLAS kernels) the solver's last bits differ, the dyadic rounding of the Gram
matrices and of the inner polynomial can land one grid point over, and with them the exported
code's rationals, scaled integers and margins and the certificates' evidence. The tests hold
the meaning instead (masked golden files, freshness by meaning, margins and builds run on each
machine). This module is how that is tested here, on one machine: with

    CIPS_PERTURB_SDP=1e-12 .venv/bin/python -m pytest tests/codegen tests/golden tests/certificates

every SDP answer (each Gram block, free variable and margin of `sos.blocks.solve_blocks`, and
the cvxpy fallback's `sos.sdp._cvxpy`) is multiplied by 1 + e*u, u uniform in [-1, 1] from a
seeded generator, in the test process, in every xdist worker and in every child interpreter a
test starts (`tests/conftest.py` puts this directory on PYTHONPATH, where `sitecustomize.py`
installs it before anything is imported). It lives under tests/ only: the package has no knob.

The patch is applied as each target module is executed (a meta-path finder), so installing it
imports nothing of cips_verify: the start-up and isolation tests see the same imports.
"""

from __future__ import annotations

import contextlib
import importlib.abc
import importlib.machinery
import os
import sys
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

ENV = "CIPS_PERTURB_SDP"
HERE = Path(__file__).resolve().parent
_state = {"scale": 0.0, "rng": None}


def _noisy(x):
    import numpy as np

    if _state["rng"] is None:
        _state["rng"] = np.random.default_rng(20261225)
    a = np.asarray(x, dtype=float)
    return a * (1.0 + _state["scale"] * _state["rng"].uniform(-1.0, 1.0, a.shape))


def _solve_blocks(original):
    def solve_blocks(*args, **kwargs):
        found = original(*args, **kwargs)
        return replace(
            found, blocks=tuple(_noisy(b) for b in found.blocks), free=_noisy(found.free), margin=float(_noisy(found.margin))
        )

    solve_blocks.perturbed = original
    return solve_blocks


def _cvxpy(original):
    def cvxpy(*args, **kwargs):
        numeric = original(*args, **kwargs)
        if numeric.q is None:
            return numeric
        return replace(
            numeric,
            q=_noisy(numeric.q),
            sigma=tuple(_noisy(s) for s in numeric.sigma),
            multipliers=tuple(tuple(_noisy(g) for g in m) for m in numeric.multipliers),
        )

    cvxpy.perturbed = original
    return cvxpy


PATCHES = {"cips_verify.sos.blocks": ("solve_blocks", _solve_blocks), "cips_verify.sos.sdp": ("_cvxpy", _cvxpy)}


def _patch(module) -> None:
    attribute, wrap = PATCHES[module.__name__]
    original = getattr(module, attribute)
    if hasattr(original, "perturbed"):
        return
    wrapped = wrap(original)
    for other in list(sys.modules.values()):  # the module, and those that imported the name from it
        if getattr(other, "__name__", "").startswith("cips_verify") and getattr(other, attribute, None) is original:
            setattr(other, attribute, wrapped)


class _Loader(importlib.abc.Loader):
    def __init__(self, loader) -> None:
        self.loader = loader

    def create_module(self, spec):
        return self.loader.create_module(spec)

    def exec_module(self, module) -> None:
        self.loader.exec_module(module)
        _patch(module)


class _Finder(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        if name not in PATCHES:
            return None
        spec = importlib.machinery.PathFinder.find_spec(name, path)
        if spec is not None and spec.loader is not None:
            spec.loader = _Loader(spec.loader)
        return spec


def install(scale: float) -> None:
    """Perturb every SDP answer of this process by `scale` (relative), now and on import."""
    _state["scale"] = scale
    for name in PATCHES:
        if name in sys.modules:
            _patch(sys.modules[name])
    if not any(isinstance(f, _Finder) for f in sys.meta_path):
        sys.meta_path.insert(0, _Finder())


def uninstall() -> None:
    """Every patch undone (in each module that holds a patched name): the solver's answers as
    they come."""
    for module in list(sys.modules.values()):
        if getattr(module, "__name__", "").startswith("cips_verify"):
            for attribute, _ in PATCHES.values():
                if hasattr(value := getattr(module, attribute, None), "perturbed"):
                    setattr(module, attribute, value.perturbed)
    sys.meta_path[:] = [f for f in sys.meta_path if not isinstance(f, _Finder)]
    _state["scale"] = 0.0


@contextlib.contextmanager
def perturbed(scale: float) -> Iterator[None]:
    """`install(scale)` for the block, then the state before it (a whole-run perturbation stays)."""
    before = _state["scale"]
    install(scale)
    try:
        yield
    finally:
        if before:
            _state["scale"] = before
        else:
            uninstall()


def install_from_environment() -> float:
    """`install` at the scale CIPS_PERTURB_SDP gives (0: nothing), and this directory on the
    PYTHONPATH of child processes so they are perturbed too. Returns the scale."""
    scale = float(os.environ.get(ENV) or 0)
    if scale:
        install(scale)
        paths = os.environ.get("PYTHONPATH", "").split(os.pathsep)
        if str(HERE) not in paths:
            os.environ["PYTHONPATH"] = os.pathsep.join([str(HERE), *filter(None, paths)])
    return scale
