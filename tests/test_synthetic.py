"""Tests of aepromp.synthetic: the procedural NTU RGB-D-like data set (thesis section 4.1)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from aepromp import synthetic
from aepromp.actions import THESIS_ACTIONS
from aepromp.ntu import SampleName, SkeletonFormatError, read_skeleton
from aepromp.preprocess import AlignTrimConfig, smoothed_speed
from aepromp.skeleton import BONES, JOINT, JOINT_NAMES, NOT_TRACKED, TRACKED
from aepromp.synthetic import sensor
from aepromp.synthetic.performers import HEIGHT_RANGE
from aepromp.tables import MANIFEST

SEED = 11
ACTION_IDS = list(THESIS_ACTIONS)
SMALL = dict(n_performers=3, n_replications=1, cameras=(1, 2), keep_fraction=1.0)
#: Positions smoothed over this many frames before the idle-trim speed (align_trim.smooth_frames).
TRIM_SMOOTH_FRAMES = AlignTrimConfig().smooth_frames


def sample(performer: int, action: str, camera: int = 2, replication: int = 1) -> SampleName:
    return SampleName(
        synthetic.setup_of(performer), camera, performer, replication, int(action[1:])
    )


def performances(action: str, count: int = 3, **want: bool) -> list[SampleName]:
    """The first ``count`` samples (camera 2) of ``action`` whose performance matches ``want``
    (e.g. left_handed=False)."""
    names = []
    for performer in range(1, 200):
        name = sample(performer, action)
        performance = synthetic.script_performance(name, seed=SEED)
        if all(getattr(performance, key) == value for key, value in want.items()):
            names.append(name)
        if len(names) == count:
            return names
    raise AssertionError(f"fewer than {count} performances of {action} with {want}")


def bone_lengths(joints: np.ndarray) -> np.ndarray:
    """(T, 24) bone lengths of joints (T, 25, 3)."""
    parents, children = np.array(BONES).T
    return np.linalg.norm(joints[:, children] - joints[:, parents], axis=2)


def mean_speed(joints: np.ndarray) -> np.ndarray:
    """(T - 1,) mean over the 25 joints of the joint speed (m/s) between frames."""
    return np.linalg.norm(np.diff(joints, axis=0), axis=2).mean(axis=1) * synthetic.FPS


def turns(x: np.ndarray, tol: float) -> int:
    """Direction changes of ``x`` by more than ``tol`` (a hysteresis counter)."""
    count, direction, extreme = 0, 0.0, x[0]
    for value in x[1:]:
        if direction == 0:
            if abs(value - extreme) > tol:
                direction, extreme = np.sign(value - extreme), value
        elif (value - extreme) * direction > 0:
            extreme = value
        elif abs(value - extreme) > tol:
            count, direction, extreme = count + 1, -direction, value
    return count


@pytest.fixture(scope="module")
def dataset(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, pd.DataFrame]:
    out = tmp_path_factory.mktemp("synthetic")
    return out, synthetic.generate_dataset(out, seed=SEED, **SMALL)


@pytest.fixture(scope="module")
def faulty(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, pd.DataFrame]:
    out = tmp_path_factory.mktemp("faulty")
    return out, synthetic.generate_dataset(out, seed=SEED, fault_rate=0.5, **SMALL)


# ---------------------------------------------------------------- bodies


def test_bone_lengths_are_constant_and_per_performer() -> None:
    for action in ACTION_IDS:
        for name in (sample(1, action), sample(5, action, camera=3)):
            lengths = bone_lengths(synthetic.clean_joints(name, seed=SEED))
            expected = synthetic.performer_bone_lengths(name.performer, seed=SEED)
            np.testing.assert_allclose(lengths, np.broadcast_to(expected, lengths.shape), atol=1e-9)
    other = synthetic.performer_bone_lengths(2, seed=SEED)
    assert not np.allclose(other, synthetic.performer_bone_lengths(1, seed=SEED))


def test_noisy_bone_lengths_of_tracked_joints_scatter_about_the_performers() -> None:
    """The Kinect places every joint on its own: tracked bones are not rigid (a std of a few mm
    to a few cm, as in real NTU RGB-D files) but stay about the performer's length."""
    for action in ACTION_IDS:
        name = sample(4, action)
        skeleton, _ = synthetic.generate_sample(name, seed=SEED, fault_rate=0.0)
        body = skeleton.bodies[0]
        expected = synthetic.performer_bone_lengths(name.performer, seed=SEED)
        lengths = bone_lengths(body.joints)
        stds = []
        for bone, (parent, child) in enumerate(BONES):
            tracked = (body.tracking[:, parent] == TRACKED) & (body.tracking[:, child] == TRACKED)
            assert tracked.mean() > 0.5
            assert abs(np.median(lengths[tracked, bone]) - expected[bone]) < 0.05
            stds.append(lengths[tracked, bone].std())
        assert 0.001 < min(stds) and max(stds) < 0.05
        assert np.mean(stds) > 0.005  # the exact (FK) bones are rigid


def test_performer_heights_and_anthropometrics() -> None:
    heights = [synthetic.make_performer(p, seed=SEED).height for p in range(1, 41)]
    assert HEIGHT_RANGE[0] <= min(heights) and max(heights) <= HEIGHT_RANGE[1]
    assert max(heights) - min(heights) > 0.2
    spine_to_head = [
        synthetic.performer_bone_lengths(p, seed=SEED)[:4].sum() / h
        for p, h in enumerate(heights, start=1)
    ]
    assert np.std(spine_to_head) > 0.0  # proportions differ, not only the scale


def test_the_kinect_skeleton_is_smaller_than_the_performer() -> None:
    """Kinect joints sit inside the body: head to feet is about 0.76 of the stature."""
    feet = [JOINT["foot_left"], JOINT["foot_right"]]
    for name in performances("A038", count=10, sitting=False):
        joints = synthetic.clean_joints(name, seed=SEED)[0]
        head_to_feet = np.linalg.norm(joints[JOINT["head"]] - joints[feet].mean(axis=0))
        stature = synthetic.make_performer(name.performer, seed=SEED).height
        assert 0.72 < head_to_feet / stature < 0.8


def test_sensor_noise_is_worst_at_the_hands_and_grows_with_depth() -> None:
    """White joint noise: hand tips noisier than hands, hands than the torso; twice as far
    from the camera, twice as large."""
    near, far = np.full((4000, 25, 3), 2.0), np.full((4000, 25, 3), 4.0)
    std_near = sensor.white_noise(np.random.default_rng(0), near).std(axis=0)
    std_far = sensor.white_noise(np.random.default_rng(0), far).std(axis=0)
    np.testing.assert_allclose(std_far, 2.0 * std_near)
    tip, hand, torso = (
        std_near[JOINT[name], 0] for name in ("hand_tip_left", "hand_left", "spine_mid")
    )
    assert tip > hand > 5 * torso
    assert (std_near[:, 2] > std_near[:, 0]).all()  # depth is the noisiest axis


def test_hand_flips_are_short_jumps_of_one_hands_joints() -> None:
    flips = sensor.hand_flips(np.random.default_rng(1), 3000)
    moved = np.abs(flips).sum(axis=(0, 2)) > 0
    hand_joints = {
        f"{name}_{side}" for name in sensor.HAND_FLIP_JOINTS for side in ("left", "right")
    }
    assert {JOINT_NAMES[j] for j in np.flatnonzero(moved)} == hand_joints
    jump = np.linalg.norm(flips[:, JOINT["hand_left"]], axis=1)
    assert np.allclose(flips[:, JOINT["hand_left"]], flips[:, JOINT["thumb_left"]])
    starts = np.flatnonzero(np.diff((jump > 0).astype(int)) == 1)
    per_second = len(starts) / (3000 / synthetic.FPS)
    assert 0.5 * sensor.HAND_FLIP_RATE < per_second < 1.5 * sensor.HAND_FLIP_RATE
    assert jump.max() < 2 * sensor.HAND_FLIP_SIZE[1]  # overlapping flips at most add up
    displaced = sensor.HAND_FLIP_RATE * np.mean(sensor.HAND_FLIP_FRAMES) / synthetic.FPS
    assert 0.5 * displaced < (jump > 0).mean() < 1.5 * displaced  # about 8 % of the frames


def test_all_cameras_see_the_same_performance() -> None:
    """Rigid views of one motion: the distances between joints agree across cameras."""
    views = [synthetic.clean_joints(sample(3, "A007", camera=c), seed=SEED) for c in (1, 2, 3)]
    distances = [np.linalg.norm(v[:, :, None] - v[:, None], axis=-1) for v in views]
    np.testing.assert_allclose(distances[0], distances[1], atol=1e-9)
    np.testing.assert_allclose(distances[0], distances[2], atol=1e-9)
    assert not np.allclose(views[0], views[1])
    depth = [v[:, 0, 2].mean() for v in views]
    assert all(2.0 < z < 4.6 for z in depth)


def test_performer_faces_camera_2_in_kinect_coordinates() -> None:
    """Camera space: z is the depth, y up, and the performer's right is at larger x."""
    joints = synthetic.clean_joints(sample(1, "A038"), seed=SEED)[0]
    assert joints[JOINT["hand_right"], 0] > joints[JOINT["hand_left"], 0]
    assert joints[JOINT["head"], 1] > joints[JOINT["spine_base"], 1] > joints[JOINT["foot_left"], 1]
    assert 2.0 < joints[JOINT["spine_base"], 2] < 4.6


# ---------------------------------------------------------------- actions


def test_actions_are_distinguishable() -> None:
    """Each action's hallmark in the performer's frame (x left, y up, z forward)."""
    for action in ACTION_IDS:
        for name in performances(action, left_handed=False):
            joints = synthetic.record(name, seed=SEED).positions
            head, wrist = joints[:, JOINT["head"]], joints[:, JOINT["wrist_right"]]
            hand, tip = joints[:, JOINT["hand_right"]], joints[:, JOINT["hand_tip_right"]]
            raised = wrist[:, 1] > joints[:, JOINT["shoulder_right"], 1] + 0.1
            waves = turns(wrist[raised, 0], 0.03) if raised.any() else 0
            hand_head = np.linalg.norm(hand - head, axis=1)
            tip_head = np.linalg.norm(tip - head, axis=1)
            if action == "A001":  # the hand comes to the mouth, below the head joint
                assert hand_head.min() < 0.3
                assert hand[hand_head.argmin(), 1] < head[hand_head.argmin(), 1]
            elif action == "A007":  # the right wrist goes above the head, the left does not
                assert (wrist[:, 1] - head[:, 1]).max() > 0.05
                assert (joints[:, JOINT["wrist_left"], 1] - head[:, 1]).max() < -0.2
            elif action == "A023":  # 2-4 cycles of the raised forearm
                assert 3 <= waves <= 9
            elif action == "A032":  # the hand at arm's length in front of the face
                assert (hand[:, 2] - head[:, 2]).max() > 0.4
                assert hand_head.min() > 0.3
            elif action == "A038":  # the fingertips to the forehead
                assert tip_head.min() < 0.25
                assert tip[tip_head.argmin(), 1] > head[tip_head.argmin(), 1] - 0.05
            if action != "A023":
                assert waves <= 2


def test_left_handed_throws_are_mirrored() -> None:
    for name in performances("A007", count=2, left_handed=True):
        joints = synthetic.record(name, seed=SEED).positions
        head_y = joints[:, JOINT["head"], 1]
        assert (joints[:, JOINT["wrist_left"], 1] - head_y).max() > 0.05
        assert (joints[:, JOINT["wrist_right"], 1] - head_y).max() < -0.2


def test_sitting_performers_have_a_lower_pelvis() -> None:
    def pelvis_height(name: SampleName) -> float:
        joints = synthetic.clean_joints(name, seed=SEED)
        floor = joints[:, [JOINT["foot_left"], JOINT["foot_right"]], 1].min(axis=1)
        return float(np.median(joints[:, JOINT["spine_base"], 1] - floor))

    sitting = [pelvis_height(n) for n in performances("A023", count=5, sitting=True)]
    standing = [pelvis_height(n) for n in performances("A023", count=5, sitting=False)]
    assert max(sitting) < 0.5 < 0.62 < min(standing)


def test_idle_lead_in_is_still_and_the_action_onset_is_fast() -> None:
    """As the idle trim sees the noisy file data of 15 samples (the 25-joint mean speed of
    the positions smoothed over TRIM_SMOOTH_FRAMES frames): the idle lead-in moves at about
    0.04 m/s (at most about 0.065), the peak in the first second of the action is at least
    about 0.22 m/s (median about 0.4), on either side of the 0.1 m/s threshold."""
    idle_speeds = []
    for action in ACTION_IDS:
        for name in performances(action):
            skeleton, row = synthetic.generate_sample(name, seed=SEED, fault_rate=0.0)
            speed = smoothed_speed(skeleton.bodies[0].joints, synthetic.FPS, TRIM_SMOOTH_FRAMES)
            start = row["idle_frames"]
            assert 5 <= start <= 40
            idle_speeds.append(speed[: start - 1].mean())
            assert idle_speeds[-1] < 0.08
            assert speed[start : start + 30].max() > 0.15
    assert np.mean(idle_speeds) < 0.05


# ---------------------------------------------------------------- files


def test_files_read_back_with_the_manifest(dataset: tuple[Path, pd.DataFrame]) -> None:
    out, manifest = dataset
    assert len(manifest) == 3 * 2 * 5
    assert list(manifest.columns) == list(MANIFEST.columns)
    pd.testing.assert_frame_equal(pd.read_parquet(out / synthetic.MANIFEST), manifest)
    assert sorted(p.stem for p in out.glob("*.skeleton")) == sorted(manifest["sample_id"])
    assert (manifest["setup"] == 1 + (manifest["performer"] - 1) % 17).all()
    for row in manifest.itertuples():
        assert HEIGHT_RANGE[0] <= row.performer_height <= HEIGHT_RANGE[1]
        assert 60 <= row.n_frames <= 150
        path = out / f"{row.sample_id}.skeleton"
        data = path.read_bytes()
        assert data.count(b"\n") == data.count(b"\r\n")
        if row.fault == "truncated":
            continue
        skeleton = read_skeleton(path)
        assert skeleton.n_frames == row.n_frames
        if row.fault == "none":
            (body,) = skeleton.bodies
            assert 72057594037927936 <= body.body_id < 72057594037927936 + 20_000
            np.testing.assert_allclose(
                np.linalg.norm(body.joint_extra[..., 4:], axis=-1), 1, atol=1e-6
            )
            depth = body.joint_extra[..., :2]
            assert ((depth > 0) & (depth < [512, 424])).all(axis=-1).mean() > 0.98
            assert set(np.unique(body.info[:, [2, 4]])) <= {0, 1, 2, 3, 4}
            assert (body.info[:, 8] == TRACKED).all() and (np.abs(body.info[:, 6:8]) < 1).all()


def test_numbers_have_seven_significant_digits(dataset: tuple[Path, pd.DataFrame]) -> None:
    out, manifest = dataset
    name = manifest.loc[manifest["fault"] == "none", "sample_id"].iloc[0]
    lines = (out / f"{name}.skeleton").read_text().splitlines()
    tokens = [token for line in lines[4:29] for token in line.split()[:-1]]
    digits = [len(token.lstrip("-").replace(".", "").lstrip("0")) for token in tokens]
    assert max(digits) <= 7 and np.mean(digits) > 5


def test_same_seed_same_bytes_any_workers(
    dataset: tuple[Path, pd.DataFrame], tmp_path: Path
) -> None:
    out, manifest = dataset
    again = synthetic.generate_dataset(tmp_path / "again", seed=SEED, workers=2, **SMALL)
    pd.testing.assert_frame_equal(again, manifest)
    for path in out.iterdir():
        assert (tmp_path / "again" / path.name).read_bytes() == path.read_bytes(), path.name
    other = synthetic.generate_dataset(tmp_path / "other", seed=SEED + 1, **SMALL)
    assert not other.equals(manifest)
    name = f"{manifest['sample_id'].iloc[0]}.skeleton"
    assert (tmp_path / "other" / name).read_bytes() != (out / name).read_bytes()


def test_keep_fraction_gives_about_a_thousand_files_by_default() -> None:
    names = synthetic.sample_grid(
        seed=2020,
        n_performers=40,
        n_replications=2,
        cameras=(1, 2, 3),
        actions=ACTION_IDS,
        keep_fraction=0.85,
    )
    assert 950 <= len(names) <= 1090
    assert names == sorted(names, key=str)
    assert {name.action_id for name in names} == set(ACTION_IDS)


# ---------------------------------------------------------------- faults


def test_every_fault_occurs_and_is_recognisable(faulty: tuple[Path, pd.DataFrame]) -> None:
    out, manifest = faulty
    faults = manifest.set_index("sample_id")["fault"]
    assert set(faults) >= set(synthetic.FAULTS)
    missing = (out / synthetic.MISSING_LIST).read_bytes().decode().split("\r\n")
    assert missing[-1] == "" and len(missing[:3]) == 3
    assert set(missing[3:-1]) == set(faults[faults == "no_skeleton"].index)
    for sample_id, fault in faults.items():
        path = out / f"{sample_id}.skeleton"
        if fault == "truncated":
            with pytest.raises(SkeletonFormatError):
                read_skeleton(path)
            continue
        skeleton = read_skeleton(path)
        n_frames = skeleton.n_frames
        if fault == "no_skeleton":
            assert skeleton.bodies == []
        elif fault == "dropout":
            (body,) = skeleton.bodies
            assert n_frames - 18 <= len(body.frames) < n_frames
            assert body.frames[0] == 0 and body.frames[-1] == n_frames - 1
        elif fault == "furniture":
            person, furniture = skeleton.bodies
            assert furniture.body_id != person.body_id
            assert len(furniture.frames) > 0.6 * n_frames
            spread = furniture.joints.max(axis=1) - furniture.joints.min(axis=1)
            assert np.median(spread[:, 0] / spread[:, 1]) > 4
            assert mean_speed(furniture.joints).mean() < 0.01
        elif fault == "occluded":
            (body,) = skeleton.bodies
            assert (body.tracking == NOT_TRACKED).mean() > 0.2


def test_faults_leave_the_motion_alone() -> None:
    """A fault is drawn from its own stream: the performer's data do not change with it."""
    for action in ACTION_IDS:
        name = sample(2, action)
        clean, row = synthetic.generate_sample(name, seed=SEED, fault_rate=0.0)
        faulty, faulty_row = synthetic.generate_sample(name, seed=SEED, fault_rate=0.5)
        assert row["fault"] == "none"
        assert {**faulty_row, "fault": "none"} == row
        if faulty_row["fault"] in ("none", "truncated", "furniture"):
            np.testing.assert_array_equal(faulty.bodies[0].joints, clean.bodies[0].joints)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"n_performers": 0}, "n_performers must be an integer in 1..999"),
        ({"n_replications": 1.5}, "n_replications must be an integer"),
        ({"cameras": (1, 4)}, "cameras must be distinct camera ids"),
        ({"actions": ("A001", "A002")}, "actions must be distinct action ids"),
        ({"keep_fraction": 0.0}, r"keep_fraction must be in \(0, 1\]"),
        ({"fault_rate": 0.6}, r"fault_rate must be in \[0, 0.5\]"),
        ({"workers": 0}, "workers must be a positive integer"),
        ({"seed": -1}, "seed must be a non-negative integer"),
    ],
)
def test_arguments_are_checked(tmp_path: Path, kwargs: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        synthetic.generate_dataset(tmp_path, **{"seed": SEED, **kwargs})
    assert not list(tmp_path.iterdir())


def test_generate_sample_rejects_unknown_cameras_and_actions() -> None:
    with pytest.raises(ValueError, match="camera must be one of"):
        synthetic.generate_sample(SampleName(1, 4, 1, 1, 1), seed=SEED)
    with pytest.raises(ValueError, match="action A002 has no script"):
        synthetic.generate_sample(SampleName(1, 1, 1, 1, 2), seed=SEED)
