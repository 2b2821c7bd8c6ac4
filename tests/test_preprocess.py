"""Tests of aepromp.preprocess on stick figures built here (thesis sections 4.1-4.2)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from aepromp.ntu import Body
from aepromp.preprocess import (
    STATUSES,
    ActionRule,
    AlignTrimConfig,
    FilterConfig,
    align,
    align_trim_samples,
    alignment_problem,
    alignment_transform,
    fill_frame_gaps,
    filter_samples,
    fix_length,
    idle_onset,
    rule_failures,
    sample_status,
    select_main_body,
    summarise_filter,
    wrist_metrics,
    yaw_degrees,
)
from aepromp.skeleton import BONES, JOINT, JOINT_NAMES, N_JOINTS, TRACKED
from aepromp.tables import COORD_COLUMNS, empty_frames_table, frames_table

# A standing figure in the aligned frame: x to the performer's left, y up, z forward;
# the spine is vertical and hips/shoulders lie along x, so aligning gives it back.
POSE = {
    "spine_base": (0.0, 0.0, 0.0),
    "spine_mid": (0.0, 0.25, 0.0),
    "spine_shoulder": (0.0, 0.5, 0.0),
    "neck": (0.0, 0.58, 0.0),
    "head": (0.0, 0.75, 0.0),
    "shoulder_left": (0.18, 0.48, 0.0),
    "elbow_left": (0.2, 0.2, 0.0),
    "wrist_left": (0.21, -0.05, 0.0),
    "hand_left": (0.21, -0.12, 0.0),
    "hand_tip_left": (0.21, -0.2, 0.0),
    "thumb_left": (0.21, -0.1, 0.04),
    "hip_left": (0.1, -0.05, 0.0),
    "knee_left": (0.1, -0.5, 0.02),
    "ankle_left": (0.1, -0.92, 0.0),
    "foot_left": (0.1, -0.97, 0.1),
}
POSE.update({name.replace("left", "right"): (-x, y, z) for name, (x, y, z) in list(POSE.items())})
STANDING = np.array([POSE[name] for name in JOINT_NAMES])
RIGHT_ARM = [JOINT[f"{part}_right"] for part in ("elbow", "wrist", "hand", "hand_tip", "thumb")]


def counterpart(name: str) -> str:
    """The joint on the performer's other side (spine joints are their own)."""
    if name.endswith("_left"):
        return name.removesuffix("_left") + "_right"
    return name.removesuffix("_right") + "_left" if name.endswith("_right") else name


MIRROR = [JOINT[counterpart(name)] for name in JOINT_NAMES]
ONSET = 20
#: The thesis' throw rule, as config/config.yaml sets it.
THROW_RULES = FilterConfig(action_rules={"A007": {"hand": "right", "overhead": True}})


def rot_y(degrees: float) -> np.ndarray:
    a = np.radians(degrees)
    return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def arm_motion(n_frames: int, knots: list[tuple[int, float]]) -> np.ndarray:
    """The standing figure raising its right arm about the shoulder (forward, then up).

    ``knots`` are (frame, angle in degrees) of the arm angle, 0 hanging down, 180 up;
    idle before the first knot.
    """
    t = np.arange(n_frames)
    angles = np.radians(np.interp(t, *zip(*knots, strict=True)))
    joints = np.repeat(STANDING[None], n_frames, axis=0)
    shoulder = STANDING[JOINT["shoulder_right"]]
    arm = STANDING[RIGHT_ARM] - shoulder
    cos, sin = np.cos(angles)[:, None], np.sin(angles)[:, None]
    y = arm[None, :, 1] * cos + arm[None, :, 2] * sin
    z = arm[None, :, 1] * -sin + arm[None, :, 2] * cos
    joints[:, RIGHT_ARM] = shoulder + np.stack([np.broadcast_to(arm[:, 0], y.shape), y, z], -1)
    return joints


def right_throw(n_frames: int = 70, onset: int = ONSET) -> np.ndarray:
    """Wind up overhead and behind (200 deg), then throw forward down (60 deg)."""
    return arm_motion(n_frames, [(onset, 0), (onset + 15, 200), (onset + 21, 60)])


def wave(n_frames: int = 60, onset: int = ONSET) -> np.ndarray:
    return arm_motion(n_frames, [(onset, 0), (onset + 15, 150), (onset + 25, 110)])


def mirrored(joints: np.ndarray) -> np.ndarray:
    """The performer's left-right mirror image (a right-handed motion becomes left-handed)."""
    return joints[:, MIRROR] * np.array([-1.0, 1.0, 1.0])


def to_camera(joints: np.ndarray, yaw: float = 20.0, shift=(0.3, 0.1, 3.0)) -> np.ndarray:
    """Place an aligned-frame figure in front of a Kinect (performer facing it, turned)."""
    return joints @ rot_y(180.0 + yaw).T + np.array(shift)


def body(body_id: int, joints: np.ndarray, tracking: np.ndarray | None = None) -> Body:
    n = len(joints)
    if tracking is None:
        tracking = np.full((n, N_JOINTS), TRACKED, dtype=np.int8)
    return Body(body_id, np.arange(n, dtype=np.int64), joints, tracking)


def furniture(n_frames: int = 60, seed: int = 0) -> np.ndarray:
    """A wide, low, static object (a table) with millimetre jitter, in camera space."""
    rng = np.random.default_rng(seed)
    shape = rng.uniform([-0.8, -0.2, -0.15], [0.8, 0.2, 0.15], size=(N_JOINTS, 3))
    jitter = rng.normal(scale=1e-5, size=(n_frames, N_JOINTS, 3))
    return shape + np.array([1.0, -0.3, 3.5]) + jitter


def static_person(n_frames: int = 60) -> np.ndarray:
    return to_camera(np.repeat(STANDING[None], n_frames, axis=0), yaw=-30, shift=(-1, 0, 4))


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


def degenerate(kind: str, n_frames: int = 60) -> np.ndarray:
    """A waving figure spoilt in one of the ways a Kinect file can be."""
    joints = to_camera(wave(n_frames))
    if kind == "zeros":
        joints[:] = 0.0
    elif kind == "shoulders_and_hips":  # hips and shoulders collapsed onto the spine
        for part in ("shoulder", "hip"):
            for side in ("left", "right"):
                joints[:, JOINT[f"{part}_{side}"]] = joints[:, JOINT["spine_mid"]]
    elif kind == "spine":  # spine_shoulder on spine_base
        joints[:, JOINT["spine_shoulder"]] = joints[:, JOINT["spine_base"]]
    elif kind == "nan":
        joints[30, 4, 1] = np.nan
    return joints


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


# ---------------------------------------------------------------- body selection


def test_selection_drops_furniture_static_and_short_bodies_and_keeps_the_mover() -> None:
    bodies = [
        body(1, furniture()),
        body(2, static_person()),
        body(3, to_camera(wave())[:10]),
        body(4, to_camera(wave())),
    ]
    main, dropped = select_main_body(bodies, FilterConfig())
    assert main is not None and main.body_id == 4
    assert dropped == [(1, "too_flat"), (2, "too_static"), (3, "too_short_body")]


def test_selection_prefers_the_body_that_moves_most() -> None:
    small = arm_motion(60, [(20, 0), (40, 45)])
    main, dropped = select_main_body(
        [body(1, to_camera(small)), body(2, to_camera(wave()))], FilterConfig()
    )
    assert main is not None and main.body_id == 2 and dropped == []
    assert select_main_body([body(1, furniture())], FilterConfig()) == (None, [(1, "too_flat")])


def test_wrist_metrics_tell_right_from_left_handed() -> None:
    right = wrist_metrics(to_camera(right_throw()))
    left = wrist_metrics(to_camera(mirrored(right_throw())))
    assert right.right_peak > 0 > left.right_peak
    assert right.left_peak == pytest.approx(left.right_peak, abs=1e-9)
    assert right.path_ratio("right") > 5 and left.path_ratio("right") < 0.2
    assert left.path_ratio("left") > 5 and right.path_ratio("left") < 0.2


def test_action_rules_check_the_configured_hand_and_height() -> None:
    throw, mirror = (wrist_metrics(to_camera(j)) for j in (right_throw(), mirrored(right_throw())))
    cfg = FilterConfig()
    right_overhead, left_overhead = ActionRule("right", True), ActionRule("left", True)
    assert rule_failures(throw, right_overhead, cfg) == []
    assert rule_failures(mirror, left_overhead, cfg) == []
    failures = rule_failures(mirror, right_overhead, cfg)
    assert [f.split(" ")[0] for f in failures] == ["right", "right-left", "right/left"]
    assert rule_failures(mirror, ActionRule("any", True), cfg) == []
    low = wrist_metrics(to_camera(arm_motion(60, [(20, 0), (40, 45)])))
    assert rule_failures(low, ActionRule("any", True), cfg)[0].startswith("right wrist peak")
    assert rule_failures(low, ActionRule("right", False), cfg) == []
    assert rule_failures(low, ActionRule(), cfg) == []
    assert ActionRule("right", True).describe() == "right-handed overhead"
    with pytest.raises(ValueError, match="hand must be one of right, left, any"):
        ActionRule("both")


def test_only_the_configured_actions_are_checked() -> None:
    left_throw = [body(1, to_camera(mirrored(right_throw())))]
    for action, cfg, expected in [
        ("A007", THROW_RULES, "action_misfit"),
        ("A007", FilterConfig(), "kept"),  # no rule configured: neutral
        ("A058", THROW_RULES, "kept"),
        ("A058", FilterConfig(action_rules={"A058": ActionRule("left")}), "kept"),
        ("A058", FilterConfig(action_rules={"A058": {"hand": "right"}}), "action_misfit"),
    ]:
        decision = sample_status(
            f"S001C001P001R001{action}", action, "parsed", left_throw,
            missing=set(), exclusions={}, cfg=cfg,
        )  # fmt: skip
        assert decision.status == expected, (action, cfg)
    assert "not a right-handed A058" in decision.detail


# ---------------------------------------------------------------- sample status


def sample_table() -> tuple[pd.DataFrame, pd.DataFrame, dict[str, str], dict[str, str]]:
    """Samples/frames tables with one constructed case per status; expected statuses."""
    cases: dict[str, tuple[str, str, list[Body], str]] = {
        "S001C001P001R001A007": (
            "parsed",
            "kept",
            [body(11, furniture()), body(12, to_camera(right_throw()))],
            "",
        ),
        "S001C001P001R002A007": (
            "parsed",
            "action_misfit",
            [body(21, to_camera(mirrored(right_throw())))],
            "",
        ),
        "S001C001P002R001A023": (
            "parsed",
            "kept",
            [body(31, static_person()), body(32, to_camera(wave()))],
            "",
        ),
        "S001C001P003R001A001": ("parsed", "missing_skeleton", [body(41, to_camera(wave()))], ""),
        "S001C001P004R001A001": ("SkeletonFormatError: line 2: bad count", "parse_error", [], ""),
        "S001C001P005R001A001": ("parsed", "no_body", [], ""),
        "S001C001P006R001A001": ("parsed", "no_body", [body(61, furniture())], ""),
        "S001C001P007R001A038": (
            "parsed",
            "too_short",
            [body(71, to_camera(wave(20, onset=5)))],
            "",
        ),
        "S001C001P009R001A038": (
            "parsed",
            "excluded",
            [body(91, to_camera(wave()))],
            "performer leaves the view",
        ),
        "S001C001P010R001A038": (
            "parsed",
            "degenerate_skeleton",
            [body(101, degenerate("shoulders_and_hips"))],
            "",
        ),
    }
    rng = np.random.default_rng(3)
    tracking = np.where(rng.random((60, N_JOINTS)) < 0.3, 0, TRACKED).astype(np.int8)
    untracked = body(81, to_camera(wave()), tracking)
    cases["S001C001P008R001A032"] = ("parsed", "untracked_joints", [untracked], "")
    samples = pd.DataFrame(
        {
            "sample_id": list(cases),
            "action": [sid[-4:] for sid in cases],
            "status": [case[0] for case in cases.values()],
            "path": [f"raw/{sid}.skeleton" for sid in cases],
        }
    )
    parts = [frames_table(sid, case[2]) for sid, case in cases.items() if case[2]]
    frames = pd.concat([empty_frames_table(), *parts], ignore_index=True)
    expected = {sid: case[1] for sid, case in cases.items()}
    exclusions = {sid: case[3] for sid, case in cases.items() if case[3]}
    return samples, frames, expected, exclusions


MISSING = {"S001C001P003R001A001", "S017C003P020R002A060"}


def test_every_status_is_produced_once_per_input_row() -> None:
    samples, frames, expected, exclusions = sample_table()
    report, kept_frames, dropped = filter_samples(
        samples, frames, missing=MISSING, exclusions=exclusions, cfg=THROW_RULES
    )
    assert len(report) == len(samples)
    assert report["sample_id"].tolist() == samples["sample_id"].tolist()
    assert dict(zip(report["sample_id"], report["status"], strict=True)) == expected
    assert set(expected.values()) == set(STATUSES)
    assert report["path"].tolist() == samples["path"].tolist()
    details = dict(zip(report["sample_id"], report["detail"], strict=True))
    assert details["S001C001P004R001A001"] == "SkeletonFormatError: line 2: bad count"
    assert details["S001C001P009R001A038"] == "performer leaves the view"
    assert details["S001C001P008R001A032"].startswith("untracked fraction 0.")
    assert details["S001C001P001R002A007"].startswith("not a right-handed overhead A007: right")
    assert "hip/shoulder axis" in details["S001C001P010R001A038"]
    assert report["main_body_id"].dtype == "Int64" and report["n_frames_main"].dtype == "Int64"
    by_id = report.set_index("sample_id")
    assert by_id.loc["S001C001P001R001A007", "main_body_id"] == 12
    assert by_id.loc["S001C001P007R001A038", "n_frames_main"] == 20
    assert pd.isna(by_id.loc["S001C001P005R001A001", "main_body_id"])
    assert dropped.to_dict("records") == [
        {"sample_id": "S001C001P001R001A007", "body_id": 11, "reason": "too_flat"},
        {"sample_id": "S001C001P002R001A023", "body_id": 31, "reason": "too_static"},
        {"sample_id": "S001C001P006R001A001", "body_id": 61, "reason": "too_flat"},
    ]
    assert dropped["body_id"].dtype == np.int64
    assert list(kept_frames.columns) == list(frames.columns)
    assert (kept_frames.dtypes == frames.dtypes).all()
    kept_bodies = kept_frames.groupby("sample_id")["body_id"].unique().map(list).to_dict()
    assert kept_bodies == {"S001C001P001R001A007": [12], "S001C001P002R001A023": [32]}


def test_sample_status_order_missing_before_parse_error() -> None:
    decision = sample_status(
        "S001C001P001R001A001",
        "A001",
        "OSError: empty file",
        [],
        missing={"S001C001P001R001A001"},
        exclusions={},
        cfg=FilterConfig(),
    )
    assert (decision.status, decision.main_body, decision.dropped_bodies) == (
        "missing_skeleton",
        None,
        (),
    )


def test_summary_counts_per_action_and_status() -> None:
    samples, frames, _, exclusions = sample_table()
    report, _, _ = filter_samples(
        samples, frames, missing=MISSING, exclusions=exclusions, cfg=THROW_RULES
    )
    summary = summarise_filter(report)
    assert list(summary.columns) == ["action", "action_name", "status", "count"]
    assert summary["count"].sum() == len(samples)
    throw = summary[summary["action"] == "A007"].set_index("status")
    assert throw["count"].to_dict() == {"action_misfit": 1, "kept": 1}
    assert set(throw["action_name"]) == {"throw"}
    a001 = summary.loc[summary["action"] == "A001", "status"].tolist()
    assert a001 == ["missing_skeleton", "parse_error", "no_body"]


def test_config_from_mapping() -> None:
    assert FilterConfig(**{"min_frames": 40}).min_frames == 40
    assert AlignTrimConfig(**{"seq_len": 64}).seq_len == 64
    with pytest.raises(TypeError):
        FilterConfig(**{"min_frame": 40})
    with pytest.raises(ValueError, match="seq_len must be positive"):
        AlignTrimConfig(seq_len=0)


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
