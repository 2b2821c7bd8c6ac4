"""The commands of :mod:`aepromp.cli.results`: plot, generation-gifs, compare-runs."""

from __future__ import annotations

import json
import shutil

import pandas as pd
import pytest
from PIL import Image

from aepromp import cli
from aepromp.plots import LEGIBILITY_KEY
from conftest import CLI_GROUP, Files, run

#: the command-line chain of the session fixtures is built once, on one worker
pytestmark = pytest.mark.xdist_group(CLI_GROUP)


def test_plot_draws_a_figure_and_writes_its_caption(cli_generation: Files, tmp_path):
    tables = [
        f"{name}={cli_generation[key]}"
        for name, key in (
            ("generation", "generation"),
            ("generation_examples", "generation_examples"),
        )
    ]
    settings = {"generation.examples_seed": 0, "figures.poses_per_strip": 4, "action": "A007",
                "data.actions": ["A007", "A038"]}  # fmt: skip
    out = tmp_path / "fig.png"
    run("plot", "fig4_19", *tables, "--settings", json.dumps(settings), "--out", out,
        "--caption", tmp_path / "fig.rst", "--dpi", 40)  # fmt: skip
    image = Image.open(out)
    assert json.loads(image.info[LEGIBILITY_KEY])["min_font_pt"] >= 7
    assert "*throw* (A007)" in (tmp_path / "fig.rst").read_text()


def test_generation_gifs_one_per_generator(cli_generation: Files, tmp_path):
    run("generation-gifs", "--examples", cli_generation["generation_examples"], "--action",
        "A038", "--seed", 0, "--dpi", 20, "--out-dir", tmp_path)  # fmt: skip
    assert sorted(p.name for p in tmp_path.glob("*.gif")) == [
        "joint_promp.gif", "lstm3lr_action_lstm.gif", "lstm3lr_lstm.gif", "promp_lstm.gif",
        "real.gif"]  # fmt: skip


def test_compare_runs_says_equal_or_names_the_table_that_differs(cli_data: Files, tmp_path,
                                                                 capsys):  # fmt: skip
    for name in ("first", "second"):
        (tmp_path / name / "results/data").mkdir(parents=True)
        shutil.copy(cli_data["trajectories"], tmp_path / name / "results/data")
    run("compare-runs", tmp_path / "first", tmp_path / "second")
    assert "are equal" in capsys.readouterr().out
    changed = pd.read_parquet(cli_data["trajectories"])
    changed.loc[0, "spine_base_x"] += 1
    changed.to_parquet(tmp_path / "second/results/data/trajectories.parquet")
    try:
        cli.main(["compare-runs", str(tmp_path / "first"), str(tmp_path / "second")])
    except SystemExit as exit:
        assert exit.code == 1
    assert "1 differ" in capsys.readouterr().out
