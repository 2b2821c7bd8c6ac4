"""Calibration of a Gaussian predictive distribution (:mod:`aepromp.prediction.calibration`)."""

from __future__ import annotations

import numpy as np
import pytest

from aepromp.prediction.calibration import calibration


def test_coverage_of_draws_from_a_known_gaussian_is_nominal() -> None:
    rng = np.random.default_rng(5)
    mean, sd = rng.normal(size=(1, 30, 9)), rng.uniform(0.5, 2.0, size=(1, 30, 9))
    truth = mean + sd * rng.standard_normal((400, 30, 9))
    metrics = calibration(mean, sd**2, truth, np.full(400, "ok"))
    assert metrics["coverage_50"].mean() == pytest.approx(0.50, abs=0.01)
    assert metrics["coverage_95"].mean() == pytest.approx(0.95, abs=0.005)
    expected_nll = np.mean(0.5 * np.log(2 * np.pi * sd**2)) + 0.5
    assert metrics["nll"].mean() == pytest.approx(expected_nll, abs=0.02)
    narrow = calibration(mean, (sd / 4) ** 2, truth, np.full(400, "ok"))
    assert narrow["coverage_95"].mean() < 0.5 < metrics["coverage_95"].mean()
    bad = calibration(mean, sd**2, truth[:2], np.array(["ok", "diverged"]))
    assert np.isnan(bad["nll"][1]) and np.isfinite(bad["nll"][0])
