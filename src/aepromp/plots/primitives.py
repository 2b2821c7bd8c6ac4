"""Figures of the movement primitives side by side (ours; :mod:`aepromp.primitives`): the
jump at the start of a prediction of every method."""

from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from ..names import METHOD_NAMES, SPACE_NAMES, method_label, ordered, space_label
from .prediction import bounded_grid, checked_rows, ok_rows, seed_means, with_labels
from .style import interval_text, method_palette, seed_legend, seed_points

#: The start-jump metrics of the prediction table and their axis labels.
JUMP_METRICS: dict[str, str] = {
    "start_jump": "start jump (m): last observed to first predicted frame",
    "velocity_jump": "velocity jump (m/s) at the first predicted frame",
}


def fig_start_jump(rows: pd.DataFrame) -> Figure:
    """What a robot following a prediction would feel at its start: per observed fraction
    (columns) the start jump (top) and the velocity jump (bottom) of every method (colour)
    in every space (x), from ``rows``: the ``main`` rows of one estimate and the metrics of
    :data:`JUMP_METRICS`. A dot per seed (the mean over its ok test trajectories and
    actions), a diamond at the mean over seeds with the interval of
    :func:`aepromp.plots.style.seed_interval`."""
    what = "fig_start_jump"
    rows = checked_rows(rows, what, ["experiment", "estimate"])
    rows = with_labels(rows[rows["metric"].isin(list(JUMP_METRICS))])
    means = seed_means(ok_rows(rows, what), ["metric", "observed_fraction", "Space", "Method"])
    spaces = [space_label(s) for s in ordered(rows["space"], list(SPACE_NAMES))]
    methods = ordered(rows["method"], list(METHOD_NAMES))
    labels = [method_label(m).replace("\n", " ") for m in methods]
    palette = method_palette(methods)
    fractions = sorted(rows["observed_fraction"].unique())
    panels = [(metric, fraction) for metric in JUMP_METRICS for fraction in fractions]
    fig, axes = bounded_grid(len(panels), 1.0 + 0.55 * len(spaces), 3.0, len(fractions))
    for ax, (metric, fraction) in zip(axes, panels, strict=True):
        part = means[(means["metric"] == metric) & (means["observed_fraction"] == fraction)]
        seed_points(ax, part, "Space", spaces, "Method", labels, palette)
        ax.set_title(f"{fraction:.0%} observed", fontsize=8)
        ax.set_xlabel("")
        ax.set_ylabel(JUMP_METRICS[metric], fontsize=7)
        ax.tick_params(axis="x", labelrotation=30, labelsize=7)
    n_seeds = means.groupby(["metric", "observed_fraction", "Space", "Method"]).size()
    seed_legend(fig, labels, palette, interval_text(n_seeds))
    fig.suptitle("The jump at the start of a prediction (posterior mean; ours)", fontsize=10)
    return fig
