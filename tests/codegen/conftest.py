"""Fixtures for the C export tests: the specs that prove, their plans, and compiled C.

- `gcc`: the compiler, or a skip (the only reason any export test skips);
- `report_of(name)`: the check Report of specs/<name>.yaml, computed once per session;
- `PROVED`: the specs in specs/ that check fully proves (the ones that export);
- `compile_library(plan, flags)`: the generated header built into a shared library through its
  unit of external wrappers (`abi_<function>`: the header's functions are static inline) and loaded
  with ctypes, cached per (spec, format, flags); its functions take and return plain Python values;
- `a_reset(report)`: the reset point, or a point of the reset set;
- `exact_holds(expr, symbols, point)`: whether the exact constraint expr >= 0 holds at a point
  of Fractions, decided exactly (radicals by the session's `exact` sign), never in floats.
"""

from __future__ import annotations

import ctypes
import shutil
import subprocess
from collections.abc import Callable
from fractions import Fraction
from pathlib import Path

import pytest
import sympy

from cips_verify.codegen import FORMATS, Plan, files, plan
from cips_verify.codegen.c_printer import abi_unit
from cips_verify.spec import load_spec
from cips_verify.pipeline import check

from .golden import structure

ROOT = Path(__file__).resolve().parents[2]
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"]
# the specs of specs/ that check fully proves; test_golden checks that this list is complete
PROVED = (
    "annulus_max_norm",
    "ball_6d",
    "box_max_norm",
    "box_max_norm_brownian",
    "cassini_peanut",
    "cassini_two_lobes",
    "composition",
    "disk_obstacle",
    "peanut_3d",
    "peanut_3d_reset_set",
    "peanut_4d",
    "peanut_6d",
    "pendulum_energy",
    "polytope_corridor",
    "uav_crosstrack",
    "uav_slam",
    "v2v_alg2_as_printed",
    "v2v_kinematics",
    "v2v_platoon",
    "v2v_platoon_brownian",
)
# The per-spec C tests (builds, sanitizers, boundaries, MISRA, branches, engine, ARM, margins) take
# 2-3 s per spec and test here: the fast set (`pytest -m "not slow"`) runs them on a 1-D and a 2-D
# spec, the full suite on every spec of PROVED.
FAST = ("box_max_norm", "v2v_platoon")
PER_SPEC = tuple(name if name in FAST else pytest.param(name, marks=pytest.mark.slow) for name in PROVED)


def as_golden(report, text: str) -> str:
    """What a golden file pins of generated code: a spec with SOS inner sets exports numbers a
    floating-point SDP produced, so its files are compared by their structure, every
    solver-derived number and polynomial masked (`golden.py`); every other spec's byte for byte."""
    return structure(text) if report.quantities.sos else text


def a_reset(report) -> tuple[sympy.Rational, ...]:
    """The reset point; with a reset set, a point of it: the reset of the certified exit's witness
    pair (sos.horizons), checked here to satisfy every constraint of the set exactly."""
    model = report.model
    if model.reset_point is not None:
        return model.reset_point
    found = next(h.admissible.reset for h in report.quantities.sos_horizons if getattr(h.admissible, "reset", None))
    point = tuple(sympy.Rational(x.numerator, x.denominator) for x in found)
    subs = dict(zip(model.symbols, point))
    assert all(sympy.expand(c.expr.subs(subs)) >= 0 for c in model.reset_set), point
    return point


@pytest.fixture(scope="session")
def gcc() -> str:
    path = shutil.which("gcc")
    if path is None:
        pytest.skip("gcc is not installed: the generated C cannot be compiled here")
    return path


@pytest.fixture(scope="session")
def report_of(backend):
    cache: dict[str, object] = {}

    def get(name: str):
        if name not in cache:
            cache[name] = check(load_spec(ROOT / "specs" / f"{name}.yaml"), backend, 30.0)
        return cache[name]

    return get


@pytest.fixture(scope="session")
def plan_of(report_of) -> Callable[[str, str], Plan]:
    cache: dict[tuple[str, str], Plan] = {}

    def get(name: str, real: str = "double") -> Plan:
        if (name, real) not in cache:
            cache[(name, real)] = plan(report_of(name), FORMATS[real])
        return cache[(name, real)]

    return get


def write(p: Plan, directory: Path) -> Path:
    directory.mkdir(parents=True, exist_ok=True)
    for name, text in files(p).items():
        (directory / name).write_text(text)
    return directory


def write_shim(p: Plan, directory: Path) -> Path:
    """The header and its unit of external wrappers (c_printer.abi_unit) in `directory`; returns the unit."""
    write(p, directory)
    path = directory / f"{p.names.prefix}_abi.c"
    path.write_text(abi_unit(p))
    return path


def run(command: list[str], **kwargs) -> subprocess.CompletedProcess:
    done = subprocess.run(command, capture_output=True, text=True, timeout=120, **kwargs)
    assert done.returncode == 0, f"{' '.join(command)} failed ({done.returncode}):\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done


class Library:
    """The generated functions of one plan, callable from Python through ctypes."""

    def __init__(self, p: Plan, path: Path) -> None:
        self.plan = p
        self.dll = ctypes.CDLL(str(path))
        real = ctypes.c_double if p.fmt.c_type == "double" else ctypes.c_float
        self.real = real
        n = len(p.coordinates)
        for test in p.tests:
            f = getattr(self.dll, f"abi_{p.names.prefix}_in_{test.name}")
            f.argtypes, f.restype = [real] * n, ctypes.c_bool
        self.state_type = type(
            "State", (ctypes.Structure,), {"_fields_": [("pending", ctypes.c_bool), ("wait", ctypes.c_uint32)]}
        )
        step = getattr(self.dll, f"abi_{p.names.prefix}_engine_step")
        step.argtypes, step.restype = [ctypes.POINTER(self.state_type)] + [real] * n, ctypes.c_bool
        init = getattr(self.dll, f"abi_{p.names.prefix}_engine_init")
        init.argtypes, init.restype = [ctypes.POINTER(self.state_type)], None
        if hasattr(self.dll, f"abi_{p.names.prefix}_next_request_tick"):
            schedule = getattr(self.dll, f"abi_{p.names.prefix}_next_request_tick")
            schedule.argtypes, schedule.restype = [ctypes.c_uint32], ctypes.c_uint32

    def test(self, name: str, point: tuple[float, ...]) -> bool:
        return bool(getattr(self.dll, f"abi_{self.plan.names.prefix}_in_{name}")(*point))

    def next_request_tick(self, reset_tick: int) -> int:
        return int(getattr(self.dll, f"abi_{self.plan.names.prefix}_next_request_tick")(reset_tick))

    def requests(self, samples: list[tuple[float, ...]]) -> list[int]:
        """The sample indices at which the C engine requests a regeneration."""
        state = self.state_type()
        getattr(self.dll, f"abi_{self.plan.names.prefix}_engine_init")(ctypes.byref(state))
        step = getattr(self.dll, f"abi_{self.plan.names.prefix}_engine_step")
        return [k for k, x in enumerate(samples) if step(ctypes.byref(state), *x)]


@pytest.fixture(scope="session")
def compile_library(gcc, tmp_path_factory) -> Callable[..., Library]:
    cache: dict[tuple, Library] = {}

    def get(p: Plan, flags: tuple[str, ...] = ("-O2",)) -> Library:
        key = (p.spec_name, p.fmt.c_type, p.input_bound, flags)
        if key not in cache:
            source = write_shim(p, tmp_path_factory.mktemp(p.names.prefix))
            library = source.parent / f"lib{p.names.prefix}.so"
            run([gcc, *STRICT, *flags, "-shared", "-fPIC", str(source), "-o", str(library)])
            cache[key] = Library(p, library)
        return cache[key]

    return get


@pytest.fixture(scope="session")
def exact_holds(exact) -> Callable[[sympy.Expr, tuple[sympy.Symbol, ...], tuple[Fraction, ...]], bool]:
    def holds(expr: sympy.Expr, symbols: tuple[sympy.Symbol, ...], point: tuple[Fraction, ...]) -> bool:
        value = expr.subs({s: sympy.Rational(x.numerator, x.denominator) for s, x in zip(symbols, point)})
        return exact.sign(sympy.expand(value)) >= 0

    return holds
