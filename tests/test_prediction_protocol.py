"""One prediction, decoded and scored (:mod:`aepromp.prediction.protocol`, thesis section 4.4),
on constructed cases."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pytest

from aepromp.prediction.predictors import primitive_predictor
from aepromp.prediction.protocol import (
    Prediction,
    frame_errors,
    predict,
    prediction_status,
    score,
    start_jumps,
)
from aepromp.spaces import JointSpace
from prediction_cases import SETTINGS, D, T, smooth_trajectory


def demonstration_case(noise: float, n_demos: int = 25, n_test: int = 6, seed: int = 0):
    """Demonstrations and test trajectories that are one trajectory plus white noise."""
    rng = np.random.default_rng(seed)
    base = smooth_trajectory(rng)
    demos = base + noise * rng.standard_normal((n_demos, T, D))
    test = base + noise * rng.standard_normal((n_test, T, D))
    return base, demos, test


def test_prediction_from_noisy_copies_of_one_trajectory_is_near_the_noise() -> None:
    noise = 0.01
    base, demos, test = demonstration_case(noise)
    promp = SETTINGS.fit(demos)
    space = JointSpace()
    for k in (4, 30):
        prediction = predict(space, primitive_predictor(promp, k, T, SETTINGS.noise), test, k)
        to_base = frame_errors(prediction.joints, np.repeat(base[None], len(test), 0), k)
        assert to_base.mean() < (0.5 * noise) ** 2  # the mean of the demos, not their noise
        mse = frame_errors(prediction.joints, test, k).mean()
        assert mse == pytest.approx(noise**2, rel=0.5)
        repeat_last = np.repeat(test[:, k - 1 : k], T, axis=1)
        assert mse < 0.1 * frame_errors(repeat_last, test, k).mean()
        np.testing.assert_array_equal(prediction.joints[:, :k], test[:, :k])


@dataclass
class RecordingSpace:
    """A space that doubles on encoding and records what it decodes; its decoder spoils
    the frames before ``spoil`` (like a recurrent decoder's first frames)."""

    spoil: int = 0
    name: str = "recording"
    decoded: list[np.ndarray] = field(default_factory=list)

    def encode(self, trajectories: np.ndarray) -> np.ndarray:
        return 2.0 * np.asarray(trajectories, dtype=np.float64)

    def decode(self, latent: np.ndarray) -> np.ndarray:
        self.decoded.append(latent.copy())
        joints = latent / 2.0
        joints[:, : self.spoil] = 1e3 * np.sign(joints[:, : self.spoil] + 0.5)
        return joints


def test_observed_and_predicted_frames_are_decoded_together_and_only_the_prediction_scored() -> (
    None
):
    rng = np.random.default_rng(1)
    trajectories = rng.normal(size=(3, 10, 6)) * 0.1  # two joints
    k = 4
    predicted = 2.0 * trajectories[:, k:] + 0.2  # latent offset 0.2 = joint offset 0.1
    space = RecordingSpace(spoil=0)
    seen = []

    def predictor(observed: np.ndarray) -> np.ndarray:
        seen.append(observed.copy())
        return predicted

    result = predict(space, predictor, trajectories, k)
    np.testing.assert_allclose(seen[0], 2.0 * trajectories[:, :k])  # only observed frames
    np.testing.assert_allclose(space.decoded[0], np.concatenate([seen[0], predicted], axis=1))
    scores = score(result, trajectories, space.encode(trajectories), k, divergence_m=5.0, fps=30.0)
    np.testing.assert_allclose(scores.mse, 0.01)
    np.testing.assert_allclose(scores.mse_latent, 0.04)
    assert scores.mse_frame.shape == (3, 10 - k) and (scores.status == "ok").all()
    spoilt = RecordingSpace(spoil=2)  # garbage in decoded observed frames is not scored ...
    result = predict(spoilt, predictor, trajectories, k)
    np.testing.assert_allclose(score(result, trajectories, space.encode(trajectories), k,
                                     divergence_m=5e3, fps=30.0).mse, 0.01)  # fmt: skip
    # ... but still counts for the divergence detector, which checks the whole sequence
    assert (score(result, trajectories, trajectories, k, 5.0, 30.0).status == "diverged").all()


def test_the_divergence_detector_tells_nan_far_joints_and_ok_apart() -> None:
    joints = np.zeros((4, 5, 75))
    joints[1, 3, 7] = np.nan
    joints[2, 4, 9:12] = [3.0, 4.0, 0.1]  # 5.0009 m from the origin
    joints[3, 4, 9:12] = [3.0, 3.9, 0.1]  # 4.92 m
    joints[0, 2, 0] = np.inf
    assert prediction_status(joints, 5.0).tolist() == ["nan", "nan", "diverged", "ok"]
    scores = score(Prediction(joints, joints), np.zeros_like(joints), np.zeros_like(joints), 2,
                   5.0, 30.0)  # fmt: skip
    assert np.isnan(scores.mse[:3]).all() and np.isfinite(scores.mse[3])
    assert np.isnan(scores.start_jump[:3]).all() and np.isnan(scores.velocity_jump[:3]).all()
    assert np.isnan(scores.mse_frame[:3]).all()


def test_the_start_jump_is_the_step_and_the_velocity_change_at_the_first_predicted_frame():
    """Two joints moving along x at 1 cm per frame; the prediction's first frame moves one
    joint 3 cm (a 2 cm jump of the step, 0.6 m/s at 30 fps) and the other 4 cm along y."""
    truth = np.zeros((1, 6, 25, 3))
    truth[..., 0] = 0.01 * np.arange(6)[None, :, None]
    predicted = truth.copy()
    predicted[0, 3, 0, 0] = truth[0, 2, 0, 0] + 0.03
    predicted[0, 3, 1] = truth[0, 2, 1] + [0.0, 0.04, 0.0]
    jump, velocity = start_jumps(predicted.reshape(1, 6, 75), truth.reshape(1, 6, 75), 3, 30.0)
    step = np.full(25, 0.01)
    step[:2] = 0.03, 0.04  # distance from the last observed frame
    change = np.zeros(25)
    change[:2] = 0.02, np.hypot(0.01, 0.04)  # against the last observed step (0.01, 0, 0)
    np.testing.assert_allclose(jump, [step.mean()])
    np.testing.assert_allclose(velocity, [change.mean() * 30.0])
    one, still = start_jumps(predicted.reshape(1, 6, 75), truth.reshape(1, 6, 75), 1, 30.0)
    np.testing.assert_allclose(one, still / 30.0)  # from a single frame: velocity 0 before
