"""Stick figures of the preprocessing tests (tests/test_preprocess_*.py; thesis sections
4.1-4.2): a standing figure (conftest.pose) raising its right arm, its mirror image, placed in
front of a Kinect, furniture, a static person and the ways a Kinect file spoils a skeleton;
the thesis' throw rule and a samples table with one case per filter status."""

from __future__ import annotations

import numpy as np
import pandas as pd

from aepromp.frames import empty_frames_table, frames_table
from aepromp.ntu import Body
from aepromp.preprocess import FilterConfig
from aepromp.skeleton import JOINT, JOINT_NAMES, N_JOINTS, TRACKED
from conftest import pose

# A standing figure in the aligned frame (conftest.pose): x to the performer's left, y up,
# z forward; the spine is vertical and hips/shoulders lie along x, so aligning gives it back.
STANDING = pose()
RIGHT_ARM = [JOINT[f"{part}_right"] for part in ("elbow", "wrist", "hand", "hand_tip", "thumb")]


def counterpart(name: str) -> str:
    """The joint on the performer's other side (spine joints are their own)."""
    if name.endswith("_left"):
        return name.removesuffix("_left") + "_right"
    return name.removesuffix("_right") + "_left" if name.endswith("_right") else name


MIRROR = [JOINT[counterpart(name)] for name in JOINT_NAMES]
ONSET = 20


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


# ---------------------------------------------------------------- the filter step's samples

#: The thesis' throw rule, as config/config.yaml sets it.
THROW_RULES = FilterConfig(action_rules={"A007": {"hand": "right", "overhead": True}})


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
        "S001C001P011R001A001": (
            "duplicate: S001C001P011R001A001 (1).skeleton has the sample id of"
            " S001C001P011R001A001.skeleton, which is kept",
            "duplicate",
            [body(111, to_camera(wave()))],
            "",
        ),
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
