"""Medians of repeated wall times (:mod:`aepromp.stopwatch`)."""

from __future__ import annotations

import time

import pytest

from aepromp import stopwatch
from aepromp.stopwatch import interleaved_medians, median_seconds, time_calls


def test_the_timing_harness_gives_medians() -> None:
    assert median_seconds(lambda: time.sleep(0.002), warmup=1, repeats=5) >= 0.0019
    with pytest.raises(ValueError, match="repeats >= 1"):
        median_seconds(lambda: None, warmup=0, repeats=0)


class LoadedClock:
    """A fake ``perf_counter``: a call's cost is its own times the machine's load, which
    steps from 1 to 4 after ``switch`` calls (another job starting beside ours)."""

    def __init__(self, switch: int) -> None:
        self.now, self.calls, self.switch = 0.0, 0, switch

    def __call__(self) -> float:
        return self.now

    def call(self, cost: float) -> None:
        self.now += cost * (1 if self.calls < self.switch else 4)
        self.calls += 1


def test_calls_timed_side_by_side_keep_their_ratio_when_the_load_steps(monkeypatch) -> None:
    clock = LoadedClock(switch=20)
    monkeypatch.setattr(stopwatch.time, "perf_counter", clock)
    calls = {"fast": lambda: clock.call(1.0), "slow": lambda: clock.call(2.0)}
    medians = interleaved_medians(calls, warmup=0, repeats=21)
    assert medians["slow"] / medians["fast"] == pytest.approx(2.0)
    # one block per call, the old way: the load steps between the blocks, the ratio is off
    clock.now, clock.calls = 0.0, 0
    blocks = {key: median_seconds(call, warmup=0, repeats=21) for key, call in calls.items()}
    assert blocks["slow"] / blocks["fast"] == pytest.approx(8.0)


def test_a_round_calls_every_one_once_in_rotated_order() -> None:
    order: list[str] = []
    calls = {key: (lambda key=key: order.append(key)) for key in "abc"}
    interleaved_medians(calls, warmup=1, repeats=2)
    assert order == ["a", "b", "c", "b", "c", "a", "c", "a", "b"]


def test_batched_calls_are_reported_per_item() -> None:
    sizes: list[int] = []
    rows = time_calls({"x": sizes.append}, 8, warmup=10, repeats=30)["x"]
    assert [(row["mode"], row["repeats"], row["n_trajectories"]) for row in rows] == [
        ("single", 30, 1), ("batched", 3, 8)]  # fmt: skip
    assert sizes == [1] * 40 + [8] * 4  # a tenth of the warm-up and of the repeats
