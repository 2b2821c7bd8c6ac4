"""The generators of motion generation (:mod:`aepromp.generation.generators`, thesis section
4.5): the ProMPs, LSTM-3LR (with and without the action) from a random first frame and
``aepromp generate``'s sampling."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import torch

from aepromp.generation.generators import (
    FirstFrames,
    generators,
    promp_generator,
    rollout_generator,
    sample_action,
)
from aepromp.models.baselines import BaselineConfig, build_baseline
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


PROMP = {"basis": "gaussian", "n_basis": 7, "width": 0.05, "noise": 1e-6, "shrinkage": 1e-3,
         "ridge": 1e-6}  # fmt: skip
GENERATION = {"joint_promp": {"basis": "gaussian", "n_basis": 5, "width": 0.05}}


def two_actions() -> tuple[pd.DataFrame, pd.DataFrame]:
    """The trajectories and split of 4 training motions (all ProMP demonstrations) of each
    of A001 (small waves) and A007 (large ones)."""
    rng = np.random.default_rng(6)
    motion = np.concatenate([waving(4, 0.1, rng, noise=1e-3), waving(4, 0.4, rng, noise=1e-3)])
    ids = [f"S001C001P00{i}R001A001" for i in range(4)] + [
        f"S001C001P00{i}R001A007" for i in range(4)]  # fmt: skip
    frames = pd.DataFrame(motion.reshape(-1, 75).astype(np.float32), columns=COORD_COLUMNS)
    frames.insert(0, "frame", np.tile(np.arange(T), 8))
    frames.insert(0, "sample_id", np.repeat(ids, T))
    split = pd.DataFrame({"sample_id": ids, "action": [i[-4:] for i in ids], "split": "train",
                          "validation": False, "promp_demo": True})  # fmt: skip
    return frames, split


class Recorder:
    """A stand-in baseline that keeps its first frame and records the actions it is given."""

    def __init__(self, config: BaselineConfig) -> None:
        self.config = config
        self.seen: list[list[int] | None] = []

    def predict(self, observed: torch.Tensor, n_steps: int, actions=None) -> torch.Tensor:
        self.seen.append(None if actions is None else actions.tolist())
        return observed[:, -1:].expand(-1, n_steps, -1).clone()


def test_the_generators_are_the_promp_and_each_given_lstm3lr_per_action() -> None:
    frames, split = two_actions()
    torch.manual_seed(0)
    learned = {
        "lstm3lr": build_baseline(BaselineConfig("lstm3lr", latent=75, hidden=4, layers=1)),
        "lstm3lr_action": build_baseline(BaselineConfig(
            "lstm3lr_action", latent=75, hidden=4, layers=1, actions=("A001", "A007"))),
        "gru": build_baseline(BaselineConfig("gru", latent=75, hidden=4, layers=1)),
    }  # fmt: skip
    named = generators(JointSpace(), frames, split, PROMP, GENERATION, learned)
    assert list(named) == ["joint", "lstm3lr", "lstm3lr_action"]  # the GRU predicts only
    for by_action in named.values():
        assert list(by_action) == ["A001", "A007"]
        for generate in by_action.values():
            motion = generate(3, 0)
            assert motion.shape == (3, T, 75) and np.isfinite(motion).all()
            np.testing.assert_array_equal(motion, generate(3, 0))
    assert list(generators(JointSpace(), frames, split, PROMP, GENERATION)) == ["joint"]
    only = generators(JointSpace(), frames, split, PROMP, GENERATION,
                      {"lstm3lr_action": learned["lstm3lr_action"]})  # fmt: skip
    assert list(only) == ["joint", "lstm3lr_action"]


def test_the_conditioned_lstm3lr_is_told_its_action_and_starts_where_lstm3lr_does() -> None:
    frames, split = two_actions()
    plain = Recorder(BaselineConfig("lstm3lr", latent=75))
    # class order A007, A001: the generator maps the action id, not its place in the split
    told = Recorder(BaselineConfig("lstm3lr_action", latent=75, actions=("A007", "A001")))
    named = generators(JointSpace(), frames, split, PROMP, GENERATION,
                       {"lstm3lr": plain, "lstm3lr_action": told})  # fmt: skip
    for action, index in [("A001", 1), ("A007", 0)]:
        conditioned = named["lstm3lr_action"][action](3, 4)
        assert told.seen[-1] == [index] * 3
        # the same first-frame Gaussian of the action: the same draws for the same seed
        np.testing.assert_allclose(conditioned, named["lstm3lr"][action](3, 4), atol=1e-6)
        assert plain.seen[-1] is None
    missing = Recorder(BaselineConfig("lstm3lr_action", latent=75, actions=("A001",)))
    with pytest.raises(ValueError, match=r"trained on the actions \['A001'\], not on \['A007'\]"):
        generators(JointSpace(), frames, split, PROMP, GENERATION, {"lstm3lr_action": missing})
