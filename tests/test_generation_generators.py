"""The generators of motion generation (:mod:`aepromp.generation.generators`, thesis section
4.5): the ProMPs, LSTM-3LR from a random first frame and ``aepromp generate``'s sampling."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import torch

from aepromp.generation.generators import (
    FirstFrames,
    promp_generator,
    rollout_generator,
    sample_action,
)
from aepromp.spaces import JointSpace, PrompSettings
from aepromp.tables import COORD_COLUMNS
from generation_tables import T, waving

SETTINGS = PrompSettings(n_basis=7, width=0.05)


def test_the_joint_space_promp_of_copies_of_one_motion_samples_that_motion() -> None:
    rng = np.random.default_rng(0)
    demos = waving(25, 0.2, rng, noise=1e-3)
    sample = promp_generator(JointSpace(), demos, SETTINGS)
    motion = sample(4, 7)
    assert motion.shape == (4, T, 75)
    assert np.abs(motion - waving(1, 0.2, rng)).max() < 0.02
    np.testing.assert_array_equal(motion, sample(4, 7))
    assert not np.array_equal(motion, sample(4, 8))


def test_the_first_frames_gaussian_is_the_sample_mean_and_covariance() -> None:
    rng = np.random.default_rng(1)
    latent = rng.normal([1.0, -2.0], [0.5, 0.1], size=(400, T, 2))
    start = FirstFrames.of(latent)
    np.testing.assert_allclose(start.mean, latent[:, 0].mean(axis=0))
    np.testing.assert_allclose(start.cov, np.cov(latent[:, 0], rowvar=False), atol=1e-6)
    draws = start.sample(20000, np.random.default_rng(2))
    np.testing.assert_allclose(draws.mean(axis=0), start.mean, atol=0.01)
    np.testing.assert_allclose(np.cov(draws, rowvar=False), start.cov, rtol=0.05, atol=1e-3)
    with pytest.raises(ValueError, match=r">= 2 latent trajectories"):
        FirstFrames.of(latent[:1])


def test_lstm3lr_generation_starts_at_the_drawn_frame_and_feeds_back_its_outputs() -> None:
    class PlusOne:
        def predict(self, observed: torch.Tensor, n_steps: int) -> torch.Tensor:
            return observed[:, -1:] + torch.arange(1, n_steps + 1)[None, :, None]

    start = FirstFrames(np.zeros(75), np.eye(75) * 1e-4)
    motion = rollout_generator(JointSpace(), PlusOne(), start, T)(3, 0)
    assert motion.shape == (3, T, 75)
    steps = np.broadcast_to(np.arange(T, dtype=float)[None, :, None], motion.shape)
    np.testing.assert_allclose(motion - motion[:, :1], steps, atol=1e-5)
    np.testing.assert_allclose(motion[:, 0], start.sample(3, np.random.default_rng(0)), atol=1e-6)


def test_sampling_an_action_without_demonstrations_names_the_actions_there_are() -> None:
    motion = waving(4, 0.2, np.random.default_rng(5))
    ids = [f"S001C001P00{i}R001A001" for i in range(4)]
    frames = pd.DataFrame(motion.reshape(-1, 75).astype(np.float32),
                          columns=COORD_COLUMNS)  # fmt: skip
    frames.insert(0, "frame", np.tile(np.arange(T), 4))
    frames.insert(0, "sample_id", np.repeat(ids, T))
    split = pd.DataFrame({"sample_id": ids, "action": "A001", "split": "train",
                          "promp_demo": True})  # fmt: skip
    promp = {"basis": "gaussian", "n_basis": 7, "width": 0.05, "noise": 1e-6,
             "shrinkage": 1e-3, "ridge": 1e-6}  # fmt: skip
    generation = {"joint_promp": {"basis": "gaussian", "n_basis": 5, "width": 0.05}}
    sampled = sample_action(JointSpace(), frames, split, promp, generation, "A001", 2, 0)
    assert sampled.shape == (2, T, 75)
    with pytest.raises(ValueError, match="A007 has no ProMP demonstrations; the split has A001"):
        sample_action(JointSpace(), frames, split, promp, generation, "A007", 2, 0)
