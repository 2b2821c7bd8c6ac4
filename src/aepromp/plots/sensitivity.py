"""The figure of the metrics' response to graded corruptions of real motion
(:mod:`aepromp.generation.sensitivity`; not in the thesis).

``metric_sensitivity`` has one row per corruption x ``strength`` x ``generation_seed`` x
``metric``: the ``value`` of the corrupted measured half of the test motion against the
reference half.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ..generation.corruptions import CORRUPTIONS
from ..generation.metrics import METRICS
from ..generation.sensitivity import EXPECTED
from ..intervals import seed_interval
from ..names import METRIC_NAMES, distinct, ordered
from ..tables import METRIC_SENSITIVITY
from .style import MIN_FONT_PT, panel_grid

#: Panel tints: a metric expected to see the corruption and responding as expected, or not.
RESPONDS, FAILS = "#e8f3e8", "#f8e0e0"
#: The colour of the mean lines and their bands.
LINE_COLOR = "0.25"


def sensitivity_metrics(rows: pd.DataFrame) -> list[str]:
    """The metrics of the figure's rows: those :data:`EXPECTED` names, in
    :data:`aepromp.generation.metrics.METRICS` order, that ``rows`` has."""
    named = {metric for expected in EXPECTED.values() for metric in expected}
    return [m for m in ordered(rows["metric"].unique(), METRICS) if m in named]


def mean_line(ax: Axes, part: pd.DataFrame) -> None:
    """The mean ``value`` of ``part`` over its generation seeds against ``strength``, with
    markers, and the :func:`aepromp.intervals.seed_interval` of each strength as a band: what
    ``seaborn.lineplot(estimator="mean", errorbar=seed_interval)`` draws, without its
    per-call overhead (the figure has a hundred panels)."""
    by_strength = part.groupby("strength")["value"]
    strengths = by_strength.mean().index.to_numpy(dtype=float)
    bands = np.array([seed_interval(values) for _, values in by_strength])
    ax.fill_between(strengths, bands[:, 0], bands[:, 1], color=LINE_COLOR, alpha=0.25,
                    linewidth=0)  # fmt: skip
    ax.plot(strengths, by_strength.mean().to_numpy(), color=LINE_COLOR, marker="o",
            markersize=3, markeredgecolor="w", markeredgewidth=0.75)  # fmt: skip


def fig_metric_sensitivity(rows: pd.DataFrame, responses: pd.DataFrame) -> Figure:
    """One panel per metric (rows, :func:`sensitivity_metrics`) and corruption (columns,
    :data:`~aepromp.generation.corruptions.CORRUPTIONS` order): the mean value over the
    generation seeds against the corruption's strength, with the interval of
    :func:`aepromp.intervals.seed_interval`. A panel of a metric that should see the
    corruption (:data:`EXPECTED`) is tinted green if it responds monotonically in the
    expected direction (``responses``: :func:`aepromp.generation.sensitivity.responses`),
    red if not; the arrow in its title is the expected direction."""
    METRIC_SENSITIVITY.require(rows)
    if rows.empty:
        raise ValueError("fig_metric_sensitivity: no metric_sensitivity rows")
    metrics = sensitivity_metrics(rows)
    present = distinct(rows["corruption"])
    corruptions = [c for c in CORRUPTIONS if c in present]
    verdict = responses.set_index(["corruption", "metric"])["monotone"]
    fig, axes = panel_grid(len(metrics) * len(corruptions), 1.3, 0.95,
                           max_columns=len(corruptions), extra_height=0.6,
                           sharex="col", sharey="row")  # fmt: skip
    panels = iter(axes)
    for metric in metrics:
        for column, corruption in enumerate(corruptions):
            ax = next(panels)
            mean_line(ax, rows[(rows["metric"] == metric) & (rows["corruption"] == corruption)])
            direction = EXPECTED[corruption].get(metric)
            if direction is not None:
                ax.set_facecolor(RESPONDS if verdict.get((corruption, metric)) else FAILS)
            arrow = {1: " ↑", -1: " ↓"}.get(direction, "")
            ax.set_title(f"{corruption}{arrow}" if metric == metrics[0] else arrow.strip(),
                         fontsize=MIN_FONT_PT)  # fmt: skip
            ax.set_ylabel(METRIC_NAMES.get(metric, metric) if column == 0 else "",
                          fontsize=MIN_FONT_PT)  # fmt: skip
            ax.set_xlabel(CORRUPTIONS[corruption].label if metric == metrics[-1] else "",
                          fontsize=MIN_FONT_PT)  # fmt: skip
            ax.tick_params(labelsize=MIN_FONT_PT)
    fig.suptitle("Response of the quality metrics to corrupted real test motion", fontsize=10)
    return fig
