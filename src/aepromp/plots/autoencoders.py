"""Figures of the autoencoder experiments: thesis section 4.3 (figures 4.2-4.6, A.2, A.3).

Every function takes the tidy table(s) written by the autoencoder stage, selects the rows it
needs itself and returns a matplotlib Figure (saved by :func:`aepromp.plots.save_figure`).

``ae_grid`` has one row per (run, metric[, frame][, joint]) with the run parameters
:data:`RUN_PARAMS`, ``metric``, ``frame`` (only for ``mse_frame``), ``joint`` (only for the
per-joint ``rmse_mm``) and ``value``. ``ae_latent2d`` holds the 2-dimensional latent
trajectories (``z0``, ``z1`` per ``frame``) of test samples per ``model`` and ``action``.
"""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import seaborn as sns
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.collections import LineCollection
from matplotlib.colors import LogNorm, Normalize, to_rgba
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from .. import grid

#: Model ids in display order, with the names the thesis uses for them.
MODEL_NAMES: dict[str, str] = {
    "linear": "Linear AE",
    "rnn": "RNN AE",
    "lstm": "LSTM AE",
    "lstm_vae": "LSTM VAE",
    "lstm_ae_linear": "LSTM AE Linear",
    "lstm_vae_linear": "LSTM VAE Linear",
}
#: Run parameters of ``ae_grid``: those that identify a run, and its number of epochs.
RUN_PARAMS: tuple[str, ...] = (*grid.RUN_PARAMS, "epochs")
#: Models with a recurrent decoder, whose initial decoder state matters (fig_init_state).
RECURRENT_DECODERS: tuple[str, ...] = ("rnn", "lstm", "lstm_vae")
#: KL factor the thesis keeps for later experiments (section 4.3.3).
THESIS_KL_FACTOR = 1e-6
#: Seed of seaborn's bootstrap for the 95 % confidence intervals (deterministic figures).
BOOT_SEED = 0
#: Number of leading frames used for the first-frames gap if no ``mse_first`` rows exist.
FIRST_FRAMES = 5

_GRID_COLUMNS = (*RUN_PARAMS, "metric", "frame", "joint", "value")
_LATENT_COLUMNS = ("model", "action", "action_name", "sample_id", "frame", "z0", "z1")
# Parameters that must be constant per model and plotted cell (besides seed and epochs).
_SETTINGS = ("latent", "hidden", "batch_size", "seq_len", "kl_factor", "init_state")


def model_label(model: str) -> str:
    """Display name of a model id (the id itself if unknown)."""
    return MODEL_NAMES.get(model, model)


def _order_models(models: Sequence[str]) -> list[str]:
    present = set(models)
    known = [m for m in MODEL_NAMES if m in present]
    return known + sorted(present - set(known))


def _require_columns(table: pd.DataFrame, columns: Sequence[str], name: str) -> None:
    missing = [c for c in columns if c not in table.columns]
    if missing:
        raise ValueError(f"{name} table lacks column(s) {missing}; has {list(table.columns)}")


def _select(
    grid: pd.DataFrame, metric: str, what: str, models: Sequence[str] | None = None
) -> pd.DataFrame:
    """Rows of ``metric`` (per run, no joint; per frame only for ``mse_frame``) as a copy."""
    _require_columns(grid, _GRID_COLUMNS, "ae_grid")
    rows = grid[(grid["metric"] == metric) & grid["joint"].isna()]
    rows = rows[rows["frame"].notna()] if metric == "mse_frame" else rows[rows["frame"].isna()]
    if models is not None:
        rows = rows[rows["model"].isin(models)]
    rows = rows[rows["value"].notna()]
    if rows.empty:
        scope = f" for model(s) {list(models)}" if models is not None else ""
        present = sorted(grid["metric"].dropna().unique())
        models_present = sorted(grid["model"].dropna().unique())
        raise ValueError(
            f"{what}: no rows with metric {metric!r}{scope} in ae_grid "
            f"(metrics present: {present}, models present: {models_present})"
        )
    return rows.copy()


def _check_single_setting(rows: pd.DataFrame, by: Sequence[str], what: str) -> None:
    """Raise if a plotted cell mixes runs of several settings (other than seeds/epochs)."""
    other = [c for c in _SETTINGS if c not in by]
    counts = rows.groupby(["model", *by], dropna=False)[other].nunique(dropna=False)
    mixed = counts[(counts > 1).any(axis=1)]
    if not mixed.empty:
        cols = sorted(c for c in other if (mixed[c] > 1).any())
        raise ValueError(
            f"{what}: rows mix several values of {cols} within one plotted cell, e.g. "
            f"{dict(zip(['model', *by], np.atleast_1d(mixed.index[0]), strict=True))}; "
            "filter the table to the runs of this experiment first"
        )


def _seed_stats(rows: pd.DataFrame, keys: Sequence[str]) -> pd.DataFrame:
    """Mean, sd and number of seeds of ``value`` per ``keys`` (sd is NaN for one seed)."""
    return (
        rows.groupby(list(keys), dropna=False)["value"]
        .agg(mean="mean", sd="std", n="count")
        .reset_index()
    )


def _count_range(counts: pd.Series) -> str:
    """``"n"`` if all counts equal, else ``"min-max"``."""
    low, high = int(counts.min()), int(counts.max())
    return f"{low}" if low == high else f"{low}-{high}"


def _seeds_text(counts: pd.Series) -> str:
    text = _count_range(counts)
    return f"{text} seed" if text == "1" else f"{text} seeds"


def _cell_text(mean: float, sd: float) -> str:
    if np.isnan(mean):
        return ""
    return f"{mean:.3g}" if np.isnan(sd) else f"{mean:.3g}\n±{sd:.2g}"


def _heatmap_panels(
    rows: pd.DataFrame,
    x: str,
    y: str,
    xlabel: str,
    ylabel: str,
    title: str,
    ncols: int,
) -> Figure:
    """One heatmap per model of the seed-mean ``value`` (annotated mean ± sd), shared log colours.

    Rows of each heatmap are ``y`` in descending order (largest at the top), columns ``x``
    ascending; empty cells are left blank.
    """
    models = _order_models(rows["model"].unique())
    stats = _seed_stats(rows, ["model", y, x])
    positive = stats.loc[stats["mean"] > 0, "mean"]
    if len(positive) == len(stats) and positive.max() > positive.min():
        norm: Normalize = LogNorm(vmin=positive.min(), vmax=positive.max())
        scale = "log scale"
    else:
        norm = Normalize(vmin=stats["mean"].min(), vmax=stats["mean"].max())
        scale = "linear scale"
    cmap = plt.get_cmap("rocket_r")
    xs = sorted(stats[x].unique())
    ys = sorted(stats[y].unique(), reverse=True)
    ncols = min(ncols, len(models))
    nrows = -(-len(models) // ncols)
    cell = 0.55 + 0.1 * max(0, 6 - len(xs))
    width = ncols * (0.9 + cell * len(xs)) + 1.0
    height = nrows * (0.8 + 0.45 * len(ys)) + 0.5
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, height), squeeze=False,
                             layout="constrained")  # fmt: skip
    annot_size = 6 if len(xs) <= 6 else 5
    for ax, model in zip(axes.flat, models, strict=False):
        part = stats[stats["model"] == model]
        mean = part.pivot(index=y, columns=x, values="mean").reindex(index=ys, columns=xs)
        sd = part.pivot(index=y, columns=x, values="sd").reindex(index=ys, columns=xs)
        text = np.vectorize(_cell_text)(mean.to_numpy(float), sd.to_numpy(float))
        sns.heatmap(
            mean, ax=ax, norm=norm, cmap=cmap, cbar=False, annot=text, fmt="",
            annot_kws={"fontsize": annot_size}, linewidths=0.5, linecolor="white", square=False,
        )  # fmt: skip
        ax.set_title(model_label(model), fontsize=9)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.tick_params(axis="y", rotation=0)
    for ax in axes.flat[len(models) :]:
        ax.set_axis_off()
    bar = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=axes, shrink=0.8, pad=0.02)
    bar.set_label(f"reconstruction MSE, mean over seeds ({scale})")
    if stats["n"].max() == 1:
        note = "cells: a single seed"
    else:
        note = f"cells: mean ± sd over {_count_range(stats['n'])} seeds"
    fig.suptitle(f"{title} ({note})", fontsize=10)
    return fig


def fig4_2_latent_hidden(grid: pd.DataFrame) -> Figure:
    """Thesis figure 4.2: test reconstruction MSE by latent and hidden dimension, per model.

    One heatmap per model (latent dimension on x, hidden dimension on y), each cell the mean
    over seeds of the ``mse`` rows, annotated with mean ± sd. ``grid`` must already be
    restricted to the runs of that experiment (main batch size, sequence length, KL factor
    and initial state); all its ``mse`` rows are used.
    """
    what = "fig4_2_latent_hidden"
    rows = _select(grid, "mse", what)
    _check_single_setting(rows, ["latent", "hidden"], what)
    return _heatmap_panels(
        rows, x="latent", y="hidden", xlabel="latent dimension", ylabel="hidden dimension",
        title="MSE by hidden and latent dimension", ncols=3,
    )  # fmt: skip


def fig4_3_batch_seq(grid: pd.DataFrame) -> Figure:
    """Thesis figure 4.3: test reconstruction MSE by batch size and sequence length, per model.

    One heatmap per model present (the thesis shows the RNN AE, LSTM AE and Linear AE):
    sequence length on x, batch size on y, each cell the mean ± sd over seeds of ``mse``.
    """
    what = "fig4_3_batch_seq"
    rows = _select(grid, "mse", what)
    _check_single_setting(rows, ["batch_size", "seq_len"], what)
    return _heatmap_panels(
        rows, x="seq_len", y="batch_size", xlabel="sequence length (frames)",
        ylabel="batch size", title="MSE by batch size and sequence length", ncols=3,
    )  # fmt: skip


def _kl_tick_label(value: float) -> str:
    if value == 0:
        return "$0$"
    exponent = np.log10(value)
    if np.isclose(exponent, round(exponent)):
        return f"$10^{{{round(exponent)}}}$"
    return f"{value:g}"


def kl_axis(ax: Axes, factors: np.ndarray) -> None:
    """A symmetric-log x axis over the KL ``factors`` whose shaded linear part holds 0
    (figures 4.4, 4.5, 4.12, 4.13); nothing to do without a positive factor."""
    positive = factors[factors > 0]
    if not len(positive):
        return
    linthresh = positive.min() / 10
    ax.set_xscale("symlog", linthresh=linthresh, linscale=0.6)
    left = -linthresh * 0.5 if factors.min() == 0 else positive.min() / 3
    ax.set_xlim(left, positive.max() * 3)
    ticks = factors if len(factors) <= 12 else np.r_[factors[factors == 0], positive[::2]]
    ax.set_xticks(ticks, [_kl_tick_label(t) for t in ticks])
    ax.xaxis.set_minor_locator(plt.NullLocator())
    if factors.min() == 0:
        ax.axvspan(left, linthresh, color="0.92", zorder=0, lw=0)


def _fig_kl(grid: pd.DataFrame, model: str, figure: str) -> Figure:
    what = f"{figure} (model {model!r})"
    rows = _select(grid, "mse", what, models=[model])
    _check_single_setting(rows, ["kl_factor"], what)
    rows = rows.sort_values(["kl_factor", "seed"])
    factors = np.sort(rows["kl_factor"].unique())
    if (factors < 0).any():
        raise ValueError(f"{what}: negative kl_factor values {factors[factors < 0].tolist()}")
    fig, ax = plt.subplots(figsize=(6.0, 3.6), layout="constrained")
    ax.scatter(rows["kl_factor"], rows["value"], s=12, color="0.6", alpha=0.7, zorder=2,
               label="single seed")  # fmt: skip
    sns.lineplot(
        data=rows, x="kl_factor", y="value", estimator="mean", errorbar=("ci", 95),
        seed=BOOT_SEED, err_style="bars", marker="o", color="C0", ax=ax, zorder=3,
        label="mean over seeds, 95 % CI", err_kws={"capsize": 3},
    )  # fmt: skip
    kl_axis(ax, factors)
    if THESIS_KL_FACTOR in factors:
        ax.axvline(THESIS_KL_FACTOR, color="C3", ls="--", lw=1, zorder=1,
                   label="thesis choice $10^{-6}$")  # fmt: skip
    values = rows["value"]
    if (values > 0).all() and values.max() / values.min() > 30:
        ax.set_yscale("log")
    ax.set_xlabel("KL factor (0, then log scale)" if factors.min() == 0 else "KL factor")
    ax.set_ylabel("reconstruction MSE")
    n_seeds = rows.groupby("kl_factor")["seed"].nunique()
    ax.set_title(f"{model_label(model)}: MSE by KL factor ({_seeds_text(n_seeds)})")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncols=3, fontsize=7, frameon=False)
    return fig


def fig4_4_kl(grid: pd.DataFrame, model: str = "lstm_vae") -> Figure:
    """Thesis figure 4.4: reconstruction MSE against the KL factor of the LSTM VAE.

    KL factor on a symmetric-log x axis (0 in the linear part on the left, shaded), the mean
    ``mse`` over seeds with seaborn's bootstrapped 95 % confidence interval (seed
    :data:`BOOT_SEED`) and the single seeds as grey dots.
    """
    return _fig_kl(grid, model, "fig4_4_kl")


def fig4_5_kl(grid: pd.DataFrame, model: str = "lstm_vae_linear") -> Figure:
    """Thesis figure 4.5: as figure 4.4 (:func:`fig4_4_kl`) for the LSTM VAE Linear."""
    return _fig_kl(grid, model, "fig4_5_kl")


def _select_action(latent: pd.DataFrame, action: str) -> pd.DataFrame:
    _require_columns(latent, _LATENT_COLUMNS, "ae_latent2d")
    rows = latent[(latent["action"] == action) | (latent["action_name"] == action)]
    rows = rows.dropna(subset=["z0", "z1", "frame"])
    if rows.empty:
        present = sorted(latent["action"].dropna().unique())
        raise ValueError(f"fig_latent2d: no latent rows for action {action!r} (present: {present})")
    return rows


def fig_latent2d(latent: pd.DataFrame, action: str) -> Figure:
    """Thesis figures 4.6 (salute, A038), A.2 (throw, A007), A.3 (hand waving, A023).

    One panel per model with the 2-dimensional latent trajectories of the test samples of
    ``action`` (an action id such as ``"A038"`` or its ``action_name``): each trajectory is a
    line whose opacity rises linearly from 0.1 at the first frame to 1 at the last (one
    LineCollection per panel, segments in sample order), its start marked by an open circle
    and its end by a filled triangle.
    """
    rows = _select_action(latent, action).sort_values(["model", "sample_id", "frame"])
    models = _order_models(rows["model"].unique())
    names = rows["action_name"].dropna().unique()
    ids = rows["action"].dropna().unique()
    title = f"{names[0] if len(names) else action} ({ids[0] if len(ids) else action})"
    ncols = min(3, len(models))
    nrows = -(-len(models) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.0 * ncols, 2.9 * nrows + 0.4),
                             squeeze=False, layout="constrained")  # fmt: skip
    palette = sns.color_palette("colorblind", len(MODEL_NAMES))
    n_samples = 0
    for i, (ax, model) in enumerate(zip(axes.flat, models, strict=False)):
        part = rows[rows["model"] == model]
        color = palette[list(MODEL_NAMES).index(model) if model in MODEL_NAMES else i % 6]
        segments, colors, starts, ends = [], [], [], []
        for _, sample in part.groupby("sample_id", sort=True):
            z = sample[["z0", "z1"]].to_numpy(float)
            starts.append(z[0])
            ends.append(z[-1])
            if len(z) < 2:
                continue
            alpha = np.linspace(0.1, 1.0, len(z) - 1)
            segments.extend(np.stack([z[:-1], z[1:]], axis=1))
            colors.extend(to_rgba(color, a) for a in alpha)
        n_samples = max(n_samples, len(starts))
        ax.add_collection(LineCollection(segments, colors=colors, linewidths=1.0, zorder=2))
        starts_a, ends_a = np.array(starts), np.array(ends)
        ax.scatter(*starts_a.T, s=14, facecolors="white", edgecolors="0.25", linewidths=0.8,
                   zorder=3)  # fmt: skip
        ax.scatter(*ends_a.T, s=16, marker="^", color="black", zorder=4)
        ax.autoscale_view()
        ax.margins(0.05)
        ax.set_title(model_label(model), fontsize=9)
        ax.set_xlabel("$z_0$")
        ax.set_ylabel("$z_1$")
        ax.tick_params(labelsize=7)
    for ax in axes.flat[len(models) :]:
        ax.set_axis_off()
    handles = [
        Line2D([], [], color="0.3", lw=1.2, label="trajectory (opacity rises with time)"),
        Line2D([], [], ls="", marker="o", mfc="white", mec="0.25", label="start (first frame)"),
        Line2D([], [], ls="", marker="^", color="black", label="end (last frame)"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncols=3, fontsize=7, frameon=False)
    fig.suptitle(f"2D latent space: {n_samples} test trajectories of {title}", fontsize=10)
    return fig


def _first_frames_gap(grid: pd.DataFrame, frames: pd.DataFrame, model: str) -> str:
    """Mean first-frames MSE for zeros vs learned initial state as a short text."""
    first = grid[
        (grid["metric"] == "mse_first") & (grid["model"] == model) & grid["frame"].isna()
        & grid["joint"].isna()
    ]  # fmt: skip
    source = "mse_first"
    if set(first["init_state"]) < {"zeros", "learned"}:
        first = frames[(frames["model"] == model) & (frames["frame"] < FIRST_FRAMES)]
        source = f"frames 0-{FIRST_FRAMES - 1}"
    means = first.groupby("init_state")["value"].mean()
    if not {"zeros", "learned"} <= set(means.index):
        return ""
    zeros, learned = means["zeros"], means["learned"]
    ratio = f", ratio {zeros / learned:.2g}" if learned > 0 else ""
    return f"first frames ({source}):\nzeros {zeros:.2g}, learned {learned:.2g}{ratio}"


def fig_init_state(grid: pd.DataFrame) -> Figure:
    """Per-frame reconstruction MSE of the recurrent-decoder models, zeros vs learned state.

    Not a thesis figure: it tests the explanation of sections 4.3.2 and 4.5 that the first
    decoded frames of the RNN/LSTM decoders are poor because of the initial (in the thesis:
    random) decoder state. One panel per model of :data:`RECURRENT_DECODERS` present,
    ``mse_frame`` against frame with hue ``init_state``, mean over seeds with seaborn's
    bootstrapped 95 % confidence band (seed :data:`BOOT_SEED`), log y. The panel titles give
    the first-frames gap (``mse_first`` if present, else the mean of the first
    :data:`FIRST_FRAMES` frames).
    """
    what = "fig_init_state"
    rows = _select(grid, "mse_frame", what, models=RECURRENT_DECODERS)
    _check_single_setting(rows, ["init_state", "frame"], what)
    rows["frame"] = rows["frame"].astype(int)
    rows["init_state"] = rows["init_state"].astype(str)
    models = _order_models(rows["model"].unique())
    hue_order = [s for s in ("zeros", "learned") if s in set(rows["init_state"])]
    hue_order += sorted(set(rows["init_state"]) - set(hue_order))
    palette = dict(zip(hue_order, sns.color_palette("colorblind", len(hue_order)), strict=True))
    fig, axes = plt.subplots(1, len(models), figsize=(3.6 * len(models), 3.4), squeeze=False,
                             sharey=True, layout="constrained")  # fmt: skip
    for ax, model in zip(axes[0], models, strict=True):
        part = rows[rows["model"] == model].sort_values(["init_state", "frame", "seed"])
        sns.lineplot(
            data=part, x="frame", y="value", hue="init_state", hue_order=hue_order,
            palette=palette, estimator="mean", errorbar=("ci", 95), seed=BOOT_SEED, ax=ax,
            legend=ax is axes[0, 0],
        )  # fmt: skip
        if (rows["value"] > 0).all():
            ax.set_yscale("log")
        gap = _first_frames_gap(grid, rows, model)
        ax.set_title(model_label(model) + (f"\n{gap}" if gap else ""), fontsize=8)
        ax.set_xlabel("frame")
        ax.set_ylabel("reconstruction MSE per frame")
    legend = axes[0, 0].get_legend()
    if legend is not None:
        legend.set_title("initial state")
    n_seeds = rows.groupby(["model", "init_state"])["seed"].nunique()
    fig.suptitle(
        f"Per-frame MSE by decoder initial state (mean, 95 % CI over {_seeds_text(n_seeds)})",
        fontsize=10,
    )
    return fig


def fig_main_seeds(grid: pd.DataFrame) -> Figure:
    """The main models (section 4.3.5 setting) over random initialisations.

    The thesis stresses that "all the recurrent models are initialized randomly" and that
    the initialisation changes the results (section 4.3.1); this shows the reconstruction
    MSE of every seed (dots) and the mean with a 95 % bootstrap interval (seed 0) per model.
    """
    rows = _select(grid, "mse", "fig_main_seeds")
    _check_single_setting(rows, ["model"], "fig_main_seeds")
    order = _order_models(rows["model"].unique())
    rows["label"] = rows["model"].map(model_label)
    labels = [model_label(m) for m in order]
    fig, ax = plt.subplots(figsize=(7.0, 3.2), layout="constrained")
    sns.stripplot(data=rows, x="label", y="value", order=labels, color="0.55", size=4, ax=ax,
                  jitter=0.15)  # fmt: skip
    sns.pointplot(data=rows, x="label", y="value", order=labels, estimator="mean",
                  errorbar=("ci", 95), seed=BOOT_SEED, linestyle="none", color="C0",
                  markers="D", capsize=0.2, ax=ax)  # fmt: skip
    ax.set_xlabel("")
    ax.set_ylabel("test reconstruction MSE (m$^2$)")
    seeds = rows.groupby("model")["seed"].nunique()
    ax.set_title(f"Main models over {_count_range(seeds)} seeds (mean, 95 % CI)", fontsize=9)
    ax.tick_params(axis="x", labelsize=8)
    return fig
