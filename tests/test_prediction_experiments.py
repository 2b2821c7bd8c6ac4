"""The prediction protocol, the deterministic baselines and the basis sweep in one space
(:mod:`aepromp.prediction.experiments`, thesis section 4.4), on constructed cases."""

from __future__ import annotations

import numpy as np
import pandas as pd

from aepromp.prediction.calibration import CALIBRATION_METRICS
from aepromp.prediction.cases import encode_cases
from aepromp.prediction.experiments import (
    Sampling,
    evaluate_predictor,
    evaluate_primitive,
    sweep_promp,
    sweep_settings,
)
from aepromp.prediction.predictors import per_length, zero_velocity
from aepromp.spaces import JointSpace
from prediction_cases import (
    ROW_COLUMNS,
    SETTINGS,
    D,
    T,
    run_protocol,
    smooth_trajectory,
    split_table,
)


def test_the_table_has_a_row_per_test_trajectory_fraction_estimate_and_metric() -> None:
    rows, split = run_protocol()
    assert list(rows.columns) == list(ROW_COLUMNS)
    tests = split[split["split"] == "test"]
    per_trajectory = rows[rows["metric"] == "mse"]
    expected = {(s, k, e) for s in tests["sample_id"] for k in (4, 30) for e in ("mean", "sample")}
    assert set(zip(per_trajectory["sample_id"], per_trajectory["observed"],
                   per_trajectory["estimate"], strict=True)) == expected  # fmt: skip
    assert len(per_trajectory) == len(expected)
    assert set(rows["metric"]) == {"mse", "mse_frame", "start_jump", "velocity_jump",
                                   *CALIBRATION_METRICS}  # no latent  # fmt: skip
    for jump in ("start_jump", "velocity_jump"):  # per trajectory, fraction and estimate
        jumps = rows[rows["metric"] == jump]
        assert len(jumps) == len(expected) and (jumps["value"] > 0).all()
    calibration = rows[rows["estimate"] == "predictive"]
    assert set(calibration["metric"]) == set(CALIBRATION_METRICS)
    assert len(calibration) == len(CALIBRATION_METRICS) * len(tests) * 2
    assert (calibration["variant"] == "raw").all() and rows["variant"].notna().sum() == len(
        calibration
    )
    frames = rows[rows["metric"] == "mse_frame"]
    assert (frames["estimate"] == "mean").all()
    counts = frames.groupby(["sample_id", "observed"]).size()
    assert (counts.xs(4, level="observed") == T - 4).all()
    assert sorted(frames.loc[frames["observed"] == 30, "frame"].unique()) == list(range(30, T))
    assert (rows["status"] == "ok").all()
    no_band = (rows["metric"] == "band_95").to_numpy(bool)  # a Gaussian has no simultaneous band
    assert (rows["value"].isna().to_numpy() == no_band).all()
    coverage = calibration.loc[calibration["metric"].str.startswith("coverage"), "value"]
    assert coverage.between(0, 1).all()
    assert set(rows["observed_fraction"]) == {4 / T, 30 / T}
    means = frames.groupby(["sample_id", "observed"])["value"].mean()
    mse = per_trajectory[per_trajectory["estimate"] == "mean"].set_index(["sample_id", "observed"])
    np.testing.assert_allclose(means.sort_index(), mse["value"].sort_index())


def test_posterior_samples_score_worse_than_the_mean_and_are_seeded() -> None:
    rows, _ = run_protocol()
    again, _ = run_protocol()
    pd.testing.assert_frame_equal(rows, again)
    mse = rows[rows["metric"] == "mse"].pivot_table(
        index=["sample_id", "observed"], columns="estimate", values="value"
    )
    assert (mse["sample"] >= mse["mean"]).mean() > 0.8


def test_a_setting_that_cannot_be_fitted_is_recorded_as_failed_and_the_sweep_goes_on() -> None:
    ids, split = split_table({"A001": (4, 2)})
    trajectories = np.random.default_rng(3).normal(size=(len(ids), T, D))
    trajectories[0, 5, 0] = np.nan  # a demonstration with NaN: the ProMP cannot be fitted
    cases = encode_cases(JointSpace(), ids, trajectories, split, [0.08])
    grid = sweep_settings(SETTINGS, {"basis": ["gaussian"], "n_basis": [5], "width": [0.01]})
    rows = sweep_promp(JointSpace(), cases, grid, Sampling(0, 0, 5.0, 30.0))
    assert rows["status"].str.startswith("failed: demos contain NaN").all()
    assert rows["value"].isna().all() and len(rows) == 2  # two test trajectories, one metric
    rows = sweep_promp(JointSpace(), cases, grid, Sampling(2, 0, 5.0, 30.0))
    assert rows["status"].str.startswith("failed").all()
    assert rows.groupby("estimate").size().to_dict() == {"mean": 2, "sample": 2}
    trajectories[0, 5, 0] = 0.0
    cases = encode_cases(JointSpace(), ids, trajectories, split, [0.08])
    grid = sweep_settings(SETTINGS, {"basis": ["gaussian", "vonmises"], "n_basis": [3, 5],
                                     "width": [0.01]})  # fmt: skip
    rows = sweep_promp(JointSpace(), cases, grid, Sampling(0, 0, 5.0, 30.0))
    assert rows.groupby(["promp_basis", "n_basis"]).size().to_dict() == {
        ("gaussian", 3): 2, ("gaussian", 5): 2, ("vonmises", 3): 2, ("vonmises", 5): 2,
    }  # fmt: skip
    assert set(rows["estimate"]) == {"mean"}


def test_the_sweep_samples_like_the_protocol() -> None:
    """The sweep's rows of a setting are the protocol's at that setting and seed."""
    ids, split = split_table({"A007": (5, 3), "A058": (4, 2)})
    rng = np.random.default_rng(2)
    trajectories = smooth_trajectory(rng) + 0.01 * rng.standard_normal((len(ids), T, D))
    cases = encode_cases(JointSpace(), ids, trajectories, split, [0.08, 0.6])
    protocol = evaluate_primitive(JointSpace(), cases, SETTINGS, n_samples=4, seed=0,
                              divergence_m=5.0, fps=30.0)  # fmt: skip
    grid = sweep_settings(SETTINGS, {"basis": [SETTINGS.basis], "n_basis": [SETTINGS.n_basis],
                                     "width": [SETTINGS.width]})  # fmt: skip
    swept = sweep_promp(JointSpace(), cases, grid, Sampling(4, 0, 5.0, 30.0))
    assert swept.groupby("estimate").size().to_dict() == {"mean": 10, "sample": 10}
    assert set(swept["metric"]) == {"mse"} and swept["frame"].isna().all()
    expected = protocol[
        (protocol["metric"] == "mse") & protocol["estimate"].isin(["mean", "sample"])
    ]
    key = ["estimate", "sample_id", "observed"]
    pd.testing.assert_frame_equal(
        swept.sort_values(key).reset_index(drop=True),
        expected.sort_values(key).reset_index(drop=True),
    )
    mse = swept.pivot_table(index=["sample_id", "observed"], columns="estimate", values="value")
    assert (mse["sample"] >= mse["mean"]).mean() > 0.8


def test_a_deterministic_baseline_says_it_has_no_predictive_distribution() -> None:
    ids, split = split_table({"A007": (3, 4)})
    trajectories = np.random.default_rng(6).normal(size=(len(ids), T, D)) * 0.01
    cases = encode_cases(JointSpace(), ids, trajectories, split, [0.08, 0.6])
    rows = evaluate_predictor(
        JointSpace(), cases, per_length(zero_velocity), divergence_m=5.0, fps=30.0
    )
    calibration = rows[rows["estimate"] == "predictive"]
    assert (calibration["status"] == "deterministic").all() and calibration["value"].isna().all()
    assert set(calibration["metric"]) == set(CALIBRATION_METRICS)
    scored = rows[rows["metric"] == "mse"]
    assert (scored["status"] == "ok").all() and scored["promp_basis"].isna().all()
    assert len(scored) == 4 * 2
