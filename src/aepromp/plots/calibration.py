"""Figures of the calibration of predictive distributions (not in the thesis, which never looks
at the predicted distribution): the ProMP's raw predictive distribution per metric
(:func:`fig_calibration`), the reliability diagram of its three variants
(:func:`fig_reliability`) and the width against the coverage of every method's intervals
(:func:`fig_sharpness`).

Every function takes the ``predictive`` rows of the ``prediction`` table that it draws,
selected by :func:`aepromp.figures.select.prediction_rows` (which adds the boolean column
``ok``: status ok and a finite value), checks them (:func:`aepromp.plots.prediction.
checked_rows`) and returns a matplotlib Figure. Only ok rows enter a mean: per seed the mean
over the test trajectories, then the mean over seeds with the interval of
:func:`aepromp.plots.style.seed_interval` (:func:`seed_cells`; the joint space's ProMP
has the replicates' seeds, its velocity baselines one "seed"). A ``predictive`` row's
``variant`` (:data:`VARIANTS`) names its distribution:
``raw`` (the ProMP's posterior as the thesis fits it; a deterministic method's rows say it has
none, status ``deterministic``), ``model`` (the ProMP with its observation noise) or
``conformal`` (split-conformal intervals, for every method); its metrics are those of
:data:`aepromp.prediction.calibration.CALIBRATION_METRICS`.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..names import (
    METHOD_NAMES,
    SPACE_NAMES,
    count_range,
    distinct,
    method_label,
    ordered,
    space_label,
)
from ..prediction.calibration import LEVELS, coverage_metric, width_metric
from .prediction import (
    bounded_grid,
    checked_rows,
    not_ok_text,
    ok_rows,
    seed_means,
    with_labels,
)
from .style import (
    MIN_FONT_PT,
    hue_palette,
    interval_text,
    log_if_wide,
    panel_grid,
    seed_interval,
    seed_legend,
    seed_points,
    space_palette,
)

#: The variants of a predictive distribution (``variant`` of the ``predictive`` rows) in
#: their order, with the panel titles of :func:`fig_reliability`.
VARIANTS = {
    "raw": "raw: the ProMP's posterior",
    "model": "model: with observation noise $\\Sigma_y$",
    "conformal": "split conformal",
}
#: Nominal value of each metric of :func:`fig_calibration` (None: no nominal value).
CALIBRATION_TARGETS: dict[str, float | None] = {
    "coverage_50": 0.5,
    "coverage_95": 0.95,
    "nll": None,
    "crps": None,
}
CALIBRATION_LABELS = {
    "coverage_50": "coverage of the central 50 % interval",
    "coverage_95": "coverage of the central 95 % interval",
    "nll": "negative log-likelihood per coordinate",
    "crps": "CRPS per coordinate (m)",
}
#: The interval level of :func:`fig_sharpness`, and how far from it a coverage counts as
#: calibrated there (the shaded band).
SHARPNESS_LEVEL, COVERAGE_TOLERANCE = 0.95, 0.02
#: A marker per space of :func:`fig_sharpness`, by the space's place in :data:`SPACE_NAMES`.
SPACE_MARKERS = ("o", "s", "^", "v", "D", "P", "X", "*", "<", ">")


# ---------------------------------------------------------------- shared


def seed_cells(ok: pd.DataFrame, keys: Sequence[str]) -> pd.DataFrame:
    """Per ``keys``: the mean over seeds (``value``) of the seeds' means of the ``ok`` rows
    (:func:`aepromp.plots.prediction.seed_means`), its interval over seeds (``low``,
    ``high``: :func:`aepromp.plots.style.seed_interval`) and the seeds (``n_seeds``)."""
    keys = list(keys)
    records = []
    for key, part in seed_means(ok, keys).groupby(keys, dropna=False, sort=True):
        low, high = seed_interval(part["value"].to_numpy())
        records.append({**dict(zip(keys, key, strict=True)), "value": part["value"].mean(),
                        "low": low, "high": high, "n_seeds": len(part)})  # fmt: skip
    return pd.DataFrame(records, columns=[*keys, "value", "low", "high", "n_seeds"])


def predictor_label(method: object, variant: object) -> str:
    """``"ProMP raw"``, ``"GRU conformal"``: a method and the variant of its distribution."""
    name = method_label(str(method)).replace("\n", " ")
    return f"{name} {variant}"


def _metric_rows(
    rows: pd.DataFrame, metrics: Sequence[str], what: str, every: bool = False
) -> pd.DataFrame:
    """The rows of ``metrics`` (of each of them if ``every``) of known variants; ValueError
    naming what is missing."""
    unknown = sorted({str(v) for v in distinct(rows["variant"].dropna())} - set(VARIANTS))
    if unknown:
        raise ValueError(f"{what}: unknown variants {unknown} (known: {list(VARIANTS)})")
    chosen = rows[rows["metric"].isin(list(metrics))]
    chosen_metrics = distinct(chosen["metric"])
    missing = [m for m in metrics if m not in chosen_metrics]
    if chosen.empty or (every and missing):
        present = sorted(rows["metric"].dropna().astype(str).unique())
        raise ValueError(f"{what}: no rows of the metrics {missing} (present: {present})")
    return chosen


def _fraction_title(rows: pd.DataFrame, fraction: float) -> str:
    """``"8 % observed (4 frames)"`` and the count of predictions not ok, if any."""
    part = rows[rows["observed_fraction"] == fraction]
    if part.empty:
        return f"{100 * fraction:.0f} % observed: no rows"
    note = not_ok_text(part)
    title = f"{100 * fraction:.0f} % observed ({count_range(part['observed'])} frames)"
    return title + (f", {note}" if note else "")


def _errorbar(ax: Axes, cells: pd.DataFrame, x: str, color: object, **style: object) -> None:
    """The ``value`` of ``cells`` against their ``x`` with the interval over seeds."""
    spread = [cells["value"] - cells["low"], cells["high"] - cells["value"]]
    ax.errorbar(cells[x].to_numpy(dtype=float), cells["value"].to_numpy(dtype=float),
                yerr=np.asarray(spread, dtype=float), color=color, markersize=3,
                elinewidth=0.8, capsize=2, **style)  # fmt: skip


# ---------------------------------------------------------------- the raw distribution


def fig_calibration(rows: pd.DataFrame) -> Figure:
    """Calibration of the ProMP's raw predictive distribution per space (joint space: the
    posterior's Gaussian; latent spaces: the Gaussian of the decoded posterior samples).

    ``rows``: the ``main`` ProMP rows of estimate ``predictive`` and variant ``raw``. Per
    metric of :data:`CALIBRATION_TARGETS` present a panel (two side by side, the coverages
    first), spaces on y, observed fraction as hue; dots are seed means over the ok test
    trajectories, diamonds the mean over seeds with its interval; the nominal coverage is a
    dashed line.
    """
    what = "fig_calibration"
    rows = checked_rows(rows, what, ["experiment", "estimate", "method", "variant"])
    rows = with_labels(_metric_rows(rows, list(CALIBRATION_TARGETS), what)).assign(
        Observed=lambda r: (
            (100 * r["observed_fraction"]).round().astype(int).astype(str) + " % observed"
        )
    )
    ok = ok_rows(rows, what)
    present = distinct(ok["metric"])
    metrics = [m for m in CALIBRATION_TARGETS if m in present]
    spaces = [space_label(s) for s in ordered(rows["space"], list(SPACE_NAMES))]
    fractions = sorted(rows["Observed"].unique(), key=lambda t: int(t.split()[0]))
    palette = hue_palette(fractions)
    height = max(1.8, 0.6 + 0.22 * len(spaces) * (1 + 0.5 * (len(fractions) - 1)))
    fig, axes = bounded_grid(len(metrics), 3.4, height, 2 if len(metrics) > 3 else 3,
                             sharey=True)  # fmt: skip
    for ax, metric in zip(axes, metrics, strict=True):
        part = seed_means(ok[ok["metric"] == metric], ["Space", "Observed"])
        seed_points(ax, part, "value", spaces, "Observed", fractions, palette, y="Space")
        target = CALIBRATION_TARGETS[metric]
        if target is not None:
            ax.axvline(target, color="0.3", ls="--", lw=1, zorder=0)
            ax.set_xlim(0, 1.02)
        else:
            log_if_wide([ax], part["value"], axis="x")
        ax.set_title(CALIBRATION_LABELS[metric], fontsize=8)
        ax.set_xlabel("")
        ax.set_ylabel("")
    seed_legend(fig, fractions, palette, "min-max or 95 % bootstrap CI over seeds", ncols=2)
    fig.suptitle("Calibration of the ProMP's raw predictive distribution (dashed: nominal)",
                 fontsize=10)  # fmt: skip
    return fig


# ---------------------------------------------------------------- reliability diagram


def reliability_cells(rows: pd.DataFrame, what: str = "fig_reliability") -> pd.DataFrame:
    """The points of :func:`fig_reliability`: per ``variant``, ``observed_fraction``,
    ``space`` and nominal ``level`` (of :data:`aepromp.prediction.calibration.LEVELS`) the
    mean coverage over seeds with its interval (:func:`seed_cells`)."""
    levels = {coverage_metric(level): level for level in LEVELS}
    ok = ok_rows(_metric_rows(rows, list(levels), what), what)
    ok = ok.assign(level=ok["metric"].astype(str).map(levels).astype(float))
    return seed_cells(ok, ["variant", "observed_fraction", "space", "level"])


def fig_reliability(rows: pd.DataFrame) -> Figure:
    """Reliability diagram of the ProMP's predictive distributions: the empirical coverage
    of the central intervals (the share of the predicted coordinates inside them) against
    their nominal level.

    ``rows``: the ``main`` ProMP rows of estimate ``predictive`` (every variant). One panel
    per variant of :data:`VARIANTS` present (side by side) and observed fraction (a row of
    panels each); per space a line through the means over seeds (:func:`reliability_cells`)
    with the interval over seeds as error bars; on the dashed diagonal a distribution is
    calibrated, below it overconfident.
    """
    what = "fig_reliability"
    rows = checked_rows(rows, what, ["experiment", "estimate", "method"])
    cells = reliability_cells(rows, what)
    present = distinct(cells["variant"])
    variants = [v for v in VARIANTS if v in present]
    fractions = sorted(rows["observed_fraction"].unique())
    spaces = ordered(cells["space"], list(SPACE_NAMES))
    palette = space_palette(spaces)
    coverage = rows[rows["metric"].str.startswith("coverage_")]
    fig, axes = panel_grid(len(variants) * len(fractions), 3.1, 3.1, sharex=True, sharey=True,
                           max_columns=len(variants), extra_height=1.3)  # fmt: skip
    for ax, (fraction, variant) in zip(axes, itertools.product(fractions, variants),
                                       strict=True):  # fmt: skip
        ax.plot([0, 1], [0, 1], color="0.3", ls="--", lw=1, zorder=0)
        part = cells[(cells["variant"] == variant) & (cells["observed_fraction"] == fraction)]
        for space in spaces:
            line = part[part["space"] == space].sort_values("level")
            if len(line):
                _errorbar(ax, line, "level", palette[space_label(space)], marker="o", lw=1,
                          label=space_label(space))  # fmt: skip
        ax.set(xlim=(0, 1), ylim=(0, 1.02), xlabel="nominal coverage",
               ylabel="empirical coverage")  # fmt: skip
        ax.label_outer()
        shown = coverage[(coverage["variant"] == variant)]
        ax.set_title(f"{VARIANTS[variant]}\n{_fraction_title(shown, fraction)}", fontsize=8)
    handles = [Line2D([], [], color=c, marker="o", markersize=3, label=s)
               for s, c in palette.items()]  # fmt: skip
    handles += [
        Line2D([], [], color="0.3", ls="--", lw=1, label="calibrated (empirical = nominal)"),
        Line2D([], [], color="0.3", marker="|", ls="",
               label=f"mean over seeds, {interval_text(cells['n_seeds'])}"),
    ]  # fmt: skip
    fig.legend(handles=handles, loc="outside lower center", ncols=4, frameon=False,
               fontsize=MIN_FONT_PT)  # fmt: skip
    fig.suptitle("Reliability of the ProMP's predictive distributions (mean over the ok test "
                 "trajectories, then over seeds)", fontsize=9)  # fmt: skip
    return fig


# ---------------------------------------------------------------- sharpness


def sharpness_cells(rows: pd.DataFrame, what: str = "fig_sharpness") -> pd.DataFrame:
    """The points of :func:`fig_sharpness`: per ``method``, ``variant``, ``space`` and
    ``observed_fraction`` the means over seeds of the width (``width``, m) and the coverage
    (``coverage``) of the central :data:`SHARPNESS_LEVEL` interval, with their intervals over
    seeds (``width_low`` ... ``coverage_high``) and the seeds (``n_seeds``). Rows of status
    ``deterministic`` (a method without a predictive distribution) are left out."""
    metrics = {width_metric(SHARPNESS_LEVEL): "width", coverage_metric(SHARPNESS_LEVEL): "coverage"}
    distributions = rows[rows["status"].astype(str) != "deterministic"]
    if distributions.empty:
        raise ValueError(f"{what}: every row is of status deterministic (no predictive "
                         "distribution and no conformal interval)")  # fmt: skip
    ok = ok_rows(_metric_rows(distributions, list(metrics), what, every=True), what)
    keys = ["method", "variant", "space", "observed_fraction"]
    cells = seed_cells(ok.assign(metric=ok["metric"].map(metrics)), [*keys, "metric"])
    wide = cells.pivot(index=keys, columns="metric", values=["value", "low", "high"])
    wide.columns = [name if stat == "value" else f"{name}_{stat}" for stat, name in wide.columns]
    wide = wide.reindex(columns=[f"{name}{stat}" for name in metrics.values()
                                 for stat in ("", "_low", "_high")])  # fmt: skip
    seeds = cells.groupby(keys, dropna=False)["n_seeds"].min().rename("n_seeds")
    both = wide.join(seeds).dropna(subset=["width", "coverage"]).reset_index()
    if both.empty:
        raise ValueError(f"{what}: no method, variant and space has ok rows of both "
                         f"{list(metrics)}")  # fmt: skip
    order = {(m, v): i for i, (m, v) in enumerate(itertools.product(METHOD_NAMES, VARIANTS))}
    spaces = {s: i for i, s in enumerate(ordered(both["space"], list(SPACE_NAMES)))}
    ranks = both.assign(
        rank=[order.get(key, len(order)) for key in zip(both["method"], both["variant"],
                                                         strict=True)],
        space_rank=both["space"].map(spaces),
    )  # fmt: skip
    ranks = ranks.sort_values(["rank", "method", "variant", "space_rank", "observed_fraction"],
                              kind="stable")  # fmt: skip
    return ranks.drop(columns=["rank", "space_rank"]).reset_index(drop=True)


def fig_sharpness(rows: pd.DataFrame) -> Figure:
    """The sharpness-calibration trade-off: the mean width (m) of the central 95 % intervals
    against their coverage, per method and variant (colour) and space (marker).

    ``rows``: the ``main`` rows of estimate ``predictive`` of every method (rows of status
    ``deterministic`` are left out). One panel per observed fraction side by side; a point
    per method, variant and space (:func:`sharpness_cells`) with the intervals over seeds as
    error bars; the nominal 95 % dashed and the coverages within
    :data:`COVERAGE_TOLERANCE` of it shaded; log x if the widths span more than a factor 10.
    """
    what = "fig_sharpness"
    rows = checked_rows(rows, what, ["experiment", "estimate"])
    cells = sharpness_cells(rows, what)
    labels = [predictor_label(m, v) for m, v in zip(cells["method"], cells["variant"],
                                                     strict=True)]  # fmt: skip
    cells = cells.assign(Predictor=labels)
    palette = hue_palette(list(dict.fromkeys(labels)), "Dark2")
    spaces = ordered(cells["space"], list(SPACE_NAMES))
    known = list(SPACE_NAMES)
    markers = {s: SPACE_MARKERS[(known.index(s) if s in known else len(known) + i)
                                % len(SPACE_MARKERS)] for i, s in enumerate(spaces)}  # fmt: skip
    fractions = sorted(cells["observed_fraction"].unique())
    shown = rows[rows["status"].astype(str) != "deterministic"]
    shown = shown[shown["metric"].isin([width_metric(SHARPNESS_LEVEL),
                                        coverage_metric(SHARPNESS_LEVEL)])]  # fmt: skip
    fig, axes = bounded_grid(len(fractions), 5.2, 4.0, len(fractions), sharey=True)
    for ax, fraction in zip(axes, fractions, strict=True):
        ax.axhspan(SHARPNESS_LEVEL - COVERAGE_TOLERANCE, SHARPNESS_LEVEL + COVERAGE_TOLERANCE,
                   color="0.9", zorder=0, lw=0)  # fmt: skip
        ax.axhline(SHARPNESS_LEVEL, color="0.3", ls="--", lw=1, zorder=1)
        part = cells[cells["observed_fraction"] == fraction]
        for cell in part.itertuples(index=False):
            xerr = [[cell.width - cell.width_low], [cell.width_high - cell.width]]
            yerr = [[cell.coverage - cell.coverage_low], [cell.coverage_high - cell.coverage]]
            ax.errorbar([cell.width], [cell.coverage], xerr=xerr, yerr=yerr,
                        color=palette[cell.Predictor], marker=markers[cell.space], markersize=4,
                        ls="none", elinewidth=0.6, alpha=0.85,
                        label=f"{cell.Predictor}, {space_label(cell.space)}")  # fmt: skip
        ax.set_title(_fraction_title(shown, fraction), fontsize=8)
        ax.set_xlabel(f"mean width of the central {100 * SHARPNESS_LEVEL:g} % interval (m)")
        ax.set_ylabel(f"coverage of the central {100 * SHARPNESS_LEVEL:g} % interval")
        ax.label_outer()
    log_if_wide(axes, cells["width"], ratio=10, axis="x")
    handles = [Line2D([], [], color=c, marker="o", ls="", label=p) for p, c in palette.items()]
    handles += [Line2D([], [], color="0.4", marker=markers[s], ls="", label=space_label(s))
                for s in spaces]  # fmt: skip
    handles += [
        Line2D([], [], color="0.3", ls="--", lw=1,
               label=f"nominal {SHARPNESS_LEVEL:g} (shaded: ±{COVERAGE_TOLERANCE:g})"),
        Line2D([], [], color="0.3", marker="+", ls="",
               label=f"mean over seeds, {interval_text(cells['n_seeds'])}"),
    ]  # fmt: skip
    fig.legend(handles=handles, loc="outside lower center", ncols=4, frameon=False,
               fontsize=MIN_FONT_PT)  # fmt: skip
    fig.suptitle("Width against coverage of the 95 % predictive intervals (narrow within the "
                 "shaded band is best)", fontsize=9)  # fmt: skip
    return fig
