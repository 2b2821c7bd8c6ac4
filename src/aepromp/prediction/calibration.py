"""Calibration of predictive distributions of human motion (not in the thesis: the
motion-forecasting literature's check of a predicted distribution, not only of its mean).

A predictor that states its uncertainty should be right about it: the central interval of
level ``l`` should hold a fraction ``l`` of the true coordinates (coverage) and be narrow
(width); the truth should be likely under the predicted density (negative log-likelihood)
and close to it in the continuous ranked probability score, a proper scoring rule in metres
(Gneiting & Raftery 2007, "Strictly proper scoring rules, prediction, and estimation").

:func:`calibration` takes a Gaussian ``N(mean, variance)`` at face value.
:func:`conformal_bands` and :func:`conformal_metrics` build intervals by split conformal
prediction with normalised scores ``|truth - mean| / scale`` (Vovk et al. 2005,
"Algorithmic learning in a random world"; Lei et al. 2018, "Distribution-free predictive
inference for regression"): score quantiles of a calibration set give intervals whose
marginal coverage is at least their level in finite samples, whatever the distribution,
when calibration and test trajectories are exchangeable (here: trajectories of the training
performers and of the disjoint test performers), and a whole-trajectory band.

Arrays are ``(B, F, C)``: trajectories, predicted frames, coordinates (m). Metrics are
``(B,)``, NaN where ``status`` is not "ok".
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from statistics import NormalDist

import numpy as np
from scipy.special import ndtr

#: Nominal levels of the central intervals whose coverage is measured.
LEVELS = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95)
#: Levels of the central intervals whose mean width is measured.
WIDTH_LEVELS = (0.5, 0.95)
#: Level of the whole-trajectory (simultaneous) band.
BAND_LEVEL = 0.95
#: Smallest predictive variance (m^2): a point mass would make the likelihood infinite.
MIN_VARIANCE = 1e-12


def coverage_metric(level: float) -> str:
    """The name of the coverage metric of ``level``: "coverage_95" for 0.95."""
    return f"coverage_{level * 100:g}"


def width_metric(level: float) -> str:
    """The name of the width metric of ``level``: "width_50" for 0.5."""
    return f"width_{level * 100:g}"


#: Calibration metrics of a predictive distribution (a deterministic predictor has none).
CALIBRATION_METRICS = (
    *(coverage_metric(level) for level in LEVELS),
    *(width_metric(level) for level in WIDTH_LEVELS),
    "nll",
    "crps",
    "band_95",
)


def standard_normal_cdf(z: np.ndarray) -> np.ndarray:
    """The standard normal distribution function, elementwise (:func:`scipy.special.ndtr`)."""
    return ndtr(np.asarray(z, dtype=float))


def standard_normal_pdf(z: np.ndarray) -> np.ndarray:
    """The standard normal density, elementwise."""
    return np.exp(-0.5 * np.square(z)) / math.sqrt(2.0 * math.pi)


def central_half_width(level: float) -> float:
    """``z_{(1 + level) / 2}``: the half-width of the central ``level`` interval of N(0, 1)."""
    return NormalDist().inv_cdf((1.0 + level) / 2.0)


def gaussian_crps(z: np.ndarray, sigma: np.ndarray) -> np.ndarray:
    """CRPS of ``N(mu, sigma^2)`` at ``y`` with ``z = (y - mu) / sigma`` in closed form
    (Gneiting & Raftery 2007, eq. 21): ``sigma (z (2 Phi(z) - 1) + 2 phi(z) - 1/sqrt(pi))``."""
    shape = z * (2.0 * standard_normal_cdf(z) - 1.0) + 2.0 * standard_normal_pdf(z)
    return sigma * (shape - 1.0 / math.sqrt(math.pi))


def _ok_rows(status: np.ndarray, n_trajectories: int) -> np.ndarray:
    """The mask of trajectories whose ``status`` is "ok"."""
    status = np.asarray(status)
    if status.shape != (n_trajectories,):
        raise ValueError(f"status must have shape ({n_trajectories},), got {status.shape}")
    return status == "ok"


def _per_trajectory(values: np.ndarray) -> np.ndarray:
    """The mean of ``values`` ``(b, F, C)`` over frames and coordinates."""
    return np.asarray(values, dtype=float).mean(axis=(1, 2))


def _scattered(good: np.ndarray, metrics: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """:data:`CALIBRATION_METRICS` (then the other ``metrics``) over all trajectories: the
    values of ``metrics`` in the ``good`` rows, NaN elsewhere or if ``metrics`` lacks one."""
    names = [*CALIBRATION_METRICS, *(name for name in metrics if name not in CALIBRATION_METRICS)]
    out = {}
    for name in names:
        out[name] = np.full(good.shape, np.nan)
        if name in metrics:
            out[name][good] = metrics[name]
    return out


def calibration(
    mean: np.ndarray, variance: np.ndarray, truth: np.ndarray, status: np.ndarray
) -> dict[str, np.ndarray]:
    """Calibration of Gaussian predictions ``N(mean, variance)`` of ``truth`` ``(B, F, C)``
    (``mean``, ``variance`` broadcast; ``variance`` floored at :data:`MIN_VARIANCE`) per
    trajectory: the coverage of the central interval of each of :data:`LEVELS` (calibrated:
    the level), the mean width of the 50 % and 95 % intervals (m), the mean negative
    log-likelihood and CRPS (m, :func:`gaussian_crps`) per coordinate; ``band_95`` is NaN
    (a pointwise Gaussian has no simultaneous band). NaN (not computed) unless "ok"."""
    truth = np.asarray(truth, dtype=float)
    good = _ok_rows(status, truth.shape[0])
    mean = np.broadcast_to(np.asarray(mean, dtype=float), truth.shape)[good]
    variance = np.broadcast_to(np.asarray(variance, dtype=float), truth.shape)[good]
    with np.errstate(invalid="ignore", over="ignore"):  # an "ok" row should be finite
        variance = np.maximum(variance, MIN_VARIANCE)
        sigma = np.sqrt(variance)
        z = (truth[good] - mean) / sigma
        metrics = {
            coverage_metric(level): _per_trajectory(np.abs(z) <= central_half_width(level))
            for level in LEVELS
        }
        for level in WIDTH_LEVELS:
            metrics[width_metric(level)] = _per_trajectory(2 * central_half_width(level) * sigma)
        metrics["nll"] = _per_trajectory(0.5 * (np.log(2.0 * np.pi * variance) + z**2))
        metrics["crps"] = _per_trajectory(gaussian_crps(z, sigma))
    return _scattered(good, metrics)


@dataclass(frozen=True, eq=False)
class ConformalBands:
    """Split conformal quantiles of normalised scores from a calibration set
    (:func:`conformal_bands`): ``quantiles[l, f]`` is the score quantile of ``levels[l]``
    at predicted frame ``f`` (``inf``: too few calibration scores for that level),
    ``band`` that of the whole trajectory's maximum score at :data:`BAND_LEVEL`, and
    ``n_calibration`` the number of calibration trajectories used."""

    levels: tuple[float, ...]
    quantiles: np.ndarray
    band: float
    n_calibration: int


def conformal_rank(n: int, level: float) -> int:
    """``ceil((n + 1) level)``: the rank of the split conformal quantile of ``n`` scores
    (Angelopoulos & Bates 2021, "A gentle introduction to conformal prediction"), computed
    exactly from the decimal ``level`` (``100 * 0.07`` is not 7 in floating point)."""
    return math.ceil((n + 1) * Fraction(str(float(level))))


def conformal_quantile(sorted_scores: np.ndarray, level: float) -> np.ndarray:
    """The ``conformal_rank(n, level)``-th smallest of the ``n`` scores of the last axis of
    ``sorted_scores`` (sorted along it); ``inf`` if that rank exceeds ``n``."""
    n = sorted_scores.shape[-1]
    rank = conformal_rank(n, level)
    if rank > n:
        return np.full(sorted_scores.shape[:-1], np.inf)
    return sorted_scores[..., rank - 1]


def _validated(
    mean: np.ndarray, scale: np.ndarray, truth: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``mean``, ``scale`` (broadcast), ``truth``: float, one shape ``(N, F >= 1, C >= 1)``."""
    truth, mean = np.asarray(truth, dtype=float), np.asarray(mean, dtype=float)
    if truth.ndim != 3 or 0 in truth.shape[1:]:
        raise ValueError(f"truth must be (trajectories, frames >= 1, coordinates >= 1), got "
                         f"shape {truth.shape}")  # fmt: skip
    if mean.shape != truth.shape:
        raise ValueError(f"mean must have truth's shape {truth.shape}, got {mean.shape}")
    try:
        scale = np.broadcast_to(np.asarray(scale, dtype=float), truth.shape)
    except ValueError:
        raise ValueError(f"scale must broadcast to truth's shape {truth.shape}, got "
                         f"{np.shape(scale)}") from None  # fmt: skip
    return mean, scale, truth


def normalised_scores(mean: np.ndarray, scale: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """The conformal scores ``|truth - mean| / scale``; ValueError if a scale is not > 0."""
    if np.any(scale <= 0):
        raise ValueError("scale must be > 0 (the normalisation sigma; 1 without a spread)")
    return np.abs(truth - mean) / scale


def conformal_bands(
    mean: np.ndarray, scale: np.ndarray, truth: np.ndarray, levels: Sequence[float] = LEVELS
) -> ConformalBands:
    """Split conformal quantiles from calibration predictions ``mean`` of ``truth`` ``(N, F,
    C)`` normalised by ``scale`` (broadcasts; > 0) for every level of ``levels``: per
    predicted frame, :func:`conformal_quantile` of the scores of that frame pooled over the
    calibration trajectories and coordinates, and for the whole-trajectory band, of the
    trajectories' maximum scores at :data:`BAND_LEVEL`. Trajectories with a non-finite
    value in ``mean``, ``scale`` or ``truth`` are left out."""
    mean, scale, truth = _validated(mean, scale, truth)
    levels = tuple(float(level) for level in levels)
    if not levels or not all(0.0 < level < 1.0 for level in levels):
        raise ValueError(f"levels must be a non-empty sequence in (0, 1), got {levels}")
    used = np.all(np.isfinite(mean) & np.isfinite(scale) & np.isfinite(truth), axis=(1, 2))
    if not used.any():
        raise ValueError(f"conformal_bands needs at least one calibration trajectory with "
                         f"finite mean, scale and truth; got none of {len(truth)}")  # fmt: skip
    scores = normalised_scores(mean[used], scale[used], truth[used])
    n_frames = scores.shape[1]
    pooled = np.sort(scores.transpose(1, 0, 2).reshape(n_frames, -1), axis=1)
    quantiles = np.stack([conformal_quantile(pooled, level) for level in levels])
    maxima = np.sort(scores.max(axis=(1, 2)))
    band = float(conformal_quantile(maxima, BAND_LEVEL))
    return ConformalBands(levels, quantiles, band, int(used.sum()))


def conformal_metrics(
    bands: ConformalBands,
    mean: np.ndarray,
    scale: np.ndarray,
    truth: np.ndarray,
    status: np.ndarray,
) -> dict[str, np.ndarray]:
    """Calibration of the conformal intervals ``mean +- bands.quantiles[l, f] * scale`` on
    test predictions ``mean`` of ``truth`` ``(B, F, C)``, per trajectory: the coverage of
    every level of ``bands``, the mean width ``2 q scale`` (m) of the 50 % and 95 %
    intervals, and ``band_95``: 1.0 if all of the trajectory lies inside ``mean +- band *
    scale``, else 0.0. ``nll`` and ``crps`` are NaN (the intervals have no density). NaN
    where ``status`` is not "ok"."""
    mean, scale, truth = _validated(mean, scale, truth)
    n_frames = bands.quantiles.shape[1]
    if truth.shape[1] != n_frames:
        raise ValueError(f"the test arrays must have the bands' {n_frames} predicted frames, "
                         f"got {truth.shape[1]}")  # fmt: skip
    good = _ok_rows(status, truth.shape[0])
    with np.errstate(invalid="ignore"):  # an "ok" row should be finite
        scores = normalised_scores(mean[good], scale[good], truth[good])
    metrics = {}
    for level, quantile in zip(bands.levels, bands.quantiles, strict=True):
        metrics[coverage_metric(level)] = _per_trajectory(scores <= quantile[:, None])
        if level in WIDTH_LEVELS:
            metrics[width_metric(level)] = _per_trajectory(2 * quantile[:, None] * scale[good])
    metrics["band_95"] = np.all(scores <= bands.band, axis=(1, 2)).astype(float)
    return _scattered(good, metrics)
