"""Medians of repeated wall times (:mod:`aepromp.stopwatch`)."""

from __future__ import annotations

import time

import pytest

from aepromp.stopwatch import median_seconds


def test_the_timing_harness_gives_medians() -> None:
    assert median_seconds(lambda: time.sleep(0.002), warmup=1, repeats=5) >= 0.0019
    with pytest.raises(ValueError, match="repeats >= 1"):
        median_seconds(lambda: None, warmup=0, repeats=0)
