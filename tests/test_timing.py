"""Prediction and generation timing (:mod:`aepromp.timing`, thesis figures 4.8 and 4.18)."""

from __future__ import annotations

import time

import numpy as np

from aepromp.spaces import JointSpace
from aepromp.timing import time_prediction


def test_the_timing_harness_gives_per_trajectory_batches() -> None:
    def slow_predictor(observed: np.ndarray) -> np.ndarray:  # a fixed cost per call
        time.sleep(0.003)
        return np.zeros((len(observed), 6, 4))

    rows = time_prediction(JointSpace(), slow_predictor, np.zeros((20, 10, 4)), 4,
                           warmup=1, repeats=3)  # fmt: skip
    by_mode = {row["mode"]: row for row in rows}
    assert by_mode["single"]["seconds"] >= 0.0029 and by_mode["single"]["n_trajectories"] == 1
    assert by_mode["batched"]["n_trajectories"] == 20
    assert 0 < by_mode["batched"]["seconds"] < by_mode["single"]["seconds"] / 5
