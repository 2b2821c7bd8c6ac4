"""Tests of the motion-generation figures (thesis figures 4.18-4.21) and the motion GIF."""

from __future__ import annotations

import itertools

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from PIL import Image

from aepromp.plots import generation as gen
from aepromp.skeleton import BONES, N_JOINTS
from aepromp.tables import COORD_COLUMNS

N_FRAMES = 50
# (model, space) of every kind of generator, in display order
GENERATORS = [
    ("joint", "joint"),
    ("linear", "linear"),
    ("lstm_vae", "lstm_vae"),
    ("lstm3lr", "linear"),
    ("lstm3lr", "lstm_vae"),
    ("real", "real"),
]
LABELS = [
    "joint-space ProMP",
    "ProMP, Linear AE",
    "ProMP, LSTM VAE",
    "LSTM-3LR, Linear AE",
    "LSTM-3LR, LSTM VAE",
    "real motion",
]


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _motion(n_frames: int = N_FRAMES, seed: int = 0) -> np.ndarray:
    """A standing skeleton ``(T, 25, 3)`` (joints spread over 1.7 m) swaying a little."""
    rng = np.random.default_rng(seed)
    pose = rng.normal(0, 0.2, (N_JOINTS, 3)) + [0, 0.9, 3.0]
    sway = 0.05 * np.sin(np.linspace(0, 2 * np.pi, n_frames))[:, None, None]
    return pose + sway * [1.0, 0.0, 0.0]


def _seeds(model: str) -> list[int]:
    return [0] if model in ("joint", "real") else [0, 1]


def _quality_table(metrics=gen.METRICS, generation_seeds=(0, 1), seed=0) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    records = [
        {"model": model, "space": space, "seed": s, "generation_seed": g, "action": action,
         "metric": metric, "value": float(rng.lognormal(0, 0.5)), "n": 100}
        for (model, space), metric, g, action in itertools.product(
            GENERATORS, metrics, generation_seeds, ("all", "A007")
        )
        for s in _seeds(model)
    ]  # fmt: skip
    return pd.DataFrame(records)[list(gen.GENERATION_COLUMNS)]


def _timing_table() -> pd.DataFrame:
    records = [
        {"model": model, "space": space, "mode": mode,
         "seconds": (5.0 if model == "joint" else 0.05) * (1 if mode == "single" else 0.1),
         "repeats": 5, "n_trajectories": 1 if mode == "single" else 40, "threads": 1}
        for (model, space), mode in itertools.product(GENERATORS[:-1], gen.MODES)
    ]  # fmt: skip
    return pd.DataFrame(records)[list(gen.TIMING_COLUMNS)]


def _examples_table(actions=("A007", "A008"), samples=2) -> pd.DataFrame:
    frames = []
    for (model, space), action, sample in itertools.product(GENERATORS, actions, range(samples)):
        for s in _seeds(model):
            coords = _motion(seed=sample).reshape(N_FRAMES, -1)
            part = pd.DataFrame(coords, columns=COORD_COLUMNS)
            ids = {"model": model, "space": space, "seed": s, "action": action, "sample": sample,
                   "frame": np.arange(N_FRAMES)}  # fmt: skip
            frames.append(part.assign(**ids))
    return pd.concat(frames, ignore_index=True)[list(gen.EXAMPLE_COLUMNS)]


# ---------------------------------------------------------------- labels and order


def test_generator_labels() -> None:
    assert [gen.generator_label(m, s) for m, s in GENERATORS] == LABELS


def test_generator_order() -> None:
    shuffled = [GENERATORS[i] for i in (5, 3, 2, 0, 4, 1)] + [GENERATORS[1]]
    assert gen.generator_order(shuffled) == GENERATORS
    # unknown spaces after the known ones within their kind
    assert gen.generator_order([("zz", "zz"), ("lstm", "lstm"), ("joint", "joint")]) == [
        ("joint", "joint"),
        ("lstm", "lstm"),
        ("zz", "zz"),
    ]


def test_every_metric_has_a_title_and_a_direction() -> None:
    assert tuple(gen.METRIC_NAMES) == gen.METRICS
    assert set(gen.METRIC_BETTER) == set(gen.METRICS)


# ---------------------------------------------------------------- figure 4.18


def test_generation_time_figure() -> None:
    references = {"thesis: joint-space ProMP": 5.0, "thesis: AE-ProMP": 0.1}
    fig = gen.fig4_18_generation_time(_timing_table(), references)
    assert isinstance(fig, Figure)
    (ax,) = fig.axes
    assert ax.get_xscale() == "log"
    assert [t.get_text() for t in ax.get_yticklabels()] == LABELS[:-1]
    assert sum(len(c) for c in ax.containers) == len(GENERATORS[:-1]) * len(gen.MODES)
    texts = [t.get_text().strip() for t in ax.texts]
    assert set(references) <= set(texts)
    dashed = [line for line in ax.lines if line.get_linestyle() == "--"]
    assert sorted(line.get_xdata()[0] for line in dashed) == [0.1, 5.0]


def test_generation_time_rejects_bad_tables() -> None:
    timing = _timing_table()
    with pytest.raises(ValueError, match="lacks column.*'threads'"):
        gen.fig4_18_generation_time(timing.drop(columns="threads"))
    with pytest.raises(ValueError, match="no generation_timing rows with a finite time"):
        gen.fig4_18_generation_time(timing.iloc[:0])
    with pytest.raises(ValueError, match="several rows for"):
        gen.fig4_18_generation_time(pd.concat([timing, timing.iloc[:1]]))


# ---------------------------------------------------------------- figures 4.19-4.21


def test_generation_strips_figure() -> None:
    fig = gen.generation_strips_figure(_examples_table(), "A007", n_poses=6)
    axes = fig.axes
    assert len(axes) == len(GENERATORS)
    titles = [ax.get_title(loc="left") for ax in axes]
    assert titles == [LABELS[-1], *LABELS[:-1]]  # real motion first
    assert "A007 throw" in fig.get_suptitle()
    for ax in axes:
        bones = [c for c in ax.collections if isinstance(c, LineCollection)]
        assert len(bones) == 6 and all(len(c.get_segments()) == len(BONES) for c in bones)
        assert not ax.lines  # no observed frames: no line where a prediction starts
    colours = {tuple(ax.collections[0].get_colors()[0]) for ax in axes}
    assert len(colours) == len(GENERATORS)


def test_generation_strips_without_real_motion() -> None:
    rows = _examples_table()
    fig = gen.generation_strips_figure(rows[rows["model"] != "real"], "A008")
    assert [ax.get_title(loc="left") for ax in fig.axes] == LABELS[:-1]


def test_generation_strips_reject_bad_tables() -> None:
    rows = _examples_table()
    with pytest.raises(ValueError, match=r"no generation_examples rows of action 'A001'.*A007"):
        gen.generation_strips_figure(rows, "A001")
    with pytest.raises(ValueError, match="lacks column.*'sample'"):
        gen.generation_strips_figure(rows.drop(columns="sample"), "A007")
    with pytest.raises(ValueError, match="lacks column"):
        gen.generation_strips_figure(pd.DataFrame(), "A007")
    gap = rows[~((rows["model"] == "joint") & (rows["frame"] == 10))]
    with pytest.raises(ValueError, match="'joint-space ProMP' lacks frames"):
        gen.generation_strips_figure(gap, "A007")


# ---------------------------------------------------------------- quality


def test_generation_quality_figure() -> None:
    table = _quality_table()
    fig = gen.fig_generation_quality(table)
    axes = fig.axes
    assert len(axes) == len(gen.METRICS)
    for ax, metric in zip(axes, gen.METRICS, strict=True):
        assert ax.get_title().startswith(gen.METRIC_NAMES[metric])
        assert gen.METRIC_BETTER[metric] in ax.get_title()
        assert ax.get_xscale() == ("log" if metric in gen.LOG_METRICS else "linear")
        real = table[(table["model"] == "real") & (table["metric"] == metric)]
        real = real[real["action"] == "all"]["value"].mean()
        dashed = [line for line in ax.lines if line.get_linestyle() == "--"]
        assert len(dashed) == 1 and dashed[0].get_xdata()[0] == pytest.approx(real)
    # generators on y (real motion is the reference line, not a row)
    assert [t.get_text() for t in axes[0].get_yticklabels()] == LABELS[:-1]
    # one dot per AE seed and generation seed: 2 x 2 for AE generators, 2 for the joint space
    dots = axes[0].collections[: len(LABELS) - 1]
    assert [len(c.get_offsets()) for c in dots] == [2, 4, 4, 4, 4]
    assert "95 % bootstrap CI" in " ".join(t.get_text() for t in fig.legends[0].get_texts())


def test_generation_quality_subset_of_metrics() -> None:
    table = _quality_table(metrics=("jerk", "fid"))
    table.loc[table["metric"] == "jerk", "value"] -= 10  # not all positive: linear axis
    table.loc[0, "value"] = np.nan
    fig = gen.fig_generation_quality(table)
    assert [ax.get_title().split("\n")[0] for ax in fig.axes] == ["FID", "jerk"]
    assert [ax.get_xscale() for ax in fig.axes] == ["log", "linear"]
    assert "1 non-finite value(s) left out" in fig.get_suptitle()


def test_generation_quality_rejects_bad_tables() -> None:
    table = _quality_table()
    with pytest.raises(ValueError, match="lacks column.*'generation_seed'"):
        gen.fig_generation_quality(table.drop(columns="generation_seed"))
    with pytest.raises(ValueError, match="no generation rows of action 'all'.*A007"):
        gen.fig_generation_quality(table[table["action"] != "all"])
    with pytest.raises(ValueError, match="lacks column"):
        gen.fig_generation_quality(pd.DataFrame())
    with pytest.raises(ValueError, match="only real-motion rows"):
        gen.fig_generation_quality(table[table["model"] == "real"])
    with pytest.raises(ValueError, match="several rows for"):
        gen.fig_generation_quality(pd.concat([table, table.iloc[:1]]))


# ---------------------------------------------------------------- GIF


def test_write_motion_gif(tmp_path) -> None:
    path = tmp_path / "gifs" / "motion.gif"
    joints = _motion(n_frames=12)
    gen.write_motion_gif(joints, path, fps=20, title="A007 throw")
    with Image.open(path) as image:
        assert image.n_frames == len(joints)
        assert image.info["duration"] == 50
        assert image.size == (144, 180)  # 2.4 x 3 in at 60 dpi
    again = tmp_path / "again.gif"
    gen.write_motion_gif(joints, again, fps=20, title="A007 throw")
    assert again.read_bytes() == path.read_bytes()  # deterministic
    assert not plt.get_fignums()  # the figure is closed


def test_write_motion_gif_of_a_still_motion(tmp_path) -> None:
    """Identical poses still give one GIF frame each (the frame number differs)."""
    joints = np.repeat(_motion(n_frames=1), 5, axis=0)
    gen.write_motion_gif(joints, tmp_path / "still.gif")
    with Image.open(tmp_path / "still.gif") as image:
        assert image.n_frames == 5


@pytest.mark.parametrize(
    ("joints", "message"),
    [
        (np.zeros((10, 24, 3)), r"shape \(T, 25, 3\).*got \(10, 24, 3\)"),
        (np.zeros((10, 75)), r"got \(10, 75\)"),
        (np.zeros((0, 25, 3)), "T >= 1"),
        (np.full((3, 25, 3), np.nan), "NaN or infinite"),
    ],
)
def test_write_motion_gif_rejects_bad_joints(tmp_path, joints, message) -> None:
    with pytest.raises(ValueError, match=message):
        gen.write_motion_gif(joints, tmp_path / "bad.gif")
    assert not (tmp_path / "bad.gif").exists()
