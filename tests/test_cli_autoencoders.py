"""The autoencoder commands of :mod:`aepromp.cli.autoencoders` (the ``cli_ae`` fixture)."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from aepromp.models.autoencoders import load_model
from aepromp.tables import AE_GRID, AE_HISTORY, AE_LATENT2D, AE_METRICS, AE_RUNS
from conftest import CLI_GROUP, LATENT2D_RUN, RUN, Files

#: the command-line chain of the session fixtures is built once, on one worker
pytestmark = pytest.mark.xdist_group(CLI_GROUP)


def test_train_ae_writes_the_model_beside_its_config_and_tables_of_its_run(cli_ae: Files):
    model = load_model(cli_ae["ae_model"])
    assert model.config.model == RUN["model"] and model.config.latent == RUN["latent"]
    assert json.loads(cli_ae["ae_model"].with_suffix(".json").read_text())["hidden"] == 8
    metrics = pd.read_parquet(cli_ae["ae_metrics"])
    AE_METRICS.require(metrics)
    assert (metrics[list(RUN)] == pd.Series(RUN)).all(axis=None)
    assert set(metrics["metric"]) >= {"mse", "mse_first", "mse_frame", "rmse_mm"}
    # the LSTM decoder starts from a random state, the linear one has none (thesis 4.4.7)
    spreads = [pd.read_parquet(cli_ae[f"{name}_metrics"]).set_index("metric").loc[
        "decode_spread", "value"] for name in ("ae", "ae2d")]  # fmt: skip
    assert spreads[0] > 0 and spreads[1] == 0
    history = pd.read_parquet(cli_ae["ae_history"])
    AE_HISTORY.require(history)
    assert history["epoch"].tolist() == [1]


def test_gather_ae_concatenates_the_runs_and_lists_the_experiments(cli_ae: Files):
    grid = pd.read_parquet(cli_ae["ae_grid"])
    assert list(grid.columns) == list(AE_GRID.columns)
    assert sorted(grid["model"].unique()) == sorted({RUN["model"], LATENT2D_RUN["model"]})
    runs = pd.read_parquet(cli_ae["ae_runs"])
    assert list(runs.columns) == list(AE_RUNS.columns)
    assert {"main", "latent2d", "kl"} <= set(runs["experiment"])


def test_encode_latent2d_encodes_the_asked_test_trajectories(cli_ae: Files):
    latent = pd.read_parquet(cli_ae["latent2d"])
    assert list(latent.columns) == list(AE_LATENT2D.columns)
    assert set(latent["action"]) == {"A038"} and latent["sample_id"].nunique() <= 2
    assert (latent.groupby("sample_id").size() == 50).all()
