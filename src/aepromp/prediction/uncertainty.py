"""The ProMP's predictive distribution (and that of every primitive of
:mod:`aepromp.primitives`, on the same weight machinery) with its noise, its
hyper-parameters chosen on the calibration performers, and split-conformal bands for every
method (not in the thesis: it never looks at the predicted distribution; neither
movement_primitives nor mp_pytorch calibrates one).

Three variants of a predictive distribution are scored (the ``variant`` of the prediction
table's ``predictive`` rows):

- ``raw``: the ProMP as the thesis fits it, ``Psi Sigma_w' Psi^T`` alone (eq. 2.15, the
  conditioning noise and shrinkage of the ``promp`` config);
- ``model``: the ProMP with the observation term of eq. 2.13, ``Sigma_y = c R`` with ``R`` the
  demonstrations' per-dimension residual variance around their basis regression
  (:attr:`aepromp.promp.ProMP.residual_variance`), used in the conditioning (isotropic:
  ``mean(diag Sigma_y)``, the low-rank conditioning shares one noise level across
  dimensions) and in the prediction; the scale ``c`` and the shrinkage are chosen by the
  held-out Gaussian negative log-likelihood of the predicted frames of the calibration
  trajectories (:func:`choose_noise`). In a latent space the decoded posterior samples' mean
  and variance, plus the decoder's per-coordinate reconstruction error on the calibration
  trajectories (:func:`decoder_variance`);
- ``conformal``: split conformal prediction (:mod:`aepromp.prediction.calibration`) on the
  calibration trajectories, scores normalised by the ``model`` variant's standard deviation
  (by 1 for a method without a spread), pooled over actions per observed fraction.

The calibration trajectories are the training split's validation performers, which are never
demonstrations (:mod:`aepromp.split`); the test split is only scored.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import pandas as pd
import torch

from ..primitives import PrimitiveSettings
from ..spaces import JointSpace, Space
from ..streams import stream_seed
from .calibration import MIN_VARIANCE, ConformalBands, conformal_bands
from .cases import Case
from .protocol import complete_samples, first_problem, prediction_status


@dataclass(frozen=True)
class NoiseGrid:
    """The candidates of :func:`choose_noise`: weight-covariance shrinkages and scales ``c``
    of the observation noise ``Sigma_y = c R`` (the ``prediction.calibration`` config)."""

    shrinkage: tuple[float, ...]
    noise_scale: tuple[float, ...]


@dataclass(frozen=True)
class NoiseModel:
    """A primitive of ``settings`` (the ProMP, or another of :mod:`aepromp.primitives`) with
    the observation noise ``noise_scale * R`` (eq. 2.13)."""

    settings: PrimitiveSettings
    noise_scale: float

    def fit(self, demos: np.ndarray) -> Any:
        return self.settings.fit(demos)

    def observation_noise(self, promp: Any) -> torch.Tensor:
        """``Sigma_y``'s diagonal ``(D,)`` of a ProMP fitted by :meth:`fit`."""
        return self.noise_scale * promp.residual_variance

    def posterior(self, promp: Any, observed: np.ndarray, n_frames: int) -> Any:
        """``promp`` conditioned on ``observed`` ``(B, k, D)`` with ``Sigma_y``'s mean level."""
        noise = float(self.observation_noise(promp).mean())
        return promp.condition(observed, noise=noise, T=n_frames)


@dataclass(frozen=True)
class Gaussian:
    """A predictive distribution of the predicted frames in joint space: ``mean`` and
    ``variance`` ``(B, F, 75)`` (variance broadcasts) and a ``status`` per trajectory."""

    mean: np.ndarray
    variance: np.ndarray
    status: np.ndarray

    @property
    def scale(self) -> np.ndarray:
        return np.sqrt(np.maximum(self.variance, MIN_VARIANCE))


def space_predictive(
    model: NoiseModel, promp: Any, observed: np.ndarray, n_frames: int
) -> tuple[np.ndarray, np.ndarray]:
    """The ``model``'s predictive mean ``(B, T, D)`` and variance ``(T, D)`` in the ProMP's
    own space: the posterior's ``Psi Sigma_w' Psi^T + Sigma_y`` (eq. 2.13, 2.15)."""
    posterior = model.posterior(promp, observed, n_frames)
    variance = posterior.variance(n_frames, noise=model.observation_noise(promp))
    return posterior.mean(n_frames).numpy(), variance.numpy()


def gaussian_nll(mean: np.ndarray, variance: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """The Gaussian negative log-likelihood of ``truth`` per coordinate (broadcast shapes)."""
    variance = np.maximum(variance, MIN_VARIANCE)
    return 0.5 * (np.log(2.0 * np.pi * variance) + (truth - mean) ** 2 / variance)


def choose_noise(
    cases: Sequence[Case], settings: PrimitiveSettings, grid: NoiseGrid
) -> tuple[NoiseModel, pd.DataFrame]:
    """The shrinkage and noise scale of ``grid`` whose ProMPs give the calibration ``cases``'
    predicted frames (every action and observed fraction) the lowest mean Gaussian negative
    log-likelihood per coordinate in the ProMP's space, and the table of every candidate
    (``shrinkage``, ``noise_scale``, ``nll``, ``chosen``). A candidate that cannot be fitted
    or conditioned scores +inf. Only calibration trajectories are read."""
    rows = []
    for shrinkage in grid.shrinkage:
        candidate = replace(settings, shrinkage=float(shrinkage))
        for noise_scale in grid.noise_scale:
            model = NoiseModel(candidate, float(noise_scale))
            rows.append({"shrinkage": float(shrinkage), "noise_scale": float(noise_scale),
                         "nll": _held_out_nll(model, cases)})  # fmt: skip
    table = pd.DataFrame(rows)
    best = int(table["nll"].to_numpy().argmin())
    if not math.isfinite(table["nll"].iloc[best]):
        raise ValueError("no candidate of prediction.calibration gives a finite likelihood")
    table["chosen"] = np.arange(len(table)) == best
    return chosen_noise(table, settings), table


def chosen_noise(choices: pd.DataFrame, settings: PrimitiveSettings) -> NoiseModel:
    """The noise model that :func:`choose_noise` chose in ``choices`` (its table: the row
    with ``chosen``), for ProMPs of ``settings``."""
    chosen = choices[choices["chosen"].astype(bool)]
    if len(chosen) != 1:
        raise ValueError(f"the noise table must have one chosen candidate, got {len(chosen)}")
    row = chosen.iloc[0]
    return NoiseModel(replace(settings, shrinkage=float(row["shrinkage"])),
                      float(row["noise_scale"]))  # fmt: skip


def _held_out_nll(model: NoiseModel, cases: Sequence[Case]) -> float:
    total, count = 0.0, 0
    for case in cases:
        n_frames = case.truth.shape[1]
        try:
            promp = model.fit(case.demos)
            for k, observed in case.observed.items():
                mean, variance = space_predictive(model, promp, observed, n_frames)
                nll = gaussian_nll(mean[:, k:], variance[k:], case.truth[:, k:])
                total, count = total + float(nll.sum()), count + nll.size
        except ValueError:
            return math.inf
    value = total / count
    return value if math.isfinite(value) else math.inf


def decoder_variance(cases: Sequence[Case]) -> np.ndarray:
    """The decoder's reconstruction error per joint coordinate ``(75,)`` (m^2): the mean
    squared error of ``decode(encode(x))`` over the trajectories of the cases' batches and
    their frames (0 in joint space). Cases of one space are encoded and decoded together;
    those of a model of one autoencoder per action each in its action's space."""
    if len({id(case.space) for case in cases}) == 1:
        groups = [(cases[0].space, np.concatenate([case.batch.trajectories for case in cases]))]
    else:
        groups = [(case.space, case.batch.trajectories) for case in cases]
    if isinstance(groups[0][0], JointSpace):
        return np.zeros(groups[0][1].shape[-1])
    squares = [(space.decode(space.encode(x)) - x) ** 2 for space, x in groups]
    return np.mean(np.concatenate(squares), axis=(0, 1))


@dataclass(frozen=True)
class ModelSampling:
    """How a latent space's ``model`` variant is drawn: ``n_samples`` posterior draws per
    trajectory (seeded by ``seed``), the divergence bound of their decodings and the
    decoder's error variance ``(75,)``."""

    n_samples: int
    seed: int
    divergence_m: float
    decoder_variance: np.ndarray


def model_predictive(
    space: Space, model: NoiseModel, promp: Any, case: Case, k: int, sampling: ModelSampling,
    part: str,
) -> Gaussian:  # fmt: skip
    """The ``model`` variant's joint-space predictive distribution of the frames after the
    first ``k`` of ``case``'s batch (``part`` "test" or "calibration" seeds its draws).

    In joint space the ProMP's Gaussian itself; in a latent space the mean and variance of
    ``sampling.n_samples`` decoded draws of the posterior with ``Sigma_y`` (each decoded
    after the observed frames), plus the decoder's error variance."""
    observed, n_frames = case.observed[k], case.truth.shape[1]
    if isinstance(space, JointSpace):
        mean, variance = space_predictive(model, promp, observed, n_frames)
        status = prediction_status(mean, sampling.divergence_m)
        return Gaussian(mean[:, k:], variance[None, k:], status)
    posterior = model.posterior(promp, observed, n_frames)
    seed = stream_seed(sampling.seed, "model", part, case.batch.action, k)
    draws = posterior.sample(sampling.n_samples, n_frames, torch.Generator().manual_seed(seed),
                             noise=model.observation_noise(promp)).numpy()[:, :, k:]  # fmt: skip
    n, n_samples = draws.shape[:2]
    decoded = complete_samples(case.space, observed, draws, case.batch.trajectories[:, :k]).joints
    status = first_problem(prediction_status(decoded, sampling.divergence_m).reshape(n, n_samples))
    decoded = decoded.reshape(n, n_samples, *decoded.shape[1:])[:, :, k:]
    with np.errstate(invalid="ignore", over="ignore"):
        variance = decoded.var(axis=1, ddof=1) + sampling.decoder_variance
        return Gaussian(decoded.mean(axis=1), variance, status)


def pooled_bands(
    calibration: Sequence[Gaussian], truths: Sequence[np.ndarray]
) -> ConformalBands | None:
    """Split-conformal bands from the calibration predictions of every action (one observed
    fraction), scores ``|y - mean| / scale``; trajectories that are not "ok" are left out
    (None if none is left)."""
    parts = [(g, truth, g.status == "ok") for g, truth in zip(calibration, truths, strict=True)]
    if not any(ok.any() for _, _, ok in parts):
        return None
    return conformal_bands(
        np.concatenate([np.broadcast_to(g.mean, t.shape)[ok] for g, t, ok in parts]),
        np.concatenate([np.broadcast_to(g.scale, t.shape)[ok] for g, t, ok in parts]),
        np.concatenate([t[ok] for _, t, ok in parts]),
    )
