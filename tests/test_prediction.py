"""The movement-prediction protocol (thesis section 4.4) on constructed cases."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
import pytest
import torch

from aepromp import prediction as pred
from aepromp.timing import median_seconds, time_prediction

T, D = 50, 6
SETTINGS = pred.PrompSettings(n_basis=15, width=2e-3, noise=1e-4)


def smooth_trajectory(rng: np.random.Generator) -> np.ndarray:
    """A smooth (T, D) trajectory with a turning point half way (velocity extrapolates badly)."""
    t = np.linspace(0.0, 1.0, T)[:, None]
    return np.sin(np.pi * t * rng.uniform(0.8, 1.2, D) + rng.uniform(0, 1, D))


def demonstration_case(noise: float, n_demos: int = 25, n_test: int = 6, seed: int = 0):
    """Demonstrations and test trajectories that are one trajectory plus white noise."""
    rng = np.random.default_rng(seed)
    base = smooth_trajectory(rng)
    demos = base + noise * rng.standard_normal((n_demos, T, D))
    test = base + noise * rng.standard_normal((n_test, T, D))
    return base, demos, test


def split_table(actions: dict[str, tuple[int, int]]) -> tuple[list[str], pd.DataFrame]:
    """Sample ids and a split table with (demos, tests) per action."""
    ids, rows = [], []
    for action, (n_demos, n_test) in actions.items():
        for i in range(n_demos + n_test):
            sample_id = f"S001C001P{i + 1:03d}R001{action}"
            ids.append(sample_id)
            rows.append({"sample_id": sample_id, "action": action,
                         "split": "train" if i < n_demos else "test",
                         "promp_demo": i < n_demos})  # fmt: skip
    return ids, pd.DataFrame(rows)


def test_prediction_from_noisy_copies_of_one_trajectory_is_near_the_noise() -> None:
    noise = 0.01
    base, demos, test = demonstration_case(noise)
    promp = SETTINGS.fit(demos)
    space = pred.JointSpace()
    for k in (4, 30):
        prediction = pred.predict(space, pred.promp_predictor(promp, k, T, SETTINGS.noise), test, k)
        to_base = pred.frame_errors(prediction.joints, np.repeat(base[None], len(test), 0), k)
        assert to_base.mean() < (0.5 * noise) ** 2  # the mean of the demos, not their noise
        mse = pred.frame_errors(prediction.joints, test, k).mean()
        assert mse == pytest.approx(noise**2, rel=0.5)
        repeat_last = np.repeat(test[:, k - 1 : k], T, axis=1)
        assert mse < 0.1 * pred.frame_errors(repeat_last, test, k).mean()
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

    result = pred.predict(space, predictor, trajectories, k)
    np.testing.assert_allclose(seen[0], 2.0 * trajectories[:, :k])  # only observed frames
    np.testing.assert_allclose(space.decoded[0], np.concatenate([seen[0], predicted], axis=1))
    scores = pred.score(result, trajectories, space.encode(trajectories), k, divergence_m=5.0)
    np.testing.assert_allclose(scores.mse, 0.01)
    np.testing.assert_allclose(scores.mse_latent, 0.04)
    assert scores.mse_frame.shape == (3, 10 - k) and (scores.status == "ok").all()
    spoilt = RecordingSpace(spoil=2)  # garbage in decoded observed frames is not scored ...
    result = pred.predict(spoilt, predictor, trajectories, k)
    np.testing.assert_allclose(pred.score(result, trajectories, space.encode(trajectories), k,
                                          divergence_m=5e3).mse, 0.01)  # fmt: skip
    # ... but still counts for the divergence detector, which checks the whole sequence
    assert (pred.score(result, trajectories, trajectories, k, 5.0).status == "diverged").all()


def test_the_divergence_detector_tells_nan_far_joints_and_ok_apart() -> None:
    joints = np.zeros((4, 5, 75))
    joints[1, 3, 7] = np.nan
    joints[2, 4, 9:12] = [3.0, 4.0, 0.1]  # 5.0009 m from the origin
    joints[3, 4, 9:12] = [3.0, 3.9, 0.1]  # 4.92 m
    joints[0, 2, 0] = np.inf
    assert pred.prediction_status(joints, 5.0).tolist() == ["nan", "nan", "diverged", "ok"]
    scores = pred.score(pred.Prediction(joints, joints), np.zeros_like(joints),
                        np.zeros_like(joints), 2, 5.0)  # fmt: skip
    assert np.isnan(scores.mse[:3]).all() and np.isfinite(scores.mse[3])
    assert np.isnan(scores.mse_frame[:3]).all()


def run_protocol(n_samples: int = 3) -> tuple[pd.DataFrame, pd.DataFrame]:
    actions = {"A007": (5, 3), "A058": (4, 2)}
    ids, split = split_table(actions)
    rng = np.random.default_rng(2)
    base = smooth_trajectory(rng)
    trajectories = base + 0.01 * rng.standard_normal((len(ids), T, D))
    cases = pred.encode_cases(pred.JointSpace(), ids, trajectories, split, [0.08, 0.6])
    rows = pred.evaluate_promp(pred.JointSpace(), cases, SETTINGS, n_samples=n_samples, seed=0,
                               divergence_m=5.0)  # fmt: skip
    return rows, split


def test_the_table_has_a_row_per_test_trajectory_fraction_estimate_and_metric() -> None:
    rows, split = run_protocol()
    assert list(rows.columns) == list(pred.ROW_COLUMNS)
    tests = split[split["split"] == "test"]
    per_trajectory = rows[rows["metric"] == "mse"]
    expected = {(s, k, e) for s in tests["sample_id"] for k in (4, 30) for e in ("mean", "sample")}
    assert set(zip(per_trajectory["sample_id"], per_trajectory["observed"],
                   per_trajectory["estimate"], strict=True)) == expected  # fmt: skip
    assert len(per_trajectory) == len(expected)
    assert set(rows["metric"]) == {"mse", "mse_frame", *pred.CALIBRATION_METRICS}  # no latent
    calibration = rows[rows["estimate"] == "predictive"]
    assert set(calibration["metric"]) == set(pred.CALIBRATION_METRICS)
    assert len(calibration) == 3 * len(tests) * 2
    frames = rows[rows["metric"] == "mse_frame"]
    assert (frames["estimate"] == "mean").all()
    counts = frames.groupby(["sample_id", "observed"]).size()
    assert (counts.xs(4, level="observed") == T - 4).all()
    assert sorted(frames.loc[frames["observed"] == 30, "frame"].unique()) == list(range(30, T))
    assert (rows["status"] == "ok").all() and rows["value"].notna().all()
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
    cases = pred.encode_cases(pred.JointSpace(), ids, trajectories, split, [0.08])
    grid = pred.sweep_settings(SETTINGS, {"basis": ["gaussian"], "n_basis": [5], "width": [0.01]})
    rows = pred.sweep_promp(pred.JointSpace(), cases, grid, divergence_m=5.0)
    assert rows["status"].str.startswith("failed: demos contain NaN").all()
    assert rows["value"].isna().all() and len(rows) == 2  # two test trajectories, one metric
    trajectories[0, 5, 0] = 0.0
    cases = pred.encode_cases(pred.JointSpace(), ids, trajectories, split, [0.08])
    grid = pred.sweep_settings(SETTINGS, {"basis": ["gaussian", "vonmises"], "n_basis": [3, 5],
                                          "width": [0.01]})  # fmt: skip
    rows = pred.sweep_promp(pred.JointSpace(), cases, grid, divergence_m=5.0)
    assert rows.groupby(["promp_basis", "n_basis"]).size().to_dict() == {
        ("gaussian", 3): 2, ("gaussian", 5): 2, ("vonmises", 3): 2, ("vonmises", 5): 2,
    }  # fmt: skip


def test_keys_and_experiment_labels() -> None:
    rows, _ = run_protocol(n_samples=0)
    run = {"model": "lstm_vae", "latent": 16, "hidden": 60, "batch_size": 10, "seq_len": 50,
           "kl_factor": 1e-6, "init_state": "zeros", "seed": 0}  # fmt: skip
    ae = pred.with_keys(rows, experiment=None, space="lstm_vae", method="promp", run=run, epochs=3)
    joint = pred.with_keys(rows, experiment="main", space="joint", method="promp")
    assert list(ae.columns) == [*pred.KEY_DTYPES, *pred.ROW_COLUMNS]
    assert joint["model"].isna().all() and joint["epochs"].isna().all()
    runs = pd.DataFrame([{"experiment": e, **run} for e in ("main", "kl", "latent_hidden")])
    labelled = pred.label_experiments(pd.concat([ae, joint]), runs, ["main", "kl"])
    counts = labelled.groupby(["experiment", "space"]).size().to_dict()
    assert counts == {("kl", "lstm_vae"): len(rows), ("main", "joint"): len(rows),
                      ("main", "lstm_vae"): len(rows)}  # fmt: skip
    with pytest.raises(ValueError, match="runs that no experiment uses"):
        pred.label_experiments(ae, runs.assign(seed=1), ["main"])


def test_observed_frames_round_the_fractions() -> None:
    assert pred.observed_frames([0.08, 0.6], 50) == [4, 30]
    assert pred.observed_frames([0.001], 50) == [1]
    with pytest.raises(ValueError, match="leave no frame"):
        pred.observed_frames([0.99], 50)


def test_the_timing_harness_gives_medians_and_per_trajectory_batches() -> None:
    assert median_seconds(lambda: time.sleep(0.002), warmup=1, repeats=5) >= 0.0019

    def slow_predictor(observed: np.ndarray) -> np.ndarray:  # a fixed cost per call
        time.sleep(0.003)
        return np.zeros((len(observed), 6, 4))

    rows = time_prediction(pred.JointSpace(), slow_predictor, np.zeros((20, 10, 4)), 4,
                           warmup=1, repeats=3)  # fmt: skip
    by_mode = {row["mode"]: row for row in rows}
    assert by_mode["single"]["seconds"] >= 0.0029 and by_mode["single"]["n_trajectories"] == 1
    assert by_mode["batched"]["n_trajectories"] == 20
    assert 0 < by_mode["batched"]["seconds"] < by_mode["single"]["seconds"] / 5
    with pytest.raises(ValueError, match="repeats >= 1"):
        median_seconds(lambda: None, warmup=0, repeats=0)


def test_the_picture_sample_is_chosen_by_the_seed_among_the_test_samples() -> None:
    _, split = split_table({"A007": (3, 6)})
    tests = set(split.loc[split["split"] == "test", "sample_id"])
    chosen = {pred.choose_sample(split, "A007", seed) for seed in range(20)}
    assert chosen <= tests and len(chosen) > 1
    assert pred.choose_sample(split, "A007", 4) == pred.choose_sample(split, "A007", 4)
    with pytest.raises(ValueError, match="A001 has no test sample"):
        pred.choose_sample(split, "A001", 0)


# ---------------------------------------------------------------- baselines and calibration


def test_the_rollout_feeds_back_its_own_outputs() -> None:
    from aepromp.models.baselines import rollout

    def plus_one(frames, state):  # predicts "the input + 1"
        calls = (state or 0) + 1
        return frames + 1.0, calls

    observed = torch.zeros((2, 3, 1))
    observed[:, :, 0] = torch.tensor([-2.0, -1.0, 0.0])
    frames = rollout(plus_one, observed, 4)
    np.testing.assert_array_equal(frames[:, :, 0].numpy(), [[1, 2, 3, 4]] * 2)


def test_the_residual_gru_is_zero_velocity_at_zero_weights() -> None:
    from aepromp.models.baselines import BaselineConfig, build_baseline

    model = build_baseline(BaselineConfig("gru", latent=3, hidden=5, layers=1))
    torch.nn.init.zeros_(model.head.weight)
    torch.nn.init.zeros_(model.head.bias)
    observed = np.random.default_rng(4).normal(size=(2, 4, 3))
    predicted = pred.learned_predictor(model, 10)(observed)
    still = pred.zero_velocity(10)(observed)
    np.testing.assert_allclose(predicted, still, atol=1e-6)
    assert predicted.shape == (2, 6, 3)


def test_velocity_baselines_on_a_straight_line() -> None:
    velocity = np.array([0.1, -0.2, 0.05])
    line = np.arange(12)[None, :, None] * velocity + np.array([1.0, 2.0, 3.0])
    k = 5
    straight = pred.constant_velocity(12)(line[:, :k])
    np.testing.assert_allclose(straight, line[:, k:], atol=1e-12)  # exact up to rounding
    still = pred.zero_velocity(12)(line[:, :k])
    lag = np.arange(1, 12 - k + 1)[None, :, None] * velocity  # i steps behind: i * velocity
    np.testing.assert_allclose(line[:, k:] - still, lag)
    np.testing.assert_array_equal(pred.constant_velocity(12)(line[:, :1]),
                                  pred.zero_velocity(12)(line[:, :1]))  # fmt: skip


def test_coverage_of_draws_from_a_known_gaussian_is_nominal() -> None:
    rng = np.random.default_rng(5)
    mean, sd = rng.normal(size=(1, 30, 9)), rng.uniform(0.5, 2.0, size=(1, 30, 9))
    truth = mean + sd * rng.standard_normal((400, 30, 9))
    metrics = pred.calibration(mean, sd**2, truth, np.full(400, "ok"))
    assert metrics["coverage_50"].mean() == pytest.approx(0.50, abs=0.01)
    assert metrics["coverage_95"].mean() == pytest.approx(0.95, abs=0.005)
    expected_nll = np.mean(0.5 * np.log(2 * np.pi * sd**2)) + 0.5
    assert metrics["nll"].mean() == pytest.approx(expected_nll, abs=0.02)
    narrow = pred.calibration(mean, (sd / 4) ** 2, truth, np.full(400, "ok"))
    assert narrow["coverage_95"].mean() < 0.5 < metrics["coverage_95"].mean()
    bad = pred.calibration(mean, sd**2, truth[:2], np.array(["ok", "diverged"]))
    assert np.isnan(bad["nll"][1]) and np.isfinite(bad["nll"][0])


def test_a_deterministic_baseline_says_it_has_no_predictive_distribution() -> None:
    ids, split = split_table({"A007": (3, 4)})
    trajectories = np.random.default_rng(6).normal(size=(len(ids), T, D)) * 0.01
    cases = pred.encode_cases(pred.JointSpace(), ids, trajectories, split, [0.08, 0.6])
    rows = pred.evaluate_predictor(pred.JointSpace(), cases, pred.zero_velocity, divergence_m=5.0)
    calibration = rows[rows["estimate"] == "predictive"]
    assert (calibration["status"] == "deterministic").all() and calibration["value"].isna().all()
    assert set(calibration["metric"]) == set(pred.CALIBRATION_METRICS)
    scored = rows[rows["metric"] == "mse"]
    assert (scored["status"] == "ok").all() and scored["promp_basis"].isna().all()
    assert len(scored) == 4 * 2


def test_baseline_training_is_deterministic_for_a_seed_and_learns() -> None:
    from aepromp.models.baselines import BaselineConfig
    from aepromp.train import TrainConfig, train_baseline

    t = np.linspace(0, 2 * np.pi, 20)
    phases = np.random.default_rng(7).uniform(0, 2 * np.pi, size=(24, 1))
    latent = np.stack([np.sin(t + phases), np.cos(t + phases)], axis=-1).astype(np.float32)
    config = BaselineConfig("lstm3lr", latent=2, hidden=16, layers=3)
    settings = TrainConfig(epochs=30, lr=0.01, batch_size=8, seq_len=20, seed=3)
    first, again = (train_baseline(config, settings, latent, progress=False) for _ in range(2))
    for a, b in zip(first.model.state_dict().values(), again.model.state_dict().values(),
                    strict=True):  # fmt: skip
        assert torch.equal(a, b)
    pd.testing.assert_frame_equal(first.history.drop(columns="seconds"),
                                  again.history.drop(columns="seconds"))  # fmt: skip
    history = first.history["train_mse"]
    assert history.iloc[-1] < 0.2 * history.iloc[0]
    other = train_baseline(
        config, TrainConfig(epochs=1, seed=4, seq_len=20), latent, progress=False
    )
    assert not torch.equal(next(iter(other.model.state_dict().values())),
                           next(iter(first.model.state_dict().values())))  # fmt: skip
