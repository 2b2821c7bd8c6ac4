"""The claims figure: every checked claim of the thesis, its measurement and its verdict
(:mod:`aepromp.claims`)."""

from __future__ import annotations

from collections.abc import Mapping

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import seaborn as sns
from matplotlib.figure import Figure

from ..claims.rule import DOES_NOT_HOLD, HOLDS, INCONCLUSIVE, claimed_side
from .style import MIN_FONT_PT

#: The colour of each verdict (colorblind palette: green, vermillion, grey).
VERDICT_COLORS: dict[str, tuple] = dict(
    zip((HOLDS, DOES_NOT_HOLD, INCONCLUSIVE),
        [sns.color_palette("colorblind")[i] for i in (2, 3, 7)], strict=True)
)  # fmt: skip
#: Height of one claim's row (inches) and the widths (inches) of the text columns: id,
#: section, claim, measurement, verdict; then the panel of the ranges.
ROW_IN = 0.22
COLUMNS_IN = (2.5, 0.55, 6.2, 2.1, 0.9)
RANGE_IN = 2.4


def measurement_text(measured: float, low: float, high: float) -> str:
    """``"+0.12 [-0.03, +0.4]"``, or "not measured" for NaN."""
    if not np.isfinite(measured):
        return "not measured"
    return f"{measured:+.3g} [{low:+.3g}, {high:+.3g}]"


def fig_claims(rows: pd.DataFrame, sides: Mapping[str, tuple[float, bool]]) -> Figure:
    """One row per claim of ``rows`` (a ``claims`` table, in its order): its id, thesis
    section, statement, measurement (mean [min, max] over its units) and verdict in the
    verdict's colour, and on the right the range relative to the claim's threshold
    (``sides``: claim id -> threshold and whether the claim puts the values above it;
    :func:`aepromp.claims.rule.claimed_side`), the claimed side to the right of the dashed
    line at the threshold."""
    if rows.empty:
        raise ValueError("fig_claims: no claims")
    n = len(rows)
    height = ROW_IN * n + 0.9
    fig = plt.figure(figsize=(sum(COLUMNS_IN) + RANGE_IN, height))
    grid = fig.add_gridspec(1, 2, width_ratios=[sum(COLUMNS_IN), RANGE_IN], wspace=0.02,
                            left=0.005, right=0.995, top=1 - 0.45 / height,
                            bottom=0.45 / height)  # fmt: skip
    text_ax, range_ax = fig.add_subplot(grid[0]), fig.add_subplot(grid[1])
    y = np.arange(n)[::-1].astype(float)
    _text_columns(text_ax, rows, y)
    _ranges(range_ax, rows, sides, y)
    for ax in (text_ax, range_ax):
        ax.set_ylim(-0.6, n - 0.4)
    return fig


def _text_columns(ax, rows: pd.DataFrame, y: np.ndarray) -> None:
    starts = np.cumsum([0.0, *COLUMNS_IN[:-1]]) / sum(COLUMNS_IN)
    headers = ("claim", "section", "the thesis' statement", "measured [low, high]", "verdict")
    ax.set_xlim(0, 1)
    ax.set_axis_off()
    for x, header in zip(starts, headers, strict=True):
        ax.text(x, len(rows) - 0.2, header, fontsize=8, fontweight="bold", va="bottom")
    for row, height in zip(rows.itertuples(), y, strict=True):
        colour = VERDICT_COLORS.get(row.verdict, "black")
        cells = (row.claim_id, row.section, row.claim,
                 measurement_text(row.measured, row.low, row.high), row.verdict)  # fmt: skip
        for x, cell in zip(starts, cells, strict=True):
            ax.text(x, height, cell, fontsize=MIN_FONT_PT, va="center",
                    color=colour if cell == row.verdict else "black")  # fmt: skip


def _ranges(ax, rows: pd.DataFrame, sides: Mapping[str, tuple[float, bool]], y) -> None:
    ax.axvline(0, color="0.3", ls="--", lw=0.8)
    for row, height in zip(rows.itertuples(), y, strict=True):
        colour = VERDICT_COLORS.get(row.verdict, "black")
        if not np.isfinite(row.measured) or row.claim_id not in sides:
            ax.text(0.05, height, "not measured", fontsize=MIN_FONT_PT, va="center", color=colour)
            continue
        middle, low, high = claimed_side(row.measured, row.low, row.high, *sides[row.claim_id])
        ax.plot([low, high], [height, height], color=colour, lw=2, solid_capstyle="butt")
        ax.plot([middle], [height], "o", color=colour, ms=4)
    ax.set_xlim(-1.15, 1.15)
    ax.set_yticks([])
    ax.set_xticks([-1, 0, 1], ["against", "threshold", "claimed"])
    ax.tick_params(labelsize=MIN_FONT_PT)
    ax.set_xlabel("range over the units, scaled per claim", fontsize=MIN_FONT_PT)
    ax.grid(axis="y", visible=False)
