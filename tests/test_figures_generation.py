"""Tests of the motion-generation figures' row selection (aepromp.figures.select) and draw
functions (aepromp.figures.generation): thesis figures 4.19-4.21 and the quality figure."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from matplotlib.collections import LineCollection
from matplotlib.colors import to_rgb

from aepromp.figures import facts as facts_module
from aepromp.figures import generation as draw
from aepromp.figures.draw import FigureInputs, draw_figure
from aepromp.figures.select import example_rows, generation_rows
from aepromp.plots import sensitivity
from aepromp.skeleton import BONES
from generation_tables import (
    LABELS,
    accuracy_table,
    examples_table,
    motion,
    quality_table,
    sensitivity_rows,
)

SETTINGS = {"generation.examples_seed": 1, "figures.poses_per_strip": 5, "generation.nearest_k": 5}

pytestmark = pytest.mark.usefixtures("close_figures")


def _generators(rows) -> set[tuple[str, str, int]]:
    return set(zip(rows["model"], rows["space"], rows["seed"], strict=True))


# ---------------------------------------------------------------- selection


def test_generation_rows_of_one_ae_seed_are_every_generator_of_its_replicate() -> None:
    table = quality_table()
    rows = generation_rows(table, seed=1)
    assert set(rows["seed"]) == {1}
    assert {"joint", "real", "linear"} <= set(rows["model"])
    assert len(rows) == len(table[table["seed"] == 1])
    assert generation_rows(table).equals(table)


def test_generation_rows_of_one_action() -> None:
    table = quality_table()
    rows = generation_rows(table, action="all")
    assert set(rows["action"]) == {"all"} and len(rows) == len(table) // 2
    both = generation_rows(table, seed=0, action="A007")
    assert set(both["action"]) == {"A007"} and set(both["seed"]) == {0}
    with pytest.raises(ValueError, match=r"no generation rows with action 'all' \(present: \["):
        generation_rows(table[table["action"] != "all"], action="all")
    with pytest.raises(ValueError, match=r"of AE seed 5 \(present: \[0, 1\]\)"):
        generation_rows(table, seed=5)
    with pytest.raises(ValueError, match="lacks column.*'generation_seed'"):
        generation_rows(table.drop(columns="generation_seed"))


def test_example_rows_of_one_action_and_ae_seed() -> None:
    examples = examples_table()
    rows = example_rows(examples, 1, "A008")
    assert set(rows["action"]) == {"A008"}
    assert {(m, s) for m, _, s in _generators(rows)} == {
        ("joint", 1), ("real", 1), ("linear", 1), ("lstm_vae", 1), ("lstm3lr", 1),
    }  # fmt: skip
    with pytest.raises(
        ValueError,
        match=r"no generation_examples rows with action 'A001' "
        r"\(present: \['A007', 'A008'\]\)",
    ):
        example_rows(examples, 1, "A001")
    with pytest.raises(ValueError, match=r"no generation_examples rows of AE seed 5 \(present"):
        example_rows(examples, 5, "A007")
    with pytest.raises(ValueError, match="lacks column.*'sample'"):
        example_rows(examples.drop(columns="sample"), 1, "A007")


# ---------------------------------------------------------------- draw functions


def _inputs(figure: str, action: str | None = None) -> FigureInputs:
    tables = {
        "generation_examples": examples_table(),
        "generation": quality_table(),
        "classifier_accuracy": accuracy_table(),
        "metric_sensitivity": sensitivity_rows(),
    }
    return FigureInputs(figure, tables, SETTINGS, action)


def test_pictures_draw_the_generators_of_the_examples_seed() -> None:
    inputs = _inputs("fig4_19", "A007")
    drawn = draw.pictures(inputs)
    axes = [ax for ax in drawn.figure.axes if ax.get_title(loc="left")]
    assert sorted(ax.get_title(loc="left") for ax in axes) == sorted(LABELS)
    assert drawn.figure.get_suptitle() == "A007 throw: generated motion"
    # every strip of 5 poses; the AE generators' motion that of AE seed 1 (sample 0)
    ax = next(ax for ax in axes if ax.get_title(loc="left") == "ProMP, Linear AE")
    poses = [c for c in ax.collections if isinstance(c, LineCollection)]
    first = motion(seed=10)[0, :, :2]
    np.testing.assert_allclose(poses[0].get_segments(), [first[[a, b]] for a, b in BONES])
    assert len(poses) == 5
    quality = generation_rows(inputs.tables["generation"], 1, "A007")
    examples = example_rows(inputs.tables["generation_examples"], 1, "A007")
    assert drawn.facts == facts_module.generation_picture_facts(examples, quality, 1)
    assert drawn.facts["seed"] == 1 and drawn.facts["n_frames"] == 50


def test_quality_draws_the_rows_of_all_actions() -> None:
    inputs = _inputs("fig_generation_quality")
    drawn = draw.quality(inputs)
    first = drawn.figure.axes[0]
    assert [t.get_text() for t in first.get_yticklabels()] == LABELS[:-1]
    # the A007 rows are left out: 2 AE seeds (replicates) x 2 generation seeds per generator
    assert [len(c.get_offsets()) for c in first.collections[: len(LABELS) - 1]] == [4, 4, 4, 4, 4]
    found = facts_module.generation_quality_facts(inputs.tables["generation"], accuracy_table())
    assert drawn.facts == {**found, "k": 5}
    assert (found["val_accuracy"], found["test_accuracy"]) == ("0.970", "0.950")


def separated(means: dict[str, tuple[float, float, float]]) -> pd.DataFrame:
    """``generation`` summary rows of FID per AE-ProMP model: mean, interval."""
    return pd.DataFrame([
        {"model": m, "space": m, "seed": 0, "generation_seed": 0, "action": "all",
         "metric": "fid", "value": mean, "n": 10, "mean": mean, "ci_low": low, "ci_high": high,
         "n_values": 3} for m, (mean, low, high) in means.items()
    ])  # fmt: skip


def test_the_caption_names_the_best_generator_and_those_it_is_not_separated_from() -> None:
    rows = separated({"linear": (1.0, 0.9, 1.1), "lstm": (1.15, 1.05, 1.3),
                      "lstm_vae": (2.0, 1.8, 2.2)})  # fmt: skip
    text = facts_module.separation_text(rows, "fid", lower=True)
    assert text == "best ProMP, Linear AE 1 [0.9, 1.1]; not separated from it: ProMP, LSTM AE"
    apart = separated({"linear": (1.0, 0.9, 1.1), "lstm_vae": (2.0, 1.8, 2.2)})
    assert facts_module.separation_text(apart, "fid", lower=True).endswith(
        "separated from every other generator")  # fmt: skip
    highest = facts_module.separation_text(apart, "fid", lower=False)
    assert highest.startswith("best ProMP, LSTM VAE 2 [1.8, 2.2]")
    assert facts_module.separation_text(apart, "kid", lower=True) == "not measured"


def test_magnitude_draws_speed_and_range_per_action_and_over_all() -> None:
    table = quality_table(metrics=("mean_speed", "range_of_motion"))
    drawn = draw.magnitude(FigureInputs("fig_generation_magnitude", {"generation": table},
                                        SETTINGS, None))  # fmt: skip
    titles = [ax.get_title() for ax in drawn.figure.axes if ax.axison]
    assert len(titles) == 4
    assert titles[0].startswith("A007 throw: mean joint speed") and titles[1].startswith("mean")
    assert titles[2].startswith("A007 throw: range of motion")
    assert "ProMP, Linear AE" in drawn.facts["range"] and "%" in drawn.facts["speed"]


def test_sensitivity_names_the_metrics_that_do_not_respond() -> None:
    drawn = draw.sensitivity(_inputs("fig_metric_sensitivity"))
    assert "are not monotone: FID to joint_noise" in drawn.facts["failing"]
    assert drawn.facts["failing"].startswith("1 of the ")
    tinted = {ax.get_facecolor()[:3] for ax in drawn.figure.axes}
    assert to_rgb(sensitivity.FAILS) in tinted and to_rgb(sensitivity.RESPONDS) in tinted


def test_picture_caption_through_the_registry() -> None:
    inputs = _inputs("fig4_19")
    settings = {**SETTINGS, "action": "A007", "data.actions": ["A007", "A008"]}
    _, caption = draw_figure("fig4_19", inputs.tables, settings)
    assert caption.startswith(
        "Thesis figure 4.19: generated *throw* (A007) motion of every generator (AE seed 1, "
        "first generation seed), 50 frames"
    )
    assert "Recognised by the classifier (share of this action's generated motions): " in caption
