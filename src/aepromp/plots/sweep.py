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

from ..names import BASIS_NAMES, SPACE_NAMES, distinct, ordered, space_label
from ..prediction.compare import common_trajectories, failure_rates
from .estimates import ESTIMATES, failure_text, with_estimates
from .prediction import check_single_setting, checked_rows
from .style import MIN_FONT_PT, annotated_heatmap

#: The thesis' ProMP settings (n_basis, width): for prediction (4.4.1) and generation (4.5).
THESIS_BASIS: dict[tuple[int, float], tuple[str, str]] = {
    (25, 1e-3): ("thesis prediction setting (25, 1e-3)", "-"),
    (7, 0.05): ("thesis generation setting (7, 0.05)", "--"),
}
#: Hatching of heat-map cells with failed predictions, and of cells without a mean.
UNSTABLE_HATCH, NO_OK_HATCH = "////", "xx"
#: Face colour of heat-map cells without a trajectory that every estimate scored.
NO_OK_COLOR = "0.8"
#: Size (in) of a heat-map cell: room for two lines of :data:`MIN_FONT_PT` text.
CELL_WIDTH, CELL_HEIGHT = 0.42, 0.3
#: The narrowest heat map (in): room for its title.
MIN_PANEL_WIDTH = 1.8
#: The widest the heat maps may be together (in), besides the labels and the colour bar.
PANELS_WIDTH = 13.0
# The columns of one heat-map cell's setting.
_SETTING = ["space", "promp_basis", "n_basis", "width"]
# Heat-map cell marks: failures, no mean, a thesis setting (also the legend's).
_UNSTABLE_CELL = {"fill": False, "hatch": UNSTABLE_HATCH, "edgecolor": "0.45"}
_NO_OK_CELL = {"facecolor": NO_OK_COLOR, "hatch": NO_OK_HATCH, "edgecolor": "0.55"}
_THESIS_OUTLINE = {"fill": False, "edgecolor": "deepskyblue", "linewidth": 2.0}


def _width_label(width: float) -> str:
    """``1e-4``, ``3e-4``, ``2.5e-3``: a basis width as a heat-map column label."""
    mantissa, exponent = f"{width:.1e}".split("e")
    return f"{mantissa.rstrip('0').rstrip('.')}e{int(exponent)}"


def _sweep_cells(rows: pd.DataFrame) -> pd.DataFrame:
    """Per space, basis, n_basis, width and estimate: ``mean`` over the trajectories (of
    every action, observed fraction and seed) that every estimate of the setting scored
    (:func:`aepromp.prediction.compare.common_trajectories` within the setting), the rows
    ``n`` and their ``failures`` and ``failure_rate``
    (:func:`aepromp.prediction.compare.failure_rates`)."""
    common = pd.concat([common_trajectories(part, ["estimate"])
                        for _, part in rows.groupby(_SETTING, sort=False)])  # fmt: skip
    means = common.groupby([*_SETTING, "estimate"])["value"].mean().rename("mean")
    cells = failure_rates(rows, [*_SETTING, "estimate"])
    return cells.merge(means.reset_index(), how="left", on=[*_SETTING, "estimate"])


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


def _rate_text(rate: float) -> str:
    """A cell's failure rate in at most four characters: ``12%``, ``<1%``, ``100%``."""
    return f"{100 * rate:.0f}%" if rate >= 0.005 else "<1%"


def _sweep_text(mean: float, rate: float) -> str:
    if np.isnan(mean):
        return ""
    return _cell_number(mean) + (f"\n{_rate_text(rate)}" if rate > 0 else "")


def _mark_unstable(ax: Axes, mean: np.ndarray, rate: np.ndarray) -> None:
    """Hatch the cells with failed predictions; grey out those without a mean (no
    trajectory that every estimate scored), annotated with their failure rate."""
    for i, j in zip(*np.nonzero((rate > 0) | np.isnan(mean)), strict=True):
        if not np.isnan(mean[i, j]):
            ax.add_patch(Rectangle((j, i), 1, 1, linewidth=0, **_UNSTABLE_CELL))
            continue
        ax.add_patch(Rectangle((j, i), 1, 1, linewidth=0, **_NO_OK_CELL))
        box = {"boxstyle": "round,pad=0.1", "facecolor": "white", "lw": 0}
        ax.text(j + 0.5, i + 0.5, _rate_text(rate[i, j]), ha="center", va="center",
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
    rate = grid("failure_rate").fillna(0.0).to_numpy(float)
    text = np.vectorize(_sweep_text)(mean.to_numpy(float), rate)
    annotated_heatmap(ax, mean, text, norm, cmap, xticklabels=[_width_label(w) for w in widths])
    _mark_unstable(ax, mean.to_numpy(float), rate)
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
        Patch(
            label="n%: failure rate (nan, diverged, failed) of the cell's predictions",
            **_UNSTABLE_CELL,
        ),
        Patch(label="no trajectory that every estimate scored", **_NO_OK_CELL),
    ]
    handles += [
        Patch(linestyle=style, label=label, **_THESIS_OUTLINE)
        for _, _, label, style in thesis_cells
    ]
    fig.legend(handles=handles, loc="outside lower center", ncols=2, frameon=False)


def fig4_7_basis_sweep(rows: pd.DataFrame) -> Figure:
    """Thesis figure 4.7: ProMP prediction MSE by number of basis functions and width.

    ``rows``: the ``basis_sweep`` ProMP rows of metric ``mse`` and the estimates of
    :data:`aepromp.plots.estimates.ESTIMATES` (the sampled one, the thesis', and the
    posterior mean, ours). One heat map per space (the joint space first, then the
    autoencoders), basis (Gaussian, Von Mises) and estimate, those of a space side by side
    and two spaces a row (one if they would be wider than :data:`PANELS_WIDTH`); rows the
    number of basis functions (largest on top), columns the width. A cell is the mean over
    the trajectories (of every action, observed fraction and seed) that every estimate
    scored at its setting, on one shared log colour scale; cells with failed predictions
    are hatched and annotated with their failure rate, cells without a trajectory that
    every estimate scored are grey and cross-hatched. The thesis settings (25, 1e-3) and
    (7, 0.05) are outlined where they are on the grid.
    """
    what = "fig4_7_basis_sweep"
    rows = checked_rows(rows, what, ["experiment", "metric", "method"])
    check_single_setting(rows, ["promp_basis", "n_basis", "width"], what)
    rows = with_estimates(rows, what)
    cells = _sweep_cells(rows)
    spaces = ordered(cells["space"], list(SPACE_NAMES))
    bases = ordered(cells["promp_basis"], list(BASIS_NAMES))
    present = distinct(cells["estimate"])
    estimates = [e for e in ESTIMATES if e in present]
    degrees = sorted(cells["n_basis"].unique(), reverse=True)
    widths = sorted(cells["width"].unique())
    norm, cmap = _mse_norm(cells["mean"].dropna()), plt.get_cmap("rocket_r")
    panels = list(itertools.product(spaces, bases, estimates))
    panel_width = max(MIN_PANEL_WIDTH, CELL_WIDTH * len(widths))
    per_space = len(bases) * len(estimates)
    pairs = 2 if len(spaces) > 2 and 2 * per_space * panel_width <= PANELS_WIDTH else 1
    ncols = per_space * pairs
    nrows = -(-len(panels) // ncols)
    size = (ncols * (panel_width + 0.1) + 2.0,
            nrows * (CELL_HEIGHT * len(degrees) + 0.5) + 1.9)  # fmt: skip
    fig, grid = plt.subplots(nrows, ncols, figsize=size, squeeze=False, layout="constrained")
    axes = grid.flat[: len(panels)]
    for ax in grid.flat[len(panels) :]:
        ax.set_axis_off()
    drawn = []
    for ax, (space, basis, estimate) in zip(axes, panels, strict=True):
        part = cells[(cells["space"] == space) & (cells["promp_basis"] == basis)
                     & (cells["estimate"] == estimate)]  # fmt: skip
        title = f"{space_label(space)}, {BASIS_NAMES.get(basis, basis)}\n{ESTIMATES[estimate]}"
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
    bar.set_label(f"prediction MSE (m²) over the scored trajectories ({scale})")
    _sweep_legend(fig, _thesis_cells(degrees, widths))
    fractions = ", ".join(f"{100 * f:.0f} %" for f in sorted(rows["observed_fraction"].unique()))
    fig.suptitle(
        f"ProMP basis sweep: mean over {rows['action'].nunique()} action(s) and {fractions} "
        "observed, per setting over the trajectories that every estimate scored\n"
        + failure_text(rows, "Estimate", str, width=120),
        fontsize=9,
    )
    return fig
