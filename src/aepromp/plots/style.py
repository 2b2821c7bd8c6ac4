"""The look shared by every figure: colours and palettes, the intervals over seeds, the
minimum text size, and the axis and legend helpers that several sections use.

Display names and their order are :mod:`aepromp.names` (they label tables too).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import seaborn as sns
from matplotlib.axes import Axes
from matplotlib.collections import QuadMesh
from matplotlib.colors import Colormap, Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from seaborn.utils import relative_luminance

from ..intervals import MIN_SEEDS_FOR_CI, seed_interval
from ..methods import method_spec
from ..names import (
    METHOD_NAMES,
    MODEL_NAMES,
    SPACE_NAMES,
    generator_kind,
    generator_label,
    generator_order,
    method_label,
    space_label,
)

#: The smallest text of a figure (pt): every label, tick and annotation is at least this.
MIN_FONT_PT = 7.0
#: KL factor the thesis keeps for later experiments (section 4.3.3), marked on KL axes.
THESIS_KL_FACTOR = 1e-6
#: Colour of observed poses, and of the ground truth and real motion.
OBSERVED_COLOR, GROUND_TRUTH_COLOR = "0.65", "0.1"


# ---------------------------------------------------------------- palettes


def model_colors() -> dict[str, tuple]:
    """A colour per autoencoder model id, by its place in :data:`aepromp.names.MODEL_NAMES`."""
    return dict(zip(MODEL_NAMES, sns.color_palette("colorblind", len(MODEL_NAMES)), strict=True))


def space_palette(spaces: Sequence[str]) -> dict[str, tuple]:
    """A colour per space label, fixed by the space's place in :data:`SPACE_NAMES`."""
    colours = sns.color_palette("colorblind", 10)
    known = list(SPACE_NAMES)
    return {
        space_label(s): colours[known.index(s) if s in known else (len(known) + i) % 10]
        for i, s in enumerate(spaces)
    }


def method_palette(methods: Sequence[str]) -> dict[str, tuple]:
    """A colour per method label, fixed by the method's place in :data:`METHOD_NAMES` (the
    registry :data:`aepromp.methods.METHODS`: a distinct colour for each of its methods);
    ValueError naming a method that is not registered."""
    for method in methods:
        method_spec(method)  # ValueError naming a method that is not registered
    colours, known = method_colours(), list(METHOD_NAMES)
    return {method_label(m).replace("\n", " "): colours[known.index(m)] for m in methods}


def method_colours() -> list[tuple]:
    """One distinct colour per registered method, in registry order: Set2, then Dark2."""
    colours = sns.color_palette("Set2", 8) + sns.color_palette("Dark2", 8)
    if len(METHOD_NAMES) > len(colours):
        raise ValueError(f"{len(METHOD_NAMES)} methods, but {len(colours)} method colours")
    return colours[: len(METHOD_NAMES)]


def generator_palette(generators: Iterable[tuple[str, str]]) -> dict[str, object]:
    """A colour per generator label (in display order): real motion black, the others the
    colorblind palette in turn, then its dark variant (20 distinct colours: the default
    config has 15 generators)."""
    colours = sns.color_palette("colorblind", 10) + sns.color_palette("dark", 10)
    generated = [g for g in generator_order(generators) if generator_kind(g[0]) != "real"]
    palette = {generator_label(*g): colours[i % len(colours)] for i, g in enumerate(generated)}
    return {**palette, generator_label("real", "real"): GROUND_TRUTH_COLOR}


def hue_palette(values: Sequence[str], name: str = "colorblind") -> dict[str, tuple]:
    """A colour per value of ``values``, in order."""
    return dict(zip(values, sns.color_palette(name, len(values)), strict=True))


# ---------------------------------------------------------------- intervals over seeds


def interval_text(seeds_per_point: pd.Series) -> str:
    """What the intervals of :func:`seed_interval` are, given the seeds behind each point."""
    if seeds_per_point.min() >= MIN_SEEDS_FOR_CI:
        return "95 % bootstrap CI"
    if seeds_per_point.max() < MIN_SEEDS_FOR_CI:
        return "min-max"
    return f"95 % bootstrap CI, min-max below {MIN_SEEDS_FOR_CI} seeds"


def seed_points(
    ax: Axes,
    data: pd.DataFrame,
    x: str,
    order: Sequence[str],
    hue: str,
    hue_order: Sequence[str],
    palette: Mapping[str, object],
    *,
    y: str = "value",
) -> None:
    """One dot per row of ``data`` (a seed) and their mean as a diamond with the interval
    of :func:`seed_interval`, per ``x`` and ``hue`` (``x`` and ``y`` may be swapped for a
    horizontal layout: ``x`` is the categorical axis when ``y`` is "value")."""
    common = {"data": data, "x": x, "y": y, "hue": hue, "order": order,
              "hue_order": hue_order, "palette": palette, "ax": ax, "legend": False}  # fmt: skip
    many = len(hue_order) > 1 and hue != (x if y == "value" else y)
    sns.stripplot(**common, dodge=many, jitter=False, size=3, alpha=0.6)
    # pointplot's dodge that puts the diamonds onto stripplot's dodged dots
    sns.pointplot(**common, estimator="mean", errorbar=seed_interval,
                  dodge=0.8 * (1 - 1 / len(hue_order)) if many else False, linestyle="none",
                  markers="D", markersize=4, err_kws={"linewidth": 1})  # fmt: skip


def seed_legend(
    fig: Figure, labels: Sequence[str], palette: Mapping[str, object], interval: str,
    *, point: str = "one seed (mean over test trajectories)", ncols: int = 4,
) -> None:  # fmt: skip
    """A legend below the panels: a diamond per label, then what a dot and a diamond are."""
    handles = [
        Line2D([], [], color=palette[label], marker="D", ls="", label=label) for label in labels
    ]
    handles += [
        Line2D([], [], color="0.5", marker="o", ls="", markersize=4, alpha=0.6, label=point),
        Line2D([], [], color="0.3", label=f"mean over seeds, {interval}"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncols=ncols, frameon=False)


# ---------------------------------------------------------------- axes


def log_if_wide(
    axes: Iterable[Axes], values: pd.Series, ratio: float = 30, axis: str = "y"
) -> None:
    """Log ``axis`` of ``axes`` if all ``values`` are positive and span more than ``ratio``.

    Call it after drawing: seaborn aggregates in the axis' scale (a mean on a log axis
    would be a geometric mean)."""
    if (values > 0).all() and values.max() / values.min() > ratio:
        for ax in axes:
            (ax.set_yscale if axis == "y" else ax.set_xscale)("log")


def _kl_tick_label(value: float) -> str:
    if value == 0:
        return "$0$"
    exponent = np.log10(value)
    if np.isclose(exponent, round(exponent)):
        return f"$10^{{{round(exponent)}}}$"
    return f"{value:g}"


def kl_axis(ax: Axes, factors: np.ndarray) -> None:
    """A symmetric-log x axis over the KL ``factors`` whose shaded linear part holds 0
    (figures 4.4, 4.5, 4.12, 4.13), the thesis' choice :data:`THESIS_KL_FACTOR` dashed where
    it is on the grid; nothing but the mark without a positive factor."""
    positive = factors[factors > 0]
    if THESIS_KL_FACTOR in factors:
        ax.axvline(THESIS_KL_FACTOR, color="C3", ls="--", lw=1, zorder=1)
    if not len(positive):
        return
    linthresh = positive.min() / 10
    ax.set_xscale("symlog", linthresh=linthresh, linscale=0.6)
    left = -linthresh * 0.5 if factors.min() == 0 else positive.min() / 3
    ax.set_xlim(left, positive.max() * 3)
    ticks = factors if len(factors) <= 12 else np.r_[factors[factors == 0], positive[::2]]
    ax.set_xticks(ticks, [_kl_tick_label(t) for t in ticks])
    ax.xaxis.set_minor_locator(plt.NullLocator())
    ax.set_xlabel("KL factor (0, then log scale)" if factors.min() == 0 else "KL factor")
    if factors.min() == 0:
        ax.axvspan(left, linthresh, color="0.92", zorder=0, lw=0)


def thesis_kl_handle() -> Line2D:
    """The legend entry of the dashed thesis KL factor of :func:`kl_axis`."""
    return Line2D([], [], color="C3", ls="--", lw=1, label="thesis choice $10^{-6}$")


def panel_grid(
    n_panels: int, panel_width: float, panel_height: float, *, max_columns: int,
    extra_height: float = 0.8, **subplots: object,
) -> tuple[Figure, np.ndarray]:  # fmt: skip
    """A figure of ``n_panels`` panels of ``panel_width`` x ``panel_height`` inches wrapped
    into rows of at most ``max_columns`` (the unused panels of the last row switched off),
    with ``extra_height`` inches for the title and the legend below: the flat array of the
    used axes."""
    ncols = max(1, min(max_columns, n_panels))
    nrows = -(-n_panels // ncols)
    fig, axes = plt.subplots(nrows, ncols, squeeze=False, layout="constrained",
                             figsize=(panel_width * ncols, panel_height * nrows + extra_height),
                             **subplots)  # fmt: skip
    for ax in axes.flat[n_panels:]:
        ax.set_axis_off()
    return fig, axes.flat[:n_panels]


# ---------------------------------------------------------------- rows of a figure


def check_unique(rows: pd.DataFrame, keys: Iterable[str], what: str) -> None:
    """Raise ValueError if several ``rows`` share the ``keys`` (naming the first such key
    values): a figure that draws one mark per key would hide all but one of them."""
    keys = list(keys)
    repeated = rows[rows.duplicated(keys, keep=False)]
    if not repeated.empty:
        first = dict(zip(keys, repeated[keys].iloc[0], strict=True))
        raise ValueError(f"{what}: several rows for {first}; keep one per {keys}")


def with_generator(rows: pd.DataFrame) -> pd.DataFrame:
    """``rows`` (with ``model`` and ``space``) with both as text and the display column
    ``generator`` (:func:`aepromp.names.generator_label`)."""
    model, space = rows["model"].astype(str), rows["space"].astype(str)
    labels = [generator_label(m, s) for m, s in zip(model, space, strict=True)]
    return rows.assign(model=model, space=space, generator=labels)


def annotated_heatmap(
    ax: Axes,
    values: pd.DataFrame,
    text: np.ndarray,
    norm: Normalize,
    cmap: Colormap,
    *,
    xticklabels: Sequence[object] | None = None,
    yticklabels: Sequence[object] | None = None,
) -> QuadMesh:
    """A heat map of ``values`` (rows top to bottom as in the frame) with the strings
    ``text`` in its non-NaN cells, dark or white by the cell's luminance, as
    :func:`seaborn.heatmap` draws it; ticks at the cell centres labelled with the frame's
    index and columns (or the labels given).

    seaborn's heatmap draws the whole figure once per panel to see whether its tick labels
    overlap; the figures set their tick rotation themselves, so this draws nothing.
    """
    data = np.ma.masked_invalid(values.to_numpy(dtype=float))
    mesh = ax.pcolormesh(data, norm=norm, cmap=cmap, edgecolors="white", linewidth=0.5)
    ax.set(xlim=(0, data.shape[1]), ylim=(0, data.shape[0]))
    ax.invert_yaxis()
    for side in ax.spines.values():
        side.set_visible(False)
    ax.set_xticks(np.arange(data.shape[1]) + 0.5, list(values.columns) if xticklabels is None
                  else list(xticklabels))  # fmt: skip
    ax.set_yticks(np.arange(data.shape[0]) + 0.5, list(values.index) if yticklabels is None
                  else list(yticklabels), va="center")  # fmt: skip
    ax.grid(False)
    mesh.update_scalarmappable()
    colours = mesh.get_facecolors().reshape(*data.shape, -1)
    empty = np.ma.getmaskarray(data)
    for (i, j), label in np.ndenumerate(np.asarray(text, dtype=object)):
        if not empty[i, j]:
            dark = relative_luminance(colours[i, j]) > 0.408
            ax.text(j + 0.5, i + 0.5, label, ha="center", va="center", fontsize=MIN_FONT_PT,
                    color=".15" if dark else "w")  # fmt: skip
    return mesh
