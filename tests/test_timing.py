"""Prediction and generation timing (:mod:`aepromp.timing`, thesis figures 4.8 and 4.18)."""

from __future__ import annotations

import time

import numpy as np
import pandas as pd
import pytest
import torch

from aepromp.models.baselines import BaselineConfig, build_baseline
from aepromp.spaces import JointSpace, PrompSettings
from aepromp.tables import COORD_COLUMNS, GENERATION_TIMING, PREDICTION_TIMING
from aepromp.timing import (
    generation_timing_table,
    prediction_timing_table,
    time_predictions,
    timed_predictors,
)
from prediction_cases import split_table

PROMP = {"basis": "gaussian", "n_basis": 5, "width": 0.01, "noise": 1e-4, "shrinkage": 1e-3,
         "ridge": 1e-6}  # fmt: skip


def _trajectories(ids: list[str], n_frames: int = 20) -> pd.DataFrame:
    """A trajectories table: smooth motions of the 75 coordinates with a little noise."""
    rng = np.random.default_rng(4)
    t = np.linspace(0, 1, n_frames)[:, None]
    base = 0.3 * np.sin(np.pi * t * rng.uniform(0.8, 1.2, 75))
    rows = [pd.DataFrame(base + 0.01 * rng.standard_normal(base.shape), columns=COORD_COLUMNS)
            .assign(sample_id=s, frame=np.arange(n_frames)) for s in ids]  # fmt: skip
    return pd.concat(rows, ignore_index=True)


def test_the_timing_harness_gives_per_trajectory_batches() -> None:
    def slow_predictor(observed: np.ndarray) -> np.ndarray:  # a fixed cost per call
        time.sleep(0.003)
        return np.zeros((len(observed), 6, 4))

    rows = time_predictions({"slow": (JointSpace(), slow_predictor, 4)}, np.zeros((20, 10, 4)),
                            warmup=1, repeats=3)["slow"]  # fmt: skip
    by_mode = {row["mode"]: row for row in rows}
    assert by_mode["single"]["seconds"] >= 0.0029 and by_mode["single"]["n_trajectories"] == 1
    assert by_mode["batched"]["n_trajectories"] == 20
    assert 0 < by_mode["batched"]["seconds"] < by_mode["single"]["seconds"] / 5


def test_the_full_path_conditions_and_samples_on_every_call_the_cached_map_gives_the_mean() -> None:
    rng = np.random.default_rng(0)
    demos = np.cumsum(rng.normal(size=(6, 20, 3)), axis=1) * 0.05
    promp = PrompSettings(**PROMP).fit(demos)
    observed = demos[:2, :4] + 0.01
    predictors = timed_predictors(
        {"promp": (promp, PROMP["noise"], torch.Generator().manual_seed(0))}, {}, 4, 20
    )
    assert set(predictors) == {
        ("promp", "full"),
        ("promp", "cached"),
        ("zero_velocity", "full"),
        ("constant_velocity", "full"),
    }
    mean = promp.condition(observed, noise=PROMP["noise"], T=20).mean(20).numpy()[:, 4:]
    np.testing.assert_allclose(predictors[("promp", "cached")](observed), mean, atol=1e-9)
    first, second = (predictors[("promp", "full")](observed) for _ in range(2))
    assert first.shape == mean.shape and not np.allclose(first, second)  # a new draw each call
    assert np.abs(first - mean).max() < 1.0  # a posterior draw, near the posterior mean


def test_the_timing_table_has_the_promp_on_both_paths_and_the_baselines_on_the_full_one() -> None:
    ids, split = split_table({"A007": (5, 2)})
    prediction = {"observed": [0.2], "seed": 0,
                  "timing": {"warmup": 0, "repeats": 2, "reference_repeats": 0}}  # fmt: skip
    table = prediction_timing_table([(JointSpace(), {})], _trajectories(ids), split, PROMP,
                                    prediction, threads=1)  # fmt: skip
    assert list(table.columns) == list(PREDICTION_TIMING.columns)
    paths = table.groupby("method")["path"].unique().map(sorted).to_dict()
    assert paths == {"promp": ["cached", "full"], "zero_velocity": ["full"],
                     "constant_velocity": ["full"]}  # fmt: skip
    assert len(table) == 4 * 2 and (table["seconds"] > 0).all()  # 4 predictors x 2 modes
    assert set(table["observed"]) == {4}
    primitives = {"run": ["promp", "prodmp", "dmp"], "prodmp": {"n_basis": 5},
                  "dmp": {"n_basis": 5}}  # fmt: skip
    every = prediction_timing_table([(JointSpace(), {})], _trajectories(ids), split, PROMP,
                                    prediction, threads=1, primitives=primitives)  # fmt: skip
    paths = every.groupby("method")["path"].unique().map(sorted).to_dict()
    assert paths["prodmp"] == paths["dmp"] == paths["promp"] == ["cached", "full"]
    assert len(every) == 8 * 2  # 3 primitives x 2 paths + 2 velocity baselines, 2 modes


def test_timing_refuses_the_action_conditioned_lstm3lr_as_a_predictor() -> None:
    promp = PrompSettings(**PROMP).fit(np.zeros((3, 20, 4)) + np.arange(20)[None, :, None])
    model = build_baseline(BaselineConfig("lstm3lr_action", latent=4, actions=("A007",)))
    with pytest.raises(ValueError, match="not prediction baselines"):
        timed_predictors({"promp": (promp, PROMP["noise"], torch.Generator())},
                         {"lstm3lr_action": model}, 4, 20)  # fmt: skip


def test_generation_timing_times_both_lstm3lr_baselines_of_a_space() -> None:
    ids, split = split_table({"A007": (5, 2), "A023": (5, 2)})
    split = split.assign(validation=False)
    trajectories = _trajectories(ids)
    torch.manual_seed(0)
    learned = {
        "lstm3lr": build_baseline(BaselineConfig("lstm3lr", latent=75, hidden=4, layers=1)),
        "lstm3lr_action": build_baseline(BaselineConfig(
            "lstm3lr_action", latent=75, hidden=4, layers=1, actions=("A007", "A023"))),
    }  # fmt: skip
    generation = {"joint_promp": {"basis": "gaussian", "n_basis": 5, "width": 0.05},
                  "n_samples": 3, "timing": {"warmup": 0, "repeats": 2}}  # fmt: skip
    table = generation_timing_table([(JointSpace(), learned)], trajectories, split, PROMP,
                                    generation, threads=1)  # fmt: skip
    assert list(table.columns) == list(GENERATION_TIMING.columns)
    assert set(table["model"]) == {"joint", "lstm3lr", "lstm3lr_action"}
    assert (table["seconds"] > 0).all()
