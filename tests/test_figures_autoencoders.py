"""The draw functions of :mod:`aepromp.figures.autoencoders` and their row selection
(:func:`aepromp.figures.select.ae_rows`, :func:`~aepromp.figures.select.latent2d_rows`),
on the tables that the command-line chain wrote (the ``cli_ae`` fixture)."""

from __future__ import annotations

import re

import pandas as pd
import pytest

from aepromp.figures.draw import draw_figure
from aepromp.figures.select import ae_rows, latent2d_rows
from conftest import LATENT2D_RUN, RUN, Files


@pytest.fixture(scope="module")
def tables(cli_ae: Files) -> dict[str, pd.DataFrame]:
    return {"ae_grid": pd.read_parquet(cli_ae["ae_grid"]),
            "ae_runs": pd.read_parquet(cli_ae["ae_runs"]),
            "ae_latent2d": pd.read_parquet(cli_ae["latent2d"])}  # fmt: skip


def test_ae_rows_are_the_metric_of_the_experiments_runs(tables) -> None:
    rows = ae_rows(tables["ae_grid"], tables["ae_runs"], "main", "mse", "fig")
    assert set(rows["model"]) == {RUN["model"]} and set(rows["metric"]) == {"mse"}
    assert rows["joint"].isna().all() and rows["frame"].isna().all()
    frames = ae_rows(tables["ae_grid"], tables["ae_runs"], "latent_hidden", "mse_frame", "fig")
    assert frames["frame"].notna().all() and set(frames["model"]) == {"lstm", "linear"}


@pytest.mark.parametrize(
    ("experiment", "metric", "models", "message"),
    [
        ("main", "nonsense", None, "no rows of experiment 'main' with metric 'nonsense'"),
        ("kl", "mse", ["lstm_vae"], "for model(s) ['lstm_vae']"),
        ("nothing", "mse", None, "no runs of experiment 'nothing' in ae_runs"),
    ],
)
def test_an_empty_selection_names_what_is_missing(tables, experiment, metric, models, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        ae_rows(tables["ae_grid"], tables["ae_runs"], experiment, metric, "fig", models)


def test_latent_rows_by_action_id_or_name(tables) -> None:
    by_id = latent2d_rows(tables["ae_latent2d"], "A038", "fig4_6")
    by_name = latent2d_rows(tables["ae_latent2d"], "salute", "fig4_6")
    pd.testing.assert_frame_equal(by_id, by_name)
    with pytest.raises(ValueError, match=r"no latent rows for action 'A023' \(present: \['A038'\]"):
        latent2d_rows(tables["ae_latent2d"], "A023", "fig4_6")
    with pytest.raises(ValueError, match="lacks column"):
        latent2d_rows(tables["ae_latent2d"].drop(columns="z1"), "A038", "fig4_6")


def test_the_figures_draw_and_their_captions_state_the_runs(tables) -> None:
    _, caption = draw_figure("fig_ae_seeds", tables, {})
    assert "LSTM AE; latent 4, hidden 8, batch 10, 50 frames" in caption and "1 seed" in caption
    _, caption = draw_figure("fig4_2", tables, {})
    assert "latent dimension (x: 2, 4)" in caption and "(Linear AE, LSTM AE)" in caption
    settings = {"action": "A038", "data.actions": ["A007", "A038"]}
    _, caption = draw_figure("fig4_6", tables, settings)
    assert "*salute* (A038)" in caption and f"({LATENT2D_RUN['model'].title()} AE)" in caption
