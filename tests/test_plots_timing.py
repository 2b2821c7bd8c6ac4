"""Tests of the timing figures (thesis figures 4.8 and 4.18): :mod:`aepromp.plots.timing`."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import pytest
from matplotlib.colors import to_rgba
from matplotlib.patches import Rectangle

from aepromp.names import generator_label, space_label
from aepromp.plots import timing as tm
from aepromp.tables import GENERATION_TIMING
from figure_checks import legible, panels, saves
from prediction_tables import METHODS, OBSERVED, SPACES, prediction_timing

REFERENCES = {"thesis: joint space": 5.0, "thesis: AE-ProMP": 0.1}

pytestmark = pytest.mark.usefixtures("close_figures")


def _bars(ax) -> list[Rectangle]:
    return [p for p in ax.patches if isinstance(p, Rectangle) and p.get_height() > 0]


# ---------------------------------------------------------------- figure 4.8


def test_timing_bars_references_and_log_scale(tmp_path):
    timing = prediction_timing()
    fig = tm.fig4_8_timing(timing, REFERENCES)
    axes = panels(fig)
    assert [ax.get_title() for ax in axes] == ["4 observed frames", "30 observed frames"]
    for ax, k in zip(axes, OBSERVED, strict=True):
        assert ax.get_yscale() == "log"
        labels = [t.get_text() for t in ax.get_xticklabels()]
        assert labels == ["Joint space", "Linear AE", "LSTM AE"]
        heights = sorted(p.get_height() for p in _bars(ax))
        expected = sorted(timing.loc[timing["observed"] == k, "seconds"])
        np.testing.assert_allclose(heights, expected)
        levels = {ln.get_ydata()[0] for ln in ax.lines if ln.get_ls() != "-"}
        assert levels == {5.0, 0.1}
        assert any(t.get_text().endswith(" ms") for t in ax.texts)
        assert all(t.get_fontsize() >= 7 for t in ax.texts)
    # colour by method and path, hatching by mode (containers: the ProMP's full path single
    # and batched, the reference's, then the ProMP's cached map)
    colours = [{to_rgba(b.get_facecolor()) for b in c} for c in axes[0].containers]
    assert all(len(c) == 1 for c in colours)
    assert colours[0] == colours[1] != colours[2] == colours[3]
    assert colours[4] == colours[5] not in (colours[0], colours[2])
    hatched = [{bool(b.get_hatch()) for b in c} for c in axes[0].containers]
    assert hatched == [{False}, {True}] * 3
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert legend == [tm.PROMP_PATH_LABELS["full"], "movement_primitives (reference)",
                      tm.PROMP_PATH_LABELS["cached"], "single prediction",
                      "batched prediction", *REFERENCES]  # fmt: skip
    # the cached bars are the ProMP's: a fifth of its full path's time
    full, cached = (sorted(b.get_height() for c in axes[0].containers[i:i + 2] for b in c)
                    for i in (0, 4))  # fmt: skip
    np.testing.assert_allclose(cached, np.array(full) / 5)
    saves(fig, tmp_path, "fig4_8")


def test_timing_without_references_and_one_mode():
    timing = prediction_timing()
    timing = prediction_timing(cached=False)
    single = timing[(timing["mode"] == "single") & (timing["observed"] == 4)]
    (ax,) = panels(tm.fig4_8_timing(single))
    assert len(_bars(ax)) == 4  # three ProMP bars and the reference
    assert not [ln for ln in ax.lines if ln.get_ls() != "-"]


def test_timing_rejects_bad_tables():
    timing = prediction_timing()
    with pytest.raises(ValueError, match="several rows for"):
        tm.fig4_8_timing(pd.concat([timing, timing.iloc[:1]]))
    with pytest.raises(ValueError, match="lacks column.*'path'"):
        tm.fig4_8_timing(timing.drop(columns="path"))
    with pytest.raises(ValueError, match="lacks column.*'threads'"):
        tm.fig4_8_timing(timing.drop(columns="threads"))
    with pytest.raises(ValueError, match="no prediction_timing rows with a finite time"):
        tm.fig4_8_timing(timing.assign(seconds=np.nan))


def _every_timing() -> pd.DataFrame:
    """Every method in every space (the learned baselines in the AE spaces)."""
    methods = [(m, s, 0.01) for m, s in itertools.product(METHODS, SPACES)
               if s != "joint" or m not in ("lstm3lr", "gru")]  # fmt: skip
    return prediction_timing(methods + [("movement_primitives", s, 2.0) for s in SPACES])


def test_timing_is_legible_for_every_space_and_method():
    legible(tm.fig4_8_timing(_every_timing(), REFERENCES))


def test_timing_wraps_spaces_that_do_not_fit_into_one_panel(monkeypatch):
    monkeypatch.setattr(tm, "PANEL_WIDTH", 9.0)
    fig = tm.fig4_8_timing(_every_timing(), REFERENCES)
    axes = panels(fig)
    ticks = [[t.get_text() for t in ax.get_xticklabels()] for ax in axes]
    # 3 spaces fit: 7 spaces in runs of 3, 2 and 2, per observed count
    assert [len(t) for t in ticks] == [3, 2, 2] * 2
    assert sum(ticks[:3], []) == sum(ticks[3:], []) == [space_label(s) for s in SPACES]
    assert [ax.get_title() for ax in axes] == ["4 observed frames"] * 3 + ["30 observed frames"] * 3


# ---------------------------------------------------------------- figure 4.18

# (model, space) of every kind of generator but real motion, in display order
GENERATORS = [("joint", "joint"), ("linear", "linear"), ("lstm_vae", "lstm_vae"),
              ("lstm3lr", "linear"), ("lstm3lr", "lstm_vae")]  # fmt: skip


def generation_timing(generators=GENERATORS) -> pd.DataFrame:
    records = [
        {"model": model, "space": space, "mode": mode,
         "seconds": (5.0 if model == "joint" else 0.05) * (1 if mode == "single" else 0.1),
         "repeats": 5, "n_trajectories": 1 if mode == "single" else 40, "threads": 1}
        for (model, space), mode in itertools.product(generators, tm.MODES)
    ]  # fmt: skip
    return GENERATION_TIMING.conform(pd.DataFrame(records))


def test_generation_time_figure(tmp_path):
    reference = {"joint-space ProMP, one at a time": 5.0, "thesis: AE-ProMP": 0.1}
    timing = generation_timing()
    fig = tm.fig4_18_generation_time(timing, reference)
    (ax,) = panels(fig)
    assert ax.get_xscale() == "log"
    labels = [generator_label(m, s) for m, s in GENERATORS]
    assert [t.get_text() for t in ax.get_yticklabels()] == labels
    assert sum(len(c) for c in ax.containers) == len(GENERATORS) * len(tm.MODES)
    widths = sorted(p.get_width() for c in ax.containers for p in c)
    np.testing.assert_allclose(widths, sorted(timing["seconds"]))
    assert {t.get_text() for t in ax.texts} >= {"5 s", "50 ms", "5 ms", "500 ms"}
    dashed = [line for line in ax.lines if line.get_linestyle() == "--"]
    assert [line.get_xdata()[0] for line in dashed] == [5.0]  # the first reference
    dotted = [line for line in ax.lines if line.get_linestyle() == ":"]
    assert [line.get_xdata()[0] for line in dotted] == [0.1]
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert legend == ["single generation", "batched generation", *reference]
    saves(fig, tmp_path, "fig4_18")


def test_generation_time_rejects_bad_tables():
    timing = generation_timing()
    with pytest.raises(ValueError, match="lacks column.*'threads'"):
        tm.fig4_18_generation_time(timing.drop(columns="threads"))
    with pytest.raises(ValueError, match="no generation_timing rows with a finite time"):
        tm.fig4_18_generation_time(timing.iloc[:0])
    with pytest.raises(ValueError, match="several rows for"):
        tm.fig4_18_generation_time(pd.concat([timing, timing.iloc[:1]]))


def test_generation_time_is_legible_for_every_generator():
    models = SPACES[1:]
    generators = [("joint", "joint"), *((m, m) for m in models),
                  *(("lstm3lr", m) for m in models[2:])]  # fmt: skip
    legible(tm.fig4_18_generation_time(generation_timing(generators), {"reference": 1e-3}))
