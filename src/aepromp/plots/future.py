"""Figures of the thesis' future work (chapters 5 and 6): its proposed models beside the
thesis' six autoencoders, one panel per measure.

The rows come selected (:mod:`aepromp.figures.future`): one value per model, AE seed and
``panel`` (a measure, by its display name). The thesis' models come first in
:data:`aepromp.names.MODEL_NAMES` order, then those of
:data:`aepromp.models.registry.FUTURE_WORK`, below a dotted line.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import pandas as pd
from matplotlib.figure import Figure

from ..models.registry import FUTURE_WORK
from ..names import MODEL_NAMES, model_label, ordered, relabelled
from .style import interval_text, log_if_wide, model_colors, panel_grid, seed_points

#: Drawn on a log axis if all their values are positive and span a wide range.
LOG_PANELS: tuple[str, ...] = ("FID", "KID")


def model_order(rows: pd.DataFrame) -> list[str]:
    """The models of ``rows``: the thesis' six, then the future work, each in display order."""
    models = ordered(rows["model"].unique(), list(MODEL_NAMES))
    return [m for m in models if m not in FUTURE_WORK] + [m for m in models if m in FUTURE_WORK]


def fig_future_models(
    rows: pd.DataFrame, panels: Sequence[str], title: str, references: Mapping[str, float],
) -> Figure:  # fmt: skip
    """One horizontal panel per ``panels`` entry: per model (rows ``model``, ``seed``,
    ``panel``, ``value``) a dot per AE seed and the mean with its seed interval; a dashed
    line at ``references[panel]`` (real motion) where given."""
    missing = [panel for panel in panels if not (rows["panel"] == panel).any()]
    if missing:
        raise ValueError(f"fig_future_models: no rows of the panel(s) {missing}")
    models = model_order(rows)
    labels = [model_label(m) for m in models]
    colors = model_colors()
    palette = {model_label(m): colors[m] for m in models}
    rows = rows.assign(label=relabelled(rows["model"], model_label))
    n_thesis = sum(m not in FUTURE_WORK for m in models)
    fig, axes = panel_grid(len(panels), 3.3, 0.24 * len(models) + 0.9, max_columns=3,
                           extra_height=0.6, sharey=True)  # fmt: skip
    for ax, panel in zip(axes, panels, strict=True):
        data = rows[rows["panel"] == panel]
        seed_points(ax, data, "value", labels, "label", labels, palette, y="label")
        if panel in LOG_PANELS:
            log_if_wide([ax], data["value"], ratio=10, axis="x")
        if panel in references:
            ax.axvline(references[panel], color="0.2", ls="--", lw=1, label="real motion")
        if 0 < n_thesis < len(models):
            ax.axhline(n_thesis - 0.5, color="0.6", ls=":", lw=1)
        ax.set_title(panel, fontsize=9)
        ax.set(xlabel="", ylabel="")
        ax.tick_params(labelsize=8)
    seeds = rows.groupby("model")["seed"].nunique()
    fig.suptitle(f"{title} (dots: AE seeds; diamonds: mean, {interval_text(seeds)})",
                 fontsize=9)  # fmt: skip
    return fig
