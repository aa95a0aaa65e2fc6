"""Hygiene: a coordinate's name can never become one of the tool's own solver names.

The property on fixed cases (tests/oracle/test_hygiene.py draws random specs, and fails when
the source declares an internal name it does not list): a spec whose coordinates are named
like internal symbols (or like SMT-LIB's reserved words and Core operators) gets exactly the
verdicts, quantities and witness values of the same spec with neutral names. The issue's own example is among the cases: coordinates
[x, u_x] with the unsound claim x >= 5.55 was PROVED while u_x was the displacement of x.
"""

from __future__ import annotations

import dataclasses
import re

import pytest
import sympy

from cips_verify.foundation.names import COORDINATE_PREFIX, SMT_WORDS, Coordinate, smt_name
from cips_verify.foundation.errors import SolverError
from cips_verify.obligations import Verdict

# Internal names (or patterns: {..} is filled from a coordinate or a counter) the package
# declares; tests/oracle/test_hygiene.py fails when the source declares one not listed there.
DECLARED = {
    "r",  # model.model.R: the symbolic erosion radius
    "s",
    "h",  # spec.types: time since the reset, elapsed time (refused as coordinates)
    "lam",  # simulate.scenarios: a line search parameter
    "x_sign",  # simulate.arith: sign tests
    "u",  # horizon.py (distance), sos.volume (casadi)
    "p",  # sos.volume (casadi)
    "nu0:{n}",  # horizon.py: multipliers of a polyhedral distance (sympy Dummies, never sent to a solver)
    "u0:{n}",
    "y0:{n}",
    "w0:{n}",
    "x0:{n}",  # sos: scaled variables over exponent tuples
    "sqrt!{n}",  # backends.z3_translate: roots introduced for sqrt
    "t",  # obligations.horizons: time
    "delta",  # obligations.queries: the blind time
    "u_{coordinate}",  # obligations.queries: the displacement of a coordinate
    "a b",
    "s1 s2",  # obligations.drift: interval ends
}


def _candidates() -> list[tuple[str, str]]:
    """Coordinate pairs that would collide with internal or SMT-LIB names."""
    pairs = [("x", "u_x"), ("gap", "u_gap"), ("u_y", "y")]
    for text in sorted(DECLARED):
        for name in text.split():
            name = name.replace("{n}", "1").replace(":", "")
            if name in {"s", "h"} or "!" in name or "{" in name:
                continue  # s and h are words of the expression language; '!' is no identifier
            pairs.append((name, "y" if name != "y" else "z"))
    pairs += [(w, "y") for w in sorted(SMT_WORDS) if re.fullmatch(r"[a-z][a-z_]*", w)]
    return pairs


SPEC = """\
cips: 1
name: hygiene
space:
  coordinates: ["{a}", "{b}"]  # quoted: YAML would read true/false as booleans
  norm: {norm}
admissible:
  - "{a} >= 3"
  - "{b} >= 0"
drift:
  lipschitz: 8.5
timing:
  sample_period: 0.3
  latency: 0.1
regeneration:
  reset: {{"{a}": 20, "{b}": 20}}
window: 100
claims:
  robust_region: ["{a} >= {threshold}", "{b} >= 3.4"]
"""


def _fingerprint(report, names: tuple[str, str]) -> tuple:
    """Verdicts, quantities and witness values with the coordinates renamed by position."""
    neutral = {c: sympy.Symbol(f"X{i}", real=True) for i, c in enumerate(report.model.symbols)}
    keys = {smt_name(c): f"X{i}" for i, c in enumerate(report.model.symbols)}
    keys |= {f"u_{n}": f"U{i}" for i, n in enumerate(names)}

    def plain(value):
        if dataclasses.is_dataclass(value):
            return tuple(plain(getattr(value, f.name)) for f in dataclasses.fields(value))
        if isinstance(value, tuple):
            return tuple(plain(v) for v in value)
        if isinstance(value, sympy.Basic):
            return sympy.srepr(value.xreplace(neutral))
        return value

    return (
        tuple((r.id, r.verdict) for r in report.results),
        plain(report.quantities),
        tuple((r.id, tuple((keys.get(k, k), v) for k, v in r.witness)) for r in report.results),
    )


@pytest.mark.slow
@pytest.mark.parametrize("threshold", ["5.55", "6.4"])
@pytest.mark.parametrize("norm", ["euclidean", "max"])
def test_names_like_internal_symbols_change_nothing(run_check, threshold, norm):
    def run(a: str, b: str):
        return run_check(SPEC.format(a=a, b=b, norm=norm, threshold=threshold), source="hygiene.yaml")

    reference = _fingerprint(run("p_one", "p_two"), ("p_one", "p_two"))
    expected = Verdict.REFUTED if threshold == "5.55" else Verdict.PROVED
    assert dict(reference[0])["claims.robust_region"] is expected
    for a, b in _candidates():
        assert _fingerprint(run(a, b), (a, b)) == reference, (a, b)


def test_coordinates_and_internal_symbols_are_distinct_at_every_level():
    coordinate, internal = Coordinate("u_x"), sympy.Symbol("u_x", real=True)
    assert coordinate != internal and hash(coordinate) != hash(internal)
    assert (coordinate - internal).free_symbols == {coordinate, internal}
    assert smt_name(coordinate) == COORDINATE_PREFIX + "u_x" != smt_name(internal)
    for word in ("and", "let", "true", "ite"):
        assert smt_name(Coordinate(word)) == COORDINATE_PREFIX + word
        with pytest.raises(SolverError):
            smt_name(sympy.Symbol(word))  # an internal name may never be an SMT-LIB word
    with pytest.raises(SolverError):
        smt_name(sympy.Symbol(COORDINATE_PREFIX + "x"))  # nor look like a coordinate
    with pytest.raises(SolverError):
        smt_name(sympy.Dummy("z"))  # nor be a Dummy, whose name is not unique
