"""The predictors of movement prediction (:mod:`aepromp.prediction.predictors`)."""

from __future__ import annotations

import numpy as np
import pytest

from aepromp.prediction.predictors import (
    check_prediction_baselines,
    constant_velocity,
    zero_velocity,
)


def test_velocity_baselines_on_a_straight_line() -> None:
    velocity = np.array([0.1, -0.2, 0.05])
    line = np.arange(12)[None, :, None] * velocity + np.array([1.0, 2.0, 3.0])
    k = 5
    straight = constant_velocity(12)(line[:, :k])
    np.testing.assert_allclose(straight, line[:, k:], atol=1e-12)  # exact up to rounding
    still = zero_velocity(12)(line[:, :k])
    lag = np.arange(1, 12 - k + 1)[None, :, None] * velocity  # i steps behind: i * velocity
    np.testing.assert_allclose(line[:, k:] - still, lag)
    np.testing.assert_array_equal(constant_velocity(12)(line[:, :1]),
                                  zero_velocity(12)(line[:, :1]))  # fmt: skip


def test_only_the_unconditioned_learned_baselines_predict() -> None:
    check_prediction_baselines({"lstm3lr": None, "gru": None})
    check_prediction_baselines({})
    with pytest.raises(ValueError, match=r"\['lstm3lr_action'\] are not prediction baselines"):
        check_prediction_baselines({"lstm3lr": None, "lstm3lr_action": None})
