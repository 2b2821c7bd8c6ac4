"""Predictors of movement prediction (thesis section 4.4): ``(B, k, D)`` observed latent
frames -> ``(B, T - k, D)`` predicted ones.

A primitive's posterior mean (the ProMP's: thesis eq. 2.14) and posterior samples (eq.
2.15), for every primitive of :mod:`aepromp.primitives`, and the baselines: zero and
constant velocity (Martinez et al. 2017) and the learned next-frame predictors of
:mod:`aepromp.models.baselines` rolled out from the observation.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import torch

from ..models.registry import PREDICTION_BASELINES
from .cases import Case

#: ``(B, k, D)`` observed latent frames -> ``(B, T - k, D)`` predicted latent frames.
Predictor = Callable[[np.ndarray], np.ndarray]


def primitive_predictor(promp: Any, k: int, n_frames: int, noise: float) -> Predictor:
    """A fitted primitive's posterior mean given the first ``k`` frames (thesis eq. 2.14).

    The map from the observations to the posterior mean is computed once (its
    ``mean_predictor``, :meth:`aepromp.promp.ProMP.mean_predictor`); each call is then a
    few matrix products.
    """
    mean = promp.mean_predictor(k, noise=noise, T=n_frames)

    def predict_mean(observed: np.ndarray) -> np.ndarray:
        return mean(observed).numpy()[:, k:]

    return predict_mean


def primitive_samples(
    promp: Any,
    observed: np.ndarray,
    n_frames: int,
    noise: float,
    n_samples: int,
    generator: torch.Generator,
) -> np.ndarray:
    """``n_samples`` draws from the posterior given observed frames ``(B, k, D)`` (eq.
    2.15): the predicted frames ``(B, n_samples, T - k, D)``."""
    k = observed.shape[1]
    posterior = promp.condition(observed, noise=noise, T=n_frames)
    return posterior.sample(n_samples, n_frames, generator=generator).numpy()[:, :, k:]


def primitive_sampler(
    promp: Any, n_frames: int, noise: float, generator: torch.Generator
) -> Predictor:
    """The thesis' prediction (section 4.4: "condition it on the first n frames and then
    sample from it"): on every call the fitted primitive is conditioned on the observed frames (eq.
    2.14) and one trajectory is drawn from the posterior (eq. 2.15), the predicted frames
    ``(B, T - k, D)``. Nothing is cached between calls (the path timed in figure 4.8)."""

    def predict_sample(observed: np.ndarray) -> np.ndarray:
        return primitive_samples(promp, observed, n_frames, noise, 1, generator)[:, 0]

    return predict_sample


def fitted_predictor(settings: Any) -> Callable[[Case], Predictor]:
    """A deterministic primitive of ``settings`` (the DMP) fitted on each case's
    demonstrations: it predicts from however many frames it observes, with its cached map
    of ``k`` frames (``mean_predictor``) built once per ``k``."""

    def fit(case: Case) -> Predictor:
        model, n_frames, maps = settings.fit(case.demos), case.truth.shape[1], {}

        def predict_rollout(observed: np.ndarray) -> np.ndarray:
            k = observed.shape[1]
            if k not in maps:
                maps[k] = model.mean_predictor(k, noise=settings.noise, T=n_frames)
            return maps[k](observed).numpy()[:, k:]

        return predict_rollout

    return fit


def rollout_predictor(model: Any, n_frames: int) -> Predictor:
    """A fitted deterministic primitive's prediction with nothing cached between calls (its
    "full" path of the timing): the rollout from the observation built on every call."""

    def predict_rollout(observed: np.ndarray) -> np.ndarray:
        k = observed.shape[1]
        return model.mean_predictor(k, T=n_frames)(observed).numpy()[:, k:]

    return predict_rollout


def per_length(build: Callable[[int], Predictor]) -> Callable[[Case], Predictor]:
    """The predictor of a baseline of each case, built for its trajectory length."""
    return lambda case: build(case.truth.shape[1])


def zero_velocity(n_frames: int) -> Predictor:
    """Repeat the last observed frame (the baseline of Martinez et al. 2017)."""

    def predict_still(observed: np.ndarray) -> np.ndarray:
        k = observed.shape[1]
        return np.repeat(observed[:, -1:], n_frames - k, axis=1)

    return predict_still


def constant_velocity(n_frames: int) -> Predictor:
    """Extrapolate the last observed difference (zero velocity from a single frame)."""

    def predict_straight(observed: np.ndarray) -> np.ndarray:
        k = observed.shape[1]
        velocity = observed[:, -1:] - observed[:, -2:-1] if k > 1 else 0.0 * observed[:, -1:]
        steps = np.arange(1, n_frames - k + 1)[None, :, None]
        return observed[:, -1:] + steps * velocity

    return predict_straight


def learned_predictor(model: Any, n_frames: int) -> Predictor:
    """A learned baseline (:class:`aepromp.models.baselines.NextFramePredictor`) rolled out
    from the observed frames by feeding back its own predictions."""

    def predict_rollout(observed: np.ndarray) -> np.ndarray:
        frames = torch.as_tensor(observed, dtype=torch.float32)
        return model.predict(frames, n_frames - observed.shape[1]).numpy().astype(np.float64)

    return predict_rollout


def check_prediction_baselines(learned: Mapping[str, Any]) -> None:
    """Raise ``ValueError`` unless every method of ``learned`` (method -> trained model) is
    one of :data:`aepromp.models.registry.PREDICTION_BASELINES` (the action-conditioned
    LSTM-3LR is a generation baseline: a predictor sees the observed frames only)."""
    others = sorted(set(learned) - set(PREDICTION_BASELINES))
    if others:
        raise ValueError(f"{others} are not prediction baselines (those are"
                         f" {list(PREDICTION_BASELINES)}): they need the action")  # fmt: skip


#: The velocity baselines: method name -> predictor of a trajectory length.
VELOCITY_BASELINES: dict[str, Callable[[int], Predictor]] = {
    "zero_velocity": zero_velocity,
    "constant_velocity": constant_velocity,
}
