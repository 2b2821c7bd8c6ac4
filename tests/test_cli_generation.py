"""The generation commands of :mod:`aepromp.cli.generation` (the ``cli_generation``
fixture), and ``aepromp generate``."""

from __future__ import annotations

import pandas as pd
import pytest
from PIL import Image

from aepromp import cli
from aepromp.frames import bodies_by_sample
from aepromp.generation.corruptions import CORRUPTIONS
from aepromp.models.classifier import load_classifier
from aepromp.tables import (
    CLASSIFIER_ACCURACY,
    CLASSIFIER_HISTORY,
    GENERATION,
    GENERATION_EXAMPLES,
    GENERATION_TIMING,
    METRIC_SENSITIVITY,
)
from conftest import ACTIONS, CLI_GROUP, ROOT, Files, run

#: the command-line chain of the session fixtures is built once, on one worker
pytestmark = pytest.mark.xdist_group(CLI_GROUP)


def test_the_classifier_knows_the_actions(cli_generation: Files):
    assert list(load_classifier(cli_generation["classifier"]).config.actions) == ACTIONS
    history = pd.read_parquet(cli_generation["classifier_history"])
    assert list(history.columns) == list(CLASSIFIER_HISTORY.columns)
    assert history["epoch"].tolist() == [1, 2]
    accuracy = pd.read_parquet(cli_generation["classifier_accuracy"])
    assert list(accuracy.columns) == list(CLASSIFIER_ACCURACY.columns)
    assert set(zip(accuracy["part"], accuracy["metric"], strict=True)) == {
        (p, m) for p in ("fit", "validation", "test") for m in ("accuracy", "saturated")
    }
    assert accuracy["value"].between(0, 1).all() and (accuracy["n"] > 0).all()


def test_the_metric_sensitivity_covers_every_corruption_and_strength(cli_generation: Files):
    table = pd.read_parquet(cli_generation["metric_sensitivity"])
    assert list(table.columns) == list(METRIC_SENSITIVITY.columns)
    assert set(zip(table["corruption"], table["strength"], strict=True)) == {
        (c, float(s)) for c, spec in CORRUPTIONS.items() for s in spec.strengths
    }
    assert set(table["generation_seed"]) == {0, 1}


def test_every_generator_is_measured_and_gathered(cli_generation: Files):
    quality = pd.read_parquet(cli_generation["generation"])
    assert list(quality.columns) == list(GENERATION.columns)
    generators = set(zip(quality["model"], quality["space"], strict=True))
    assert generators == {("lstm", "lstm"), ("lstm3lr", "lstm"), ("lstm3lr_action", "lstm"),
                          ("joint", "joint"), ("real", "real")}  # fmt: skip
    assert set(quality["generation_seed"]) == {0, 1}
    assert set(quality["action"]) == {*ACTIONS, "all"}
    real = quality[(quality["model"] == "real") & (quality["action"] == "all")]
    fid = real[real["metric"] == "fid"]
    assert (fid["mean"] == fid["value"].mean()).all() and (fid["n_values"] == 2).all()
    assert (fid["ci_low"] == fid["value"].min()).all()  # min-max below three values
    examples = pd.read_parquet(cli_generation["generation_examples"])
    assert list(examples.columns) == list(GENERATION_EXAMPLES.columns)
    timing = pd.read_parquet(cli_generation["generation_timing"])
    assert list(timing.columns) == list(GENERATION_TIMING.columns)
    assert set(timing["model"]) == {"joint", "lstm", "lstm3lr", "lstm3lr_action"}


def test_generate_writes_a_gif_and_frames_and_names_the_missing_target(
    cli_generation: Files, monkeypatch, tmp_path, caplog
):
    monkeypatch.chdir(ROOT)  # the repository's config/config.yaml
    base = ["generate", "--run", cli_generation["ae_model"].parent, "--action", "A007", "--n", 3,
            "--configfile", "config/test.yaml"]  # fmt: skip
    data = ["--data", cli_generation["trajectories"].parent]
    run(*base, *data, "--out", tmp_path / "throw.gif")
    assert Image.open(tmp_path / "throw.gif").n_frames == 50
    run(*base, *data, "--out", tmp_path / "throw.parquet")
    bodies = bodies_by_sample(pd.read_parquet(tmp_path / "throw.parquet"))
    assert len(bodies) == 3 and all(len(b[0].frames) == 50 for b in bodies.values())
    code = cli.main([*map(str, base), "--data", str(tmp_path / "none"), "--out", "x.gif"])
    assert code == 2
    assert "trajectories.parquet" in caplog.text and "build it first with" in caplog.text
