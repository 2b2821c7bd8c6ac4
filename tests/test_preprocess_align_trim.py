"""Alignment, idle trimming and fixed length (:mod:`aepromp.preprocess.align_trim`, thesis
section 4.2) on the stick figures of tests/stick_figures.py."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from aepromp.frames import empty_frames_table, frames_table
from aepromp.ntu import Body
from aepromp.preprocess import (
    AlignTrimConfig,
    align,
    align_trim_samples,
    alignment_problem,
    alignment_transform,
    fill_frame_gaps,
    filter_samples,
    fix_length,
    idle_onset,
    yaw_degrees,
)
from aepromp.skeleton import BONES, JOINT, N_JOINTS
from aepromp.tables import COORD_COLUMNS
from stick_figures import (
    MISSING,
    ONSET,
    THROW_RULES,
    body,
    degenerate,
    random_rotation,
    sample_table,
    static_person,
    to_camera,
    wave,
)

# ---------------------------------------------------------------- alignment


def test_alignment_recovers_the_canonical_pose_from_any_rigid_placement() -> None:
    rng = np.random.default_rng(1)
    motion = wave()
    for _ in range(5):
        placed = motion @ random_rotation(rng).T + rng.normal(size=3)
        np.testing.assert_allclose(align(placed), motion, atol=1e-9)


def test_alignment_axes_origin_and_rotation() -> None:
    rng = np.random.default_rng(2)
    placed = to_camera(wave(), yaw=35.0) + rng.normal(scale=0.002, size=(60, N_JOINTS, 3))
    rotation, origin = alignment_transform(placed)
    np.testing.assert_allclose(rotation @ rotation.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(rotation) == pytest.approx(1.0)
    aligned = align(placed)
    ref = aligned[:5].mean(axis=0)
    np.testing.assert_allclose(ref[JOINT["spine_base"]], 0.0, atol=1e-12)
    spine = ref[JOINT["spine_shoulder"]] - ref[JOINT["spine_base"]]
    np.testing.assert_allclose(spine / np.linalg.norm(spine), [0, 1, 0], atol=1e-12)
    lateral = ref[JOINT["hip_left"]] - ref[JOINT["hip_right"]]
    lateral += ref[JOINT["shoulder_left"]] - ref[JOINT["shoulder_right"]]
    assert lateral[0] > 0
    np.testing.assert_allclose(lateral[2], 0.0, atol=1e-12)
    for parent, child in BONES:
        np.testing.assert_allclose(
            np.linalg.norm(aligned[:, child] - aligned[:, parent], axis=1),
            np.linalg.norm(placed[:, child] - placed[:, parent], axis=1),
            rtol=1e-12,
        )


def test_yaw_is_the_rotation_about_the_vertical_that_was_undone() -> None:
    for yaw in (-45.0, 0.0, 45.0):
        rotation, _ = alignment_transform(to_camera(wave(), yaw=yaw))
        assert yaw_degrees(rotation) == pytest.approx((-(180.0 + yaw)) % 360.0)


@pytest.mark.parametrize("shape", [(10, 24, 3), (10, 25), (0, 25, 3)])
def test_wrong_shapes_raise(shape: tuple[int, ...]) -> None:
    with pytest.raises(ValueError, match=r"joints must have shape \(frames, 25, 3\)"):
        align(np.zeros(shape))


@pytest.mark.parametrize(
    ("kind", "message"),
    [
        ("zeros", "spine_base and spine_shoulder are 0 m apart"),
        ("shoulders_and_hips", "hip/shoulder axis across the spine is 0 m"),
        ("spine", "spine_base and spine_shoulder are 0 m apart"),
        ("nan", "non-finite coordinates in 1 frames"),
    ],
)
def test_degenerate_skeletons_cannot_be_aligned_and_say_why(kind: str, message: str) -> None:
    joints = degenerate(kind)
    assert message in alignment_problem(joints)
    if kind != "nan":  # a NaN after the reference frames only spoils the whole trajectory
        with pytest.raises(ValueError, match="cannot align"):
            alignment_transform(joints)
    assert alignment_problem(to_camera(wave())) == ""


# ---------------------------------------------------------------- trimming and length


@pytest.mark.parametrize("onset", [0, 7, 20, 41])
def test_idle_trim_finds_the_motion_onset(onset: int) -> None:
    rng = np.random.default_rng(onset)
    joints = to_camera(wave(n_frames=80, onset=onset))
    joints += rng.normal(scale=3e-4, size=joints.shape)
    found = idle_onset(joints, AlignTrimConfig())
    assert found is not None and abs(found - onset) <= 2


def test_idle_onset_is_none_when_the_speed_never_crosses() -> None:
    assert idle_onset(static_person(), AlignTrimConfig()) is None


def test_fix_length_cuts_or_repeats_the_last_frame() -> None:
    joints = wave(n_frames=70)
    cut, n_padded = fix_length(joints, 50)
    assert cut.shape == (50, N_JOINTS, 3) and n_padded == 0
    np.testing.assert_array_equal(cut, joints[:50])
    padded, n_padded = fix_length(joints[:30], 50)
    assert padded.shape == (50, N_JOINTS, 3) and n_padded == 20
    np.testing.assert_array_equal(padded[:30], joints[:30])
    np.testing.assert_array_equal(padded[30:], np.repeat(joints[29:30], 20, axis=0))


# ---------------------------------------------------------------- round trip


def test_filter_then_align_trim_round_trip() -> None:
    samples, frames, _, exclusions = sample_table()
    _, kept_frames, _ = filter_samples(
        samples.sample(frac=1.0, random_state=0),
        frames.sample(frac=1.0, random_state=0),
        missing=MISSING,
        exclusions=exclusions,
        cfg=THROW_RULES,
    )
    cfg = AlignTrimConfig()
    trajectories, trims = align_trim_samples(kept_frames, cfg)
    assert list(trajectories.columns) == ["sample_id", "frame", *COORD_COLUMNS]
    assert trajectories["frame"].dtype == np.int32
    assert (trajectories[COORD_COLUMNS].dtypes == np.float32).all()
    assert trajectories.groupby("sample_id").size().to_dict() == {
        "S001C001P001R001A007": 50,
        "S001C001P002R001A023": 50,
    }
    assert (
        trajectories.groupby("sample_id")["frame"]
        .apply(list)
        .map(lambda f: f == list(range(50)))
        .all()
    )
    assert list(trims.columns) == [
        "sample_id",
        "status",
        "detail",
        "n_frames_in",
        "n_interpolated_frames",
        "trim_frame",
        "n_frames_after_trim",
        "n_padded",
        "speed_crossed",
        "yaw_deg",
    ]
    assert (trims["status"] == "aligned").all() and (trims["detail"] == "").all()
    assert trims["speed_crossed"].dtype == "boolean" and trims["speed_crossed"].all()
    wave_trim = trims.set_index("sample_id").loc["S001C001P002R001A023"]
    assert abs(wave_trim["trim_frame"] - ONSET) <= 2
    assert wave_trim["n_frames_in"] == 60
    assert wave_trim["n_frames_after_trim"] == 60 - wave_trim["trim_frame"]
    assert wave_trim["n_padded"] == 50 - wave_trim["n_frames_after_trim"]
    assert wave_trim["yaw_deg"] == pytest.approx(160.0)
    values = trajectories.loc[trajectories["sample_id"] == "S001C001P002R001A023", COORD_COLUMNS]
    expected, _ = fix_length(wave()[int(wave_trim["trim_frame"]) :], 50)
    np.testing.assert_allclose(values.to_numpy().reshape(50, N_JOINTS, 3), expected, atol=1e-5)


def test_align_trim_records_no_crossing_and_frame_gaps() -> None:
    joints = static_person(40)
    still = Body(5, np.r_[np.arange(20), np.arange(25, 45)], joints, np.full((40, 25), 2))
    table = frames_table("S002C001P001R001A001", [still])
    trajectories, trims = align_trim_samples(table, AlignTrimConfig(seq_len=30))
    row = trims.iloc[0]
    assert not row["speed_crossed"] and row["trim_frame"] == 0
    assert row["n_interpolated_frames"] == 5 and row["n_frames_in"] == 45
    assert row["n_padded"] == 0
    assert len(trajectories) == 30


def test_frame_gaps_are_interpolated_linearly() -> None:
    frames = np.array([3, 4, 7, 8])
    joints = np.zeros((4, N_JOINTS, 3))
    joints[:, 11, 1] = [0.0, 0.1, 0.4, 0.5]  # right hand rising 0.1 m per frame
    filled = fill_frame_gaps(frames, joints)
    assert filled.shape == (6, N_JOINTS, 3)
    np.testing.assert_allclose(filled[:, 11, 1], [0.0, 0.1, 0.2, 0.3, 0.4, 0.5])
    np.testing.assert_array_equal(filled[[0, 1, 4, 5]], joints)
    np.testing.assert_array_equal(fill_frame_gaps(np.arange(4), joints), joints)
    with pytest.raises(ValueError, match="strictly increasing"):
        fill_frame_gaps(np.array([3, 3, 4, 5]), joints)


def test_align_trim_records_degenerate_samples_and_goes_on() -> None:
    kinds = ["zeros", "shoulders_and_hips", "spine", "nan"]
    bodies = {
        f"S003C001P00{k}R001A023": [body(k, degenerate(kind))] for k, kind in enumerate(kinds)
    }
    bodies["S003C001P009R001A023"] = [body(9, to_camera(wave()))]
    table = pd.concat([frames_table(sid, b) for sid, b in bodies.items()], ignore_index=True)
    trajectories, trims = align_trim_samples(table, AlignTrimConfig())
    assert trajectories["sample_id"].unique().tolist() == ["S003C001P009R001A023"]
    by_id = trims.set_index("sample_id")
    assert len(by_id) == 5 and by_id.loc["S003C001P009R001A023", "status"] == "aligned"
    bad = by_id.drop(index="S003C001P009R001A023")
    assert (bad["status"] == "degenerate_skeleton").all()
    assert bad["detail"].str.startswith("cannot align: ").all()
    assert bad["trim_frame"].isna().all() and (bad["n_frames_in"] == 60).all()


def test_align_trim_of_no_samples_gives_typed_empty_tables() -> None:
    trajectories, trims = align_trim_samples(empty_frames_table(), AlignTrimConfig())
    assert len(trajectories) == 0 and len(trims) == 0
    assert list(trajectories.columns) == ["sample_id", "frame", *COORD_COLUMNS]
    assert trajectories["frame"].dtype == np.int32


def test_several_bodies_per_sample_are_rejected() -> None:
    table = frames_table("S1", [body(1, to_camera(wave())), body(2, to_camera(wave()))])
    with pytest.raises(ValueError, match="several bodies"):
        align_trim_samples(table, AlignTrimConfig())
