"""Figures of the movement-prediction experiments: thesis section 4.4 (figures 4.7-4.17).

Every function takes a tidy table written by the prediction stage, selects the rows it needs
itself and returns a matplotlib Figure (saved by :func:`aepromp.plots.save_figure`).

``prediction`` has one row per test trajectory x method x observed x seed x metric:
``experiment`` (``basis_sweep``, ``main``, ``kl``), ``space`` (``joint`` or an autoencoder
model id), ``method`` (``promp``, ``lstm3lr``, ``gru``, ``zero_velocity``,
``constant_velocity``), the autoencoder run parameters (``model``, ``latent``, ``hidden``,
``batch_size``, ``seq_len``, ``kl_factor``, ``init_state``, ``seed``, ``epochs``; missing for
the joint space), ``action``, ``action_name``, ``sample_id``, ``observed`` (frames k),
``observed_fraction``, ``estimate`` (``mean``: the ProMP posterior mean; ``sample``: the mean
error of posterior samples), the ProMP basis (``promp_basis``, ``n_basis``, ``width``),
``metric`` (``mse`` and ``mse_latent`` over the predicted frames; ``mse_frame`` per predicted
``frame`` t, k <= t < T), ``value`` and ``status`` (``ok``, ``nan``, ``diverged`` or
``failed: <error>``). Only rows whose status is ``ok`` and whose value is finite enter a mean;
every other prediction is counted as not ok (unstable) and the count is shown.

``prediction_timing`` has one row per ``method`` (``promp``; ``movement_primitives`` for the
reference), ``space``, ``mode`` (``single`` or ``batched``) and ``observed``: ``seconds`` (median
wall time per trajectory), ``repeats``, ``n_trajectories`` and ``threads``.

``prediction_pictures`` holds the trajectories of the picture figures (4.14-4.17): per
``figure`` one strip per ``label`` in ``order`` (the ground truth first), with ``sample_id``,
``action``, ``observed``, ``mse`` and ``seconds`` (NaN for the ground truth), ``frame`` and the
75 coordinates of :data:`aepromp.tables.COORD_COLUMNS`.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import seaborn as sns
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.collections import LineCollection
from matplotlib.colors import Colormap, LogNorm, Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Rectangle
from matplotlib.ticker import MaxNLocator
from seaborn.algorithms import bootstrap

from ..actions import ACTION_NAMES
from ..skeleton import BONES
from ..tables import COORD_COLUMNS
from .autoencoders import (
    BOOT_SEED,
    MODEL_NAMES,
    THESIS_KL_FACTOR,
    _count_range,
    _require_columns,
    kl_axis,
)

#: Spaces in display order (the joint space first, then the autoencoders) and their names.
SPACE_NAMES: dict[str, str] = {"joint": "Joint space", **MODEL_NAMES}
#: Prediction methods in display order and their names.
METHOD_NAMES: dict[str, str] = {
    "promp": "ProMP",
    "lstm3lr": "LSTM-3LR",
    "gru": "GRU",
    "zero_velocity": "zero velocity",
    "constant_velocity": "constant velocity",
    "movement_primitives": "movement_primitives\n(reference)",
}
#: ProMP basis functions in display order and their names.
BASIS_NAMES: dict[str, str] = {"gaussian": "Gaussian", "vonmises": "Von Mises"}
#: Timing modes in display order.
MODES: tuple[str, ...] = ("single", "batched")
#: The thesis' ProMP settings (n_basis, width): for prediction (4.4.1) and generation (4.5).
THESIS_BASIS: dict[tuple[int, float], tuple[str, str]] = {
    (25, 1e-3): ("thesis prediction setting (25, 1e-3)", "-"),
    (7, 0.05): ("thesis generation setting (7, 0.05)", "--"),
}
#: Fewer seeds than this get a min-max interval instead of a bootstrap CI.
MIN_SEEDS_FOR_CI = 3
#: Hatching of heat-map cells with some predictions that are not ok, and of cells with none ok.
UNSTABLE_HATCH, NO_OK_HATCH = "////", "xx"
#: Face colour of heat-map cells without any ok prediction.
NO_OK_COLOR = "0.8"
#: Colour of observed poses and of the ground truth's predicted part in the picture strips.
OBSERVED_COLOR, GROUND_TRUTH_COLOR = "0.65", "0.1"

PREDICTION_COLUMNS: tuple[str, ...] = (
    "experiment", "space", "method", "model", "latent", "hidden", "batch_size", "seq_len",
    "kl_factor", "init_state", "seed", "epochs", "action", "action_name", "sample_id",
    "observed", "observed_fraction", "estimate", "promp_basis", "n_basis", "width", "metric",
    "frame", "value", "status",
)  # fmt: skip
TIMING_COLUMNS: tuple[str, ...] = (
    "method", "space", "mode", "observed", "seconds", "repeats", "n_trajectories", "threads",
)  # fmt: skip
PICTURE_COLUMNS: tuple[str, ...] = (
    "figure", "label", "order", "sample_id", "action", "observed", "mse", "seconds", "frame",
    *COORD_COLUMNS,
)  # fmt: skip
# Settings that must be constant per space and method within one plotted cell.
_SETTINGS = ("model", "latent", "hidden", "batch_size", "seq_len", "kl_factor", "init_state",
             "promp_basis", "n_basis", "width")  # fmt: skip
# Columns that identify one prediction (a prediction has one row per metric and frame).
_PREDICTION_ID = ("experiment", "space", "method", *_SETTINGS, "seed", "epochs", "sample_id",
                  "observed", "estimate")  # fmt: skip
# Heat-map cell marks: some predictions not ok, none ok, a thesis setting (also the legend's).
_UNSTABLE_CELL = {"fill": False, "hatch": UNSTABLE_HATCH, "edgecolor": "0.45"}
_NO_OK_CELL = {"facecolor": NO_OK_COLOR, "hatch": NO_OK_HATCH, "edgecolor": "0.55"}
_THESIS_OUTLINE = {"fill": False, "edgecolor": "deepskyblue", "linewidth": 2.0}


def space_label(space: str) -> str:
    """Display name of a space (``"joint"`` or an autoencoder model id)."""
    return SPACE_NAMES.get(space, space)


def method_label(method: str) -> str:
    """Display name of a prediction method."""
    return METHOD_NAMES.get(method, method)


def _ordered(values: Sequence | pd.Series, known: Sequence[str]) -> list:
    """The distinct ``values``: those in ``known`` in its order, then the rest sorted."""
    present = set(values)
    return [v for v in known if v in present] + sorted(present - set(known))


# ---------------------------------------------------------------- selecting rows


def _select(table: pd.DataFrame, what: str, **conditions: object) -> pd.DataFrame:
    """The ``prediction`` rows matching ``conditions`` (column=value, applied in order) with
    ``value`` as float and a boolean column ``ok`` (status ok and a finite value).

    Raises ValueError naming the first condition that leaves no rows and the values present.
    """
    _require_columns(table, PREDICTION_COLUMNS, "prediction")
    rows, chosen = table, []
    for column, value in conditions.items():
        matched = rows[rows[column].isin([value])]
        if matched.empty:
            present = sorted(rows[column].dropna().astype(str).unique())
            among = f" among the rows with {', '.join(chosen)}" if chosen else ""
            raise ValueError(
                f"{what}: no prediction rows with {column} {value!r}{among} (present: {present})"
            )
        chosen.append(f"{column} {value!r}")
        rows = matched
    value = rows["value"].astype(float)
    return rows.assign(value=value, ok=rows["status"].astype(str).eq("ok") & np.isfinite(value))


def _check_single_setting(rows: pd.DataFrame, by: Sequence[str], what: str) -> None:
    """Raise if one space and method mixes several settings within a plotted cell ``by``."""
    other = [c for c in _SETTINGS if c not in by]
    counts = rows.groupby(["space", "method", *by], dropna=False)[other].nunique(dropna=False)
    mixed = [c for c in other if (counts[c] > 1).any()]
    if mixed:
        raise ValueError(
            f"{what}: rows mix several values of {mixed} within one space and method; "
            "filter the table to the runs of this experiment first"
        )


def _predictions_ok(rows: pd.DataFrame) -> pd.Series:
    """Per prediction (one or more rows): whether all its rows are ok."""
    return rows.groupby(list(_PREDICTION_ID), dropna=False)["ok"].all()


def _not_ok_text(rows: pd.DataFrame) -> str:
    """``"3 of 120 predictions not ok"`` (empty if all are ok)."""
    ok = _predictions_ok(rows)
    bad = int((~ok).sum())
    return f"{bad} of {len(ok)} predictions not ok" if bad else ""


def _ok_rows(rows: pd.DataFrame, what: str) -> pd.DataFrame:
    """The ok rows; raises ValueError with the statuses if there are none."""
    ok = rows[rows["ok"]]
    if ok.empty:
        statuses = rows["status"].astype(str).value_counts().to_dict()
        raise ValueError(f"{what}: none of the selected predictions is ok (statuses: {statuses})")
    return ok


def _with_labels(rows: pd.DataFrame) -> pd.DataFrame:
    """``rows`` with the display columns ``Space``, ``Method`` and ``Action`` (which
    seaborn shows as legend headings)."""
    names = rows["action_name"].astype("string").fillna("")
    return rows.assign(
        Space=rows["space"].map(space_label),
        Method=rows["method"].map(method_label).str.replace("\n", " "),
        Action=(rows["action"].astype(str) + "\n" + names).str.strip(),
    )


def _seed_means(ok: pd.DataFrame, keys: Sequence[str]) -> pd.DataFrame:
    """Mean ``value`` of the ``ok`` rows (the test trajectories) per ``keys`` and seed."""
    return ok.groupby([*keys, "seed"], dropna=False)["value"].mean().reset_index()


def _seed_interval(values: Sequence[float]) -> tuple[float, float]:
    """Interval of a mean over seeds: the 95 % bootstrap CI (seed :data:`BOOT_SEED`) from
    :data:`MIN_SEEDS_FOR_CI` seeds on, the min-max range below."""
    values = np.asarray(values, dtype=float)
    if len(values) < MIN_SEEDS_FOR_CI:
        return float(values.min()), float(values.max())
    means = bootstrap(values, func=np.mean, n_boot=1000, seed=BOOT_SEED)
    low, high = np.percentile(means, [2.5, 97.5])
    return float(low), float(high)


def _interval_text(seeds_per_point: pd.Series) -> str:
    """What the intervals of :func:`_seed_interval` are, given the seeds behind each point."""
    if seeds_per_point.min() >= MIN_SEEDS_FOR_CI:
        return "95 % bootstrap CI"
    if seeds_per_point.max() < MIN_SEEDS_FOR_CI:
        return "min-max"
    return f"95 % bootstrap CI, min-max below {MIN_SEEDS_FOR_CI} seeds"


# ---------------------------------------------------------------- shared drawing


def _panel_title(rows: pd.DataFrame, fraction: float) -> str:
    """``"8 % observed (4 frames)"`` and the count of predictions not ok, if any."""
    part = rows[rows["observed_fraction"] == fraction]
    note = _not_ok_text(part)
    title = f"{100 * fraction:.0f} % observed ({_count_range(part['observed'])} frames)"
    return title + (f"\n{note}" if note else "")


def _fraction_axes(fractions: Sequence[float], width: float, height: float) -> np.ndarray:
    """One row of panels, one per observed fraction, sharing the y axis."""
    fig, axes = plt.subplots(
        1,
        len(fractions),
        figsize=(width * len(fractions), height),
        squeeze=False,
        sharey=True,
        layout="constrained",
    )
    return axes[0]


def _lineplot_per_fraction(
    axes: Sequence[Axes],
    data: pd.DataFrame,
    fractions: Sequence[float],
    legend: bool = False,
    **lineplot: object,
) -> None:
    """Per panel a seaborn line plot of the mean ``value`` of the rows of one observed
    fraction (``lineplot``: the other arguments); the legend, if any, on the last panel."""
    for ax, fraction in zip(axes, fractions, strict=True):
        part = data[data["observed_fraction"] == fraction]
        sns.lineplot(data=part, y="value", estimator="mean", ax=ax,
                     legend="auto" if legend and ax is axes[-1] else False, **lineplot)  # fmt: skip


def _log_if_wide(axes: Sequence[Axes], values: pd.Series, ratio: float = 30) -> None:
    """Log y axes if all ``values`` are positive and span more than ``ratio``.

    Call it after drawing: seaborn aggregates in the axis' scale (a mean on a log axis
    would be a geometric mean)."""
    if (values > 0).all() and values.max() / values.min() > ratio:
        for ax in axes:
            ax.set_yscale("log")


def _space_palette(spaces: Sequence[str]) -> dict[str, tuple]:
    """A colour per space label, fixed by the space's place in :data:`SPACE_NAMES`."""
    colours = sns.color_palette("colorblind", 10)
    known = list(SPACE_NAMES)
    return {
        space_label(s): colours[known.index(s) if s in known else (len(known) + i) % 10]
        for i, s in enumerate(spaces)
    }


def _seconds_text(seconds: float) -> str:
    """``"104 ms"`` below a second, ``"5.2 s"`` above; empty for NaN."""
    if not np.isfinite(seconds):
        return ""
    return f"{seconds * 1000:.3g} ms" if seconds < 1 else f"{seconds:.3g} s"


# ---------------------------------------------------------------- figure 4.7: basis sweep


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


def _sweep_text(mean: float, n_bad: int) -> str:
    if np.isnan(mean):
        return ""
    return f"{mean:.2g}" + (f"\n×{n_bad}" if n_bad else "")


def _mark_unstable(ax: Axes, n_ok: np.ndarray, n_bad: np.ndarray) -> None:
    """Hatch the cells with predictions that are not ok; grey out those with none ok."""
    for i, j in zip(*np.nonzero(n_bad > 0), strict=True):
        if n_ok[i, j] > 0:
            ax.add_patch(Rectangle((j, i), 1, 1, linewidth=0, **_UNSTABLE_CELL))
            continue
        ax.add_patch(Rectangle((j, i), 1, 1, linewidth=0, **_NO_OK_CELL))
        box = {"boxstyle": "round,pad=0.1", "facecolor": "white", "lw": 0}
        ax.text(j + 0.5, i + 0.5, f"×{n_bad[i, j]}", ha="center", va="center", fontsize=5.5,
                bbox=box)  # fmt: skip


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
    sns.heatmap(
        mean,
        ax=ax,
        norm=norm,
        cmap=cmap,
        cbar=False,
        annot=text,
        fmt="",
        annot_kws={"fontsize": 5.5},
        linewidths=0.5,
        linecolor="white",
        xticklabels=[_width_label(w) for w in widths],
        yticklabels=degrees,
    )
    _mark_unstable(ax, n_ok, n_bad)
    for i, j, label, style in _thesis_cells(degrees, widths):
        ax.add_patch(Rectangle((j, i), 1, 1, linestyle=style, label=label, zorder=4,
                               **_THESIS_OUTLINE))  # fmt: skip
    ax.set_xlabel("basis width")
    ax.set_ylabel("basis functions")
    ax.tick_params(axis="x", rotation=45, labelsize=6)
    ax.tick_params(axis="y", rotation=0, labelsize=6)


def _sweep_legend(fig: Figure, thesis_cells: list[tuple[int, int, str, str]]) -> None:
    handles = [
        Patch(label="×n: n predictions not ok (nan, diverged, failed)", **_UNSTABLE_CELL),
        Patch(label="no ok prediction", **_NO_OK_CELL),
    ]
    handles += [
        Patch(linestyle=style, label=label, **_THESIS_OUTLINE)
        for _, _, label, style in thesis_cells
    ]
    fig.legend(handles=handles, loc="outside lower center", ncols=2, fontsize=7, frameon=False)


def fig4_7_basis_sweep(rows: pd.DataFrame, estimate: str = "mean") -> Figure:
    """Thesis figure 4.7: ProMP prediction MSE by number of basis functions and width.

    The ``basis_sweep`` rows of metric ``mse`` (and ``estimate``): one heat map per space
    (the joint space first, then the autoencoders) and basis (Gaussian, Von Mises), rows the
    number of basis functions (largest on top), columns the width. A cell is the mean of the
    ok values over actions, observed fractions, test trajectories and seeds, on one shared
    log colour scale; cells with predictions that are not ok are hatched and annotated
    ``×n`` (n not ok), cells without any ok prediction are grey and cross-hatched. The
    thesis settings (25, 1e-3) and (7, 0.05) are outlined where they are on the grid.
    """
    what = "fig4_7_basis_sweep"
    rows = _select(
        rows, what, experiment="basis_sweep", metric="mse", estimate=estimate, method="promp"
    )
    _check_single_setting(rows, ["promp_basis", "n_basis", "width"], what)
    cells = _sweep_cells(rows)
    spaces = _ordered(cells["space"], list(SPACE_NAMES))
    bases = _ordered(cells["promp_basis"], list(BASIS_NAMES))
    degrees = sorted(cells["n_basis"].unique(), reverse=True)
    widths = sorted(cells["width"].unique())
    norm, cmap = _mse_norm(cells["mean"].dropna()), plt.get_cmap("rocket_r")
    panels = list(itertools.product(spaces, bases))
    ncols = len(bases) * (2 if len(spaces) > 2 else 1)  # two spaces side by side
    nrows = -(-len(panels) // ncols)
    size = (ncols * (1.0 + 0.5 * len(widths)) + 1.2, nrows * (0.8 + 0.3 * len(degrees)) + 0.9)
    fig, axes = plt.subplots(nrows, ncols, figsize=size, squeeze=False, layout="constrained")
    for ax in axes.flat[len(panels) :]:
        ax.set_axis_off()
    for ax, (space, basis) in zip(axes.flat, panels, strict=False):
        part = cells[(cells["space"] == space) & (cells["promp_basis"] == basis)]
        title = f"{space_label(space)}, {BASIS_NAMES.get(basis, basis)}"
        if part.empty:
            ax.set_axis_off()
            ax.set_title(f"{title}: not run", fontsize=8)
            continue
        _sweep_panel(ax, part, degrees, widths, norm, cmap)
        ax.set_title(title, fontsize=8)
    scale = "log scale" if isinstance(norm, LogNorm) else "linear scale"
    bar = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=axes, shrink=0.6, pad=0.02)
    bar.set_label(f"prediction MSE (m²) of the ok predictions ({scale})")
    _sweep_legend(fig, _thesis_cells(degrees, widths))
    fractions = ", ".join(f"{100 * f:.0f} %" for f in sorted(rows["observed_fraction"].unique()))
    note = _not_ok_text(rows) or "all predictions ok"
    fig.suptitle(
        f"ProMP basis sweep: mean over {rows['action'].nunique()} action(s) and "
        f"{fractions} observed; {note}",
        fontsize=9,
    )
    return fig


# ---------------------------------------------------------------- figure 4.9: per action


def _seed_legend(
    fig: Figure, labels: Sequence[str], palette: Mapping[str, tuple], interval: str
) -> None:
    handles = [
        Line2D([], [], color=palette[label], marker="D", ls="", label=label) for label in labels
    ]
    handles += [
        Line2D(
            [],
            [],
            color="0.5",
            marker="o",
            ls="",
            markersize=4,
            alpha=0.6,
            label="one seed (mean over test trajectories)",
        ),
        Line2D([], [], color="0.3", label=f"mean over seeds, {interval}"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncols=4, fontsize=7, frameon=False)


def _seed_points(
    ax: Axes,
    data: pd.DataFrame,
    x: str,
    order: Sequence[str],
    hue: str,
    hue_order: Sequence[str],
    palette: Mapping[str, tuple],
) -> None:
    """The seed means of ``data`` as dots and their mean over seeds as a diamond with the
    interval of :func:`_seed_interval`, per ``x`` and ``hue``."""
    common = {"data": data, "x": x, "y": "value", "hue": hue, "order": order,
              "hue_order": hue_order, "palette": palette, "ax": ax, "legend": False}  # fmt: skip
    many = len(hue_order) > 1
    sns.stripplot(**common, dodge=many, jitter=False, size=3, alpha=0.6)
    # pointplot's dodge that puts the diamonds onto stripplot's dodged dots
    sns.pointplot(**common, estimator="mean", errorbar=_seed_interval,
                  dodge=0.8 * (1 - 1 / len(hue_order)) if many else False, linestyle="none",
                  markers="D", markersize=4, err_kws={"linewidth": 1})  # fmt: skip


def fig4_9_prediction(rows: pd.DataFrame, estimate: str = "mean") -> Figure:
    """Thesis figure 4.9: ProMP prediction MSE per action and space.

    The ``main`` rows of method ``promp``, metric ``mse`` (and ``estimate``): one panel per
    observed fraction, actions on x, one colour per space (joint space first). Per space,
    action and seed the mean over the ok test trajectories is a dot; the diamond is the mean
    over seeds with a 95 % bootstrap CI (seed :data:`BOOT_SEED`), or the min-max range below
    :data:`MIN_SEEDS_FOR_CI` seeds. Log y if the values span more than a factor 30.
    """
    what = "fig4_9_prediction"
    rows = _select(rows, what, experiment="main", metric="mse", estimate=estimate, method="promp")
    _check_single_setting(rows, [], what)
    rows = _with_labels(rows)
    keys = ["Space", "Action", "observed_fraction"]
    means = _seed_means(_ok_rows(rows, what), keys)
    spaces = _ordered(rows["space"], list(SPACE_NAMES))
    labels = [space_label(s) for s in spaces]
    palette = _space_palette(spaces)
    actions = sorted(rows["Action"].unique())
    fractions = sorted(rows["observed_fraction"].unique())
    axes = _fraction_axes(fractions, 1.2 + len(actions) * (0.4 + 0.15 * len(labels)), 3.6)
    for ax, fraction in zip(axes, fractions, strict=True):
        part = means[means["observed_fraction"] == fraction]
        _seed_points(ax, part, "Action", actions, "Space", labels, palette)
        ax.set_title(_panel_title(rows, fraction), fontsize=8)
        ax.set_xlabel("")
        ax.set_ylabel("prediction MSE (m²)")
        ax.tick_params(axis="x", labelsize=7)
    _log_if_wide(axes, means["value"])
    _seed_legend(axes[0].figure, labels, palette, _interval_text(means.groupby(keys).size()))
    axes[0].figure.suptitle("ProMP prediction MSE per action and space", fontsize=10)
    return axes[0].figure


# ---------------------------------------------------------------- 4.10, 4.11, A.4-A.7: baselines


def _method_palette(methods: Sequence[str]) -> dict[str, tuple]:
    """A colour per method label, fixed by the method's place in :data:`METHOD_NAMES`."""
    colours = sns.color_palette("Set2", 8)
    known = list(METHOD_NAMES)
    return {
        method_label(m).replace("\n", " "): colours[known.index(m) if m in known else i % 8]
        for i, m in enumerate(methods)
    }


def fig_method_comparison(
    rows: pd.DataFrame, spaces: Sequence[str], per_action: bool = False, estimate: str = "mean"
) -> Figure:
    """Thesis figures 4.10, 4.11 (``per_action`` False) and A.4-A.7 (True): prediction MSE
    of every method (the ProMP and the baselines) in the latent spaces ``spaces``.

    The ``main`` rows of metric ``mse`` (and ``estimate``) of ``spaces``: per method, space,
    observed fraction (and action) and seed the mean over the ok test trajectories (all
    actions pooled unless ``per_action``) as a dot, the mean over seeds as a diamond with
    the interval of :func:`_seed_interval`. One panel per observed fraction, spaces on x;
    per action: a panel per space and fraction, actions on x.
    """
    what = "fig_method_comparison"
    rows = _select(rows, what, experiment="main", metric="mse", estimate=estimate)
    rows = rows[rows["space"].isin(spaces)]
    if rows.empty:
        raise ValueError(f"{what}: no main mse rows of the spaces {list(spaces)}")
    rows = _with_labels(rows)
    keys = ["Space", "Method", "observed_fraction", *(["Action"] if per_action else [])]
    means = _seed_means(_ok_rows(rows, what), keys)
    methods = _ordered(rows["method"], list(METHOD_NAMES))
    palette = _method_palette(methods)
    labels = list(palette)
    present = _ordered(rows["space"], list(SPACE_NAMES))
    fractions = sorted(rows["observed_fraction"].unique())
    actions = sorted(rows["Action"].unique())
    panels = [(space, f) for space in (present if per_action else [None]) for f in fractions]
    n_x = len(actions) if per_action else len(present)
    ncols = len(fractions)
    fig, axes = plt.subplots(len(panels) // ncols, ncols, squeeze=False, sharey=True,
                             figsize=(ncols * (1.2 + n_x * (0.3 + 0.14 * len(labels))),
                                      0.6 + 3.0 * len(panels) // ncols),
                             layout="constrained")  # fmt: skip
    for ax, (space, fraction) in zip(axes.flat, panels, strict=True):
        part = means[means["observed_fraction"] == fraction]
        if per_action:
            part = part[part["Space"] == space_label(space)]
            _seed_points(ax, part, "Action", actions, "Method", labels, palette)
            title = _panel_title(rows[rows["space"] == space], fraction)
            ax.set_title(f"{space_label(space)}: {title}", fontsize=8)
        else:
            order = [space_label(s) for s in present]
            _seed_points(ax, part, "Space", order, "Method", labels, palette)
            ax.set_title(_panel_title(rows, fraction), fontsize=8)
        ax.set_xlabel("")
        ax.set_ylabel("prediction MSE (m²)")
        ax.tick_params(axis="x", labelsize=7)
    _log_if_wide(list(axes.flat), means["value"])
    _seed_legend(fig, labels, palette, _interval_text(means.groupby(keys).size()))
    scope = "per action" if per_action else "over the actions"
    fig.suptitle(f"Prediction MSE of the ProMP and the baselines, {scope}", fontsize=10)
    return fig


# ---------------------------------------------------------------- calibration

#: Nominal value of each calibration metric (None: no nominal value).
CALIBRATION_TARGETS: dict[str, float | None] = {
    "coverage_50": 0.5,
    "coverage_95": 0.95,
    "nll": None,
}
CALIBRATION_LABELS = {
    "coverage_50": "coverage of the central 50 % interval",
    "coverage_95": "coverage of the central 95 % interval",
    "nll": "negative log-likelihood per coordinate",
}


def fig_calibration(rows: pd.DataFrame) -> Figure:
    """Calibration of the ProMP's predictive distribution per space (joint space: the
    posterior's Gaussian; latent spaces: the Gaussian of the decoded posterior samples).

    The ``main`` rows of method ``promp`` and estimate ``predictive``: per calibration
    metric a panel, spaces on x, observed fraction as hue; dots are seed means over the ok
    test trajectories, diamonds the mean over seeds with its interval; the nominal coverage
    is a dashed line.
    """
    what = "fig_calibration"
    rows = _select(rows, what, experiment="main", estimate="predictive", method="promp")
    rows = _with_labels(rows).assign(
        Observed=lambda r: (100 * r["observed_fraction"]).round().astype(int).astype(str) + " %"
    )
    ok = _ok_rows(rows, what)
    metrics = [m for m in CALIBRATION_TARGETS if m in set(ok["metric"])]
    spaces = [space_label(s) for s in _ordered(rows["space"], list(SPACE_NAMES))]
    fractions = sorted(rows["Observed"].unique(), key=lambda t: int(t.split()[0]))
    palette = dict(zip(fractions, sns.color_palette("colorblind", len(fractions)), strict=True))
    fig, axes = plt.subplots(1, len(metrics), figsize=(1.5 + 1.3 * len(spaces) * len(metrics),
                             3.6), squeeze=False, layout="constrained")  # fmt: skip
    for ax, metric in zip(axes[0], metrics, strict=True):
        part = _seed_means(ok[ok["metric"] == metric], ["Space", "Observed"])
        _seed_points(ax, part, "Space", spaces, "Observed", fractions, palette)
        target = CALIBRATION_TARGETS[metric]
        if target is not None:
            ax.axhline(target, color="0.3", ls="--", lw=1, zorder=0)
            ax.set_ylim(0, 1.02)
        ax.set_title(CALIBRATION_LABELS[metric], fontsize=8)
        ax.set_xlabel("")
        ax.set_ylabel("")
        ax.tick_params(axis="x", labelsize=7, rotation=20)
    _seed_legend(fig, fractions, palette, "min-max or 95 % bootstrap CI over seeds")
    fig.suptitle("Calibration of the ProMP's predictive distribution (dashed: nominal)",
                 fontsize=10)  # fmt: skip
    return fig


# ---------------------------------------------------------------- figures 4.12, 4.13: KL


def fig_kl_prediction(rows: pd.DataFrame, model: str, estimate: str = "mean") -> Figure:
    """Thesis figures 4.12 (``model="lstm_vae"``) and 4.13 (``"lstm_vae_linear"``): ProMP
    prediction MSE against the KL factor of the autoencoder, per action.

    The ``kl`` rows of space ``model``, method ``promp``, metric ``mse`` (and ``estimate``):
    one panel per observed fraction, one line per action through the mean over seeds of the
    mean over the ok test trajectories, with the interval of :func:`_seed_interval`. The KL
    factor is on a symmetric-log axis whose shaded linear part holds 0; the thesis' choice
    of :data:`aepromp.plots.autoencoders.THESIS_KL_FACTOR` is dashed where it is on the grid.
    """
    what = f"fig_kl_prediction (space {model!r})"
    rows = _select(
        rows, what, experiment="kl", metric="mse", estimate=estimate, method="promp", space=model
    )
    _check_single_setting(rows, ["kl_factor"], what)
    rows = _with_labels(rows).astype({"kl_factor": float})
    means = _seed_means(_ok_rows(rows, what), ["kl_factor", "Action", "observed_fraction"])
    factors = np.sort(rows["kl_factor"].dropna().unique())
    actions = sorted(rows["Action"].unique())
    palette = dict(zip(actions, sns.color_palette("colorblind", len(actions)), strict=True))
    fractions = sorted(rows["observed_fraction"].unique())
    axes = _fraction_axes(fractions, 4.4, 3.4)
    _lineplot_per_fraction(
        axes, means, fractions, x="kl_factor", hue="Action", hue_order=actions, palette=palette,
        errorbar=_seed_interval, err_style="bars", marker="o",
    )  # fmt: skip
    for ax, fraction in zip(axes, fractions, strict=True):
        kl_axis(ax, factors)
        if THESIS_KL_FACTOR in factors:
            ax.axvline(THESIS_KL_FACTOR, color="C3", ls="--", lw=1, zorder=1)
        ax.set_title(_panel_title(rows, fraction), fontsize=8)
        ax.set_xlabel("KL factor (0, then log scale)" if factors.min() == 0 else "KL factor")
        ax.set_ylabel("prediction MSE (m²)")
    _log_if_wide(axes, means["value"])
    handles = [
        Line2D([], [], color=palette[a], marker="o", label=a.replace("\n", " ")) for a in actions
    ]
    if THESIS_KL_FACTOR in factors:
        handles.append(Line2D([], [], color="C3", ls="--", lw=1, label="thesis choice $10^{-6}$"))
    fig = axes[0].figure
    fig.legend(handles=handles, loc="outside lower center", ncols=3, fontsize=7, frameon=False)
    n_seeds = means.groupby(["kl_factor", "Action", "observed_fraction"]).size()
    fig.suptitle(
        f"{space_label(model)}-ProMP: prediction MSE by KL factor (mean over "
        f"{_count_range(n_seeds)} seed(s), {_interval_text(n_seeds)})",
        fontsize=10,
    )
    return fig


# ---------------------------------------------------------------- MSE per predicted frame


def fig_prediction_horizon(rows: pd.DataFrame, estimate: str = "mean", fps: float = 30.0) -> Figure:
    """Prediction MSE per predicted frame against the frames after the last observed one.

    The ``main`` rows of metric ``mse_frame`` (and ``estimate``): one column of panels per
    observed fraction, x the horizon t - k + 1 (and milliseconds at ``fps`` on the top
    axis), lines through the mean of the ok values over test trajectories, actions and seeds
    with seaborn's 95 % bootstrap band (seed :data:`BOOT_SEED`), log y. The first row has
    one line per space of the ProMP; when there are other methods, a second row compares
    every method (one line each) in the spaces where all of them ran (pooled).
    """
    what = "fig_prediction_horizon"
    rows = _select(rows, what, experiment="main", metric="mse_frame", estimate=estimate)
    if rows["frame"].isna().any():
        raise ValueError(f"{what}: mse_frame rows without a frame")
    _check_single_setting(rows, [], what)
    rows = _with_labels(rows)
    ok = _ok_rows(rows, what)
    ok = ok.assign(horizon=(ok["frame"] - ok["observed"] + 1).astype(int))
    methods = _ordered(rows["method"], list(METHOD_NAMES))
    promp = ok[ok["method"] == "promp"] if "promp" in methods else ok[ok["method"] == methods[0]]
    spaces = _ordered(promp["space"], list(SPACE_NAMES))
    shared = set.intersection(*(set(rows.loc[rows["method"] == m, "space"]) for m in methods))
    compare = ok[ok["space"].isin(shared)] if len(methods) > 1 else None
    fractions = sorted(rows["observed_fraction"].unique())
    n_rows = 1 if compare is None or compare.empty else 2
    fig, grid = plt.subplots(n_rows, len(fractions), figsize=(4.8 * len(fractions), 3.4 * n_rows),
                             squeeze=False, sharey=True, layout="constrained")  # fmt: skip
    _lineplot_per_fraction(
        grid[0], promp, fractions, legend=True, x="horizon", hue="Space",
        hue_order=[space_label(s) for s in spaces], palette=_space_palette(spaces),
        errorbar=("ci", 95), seed=BOOT_SEED,
    )  # fmt: skip
    if n_rows == 2:
        palette = _method_palette(methods)
        _lineplot_per_fraction(
            grid[1], compare, fractions, legend=True, x="horizon", hue="Method",
            hue_order=list(palette), palette=palette, errorbar=("ci", 95), seed=BOOT_SEED,
        )  # fmt: skip
    shared_names = ", ".join(space_label(s) for s in _ordered(shared, list(SPACE_NAMES)))
    for row, axes in enumerate(grid):
        for ax, fraction in zip(axes, fractions, strict=True):
            top = ax.secondary_xaxis(
                "top", functions=(lambda h: h * 1000 / fps, lambda ms: ms * fps / 1000)
            )
            ax.xaxis.set_major_locator(MaxNLocator(integer=True))
            top.set_xlabel(f"ms after the last observed frame ({fps:g} fps)", fontsize=7)
            scope = "ProMP per space" if row == 0 else f"every method in {shared_names}"
            ax.set_title(f"{scope}: {_panel_title(rows, fraction)}", fontsize=8)
            ax.set_xlabel("frames after the last observed frame (t - k + 1)")
            ax.set_ylabel("prediction MSE per frame (m²)")
        sns.move_legend(axes[-1], "upper left", bbox_to_anchor=(1.02, 1), fontsize=7)
    _log_if_wide(list(grid.flat), ok["value"], ratio=1)
    fig.suptitle("MSE per predicted frame (mean over test trajectories, actions and seeds; "
                 "95 % bootstrap band)", fontsize=9)  # fmt: skip
    return fig


# ---------------------------------------------------------------- figure 4.8: timing


def _timing_variant(method: str, mode: str) -> str:
    """The legend entry of a timing bar: the method (unless the ProMP) and the mode."""
    name = method_label(method).replace("\n", " ")
    return f"{mode} prediction" if method == "promp" else f"{name}, {mode}"


def _timing_rows(timing: pd.DataFrame) -> pd.DataFrame:
    """The timing rows with a finite time, one per method, space, mode and observed, with
    their ``space_name`` (the x label) and ``variant`` (the bar colour)."""
    _require_columns(timing, TIMING_COLUMNS, "prediction_timing")
    rows = timing[np.isfinite(timing["seconds"].astype(float))]
    if rows.empty:
        raise ValueError("fig4_8_timing: no prediction_timing rows with a finite time")
    keys = ["method", "space", "mode", "observed"]
    repeated = rows[rows.duplicated(keys, keep=False)]
    if not repeated.empty:
        first = dict(zip(keys, repeated[keys].iloc[0], strict=True))
        raise ValueError(f"fig4_8_timing: several timing rows for {first}; keep one per {keys}")
    variants = [_timing_variant(m, o) for m, o in zip(rows["method"], rows["mode"], strict=True)]
    return rows.assign(space_name=rows["space"].map(space_label), variant=variants)


def fig4_8_timing(timing: pd.DataFrame, references: Mapping[str, float] | None = None) -> Figure:
    """Thesis figure 4.8: time to predict one trajectory per space, method and mode.

    One panel per observed count; per space (x, joint space first) one bar per method and
    mode (hue: the ProMP one at a time and batched, then other methods such as the
    frame-by-frame ``movement_primitives`` reference), labelled with the time, on a log y
    axis. ``references`` maps a label to seconds drawn as horizontal lines, e.g. the
    thesis' ``{"thesis: joint space": 5.0, "thesis: AE-ProMP": 0.1}``.
    """
    rows = _timing_rows(timing)
    references = dict(references or {})
    spaces = [space_label(s) for s in _ordered(rows["space"], list(SPACE_NAMES))]
    variants = [
        _timing_variant(method, mode)
        for method in _ordered(rows["method"], list(METHOD_NAMES))
        for mode in _ordered(rows["mode"], MODES)
        if ((rows["method"] == method) & (rows["mode"] == mode)).any()
    ]
    palette = dict(zip(variants, sns.color_palette("colorblind", len(variants)), strict=True))
    observed = sorted(rows["observed"].unique())
    width = (1.5 + (0.35 + 0.28 * len(variants)) * len(spaces)) * len(observed)
    fig, axes = plt.subplots(1, len(observed), figsize=(width, 3.8), squeeze=False,
                             sharey=True, layout="constrained")  # fmt: skip
    styles = itertools.cycle(["--", ":", "-.", (0, (5, 1, 1, 1))])
    lines = {label: next(styles) for label in references}
    for ax, k in zip(axes[0], observed, strict=True):
        sns.barplot(
            data=rows[rows["observed"] == k], x="space_name", y="seconds", hue="variant",
            order=spaces, hue_order=variants, palette=palette, errorbar=None, ax=ax,
            legend=False,
        )  # fmt: skip
        for container in ax.containers:
            ax.bar_label(container, fmt=_seconds_text, fontsize=5, padding=1, rotation=90)
        for label, seconds in references.items():
            ax.axhline(seconds, color="0.3", ls=lines[label], lw=1, zorder=0)
        ax.set_yscale("log")
        ax.set_title(f"{k} observed frames", fontsize=9)
        ax.set_xlabel("")
        ax.set_ylabel("seconds per trajectory (log scale)")
        ax.tick_params(axis="x", labelsize=7, rotation=20)
    handles = [Patch(color=palette[v], label=v) for v in variants]
    handles += [
        Line2D([], [], color="0.3", ls=style, lw=1, label=label) for label, style in lines.items()
    ]
    fig.legend(handles=handles, loc="outside lower center", ncols=5, fontsize=7, frameon=False)
    fig.suptitle(
        f"Time to predict one trajectory (median of {_count_range(rows['repeats'])} "
        f"repeats, {_count_range(rows['threads'])} thread(s))",
        fontsize=10,
    )
    return fig


# ---------------------------------------------------------------- figures 4.14-4.17: pictures


def _pose_frames(n_frames: int, observed: int, n_poses: int) -> list[int]:
    """``n_poses`` evenly spaced frames, plus the last observed and the first predicted one."""
    frames = set(np.linspace(0, n_frames - 1, n_poses).round().astype(int).tolist())
    if 0 < observed < n_frames:
        frames |= {observed - 1, observed}
    return sorted(frames)


def _draw_pose(ax: Axes, pose: np.ndarray, color: object) -> None:
    """One skeleton ``(25, 2)`` as bones and joints."""
    ax.add_collection(
        LineCollection([pose[[a, b]] for a, b in BONES], colors=[color], linewidths=1.4)
    )
    ax.scatter(*pose.T, s=2, color=color, zorder=3)


def _draw_strip(
    ax: Axes, joints: np.ndarray, observed: int, color: object, n_poses: int, spacing: float
) -> None:
    """Front view of one trajectory ``(T, 25, 3)``: poses left to right, the observed ones
    grey, a dashed red line where the prediction starts."""
    frames = _pose_frames(len(joints), observed, n_poses)
    floor = np.nanmin(joints[:, :, 1]) - 0.15
    for slot, t in enumerate(frames):
        pose = joints[t, :, :2] + [slot * spacing, 0.0]
        _draw_pose(ax, pose, OBSERVED_COLOR if t < observed else color)
        ax.text(slot * spacing, floor, f"t={t}", ha="center", fontsize=6)
    if 0 < observed < len(joints):
        ax.axvline((frames.index(observed) - 0.5) * spacing, color="C3", ls="--", lw=1)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_axis_off()


def _strip_title(label: str, strip: pd.DataFrame) -> str:
    """The label, and for a prediction ``"MSE x m², y ms"``."""
    mse, seconds = float(strip["mse"].iloc[0]), float(strip["seconds"].iloc[0])
    if np.isnan(mse):
        return label
    time = _seconds_text(seconds)
    return f"{label}: MSE {mse:.3g} m²" + (f", {time}" if time else "")


def _picture_strips(rows: pd.DataFrame) -> list[tuple[str, pd.DataFrame]]:
    """(label, rows sorted by frame) per strip in ``order``; raises unless the rows are one
    figure's and every strip has the frames 0..T-1 once and one observed count."""
    _require_columns(rows, PICTURE_COLUMNS, "prediction_pictures")
    figures = sorted(rows["figure"].dropna().unique())
    if len(figures) != 1:
        raise ValueError(
            f"prediction_strips_figure: expected the rows of one figure, got {figures}"
        )
    strips = []
    for (_, label), strip in rows.groupby(["order", "label"], sort=True):
        strip = strip.sort_values("frame")
        if (strip["frame"].to_numpy() != np.arange(len(strip))).any():
            raise ValueError(
                f"prediction_strips_figure: strip {label!r} lacks frames 0..T-1 once each"
            )
        if strip["observed"].nunique() != 1:
            raise ValueError(
                f"prediction_strips_figure: strip {label!r} has several observed counts"
            )
        strips.append((label, strip))
    return strips


def prediction_strips_figure(rows: pd.DataFrame, n_poses: int = 8, spacing: float = 0.6) -> Figure:
    """Thesis figures 4.14-4.17: the ground truth and predicted trajectories as pose strips.

    ``rows``: the ``prediction_pictures`` rows of one figure. One strip per ``label`` in
    ``order``, front view, ``n_poses`` evenly spaced frames plus the last observed and the
    first predicted one; observed frames grey, predicted ones in the strip's colour (the
    ground truth, whose ``mse`` is NaN, in black), a dashed red line where the prediction
    starts; each prediction titled with its MSE and time.
    """
    strips = _picture_strips(rows)
    observed = [int(strip["observed"].iloc[0]) for _, strip in strips]
    n_slots = max(
        len(_pose_frames(len(s), k, n_poses)) for (_, s), k in zip(strips, observed, strict=True)
    )
    fig, axes = plt.subplots(
        len(strips),
        1,
        figsize=(1.0 * n_slots, 1.9 * len(strips) + 0.5),
        squeeze=False,
        layout="constrained",
    )
    palette = sns.color_palette("colorblind", len(strips))
    for i, (ax, (label, strip)) in enumerate(zip(axes[:, 0], strips, strict=True)):
        color = GROUND_TRUTH_COLOR if strip["mse"].isna().all() else palette[i]
        joints = strip[COORD_COLUMNS].to_numpy(float).reshape(len(strip), -1, 3)
        _draw_strip(ax, joints, observed[i], color, n_poses, spacing)
        ax.set_title(_strip_title(label, strip), fontsize=8, loc="left")
    first = strips[0][1]
    action = str(first["action"].iloc[0])
    name = ACTION_NAMES.get(action, "")
    fig.suptitle(
        f"{action} {name}, sample {first['sample_id'].iloc[0]}: "
        f"{observed[0]} of {len(first)} frames observed",
        fontsize=9,
    )
    handles = [
        Line2D([], [], color=OBSERVED_COLOR, lw=1.4, label="observed frames"),
        Line2D([], [], color="C3", ls="--", lw=1, label="prediction starts"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncols=2, fontsize=7, frameon=False)
    return fig
