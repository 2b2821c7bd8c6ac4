"""Tests of the shared look of the figures (aepromp.plots.style)."""

from __future__ import annotations

from aepromp.names import generator_label
from aepromp.plots.style import GROUND_TRUTH_COLOR, generator_palette

GENERATED = [("joint", "joint"), ("linear", "linear"), ("lstm3lr", "linear")]


def test_generator_palette() -> None:
    """Real motion in the ground-truth colour, the generators distinct colours in display
    order, whether or not real motion is among them."""
    palette = generator_palette([("real", "real"), *reversed(GENERATED)])
    assert palette[generator_label("real", "real")] == GROUND_TRUTH_COLOR
    colours = [palette[generator_label(*g)] for g in GENERATED]
    assert len(set(colours)) == len(GENERATED) and GROUND_TRUTH_COLOR not in colours
    assert generator_palette(GENERATED) == palette
    assert list(palette)[: len(GENERATED)] == [generator_label(*g) for g in GENERATED]
