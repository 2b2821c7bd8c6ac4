"""Figures of the data stages: the filter summary and thesis figure A.1 (skeleton strips)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import seaborn as sns
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure

from ..actions import ACTION_NAMES
from ..preprocess import STATUSES
from ..skeleton import BONES


def filter_summary_figure(summary: pd.DataFrame) -> Figure:
    """Counts of samples per action and filter status (``kept`` or the drop reason)."""
    present = set(summary["status"])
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


def skeleton_strips_figure(
    strips: dict[str, np.ndarray], n_poses: int = 8, spacing: float = 0.6
) -> Figure:
    """Thesis figure A.1: poses over time of one sample per action, front view.

    ``strips`` maps an action id to its aligned trajectory ``(T, 25, 3)``; ``n_poses``
    evenly spaced frames are drawn left to right, their colour darkening with time.
    """
    fig, axes = plt.subplots(len(strips), 1, figsize=(1.1 * n_poses, 1.9 * len(strips)),
                             squeeze=False)  # fmt: skip
    cmap = plt.get_cmap("viridis")
    for ax, (action, joints) in zip(axes[:, 0], strips.items(), strict=True):
        frames = np.linspace(0, len(joints) - 1, n_poses).round().astype(int)
        for k, t in enumerate(frames):
            pose = joints[t, :, :2] + np.array([k * spacing, 0.0])
            segments = [pose[[a, b]] for a, b in BONES]
            color = cmap(0.15 + 0.7 * k / max(1, n_poses - 1))
            ax.add_collection(LineCollection(segments, colors=[color], linewidths=1.6))
            ax.scatter(*pose.T, s=3, color=color, zorder=3)
            ax.text(k * spacing, joints[:, :, 1].min() - 0.15, f"t={t}", ha="center",
                    fontsize=6)  # fmt: skip
        ax.set_aspect("equal")
        ax.autoscale_view()
        ax.set_title(f"{action} {ACTION_NAMES.get(action, '')}", fontsize=8, loc="left")
        ax.set_axis_off()
    fig.tight_layout()
    return fig
