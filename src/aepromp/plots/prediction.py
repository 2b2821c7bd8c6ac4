"""Figures of the movement-prediction experiments: thesis section 4.4 (figures 4.9-4.13) and the
MSE per predicted frame; the helpers that the calibration figures
(:mod:`aepromp.plots.calibration`) share.

Every function takes the ``prediction`` rows it draws, selected by
:func:`aepromp.figures.select.prediction_rows` (which adds the boolean column ``ok``: status
ok and a finite value), checks them and returns a matplotlib Figure (saved by
:func:`aepromp.plots.save_figure`). Only ok rows enter a mean; every other prediction is
counted as not ok (unstable) and the count is shown; the comparison figures follow the
rules of :mod:`aepromp.plots.estimates`. The basis sweep (4.7) is :mod:`aepromp.plots.sweep`,
the timing figures (4.8, 4.18) :mod:`aepromp.plots.timing`, the strips of the prediction
pictures (4.14-4.17) :mod:`aepromp.plots.pictures`.

``prediction`` (:data:`aepromp.tables.PREDICTION`) has one row per test trajectory x method
x observed x seed x metric: ``experiment``, ``space`` (``joint`` or an autoencoder model id),
``method``, the autoencoder run parameters (the joint space has only the ``seed`` of its
ProMP's replicate), ``action``,
``sample_id``, ``observed`` (frames k), ``observed_fraction``, ``estimate``, ``variant`` (of a
``predictive`` row: ``raw``, ``model`` or ``conformal``), the ProMP basis (``promp_basis``,
``n_basis``, ``width``), ``metric``, ``frame`` (``mse_frame`` only), ``value`` and ``status``
(``ok``, ``nan``, ``diverged``, ``deterministic`` or ``failed: <error>``).
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable, Mapping, Sequence

import numpy as np
import pandas as pd
import seaborn as sns
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import MaxNLocator

from ..grid import RUN_SETTINGS
from ..methods import method_spec
from ..names import (
    METHOD_NAMES,
    SPACE_NAMES,
    count_range,
    distinct,
    method_label,
    number_text,
    ordered,
    relabelled,
    space_label,
)
from ..tables import PREDICTION
from .estimates import (
    SAME_AUTOENCODER,
    common_rows,
    common_text,
    estimate_labels,
    failure_text,
    with_estimates,
)
from .style import (
    MIN_FONT_PT,
    THESIS_KL_FACTOR,
    hue_palette,
    interval_text,
    kl_axis,
    log_if_wide,
    method_palette,
    panel_grid,
    seed_interval,
    seed_legend,
    seed_points,
    space_palette,
    thesis_kl_handle,
)

#: The widest a figure's panels may be together (in): below the 16 in of
#: :data:`aepromp.plots.MAX_WIDTH_PX` at 150 dpi, with room for the axis labels.
PANELS_WIDTH = 14.5
# Settings that must be constant per space and method within one plotted cell.
_SETTINGS = ("model", *RUN_SETTINGS, "promp_basis", "n_basis", "width")
# Columns that identify one prediction (a prediction has one row per metric and frame).
_PREDICTION_ID = ("experiment", "space", "method", *_SETTINGS, "seed", "epochs", "sample_id",
                  "observed", "estimate", "variant")  # fmt: skip


# ---------------------------------------------------------------- checking the rows


def checked_rows(rows: pd.DataFrame, what: str, one: Sequence[str] = ()) -> pd.DataFrame:
    """``rows`` if they are selected ``prediction`` rows (the columns of
    :data:`aepromp.tables.PREDICTION` and ``ok``) with a single value of each column of
    ``one``; ValueError naming what is missing or mixed otherwise."""
    PREDICTION.require(rows, f"{what}: prediction")
    if "ok" not in rows.columns:
        raise ValueError(
            f"{what}: the rows lack the column 'ok'; select them with "
            "aepromp.figures.select.prediction_rows"
        )
    if rows.empty:
        raise ValueError(f"{what}: no prediction rows to draw")
    for column in one:
        values = sorted(rows[column].dropna().astype(str).unique())
        if len(values) > 1:
            raise ValueError(
                f"{what}: the rows mix several values of {column!r} ({values}); select one "
                "with aepromp.figures.select.prediction_rows"
            )
    return rows


def check_single_setting(rows: pd.DataFrame, by: Sequence[str], what: str) -> None:
    """Raise if one space and method mixes several settings within a plotted cell ``by``."""
    other = [c for c in _SETTINGS if c not in by]
    counts = rows.groupby(["space", "method", *by], dropna=False)[other].nunique(dropna=False)
    mixed = [c for c in other if (counts[c] > 1).any()]
    if mixed:
        raise ValueError(
            f"{what}: rows mix several values of {mixed} within one space and method; "
            "filter the table to the runs of this experiment first"
        )


def not_ok_text(rows: pd.DataFrame) -> str:
    """``"3 of 120 predictions not ok"`` (empty if all are ok; a prediction is ok if all
    its rows are)."""
    ok = rows.groupby(list(_PREDICTION_ID), dropna=False)["ok"].all()
    bad = int((~ok).sum())
    return f"{bad} of {len(ok)} predictions not ok" if bad else ""


def ok_rows(rows: pd.DataFrame, what: str) -> pd.DataFrame:
    """The ok rows; raises ValueError with the statuses if there are none."""
    ok = rows[rows["ok"]]
    if ok.empty:
        statuses = rows["status"].astype(str).value_counts().to_dict()
        raise ValueError(f"{what}: none of the selected predictions is ok (statuses: {statuses})")
    return ok


def with_labels(rows: pd.DataFrame) -> pd.DataFrame:
    """``rows`` with the display columns ``Space``, ``Method`` and ``Action`` (which
    seaborn shows as legend headings)."""
    pairs = rows[["action", "action_name"]].drop_duplicates("action")
    actions = {action: f"{action}\n{'' if pd.isna(name) else name}".strip()
               for action, name in pairs.itertuples(index=False)}  # fmt: skip
    return rows.assign(
        Space=relabelled(rows["space"], space_label),
        Method=relabelled(rows["method"], lambda m: method_label(m).replace("\n", " ")),
        Action=rows["action"].map(actions),
    )


def _method_name(method: object) -> str:
    """A method's display name on one line."""
    return method_label(str(method)).replace("\n", " ")


def seed_means(ok: pd.DataFrame, keys: Sequence[str]) -> pd.DataFrame:
    """Mean ``value`` of the ``ok`` rows (the test trajectories) per ``keys`` and seed."""
    return ok.groupby([*keys, "seed"], dropna=False)["value"].mean().reset_index()


# ---------------------------------------------------------------- shared drawing


def _panel_title(rows: pd.DataFrame, fraction: float) -> str:
    """``"8 % observed (4 frames)"`` and the count of predictions not ok, if any."""
    part = rows[rows["observed_fraction"] == fraction]
    note = not_ok_text(part)
    title = f"{100 * fraction:.0f} % observed ({count_range(part['observed'])} frames)"
    return title + (f"\n{note}" if note else "")


def _estimate_title(
    rows: pd.DataFrame, estimate: str, fraction: float, by: str, label: Callable[[object], str]
) -> str:
    """A comparison panel's title: the ``estimate``, ``"8 % observed (4 frames)"`` and the
    failure rates of the groups of ``by`` in its ``rows`` (:func:`failure_text`)."""
    part = rows[(rows["Estimate"] == estimate) & (rows["observed_fraction"] == fraction)]
    frames = f"{100 * fraction:.0f} % observed ({count_range(part['observed'])} frames)"
    return f"{estimate}\n{frames}\n{failure_text(part, by, label)}"


def bounded_grid(
    n_panels: int, width: float, height: float, columns: int, **subplots: object
) -> tuple[Figure, np.ndarray]:
    """:func:`aepromp.plots.style.panel_grid` of panels ``width`` x ``height`` in, at most
    ``columns`` side by side and no wider together than :data:`PANELS_WIDTH`."""
    width = min(width, PANELS_WIDTH)
    fits = max(1, int(PANELS_WIDTH // width))
    return panel_grid(n_panels, width, height, max_columns=min(columns, fits), extra_height=1.1,
                      **subplots)  # fmt: skip


def _categorical_width(n_x: int, n_hues: int, per_x: float, per_hue: float) -> float:
    """Width (in) of a panel with ``n_x`` categories of ``n_hues`` dodged points each."""
    return 1.2 + n_x * (per_x + per_hue * n_hues)


def _mse_points_end(
    fig: Figure, axes: Sequence[Axes], means: pd.DataFrame, keys: Sequence[str],
    legend: tuple[Sequence[str], Mapping[str, object]], title: str,
) -> None:  # fmt: skip
    """Finish a figure of :func:`aepromp.plots.style.seed_points` panels of the seed
    ``means`` (per ``keys`` and seed): the MSE axis label, a log scale if the means span
    widely, the ``legend`` (labels, palette) with the interval, and the ``title``."""
    for ax in axes:
        ax.set_xlabel("")
        ax.set_ylabel("prediction MSE (m²)")
    log_if_wide(axes, means["value"])
    seed_legend(fig, *legend, interval_text(means.groupby(list(keys)).size()))
    fig.suptitle(title, fontsize=10)


# ---------------------------------------------------------------- figure 4.9: per action


def fig4_9_prediction(rows: pd.DataFrame) -> Figure:
    """Thesis figure 4.9: ProMP prediction MSE per action and space.

    ``rows``: the ``main`` ProMP rows of metric ``mse`` and the estimates of
    :data:`aepromp.plots.estimates.ESTIMATES` (the sampled one, the thesis', and the
    posterior mean, ours). One panel per estimate and observed fraction, stacked, actions on
    x, one colour per space (joint space first). Only the trajectories that every space and
    estimate scored enter (:func:`common_rows`); each panel names the spaces' failure rates.
    Per space, action and seed their mean is a dot; the diamond is the mean over seeds with a
    95 % bootstrap CI (seed :data:`BOOT_SEED`), or the min-max range below
    :data:`aepromp.plots.style.MIN_SEEDS_FOR_CI` seeds. Log y if the values span more than a
    factor 30.
    """
    what = "fig4_9_prediction"
    rows = checked_rows(rows, what, ["experiment", "metric", "method"])
    check_single_setting(rows, [], what)
    rows = with_estimates(with_labels(rows), what)
    common = common_rows(rows, ["space", "Estimate"], what)
    keys = ["Space", "Action", "observed_fraction", "Estimate"]
    means = seed_means(common, keys)
    spaces = ordered(rows["space"], list(SPACE_NAMES))
    labels = [space_label(s) for s in spaces]
    palette = space_palette(spaces)
    actions = sorted(rows["Action"].unique())
    panels = [(e, f) for f in sorted(rows["observed_fraction"].unique())
              for e in estimate_labels(rows)]  # fmt: skip
    fig, axes = bounded_grid(len(panels), _categorical_width(len(actions), len(labels), 0.4, 0.15),
                      3.2, 1, sharey=True)  # fmt: skip
    for ax, (estimate, fraction) in zip(axes, panels, strict=True):
        part = means[(means["observed_fraction"] == fraction) & (means["Estimate"] == estimate)]
        seed_points(ax, part, "Action", actions, "Space", labels, palette)
        ax.set_title(_estimate_title(rows, estimate, fraction, "space", space_label), fontsize=8)
    _mse_points_end(fig, axes, means, keys, (labels, palette),
                    "ProMP prediction MSE per action and space\n"
                    + common_text(rows, common, "space and estimate"))  # fmt: skip
    return fig


# ---------------------------------------------------------------- 4.10, 4.11, A.4-A.7: baselines


def fig_method_comparison(
    rows: pd.DataFrame, spaces: Sequence[str], per_action: bool = False
) -> Figure:
    """Thesis figures 4.10, 4.11 (``per_action`` False) and A.4-A.7 (True): prediction MSE
    of every method (the ProMP and the baselines) in the latent spaces ``spaces``.

    ``rows``: the ``main`` rows of metric ``mse`` of ``spaces`` only: the ProMP's of the
    estimates of :data:`aepromp.plots.estimates.ESTIMATES` (a panel each: the sampled one,
    the thesis', and the posterior mean, ours), the deterministic baselines' drawn in
    both. Only the trajectories that every method and estimate scored in the space of the
    same autoencoder enter (:func:`common_rows`); each panel names the methods' failure
    rates. Per method, space,
    observed fraction (and action) and seed their mean (all actions pooled unless
    ``per_action``) is a dot, the mean over seeds a diamond with the interval of
    :func:`aepromp.plots.style.seed_interval`. One panel per estimate and observed fraction
    (fractions side by side), spaces on x; per action: a row of panels per space and
    estimate, actions on x. Panels too wide to sit side by side are stacked. The methods
    are compared within one autoencoder (:data:`SAME_AUTOENCODER`: space and seed), so a
    method that fails on a trajectory in one space and seed takes it out of that space and
    seed only.
    """
    what = "fig_method_comparison"
    rows = checked_rows(rows, what, ["experiment", "metric"])
    other = sorted({str(v) for v in distinct(rows["space"])} - set(spaces))
    if other:
        raise ValueError(f"{what}: rows of the spaces {other}, not among {list(spaces)}")
    rows = with_estimates(with_labels(rows), what)
    common = common_rows(rows, ["method", "Estimate"], what, SAME_AUTOENCODER)
    keys = ["Space", "Method", "observed_fraction", "Estimate", *(["Action"] if per_action
                                                                  else [])]  # fmt: skip
    means = seed_means(common, keys)
    palette = method_palette(ordered(rows["method"], list(METHOD_NAMES)))
    labels = list(palette)
    present = ordered(rows["space"], list(SPACE_NAMES))
    fractions = sorted(rows["observed_fraction"].unique())
    actions = sorted(rows["Action"].unique())
    panels = [(space, e, f) for space in (present if per_action else [None])
              for e in estimate_labels(rows) for f in fractions]  # fmt: skip
    n_x = len(actions) if per_action else len(present)
    fig, axes = bounded_grid(len(panels), _categorical_width(n_x, len(labels), 0.3, 0.14), 3.0,
                      len(fractions), sharey=True)  # fmt: skip
    for ax, (space, estimate, fraction) in zip(axes, panels, strict=True):
        part = means[(means["observed_fraction"] == fraction) & (means["Estimate"] == estimate)]
        if per_action:
            part = part[part["Space"] == space_label(space)]
            seed_points(ax, part, "Action", actions, "Method", labels, palette)
            title = _estimate_title(rows[rows["space"] == space], estimate, fraction, "method",
                                    _method_name)  # fmt: skip
            ax.set_title(f"{space_label(space)}: {title}", fontsize=8)
        else:
            order = [space_label(s) for s in present]
            seed_points(ax, part, "Space", order, "Method", labels, palette)
            ax.set_title(_estimate_title(rows, estimate, fraction, "method", _method_name),
                         fontsize=8)  # fmt: skip
        if part.empty:
            ax.text(0.5, 0.5, "no trajectory that every\nmethod and estimate scored",
                    ha="center", va="center", transform=ax.transAxes, fontsize=8)  # fmt: skip
    scope = "per action" if per_action else "over the actions"
    _mse_points_end(fig, axes, means, keys, (labels, palette),
                    f"Prediction MSE of the ProMP and the baselines, {scope}\n"
                    + common_text(rows, common, "method and estimate", SAME_AUTOENCODER,
                                  space_label))  # fmt: skip
    return fig


# ---------------------------------------------------------------- figures 4.12, 4.13: KL


def fig_kl_prediction(rows: pd.DataFrame, model: str) -> Figure:
    """Thesis figures 4.12 (``model="lstm_vae"``) and 4.13 (``"lstm_vae_linear"``): ProMP
    prediction MSE against the KL factor of the autoencoder, per action.

    ``rows``: the ``kl`` ProMP rows of space ``model``, metric ``mse`` and the estimates of
    :data:`aepromp.plots.estimates.ESTIMATES` (the sampled one, the thesis', and the
    posterior mean, ours), of every seed. Only the trajectories that every KL factor and
    estimate scored enter (:func:`common_rows`); each panel names the factors' failure
    rates. One panel per estimate and observed fraction (fractions side by side); per
    action the seeds' means are dots and a line runs through their mean over seeds with the
    interval of :func:`aepromp.plots.style.seed_interval`; the KL factor on the
    symmetric-log axis of :func:`aepromp.plots.style.kl_axis` (the thesis' choice dashed).
    """
    what = f"fig_kl_prediction (space {model!r})"
    rows = checked_rows(rows, what, ["experiment", "metric", "method", "space"])
    if {str(v) for v in distinct(rows["space"])} != {model}:
        raise ValueError(f"{what}: rows of space {sorted(distinct(rows['space']))}, not {model!r}")
    check_single_setting(rows, ["kl_factor"], what)
    rows = with_estimates(with_labels(rows).astype({"kl_factor": float}), what)
    common = common_rows(rows, ["kl_factor", "Estimate"], what)
    keys = ["kl_factor", "Action", "observed_fraction", "Estimate"]
    means = seed_means(common, keys)
    factors = np.sort(rows["kl_factor"].dropna().unique())
    actions = sorted(rows["Action"].unique())
    palette = hue_palette(actions)
    fractions = sorted(rows["observed_fraction"].unique())
    panels = [(e, f) for e in estimate_labels(rows) for f in fractions]
    fig, axes = bounded_grid(len(panels), 4.4, 3.2, len(fractions), sharey=True)
    for ax, (estimate, fraction) in zip(axes, panels, strict=True):
        part = means[(means["observed_fraction"] == fraction) & (means["Estimate"] == estimate)]
        sns.lineplot(data=part, x="kl_factor", y="value", hue="Action", hue_order=actions,
                     palette=palette, estimator="mean", errorbar=seed_interval,
                     err_style="bars", marker="o", ax=ax, legend=False)  # fmt: skip
        ax.scatter(part["kl_factor"], part["value"], s=6, alpha=0.5, zorder=3,
                   c=[palette[a] for a in part["Action"]])  # fmt: skip
        kl_axis(ax, factors)
        ax.set_title(_estimate_title(rows, estimate, fraction, "kl_factor",
                                     lambda f: f"KL {number_text(float(f))}"),
                     fontsize=8)  # fmt: skip
        ax.set_ylabel("prediction MSE (m²)")
    log_if_wide(axes, means["value"])
    handles = [
        Line2D([], [], color=palette[a], marker="o", label=a.replace("\n", " ")) for a in actions
    ]
    handles.append(Line2D([], [], color="0.5", marker="o", ls="", markersize=3, alpha=0.5,
                          label="one seed"))  # fmt: skip
    if THESIS_KL_FACTOR in factors:
        handles.append(thesis_kl_handle())
    fig.legend(handles=handles, loc="outside lower center", ncols=3, frameon=False)
    n_seeds = means.groupby(keys[:-1] + ["Estimate"]).size()
    fig.suptitle(
        f"{space_label(model)}-ProMP: prediction MSE by KL factor (mean over "
        f"{count_range(n_seeds)} seed(s), {interval_text(n_seeds)})\n"
        + common_text(rows, common, "KL factor and estimate"),
        fontsize=10,
    )
    return fig


# ---------------------------------------------------------------- MSE per predicted frame


def fig_prediction_horizon(rows: pd.DataFrame, fps: float = 30.0) -> Figure:
    """Prediction MSE per predicted frame against the frames after the last observed one.

    ``rows``: the ``main`` rows of metric ``mse_frame`` and one estimate. One column of
    panels per observed fraction, x the horizon t - k + 1 (and milliseconds at ``fps`` on
    the top axis), lines through the mean of the ok values over test trajectories, actions
    and seeds with a 95 % band of 1.96 standard errors (hundreds of values per point: the
    normal band, where seaborn's bootstrap of every point took most of the figure's 50 s), log
    y. The first
    row has one line per space of the ProMP; when there are other methods, a second row
    compares every method (one line each) in the spaces where all of them ran (pooled).
    """
    what = "fig_prediction_horizon"
    rows = checked_rows(rows, what, ["experiment", "metric", "estimate"])
    if rows["frame"].isna().any():
        raise ValueError(f"{what}: mse_frame rows without a frame")
    check_single_setting(rows, [], what)
    rows = with_labels(rows)
    ok = ok_rows(rows, what)
    ok = ok.assign(horizon=(ok["frame"] - ok["observed"] + 1).astype(int))
    # only what the lines draw: the masks below then copy four columns, not the table's 30
    ok = ok[["observed_fraction", "horizon", "value", "Space", "Method", "space", "method"]]
    methods = ordered(rows["method"], list(METHOD_NAMES))
    first = next((m for m in methods if method_spec(m).kind == "primitive"), methods[0])
    spaces = ordered(ok.loc[ok["method"] == first, "space"], list(SPACE_NAMES))
    shared = set.intersection(*(distinct(rows.loc[rows["method"] == m, "space"]) for m in methods))
    shared_names = ", ".join(space_label(s) for s in ordered(shared, list(SPACE_NAMES)))
    fractions = sorted(rows["observed_fraction"].unique())
    panel_rows = [(f"{_method_name(first)} per space", rows[rows["method"] == first], "Space",
                   space_palette(spaces))]  # fmt: skip
    if len(methods) > 1 and not ok[ok["space"].isin(shared)].empty:
        panel_rows.append((f"every method in {shared_names}", rows[rows["space"].isin(shared)],
                           "Method", method_palette(methods)))  # fmt: skip
    fig, grid = panel_grid(len(panel_rows) * len(fractions), 4.4, 3.3, sharey=True,
                           max_columns=len(fractions), extra_height=0.4)  # fmt: skip
    grid = np.reshape(grid, (len(panel_rows), len(fractions)))
    for axes, (scope, part, hue, palette) in zip(grid, panel_rows, strict=True):
        drawn = ok[ok.index.isin(part.index)]
        for ax, fraction in zip(axes, fractions, strict=True):
            sns.lineplot(data=drawn[drawn["observed_fraction"] == fraction], x="horizon",
                         y="value", hue=hue, hue_order=list(palette), palette=palette,
                         estimator="mean", errorbar=("se", 1.96), ax=ax,
                         legend="auto" if ax is axes[-1] else False)  # fmt: skip
            top = ax.secondary_xaxis(
                "top", functions=(lambda h: h * 1000 / fps, lambda ms: ms * fps / 1000)
            )
            top.set_xlabel(f"ms after the last observed frame ({fps:g} fps)", fontsize=MIN_FONT_PT)
            ax.xaxis.set_major_locator(MaxNLocator(integer=True))
            ax.set_title(f"{textwrap.fill(scope, 48)}\n{_panel_title(part, fraction)}",
                         fontsize=8)  # fmt: skip
            ax.set_xlabel("frames after the last observed frame (t - k + 1)")
            ax.set_ylabel("prediction MSE per frame (m²)")
        sns.move_legend(axes[-1], "upper left", bbox_to_anchor=(1.02, 1), fontsize=MIN_FONT_PT,
                        title_fontsize=8)  # fmt: skip
    log_if_wide(grid.flat, ok["value"], ratio=1)
    fig.suptitle("MSE per predicted frame (mean over test trajectories, actions and seeds; "
                 "95 % band: 1.96 standard errors)", fontsize=9)  # fmt: skip
    return fig
