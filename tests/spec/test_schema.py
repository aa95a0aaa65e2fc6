"""The schema: the full example loads exactly; every wrong shape is refused with place and fix."""

from __future__ import annotations

import os
from fractions import Fraction
from pathlib import Path

import pytest
import sympy

from cips_verify.foundation.errors import Location, SpecError
from cips_verify.foundation.names import Coordinate
from cips_verify.spec.schema import MAX_COORDINATES
from cips_verify.spec import (
    FORMAT_VERSION,
    H,
    S,
    Claim,
    NormSpec,
    Spec,
    load_spec,
    load_spec_text,
)

FULL = """\
cips: 1                          # required, format version
name: v2v-platoon
summary: free text
space:
  coordinates: [gap]
  units: {gap: m}
  norm: euclidean
  domain: [gap >= 0]
admissible:
  - gap >= 3
drift: {lipschitz: 8.5}
timing:
  sample_period: 0.3
  latency: 0.1
  takes_effect: on_completion
regeneration:
  reset: {gap: 20}
trajectory: {gap: "20 - 8.5*s"}
window: 100
claims:
  robust_region: [gap >= 5.55]
  trigger_time: 1.9
"""

MINIMAL = """\
cips: 1
name: v2v
space: {coordinates: [gap]}
admissible: [gap >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration: {reset: {gap: 20}}
window: 100
"""

UAV = """\
cips: 1
name: uav-slam
space: {coordinates: [e], units: {e: m}, domain: [e >= 0]}
admissible: [e <= 1.5]
drift: {modulus: "max(0.55*h, 0.95*sqrt(h))"}
timing: {sample_period: 0.1, latency: 0.35}
regeneration: {reset: {e: 0}}
trajectory: {e: "max(0.55*s, 0.95*sqrt(s))"}
window: 100
"""

TWO = """\
cips: 1
name: two_sources
space:
  coordinates: [c1, c2]
  norm: {weighted: [[2, 0.5], [0.5, 1]]}
admissible:
  - constraint: c1 >= 0
    drift: {lipschitz: 0.5}
  - constraint: c2 <= 5
    drift:
      combine: orthogonal
      sources: [{lipschitz: 3}, {modulus: 2*sqrt(h)}]
timing: {sample_period: 1/30, latency: 0, takes_effect: next_sample}
regeneration:
  reset: [c1 >= 1, c2 <= 2]
window: 1e3
"""

GAP = Coordinate("gap")  # a coordinate is never a plain Symbol (cips_verify.foundation.names)


def refused(text: str) -> SpecError:
    with pytest.raises(SpecError) as info:
        load_spec_text(text, "f.yaml")
    return info.value


def at(line: int, column: int) -> Location:
    return Location("f.yaml", line, column)


# -- what loads ----------------------------------------------------------------------------------


def test_the_full_example_loads_into_the_expected_spec() -> None:
    spec = load_spec_text(FULL, "specs/v2v.yaml")
    assert isinstance(spec, Spec)
    assert (spec.version, spec.name, spec.summary, spec.source) == (
        FORMAT_VERSION,
        "v2v-platoon",
        "free text",
        "specs/v2v.yaml",
    )
    assert spec.space.coordinates == ("gap",)
    assert spec.space.symbols == (GAP,) and spec.space.symbols[0].is_real
    assert spec.space.units == (("gap", "m"),)
    assert spec.space.norm == NormSpec("euclidean")
    assert [(c.expr, c.relation) for c in spec.space.domain] == [(GAP, ">=")]
    (entry,) = spec.admissible
    assert entry.drift is None
    assert (entry.constraint.text, entry.constraint.expr, entry.constraint.relation) == (
        "gap >= 3",
        GAP - 3,
        ">=",
    )
    assert entry.constraint.location == Location("specs/v2v.yaml", 10, 5)
    assert spec.drift is not None
    assert spec.drift.lipschitz == Fraction(17, 2)
    assert spec.drift.modulus == sympy.Rational(17, 2) * H
    assert spec.drift.text == "lipschitz 8.5"
    assert spec.timing.sample_period == Fraction(3, 10)
    assert spec.timing.latency == Fraction(1, 10)
    assert spec.timing.takes_effect == "on_completion"
    assert spec.reset.point == (Fraction(20),) and spec.reset.constraints == ()
    assert spec.trajectory is not None
    assert spec.trajectory.components == (20 - sympy.Rational(17, 2) * S,)
    assert spec.trajectory.texts == ("20 - 8.5*s",)
    assert spec.window == Fraction(100)
    robust, trigger = spec.claims
    assert robust.kind == "robust_region"
    assert [(c.expr, c.relation) for c in robust.constraints] == [(GAP - sympy.Rational(111, 20), ">=")]
    assert trigger == Claim("trigger_time", value=Fraction(19, 10), location=Location("specs/v2v.yaml", 22, 17))
    for number in (spec.timing.sample_period, spec.timing.latency, spec.window, trigger.value):
        assert type(number) is Fraction


def test_locations_cover_every_key_and_list_item() -> None:
    spec = load_spec_text(FULL, "specs/v2v.yaml")
    expected = {
        "cips": (1, 7), "name": (2, 7), "space.coordinates[0]": (5, 17), "admissible[0]": (10, 5),
        "drift": (11, 8), "drift.lipschitz": (11, 20), "timing.sample_period": (13, 18),
        "timing.latency": (14, 12), "timing.takes_effect": (15, 17),
        "regeneration.reset": (17, 10), "regeneration.reset.gap": (17, 16),
        "trajectory": (18, 13), "trajectory.gap": (18, 19), "window": (19, 9),
        "claims.robust_region[0]": (21, 19), "claims.trigger_time": (22, 17),
        "space.units.gap": (6, 16), "space.norm": (7, 9), "space.domain[0]": (8, 12),
    }  # fmt: skip
    for path, (line, column) in expected.items():
        assert spec.location_of(path) == Location("specs/v2v.yaml", line, column), path
    assert spec.location_of("nowhere") is None


def test_uav_with_a_modulus_and_a_sqrt_trajectory() -> None:
    spec = load_spec_text(UAV)
    e = Coordinate("e")
    assert spec.source == "<string>"
    assert spec.drift is not None and spec.drift.lipschitz is None
    assert spec.drift.modulus == sympy.Max(sympy.Rational(11, 20) * H, sympy.Rational(19, 20) * sympy.sqrt(H))
    assert spec.drift.text == "max(0.55*h, 0.95*sqrt(h))"
    assert spec.admissible[0].constraint.expr == sympy.Rational(3, 2) - e
    assert spec.timing.latency == Fraction(7, 20)
    assert spec.trajectory is not None
    assert spec.trajectory.components[0] == sympy.Max(sympy.Rational(11, 20) * S, sympy.Rational(19, 20) * sympy.sqrt(S))


def test_per_entry_drifts_weighted_norm_reset_set_and_constant_expressions() -> None:
    spec = load_spec_text(TWO)
    c1, c2 = spec.space.symbols
    assert spec.drift is None
    first, second = spec.admissible
    assert first.drift is not None and first.drift.lipschitz == Fraction(1, 2)
    assert second.drift is not None and second.drift.lipschitz is None
    assert second.drift.modulus == sympy.sqrt((3 * H) ** 2 + (2 * sympy.sqrt(H)) ** 2)
    assert second.drift.text == "orthogonal(lipschitz 3, 2*sqrt(h))"
    assert spec.space.norm == NormSpec("weighted", ((Fraction(2), Fraction(1, 2)), (Fraction(1, 2), Fraction(1))))
    assert spec.reset.point is None
    assert [(c.expr, c.relation) for c in spec.reset.constraints] == [
        (c1 - 1, ">="),
        (2 - c2, ">="),
    ]
    assert spec.timing == type(spec.timing)(Fraction(1, 30), Fraction(0), "next_sample")
    assert spec.window == 1000
    assert spec.location_of("admissible[1].drift.sources[1]") is not None


@pytest.mark.parametrize(
    ("kind", "modulus"),
    [
        ("sum", sympy.Rational(1) * H + 2 * H),
        ("max", sympy.Max(H, 2 * H)),
        ("orthogonal", sympy.sqrt(H**2 + 4 * H**2)),
    ],
)
def test_combined_drifts(kind: str, modulus: sympy.Expr) -> None:
    text = MINIMAL.replace(
        "drift: {lipschitz: 8.5}",
        f"drift: {{combine: {kind}, sources: [{{lipschitz: 1}}, {{lipschitz: 2}}]}}",
    )
    drift = load_spec_text(text).drift
    assert drift is not None and drift.modulus == modulus and drift.lipschitz is None
    assert drift.text == f"{kind}(lipschitz 1, lipschitz 2)"


def test_optional_parts_default() -> None:
    spec = load_spec_text(MINIMAL)
    assert spec.summary == "" and spec.trajectory is None and spec.claims == ()
    assert spec.space.norm == NormSpec("euclidean") and spec.space.units == () and spec.space.domain == ()
    assert spec.timing.takes_effect == "on_completion"
    empty = load_spec_text(MINIMAL + "claims:\nsummary:\n")
    assert empty.claims == () and empty.summary == ""


def test_numbers_may_be_quoted_or_constant_expressions() -> None:
    spec = load_spec_text(MINIMAL.replace("0.3", '"3/10"').replace("100", "2**6 + 36"))
    assert spec.timing.sample_period == Fraction(3, 10) and spec.window == 100


@pytest.mark.parametrize("norm", ["max", "sum", "euclidean"])
def test_simple_norms(norm: str) -> None:
    text = MINIMAL.replace("{coordinates: [gap]}", f"{{coordinates: [gap], norm: {norm}}}")
    assert load_spec_text(text).space.norm == NormSpec(norm)  # type: ignore[arg-type]


# -- top level -----------------------------------------------------------------------------------


def test_unknown_keys_get_a_suggestion_and_the_allowed_list() -> None:
    error = refused(MINIMAL.replace("latency", "latncy"))
    assert error.message == "unknown key 'latncy' in timing"
    assert error.path == "timing.latncy"
    assert error.location == at(6, 30)
    assert error.hint == "Did you mean 'latency'? Allowed keys: sample_period, latency, takes_effect."
    top = refused(MINIMAL + "windoww: 3\n")
    assert "Did you mean 'window'?" in str(top) and top.location == at(9, 1)
    assert "Allowed keys: cips, name, summary" in str(refused(MINIMAL + "zzz: 1\n"))
    assert "Did you mean 'cips'?" in str(refused(MINIMAL.replace("cips:", "cisp:")))


def test_a_yaml_split_expression_is_explained() -> None:
    error = refused(UAV.replace('"max(0.55*h, 0.95*sqrt(h))"', "max(0.55*h, 0.95*sqrt(h))"))
    assert "quote the expression" in str(error)


@pytest.mark.parametrize(
    ("key", "example"),
    [("name", "name: my-system"), ("space", "space: {coordinates: [gap]}"),
     ("admissible", "admissible: [gap >= 3]"),
     ("timing", "timing: {sample_period: 0.3, latency: 0.1}"),
     ("regeneration", "regeneration: {reset: {gap: 20}}"), ("window", "window: 100"),
     ("cips", "cips: 1")],
)  # fmt: skip
def test_missing_required_keys_are_named_with_an_example(key: str, example: str) -> None:
    text = "\n".join(line for line in MINIMAL.splitlines() if not line.startswith(key + ":"))
    error = refused(text + "\n")
    assert error.message == f"missing required key {key!r}"
    assert error.hint == f"Add e.g. '{example}'."


def test_version() -> None:
    error = refused(MINIMAL.replace("cips: 1", "cips: 2"))
    assert error.message == "this file uses format version 2, but this tool reads version 1"
    assert error.location == at(1, 7) and error.path == "cips"
    newer = refused(MINIMAL.replace("cips: 1", "cips: 3\nnew_key: 1"))
    assert "reads version 1" in newer.message  # the version is the explanation, not the new key
    assert "not a format version" in refused(MINIMAL.replace("cips: 1", "cips: 0.5")).message
    assert "Only numbers" in str(refused(MINIMAL.replace("cips: 1", "cips: one")))
    assert load_spec_text(MINIMAL.replace("cips: 1", "cips: 1.0")).version == 1


@pytest.mark.parametrize("name", ["1abc", "a b", "a" * 65, "é", "-x", "'a.b'", "[a]"])
def test_bad_names(name: str) -> None:
    error = refused(MINIMAL.replace("name: v2v", f"name: {name}"))
    assert error.path == "name"
    assert "valid name" in error.message or "expected a single value" in error.message


def test_top_level_shapes_are_explained() -> None:
    assert (
        "expected a mapping of keys, found a list"
        in refused(MINIMAL.replace("timing: {sample_period: 0.3, latency: 0.1}", "timing: [0.3, 0.1]")).message
    )
    assert "has no value" in refused(MINIMAL.replace("window: 100", "window:")).message
    assert "expected a single value, found a list" in refused(MINIMAL + "summary: [a]\n").message


# -- space ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("coordinates", "fragment", "path"),
    [
        ("[]", "no coordinates", "space.coordinates"),
        ("gap", "expected a list", "space.coordinates"),
        ("[gap, gap]", "listed twice", "space.coordinates[1]"),
        ("[s]", "reserved", "space.coordinates[0]"),
        ("[gap, sqrt]", "reserved", "space.coordinates[1]"),
        ("[1x]", "not a valid coordinate name", "space.coordinates[0]"),
        ("[a-b]", "not a valid coordinate name", "space.coordinates[0]"),
        ("[[a]]", "expected a single value", "space.coordinates[0]"),
        (
            "[" + ", ".join(f"x{i}" for i in range(MAX_COORDINATES + 1)) + "]",
            f"more than the {MAX_COORDINATES}",
            "space.coordinates",
        ),
    ],
)
def test_bad_coordinates(coordinates: str, fragment: str, path: str) -> None:
    error = refused(MINIMAL.replace("{coordinates: [gap]}", f"{{coordinates: {coordinates}}}"))
    assert fragment in error.message and error.path == path


def test_units_must_name_coordinates() -> None:
    error = refused(MINIMAL.replace("{coordinates: [gap]}", "{coordinates: [gap], units: {gp: m}}"))
    assert error.path == "space.units.gp" and "Did you mean 'gap'?" in str(error)


@pytest.mark.parametrize(
    ("norm", "fragment"),
    [
        ("euclidian", "Did you mean 'euclidean'?"),
        ("weighted", "needs its matrix"),
        ("{weighted: [[1, 0]]}", "has 1 rows but the space has 2 coordinates"),
        ("{weighted: [[1, 0], [0]]}", "row 1 has 1 entries"),
        ("{weighted: [[1, 2], [3, 1]]}", "not symmetric: entry [0][1] is 2 but [1][0] is 3"),
        ("{weighted: [[1, x], [0, 1]]}", "Only numbers"),
        ("{weighted: [[sqrt(2), 0], [0, 1]]}", "not a rational number"),
        ("{wieghted: [[1, 0], [0, 1]]}", "Did you mean 'weighted'?"),
        ("{weighted: 1}", "expected a list"),
    ],
)
def test_bad_norms(norm: str, fragment: str) -> None:
    text = MINIMAL.replace("{coordinates: [gap]}", f"{{coordinates: [gap, v], norm: {norm}}}")
    assert fragment in str(refused(text))


def test_symmetry_error_points_at_the_entry() -> None:
    text = MINIMAL.replace("{coordinates: [gap]}", "{coordinates: [gap, v], norm: {weighted: [[1, 2], [3, 1]]}}")
    error = refused(text)
    assert error.path == "space.norm.weighted[1][0]" and error.location == at(3, 59)


def test_domain_constraints_are_closed_and_polynomial() -> None:
    error = refused(MINIMAL.replace("{coordinates: [gap]}", "{coordinates: [gap], domain: [gap > 0]}"))
    assert "the domain of the space must be closed" in error.message
    assert error.path == "space.domain[0]" and error.location == at(3, 38)


# -- admissible and drift ------------------------------------------------------------------------


def test_strict_admissible_constraint_message_matches_the_style_guide() -> None:
    text = MINIMAL.replace("admissible: [gap >= 3]", "admissible:\n  - gap > 3")
    assert str(refused(text)) == (
        "f.yaml:5:5: admissible[0]: 'gap > 3' is a strict inequality; the admissible region must be closed. Write 'gap >= 3'."
    )


def test_errors_inside_a_plain_constraint_point_at_the_character() -> None:
    error = refused(MINIMAL.replace("[gap >= 3]", "[gap >= 3 + gpa]"))
    assert error.location == at(4, 25) and "Did you mean 'gap'?" in str(error)
    quoted = refused(MINIMAL.replace("[gap >= 3]", '["gap >= 3 + gpa"]'))
    assert quoted.location == at(4, 26)
    block = refused(MINIMAL.replace("[gap >= 3]", "\n  - >-\n    gap >= 3 + gpa"))
    assert block.location == at(5, 5)


@pytest.mark.parametrize(
    ("admissible", "fragment"),
    [
        ("[]", "has no constraints"),
        ("gap >= 3", "expected a list"),
        ("[{constraint: gap >= 3, drfit: {lipschitz: 1}}]", "Did you mean 'drift'?"),
        ("[{drift: {lipschitz: 1}}]", "missing required key 'constraint'"),
        ("[[gap >= 3]]", "expected a single value"),
        ("[sqrt(gap) >= 1]", "constraints must be polynomial"),
        ("[s >= 1]", "only allowed in trajectories"),
        ("['gap >= 1/gap']", "division by an expression"),
    ],
)
def test_bad_admissible(admissible: str, fragment: str) -> None:
    assert fragment in str(refused(MINIMAL.replace("[gap >= 3]", admissible)))


@pytest.mark.parametrize(
    ("drift", "fragment", "path"),
    [
        ("{}", "found none of them", "drift"),
        ("{lipschitz: 1, modulus: h}", "found 'lipschitz' and 'modulus'", "drift"),
        ("{lipschitz: 0}", "0 is not a positive Lipschitz constant", "drift.lipschitz"),
        ("{lipschitz: -1/2}", "-1/2 is not a positive Lipschitz constant", "drift.lipschitz"),
        ("{lipschitz: 2 - 2}", "2 - 2 (= 0) is not a positive", "drift.lipschitz"),
        ("{lipschitz: sqrt(2)}", "not a rational number", "drift.lipschitz"),
        ("{lipschitz: gap}", "unknown name 'gap'", "drift.lipschitz"),
        ("{modulus: 8.5}", "does not depend on h", "drift.modulus"),
        ("{modulus: gap*h}", "unknown name 'gap'", "drift.modulus"),
        ("{modulus: 1/h}", "division by an expression", "drift.modulus"),
        ("{lipschitz: 1, sources: []}", "'sources' belongs to a combined drift", "drift.sources"),
        ("{combine: add, sources: [{lipschitz: 1}]}", "unknown way to combine", "drift.combine"),
        ("{combine: sun, sources: [{lipschitz: 1}]}", "Did you mean 'sum'?", "drift.combine"),
        ("{combine: sum}", "needs 'sources'", "drift"),
        ("{combine: sum, sources: []}", "1 to 16 sources, found 0", "drift.sources"),
        (
            "{combine: max, sources: [{lipschitz: 0}]}",
            "not a positive",
            "drift.sources[0].lipschitz",
        ),
        ("{combine: max, sources: [1]}", "expected a mapping", "drift.sources[0]"),
        ("{lipshitz: 8.5}", "Did you mean 'lipschitz'?", "drift.lipshitz"),
        ("8.5", "expected a mapping of keys", "drift"),
    ],
)
def test_bad_drifts(drift: str, fragment: str, path: str) -> None:
    error = refused(MINIMAL.replace("{lipschitz: 8.5}", drift))
    assert fragment in str(error) and error.path == path


def test_the_global_drift_is_required_unless_every_entry_has_one() -> None:
    text = TWO.replace("    drift: {lipschitz: 0.5}\n", "")
    error = refused(text)
    assert "no drift bound for admissible[0] ('c1 >= 0')" in error.message
    assert error.path == "drift" and error.location == at(7, 17)
    with_global = text.replace("window: 1e3", "window: 1e3\ndrift: {lipschitz: 1}")
    spec = load_spec_text(with_global)
    assert spec.drift is not None and spec.admissible[0].drift is None


# -- timing, reset, trajectory, window, claims --------------------------------------------------


@pytest.mark.parametrize(
    ("timing", "message", "path"),
    [
        ("{sample_period: 0, latency: 0.1}", "0 is not a positive duration",
         "timing.sample_period"),
        ("{sample_period: -0.3, latency: 0.1}", "-0.3 is not a positive duration",
         "timing.sample_period"),
        ("{sample_period: 0.3, latency: -0.1}", "-0.1 is a negative latency", "timing.latency"),
        ("{sample_period: 0.3}", "missing required key 'latency' in timing", "timing"),
        ("{sample_period: 0.3, latency: 0.1, takes_effect: later}", "unknown value 'later'",
         "timing.takes_effect"),
        ("{sample_period: 1e16, latency: 0.1}", "the number '1e16' is too large (above 1e15)",
         "timing.sample_period"),
    ],
)  # fmt: skip
def test_bad_timing(timing: str, message: str, path: str) -> None:
    error = refused(MINIMAL.replace("{sample_period: 0.3, latency: 0.1}", timing))
    assert error.message == message and error.path == path


def test_sample_period_message_names_the_value_and_the_fix() -> None:
    error = refused(MINIMAL.replace("sample_period: 0.3", "sample_period: 0"))
    assert str(error) == (
        "f.yaml:6:25: timing.sample_period: 0 is not a positive duration. Write the sampling period in seconds, e.g. 0.3."
    )


def test_takes_effect_suggestion() -> None:
    error = refused(MINIMAL.replace("latency: 0.1}", "latency: 0.1, takes_effect: next-sample}"))
    assert "Did you mean 'next_sample'?" in str(error)


@pytest.mark.parametrize(
    ("reset", "fragment", "path"),
    [
        ("{gp: 20}", "Did you mean 'gap'?", "regeneration.reset.gp"),
        ("{}", "missing required key 'gap'", "regeneration.reset"),
        ("{gap: sqrt(2)}", "not a rational number", "regeneration.reset.gap"),
        ("{gap: gap}", "Only numbers", "regeneration.reset.gap"),
        ("[]", "list of constraints is empty", "regeneration.reset"),
        ("[gap > 20]", "the reset set must be closed", "regeneration.reset[0]"),
        ("20", "a point or a list of constraints", "regeneration.reset"),
    ],
)
def test_bad_resets(reset: str, fragment: str, path: str) -> None:
    error = refused(MINIMAL.replace("{reset: {gap: 20}}", f"{{reset: {reset}}}"))
    assert fragment in str(error) and error.path == path


def test_reset_point_needs_every_coordinate_once() -> None:
    text = TWO.replace("  reset: [c1 >= 1, c2 <= 2]", "  reset: {c1: 1}")
    error = refused(text)
    assert error.message == "missing required key 'c2' in regeneration.reset"
    spec = load_spec_text(text.replace("{c1: 1}", "{c2: 2.5, c1: 1}"))
    assert spec.reset.point == (Fraction(1), Fraction(5, 2))  # coordinate order, not file order
    assert "missing required key 'reset'" in str(refused(MINIMAL.replace("{reset: {gap: 20}}", "{}")))


@pytest.mark.parametrize(
    ("trajectory", "fragment", "path"),
    [
        ("{}", "missing required key 'gap' in trajectory", "trajectory"),
        ("{gap: 20 - gap*s}", "unknown name 'gap'", "trajectory.gap"),
        ("{gap: 20 - h}", "only allowed in drift moduli", "trajectory.gap"),
        ("{gap: 20, v: 1}", "unknown key 'v'", "trajectory.v"),
        ("{gap: 20/s}", "division by an expression", "trajectory.gap"),
        ("[20]", "expected a mapping", "trajectory"),
    ],
)
def test_bad_trajectories(trajectory: str, fragment: str, path: str) -> None:
    error = refused(MINIMAL + f"trajectory: {trajectory}\n")
    assert fragment in str(error) and error.path == path


def test_trajectory_error_column_inside_the_expression() -> None:
    error = refused(MINIMAL + "trajectory: {gap: 20 - 8.5*t}\n")
    assert error.location == at(9, 28) and error.path == "trajectory.gap"


@pytest.mark.parametrize(
    ("window", "fragment"),
    [
        ("0", "0 is not a positive duration"),
        ("-5", "not a positive"),
        ("[1]", "expected a single value"),
        ("2001-12-14", "as a date"),
        ("true", "unknown name 'true'"),
    ],
)
def test_bad_windows(window: str, fragment: str) -> None:
    error = refused(MINIMAL.replace("window: 100", f"window: {window}"))
    assert fragment in str(error) and error.path == "window"


@pytest.mark.parametrize(
    ("claims", "fragment", "path"),
    [
        ("{trigger_time: -1}", "-1 is a negative time", "claims.trigger_time"),
        (
            "{robust_region: [gap > 5.55]}",
            "the robust region must be closed",
            "claims.robust_region[0]",
        ),
        ("{robust_region: []}", "list of constraints is empty", "claims.robust_region"),
        ("{robust_regoin: [gap >= 1]}", "Did you mean 'robust_region'?", "claims.robust_regoin"),
        ("[1.9]", "expected a mapping", "claims"),
    ],
)
def test_bad_claims(claims: str, fragment: str, path: str) -> None:
    error = refused(MINIMAL + f"claims: {claims}\n")
    assert fragment in str(error) and error.path == path


def test_claims_keep_the_file_order() -> None:
    spec = load_spec_text(MINIMAL + "claims: {trigger_time: 0, robust_region: [gap >= 4]}\n")
    assert [claim.kind for claim in spec.claims] == ["trigger_time", "robust_region"]
    assert spec.claims[0].value == 0


# -- files ---------------------------------------------------------------------------------------


def test_load_spec_reads_a_file_and_keeps_the_name_as_given(tmp_path: Path) -> None:
    path = tmp_path / "v2v.yaml"
    path.write_text(FULL, encoding="utf-8")
    assert load_spec(path).source == str(path)
    assert load_spec(str(path)).name == "v2v-platoon"
    relative = os.path.relpath(path)
    spec = load_spec(relative)
    assert spec.source == relative and spec.admissible[0].constraint.location.file == relative


def test_file_errors(tmp_path: Path) -> None:
    with pytest.raises(SpecError, match="no such file"):
        load_spec(tmp_path / "missing.yaml")
    with pytest.raises(SpecError, match="directory"):
        load_spec(tmp_path)
    bad = tmp_path / "bad.yaml"
    bad.write_bytes(b"cips: 1\nname: caf\xe9\n")
    with pytest.raises(SpecError) as info:
        load_spec(bad)
    assert "not valid UTF-8 (byte 0xe9)" in info.value.message
    assert info.value.location == Location(str(bad), 2, 10)
    big = tmp_path / "big.yaml"
    big.write_bytes(b"#" * 1_000_001)
    with pytest.raises(SpecError, match="larger than"):
        load_spec(big)


def test_non_text_input_is_a_spec_error() -> None:
    with pytest.raises(SpecError, match="expected the spec as text"):
        load_spec_text(b"cips: 1")  # type: ignore[arg-type]


def test_windows_line_endings_and_a_byte_order_mark_keep_the_places() -> None:
    for text in (FULL.replace("\n", "\r\n"), "\ufeff" + FULL):
        spec = load_spec_text(text, "f.yaml")
        assert spec.location_of("timing.latency") == at(14, 12)
        error = refused(text.replace("gap >= 3", "gap >= 3 + q"))
        assert error.location == at(10, 16)
