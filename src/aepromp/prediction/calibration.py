"""Calibration of a Gaussian predictive distribution: coverage of its central intervals and
the negative log-likelihood of the truth (not in the thesis; the motion-forecasting
literature's check of a predicted distribution)."""

from __future__ import annotations

from statistics import NormalDist

import numpy as np

#: Calibration metrics of a predictive distribution (a deterministic predictor has none).
CALIBRATION_METRICS = ("coverage_50", "coverage_95", "nll")


#: Half-widths of the central 50 % and 95 % intervals of a standard normal.
_HALF_WIDTH = {
    "coverage_50": NormalDist().inv_cdf(0.75),
    "coverage_95": NormalDist().inv_cdf(0.975),
}


#: Smallest predictive variance (m^2): a point mass would make the likelihood infinite.
MIN_VARIANCE = 1e-12


def calibration(
    mean: np.ndarray, variance: np.ndarray, truth: np.ndarray, status: np.ndarray
) -> dict[str, np.ndarray]:
    """Calibration of Gaussian predictions ``N(mean, variance)`` of ``truth`` ``(B, F, C)``
    (``variance`` broadcasts, floored at :data:`MIN_VARIANCE`), per trajectory: the fraction
    of true coordinates inside the central 50 % and 95 % intervals (a calibrated predictor
    gives 0.50 and 0.95) and the mean negative log-likelihood of the truth per coordinate.
    NaN where ``status`` is not "ok"."""
    variance = np.maximum(np.broadcast_to(variance, np.shape(truth)), MIN_VARIANCE)
    with np.errstate(invalid="ignore", over="ignore"):
        z = np.abs(np.asarray(truth) - mean) / np.sqrt(variance)
        nll = 0.5 * (np.log(2.0 * np.pi * variance) + z**2)
    metrics = {name: (z <= half).mean(axis=(1, 2)) for name, half in _HALF_WIDTH.items()}
    metrics["nll"] = nll.mean(axis=(1, 2))
    bad = np.asarray(status) != "ok"
    return {name: np.where(bad, np.nan, values) for name, values in metrics.items()}
