"""Figures of the motion-generation experiments: thesis section 4.5 (figures 4.19-4.21 and
the quality figure; the timing figure 4.18 is :mod:`aepromp.plots.timing`).

The rows come selected (:mod:`aepromp.figures.select`); these functions check and draw them.

A generator is a pair (``model``, ``space``): an autoencoder model id in both for a ProMP
fitted in that autoencoder's latent space (AE-ProMP), ``joint`` in both for the joint-space
ProMP, ``lstm3lr`` and the autoencoder model id for the LSTM-3LR baseline (generating from a
random first latent frame; ``lstm3lr_action`` for its variant told the action) and ``real``
in both for real test motion. Their names and order
are :func:`aepromp.names.generator_label` and :func:`aepromp.names.generator_order`.

``generation`` has one row per generator x ``seed`` (the autoencoder's: the replicate, that
of the joint space and real motion too) x ``generation_seed`` x ``action`` (an action id,
or ``all`` for the whole set) x ``metric`` (:data:`aepromp.generation.metrics.METRICS`):
``value`` and ``n`` (the samples or pairs it used).

``generation_examples`` holds the generated motions to draw: per generator, ``seed``,
``action`` and ``sample`` the ``frame`` and the 75 coordinates of
:data:`aepromp.tables.COORD_COLUMNS`.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import FuncFormatter

from ..actions import action_label
from ..generation.metrics import METRICS
from ..names import (
    METRIC_BETTER,
    METRIC_NAMES,
    distinct,
    generator_kind,
    generator_label,
    generator_order,
    ordered,
)
from ..skeleton import N_JOINTS
from ..tables import COORD_COLUMNS, GENERATION, GENERATION_EXAMPLES
from .skeleton import PoseStrip
from .style import (
    GROUND_TRUTH_COLOR,
    MIN_FONT_PT,
    check_unique,
    generator_palette,
    interval_text,
    panel_grid,
    seed_points,
    with_generator,
)

#: Metrics drawn on a log x axis if all their values are positive.
LOG_METRICS: tuple[str, ...] = ("fid", "kid", "jerk")
#: Drawing order of the dashed real-motion line: above the grid (0.5 with seaborn's
#: ``axes.axisbelow``), which would hide it on a grid value, and below the dots (1).
REFERENCE_ZORDER = 0.9
#: The metrics of :func:`fig_generation_magnitude`.
MAGNITUDE_METRICS: tuple[str, ...] = ("mean_speed", "range_of_motion")
#: Metric panels per row of the quality figure.
QUALITY_COLUMNS = 6
#: Metrics of the table the quality figure leaves out (KID's standard error: the spread of
#: the KID is drawn over the seeds).
NOT_DRAWN: tuple[str, ...] = ("kid_se",)
# Columns that identify one point of the quality figure.
_QUALITY_ID = ("model", "space", "seed", "generation_seed", "metric")


def _generators(rows: pd.DataFrame) -> list[tuple[str, str]]:
    """The generators of ``rows`` in display order."""
    return generator_order(zip(rows["model"], rows["space"], strict=True))


def _check_one_action(rows: pd.DataFrame, what: str, action: str | None = None) -> None:
    """Raise unless ``rows`` are of one action (``action``, if given)."""
    actions = sorted(rows["action"].dropna().astype(str).unique())
    if len(actions) != 1 or (action is not None and actions != [action]):
        wanted = f"action {action!r}" if action else "one action"
        raise ValueError(f"{what}: rows of {wanted} expected, got the actions {actions}")


# ---------------------------------------------------------------- figures 4.19-4.21: strips


def example_strips(rows: pd.DataFrame) -> list[PoseStrip]:
    """The pose strips of thesis figures 4.19-4.21 (drawn by
    :func:`aepromp.plots.skeleton.strips_figure`).

    ``rows``: the ``generation_examples`` rows of one action and AE seed
    (:func:`aepromp.figures.select.example_rows`). One strip per generator, real motion first
    if present, then in :func:`aepromp.names.generator_order`: its motion of the lowest seed
    and sample, titled with :func:`aepromp.names.generator_label`, in the colour of
    :func:`aepromp.plots.style.generator_palette` (real motion
    :data:`~aepromp.plots.style.GROUND_TRUTH_COLOR`). Raises unless the motions have the
    frames 0..T-1 once each.
    """
    what = "example_strips"
    GENERATION_EXAMPLES.require(rows)
    if rows.empty:
        raise ValueError(f"{what}: no generation_examples rows")
    _check_one_action(rows, what)
    rows = with_generator(rows)
    generators = _generators(rows)
    generators.sort(key=lambda generator: generator_kind(generator[0]) != "real")
    palette = generator_palette(generators)
    strips = []
    for model, space in generators:
        strip = rows[(rows["model"] == model) & (rows["space"] == space)]
        strip = strip[strip["seed"] == strip["seed"].min()]
        strip = strip[strip["sample"] == strip["sample"].min()].sort_values("frame")
        label = generator_label(model, space)
        if (strip["frame"].to_numpy() != np.arange(len(strip))).any():
            raise ValueError(f"{what}: the motion of {label!r} lacks frames 0..T-1 once each")
        joints = strip[COORD_COLUMNS].to_numpy(float).reshape(len(strip), N_JOINTS, 3)
        strips.append(PoseStrip(label, joints, palette[label]))
    return strips


# ---------------------------------------------------------------- generation quality


def _quality_rows(rows: pd.DataFrame, what: str) -> tuple[pd.DataFrame, int]:
    """The ``rows`` with a finite value (``generator`` labelled) and the number left out
    for a value that is not finite."""
    GENERATION.require(rows)
    if rows.empty:
        raise ValueError(f"{what}: no generation rows")
    rows = with_generator(rows.assign(value=rows["value"].astype(float)))
    finite = rows[np.isfinite(rows["value"])]
    if finite.empty:
        raise ValueError(f"{what}: no generation rows with a finite value")
    check_unique(finite, [*_QUALITY_ID, "action"], what)
    return finite, len(rows) - len(finite)


def _two_five(x: float, _: int) -> str:
    """A minor log tick's label: the tick if it is 2 or 5 times a power of ten, else none."""
    return f"{x:g}" if round(x / 10 ** np.floor(np.log10(x))) in (2, 5) else ""


def _log_x(ax: Axes) -> None:
    """A log x axis with plain-number labels, also at 2 and 5 times the powers of ten if it
    spans less than two decades."""
    ax.set_xscale("log")
    ax.xaxis.set_major_formatter(FuncFormatter(lambda x, _: f"{x:g}"))
    low, high = ax.get_xlim()
    if high / low < 100:
        ax.xaxis.set_minor_formatter(FuncFormatter(_two_five))


def _quality_legend(fig: Figure, interval: str, real: bool) -> None:
    handles = [
        Line2D([], [], color="0.5", marker="o", ls="", markersize=4, alpha=0.6,
               label="one AE seed and generation seed"),
        Line2D([], [], color="0.3", marker="D", markersize=4, label=f"mean, {interval}"),
    ]  # fmt: skip
    if real:
        handles.append(Line2D([], [], color=GROUND_TRUTH_COLOR, ls="--", lw=1, label="real motion"))
    fig.legend(handles=handles, loc="outside lower center", ncols=3, fontsize=MIN_FONT_PT,
               frameon=False)  # fmt: skip


def _generator_panels(
    rows: pd.DataFrame, panels: list[tuple[str, str]], columns: int, what: str
) -> tuple[Figure, str]:
    """One panel per (metric, action) of ``panels``, one row per generator (y,
    :func:`aepromp.names.generator_order`): per AE seed and generation seed a dot, the mean
    as a diamond with the interval of :func:`aepromp.intervals.seed_interval`, the mean of
    real motion as a dashed vertical line; ``columns`` panels per row. Returns the figure
    and a note of the values left out for not being finite (for its title)."""
    rows, n_dropped = _quality_rows(rows, what)
    real = rows[rows["model"] == "real"]
    generated = rows[rows["model"] != "real"]
    if generated.empty:
        raise ValueError(f"{what}: only real-motion rows, no generator")
    generators = _generators(generated)
    labels = [generator_label(*g) for g in generators]
    palette = generator_palette(generators)
    fig, axes = panel_grid(len(panels), 2.5, 0.75 + 0.3 * len(labels), max_columns=columns,
                           extra_height=0.8, sharey=True)  # fmt: skip
    for ax, (metric, action) in zip(axes, panels, strict=True):
        part = generated[(generated["metric"] == metric) & (generated["action"] == action)]
        seed_points(ax, part, "value", labels, "generator", labels, palette, y="generator")
        reference = real.loc[(real["metric"] == metric) & (real["action"] == action), "value"]
        if len(reference):
            ax.axvline(reference.mean(), color=GROUND_TRUTH_COLOR, ls="--", lw=1,
                       zorder=REFERENCE_ZORDER)  # fmt: skip
        # after drawing: seaborn averages in the axis' scale
        values = pd.concat([part["value"], reference])
        if metric in LOG_METRICS and (values > 0).all():
            _log_x(ax)
        better = METRIC_BETTER.get(metric)
        title = METRIC_NAMES.get(metric, metric)
        title = title if action == "all" else f"{action_label(action)}: {title}"
        ax.set_title(f"{title}\n({better})" if better else title, fontsize=8)
        ax.set_xlabel("")
        ax.set_ylabel("")
        ax.tick_params(which="both", labelsize=MIN_FONT_PT)
    counts = generated.groupby(["generator", "metric", "action"]).size()
    _quality_legend(fig, interval_text(counts), not real.empty)
    note = f"; {n_dropped} non-finite value(s) left out" if n_dropped else ""
    return fig, note


def fig_generation_quality(rows: pd.DataFrame) -> Figure:
    """The generators side by side on the quality metrics of the whole test set.

    ``rows``: the ``generation`` rows of action ``all``
    (:func:`aepromp.figures.select.generation_rows`). One panel per metric
    (:data:`~aepromp.generation.metrics.METRICS` order, those present but
    :data:`NOT_DRAWN`; rows of :data:`QUALITY_COLUMNS` panels) drawn by
    :func:`_generator_panels`; FID, KID and jerk on a log x axis if all their values are
    positive. Titles say which direction is better; the figure's title counts the values
    left out for not being finite.
    """
    what = "fig_generation_quality"
    GENERATION.require(rows)
    if not rows.empty:
        _check_one_action(rows, what, "all")
    metrics = [m for m in ordered(rows["metric"], METRICS) if m not in NOT_DRAWN]
    fig, note = _generator_panels(rows, [(m, "all") for m in metrics], QUALITY_COLUMNS, what)
    fig.suptitle(f"Quality of the generated motion (all actions{note})", fontsize=10)
    return fig


def fig_generation_magnitude(rows: pd.DataFrame) -> Figure:
    """How much the generated motion moves, per action: mean joint speed and range of
    motion (:data:`MAGNITUDE_METRICS`, rows) of every action and of all (columns), drawn by
    :func:`_generator_panels` against real motion's (thesis section 4.5: the VAEs "more
    static", the linear decoders "more conservative in how far they move")."""
    what = "fig_generation_magnitude"
    actions = sorted(distinct(rows["action"]) - {"all"}) + ["all"]
    panels = [(metric, action) for metric in MAGNITUDE_METRICS for action in actions]
    fig, note = _generator_panels(rows[rows["metric"].isin(MAGNITUDE_METRICS)], panels,
                                  len(actions), what)  # fmt: skip
    fig.suptitle(f"How far the generated motion moves{note}", fontsize=10)
    return fig
