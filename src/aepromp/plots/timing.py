"""The timing figures: thesis figure 4.8 (the time to predict a trajectory) and 4.18 (the time
to generate a motion).

``prediction_timing`` (:data:`aepromp.tables.PREDICTION_TIMING`) has one row per ``method``
(``promp``, the baselines; ``movement_primitives`` for the reference), ``path`` (``full``:
condition, then predict, the thesis' path; ``cached``: the ProMP's cached map, ours),
``space``, ``mode`` (``single`` or ``batched``) and ``observed``; ``generation_timing``
(:data:`aepromp.tables.GENERATION_TIMING`) one per generator (``model``, ``space``) and
``mode``. Both give ``seconds`` (median wall time per trajectory), ``repeats``,
``n_trajectories`` and ``threads``.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
import seaborn as sns
from matplotlib.axes import Axes
from matplotlib.colors import to_rgb
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from ..names import (
    METHOD_NAMES,
    SPACE_NAMES,
    count_range,
    generator_label,
    generator_order,
    method_label,
    ordered,
    relabelled,
    seconds_text,
    space_label,
)
from ..tables import GENERATION_TIMING, PREDICTION_TIMING
from .style import (
    MIN_FONT_PT,
    check_unique,
    hue_palette,
    method_palette,
    panel_grid,
    with_generator,
)

#: Timing modes in display order, and the hatching of the batched bars of figure 4.8.
MODES: tuple[str, ...] = ("single", "batched")
#: The prediction paths of figure 4.8 in display order (:func:`aepromp.timing.timed_predictors`)
#: and the ProMP's legend entry of each.
PATHS: tuple[str, ...] = ("full", "cached")
PROMP_PATH_LABELS = {
    "full": "ProMP: condition, then sample (thesis)",
    "cached": "ProMP: cached map of the posterior mean (ours)",
}
BATCHED_HATCH = "////"
#: Width (in) of one bar of figure 4.8: room for its time written along it.
BAR_WIDTH = 0.14
#: The widest a panel of figure 4.8 may be (in); more spaces are wrapped into further panels.
PANEL_WIDTH = 15.0


def _finite_rows(timing: pd.DataFrame, name: str, what: str) -> pd.DataFrame:
    """The rows of ``timing`` with a finite time; ValueError if there are none."""
    rows = timing[np.isfinite(timing["seconds"].astype(float))]
    if rows.empty:
        raise ValueError(f"{what}: no {name} rows with a finite time")
    return rows


def _label_bars(ax: Axes, **bar_label: object) -> None:
    """Every bar of ``ax`` labelled with its time."""
    for container in ax.containers:
        ax.bar_label(container, fmt=seconds_text, fontsize=MIN_FONT_PT, **bar_label)


def _headroom(ax: Axes, axis: str, share: float) -> None:
    """Widen the log ``axis`` of ``ax`` upwards by ``share`` of its decades (room for the
    bar labels)."""
    low, high = ax.get_ylim() if axis == "y" else ax.get_xlim()
    top = high * (high / low) ** share
    (ax.set_ylim if axis == "y" else ax.set_xlim)(low, top)


def _reference_lines(
    axes: Sequence[Axes], references: Mapping[str, float], vertical: bool
) -> list[Line2D]:
    """Lines at the ``references`` (label: seconds) across ``axes``, dashed, then dotted, ...
    (vertical ones for a time on x), over the bars; their legend entries."""
    styles = itertools.cycle(["--", ":", "-.", (0, (5, 1, 1, 1))])
    handles = []
    for label, seconds in references.items():
        style = next(styles)
        for ax in axes:
            (ax.axvline if vertical else ax.axhline)(seconds, color="0.2", ls=style, lw=1,
                                                      zorder=2.5)  # fmt: skip
        handles.append(Line2D([], [], color="0.2", ls=style, lw=1, label=label))
    return handles


def _legend_and_title(
    fig: Figure, handles: list, ncols: int, title: str, rows: pd.DataFrame
) -> None:
    """The legend below the panels and the ``title`` with the repeats and threads of the
    timed ``rows``."""
    fig.legend(handles=handles, loc="outside lower center", ncols=ncols, frameon=False)
    fig.suptitle(f"{title} (median of {count_range(rows['repeats'])} repeats, "
                 f"{count_range(rows['threads'])} thread(s))", fontsize=10)  # fmt: skip


# ---------------------------------------------------------------- figure 4.8


def _chunks(values: Sequence[str], most: int) -> list[list[str]]:
    """``values`` in the fewest runs of at most ``most``, of about equal length."""
    runs = np.array_split(np.arange(len(values)), -(-len(values) // most))
    return [[values[i] for i in run] for run in runs]


def _series(rows: pd.DataFrame) -> list[tuple[str, str]]:
    """The (method, path) of the bars of figure 4.8 in display order: the full paths of
    the ProMP, the baselines and the reference, then the ProMP's cached map (ours)."""
    methods = ordered(rows["method"], list(METHOD_NAMES))
    pairs = set(zip(rows["method"], rows["path"], strict=True))
    return [(m, p) for p in PATHS for m in methods if (m, p) in pairs] + sorted(
        pairs - {(m, p) for m in methods for p in PATHS}
    )


def _series_label(method: str, path: str) -> str:
    """The legend entry of a (method, path) of figure 4.8."""
    if method == "promp":
        return PROMP_PATH_LABELS.get(path, f"ProMP, {path}")
    name = method_label(method).replace("\n", " ")
    return name if path == "full" else f"{name}, {path}"


def _series_colours(series: Sequence[tuple[str, str]]) -> dict[tuple[str, str], object]:
    """A colour per (method, path): the method's, darkened for a path other than full."""
    methods = ordered([m for m, _ in series], list(METHOD_NAMES))
    colours = dict(zip(methods, method_palette(methods).values(), strict=True))
    return {(m, p): colours[m] if p == "full" else tuple(0.55 * np.asarray(to_rgb(colours[m])))
            for m, p in series}  # fmt: skip


def fig4_8_timing(timing: pd.DataFrame, references: Mapping[str, float] | None = None) -> Figure:
    """Thesis figure 4.8: time to predict one trajectory per space, method, path and mode.

    One panel per observed count, stacked (the spaces wrapped into further panels if they
    would be wider than :data:`PANEL_WIDTH`); per space (x, joint space first) one bar per
    method and ``path`` (colour: the full paths of the ProMP (condition, then sample: the
    thesis' prediction), the baselines and the frame-by-frame ``movement_primitives``
    reference, then, darker, the ProMP's cached map of the posterior mean, ours) and mode
    (one at a time plain, batched hatched), labelled with the time, on a shared log y axis.
    ``references`` maps a label to seconds drawn as horizontal lines, e.g. the thesis'
    ``{"thesis: joint space": 5.0, "thesis: AE-ProMP": 0.1}``.
    """
    what = "fig4_8_timing"
    PREDICTION_TIMING.require(timing)
    rows = _finite_rows(timing, "prediction_timing", what)
    check_unique(rows, ["method", "path", "space", "mode", "observed"], what)
    references = dict(references or {})
    series = _series(rows)
    modes = ordered(rows["mode"], MODES)
    key = rows["method"] + " " + rows["path"] + " " + rows["mode"]
    variants = [(m, p, o) for (m, p), o in itertools.product(series, modes)
                if (key == f"{m} {p} {o}").any()]  # fmt: skip
    colours = _series_colours(series)
    palette = {f"{m} {p} {o}": colours[(m, p)] for m, p, o in variants}
    rows = rows.assign(space_name=relabelled(rows["space"], space_label), variant=key)
    spaces = [space_label(s) for s in ordered(rows["space"], list(SPACE_NAMES))]
    space_width = BAR_WIDTH * len(variants) / 0.8  # seaborn's bars fill 0.8 of a category
    per_panel = max(1, int((PANEL_WIDTH - 1.0) // space_width))
    panels = [(k, chunk) for k in sorted(rows["observed"].unique())
              for chunk in _chunks(spaces, per_panel)]  # fmt: skip
    width = 1.0 + space_width * max(len(chunk) for _, chunk in panels)
    fig, axes = panel_grid(len(panels), width, 3.4, max_columns=1, extra_height=1.0, sharey=True)
    for ax, (k, chunk) in zip(axes, panels, strict=True):
        part = rows[(rows["observed"] == k) & rows["space_name"].isin(chunk)]
        sns.barplot(data=part, x="space_name", y="seconds", hue="variant", order=chunk,
                    hue_order=list(palette), palette=palette, errorbar=None, ax=ax,
                    legend=False, edgecolor="white", linewidth=0.3)  # fmt: skip
        for container, (_, _, mode) in zip(ax.containers, variants, strict=True):
            for bar in container if mode != "single" else ():
                bar.set_hatch(BATCHED_HATCH)
        _label_bars(ax, padding=1, rotation=90)
        ax.set_yscale("log")
        ax.set_title(f"{k} observed frames", fontsize=9)
        ax.set_xlabel("")
        ax.set_ylabel("seconds per trajectory (log scale)")
    lines = _reference_lines(axes, references, vertical=False)
    _headroom(axes[0], "y", 0.25)
    handles = [Patch(color=colours[s], label=_series_label(*s)) for s in series]
    handles += [Patch(facecolor="white", edgecolor="0.3", hatch="" if o == "single" else
                      BATCHED_HATCH, label=f"{o} prediction") for o in modes]  # fmt: skip
    _legend_and_title(fig, handles + lines, 4, "Time to predict one trajectory (encode the "
                      "observed frames, predict, decode)", rows)  # fmt: skip
    return fig


# ---------------------------------------------------------------- figure 4.18


def fig4_18_generation_time(
    timing: pd.DataFrame, reference: Mapping[str, float] | None = None
) -> Figure:
    """Thesis figure 4.18: time to generate one 50-frame motion per generator and mode.

    One horizontal bar per generator (y, joint-space ProMP first) and mode (hue: one motion
    at a time and batched), labelled with the time, on a log x axis. ``reference`` maps a
    label to seconds drawn as a dashed vertical line (further ones dotted, ...) named in the
    legend, e.g. the joint-space ProMP.
    """
    what = "fig4_18_generation_time"
    GENERATION_TIMING.require(timing)
    rows = with_generator(_finite_rows(timing, "generation_timing", what))
    check_unique(rows, ["model", "space", "mode"], what)
    labels = [generator_label(*g) for g in generator_order(zip(rows["model"], rows["space"],
                                                                strict=True))]  # fmt: skip
    modes = ordered(rows["mode"], MODES)
    palette = hue_palette(modes)
    fig, (ax,) = panel_grid(1, 6.5, 0.3 * len(modes) * len(labels) + 0.6, max_columns=1)
    sns.barplot(data=rows, x="seconds", y="generator", hue="mode", order=labels,
                hue_order=modes, palette=palette, errorbar=None, ax=ax, legend=False)  # fmt: skip
    _label_bars(ax, padding=2)
    lines = _reference_lines([ax], dict(reference or {}), vertical=True)
    ax.set_xscale("log")
    _headroom(ax, "x", 0.2)
    ax.set_xlabel("seconds per 50-frame motion (log scale)")
    ax.set_ylabel("")
    handles = [Patch(color=palette[m], label=f"{m} generation") for m in modes]
    _legend_and_title(fig, handles + lines, 2, "Time to generate one motion", rows)
    return fig
