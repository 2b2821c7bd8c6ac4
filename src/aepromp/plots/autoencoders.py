"""Figures of the autoencoder experiments: thesis section 4.3 (figures 4.2-4.6, A.2, A.3),
the init-state comparison and the main models over their seeds.

Every function takes the rows it draws (selected by :mod:`aepromp.figures.select` from
``ae_grid`` or ``ae_latent2d``, :data:`aepromp.tables.AE_GRID`) and returns a matplotlib
Figure (saved by :func:`aepromp.plots.save_figure`).
"""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import seaborn as sns
from matplotlib.cm import ScalarMappable
from matplotlib.collections import LineCollection
from matplotlib.colors import LogNorm, Normalize, to_rgba
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..grid import RUN_SETTINGS
from ..intervals import BOOT_SEED
from ..models.registry import INIT_STATES
from ..names import MODEL_NAMES, count_range, count_text, distinct, model_label, ordered, relabelled
from .style import (
    THESIS_KL_FACTOR,
    annotated_heatmap,
    interval_text,
    kl_axis,
    model_colors,
    seed_interval,
    thesis_kl_handle,
)

#: Number of leading frames used for the first-frames gap if no ``mse_first`` rows exist.
FIRST_FRAMES = 5


def _models(rows: pd.DataFrame) -> list[str]:
    """The models of ``rows`` in display order."""
    return ordered(rows["model"].unique(), list(MODEL_NAMES))


def _check_single_setting(rows: pd.DataFrame, by: Sequence[str], what: str) -> None:
    """Raise if a plotted cell mixes runs of several settings (other than seeds/epochs)."""
    other = [c for c in RUN_SETTINGS if c not in by]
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
    models = _models(rows)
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
    for ax, model in zip(axes.flat, models, strict=False):
        part = stats[stats["model"] == model]
        mean = part.pivot(index=y, columns=x, values="mean").reindex(index=ys, columns=xs)
        sd = part.pivot(index=y, columns=x, values="sd").reindex(index=ys, columns=xs)
        text = np.vectorize(_cell_text)(mean.to_numpy(float), sd.to_numpy(float))
        annotated_heatmap(ax, mean, text, norm, cmap)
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
        note = f"cells: mean ± sd over {count_range(stats['n'])} seeds"
    fig.suptitle(f"{title} ({note})", fontsize=10)
    return fig


def fig4_2_latent_hidden(rows: pd.DataFrame) -> Figure:
    """Thesis figure 4.2: test reconstruction MSE by latent and hidden dimension, per model.

    One heatmap per model (latent dimension on x, hidden dimension on y), each cell the mean
    over seeds, annotated with mean ± sd. ``rows``: the ``mse`` rows of that experiment's runs
    (main batch size, sequence length, KL factor and initial state).
    """
    what = "fig4_2_latent_hidden"
    _check_single_setting(rows, ["latent", "hidden"], what)
    return _heatmap_panels(
        rows, x="latent", y="hidden", xlabel="latent dimension", ylabel="hidden dimension",
        title="MSE by hidden and latent dimension", ncols=3,
    )  # fmt: skip


def fig4_3_batch_seq(rows: pd.DataFrame) -> Figure:
    """Thesis figure 4.3: test reconstruction MSE by batch size and sequence length, per model.

    One heatmap per model present (the thesis shows the RNN AE, LSTM AE and Linear AE):
    sequence length on x, batch size on y, each cell the mean ± sd over seeds of the
    ``mse`` rows of that experiment's runs.
    """
    what = "fig4_3_batch_seq"
    _check_single_setting(rows, ["batch_size", "seq_len"], what)
    return _heatmap_panels(
        rows, x="seq_len", y="batch_size", xlabel="sequence length (frames)",
        ylabel="batch size", title="MSE by batch size and sequence length", ncols=3,
    )  # fmt: skip


def fig_kl(rows: pd.DataFrame, model: str) -> Figure:
    """Thesis figures 4.4 (LSTM VAE) and 4.5 (LSTM VAE Linear): reconstruction MSE against
    the KL factor of ``model``.

    ``rows``: the ``mse`` rows of the KL experiment's runs of ``model``, every seed of
    ``autoencoders.seeds``. KL factor on a symmetric-log x axis (0 in the linear part on the
    left, shaded), the mean over seeds with the interval of
    :func:`aepromp.plots.style.seed_interval` (a 95 % bootstrap CI, the min-max range below
    three seeds) and the single seeds as grey dots.
    """
    what = f"fig_kl (model {model!r})"
    _check_single_setting(rows, ["kl_factor"], what)
    rows = rows.sort_values(["kl_factor", "seed"])
    factors = np.sort(rows["kl_factor"].unique())
    if (factors < 0).any():
        raise ValueError(f"{what}: negative kl_factor values {factors[factors < 0].tolist()}")
    fig, ax = plt.subplots(figsize=(6.0, 3.6), layout="constrained")
    ax.scatter(rows["kl_factor"], rows["value"], s=12, color="0.6", alpha=0.7, zorder=2,
               label="single seed")  # fmt: skip
    n_seeds = rows.groupby("kl_factor")["seed"].nunique()
    sns.lineplot(
        data=rows, x="kl_factor", y="value", estimator="mean", errorbar=seed_interval,
        err_style="bars", marker="o", color="C0", ax=ax, zorder=3,
        label=f"mean over seeds, {interval_text(n_seeds)}", err_kws={"capsize": 3},
    )  # fmt: skip
    kl_axis(ax, factors)
    values = rows["value"]
    if (values > 0).all() and values.max() / values.min() > 30:
        ax.set_yscale("log")
    ax.set_ylabel("reconstruction MSE")
    ax.set_title(f"{model_label(model)}: MSE by KL factor ({count_text(n_seeds, 'seed')})")
    handles, _ = ax.get_legend_handles_labels()
    if THESIS_KL_FACTOR in factors:
        handles.append(thesis_kl_handle())
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncols=3,
              frameon=False)  # fmt: skip
    return fig


def fig_latent2d(rows: pd.DataFrame) -> Figure:
    """Thesis figures 4.6 (salute, A038), A.2 (throw, A007), A.3 (hand waving, A023).

    ``rows``: the ``ae_latent2d`` rows of one action, sorted by model, sample and frame. One
    panel per model with the 2-dimensional latent trajectories of the test samples: each is a
    line whose opacity rises linearly from 0.1 at the first frame to 1 at the last (one
    LineCollection per panel, segments in sample order), its start marked by an open circle
    and its end by a filled triangle.
    """
    models = _models(rows)
    title = f"{rows['action_name'].iloc[0]} ({rows['action'].iloc[0]})"
    ncols = min(3, len(models))
    nrows = -(-len(models) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.0 * ncols, 2.9 * nrows + 0.4),
                             squeeze=False, layout="constrained")  # fmt: skip
    by_model = model_colors()
    n_samples = 0
    for i, (ax, model) in enumerate(zip(axes.flat, models, strict=False)):
        part = rows[rows["model"] == model]
        color = by_model.get(model, list(by_model.values())[i % len(by_model)])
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
    for ax in axes.flat[len(models) :]:
        ax.set_axis_off()
    handles = [
        Line2D([], [], color="0.3", lw=1.2, label="trajectory (opacity rises with time)"),
        Line2D([], [], ls="", marker="o", mfc="white", mec="0.25", label="start (first frame)"),
        Line2D([], [], ls="", marker="^", color="black", label="end (last frame)"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncols=3, frameon=False)
    fig.suptitle(f"2D latent space: {n_samples} test trajectories of {title}", fontsize=10)
    return fig


def _first_frames_gap(first: pd.DataFrame, frames: pd.DataFrame, model: str) -> str:
    """Mean first-frames MSE of every initial state of ``model`` as a short text: of the
    ``mse_first`` rows ``first``, or where they lack a state of the per-frame rows
    ``frames`` the mean of their first :data:`FIRST_FRAMES` frames."""
    frames, first = frames[frames["model"] == model], first[first["model"] == model]
    states = ordered(frames["init_state"], INIT_STATES)
    source = "mse_first"
    if not set(states) <= distinct(first["init_state"]):
        first, source = frames[frames["frame"] < FIRST_FRAMES], f"frames 0-{FIRST_FRAMES - 1}"
    means = first.groupby("init_state")["value"].mean()
    if len(states) < 2:
        return ""
    return f"first frames ({source}):\n" + ", ".join(f"{s} {means[s]:.2g}" for s in states)


def fig_init_state(frames: pd.DataFrame, first: pd.DataFrame) -> Figure:
    """Per-frame reconstruction MSE of the recurrent-decoder models by the initial state of
    the decoder: random (a new draw from N(0, I) on every decode, the thesis' decoders and
    the main setting), zeros and learned from the first latent frame.

    Not a thesis figure: it tests the explanation of sections 4.3.2, 4.4.4 and 4.5 that the
    first decoded frames of the RNN/LSTM decoders are poor "because of the random
    initialization". ``frames``: the ``mse_frame`` rows of the init-state runs of the
    models of :data:`aepromp.models.registry.RECURRENT_DECODERS`; ``first``: their
    ``mse_first`` rows. One panel per model, ``mse_frame`` against frame with hue
    ``init_state`` (in the order of :data:`aepromp.models.registry.INIT_STATES`), mean over
    seeds with seaborn's bootstrapped 95 % confidence band (seed :data:`BOOT_SEED`), log y.
    The panel titles give the first-frames MSE of every state (:func:`_first_frames_gap`).
    """
    what = "fig_init_state"
    _check_single_setting(frames, ["init_state", "frame"], what)
    rows = frames.assign(frame=frames["frame"].astype(int),
                         init_state=frames["init_state"].astype(str))  # fmt: skip
    models = _models(rows)
    hue_order = ordered(rows["init_state"], INIT_STATES)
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
        gap = _first_frames_gap(first, rows, model)
        ax.set_title(model_label(model) + (f"\n{gap}" if gap else ""), fontsize=8)
        ax.set_xlabel("frame")
        ax.set_ylabel("reconstruction MSE per frame")
    legend = axes[0, 0].get_legend()
    if legend is not None:
        legend.set_title("initial state")
    n_seeds = rows.groupby(["model", "init_state"])["seed"].nunique()
    fig.suptitle(
        f"Per-frame MSE by decoder initial state (mean, 95 % CI over "
        f"{count_text(n_seeds, 'seed')})",
        fontsize=10,
    )
    return fig


def fig_main_seeds(rows: pd.DataFrame) -> Figure:
    """The main models (section 4.3.5 setting) over random initialisations.

    The thesis stresses that "all the recurrent models are initialized randomly" and that
    the initialisation changes the results (section 4.3.1); this shows the reconstruction
    MSE (``rows``: the ``mse`` rows of the main runs) of every seed (dots) and the mean with
    a 95 % bootstrap interval (seed 0) per model.
    """
    _check_single_setting(rows, ["model"], "fig_main_seeds")
    labels = [model_label(m) for m in _models(rows)]
    rows = rows.assign(label=relabelled(rows["model"], model_label))
    fig, ax = plt.subplots(figsize=(7.0, 3.2), layout="constrained")
    sns.stripplot(data=rows, x="label", y="value", order=labels, color="0.55", size=4, ax=ax,
                  jitter=0.15)  # fmt: skip
    sns.pointplot(data=rows, x="label", y="value", order=labels, estimator="mean",
                  errorbar=("ci", 95), seed=BOOT_SEED, linestyle="none", color="C0",
                  markers="D", capsize=0.2, ax=ax)  # fmt: skip
    ax.set_xlabel("")
    ax.set_ylabel("test reconstruction MSE (m$^2$)")
    seeds = rows.groupby("model")["seed"].nunique()
    ax.set_title(f"Main models over {count_range(seeds)} seeds (mean, 95 % CI)", fontsize=9)
    ax.tick_params(axis="x", labelsize=8)
    return fig
