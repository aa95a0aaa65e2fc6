"""Shared fixtures for the tests of the `check` pipeline.

- hypothesis profiles: "ci" (derandomised, no deadline, a modest number of examples), loaded
  when the environment variable CI is set, else "dev";
- `backend`: one z3 backend (a forked worker) for the whole session, closed at the end;
- `spec_text(**overrides)`: the YAML text of a small 1-D spec, with any section replaced;
- `run_check(text)`: load a spec from text and run `check` with the session backend;
- `exact`: exact sign and comparisons of real algebraic numbers (rationals, radicals, sympy
  root objects), decided by minimal polynomials and rational isolating intervals, so that no
  assertion about a bound or a bracket rests on a float;
- the heap is frozen as the session ends (`pytest_unconfigure`), so that exiting does not walk it.
"""

from __future__ import annotations

import copy
import gc
import json
import os
import sys

# Bytecode is cached even where PYTHONDONTWRITEBYTECODE is set (this machine sets it): without
# a cache every xdist worker and every `cips-verify` subprocess a test starts compiles the package
# and pytest rewrites every test module again, 8 s of each worker's collection and about 0.3 s
# of each subprocess. The files go where Python puts them by default (__pycache__, ignored by git).
sys.dont_write_bytecode = False
from collections.abc import Callable, Iterator
from fractions import Fraction
from pathlib import Path

import pytest
import sympy
from hypothesis import HealthCheck, settings

from cips_verify.backends.z3_backend import Z3Backend
from cips_verify.pipeline import Report, check
from cips_verify.spec import load_spec_text

settings.register_profile(
    "ci",
    derandomize=True,
    deadline=None,
    max_examples=20,
    database=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("dev", deadline=None, max_examples=15, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("ci" if os.environ.get("CI") else "dev")

# CIPS_PERTURB_SDP=1e-12: every SDP answer moved by that much (relative), in this process, the
# workers and the child processes, as another CPU moves it (tests/perturb/sdp_noise.py)
sys.path.insert(0, str(Path(__file__).resolve().parent / "perturb"))
import sdp_noise  # noqa: E402

sdp_noise.install_from_environment()

ROOT = Path(__file__).resolve().parent.parent
SPECS = ROOT / "specs"


@pytest.hookimpl(trylast=True)
def pytest_unconfigure(config: pytest.Config) -> None:
    """Freeze the heap as the session ends: the collections the interpreter runs as it exits
    would walk every object the session made (sympy's caches, the specs, the reports), about a
    second of each test process's exit and of the suite's wall time."""
    gc.freeze()


# -- exact arithmetic on real algebraic numbers ---------------------------------------------------


def _sym(value: object) -> sympy.Expr:
    if isinstance(value, Fraction):
        return sympy.Rational(value.numerator, value.denominator)
    return sympy.sympify(value)


class Exact:
    """Exact sign of a real algebraic number, and comparisons built on it.

    A rational is compared directly. Otherwise the number's minimal polynomial over Q is
    computed exactly and its real roots are isolated in disjoint rational intervals, refined
    until the one interval holding the number (picked by a value with 30 more digits than the
    interval width) excludes 0; its end points then give the sign. 0 is not a root of an
    irreducible polynomial of degree > 1, so the refinement ends.
    """

    X = sympy.Symbol("x_exact")

    @classmethod
    def sign(cls, value: object) -> int:
        if isinstance(value, Fraction):
            value = sympy.Rational(value.numerator, value.denominator)
        v = sympy.sympify(value)
        if v.is_Rational:
            return int(v.p > 0) - int(v.p < 0)
        poly = sympy.minimal_polynomial(v, cls.X, polys=True)
        if poly.degree() == 1:
            root = sympy.Rational(-poly.nth(0), poly.nth(1))
            return int(root.p > 0) - int(root.p < 0)
        for digits in (30, 60, 120, 240, 480):
            eps = sympy.Rational(1, 10**digits)
            approx = sympy.N(v, digits + 30)
            assert abs(sympy.im(approx)) <= eps, f"{value} is not real"
            approx = sympy.re(approx)
            holding = [(lo, hi) for (lo, hi), _ in poly.intervals(eps=eps) if lo - eps <= approx <= hi + eps]
            if len(holding) == 1 and not holding[0][0] <= 0 <= holding[0][1]:
                return 1 if holding[0][0] > 0 else -1
        raise AssertionError(f"no isolating interval holds {value}")

    @classmethod
    def eq(cls, a: object, b: object) -> bool:
        return cls.sign(_sym(a) - _sym(b)) == 0

    @classmethod
    def le(cls, a: object, b: object) -> bool:
        return cls.sign(_sym(b) - _sym(a)) >= 0

    @classmethod
    def lt(cls, a: object, b: object) -> bool:
        return cls.sign(_sym(b) - _sym(a)) > 0


@pytest.fixture(scope="session")
def exact() -> type[Exact]:
    return Exact


# -- the solver -----------------------------------------------------------------------------------


@pytest.fixture(scope="session")
def backend() -> Iterator[Z3Backend]:
    z3 = Z3Backend()
    yield z3
    z3.close()


# -- specs as text ---------------------------------------------------------------------------------


def _scalar(value: object) -> str:
    if isinstance(value, bool):
        raise TypeError("no booleans in specs")
    if isinstance(value, float):
        raise TypeError(f"write {value!r} as a str or Fraction: floats are not exact")
    if isinstance(value, Fraction):
        return str(value.numerator) if value.denominator == 1 else f"{value.numerator}/{value.denominator}"
    if isinstance(value, sympy.Rational):
        return str(value.p) if value.q == 1 else f"{value.p}/{value.q}"
    if isinstance(value, int):
        return str(value)
    return json.dumps(str(value))  # a double-quoted YAML scalar


def _yaml(value: object, indent: int = 0) -> list[str]:
    pad = " " * indent
    lines: list[str] = []
    if isinstance(value, dict):
        for key, item in value.items():
            if isinstance(item, (dict, list)) and item:
                lines.append(f"{pad}{key}:")
                lines.extend(_yaml(item, indent + 2))
            elif isinstance(item, (dict, list)):
                lines.append(f"{pad}{key}: {'{}' if isinstance(item, dict) else '[]'}")
            else:
                lines.append(f"{pad}{key}: {_scalar(item)}")
    elif isinstance(value, list):
        for item in value:
            if isinstance(item, dict):
                inner = _yaml(item, indent + 2)
                lines.append(f"{pad}- {inner[0].lstrip()}")
                lines.extend(inner[1:])
            elif isinstance(item, list):
                lines.append(f"{pad}- [{', '.join(_scalar(v) for v in item)}]")
            else:
                lines.append(f"{pad}- {_scalar(item)}")
    else:
        lines.append(f"{pad}{_scalar(value)}")
    return lines


DEFAULT_SPEC: dict[str, object] = {
    "cips": 1,
    "name": "test-spec",
    "summary": "a spec built by the tests",
    "space": {"coordinates": ["gap"], "norm": "euclidean"},
    "admissible": ["gap >= 3"],
    "drift": {"lipschitz": Fraction(17, 2)},
    "timing": {"sample_period": Fraction(3, 10), "latency": Fraction(1, 10)},
    "regeneration": {"reset": {"gap": 20}},
    "window": 100,
}

# keyword -> (section, key) for the common one-value overrides
_SHORTCUTS = {
    "coordinates": ("space", "coordinates"),
    "norm": ("space", "norm"),
    "units": ("space", "units"),
    "domain": ("space", "domain"),
    "sample_period": ("timing", "sample_period"),
    "latency": ("timing", "latency"),
    "takes_effect": ("timing", "takes_effect"),
    "reset": ("regeneration", "reset"),
}


def build_spec_text(**overrides: object) -> str:
    """YAML text of the default 1-D V2V-like spec with overrides.

    Top-level keys (`admissible`, `drift`, `trajectory`, `claims`, `window`, `name`, ...)
    replace the section; `coordinates`, `norm`, `units`, `domain`, `sample_period`,
    `latency`, `takes_effect` and `reset` replace one key of their section. A value of None
    removes the key. `lipschitz=x` is short for `drift={"lipschitz": x}`.
    """
    spec = copy.deepcopy(DEFAULT_SPEC)
    if "lipschitz" in overrides:
        overrides["drift"] = {"lipschitz": overrides.pop("lipschitz")}
    for key, value in overrides.items():
        if key in _SHORTCUTS:
            section, inner = _SHORTCUTS[key]
            target = dict(spec[section])  # type: ignore[arg-type]
            if value is None:
                target.pop(inner, None)
            else:
                target[inner] = value
            spec[section] = target
        elif value is None:
            spec.pop(key, None)
        else:
            spec[key] = value
    return "\n".join(_yaml(spec)) + "\n"


def quartic_text(x: str) -> str:
    """tests/corpus/nonconvex_quartic.yaml (A = [-2, -1] u [1, 2] as one quartic, L = 0.1,
    dt = L_reg = 0.1) with the reset moved to x."""
    text = (ROOT / "tests" / "corpus" / "nonconvex_quartic.yaml").read_text(encoding="utf-8")
    assert "reset: {x: 1.5}" in text
    return text.replace("reset: {x: 1.5}", f"reset: {{x: {x}}}")


@pytest.fixture(scope="session")
def spec_text() -> Callable[..., str]:
    return build_spec_text


@pytest.fixture(scope="session")
def run_check(backend: Z3Backend) -> Callable[..., Report]:
    def run(text: str, timeout_s: float = 10.0, source: str = "<test>") -> Report:
        return check(load_spec_text(text, source), backend, timeout_s)

    return run


@pytest.fixture(scope="session")
def specs_dir() -> Path:
    return SPECS
