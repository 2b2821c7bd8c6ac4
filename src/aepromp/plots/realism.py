"""Figure of the data's Kinect v2 realism: per-sample noise statistics against real NTU RGB-D.

Takes the tidy table of :func:`aepromp.realism.realism_table` (one row per sample and
metric, with the reference range of the metric) and returns a matplotlib Figure.
"""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt
import pandas as pd
import seaborn as sns
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from ..actions import action_label
from ..realism import METRICS

#: Panel titles of the metrics (units in brackets).
METRIC_LABELS: dict[str, str] = {
    "bone_length_std_mm": "bone length std [mm]",
    "bone_length_cv": "bone length CV",
    "jitter_mm": "jitter, all joints [mm]",
    "hand_jitter_mm": "jitter, hands and hand tips [mm]",
    "acceleration_m_s2": "acceleration [m/s²]",
    "height_m": "head to feet, standing [m]",
}
_COLUMNS = ("source", "action", "sample_id", "metric", "value", "reference_low", "reference_high")
#: Colour of the reference band.
BAND_COLOR = "tab:green"


def _require_columns(table: pd.DataFrame, columns: Sequence[str]) -> None:
    missing = [c for c in columns if c not in table.columns]
    if missing:
        raise ValueError(f"realism table lacks column(s) {missing}; has {list(table.columns)}")


def data_realism_figure(table: pd.DataFrame) -> Figure:
    """The realism statistics per action: one panel per metric, the per-sample values per
    action (one colour per source) with their median and quartiles (black), the real
    Kinect v2 range as a shaded band.

    Metrics appear in the order of :data:`aepromp.realism.METRICS` (unknown ones after);
    the title names the source(s) and the number of samples.
    """
    _require_columns(table, _COLUMNS)
    if table.empty:
        raise ValueError("realism table has no rows")
    present = list(table["metric"].unique())
    metrics = [m for m in METRICS if m in present] + sorted(set(present) - set(METRICS))
    rows = table.assign(action_label=table["action"].map(action_label))
    labels = sorted(rows["action_label"].unique())
    sources = sorted(rows["source"].unique())
    ncols = min(3, len(metrics))
    nrows = -(-len(metrics) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.2 * ncols, 3.6 * nrows), squeeze=False,
                             layout="constrained")  # fmt: skip
    for ax, metric in zip(axes.flat, metrics, strict=False):
        part = rows[rows["metric"] == metric]
        low, high = part["reference_low"].iloc[0], part["reference_high"].iloc[0]
        ax.axhspan(low, high, color=BAND_COLOR, alpha=0.15, zorder=0)
        sns.stripplot(
            data=part, x="action_label", y="value", order=labels, hue="source",
            hue_order=sources, ax=ax, size=2.5, alpha=0.5, jitter=0.25, palette="colorblind",
            legend=False, zorder=1,
        )  # fmt: skip
        sns.pointplot(
            data=part, x="action_label", y="value", order=labels, hue="source",
            hue_order=sources, ax=ax, estimator="median", errorbar=("pi", 50),
            palette=["black"] * len(sources), linestyle="none", marker="_", markersize=14,
            capsize=0.15, err_kws={"linewidth": 1}, legend=False,
        )  # fmt: skip
        ax.set_title(METRIC_LABELS.get(metric, metric), fontsize=9)
        ax.set_xlabel("")
        ax.set_ylabel("")
        ax.tick_params(axis="x", rotation=30, labelsize=7)
        for tick in ax.get_xticklabels():
            tick.set_horizontalalignment("right")
    for ax in axes.flat[len(metrics) :]:
        ax.set_axis_off()
    palette = sns.color_palette("colorblind", len(sources))
    handles = [Patch(color=BAND_COLOR, alpha=0.3, label="real NTU RGB-D (Kinect v2) range")]
    handles += [
        Patch(color=color, label=source) for source, color in zip(sources, palette, strict=True)
    ]
    fig.legend(handles=handles, loc="outside lower center", ncols=len(handles), fontsize=8)
    counts = rows.groupby("source")["sample_id"].nunique()
    names = " + ".join(f"{source} ({counts[source]} samples)" for source in sources)
    fig.suptitle(f"Kinect v2 realism of the {names} data: statistics per sample", fontsize=10)
    return fig
