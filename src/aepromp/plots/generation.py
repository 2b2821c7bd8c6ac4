"""Figures of the motion-generation experiments: thesis section 4.5 (figures 4.18-4.21).

Every function takes a tidy table written by the generation stage, selects the rows it needs
itself and returns a matplotlib Figure (saved by :func:`aepromp.plots.save_figure`);
:func:`write_motion_gif` animates one motion.

A generator is a pair (``model``, ``space``): an autoencoder model id in both for a ProMP
fitted in that autoencoder's latent space (AE-ProMP), ``joint`` in both for the joint-space
ProMP, ``lstm3lr`` and the autoencoder model id for the LSTM-3LR baseline (generating from a
random first latent frame) and ``real`` in both for real test motion.

``generation`` has one row per generator x ``seed`` (the autoencoder's; 0 for the joint space
and real motion) x ``generation_seed`` x ``action`` (an action id, or ``all`` for the whole
set) x ``metric`` (:data:`METRICS`): ``value`` and ``n`` (the samples or pairs it used).

``generation_timing`` has one row per generator and ``mode`` (``single`` or ``batched``):
``seconds`` (median wall time per 50-frame motion), ``repeats``, ``n_trajectories`` and
``threads``.

``generation_examples`` holds the generated motions to draw: per generator, ``seed``,
``action`` and ``sample`` the ``frame`` and the 75 coordinates of
:data:`aepromp.tables.COORD_COLUMNS`.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import seaborn as sns
from matplotlib.animation import FuncAnimation, PillowWriter
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import FuncFormatter

from ..actions import ACTION_NAMES
from ..metrics import METRICS
from ..skeleton import BONES, N_JOINTS
from ..tables import COORD_COLUMNS
from .autoencoders import MODEL_NAMES, _count_range, _require_columns, model_label
from .prediction import (
    GROUND_TRUTH_COLOR,
    MODES,
    _draw_strip,
    _interval_text,
    _ordered,
    _pose_frames,
    _seconds_text,
    _seed_interval,
    method_label,
)

#: Kinds of generator in display order: the joint-space ProMP, the AE-ProMPs, the LSTM-3LR
#: baselines and real motion.
GENERATOR_KINDS: tuple[str, ...] = ("joint", "promp", "lstm3lr", "real")
#: Quality metrics in display order, with their panel titles.
METRIC_NAMES: dict[str, str] = {
    "fid": "FID",
    "accuracy": "action recognition accuracy",
    "diversity": "diversity",
    "multimodality": "multimodality",
    "bone_length_deviation": "bone length deviation",
    "jerk": "jerk",
    "seated_share": "share of seated poses",
}
#: Which direction of each metric is better.
METRIC_BETTER: dict[str, str] = {
    "fid": "lower is better",
    "accuracy": "higher is better",
    "diversity": "closer to real is better",
    "multimodality": "closer to real is better",
    "bone_length_deviation": "lower is better",
    "jerk": "closer to real is better",
    "seated_share": "lower is better",
}
#: Metrics drawn on a log x axis if all their values are positive.
LOG_METRICS: tuple[str, ...] = ("fid", "jerk")

GENERATION_COLUMNS: tuple[str, ...] = (
    "model", "space", "seed", "generation_seed", "action", "metric", "value", "n",
)  # fmt: skip
TIMING_COLUMNS: tuple[str, ...] = (
    "model", "space", "mode", "seconds", "repeats", "n_trajectories", "threads",
)  # fmt: skip
EXAMPLE_COLUMNS: tuple[str, ...] = ("model", "space", "seed", "action", "sample", "frame",
                                    *COORD_COLUMNS)  # fmt: skip
# Background of the labels of the reference lines.
_LABEL_BOX = {"boxstyle": "round,pad=0.15", "facecolor": "white", "alpha": 0.8, "lw": 0}
# Columns that identify one point of the quality figure.
_QUALITY_ID = ("model", "space", "seed", "generation_seed", "metric")


def _kind(model: str) -> str:
    """The kind of generator (:data:`GENERATOR_KINDS`) of a ``model``."""
    return model if model in GENERATOR_KINDS else "promp"


def generator_label(model: str, space: str) -> str:
    """Display name of the generator (``model``, ``space``), e.g. ``"ProMP, LSTM VAE"``."""
    kind = _kind(model)
    if kind == "joint":
        return "joint-space ProMP"
    if kind == "real":
        return "real motion"
    return f"{method_label(kind)}, {model_label(space)}"


def generator_order(generators: Iterable[tuple[str, str]]) -> list[tuple[str, str]]:
    """The distinct (``model``, ``space``) pairs in display order: the joint-space ProMP,
    the AE-ProMPs, then the LSTM-3LR baselines (each in :data:`MODEL_NAMES` order, unknown
    spaces sorted after them) and real motion last."""
    known = list(MODEL_NAMES)

    def key(generator: tuple[str, str]) -> tuple:
        model, space = generator
        place = known.index(space) if space in known else len(known)
        return GENERATOR_KINDS.index(_kind(model)), place, space, model

    return sorted({(str(m), str(s)) for m, s in generators}, key=key)


def _generators(rows: pd.DataFrame) -> list[tuple[str, str]]:
    """The generators of ``rows`` in display order."""
    return generator_order(zip(rows["model"], rows["space"], strict=True))


def _with_generator(rows: pd.DataFrame) -> pd.DataFrame:
    """``rows`` with ``model`` and ``space`` as text and the display column ``generator``."""
    model, space = rows["model"].astype(str), rows["space"].astype(str)
    labels = [generator_label(m, s) for m, s in zip(model, space, strict=True)]
    return rows.assign(model=model, space=space, generator=labels)


def _generator_palette(generators: Iterable[tuple[str, str]]) -> dict[str, object]:
    """A colour per generator label (in display order): real motion black, the others the
    colorblind palette in turn."""
    colours = sns.color_palette("colorblind", 10)
    generated = [g for g in generator_order(generators) if _kind(g[0]) != "real"]
    palette = {generator_label(*g): colours[i % 10] for i, g in enumerate(generated)}
    return {**palette, generator_label("real", "real"): GROUND_TRUTH_COLOR}


def _check_unique(rows: pd.DataFrame, keys: Iterable[str], what: str) -> None:
    """Raise if several rows share the ``keys``."""
    keys = list(keys)
    repeated = rows[rows.duplicated(keys, keep=False)]
    if not repeated.empty:
        first = dict(zip(keys, repeated[keys].iloc[0], strict=True))
        raise ValueError(f"{what}: several rows for {first}; keep one per {keys}")


# ---------------------------------------------------------------- figure 4.18: timing


def _reference_lines(ax: Axes, references: Mapping[str, float]) -> None:
    """Dashed vertical lines at the ``references`` (label: seconds), each labelled."""
    for label, seconds in references.items():
        ax.axvline(seconds, color="0.3", ls="--", lw=1, zorder=0)
        ax.text(seconds, 0.98, label, transform=ax.get_xaxis_transform(), rotation=90, ha="right",
                va="top", fontsize=6, color="0.3", bbox=_LABEL_BOX)  # fmt: skip


def fig4_18_generation_time(
    timing: pd.DataFrame, thesis_seconds: Mapping[str, float] | None = None
) -> Figure:
    """Thesis figure 4.18: time to generate one 50-frame motion per generator and mode.

    One horizontal bar per generator (y, joint-space ProMP first) and mode (hue: one motion
    at a time and batched), labelled with the time, on a log x axis. ``thesis_seconds`` maps
    a label to seconds drawn as labelled dashed vertical lines, e.g. the thesis' times.
    """
    what = "fig4_18_generation_time"
    _require_columns(timing, TIMING_COLUMNS, "generation_timing")
    rows = _with_generator(timing[np.isfinite(timing["seconds"].astype(float))])
    if rows.empty:
        raise ValueError(f"{what}: no generation_timing rows with a finite time")
    _check_unique(rows, ["model", "space", "mode"], what)
    labels = [generator_label(*g) for g in _generators(rows)]
    modes = _ordered(rows["mode"], MODES)
    palette = dict(zip(modes, sns.color_palette("colorblind", len(modes)), strict=True))
    fig, ax = plt.subplots(figsize=(6.0, 1.0 + 0.3 * len(modes) * len(labels)),
                           layout="constrained")  # fmt: skip
    sns.barplot(data=rows, x="seconds", y="generator", hue="mode", order=labels,
                hue_order=modes, palette=palette, errorbar=None, ax=ax, legend=False)  # fmt: skip
    for container in ax.containers:
        ax.bar_label(container, fmt=_seconds_text, fontsize=6, padding=2)
    _reference_lines(ax, dict(thesis_seconds or {}))
    ax.set_xscale("log")
    ax.set_xlabel("seconds per 50-frame motion (log scale)")
    ax.set_ylabel("")
    handles = [Patch(color=palette[m], label=f"{m} generation") for m in modes]
    fig.legend(handles=handles, loc="outside lower center", ncols=len(modes), fontsize=7,
               frameon=False)  # fmt: skip
    fig.suptitle(
        f"Time to generate one motion (median of {_count_range(rows['repeats'])} repeats, "
        f"{_count_range(rows['threads'])} thread(s))",
        fontsize=10,
    )
    return fig


# ---------------------------------------------------------------- figures 4.19-4.21: strips


def _example_strips(rows: pd.DataFrame, action: str) -> list[tuple[tuple[str, str], np.ndarray]]:
    """Per generator of ``action`` in display order: its joints ``(T, 25, 3)`` of the lowest
    seed and sample; raises unless these have the frames 0..T-1 once each."""
    _require_columns(rows, EXAMPLE_COLUMNS, "generation_examples")
    rows = _with_generator(rows)
    chosen = rows[rows["action"].astype(str) == action]
    if chosen.empty:
        present = sorted(rows["action"].dropna().astype(str).unique())
        raise ValueError(
            f"generation_strips_figure: no generation_examples rows of action {action!r} "
            f"(present: {present})"
        )
    strips = []
    for model, space in _generators(chosen):
        strip = chosen[(chosen["model"] == model) & (chosen["space"] == space)]
        strip = strip[strip["seed"] == strip["seed"].min()]
        strip = strip[strip["sample"] == strip["sample"].min()].sort_values("frame")
        if (strip["frame"].to_numpy() != np.arange(len(strip))).any():
            raise ValueError(
                f"generation_strips_figure: the motion of {generator_label(model, space)!r} "
                "lacks frames 0..T-1 once each"
            )
        joints = strip[COORD_COLUMNS].to_numpy(float).reshape(len(strip), N_JOINTS, 3)
        strips.append(((model, space), joints))
    return strips


def generation_strips_figure(
    rows: pd.DataFrame, action: str, n_poses: int = 8, spacing: float = 0.6
) -> Figure:
    """Thesis figures 4.19-4.21: generated motions of one action as pose strips.

    ``rows``: ``generation_examples`` rows. One strip per generator (real motion first if
    present, then in :func:`generator_order`), of its lowest seed and sample (sample 0),
    front view, ``n_poses`` evenly spaced frames in the generator's colour (real motion in
    black), titled with :func:`generator_label`.
    """
    strips = _example_strips(rows, action)
    strips.sort(key=lambda strip: _kind(strip[0][0]) != "real")
    palette = _generator_palette(generator for generator, _ in strips)
    n_slots = max(len(_pose_frames(len(joints), 0, n_poses)) for _, joints in strips)
    fig, axes = plt.subplots(len(strips), 1, figsize=(1.0 * n_slots, 1.9 * len(strips) + 0.4),
                             squeeze=False, layout="constrained")  # fmt: skip
    for ax, (generator, joints) in zip(axes[:, 0], strips, strict=True):
        label = generator_label(*generator)
        _draw_strip(ax, joints, 0, palette[label], n_poses, spacing)
        ax.set_title(label, fontsize=8, loc="left")
    name = ACTION_NAMES.get(action)
    fig.suptitle(f"{action} {name}: generated motion" if name else f"{action}: generated motion",
                 fontsize=9)  # fmt: skip
    return fig


# ---------------------------------------------------------------- generation quality


def _quality_rows(table: pd.DataFrame) -> tuple[pd.DataFrame, int]:
    """The rows of action ``all`` with a finite value (``generator`` labelled) and the
    number of rows of action ``all`` left out for a value that is not finite."""
    what = "fig_generation_quality"
    _require_columns(table, GENERATION_COLUMNS, "generation")
    rows = table[table["action"].astype(str) == "all"]
    if rows.empty:
        present = sorted(table["action"].dropna().astype(str).unique())
        raise ValueError(f"{what}: no generation rows of action 'all' (present: {present})")
    rows = _with_generator(rows.assign(value=rows["value"].astype(float)))
    finite = rows[np.isfinite(rows["value"])]
    if finite.empty:
        raise ValueError(f"{what}: no generation rows of action 'all' with a finite value")
    _check_unique(finite, _QUALITY_ID, what)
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
    fig.legend(handles=handles, loc="outside lower center", ncols=3, fontsize=7, frameon=False)


def fig_generation_quality(table: pd.DataFrame) -> Figure:
    """The generators side by side on the quality metrics of the whole test set.

    The ``generation`` rows of action ``all``: one panel per metric (:data:`METRICS` order,
    those present), one row per generator (y, :func:`generator_order`). Per AE seed and
    generation seed a dot, the mean as a diamond with the interval of
    :func:`aepromp.plots.prediction._seed_interval` (95 % bootstrap CI, min-max below three
    values); the mean of real motion as a dashed vertical line. FID and jerk on a log x axis
    if all their values are positive. Titles say which direction is better.
    """
    rows, n_dropped = _quality_rows(table)
    real = rows[rows["model"] == "real"]
    generated = rows[rows["model"] != "real"]
    if generated.empty:
        raise ValueError("fig_generation_quality: only real-motion rows, no generator")
    labels = [generator_label(*g) for g in _generators(generated)]
    palette = _generator_palette(_generators(generated))
    metrics = _ordered(rows["metric"], METRICS)
    fig, axes = plt.subplots(1, len(metrics), figsize=(1.5 + 2.1 * len(metrics),
                                                       1.4 + 0.3 * len(labels)),
                             squeeze=False, sharey=True, layout="constrained")  # fmt: skip
    common = {"x": "value", "y": "generator", "hue": "generator", "order": labels,
              "hue_order": labels, "palette": palette, "legend": False}  # fmt: skip
    for ax, metric in zip(axes[0], metrics, strict=True):
        part = generated[generated["metric"] == metric]
        sns.stripplot(data=part, ax=ax, jitter=False, size=3, alpha=0.6, **common)
        sns.pointplot(data=part, ax=ax, estimator="mean", errorbar=_seed_interval,
                      linestyle="none", markers="D", markersize=4, err_kws={"linewidth": 1},
                      **common)  # fmt: skip
        reference = real.loc[real["metric"] == metric, "value"]
        if len(reference):
            ax.axvline(reference.mean(), color=GROUND_TRUTH_COLOR, ls="--", lw=1, zorder=0)
        # after drawing: seaborn averages in the axis' scale
        values = pd.concat([part["value"], reference])
        if metric in LOG_METRICS and (values > 0).all():
            _log_x(ax)
        better = METRIC_BETTER.get(metric)
        title = METRIC_NAMES.get(metric, metric)
        ax.set_title(f"{title}\n({better})" if better else title, fontsize=8)
        ax.set_xlabel("")
        ax.set_ylabel("")
        ax.tick_params(which="both", labelsize=7)
    counts = generated.groupby(["generator", "metric"]).size()
    _quality_legend(fig, _interval_text(counts), not real.empty)
    note = f"; {n_dropped} non-finite value(s) left out" if n_dropped else ""
    fig.suptitle(f"Quality of the generated motion (all actions{note})", fontsize=10)
    return fig


# ---------------------------------------------------------------- animation


def write_motion_gif(
    joints: np.ndarray,
    path: str | Path,
    *,
    fps: float = 30,
    title: str = "",
    dpi: int = 60,
    spacing: float = 0.8,
) -> None:
    """Write the front view (x right, y up) of one motion ``(T, 25, 3)``, or of ``n``
    motions ``(n, T, 25, 3)`` side by side (``spacing`` m apart), as an animated GIF.

    One GIF frame per motion frame at ``fps``, looping, with the frame number in the corner;
    equal-aspect axis limits fixed from the whole motion. The axes sit at a fixed place (no
    layout engine) and the bones, joints and frame number are updated in place, so a frame
    costs one render of a small figure. Pillow writes no timestamps: the same motion gives
    the same file. Parents of ``path`` are created.
    """
    given = np.asarray(joints, dtype=float)
    joints = given[None] if given.ndim == 3 else given
    if joints.ndim != 4 or joints.shape[2:] != (N_JOINTS, 3) or 0 in joints.shape[:2]:
        raise ValueError(
            f"write_motion_gif: joints must have shape (T, {N_JOINTS}, 3) or "
            f"(n, T, {N_JOINTS}, 3) with n, T >= 1, got {given.shape}"
        )
    if not np.isfinite(joints).all():
        raise ValueError("write_motion_gif: joints contain NaN or infinite coordinates")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    n = len(joints)
    shifted = joints[..., :2] + np.array([spacing, 0.0]) * np.arange(n)[:, None, None, None]
    front = np.concatenate(list(shifted), axis=1)  # (T, n * 25, 2)
    low, high = front.min(axis=(0, 1)), front.max(axis=(0, 1))
    margin = 0.05 * max(float((high - low).max()), 1e-3)
    fig = plt.figure(figsize=(2.4 + 1.6 * (n - 1), 3.0), dpi=dpi)
    ax = fig.add_axes((0.02, 0.02, 0.96, 0.86 if title else 0.96))
    ax.set_xlim(low[0] - margin, high[0] + margin)
    ax.set_ylim(low[1] - margin, high[1] + margin)
    ax.set_aspect("equal")
    ax.set_axis_off()
    if title:
        fig.text(0.5, 0.97, title, ha="center", va="top", fontsize=8)
    bones = ax.add_collection(LineCollection([], colors=[GROUND_TRUTH_COLOR], linewidths=1.4))
    points = ax.scatter(*front[0].T, s=3, color=GROUND_TRUTH_COLOR, zorder=3)
    counter = ax.text(0.02, 0.02, "", transform=ax.transAxes, fontsize=7, color="0.4")
    index = np.concatenate([np.asarray(BONES) + i * N_JOINTS for i in range(n)])

    def update(t: int) -> None:
        bones.set_segments(front[t][index])
        points.set_offsets(front[t])
        counter.set_text(f"frame {t}")

    try:
        animation = FuncAnimation(fig, update, frames=len(front), repeat=False)
        animation.save(path, writer=PillowWriter(fps=fps), dpi=dpi)
    finally:
        plt.close(fig)


def write_generation_gifs(
    examples: pd.DataFrame, action: str, seed: int, out_dir: str | Path, *, dpi: int = 60
) -> list[Path]:
    """One GIF (:func:`write_motion_gif`) per generator of ``examples`` (the
    ``generation_examples`` table) for ``action``: its first sample at AE seed ``seed`` (the
    joint-space ProMP and real motion have no AE seed), named by
    :func:`aepromp.generation.generator_file` in ``out_dir``."""
    from ..generation import generator_file

    _require_columns(examples, EXAMPLE_COLUMNS, "generation_examples")
    rows = examples[
        (examples["action"] == action)
        & ((examples["seed"] == seed) | examples["model"].isin(["joint", "real"]))
    ]
    if rows.empty:
        raise ValueError(f"no generated examples of {action} at AE seed {seed}")
    paths = []
    for model, space in generator_order(zip(rows["model"], rows["space"], strict=True)):
        motion = rows[(rows["model"] == model) & (rows["space"] == space)]
        first = motion[motion["sample"] == motion["sample"].min()].sort_values("frame")
        joints = first[COORD_COLUMNS].to_numpy(float).reshape(len(first), -1, 3)
        path = Path(out_dir) / f"{generator_file(model, space)}.gif"
        write_motion_gif(joints, path, title=f"{action}: {generator_label(model, space)}",
                         dpi=dpi)  # fmt: skip
        paths.append(path)
    return paths
