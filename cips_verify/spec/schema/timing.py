"""The durations of a spec: `timing` (sample period, latency, when a reset takes effect) and
the operational `window`.
"""

from __future__ import annotations

import difflib
from fractions import Fraction

from ...foundation.errors import SpecError
from ..types import TakesEffect, TimingSpec
from ..yaml_nodes import YNode, quoted
from .nodes import _check_keys, _Context, _mapping, _optional, _required, _scalar
from .values import _number, _shown

TAKES_EFFECT: tuple[TakesEffect, ...] = ("on_completion", "next_sample")


def _timing(node: YNode, ctx: _Context) -> TimingSpec:
    timing = _mapping(node, "timing", "timing: {sample_period: 0.3, latency: 0.1}")
    _check_keys(
        timing, "timing", ("sample_period", "latency", "takes_effect"),
        {"sample_period": "sample_period: 0.3", "latency": "latency: 0.1"},
    )  # fmt: skip
    period_node = _required(timing, "sample_period", "timing.sample_period", ctx)
    period, text = _number(period_node, "timing.sample_period", "0.3")
    if period <= 0:
        raise SpecError(
            f"{_shown(text, period)} is not a positive duration",
            period_node.location,
            "timing.sample_period",
            "Write the sampling period in seconds, e.g. 0.3.",
        )
    latency_node = _required(timing, "latency", "timing.latency", ctx)
    latency, text = _number(latency_node, "timing.latency", "0.1")
    if latency < 0:
        raise SpecError(
            f"{_shown(text, latency)} is a negative latency",
            latency_node.location,
            "timing.latency",
            "Write the time from a regeneration request to its effect in seconds (0 or more), e.g. 0.1.",
        )
    takes_effect: TakesEffect = "on_completion"
    effect_node = _optional(timing, "takes_effect")
    if effect_node is not None:
        ctx.visit("timing.takes_effect", effect_node)
        text = _scalar(effect_node, "timing.takes_effect", "on_completion").text.strip()
        named = next((t for t in TAKES_EFFECT if t == text), None)  # the value as the TakesEffect it names
        if named is None:
            matches = difflib.get_close_matches(text, TAKES_EFFECT, n=1, cutoff=0.6)
            guess = f"Did you mean {matches[0]!r}? " if matches else ""
            raise SpecError(
                f"unknown value {quoted(text)}",
                effect_node.location,
                "timing.takes_effect",
                f"{guess}Write on_completion (the default) or next_sample.",
            )
        takes_effect = named
    return TimingSpec(period, latency, takes_effect)


def _window(node: YNode, ctx: _Context) -> Fraction:
    ctx.visit("window", node)
    window, text = _number(node, "window", "100")
    if window <= 0:
        raise SpecError(
            f"{_shown(text, window)} is not a positive duration",
            node.location,
            "window",
            "Write the length T of the operational window [0, T] in seconds, e.g. 100.",
        )
    return window
