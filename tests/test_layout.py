"""Every path of ``results/`` (:mod:`aepromp.layout`): the tables by name, the generators' GIFs."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from aepromp.grid import generator_keys
from aepromp.layout import (
    DATA_TABLES,
    RESULT_TABLES,
    compared_tables,
    data_table,
    generator_file,
    gif,
    gif_dir,
    result_table,
)
from aepromp.tables import SCHEMAS


def test_generator_files_name_every_generator_once() -> None:
    keys = generator_keys(["linear", "lstm"], ["lstm"])
    assert keys == [("real", "real"), ("joint", "joint"), ("linear", "linear"), ("lstm", "lstm"),
                    ("lstm3lr", "lstm"), ("lstm3lr_action", "lstm")]  # fmt: skip
    files = [generator_file(*key) for key in keys]
    assert files == ["real", "joint_promp", "promp_linear", "promp_lstm", "lstm3lr_lstm",
                     "lstm3lr_action_lstm"]  # fmt: skip


def test_every_data_and_result_table_path_names_a_declared_schema() -> None:
    assert not set(DATA_TABLES) & set(RESULT_TABLES)
    for name in DATA_TABLES:
        assert name in SCHEMAS
        assert data_table(name) == f"results/data/{name}.parquet"
        assert data_table(name, "elsewhere") == f"elsewhere/{name}.parquet"
    for name in RESULT_TABLES:
        assert name in SCHEMAS
        assert result_table(name) == f"results/tables/{name}.parquet"


def test_a_misspelt_table_is_refused_naming_the_tables() -> None:
    listed = re.escape(", ".join(RESULT_TABLES))
    with pytest.raises(ValueError, match=rf"no table 'predicton' in results/tables; .*{listed}$"):
        result_table("predicton")
    with pytest.raises(ValueError, match=r"no table 'prediction' in results/data; .*trims, split$"):
        data_table("prediction")  # a result table is not a data table


def test_gif_paths_per_generator() -> None:
    keys = generator_keys(["lstm_vae"], ["lstm_vae"])
    gifs = [gif("throw", *key) for key in keys]
    assert gifs == [
        "results/figures/gifs/throw/real.gif",
        "results/figures/gifs/throw/joint_promp.gif",
        "results/figures/gifs/throw/promp_lstm_vae.gif",
        "results/figures/gifs/throw/lstm3lr_lstm_vae.gif",
        "results/figures/gifs/throw/lstm3lr_action_lstm_vae.gif",
    ]
    assert all(path.startswith(gif_dir("throw") + "/") for path in gifs)
    assert gif_dir("hand_waving") == "results/figures/gifs/hand_waving"
    assert gif("salute", "lstm3lr", "linear") == "results/figures/gifs/salute/lstm3lr_linear.gif"


def test_the_compared_tables_are_those_of_the_data_and_tables_folders(tmp_path: Path) -> None:
    files = ("results/data/split.parquet", "results/tables/generation.parquet",
             "results/tables/ae_grid.parquet", "results/ae/run/metrics.parquet")  # fmt: skip
    for relative in files:
        (tmp_path / relative).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / relative).touch()
    assert compared_tables(tmp_path) == [
        "results/data/split.parquet",
        "results/tables/ae_grid.parquet",
        "results/tables/generation.parquet",
    ]
