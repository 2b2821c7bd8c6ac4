"""The one drawing of a skeleton: a pose as bones and joints seen from the front (x right,
y up), strips of poses over time (thesis figures A.1, 4.14-4.17, 4.19-4.21) and animated
GIFs of whole motions.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection, PathCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle
from PIL import Image

from ..layout import generator_file
from ..names import generator_label, generator_order
from ..skeleton import BONES, N_JOINTS
from ..tables import COORD_COLUMNS, GENERATION_EXAMPLES
from .style import GROUND_TRUTH_COLOR, MIN_FONT_PT, OBSERVED_COLOR

#: Line width of the bones and size of the joint markers.
BONE_WIDTH, JOINT_SIZE = 1.4, 2.5
#: Horizontal distance (m) between the poses of a strip.
SPACING = 0.6
#: Width (in) of one pose of a strip and height (in) of one strip.
SLOT_WIDTH, STRIP_HEIGHT = 0.8, 1.6
#: Strips per column: more are wrapped into a second column.
MAX_ROWS = 6


def pose_frames(n_frames: int, observed: int, n_poses: int) -> list[int]:
    """``n_poses`` evenly spaced frames, plus the last observed and the first predicted one."""
    frames = set(np.linspace(0, n_frames - 1, n_poses).round().astype(int).tolist())
    if 0 < observed < n_frames:
        frames |= {observed - 1, observed}
    return sorted(frames)


def draw_pose(ax: Axes, pose: np.ndarray, color: object) -> tuple[LineCollection, PathCollection]:
    """One skeleton ``(25, 2)`` (or several side by side, ``(n * 25, 2)``) as bones and
    joints; returns the two artists, which an animation updates in place."""
    n = len(pose) // N_JOINTS
    index = np.concatenate([np.asarray(BONES) + i * N_JOINTS for i in range(n)])
    bones = ax.add_collection(LineCollection(pose[index], colors=[color], linewidths=BONE_WIDTH))
    joints = ax.scatter(*pose.T, s=JOINT_SIZE, color=color, zorder=3)
    return bones, joints


@dataclass(frozen=True)
class PoseStrip:
    """One strip: its ``title``, the motion ``joints`` ``(T, 25, 3)``, its ``color`` (None:
    darkening with time), the number of ``observed`` frames (drawn grey, 0: none) and the
    ``band`` ``(T, 25)``: the radius (m) of a 95 % band drawn around a joint (NaN: none)."""

    title: str
    joints: np.ndarray
    color: object | None = None
    observed: int = 0
    band: np.ndarray | None = None


def _pose_color(strip: PoseStrip, frame: int, slot: int, n_slots: int) -> object:
    if frame < strip.observed:
        return OBSERVED_COLOR
    if strip.color is None:
        return plt.get_cmap("viridis")(0.15 + 0.7 * slot / max(1, n_slots - 1))
    return strip.color


def draw_strip(ax: Axes, strip: PoseStrip, n_poses: int) -> None:
    """Front view of one strip: the poses of :func:`pose_frames` left to right with their
    frame number below, a dashed red line where the prediction starts."""
    joints = strip.joints
    frames = pose_frames(len(joints), strip.observed, n_poses)
    floor = np.nanmin(joints[:, :, 1]) - 0.15
    for slot, t in enumerate(frames):
        pose = joints[t, :, :2] + [slot * SPACING, 0.0]
        color = _pose_color(strip, t, slot, len(frames))
        draw_pose(ax, pose, color)
        if strip.band is not None:
            _draw_band(ax, pose, strip.band[t], color)
        ax.text(slot * SPACING, floor, f"t={t}", ha="center", fontsize=MIN_FONT_PT)
    if 0 < strip.observed < len(joints):
        ax.axvline((frames.index(strip.observed) - 0.5) * SPACING, color="C3", ls="--", lw=1)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_axis_off()
    ax.set_title(strip.title, fontsize=8, loc="left")


def _draw_band(ax: Axes, pose: np.ndarray, radius: np.ndarray, color: object) -> None:
    """A translucent disc of ``radius`` (m, front view) around every joint that has one."""
    for joint in np.flatnonzero(np.isfinite(radius)):
        ax.add_patch(Circle(pose[joint], radius[joint], color=color, alpha=0.2, lw=0))


def strips_figure(
    strips: Sequence[PoseStrip], n_poses: int, title: str, *, legend: bool = False
) -> Figure:
    """The ``strips`` one below the other, wrapped into two columns beyond :data:`MAX_ROWS`,
    under ``title``; with ``legend``, what the grey poses and the red line mean."""
    if not strips:
        raise ValueError("strips_figure: no strips to draw")
    n_slots = max(len(pose_frames(len(s.joints), s.observed, n_poses)) for s in strips)
    ncols = 1 if len(strips) <= MAX_ROWS else 2
    nrows = -(-len(strips) // ncols)
    fig, axes = plt.subplots(
        nrows, ncols, squeeze=False, layout="constrained",
        figsize=(SLOT_WIDTH * n_slots * ncols, STRIP_HEIGHT * nrows + 0.6),
    )  # fmt: skip
    for ax, strip in zip(axes.T.flat, strips, strict=False):
        draw_strip(ax, strip, n_poses)
    for ax in axes.T.flat[len(strips) :]:
        ax.set_axis_off()
    fig.suptitle(title, fontsize=9)
    if legend:
        handles = [
            Line2D([], [], color=OBSERVED_COLOR, lw=BONE_WIDTH, label="observed frames"),
            Line2D([], [], color="C3", ls="--", lw=1, label="prediction starts"),
        ]
        fig.legend(handles=handles, loc="outside lower center", ncols=2, frameon=False)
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
    """Write the front view of one motion ``(T, 25, 3)``, or of ``n`` motions
    ``(n, T, 25, 3)`` side by side (``spacing`` m apart), as an animated GIF.

    One GIF frame per motion frame at ``fps``, looping, with the frame number in the corner;
    equal-aspect axis limits fixed from the whole motion. The axes sit at a fixed place (no
    layout engine); the still part is rendered once and every frame redraws only the pose
    (:func:`draw_pose`) and the frame number on a copy of it (blitting: half the time of a
    full render per frame), in the colours of the first frame (:func:`_paletted`). Pillow
    writes no timestamps: the same motion gives the same file. Parents of ``path`` are
    created.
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
    bones, points = draw_pose(ax, front[0], GROUND_TRUTH_COLOR)
    counter = ax.text(0.02, 0.02, "", transform=ax.transAxes, fontsize=MIN_FONT_PT, color="0.4")
    index = np.concatenate([np.asarray(BONES) + i * N_JOINTS for i in range(n)])
    moving = (bones, points, counter)
    try:
        # blitting: the still part (title, empty axes) is rendered once, every frame only
        # redraws the pose and the frame number on a copy of it
        for artist in moving:
            artist.set_animated(True)
        fig.canvas.draw()
        still = fig.canvas.copy_from_bbox(fig.bbox)
        frames = []
        for t in range(len(front)):
            bones.set_segments(front[t][index])
            points.set_offsets(front[t])
            counter.set_text(f"frame {t}")
            fig.canvas.restore_region(still)
            for artist in moving:
                ax.draw_artist(artist)
            rgba = np.asarray(fig.canvas.buffer_rgba())
            frames.append(_paletted(Image.fromarray(rgba[..., :3].copy(), "RGB"), frames))
        frames[0].save(path, save_all=True, append_images=frames[1:],
                       duration=int(1000 / fps), loop=0)  # fmt: skip
    finally:
        plt.close(fig)


def _paletted(frame: Image.Image, before: list[Image.Image]) -> Image.Image:
    """``frame`` in the 256 colours of the first frame of its GIF (``before[0]``; the first
    gets them by median cut): the poses are drawn in the same few colours on every frame,
    and one palette spares Pillow an adaptive quantisation per frame (half a GIF's time)."""
    if not before:
        return frame.quantize(colors=256, method=Image.Quantize.MEDIANCUT)
    return frame.quantize(palette=before[0], dither=Image.Dither.NONE)


def write_generation_gifs(
    rows: pd.DataFrame, action: str, out_dir: str | Path, *, dpi: int = 60
) -> list[Path]:
    """One GIF (:func:`write_motion_gif`) per generator of ``rows`` (the
    ``generation_examples`` rows of ``action`` and one AE seed,
    :func:`aepromp.figures.select.example_rows`): its first sample, named by
    :func:`aepromp.layout.generator_file` in ``out_dir``."""
    GENERATION_EXAMPLES.require(rows)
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
