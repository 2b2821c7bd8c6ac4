"""The figures of the future work (:mod:`aepromp.plots.future`): the thesis' models, then the
future work's, a dot per seed, and the real-motion reference."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from aepromp.names import model_label
from aepromp.plots.future import fig_future_models, model_order


def _rows(models=("nlpca", "linear", "graph_fk", "lstm")) -> pd.DataFrame:
    rng = np.random.default_rng(0)
    return pd.DataFrame([{"model": m, "seed": s, "panel": p, "value": rng.uniform(1, 2)}
                         for m in models for s in (0, 1, 2) for p in ("FID", "speed")])  # fmt: skip


def test_the_thesis_models_come_first_then_the_future_work():
    assert model_order(_rows()) == ["linear", "lstm", "nlpca", "graph_fk"]


def test_one_panel_per_measure_with_the_models_and_the_reference():
    fig = fig_future_models(_rows(), ["FID", "speed"], "Generation", {"speed": 1.5})
    axes = [ax for ax in fig.axes if ax.get_visible() and ax.get_title()]
    assert [ax.get_title() for ax in axes] == ["FID", "speed"]
    labels = [t.get_text() for t in axes[0].get_yticklabels()]
    assert labels == [model_label(m) for m in ("linear", "lstm", "nlpca", "graph_fk")]
    dashed = [line for line in axes[1].get_lines() if line.get_linestyle() == "--"]
    assert len(dashed) == 1 and dashed[0].get_xdata()[0] == 1.5
    dotted = [line for line in axes[0].get_lines() if line.get_linestyle() == ":"]
    assert len(dotted) == 1 and dotted[0].get_ydata()[0] == 1.5  # between the groups
    plt.close(fig)


def test_a_missing_measure_is_named():
    with pytest.raises(ValueError, match=r"no rows of the panel\(s\) \['KID'\]"):
        fig_future_models(_rows(), ["FID", "KID"], "Generation", {})
