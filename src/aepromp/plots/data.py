"""Figures of the data stages: the filter summary (thesis figure A.1, the skeleton strips, is
:func:`aepromp.plots.skeleton.strips_figure`)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pandas as pd
import seaborn as sns
from matplotlib.figure import Figure

from ..names import distinct
from ..preprocess import STATUSES


def filter_summary_figure(summary: pd.DataFrame) -> Figure:
    """Counts of samples per action and filter status (``kept`` or the drop reason)."""
    present = distinct(summary["status"])
    order = ["kept"] + [s for s in STATUSES if s in present and s != "kept"]
    order += sorted(present - set(order))
    height = 1.2 + 0.35 * len(order)
    fig, ax = plt.subplots(figsize=(7, height))
    sns.barplot(
        data=summary, y="status", x="count", hue="action_name", order=order, orient="h", ax=ax,
        palette="colorblind",
    )  # fmt: skip
    ax.set_xscale("symlog", linthresh=10)
    ax.set_xlabel("samples (symmetric log scale)")
    ax.set_ylabel("")
    total = int(summary["count"].sum())
    kept = int(summary.loc[summary["status"] == "kept", "count"].sum())
    ax.set_title(f"Filtering: {kept} of {total} samples kept")
    ax.legend(title="action", loc="lower right", frameon=True)
    return fig
