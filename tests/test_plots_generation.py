"""Tests of the motion-generation plots: the pose strips of thesis figures 4.19-4.21 and the
quality figure (the tables' builders: tests/generation_tables.py)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from matplotlib.colors import to_rgba

from aepromp.generation.metrics import METRICS
from aepromp.names import METRIC_BETTER, METRIC_NAMES
from aepromp.plots import generation as gen
from aepromp.plots import legibility, legibility_problems
from aepromp.plots.skeleton import strips_figure
from aepromp.plots.style import GROUND_TRUTH_COLOR
from aepromp.skeleton import N_JOINTS
from generation_tables import GENERATORS, LABELS, N_FRAMES, examples_table, motion, quality_table

#: The metrics the quality figure draws.
DRAWN = [m for m in METRICS if m not in gen.NOT_DRAWN]

AE_MODELS = ["linear", "rnn", "lstm", "lstm_vae", "lstm_ae_linear", "lstm_vae_linear"]
# the largest realistic design: the joint space, six AE-ProMPs and six LSTM-3LRs (13
# generators) beside real motion
ALL_GENERATORS = [
    ("joint", "joint"),
    *((m, m) for m in AE_MODELS),
    *(("lstm3lr", m) for m in AE_MODELS),
    ("real", "real"),
]

pytestmark = pytest.mark.usefixtures("close_figures")


def _all(table: pd.DataFrame) -> pd.DataFrame:
    return table[table["action"] == "all"]


def _one(examples: pd.DataFrame, action: str = "A007", seed: int = 0) -> pd.DataFrame:
    """The rows of ``action`` at AE seed ``seed`` (as figures.select.example_rows)."""
    chosen = (examples["seed"] == seed) | examples["model"].isin(["joint", "real"])
    return examples[chosen & (examples["action"] == action)]


# ---------------------------------------------------------------- figures 4.19-4.21


def test_example_strips() -> None:
    rows = examples_table()
    strips = gen.example_strips(_one(rows))
    assert [s.title for s in strips] == [LABELS[-1], *LABELS[:-1]]  # real motion first
    assert strips[0].color == GROUND_TRUTH_COLOR
    colours = {to_rgba(s.color) for s in strips}
    assert len(colours) == len(GENERATORS)
    assert all(s.observed == 0 for s in strips)  # generated from nothing: no observed frame
    for strip in strips:
        assert strip.joints.shape == (N_FRAMES, N_JOINTS, 3)
    # the lowest sample: sample 0's motion, not sample 1's
    np.testing.assert_allclose(strips[1].joints, motion(seed=0))


def test_example_strips_take_the_lowest_seed_and_sample() -> None:
    rows = examples_table(actions=("A007",))
    rows = rows[~((rows["seed"] == 0) & (rows["model"] == "linear"))]  # linear: AE seed 1 only
    rows = rows[rows["sample"] == 1]
    strips = {s.title: s for s in gen.example_strips(rows)}
    np.testing.assert_allclose(strips["ProMP, Linear AE"].joints, motion(seed=1 + 10))
    np.testing.assert_allclose(strips["ProMP, LSTM VAE"].joints, motion(seed=1))


def test_example_strips_without_real_motion() -> None:
    rows = _one(examples_table(), "A008")
    strips = gen.example_strips(rows[rows["model"] != "real"])
    assert [s.title for s in strips] == LABELS[:-1]


def test_example_strips_reject_bad_rows() -> None:
    rows = _one(examples_table())
    with pytest.raises(ValueError, match="lacks column.*'sample'"):
        gen.example_strips(rows.drop(columns="sample"))
    with pytest.raises(ValueError, match="lacks column"):
        gen.example_strips(pd.DataFrame())
    with pytest.raises(ValueError, match="no generation_examples rows"):
        gen.example_strips(rows.iloc[:0])
    with pytest.raises(ValueError, match=r"one action expected.*\['A007', 'A008'\]"):
        gen.example_strips(examples_table())
    gap = rows[~((rows["model"] == "joint") & (rows["frame"] == 10))]
    with pytest.raises(ValueError, match="'joint-space ProMP' lacks frames 0..T-1"):
        gen.example_strips(gap)
    twice = pd.concat([rows, rows[(rows["model"] == "joint") & (rows["frame"] == 10)]])
    with pytest.raises(ValueError, match="'joint-space ProMP' lacks frames 0..T-1 once each"):
        gen.example_strips(twice)


def test_example_strips_of_every_generator_are_legible() -> None:
    """Twelve strips (real motion, the joint space, six AE-ProMPs, four LSTM-3LRs) of the
    default eight poses, as figures 4.19-4.21 draw them."""
    generators = [g for g in ALL_GENERATORS if g not in (("lstm3lr", "linear"), ("lstm3lr", "rnn"))]
    rows = _one(examples_table(actions=("A007",), samples=1, generators=generators))
    strips = gen.example_strips(rows)
    assert len(strips) == 12
    fig = strips_figure(strips, 8, "A007 throw: generated motion")
    assert legibility_problems(legibility(fig)) == []


# ---------------------------------------------------------------- quality


def _visible_labels(ax) -> list[str]:
    return [t.get_text() for t in ax.get_yticklabels() if t.get_visible() and t.get_text()]


def test_generation_quality_figure() -> None:
    table = _all(quality_table())
    fig = gen.fig_generation_quality(table)
    axes = [ax for ax in fig.axes if ax.axison]
    assert len(axes) == len(DRAWN)
    for ax, metric in zip(axes, DRAWN, strict=True):
        assert ax.get_title().startswith(METRIC_NAMES[metric])
        assert METRIC_BETTER[metric] in ax.get_title()
        assert ax.get_xscale() == ("log" if metric in gen.LOG_METRICS else "linear")
        real = table[(table["model"] == "real") & (table["metric"] == metric)]["value"].mean()
        dashed = [line for line in ax.lines if line.get_linestyle() == "--"]
        assert len(dashed) == 1 and dashed[0].get_xdata()[0] == pytest.approx(real)
    # generators on y (real motion is the reference line, not a row)
    assert [t.get_text() for t in axes[0].get_yticklabels()] == LABELS[:-1]
    # one dot per AE seed (replicate, the joint space's too) and generation seed: 2 x 2
    dots = axes[0].collections[: len(LABELS) - 1]
    assert [len(c.get_offsets()) for c in dots] == [4, 4, 4, 4, 4]
    assert "95 % bootstrap CI" in " ".join(t.get_text() for t in fig.legends[0].get_texts())
    assert "real motion" in [t.get_text() for t in fig.legends[0].get_texts()]


def test_generation_quality_wraps_the_panels_into_rows_labelled_on_the_left() -> None:
    fig = gen.fig_generation_quality(_all(quality_table()))
    axes = [ax for ax in fig.axes if ax.axison]
    columns = gen.QUALITY_COLUMNS
    rows = sorted({round(ax.get_position().y0, 3) for ax in axes}, reverse=True)
    assert len(rows) == -(-len(DRAWN) // columns)
    for i, ax in enumerate(axes):  # in METRICS order, row by row
        assert round(ax.get_position().y0, 3) == rows[i // columns]
        assert _visible_labels(ax) == (LABELS[:-1] if i % columns == 0 else [])


def test_generation_quality_minor_labels_on_a_narrow_log_axis() -> None:
    table = _all(quality_table(metrics=("fid",)))
    table = table.assign(value=np.where(table["model"] == "real", 2.0, 30.0))
    (ax,) = gen.fig_generation_quality(table).axes
    ax.figure.canvas.draw()
    assert ax.get_xscale() == "log"
    minor = [t.get_text() for t in ax.get_xticklabels(minor=True) if t.get_text()]
    assert set(minor) <= {"2", "5", "20", "50"} and "20" in minor


def test_generation_quality_subset_of_metrics() -> None:
    table = _all(quality_table(metrics=("jerk", "fid"))).reset_index(drop=True)
    table.loc[table["metric"] == "jerk", "value"] -= 10  # not all positive: linear axis
    table.loc[0, "value"] = np.nan
    fig = gen.fig_generation_quality(table)
    assert [ax.get_title().split("\n")[0] for ax in fig.axes] == ["FID", "jerk"]
    assert [ax.get_xscale() for ax in fig.axes] == ["log", "linear"]
    assert "1 non-finite value(s) left out" in fig.get_suptitle()


def test_generation_quality_without_real_motion_has_no_reference() -> None:
    table = _all(quality_table(metrics=("fid",)))
    (ax,) = gen.fig_generation_quality(table[table["model"] != "real"]).axes
    assert not [line for line in ax.lines if line.get_linestyle() == "--"]
    assert "real motion" not in [t.get_text() for t in ax.figure.legends[0].get_texts()]


def test_generation_quality_rejects_bad_rows() -> None:
    table = _all(quality_table())
    with pytest.raises(ValueError, match="lacks column.*'generation_seed'"):
        gen.fig_generation_quality(table.drop(columns="generation_seed"))
    with pytest.raises(ValueError, match="lacks column"):
        gen.fig_generation_quality(pd.DataFrame())
    with pytest.raises(ValueError, match=r"action 'all' expected.*\['A007', 'all'\]"):
        gen.fig_generation_quality(quality_table())
    with pytest.raises(ValueError, match="no generation rows"):
        gen.fig_generation_quality(table.iloc[:0])
    with pytest.raises(ValueError, match="with a finite value"):
        gen.fig_generation_quality(table.assign(value=np.inf))
    with pytest.raises(ValueError, match="only real-motion rows"):
        gen.fig_generation_quality(table[table["model"] == "real"])
    with pytest.raises(ValueError, match="several rows for"):
        gen.fig_generation_quality(pd.concat([table, table.iloc[:1]]))


def test_generation_quality_of_every_generator_is_legible() -> None:
    """The generators beside real motion on every drawn metric, 2 AE seeds x 3 generation
    seeds."""
    table = _all(quality_table(generation_seeds=(0, 1, 2), generators=ALL_GENERATORS))
    fig = gen.fig_generation_quality(table)
    assert len(_visible_labels(fig.axes[0])) == 13
    assert legibility_problems(legibility(fig)) == []
