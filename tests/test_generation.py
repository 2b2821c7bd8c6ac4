"""Motion generation (thesis section 4.5): the generators and the quality table."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import torch

from aepromp import generation as gen
from aepromp.models.classifier import ClassifierConfig, build_classifier
from aepromp.prediction import JointSpace, PrompSettings
from aepromp.tables import bodies_by_sample
from skeletons import pose

T = 20
SETTINGS = PrompSettings(n_basis=7, width=0.05)
QUALITY = {"n_samples": 6, "seeds": [0], "n_examples": 1, "diversity_pairs": 200,
           "multimodality_pairs": 20, "fps": 30.0, "seated_ratio": 0.7}  # fmt: skip


def waving(n: int, amplitude: float, rng: np.random.Generator, noise: float = 0.0) -> np.ndarray:
    """``n`` motions ``(n, T, 75)``: the standing pose translated along x by a sine."""
    t = np.linspace(0.0, 1.0, T)
    shift = amplitude * np.sin(2 * np.pi * t)[None, :] + noise * rng.standard_normal((n, T))
    joints = pose()[None, None] + shift[..., None, None] * np.array([1.0, 0.0, 0.0])
    return joints.reshape(n, T, -1)


def test_the_joint_space_promp_of_copies_of_one_motion_samples_that_motion() -> None:
    rng = np.random.default_rng(0)
    demos = waving(25, 0.2, rng, noise=1e-3)
    sample = gen.promp_generator(JointSpace(), demos, SETTINGS)
    motion = sample(4, 7)
    assert motion.shape == (4, T, 75)
    assert np.abs(motion - waving(1, 0.2, rng)).max() < 0.02
    np.testing.assert_array_equal(motion, sample(4, 7))
    assert not np.array_equal(motion, sample(4, 8))


def test_the_first_frames_gaussian_is_the_sample_mean_and_covariance() -> None:
    rng = np.random.default_rng(1)
    latent = rng.normal([1.0, -2.0], [0.5, 0.1], size=(400, T, 2))
    start = gen.FirstFrames.of(latent)
    np.testing.assert_allclose(start.mean, latent[:, 0].mean(axis=0))
    np.testing.assert_allclose(start.cov, np.cov(latent[:, 0], rowvar=False), atol=1e-6)
    draws = start.sample(20000, np.random.default_rng(2))
    np.testing.assert_allclose(draws.mean(axis=0), start.mean, atol=0.01)
    np.testing.assert_allclose(np.cov(draws, rowvar=False), start.cov, rtol=0.05, atol=1e-3)
    with pytest.raises(ValueError, match=r">= 2 latent trajectories"):
        gen.FirstFrames.of(latent[:1])


def test_lstm3lr_generation_starts_at_the_drawn_frame_and_feeds_back_its_outputs() -> None:
    class PlusOne:
        def predict(self, observed: torch.Tensor, n_steps: int) -> torch.Tensor:
            return observed[:, -1:] + torch.arange(1, n_steps + 1)[None, :, None]

    start = gen.FirstFrames(np.zeros(75), np.eye(75) * 1e-4)
    motion = gen.rollout_generator(JointSpace(), PlusOne(), start, T)(3, 0)
    assert motion.shape == (3, T, 75)
    steps = np.broadcast_to(np.arange(T, dtype=float)[None, :, None], motion.shape)
    np.testing.assert_allclose(motion - motion[:, :1], steps, atol=1e-5)
    np.testing.assert_allclose(motion[:, 0], start.sample(3, np.random.default_rng(0)), atol=1e-6)


def classifier(actions: tuple[str, ...]):
    torch.manual_seed(0)
    return build_classifier(ClassifierConfig(actions=actions, hidden=8, features=4))


def test_real_motion_against_its_own_features_has_no_fid_and_every_metric_has_a_row() -> None:
    rng = np.random.default_rng(3)
    motion = {"A001": waving(6, 0.1, rng, 0.01), "A007": waving(6, 0.3, rng, 0.01)}
    model = classifier(("A001", "A007"))
    real = gen.real_reference(model, motion, motion)
    rows = gen.quality_rows(motion, real.features, model, real, QUALITY, seed=0)
    assert set(zip(rows["action"], rows["metric"], strict=True)) == {
        *((a, m) for a in motion for m in gen.METRICS if m != "diversity"),
        *((gen.ALL, m) for m in gen.METRICS),
    }
    values = rows.set_index(["action", "metric"])["value"]
    assert values[("A001", "fid")] < 1e-8 and values[(gen.ALL, "fid")] < 1e-8
    assert values[("A001", "bone_length_deviation")] < 1e-8  # a translated rigid pose
    assert values[(gen.ALL, "seated_share")] == 0.0  # the pose stands
    shares = values[[(a, "accuracy") for a in motion]]
    assert ((shares >= 0) & (shares <= 1)).all()
    assert (rows.loc[rows["metric"] == "multimodality", "n"] > 0).all()
    further = {a: x + np.tile([0.5, 0.0, 0.0], 25) for a, x in motion.items()}
    moved = gen.quality_rows(further, real.features, model, real, QUALITY, seed=0)
    assert moved.set_index(["action", "metric"])["value"][("A001", "fid")] > 1e-6


def test_generator_files_name_every_generator_once() -> None:
    keys = gen.generator_keys(["linear", "lstm"], ["lstm"])
    assert keys == [("real", "real"), ("joint", "joint"), ("linear", "linear"), ("lstm", "lstm"),
                    ("lstm3lr", "lstm")]  # fmt: skip
    files = [gen.generator_file(*key) for key in keys]
    assert files == ["real", "joint_promp", "promp_linear", "promp_lstm", "lstm3lr_lstm"]


def test_generated_motion_as_a_frames_table_reads_back() -> None:
    motion = waving(3, 0.2, np.random.default_rng(4))
    bodies = bodies_by_sample(gen.motion_frames(motion, "A007_generated"))
    assert sorted(bodies) == [f"A007_generated_{i:03d}" for i in range(3)]
    for i, (body,) in enumerate(bodies[f"A007_generated_{i:03d}"] for i in range(3)):
        np.testing.assert_allclose(body.joints.reshape(T, -1), motion[i], atol=1e-6)
        assert (body.tracking == 2).all() and list(body.frames) == list(range(T))


def test_sampling_an_action_without_demonstrations_names_the_actions_there_are() -> None:
    motion = waving(4, 0.2, np.random.default_rng(5))
    ids = [f"S001C001P00{i}R001A001" for i in range(4)]
    frames = pd.DataFrame(motion.reshape(-1, 75).astype(np.float32),
                          columns=gen.COORD_COLUMNS)  # fmt: skip
    frames.insert(0, "frame", np.tile(np.arange(T), 4))
    frames.insert(0, "sample_id", np.repeat(ids, T))
    split = pd.DataFrame({"sample_id": ids, "action": "A001", "split": "train",
                          "promp_demo": True})  # fmt: skip
    promp = {"basis": "gaussian", "n_basis": 7, "width": 0.05, "noise": 1e-6,
             "shrinkage": 1e-3, "ridge": 1e-6}  # fmt: skip
    generation = {"joint_promp": {"basis": "gaussian", "n_basis": 5, "width": 0.05}}
    sampled = gen.sample_action(JointSpace(), frames, split, promp, generation, "A001", 2, 0)
    assert sampled.shape == (2, T, 75)
    with pytest.raises(ValueError, match="A007 has no ProMP demonstrations; the split has A001"):
        gen.sample_action(JointSpace(), frames, split, promp, generation, "A007", 2, 0)


def test_every_generator_and_action_has_a_stream_of_its_own() -> None:
    from aepromp.prediction import stream_seed

    # names with the same letters (A023, A032) or one split differently never share a stream
    seeds = {stream_seed(0, m, a) for m in ("lstm", "lstm_vae", "ls") for a in ("A023", "A032")}
    seeds |= {stream_seed(0, "tmA023"), stream_seed(0, "lstm", "tm")}
    assert len(seeds) == 8
    assert stream_seed(3, 23, 4) == np.random.SeedSequence([3, 23, 4]).generate_state(1)[0]
