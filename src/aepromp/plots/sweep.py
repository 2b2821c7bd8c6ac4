"""Thesis figure 4.7: the ProMP basis sweep, prediction MSE by the number of basis functions
and their width, as one heat map per space and basis.

The function takes the ``basis_sweep`` rows it draws, selected by
:func:`aepromp.figures.select.prediction_rows` (with the boolean column ``ok``), and returns
a matplotlib Figure (saved by :func:`aepromp.plots.save_figure`).
"""

from __future__ import annotations

import itertools

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Colormap, LogNorm, Normalize
from matplotlib.figure import Figure
from matplotlib.patches import Patch, Rectangle

from ..names import BASIS_NAMES, SPACE_NAMES, ordered, space_label
from .prediction import check_single_setting, checked_rows, not_ok_text
from .style import MIN_FONT_PT, annotated_heatmap

#: The thesis' ProMP settings (n_basis, width): for prediction (4.4.1) and generation (4.5).
THESIS_BASIS: dict[tuple[int, float], tuple[str, str]] = {
    (25, 1e-3): ("thesis prediction setting (25, 1e-3)", "-"),
    (7, 0.05): ("thesis generation setting (7, 0.05)", "--"),
}
#: Hatching of heat-map cells with some predictions that are not ok, and of cells with none ok.
UNSTABLE_HATCH, NO_OK_HATCH = "////", "xx"
#: Face colour of heat-map cells without any ok prediction.
NO_OK_COLOR = "0.8"
#: Size (in) of a heat-map cell: room for two lines of :data:`MIN_FONT_PT` text.
CELL_WIDTH, CELL_HEIGHT = 0.42, 0.3
#: The narrowest heat map (in): room for its title.
MIN_PANEL_WIDTH = 1.8
#: The widest the heat maps may be together (in), besides the labels and the colour bar.
PANELS_WIDTH = 13.0
# Heat-map cell marks: some predictions not ok, none ok, a thesis setting (also the legend's).
_UNSTABLE_CELL = {"fill": False, "hatch": UNSTABLE_HATCH, "edgecolor": "0.45"}
_NO_OK_CELL = {"facecolor": NO_OK_COLOR, "hatch": NO_OK_HATCH, "edgecolor": "0.55"}
_THESIS_OUTLINE = {"fill": False, "edgecolor": "deepskyblue", "linewidth": 2.0}


def _width_label(width: float) -> str:
    """``1e-4``, ``3e-4``, ``2.5e-3``: a basis width as a heat-map column label."""
    mantissa, exponent = f"{width:.1e}".split("e")
    return f"{mantissa.rstrip('0').rstrip('.')}e{int(exponent)}"


def _sweep_cells(rows: pd.DataFrame) -> pd.DataFrame:
    """Per space, basis, n_basis and width: ``mean`` of the ok values (over actions, observed
    fractions, trajectories and seeds), ``n_ok`` and ``n_bad`` (predictions not ok)."""
    keys = ["space", "promp_basis", "n_basis", "width"]
    cells = (
        rows.assign(ok_value=rows["value"].where(rows["ok"]))
        .groupby(keys)
        .agg(mean=("ok_value", "mean"), n_ok=("ok", "sum"), n=("ok", "size"))
        .reset_index()
    )
    return cells.assign(n_bad=cells["n"] - cells["n_ok"])


def _mse_norm(means: pd.Series) -> Normalize:
    """A log colour scale over the cell means (linear if some are not positive)."""
    if means.empty:
        return Normalize(0, 1)
    low, high = means.min(), means.max()
    if low <= 0:
        return Normalize(low, high)
    return LogNorm(low, high) if high > low else LogNorm(low / 2, high * 2)


def _cell_number(mean: float) -> str:
    """A cell mean in at most six characters: ``0.012``, ``0.0012``, ``1.2e-5``, ``1.2e2``."""
    return f"{mean:.2g}".replace("e+0", "e").replace("e-0", "e-").replace("e+", "e")


def _sweep_text(mean: float, n_bad: int) -> str:
    if np.isnan(mean):
        return ""
    return _cell_number(mean) + (f"\n×{n_bad}" if n_bad else "")


def _mark_unstable(ax: Axes, n_ok: np.ndarray, n_bad: np.ndarray) -> None:
    """Hatch the cells with predictions that are not ok; grey out those with none ok."""
    for i, j in zip(*np.nonzero(n_bad > 0), strict=True):
        if n_ok[i, j] > 0:
            ax.add_patch(Rectangle((j, i), 1, 1, linewidth=0, **_UNSTABLE_CELL))
            continue
        ax.add_patch(Rectangle((j, i), 1, 1, linewidth=0, **_NO_OK_CELL))
        box = {"boxstyle": "round,pad=0.1", "facecolor": "white", "lw": 0}
        ax.text(j + 0.5, i + 0.5, f"×{n_bad[i, j]}", ha="center", va="center",
                fontsize=MIN_FONT_PT, bbox=box)  # fmt: skip


def _thesis_cells(degrees: list, widths: list) -> list[tuple[int, int, str, str]]:
    """(row, column, label, line style) of the :data:`THESIS_BASIS` settings on the grid."""
    cells = []
    for (degree, width), (label, style) in THESIS_BASIS.items():
        columns = [j for j, w in enumerate(widths) if np.isclose(w, width)]
        if degree in degrees and columns:
            cells.append((degrees.index(degree), columns[0], label, style))
    return cells


def _sweep_panel(
    ax: Axes, cells: pd.DataFrame, degrees: list, widths: list, norm: Normalize, cmap: Colormap
) -> None:
    """The heat map of one space and basis: n_basis (rows, largest on top) x width."""

    def grid(column: str) -> pd.DataFrame:
        table = cells.pivot(index="n_basis", columns="width", values=column)
        return table.reindex(index=degrees, columns=widths)

    mean = grid("mean")
    n_ok, n_bad = (grid(c).fillna(0).to_numpy(int) for c in ("n_ok", "n_bad"))
    text = np.vectorize(_sweep_text)(mean.to_numpy(float), n_bad)
    annotated_heatmap(ax, mean, text, norm, cmap, xticklabels=[_width_label(w) for w in widths])
    _mark_unstable(ax, n_ok, n_bad)
    for i, j, label, style in _thesis_cells(degrees, widths):
        ax.add_patch(Rectangle((j, i), 1, 1, linestyle=style, label=label, zorder=4,
                               **_THESIS_OUTLINE))  # fmt: skip
    ax.tick_params(axis="x", rotation=45, labelsize=MIN_FONT_PT)
    ax.tick_params(axis="y", rotation=0, labelsize=MIN_FONT_PT)


def _label_outer(fig: Figure, axes: np.ndarray, drawn: list[bool], ncols: int) -> None:
    """Tick labels only at the left column and at the lowest drawn panel of each column
    (every heat map has the same rows and columns), with the x label; the y label once for
    the figure (a heat map may be lower than its label)."""
    for index, ax in enumerate(axes):
        below = [i for i in range(index + ncols, len(axes), ncols) if drawn[i]]
        ax.set_xlabel("" if below else "basis width")
        ax.set_ylabel("")
        ax.tick_params(labelbottom=not below, labelleft=index % ncols == 0)
    fig.supylabel("number of basis functions", fontsize=9)


def _sweep_legend(fig: Figure, thesis_cells: list[tuple[int, int, str, str]]) -> None:
    handles = [
        Patch(label="×n: n predictions not ok (nan, diverged, failed)", **_UNSTABLE_CELL),
        Patch(label="no ok prediction", **_NO_OK_CELL),
    ]
    handles += [
        Patch(linestyle=style, label=label, **_THESIS_OUTLINE)
        for _, _, label, style in thesis_cells
    ]
    fig.legend(handles=handles, loc="outside lower center", ncols=2, frameon=False)


def fig4_7_basis_sweep(rows: pd.DataFrame) -> Figure:
    """Thesis figure 4.7: ProMP prediction MSE by number of basis functions and width.

    ``rows``: the ``basis_sweep`` ProMP rows of metric ``mse`` and one estimate. One heat
    map per space (the joint space first, then the autoencoders) and basis (Gaussian, Von
    Mises), the bases of a space side by side and two spaces a row (one if they would be
    wider than :data:`PANELS_WIDTH`); rows the number of basis functions (largest on top),
    columns the width. A cell is the mean of the ok values over actions, observed fractions,
    test trajectories and seeds, on one shared log colour scale; cells with predictions that
    are not ok are hatched and annotated ``×n`` (n not ok), cells without any ok prediction
    are grey and cross-hatched. The thesis settings (25, 1e-3) and (7, 0.05) are outlined
    where they are on the grid.
    """
    what = "fig4_7_basis_sweep"
    rows = checked_rows(rows, what, ["experiment", "metric", "estimate", "method"])
    check_single_setting(rows, ["promp_basis", "n_basis", "width"], what)
    cells = _sweep_cells(rows)
    spaces = ordered(cells["space"], list(SPACE_NAMES))
    bases = ordered(cells["promp_basis"], list(BASIS_NAMES))
    degrees = sorted(cells["n_basis"].unique(), reverse=True)
    widths = sorted(cells["width"].unique())
    norm, cmap = _mse_norm(cells["mean"].dropna()), plt.get_cmap("rocket_r")
    panels = list(itertools.product(spaces, bases))
    panel_width = max(MIN_PANEL_WIDTH, CELL_WIDTH * len(widths))
    pairs = 2 if len(spaces) > 2 and 2 * len(bases) * panel_width <= PANELS_WIDTH else 1
    ncols = len(bases) * pairs
    nrows = -(-len(panels) // ncols)
    size = (ncols * (panel_width + 0.1) + 2.0,
            nrows * (CELL_HEIGHT * len(degrees) + 0.35) + 1.9)  # fmt: skip
    fig, grid = plt.subplots(nrows, ncols, figsize=size, squeeze=False, layout="constrained")
    axes = grid.flat[: len(panels)]
    for ax in grid.flat[len(panels) :]:
        ax.set_axis_off()
    drawn = []
    for ax, (space, basis) in zip(axes, panels, strict=True):
        part = cells[(cells["space"] == space) & (cells["promp_basis"] == basis)]
        title = f"{space_label(space)}, {BASIS_NAMES.get(basis, basis)}"
        drawn.append(not part.empty)
        if part.empty:
            ax.set_axis_off()
            ax.set_title(f"{title}: not run", fontsize=8)
            continue
        _sweep_panel(ax, part, degrees, widths, norm, cmap)
        ax.set_title(title, fontsize=8)
    _label_outer(fig, axes, drawn, ncols)
    scale = "log scale" if isinstance(norm, LogNorm) else "linear scale"
    bar = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=grid, shrink=0.6, pad=0.02)
    bar.set_label(f"prediction MSE (m²) of the ok predictions ({scale})")
    _sweep_legend(fig, _thesis_cells(degrees, widths))
    fractions = ", ".join(f"{100 * f:.0f} %" for f in sorted(rows["observed_fraction"].unique()))
    note = not_ok_text(rows) or "all predictions ok"
    fig.suptitle(
        f"ProMP basis sweep: mean over {rows['action'].nunique()} action(s) and "
        f"{fractions} observed; {note}",
        fontsize=9,
    )
    return fig
