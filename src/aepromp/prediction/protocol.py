"""One prediction, scored: encode the observed frames, continue them with a predictor, decode
observed + predicted frames as one sequence and score only the predicted frames (thesis
section 4.4).

Any predictor ``(B, k, D) -> (B, T - k, D)`` (:mod:`aepromp.prediction.predictors`) runs
through the same :func:`predict` and :func:`score`. A prediction with NaN/Inf, or with a
decoded joint farther than ``divergence_m`` from the origin of the aligned skeleton, is not
scored: its ``status`` says why (:func:`prediction_status`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..spaces import Space, with_bones
from .predictors import Predictor


@dataclass(frozen=True)
class Prediction:
    """Observed + predicted frames of a batch: ``latent`` ``(B, T, D)`` (the encoded
    observed frames, then the predicted ones) and its decoding ``joints`` ``(B, T, 75)``."""

    latent: np.ndarray
    joints: np.ndarray


def complete(
    space: Space, observed: np.ndarray, predicted: np.ndarray, seen: np.ndarray
) -> Prediction:
    """Decode observed latent frames ``(B, k, D)`` followed by predicted ``(B, T - k, D)``
    as one sequence, so that a recurrent decoder is warmed up on the observation; ``seen``
    ``(B, k, 75)``: the observed frames in joint space, whose bone lengths an FK decoder
    keeps (:func:`aepromp.spaces.with_bones`)."""
    latent = np.concatenate([observed, predicted], axis=1)
    return Prediction(latent, with_bones(space, seen, per_trajectory=True).decode(latent))


def complete_samples(
    space: Space, observed: np.ndarray, samples: np.ndarray, seen: np.ndarray
) -> Prediction:
    """:func:`complete` of every one of ``samples`` ``(B, S, T - k, D)`` after its
    trajectory's observed latent frames ``observed`` ``(B, k, D)`` (``seen`` ``(B, k, 75)``):
    ``B S`` sequences, trajectory-major. A decoder that decodes every frame on its own
    (:func:`frame_wise`) decodes the observed frames once per trajectory, not once per
    sample: the same values (they do not depend on the frames after them)."""
    n, n_samples = samples.shape[:2]
    flat = samples.reshape(n * n_samples, *samples.shape[2:])
    if not frame_wise(space):
        return complete(space, np.repeat(observed, n_samples, axis=0), flat,
                        np.repeat(seen, n_samples, axis=0))  # fmt: skip
    head = with_bones(space, seen, per_trajectory=True).decode(observed)
    tail = with_bones(space, np.repeat(seen, n_samples, axis=0), per_trajectory=True).decode(flat)
    latent = np.concatenate([np.repeat(observed, n_samples, axis=0), flat], axis=1)
    return Prediction(latent, np.concatenate([np.repeat(head, n_samples, axis=0), tail], axis=1))


def frame_wise(space: Space) -> bool:
    """Whether ``space`` decodes every latent frame on its own: the joint space and the
    latent spaces of per-frame decoders (not the recurrent ones, thesis fig. 3.1)."""
    model = getattr(space, "model", None)
    return model is None or not getattr(model.config, "recurrent_decoder", True)


def predict(space: Space, predictor: Predictor, trajectories: np.ndarray, k: int) -> Prediction:
    """Encode the first ``k`` frames of ``trajectories`` ``(B, T, 75)``, continue them
    with ``predictor`` and decode observed + predicted frames (:func:`complete`).

    Only the observed frames are encoded: the predictor sees nothing of the future (an FK
    decoder keeps their bone lengths).
    """
    observed = space.encode(trajectories[:, :k])
    return complete(space, observed, predictor(observed), trajectories[:, :k])


def prediction_status(joints: np.ndarray, divergence_m: float) -> np.ndarray:
    """Per trajectory of ``joints`` ``(B, T, 75)``: "nan" if any value is NaN/Inf,
    "diverged" if a joint lies farther than ``divergence_m`` (m) from the origin of the
    aligned skeleton, else "ok"."""
    joints = np.asarray(joints)
    finite = np.isfinite(joints).all(axis=(1, 2))
    points = joints.reshape(len(joints), -1, 3)
    with np.errstate(invalid="ignore", over="ignore"):  # NaN/Inf only matter for "nan"
        squared = np.einsum("bjc,bjc->bj", points, points)  # squared distance to the origin
    diverged = np.fmax.reduce(squared, axis=1, initial=0.0) > divergence_m**2  # NaN ignored
    return np.where(~finite, "nan", np.where(diverged, "diverged", "ok"))


def frame_errors(predicted: np.ndarray, truth: np.ndarray, k: int) -> np.ndarray:
    """Squared error per predicted frame, averaged over the coordinates: ``(B, T - k)``."""
    return np.mean((np.asarray(predicted)[:, k:] - np.asarray(truth)[:, k:]) ** 2, axis=-1)


@dataclass(frozen=True)
class Scores:
    """The errors of a batch of predictions (NaN where ``status`` is not "ok"):
    ``mse`` and ``mse_latent`` ``(B,)`` over the predicted frames, ``mse_frame``
    ``(B, T - k)`` per predicted frame (joint space), ``status`` ``(B,)``, and the jump at
    the start of the prediction ``(B,)`` (:func:`start_jumps`): ``start_jump`` (m) and
    ``velocity_jump`` (m/s)."""

    mse: np.ndarray
    mse_latent: np.ndarray
    mse_frame: np.ndarray
    status: np.ndarray
    start_jump: np.ndarray
    velocity_jump: np.ndarray


def start_jumps(
    joints: np.ndarray, trajectories: np.ndarray, k: int, fps: float
) -> tuple[np.ndarray, np.ndarray]:
    """What a robot that follows a prediction would feel at its start (ours; issue 32):
    per trajectory the mean over the 25 joints of the distance from the last observed
    frame ``trajectories[:, k - 1]`` to the first predicted one ``joints[:, k]`` (m), and
    of the change from the last observed velocity to the first predicted one, both as
    frame differences times ``fps`` (m/s; a single observed frame has velocity 0)."""
    truth, predicted = np.asarray(trajectories), np.asarray(joints)
    last, first = truth[:, k - 1], predicted[:, k]
    observed = last - truth[:, k - 2] if k > 1 else np.zeros_like(last)
    with np.errstate(invalid="ignore", over="ignore"):
        step = (first - last).reshape(len(last), -1, 3)
        change = (first - last - observed).reshape(len(last), -1, 3)
        return (np.linalg.norm(step, axis=-1).mean(axis=1),
                np.linalg.norm(change, axis=-1).mean(axis=1) * fps)  # fmt: skip


def score(
    prediction: Prediction,
    trajectories: np.ndarray,
    latent_truth: np.ndarray,
    k: int,
    divergence_m: float,
    fps: float,
) -> Scores:
    """Score the predicted frames ``k..T-1`` of ``prediction`` against the true
    ``trajectories`` and their encoding ``latent_truth``, and its start jumps at ``fps``
    frames per second (:func:`start_jumps`)."""
    status = prediction_status(prediction.joints, divergence_m)
    bad = status != "ok"
    with np.errstate(invalid="ignore", over="ignore"):
        per_frame = frame_errors(prediction.joints, trajectories, k)
        latent = frame_errors(prediction.latent, latent_truth, k).mean(axis=1)
    jump, velocity_jump = start_jumps(prediction.joints, trajectories, k, fps)
    for values in (per_frame, latent, jump, velocity_jump):
        values[bad] = np.nan
    return Scores(per_frame.mean(axis=1), latent, per_frame, status, jump, velocity_jump)


def sample_scores(
    space: Space,
    observed: np.ndarray,
    samples: np.ndarray,
    trajectories: np.ndarray,
    latent_truth: np.ndarray,
    divergence_m: float,
    fps: float,
) -> tuple[Scores, np.ndarray]:
    """The mean errors of posterior samples ``(B, S, T - k, D)`` continuing ``observed``
    ``(B, k, D)``: each sample is decoded and scored like a prediction, then the errors
    are averaged over the samples; a trajectory is only "ok" if all its samples are.
    Also returns the decoded samples ``(B, S, T, 75)``."""
    n, n_samples = samples.shape[:2]
    k = observed.shape[1]
    decoded = complete_samples(space, observed, samples, trajectories[:, :k])
    scores = score(
        decoded,
        np.repeat(trajectories, n_samples, axis=0),
        np.repeat(latent_truth, n_samples, axis=0),
        k,
        divergence_m,
        fps,
    )
    status = first_problem(scores.status.reshape(n, n_samples))
    # a sample that is not ok has NaN errors, so its trajectory's means are NaN too
    means = Scores(
        scores.mse.reshape(n, n_samples).mean(axis=1),
        scores.mse_latent.reshape(n, n_samples).mean(axis=1),
        scores.mse_frame.reshape(n, n_samples, -1).mean(axis=1),
        status,
        scores.start_jump.reshape(n, n_samples).mean(axis=1),
        scores.velocity_jump.reshape(n, n_samples).mean(axis=1),
    )
    return means, decoded.joints.reshape(n, n_samples, *decoded.joints.shape[1:])


def first_problem(status: np.ndarray) -> np.ndarray:
    """Per row of ``status`` ``(B, S)``: its first entry that is not "ok", else "ok"."""
    bad = status != "ok"
    first = status[np.arange(len(status)), bad.argmax(axis=1)]
    return np.where(bad.any(axis=1), first, "ok")
