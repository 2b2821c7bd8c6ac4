"""The claims figure: every checked claim of the thesis, its measurement and its verdict
(:mod:`aepromp.claims`)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import seaborn as sns
from matplotlib.figure import Figure

from ..claims.rule import DOES_NOT_HOLD, HOLDS, INCONCLUSIVE, NO_DIFFERENCE, claimed_side
from .style import MIN_FONT_PT

#: The colour of each verdict (colorblind palette: green, vermillion, blue, grey).
VERDICT_COLORS: dict[str, tuple] = dict(
    zip((HOLDS, DOES_NOT_HOLD, NO_DIFFERENCE, INCONCLUSIVE),
        [sns.color_palette("colorblind")[i] for i in (2, 3, 0, 7)], strict=True)
)  # fmt: skip
#: The effects beyond this many margins are drawn at the panel's edge (with an arrow).
EDGE = 6.0
#: Height of one claim's row (inches) and the widths (inches) of the text columns: id,
#: section, claim, measurement, verdict; then the panel of the intervals.
ROW_IN = 0.22
COLUMNS_IN = (2.4, 0.5, 6.6, 2.2, 1.4)
RANGE_IN = 2.7


def measurement_text(measured: float, low: float, high: float) -> str:
    """``"+0.12 [-0.03, +0.4]"``, or "not measured" for NaN."""
    if not np.isfinite(measured):
        return "not measured"
    return f"{measured:+.3g} [{low:+.3g}, {high:+.3g}]"


def fig_claims(rows: pd.DataFrame) -> Figure:
    """One row per claim of ``rows`` (a ``claims`` table, in its order): its id, thesis
    section, statement, measurement (mean [95 % interval] over its units) and verdict in the
    verdict's colour, and on the right the mean effect and its interval in units of the
    claim's margin (:func:`aepromp.claims.rule.claimed_side`): the threshold at 0 (dashed),
    the region of no meaningful difference shaded from -1 to 1, the claimed side right."""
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
    _intervals(range_ax, rows, y)
    for ax in (text_ax, range_ax):
        ax.set_ylim(-0.6, n - 0.4)
    return fig


def _text_columns(ax, rows: pd.DataFrame, y: np.ndarray) -> None:
    starts = np.cumsum([0.0, *COLUMNS_IN[:-1]]) / sum(COLUMNS_IN)
    headers = ("claim", "section", "the thesis' statement", "measured [95 % CI]", "verdict")
    ax.set_xlim(0, 1)
    ax.set_axis_off()
    for x, header in zip(starts, headers, strict=True):
        ax.text(x, len(rows) - 0.2, header, fontsize=8, fontweight="bold", va="bottom")
    for row, height in zip(rows.itertuples(), y, strict=True):
        colour = VERDICT_COLORS.get(row.verdict, "black")
        cells = (row.claim_id, row.section, row.claim,
                 measurement_text(row.measured, row.ci_low, row.ci_high), row.verdict)  # fmt: skip
        for x, cell in zip(starts, cells, strict=True):
            ax.text(x, height, cell, fontsize=MIN_FONT_PT, va="center",
                    color=colour if cell == row.verdict else "black")  # fmt: skip


def _intervals(ax, rows: pd.DataFrame, y) -> None:
    ax.axvspan(-1, 1, color="0.9", lw=0)
    ax.axvline(0, color="0.3", ls="--", lw=0.8)
    for row, height in zip(rows.itertuples(), y, strict=True):
        colour = VERDICT_COLORS.get(row.verdict, "black")
        if not (np.isfinite(row.ci_low) and np.isfinite(row.ci_high)):
            ax.text(-EDGE + 0.2, height, "not measured" if not row.n_units else "one unit",
                    fontsize=MIN_FONT_PT, va="center", color=colour)  # fmt: skip
            continue
        effects = claimed_side(row.measured, row.ci_low, row.ci_high, row.threshold,
                               row.side == "above", row.margin)  # fmt: skip
        middle, low, high = np.clip(effects, -EDGE, EDGE)
        ax.plot([low, high], [height, height], color=colour, lw=2, solid_capstyle="butt")
        ax.plot([middle], [height], "o", color=colour, ms=4)
        for end, clipped in ((low, effects[1] < -EDGE), (high, effects[2] > EDGE)):
            if clipped:
                ax.plot([end], [height], ">" if end > 0 else "<", color=colour, ms=4)
    ax.set_xlim(-EDGE - 0.3, EDGE + 0.3)
    ax.set_yticks([])
    ax.set_xticks([-EDGE, -1, 0, 1, EDGE], [f"<= -{EDGE:g}", "-1", "0", "1", f">= {EDGE:g}"])
    ax.tick_params(labelsize=MIN_FONT_PT)
    ax.set_xlabel("mean effect [95 % CI] in margins, claimed side right", fontsize=MIN_FONT_PT)
    ax.grid(axis="y", visible=False)
