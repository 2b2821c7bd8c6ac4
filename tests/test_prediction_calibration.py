"""Calibration of predictive distributions (:mod:`aepromp.prediction.calibration`): the
Gaussian metrics against independent computations, and split conformal prediction against
its finite-sample coverage bounds and exact order statistics."""

from __future__ import annotations

import math
import warnings
from statistics import NormalDist

import numpy as np
import pytest

from aepromp.prediction.calibration import (
    CALIBRATION_METRICS,
    LEVELS,
    ConformalBands,
    calibration,
    conformal_bands,
    conformal_metrics,
    conformal_rank,
    coverage_metric,
)

#: z_{0.75} and z_{0.975} of the standard normal (tables), independent of the module.
Z_75, Z_975 = 0.6744897501960817, 1.959963984540054


def test_metric_names_are_in_the_documented_order() -> None:
    assert coverage_metric(0.95) == "coverage_95" and coverage_metric(0.1) == "coverage_10"
    coverages = [f"coverage_{p}" for p in (10, 20, 30, 40, 50, 60, 70, 80, 90, 95)]
    assert CALIBRATION_METRICS == (*coverages, "width_50", "width_95", "nll", "crps", "band_95")


def test_coverage_of_draws_from_a_known_gaussian_is_nominal() -> None:
    rng = np.random.default_rng(5)
    mean, sd = rng.normal(size=(1, 30, 9)), rng.uniform(0.5, 2.0, size=(1, 30, 9))
    truth = mean + sd * rng.standard_normal((400, 30, 9))
    metrics = calibration(mean, sd**2, truth, np.full(400, "ok"))
    for level in LEVELS:
        assert metrics[coverage_metric(level)].mean() == pytest.approx(level, abs=0.01)
    assert metrics["coverage_95"].mean() == pytest.approx(0.95, abs=0.005)
    expected_nll = np.mean(0.5 * np.log(2 * np.pi * sd**2)) + 0.5
    assert metrics["nll"].mean() == pytest.approx(expected_nll, abs=0.02)
    assert np.isnan(metrics["band_95"]).all()  # a pointwise Gaussian has no band
    narrow = calibration(mean, (sd / 4) ** 2, truth, np.full(400, "ok"))
    assert narrow["coverage_95"].mean() < 0.5 < metrics["coverage_95"].mean()


def test_widths_are_twice_the_normal_quantile_times_sigma() -> None:
    sd = np.array([0.5, 1.0, 2.0, 4.0]).reshape(1, 2, 2)
    truth = np.zeros((3, 2, 2))
    metrics = calibration(np.zeros((3, 2, 2)), sd**2, truth, np.full(3, "ok"))
    np.testing.assert_allclose(metrics["width_50"], 2 * Z_75 * sd.mean(), rtol=1e-12)
    np.testing.assert_allclose(metrics["width_95"], 2 * Z_975 * sd.mean(), rtol=1e-12)


def test_nll_is_minus_the_log_of_the_normal_density() -> None:
    rng = np.random.default_rng(1)
    mean, sd = rng.normal(size=(3, 4, 2)), rng.uniform(0.1, 3.0, size=(3, 4, 2))
    truth = mean + rng.normal(scale=2.0, size=(3, 4, 2))
    nll = [
        np.mean([-math.log(NormalDist(m, s).pdf(y)) for m, s, y in zip(*rows, strict=True)])
        for rows in zip(mean.reshape(3, -1), sd.reshape(3, -1), truth.reshape(3, -1), strict=True)
    ]
    np.testing.assert_allclose(calibration(mean, sd**2, truth, np.full(3, "ok"))["nll"], nll)


def test_crps_matches_monte_carlo_and_numerical_integration() -> None:
    rng = np.random.default_rng(2)
    mu = np.array([0.0, 0.0, 1.0, -2.0, 0.5, 0.0])
    sigma = np.array([1.0, 0.1, 2.0, 0.5, 1.5, 1.0])
    y = mu + sigma * np.array([0.0, 1.0, -0.5, 3.0, 2.0, -1.5])
    crps = calibration(mu[:, None, None], sigma[:, None, None] ** 2, y[:, None, None],
                       np.full(6, "ok"))["crps"]  # fmt: skip
    for m, s, t, value in zip(mu, sigma, y, crps, strict=True):
        x, x_prime = m + s * rng.standard_normal((2, 1_000_000))
        monte_carlo = np.abs(x - t).mean() - 0.5 * np.abs(x - x_prime).mean()
        assert value == pytest.approx(monte_carlo, rel=0.01)
        grid = np.linspace(m - 12 * s, m + 12 * s, 20_001)
        cdf = np.array([NormalDist(m, s).cdf(g) for g in grid])
        integral = np.trapezoid((cdf - (grid >= t)) ** 2, grid)
        assert value == pytest.approx(integral, rel=1e-3)


def test_status_masks_rows_without_warnings() -> None:
    rng = np.random.default_rng(3)
    truth = rng.normal(size=(3, 5, 2))
    mean, variance = truth + 0.1, np.ones((3, 5, 2))
    truth[1, 0], mean[1, 0, 0], mean[1, 1, 1] = np.inf, np.inf, np.nan  # inf - inf
    variance[1, 2, 0], variance[1, 3, 0] = 0.0, -1.0
    status = np.array(["ok", "diverged", "ok"])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        metrics = calibration(mean, variance, truth, status)
    assert tuple(metrics) == CALIBRATION_METRICS
    for name in CALIBRATION_METRICS:
        assert metrics[name].shape == (3,) and np.isnan(metrics[name][1])
        assert np.isfinite(metrics[name][[0, 2]]).all() == (name != "band_95")


def _heavy_tailed(rng: np.random.Generator, n: int, n_frames: int = 5) -> np.ndarray:
    """Truth around a predicted mean 0 with frame-dependent bias and spread, Student-t (3
    degrees of freedom) residuals: exchangeable across trajectories and coordinates."""
    frames = np.arange(n_frames)[None, :, None]
    return 0.3 * frames + (0.5 + frames) * rng.standard_t(3, size=(n, n_frames, 3))


def test_conformal_covers_exchangeable_heavy_tailed_data_within_the_finite_sample_bounds() -> None:
    rng = np.random.default_rng(4)
    n_cal, n_test, repetitions = 40, 40, 400
    scale = np.linspace(1.0, 2.0, 5)[None, :, None]  # wrong, as is the mean 0
    coverage = {level: [] for level in LEVELS}
    band, gaussian_90 = [], []
    for _ in range(repetitions):
        calibration_truth, test_truth = _heavy_tailed(rng, n_cal), _heavy_tailed(rng, n_test)
        bands = conformal_bands(np.zeros_like(calibration_truth), scale, calibration_truth)
        metrics = conformal_metrics(bands, np.zeros_like(test_truth), scale, test_truth,
                                    np.full(n_test, "ok"))  # fmt: skip
        for level in LEVELS:
            coverage[level].append(metrics[coverage_metric(level)].mean())
        band.append(metrics["band_95"].mean())
        gaussian_90.append(calibration(0.0, scale**2, test_truth, np.full(n_test, "ok"))[
            "coverage_90"].mean())  # fmt: skip
    n = n_cal * 3  # pooled scores per frame
    for level in LEVELS:
        assert level - 0.01 <= np.mean(coverage[level]) <= level + 1 / (n + 1) + 0.01, level
    assert 0.95 - 0.01 <= np.mean(band) <= 0.95 + 1 / (n_cal + 1) + 0.01
    assert abs(np.mean(gaussian_90) - 0.9) > 0.1  # the data do fool the Gaussian


def test_conformal_quantile_is_the_exact_order_statistic() -> None:
    truth = np.array([0.6, -0.2, 0.8, -0.4, np.nan]).reshape(5, 1, 1)  # scores / 2: .3 .1 .4 .2
    levels = (0.2, 0.5, 0.6, 0.8, 0.9)  # ranks ceil(5 l): 1, 3, 3, 4, 5 > 4
    bands = conformal_bands(np.zeros_like(truth), 2.0, truth, levels)
    assert bands.n_calibration == 4 and bands.levels == levels
    np.testing.assert_array_equal(bands.quantiles[:, 0], [0.1, 0.3, 0.3, 0.4, np.inf])
    assert bands.band == np.inf  # rank ceil(5 * 0.95) = 5 > 4 trajectories
    frames = np.array([[[0.3, 0.1], [3.0, 1.0]], [[0.4, 0.2], [4.0, 2.0]]])  # (N, F, C)
    pooled = conformal_bands(np.zeros_like(frames), 1.0, frames, (0.5,))
    np.testing.assert_array_equal(pooled.quantiles, [[0.3, 3.0]])  # per frame, C pooled
    assert conformal_rank(99, 0.07) == 7  # 100 * 0.07 = 7.000000000000001 in floating point
    ranks = np.arange(1.0, 100.0)[::-1].reshape(99, 1, 1)
    assert conformal_bands(np.zeros_like(ranks), 1.0, ranks, (0.07,)).quantiles[0, 0] == 7.0


def test_conformal_band_is_the_order_statistic_of_trajectory_maxima() -> None:
    rng = np.random.default_rng(6)
    maxima = rng.permutation(np.arange(1.0, 40.0))  # 39 trajectories: rank ceil(40 * .95) = 38
    scores = rng.uniform(0.0, 1.0, size=(39, 3, 2)) * maxima[:, None, None]
    scores.reshape(39, -1)[np.arange(39), rng.integers(0, 6, size=39)] = maxima
    signs = rng.choice([-1.0, 1.0], size=scores.shape)
    assert conformal_bands(np.ones_like(scores), 1.0, 1.0 + signs * scores).band == 38.0


def test_conformal_metrics_on_a_hand_made_example() -> None:
    bands = ConformalBands((0.5, 0.95), np.array([[1.0, 2.0], [2.0, np.inf]]), 1.5, 10)
    truth = np.array([[0.4, 0.9], [0.6, -0.2], [np.inf, np.inf]])[:, :, None]  # scores x 2
    mean = np.array([[0.0, 0.0], [0.0, 0.0], [np.inf, np.nan]])[:, :, None]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        metrics = conformal_metrics(bands, mean, 0.5, truth,
                                    np.array(["ok", "ok", "failed"]))  # fmt: skip
    assert tuple(metrics) == CALIBRATION_METRICS
    np.testing.assert_array_equal(metrics["coverage_50"], [1.0, 0.5, np.nan])
    np.testing.assert_array_equal(metrics["coverage_95"], [1.0, 1.0, np.nan])
    np.testing.assert_array_equal(metrics["width_50"], [1.5, 1.5, np.nan])
    np.testing.assert_array_equal(metrics["width_95"], [np.inf, np.inf, np.nan])
    np.testing.assert_array_equal(metrics["band_95"], [0.0, 1.0, np.nan])
    for name in ("coverage_10", "nll", "crps"):
        assert np.isnan(metrics[name]).all()


def test_bad_inputs_raise_clear_errors() -> None:
    ok = np.zeros((4, 2, 3))
    with pytest.raises(ValueError, match=r"mean must have truth's shape \(4, 2, 3\)"):
        conformal_bands(np.zeros((4, 2, 2)), 1.0, ok)
    with pytest.raises(ValueError, match="scale must broadcast to truth's shape"):
        conformal_bands(ok, np.ones(2), ok)
    with pytest.raises(ValueError, match=r"truth must be \(trajectories, frames"):
        conformal_bands(ok[0], 1.0, ok[0])
    with pytest.raises(ValueError, match="at least one calibration trajectory"):
        conformal_bands(ok, 1.0, np.full_like(ok, np.nan))
    with pytest.raises(ValueError, match="at least one calibration trajectory"):
        conformal_bands(ok[:0], 1.0, ok[:0])
    with pytest.raises(ValueError, match=r"scale must be > 0"):
        conformal_bands(ok, 0.0, ok)
    with pytest.raises(ValueError, match=r"levels must be a non-empty sequence in \(0, 1\)"):
        conformal_bands(ok, 1.0, ok, (0.5, 1.0))
    bands = conformal_bands(ok, 1.0, ok)
    with pytest.raises(ValueError, match="the bands' 2 predicted frames, got 3"):
        conformal_metrics(bands, ok[:, :1].repeat(3, 1), 1.0, ok[:, :1].repeat(3, 1),
                          np.full(4, "ok"))  # fmt: skip
    with pytest.raises(ValueError, match=r"status must have shape \(4,\)"):
        conformal_metrics(bands, ok, 1.0, ok, np.full(3, "ok"))
