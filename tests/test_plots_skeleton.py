"""Tests of the skeleton drawing: pose strips (thesis figures A.1, 4.14-4.17, 4.19-4.21) and
the motion GIFs."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.collections import LineCollection
from matplotlib.colors import to_rgba
from PIL import Image

from aepromp.plots import legibility, legibility_problems
from aepromp.plots import skeleton as sk
from aepromp.plots.style import OBSERVED_COLOR
from aepromp.skeleton import BONES
from generation_tables import examples_table, motion

pytestmark = pytest.mark.usefixtures("close_figures")


def _poses(ax) -> list[LineCollection]:
    return [c for c in ax.collections if isinstance(c, LineCollection)]


# ---------------------------------------------------------------- strips


def test_pose_frames_include_the_last_observed_and_the_first_predicted_frame() -> None:
    assert sk.pose_frames(50, 0, 5) == [0, 12, 24, 37, 49]
    assert sk.pose_frames(50, 4, 8) == [0, 3, 4, 7, 14, 21, 28, 35, 42, 49]
    assert sk.pose_frames(50, 14, 8) == [0, 7, 13, 14, 21, 28, 35, 42, 49]  # 14 once
    assert sk.pose_frames(50, 50, 5) == [0, 12, 24, 37, 49]  # all observed: no start


def test_strip_draws_the_observed_poses_grey_and_marks_the_prediction_start() -> None:
    strip = sk.PoseStrip("ProMP, Linear AE", motion(), color="C1", observed=4)
    fig = sk.strips_figure([strip], 8, "A007 throw")
    (ax,) = fig.axes
    frames = sk.pose_frames(50, 4, 8)
    poses = _poses(ax)
    assert len(poses) == len(frames)
    assert all(len(c.get_segments()) == len(BONES) for c in poses)
    grey = [tuple(c.get_colors()[0]) == to_rgba(OBSERVED_COLOR) for c in poses]
    assert grey == [t < 4 for t in frames]
    assert {tuple(c.get_colors()[0]) for c in poses[2:]} == {to_rgba("C1")}
    (start,) = [line for line in ax.lines if line.get_linestyle() == "--"]
    assert start.get_xdata()[0] == pytest.approx(1.5 * sk.SPACING)  # between t=3 and t=4
    # the first pose is the frame-0 skeleton from the front (x, y)
    pose = strip.joints[0, :, :2]
    np.testing.assert_allclose(poses[0].get_segments(), [pose[[a, b]] for a, b in BONES])
    assert ax.get_title(loc="left") == "ProMP, Linear AE"
    assert fig.get_suptitle() == "A007 throw"
    assert [t.get_text() for t in ax.texts] == [f"t={t}" for t in frames]


def test_strip_without_observed_frames_has_no_start_line() -> None:
    fig = sk.strips_figure([sk.PoseStrip("real motion", motion(), color="0.1")], 5, "")
    (ax,) = fig.axes
    assert len(_poses(ax)) == 5 and not ax.lines
    assert OBSERVED_COLOR not in {tuple(c.get_colors()[0]) for c in _poses(ax)}


@pytest.mark.parametrize(("n_strips", "n_columns"), [(1, 1), (6, 1), (7, 2), (12, 2)])
def test_strips_wrap_into_two_columns_beyond_six(n_strips: int, n_columns: int) -> None:
    strips = [sk.PoseStrip(f"strip {i}", motion(seed=i), color="C0") for i in range(n_strips)]
    fig = sk.strips_figure(strips, 5, "strips")
    fig.canvas.draw()
    drawn = [ax for ax in fig.axes if ax.get_title(loc="left")]
    assert len(drawn) == n_strips
    lefts = sorted({round(ax.get_position().x0, 2) for ax in drawn})
    assert len(lefts) == n_columns
    # filled column by column, top down: the first half (at most six) in the left column
    drawn.sort(key=lambda ax: (round(ax.get_position().x0, 2), -ax.get_position().y0))
    assert [ax.get_title(loc="left") for ax in drawn] == [s.title for s in strips]
    left = drawn[: -(-n_strips // n_columns)]
    assert all(round(ax.get_position().x0, 2) == lefts[0] for ax in left)
    assert legibility_problems(legibility(fig)) == []


def test_strips_figure_needs_a_strip() -> None:
    with pytest.raises(ValueError, match="no strips"):
        sk.strips_figure([], 5, "")


# ---------------------------------------------------------------- GIF


def test_write_motion_gif(tmp_path) -> None:
    path = tmp_path / "gifs" / "motion.gif"
    joints = motion(n_frames=12)
    sk.write_motion_gif(joints, path, fps=20, title="A007 throw")
    with Image.open(path) as image:
        assert image.n_frames == len(joints)
        assert image.info["duration"] == 50
        assert image.size == (144, 180)  # 2.4 x 3 in at 60 dpi
    again = tmp_path / "again.gif"
    sk.write_motion_gif(joints, again, fps=20, title="A007 throw")
    assert again.read_bytes() == path.read_bytes()  # deterministic
    assert not plt.get_fignums()  # the figure is closed


def test_write_motion_gif_of_motions_side_by_side(tmp_path) -> None:
    joints = np.stack([motion(n_frames=6), motion(n_frames=6, seed=1)])
    sk.write_motion_gif(joints, tmp_path / "two.gif")
    with Image.open(tmp_path / "two.gif") as image:
        assert image.n_frames == 6
        assert image.size == (240, 180)  # 2.4 + 1.6 in wide at 60 dpi


def test_write_motion_gif_of_a_still_motion(tmp_path) -> None:
    """Identical poses still give one GIF frame each (the frame number differs)."""
    joints = np.repeat(motion(n_frames=1), 5, axis=0)
    sk.write_motion_gif(joints, tmp_path / "still.gif")
    with Image.open(tmp_path / "still.gif") as image:
        assert image.n_frames == 5


@pytest.mark.parametrize(
    ("joints", "message"),
    [
        (np.zeros((10, 24, 3)), r"shape \(T, 25, 3\).*got \(10, 24, 3\)"),
        (np.zeros((10, 75)), r"got \(10, 75\)"),
        (np.zeros((0, 25, 3)), "T >= 1"),
        (np.full((3, 25, 3), np.nan), "NaN or infinite"),
    ],
)
def test_write_motion_gif_rejects_bad_joints(tmp_path, joints, message) -> None:
    with pytest.raises(ValueError, match=message):
        sk.write_motion_gif(joints, tmp_path / "bad.gif")
    assert not (tmp_path / "bad.gif").exists()


def test_write_generation_gifs(tmp_path) -> None:
    """One GIF per generator of the rows, of its first sample, named by the generator."""
    rows = examples_table(actions=("A007",))
    rows = rows[(rows["seed"] == 0) & (rows["frame"] < 4)]
    rows = rows[(rows["sample"] == 1) | (rows["model"] != "joint")]  # joint: sample 1 only
    paths = sk.write_generation_gifs(rows, "A007", tmp_path / "gifs")
    names = ["joint_promp", "promp_linear", "promp_lstm_vae", "lstm3lr_linear",
             "lstm3lr_lstm_vae", "real"]  # fmt: skip
    assert paths == [tmp_path / "gifs" / f"{name}.gif" for name in names]
    for path in paths:
        with Image.open(path) as image:
            assert image.n_frames == 4
    with pytest.raises(ValueError, match="lacks column.*'sample'"):
        sk.write_generation_gifs(rows.drop(columns="sample"), "A007", tmp_path)
