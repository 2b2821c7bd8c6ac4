"""The learned next-frame baselines (:mod:`aepromp.models.baselines`): LSTM-3LR and the
residual GRU."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from aepromp.models.baselines import BaselineConfig, build_baseline, rollout
from aepromp.prediction.predictors import learned_predictor, zero_velocity


def test_the_rollout_feeds_back_its_own_outputs() -> None:
    def plus_one(frames, state):  # predicts "the input + 1"
        calls = (state or 0) + 1
        return frames + 1.0, calls

    observed = torch.zeros((2, 3, 1))
    observed[:, :, 0] = torch.tensor([-2.0, -1.0, 0.0])
    frames = rollout(plus_one, observed, 4)
    np.testing.assert_array_equal(frames[:, :, 0].numpy(), [[1, 2, 3, 4]] * 2)


def test_the_residual_gru_is_zero_velocity_at_zero_weights() -> None:
    model = build_baseline(BaselineConfig("gru", latent=3, hidden=5, layers=1))
    torch.nn.init.zeros_(model.head.weight)
    torch.nn.init.zeros_(model.head.bias)
    observed = np.random.default_rng(4).normal(size=(2, 4, 3))
    predicted = learned_predictor(model, 10)(observed)
    still = zero_velocity(10)(observed)
    np.testing.assert_allclose(predicted, still, atol=1e-6)
    assert predicted.shape == (2, 6, 3)


def test_the_next_frame_loss_is_the_teacher_forced_mse() -> None:
    # the zero-weight residual GRU predicts each frame as the one before it
    model = build_baseline(BaselineConfig("gru", latent=2, hidden=3, layers=1))
    torch.nn.init.zeros_(model.head.weight)
    torch.nn.init.zeros_(model.head.bias)
    frames = torch.as_tensor(np.random.default_rng(5).normal(size=(3, 6, 2)), dtype=torch.float32)
    expected = torch.mean((frames[:, 1:] - frames[:, :-1]) ** 2)
    assert torch.allclose(model.next_frame_loss(frames), expected)
    assert model.next_frame_mse(frames) == pytest.approx(float(expected))
    assert not model.training
