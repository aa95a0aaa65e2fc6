"""The kernel's reader and check's read the same YAML the same way, or both refuse it.

A certificate is held against the kernel's reading of the spec; if the kernel read a text that
check refuses (a duplicate key whose last value the kernel kept, an alias, a merge key, a tag, a
second BOM that turns the first key into another one), a forger could certify claims about a
meaning check never gave it. The property: for generated spec texts with duplicate keys,
anchors and aliases, merge keys, tags (standard, non-specific, custom, Python), quoted and
dated scalars, nulls, unknown keys, BOMs, CRLF line endings, a second document, flow and block
style, either both readers refuse it, or both read the same name, coordinates, norm,
constraints, drift bound, sample period, latency, reset and claimed trigger.

Truth by hand: check's rules are in cips_verify/spec/yaml_nodes.py and spec/schema (keys
allowed per mapping, required keys, version 1); the kernel's in cips_kernel/reader.py. Each
generated feature is one of those rules; the property needs no expected value per text, only
that the two readers agree.
"""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cips_kernel.poly import Unsupported
from cips_kernel.reader import Refused, read
from cips_verify.foundation.errors import SpecError
from cips_verify.spec.loader import load_spec_text

from .conftest import ROOT

NUMBERS = st.sampled_from(["8.5", "1", "0.3", "0.1", "20", "3.01", "17/5", "2.5e-1", "+4", "-1", ".5"])
TAGS = st.sampled_from(
    ["", "", "", "!!str ", "!!float ", "!!int ", "! ", "!!timestamp ", "!!null ", "!x ", "!!python/float ", "!!seq "]
)
QUOTES = st.sampled_from(["plain", "plain", "single", "double"])


@st.composite
def scalar(draw, value: str | None = None) -> str:
    text = draw(NUMBERS) if value is None else value
    quote = draw(QUOTES)
    text = {"plain": text, "single": f"'{text}'", "double": f'"{text}"'}[quote]
    return draw(TAGS) + text


@st.composite
def spec_text(draw) -> str:
    """A v2v-like spec, rendered with the features the readers must agree on."""
    features = draw(
        st.sets(
            st.sampled_from(
                [
                    "duplicate",
                    "anchor",
                    "alias",
                    "merge",
                    "date",
                    "null",
                    "unknown",
                    "flow",
                    "document",
                    "key_tag",
                    "version",
                    "missing",
                    "two",
                ]
            )
        )
    )
    timing = {"sample_period": draw(scalar()), "latency": draw(scalar())}
    if "date" in features:
        timing["latency"] = "2001-01-01"
    if "null" in features:
        timing["sample_period"] = draw(st.sampled_from(["~", "null", ""]))
    if "anchor" in features:
        timing["latency"] = "&a " + timing["latency"]
    lines = [
        "cips: " + ("2" if "version" in features else "1"),
        "name: v2v",
        "space:",
        "  coordinates: [gap]",
        "  norm: " + draw(st.sampled_from(["euclidean", "max", "' max '"])),
        "admissible:",
        "  - gap >= 3",
    ]
    if "two" in features:
        lines.append("  - {constraint: gap <= 40, drift: {lipschitz: 2}}")
    drift = draw(scalar())
    lines += ["drift:", f"  lipschitz: {drift}"]
    if "duplicate" in features:
        lines += ["drift:", f"  lipschitz: {draw(scalar())}"]
    key = "!!str timing" if "key_tag" in features else "timing"
    entries = [f"{k}: {v}" for k, v in timing.items()]
    if "merge" in features:
        entries.insert(0, "<<: {takes_effect: next_sample}")
    if "unknown" in features:
        entries.append("latencyy: 0.2")
    if "flow" in features:
        lines.append(f"{key}: {{{', '.join(entries)}}}")
    else:
        lines += [f"{key}:"] + [f"  {e}" for e in entries]
    reset = "*a" if "alias" in features and "anchor" in features else draw(scalar("20"))
    lines += ["regeneration:", f"  reset: {{gap: {reset}}}"]
    if "missing" not in features:
        lines.append("window: 100")
    lines.append(f"claims: {{trigger_time: {draw(scalar('1.9'))}}}")
    if "document" in features:
        lines += ["---", "name: other"]
    text = draw(st.sampled_from(["\n", "\r\n"])).join(lines) + "\n"
    return "\ufeff" * draw(st.integers(0, 2)) + text


def check_meaning(text: str) -> tuple | None:
    try:
        spec = load_spec_text(text)
    except SpecError:
        return None
    trigger = next((c.value for c in spec.claims if c.kind == "trigger_time"), None)
    return (
        spec.name,
        spec.space.coordinates,
        spec.space.norm.kind,
        tuple(e.constraint.text for e in spec.admissible),
        spec.drift.lipschitz if spec.drift else None,
        spec.timing.sample_period,
        spec.timing.latency,
        spec.timing.takes_effect == "next_sample",
        spec.reset.point,
        trigger,
    )


def kernel_meaning(text: str) -> tuple | None:
    try:
        spec = read(text)
    except (Refused, Unsupported, KeyError, TypeError, ValueError):
        return None
    drift = spec.drift[0][0] if spec.drift and len(spec.drift) == 1 and spec.drift[0][1] == 0 else None
    return (
        spec.name,
        spec.coordinates,
        spec.norm,
        tuple(c.text.strip() for c in spec.constraints),
        drift,
        spec.dt,
        spec.latency,
        spec.next_sample,
        spec.reset,
        spec.claimed_trigger,
    )


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(spec_text())
def test_both_readers_refuse_or_read_the_same_values(text):
    assert kernel_meaning(text) == check_meaning(text), text


@pytest.mark.parametrize(
    "text, why",
    [
        ("drift: {lipschitz: 8.5}\ndrift: {lipschitz: 1}\n", "duplicate key 'drift'"),
        ("a: &x 1\n", "anchor '&x'"),
        ("a: {<<: {b: 1}}\n", "not a name"),
        ("a: !!python/object/apply:os.system ['true']\n", "tag"),
        ("a: 1\n---\na: 2\n", "second YAML document"),
        ("\ufeff\ufeffa: 1\n", "key"),
    ],
)
def test_what_check_refuses_at_the_yaml_level_the_kernel_refuses_and_says_where(text, why):
    """Each text breaks one of check's YAML rules (yaml_nodes.py, and the top level's keys):
    check refuses it, and the kernel's refusal is one line naming the same rule."""
    with pytest.raises(SpecError):
        load_spec_text(text)
    with pytest.raises(Refused) as refused:
        read(text)
    assert why in str(refused.value) and "\n" not in str(refused.value)


def test_a_bom_and_crlf_change_nothing_the_kernel_reads():
    """One BOM (the YAML scanner skips it) and CRLF line endings: the same spec to both readers,
    with latency 1/10 and drift 17/2 exactly (v2v_platoon's values)."""
    text = (
        "\ufeff"
        + "\r\n".join(
            [
                "cips: 1",
                "name: v2v",
                "space: {coordinates: [gap]}",
                "admissible: [gap >= 3]",
                "drift: {lipschitz: 8.5}",
                "timing: {sample_period: 0.3, latency: 0.1}",
                "regeneration: {reset: {gap: 20}}",
                "window: 100",
            ]
        )
        + "\r\n"
    )
    meaning = kernel_meaning(text)
    assert meaning == check_meaning(text) and meaning[4] == Fraction(17, 2) and meaning[6] == Fraction(1, 10)


NOISY = (ROOT / "specs" / "v2v_platoon_brownian.yaml").read_text()


@pytest.mark.parametrize(
    "text, why",
    [
        (NOISY.replace("risk: 1e-6", ""), "no 'risk'"),
        ((ROOT / "specs" / "v2v_platoon.yaml").read_text() + "risk: 0.01\n", "'risk' without a brownian source"),
        (NOISY.replace("combine: sum", "combine: max"), "not the one noise"),
        (NOISY.replace("risk: 1e-6", "risk: 1"), "0 < risk < 1"),
    ],
)
def test_what_check_refuses_of_noise_the_kernel_refuses(text, why):
    """check's rules for a brownian source (one, in a sum, with a risk in (0, 1)) are the kernel's."""
    with pytest.raises(SpecError):
        load_spec_text(text)
    with pytest.raises(Refused) as refused:
        read(text)
    assert why in str(refused.value)


def test_a_noisy_spec_is_read_with_its_deterministic_part_and_its_noise():
    """specs/v2v_platoon_brownian.yaml: lipschitz 8.5 plus brownian 0.3 at risk 1e-6."""
    spec = read(NOISY)
    assert spec.drift == ((Fraction(17, 2), Fraction(0)),) and spec.noise == Fraction(3, 10)
    assert spec.risk == Fraction(1, 10**6) == load_spec_text(NOISY).risk
