"""Procedural NTU RGB-D-like demonstrations, written in the real ``.skeleton`` format.

The real NTU RGB-D skeletons cannot be downloaded by the pipeline, so its first step writes
this stand-in, which every later stage treats exactly like real data (thesis section 4.1).

Kinematics -- NTU bodies come from a Kinect v2 tracking real people: 25 joints whose bone
lengths are fixed per person. Here a body is the kinematic tree of
:data:`aepromp.skeleton.BONES` with per-performer bone lengths, driven by forward kinematics
(FK): each frame is a root position plus one rotation per bone, stored as a swing-twist
triple ``(sx, sz, tw)`` in radians (a swing by the rotation vector ``(sx, 0, sz)`` about a
horizontal axis after a twist ``tw`` about the vertical rest axis). The performer's frame
has x to the performer's left, y up and z forward.

Actions -- each of the five actions is a script of joint-angle keyframes joined by
minimum-jerk transitions (Flash & Hogan 1985) and holds, after an idle lead-in, with a
little torso and head sway throughout.

Recording -- as in NTU, three Kinects at about -45, 0 and +45 degrees (camera ids 1, 2, 3)
record the same performance at once: the motion depends on the sample name without its
camera, while each camera adds its own view, jitter, inferred joints and faults. Output
coordinates are Kinect camera space: metres, x to the sensor's left (seen from behind
it), y up, z away from the sensor.

Randomness -- every draw comes from a generator seeded by the data set seed and the
parts of the sample name (plus a tag per level: performer, setup, camera, performance,
faults), so a file is the same whatever else is generated and however many workers run.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import numpy as np
import pandas as pd
from tqdm import tqdm

from .actions import THESIS_ACTIONS
from .ntu import Body, SampleName, SkeletonFile, write_skeleton
from .skeleton import BONES, INFERRED, JOINT, JOINT_NAMES, N_JOINTS, NOT_TRACKED, TRACKED

# ---------------------------------------------------------------- constants: recordings

FPS = 30.0
#: NTU RGB-D has 17 setups; performer p is recorded in setup 1 + (p - 1) % 17 here.
N_SETUPS = 17
#: Largest performer and replication id a sample name can hold.
MAX_ID = 999
#: Range of the number of frames of a file (NTU clips of these actions: 2-5 s at 30 fps).
FRAME_RANGE = (60, 150)
#: Range of the idle lead-in (frames) before the action starts.
IDLE_RANGE = (5, 40)
#: Range of the idle frames after the performer is back at rest.
TAIL_RANGE = (5, 30)
#: Duration scale of a performance (1 = the scripts' nominal timing).
TEMPO_RANGE = (0.8, 1.25)
#: Per-key jitter of the durations, relative.
DURATION_JITTER = 0.1
#: Scale of a performance's joint excursions from the rest pose, per action: small for
#: the actions whose hand touches the face.
AMPLITUDE_RANGE = {"A001": (0.97, 1.03), "A038": (0.97, 1.03)}
DEFAULT_AMPLITUDE_RANGE = (0.9, 1.1)
#: Standard deviation (degrees) of the random change of every scripted angle.
KEY_JITTER_DEG = 3.0
#: Standard deviation (degrees) of the per-performance change of the rest pose.
REST_JITTER_DEG = 2.0
#: Seconds to go back to the rest pose at the end of every action.
RETURN_SECONDS = (0.6, 0.9)
#: Fraction of performances done sitting on a chair, per action.
SITTING_RATE = {"A023": 0.35}
DEFAULT_SITTING_RATE = 0.05
#: Fraction of left-handed (mirrored) performances, per action.
LEFT_HANDED_RATE = {"A001": 0.05, "A007": 0.10}

# ---------------------------------------------------------------- constants: performers

#: Performer heights (m), uniform; the rest offsets below are for REFERENCE_HEIGHT.
HEIGHT_RANGE = (1.50, 1.95)
REFERENCE_HEIGHT = 1.75
#: Relative standard deviation (and clip) of per-performer segment proportions.
PROPORTION_JITTER = 0.03
PROPORTION_CLIP = 0.08
#: Height of the ankle joint above the floor (m, at REFERENCE_HEIGHT).
ANKLE_HEIGHT = 0.07
#: Pelvis (spine_base) height range when sitting on a chair (m).
SEAT_HEIGHT = (0.43, 0.50)

#: Kinect v2 joint positions at rest as offsets (m) from the parent joint, for a performer
#: of REFERENCE_HEIGHT standing upright with the arms hanging (x left, y up, z forward).
REST_OFFSETS: dict[str, tuple[float, float, float]] = {
    "spine_mid": (0.0, 0.27, -0.01),
    "spine_shoulder": (0.0, 0.23, 0.0),
    "neck": (0.0, 0.08, 0.01),
    "head": (0.0, 0.13, 0.01),
    "shoulder_left": (0.17, -0.03, 0.0),
    "elbow_left": (0.0, -0.28, 0.0),
    "wrist_left": (0.0, -0.25, 0.0),
    "hand_left": (0.0, -0.08, 0.0),
    "hand_tip_left": (0.0, -0.07, 0.0),
    "thumb_left": (-0.01, -0.045, 0.04),
    "hip_left": (0.08, -0.06, 0.0),
    "knee_left": (0.0, -0.41, 0.0),
    "ankle_left": (0.0, -0.39, 0.0),
    "foot_left": (0.0, -0.05, 0.12),
}
REST_OFFSETS.update(
    {
        name.replace("_left", "_right"): (-x, y, z)
        for name, (x, y, z) in REST_OFFSETS.items()
        if name.endswith("_left")
    }
)
#: Segments whose proportions are jittered together (both sides alike).
SEGMENTS: dict[str, tuple[str, ...]] = {
    "trunk": ("spine_mid", "spine_shoulder"),
    "head": ("neck", "head"),
    "shoulders": ("shoulder_left", "shoulder_right"),
    "upper_arm": ("elbow_left", "elbow_right"),
    "forearm": ("wrist_left", "wrist_right"),
    "hand": (
        "hand_left",
        "hand_right",
        "hand_tip_left",
        "hand_tip_right",
        "thumb_left",
        "thumb_right",
    ),
    "hips": ("hip_left", "hip_right"),
    "thigh": ("knee_left", "knee_right"),
    "shank": ("ankle_left", "ankle_right"),
    "foot": ("foot_left", "foot_right"),
}

# ---------------------------------------------------------------- constants: cameras

#: Horizontal view angle (degrees) of NTU's cameras 1, 2, 3 relative to the performer.
CAMERA_VIEW_DEG = {1: -45.0, 2: 0.0, 3: 45.0}
VIEW_JITTER_DEG = 3.0
#: Camera distance (m) and height (m) ranges of a setup, and the per-camera deviation.
CAMERA_DISTANCE = (2.5, 4.0)
CAMERA_HEIGHT = (0.8, 1.2)
CAMERA_DEVIATION = (0.05, 0.02)
#: Largest camera tilt (degrees; positive looks up) and aiming error (degrees).
CAMERA_TILT_DEG = 5.0
AIM_JITTER_DEG = 2.0
#: The performer faces camera 2 up to this yaw (degrees) and stands this far (m) off the
#: point the cameras aim at.
FACING_JITTER_DEG = 12.0
STANDING_OFFSET = 0.25
#: Pinhole models (focal length, cx, cy in pixels) of the Kinect v2 depth (512x424) and
#: color (1920x1080) cameras; the color camera sits COLOR_BASELINE m beside the depth one.
DEPTH_CAMERA = (365.5, 256.0, 208.0)
COLOR_CAMERA = (1060.0, 960.0, 528.0)
COLOR_BASELINE = 0.052

# ---------------------------------------------------------------- constants: sensor

#: Kinect joint jitter: standard deviation (m) per camera axis (depth is noisiest) and the
#: AR(1) coefficient per frame of the two cascaded filters that make it smooth in time.
JITTER_STD = (0.003, 0.003, 0.005)
JITTER_RHO = 0.9
NOISE_BURN_IN = 30
#: Mean number of inferred-joint episodes per file, their length (frames) and error (m).
INFERRED_EPISODES = 1.5
INFERRED_LENGTH = (3, 25)
INFERRED_ERROR_STD = 0.025
#: Frames over which the Kinect's smoothing blends an inferred joint in and out.
INFERRED_RAMP = 8
#: Joint groups that the Kinect infers together (a wrist takes its hand along), with the
#: relative frequency of each: mostly hands, wrists and feet.
INFERRED_GROUPS: tuple[tuple[tuple[str, ...], float], ...] = tuple(
    (tuple(f"{joint}_{side}" for joint in joints), weight)
    for side in ("left", "right")
    for joints, weight in (
        (("wrist", "hand", "hand_tip", "thumb"), 2.0),
        (("hand", "hand_tip", "thumb"), 3.0),
        (("hand_tip", "thumb"), 2.0),
        (("ankle", "foot"), 2.0),
        (("foot",), 2.0),
        (("elbow",), 0.5),
        (("knee",), 0.5),
    )
)
#: Kinect hand states (0 unknown, 1 not tracked, 2 open, 3 closed, 4 lasso) and how
#: often each holds for a stretch of HAND_STRETCH frames; a confident stretch has
#: handConfidence 1 with probability HAND_CONFIDENCE.
HAND_STATE_P = (0.1, 0.1, 0.4, 0.3, 0.1)
HAND_STRETCH = (10, 45)
HAND_CONFIDENCE = 0.8
#: leanX / leanY are the trunk's sideways / forward tilt (sine) times this gain.
LEAN_GAIN = 2.0
LEAN_NOISE = 0.02
#: Real bodyIDs are 64-bit numbers just above 2**56.
BODY_ID_BASE = 72057594037927936
BODY_ID_SPREAD = 20_000
SIGNIFICANT_DIGITS = 7

# ---------------------------------------------------------------- constants: faults

FAULTS: tuple[str, ...] = ("no_skeleton", "dropout", "furniture", "truncated", "occluded")
#: Body dropouts: number of gaps and gap length (frames).
DROPOUT_GAPS = (1, 3)
DROPOUT_LENGTH = (2, 6)
#: Furniture seen as a body: size (m) of the flat box its joints lie in, where it is,
#: and how often each joint is tracked (0, 1, 2).
FURNITURE_WIDTH = (1.0, 1.8)
FURNITURE_HALF_HEIGHT = (0.02, 0.06)
FURNITURE_DEPTH = (0.1, 0.4)
FURNITURE_CENTRE = ((-1.2, 1.2), (-0.7, -0.2), (2.2, 4.5))
FURNITURE_JITTER = 0.001
FURNITURE_STATE_P = (0.1, 0.5, 0.4)
#: Occlusion: number of joints lost, the fraction of frames, and the garbage spread (m).
OCCLUDED_JOINTS = (9, 16)
OCCLUDED_FRACTION = 0.7
OCCLUDED_GARBAGE_STD = 0.4
#: Joints the Kinect loses first when the performer is occluded (relative weights).
OCCLUSION_WEIGHTS = {"knee": 3.0, "ankle": 3.0, "foot": 3.0, "hip": 2.0, "_left": 1.5}

# ---------------------------------------------------------------- constants: output

MISSING_LIST = "samples_with_missing_skeletons.txt"
MANIFEST = "manifest.parquet"
MISSING_HEADER = (
    "Samples of the synthetic NTU RGB-D-like data set with missing skeletons:",
    "their .skeleton files hold no body in any frame.",
    "One sample name per line:",
)
MANIFEST_DTYPES: dict[str, str] = {
    "sample_id": "str",
    "setup": "int64",
    "camera": "int64",
    "performer": "int64",
    "replication": "int64",
    "action": "str",
    "n_frames": "int64",
    "idle_frames": "int64",
    "sitting": "bool",
    "left_handed": "bool",
    "fault": "str",
    "performer_height": "float64",
}
#: Tags of the random streams (above any id, so no stream repeats another's seed words).
_PERFORMER_STREAM = 1_000_001
_SETUP_STREAM = 1_000_002
_CAMERA_STREAM = 1_000_003
_PERFORMANCE_STREAM = 1_000_004
_FAULT_STREAM = 1_000_005
_KEEP_STREAM = 1_000_006
_TRUNCATE_STREAM = 1_000_007

#: +1 for bones pointing up at rest, -1 for the others, so that a positive elevation
#: always swings the bone's far end forward (+z).
ELEVATION_SIGN = np.array(
    [1.0] + [1.0 if REST_OFFSETS[name][1] >= 0 else -1.0 for name in JOINT_NAMES[1:]]
)


def _counterpart(name: str) -> str:
    """The joint on the performer's other side (spine joints are their own)."""
    if name.endswith("_left"):
        return name.removesuffix("_left") + "_right"
    return name.removesuffix("_right") + "_left" if name.endswith("_right") else name


MIRROR_JOINTS = np.array([JOINT[_counterpart(name)] for name in JOINT_NAMES])


# ---------------------------------------------------------------- kinematics


def _rodrigues(rotvec: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of rotation vectors (..., 3)."""
    angle = np.linalg.norm(rotvec, axis=-1)
    axis = rotvec / np.maximum(angle, 1e-12)[..., None]
    x, y, z = np.moveaxis(axis, -1, 0)
    zero = np.zeros_like(x)
    k = np.stack([zero, -z, y, z, zero, -x, -y, x, zero], axis=-1).reshape(*x.shape, 3, 3)
    sin, cos = np.sin(angle)[..., None, None], np.cos(angle)[..., None, None]
    return np.eye(3) + sin * k + (1.0 - cos) * (k @ k)


def _rot_y(angle: np.ndarray | float) -> np.ndarray:
    """Rotation matrices (..., 3, 3) about the vertical axis y by ``angle`` (radians)."""
    angle = np.asarray(angle, dtype=np.float64)
    cos, sin = np.cos(angle), np.sin(angle)
    zero, one = np.zeros_like(angle), np.ones_like(angle)
    rows = [cos, zero, sin, zero, one, zero, -sin, zero, cos]
    return np.stack(rows, axis=-1).reshape(*angle.shape, 3, 3)


def local_rotations(pose: np.ndarray) -> np.ndarray:
    """Per-bone rotations (..., 25, 3, 3) of swing-twist poses (..., 25, 3).

    Row ``j`` of a pose rotates the bone ending at joint ``j`` (row 0: the whole body
    about the root) relative to its parent bone: swing ``(sx, 0, sz)`` after twist ``tw``.
    """
    swing = np.stack([pose[..., 0], np.zeros_like(pose[..., 0]), pose[..., 1]], axis=-1)
    return _rodrigues(swing) @ _rot_y(pose[..., 2])


def forward_kinematics(
    offsets: np.ndarray, pose: np.ndarray, root: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Joint positions (T, 25, 3) and bone rotations (T, 25, 3, 3) of a body.

    ``offsets`` (25, 3) are the rest bone vectors, ``pose`` (T, 25, 3) the swing-twist
    rotations, ``root`` (T, 3) the spine_base positions. Every frame has the bone lengths
    of ``offsets``, as a real performer does.
    """
    local = local_rotations(pose)
    rotations = np.empty_like(local)
    positions = np.empty(pose.shape)
    rotations[:, 0] = local[:, 0]
    positions[:, 0] = root
    for parent, child in BONES:
        rotations[:, child] = rotations[:, parent] @ local[:, child]
        positions[:, child] = positions[:, parent] + rotations[:, child] @ offsets[child]
    return positions, rotations


def joint_angles(joint: str, azimuth: float, elevation: float, twist: float = 0.0) -> np.ndarray:
    """The swing-twist row of ``joint``'s bone from angles in degrees.

    ``elevation`` swings the bone away from its rest direction towards ``azimuth``
    (0 forward, +90 the performer's left, -90 their right); ``twist`` turns it about its
    rest axis first (for the right upper arm, positive is internal rotation).
    """
    az, el, tw = np.radians([azimuth, elevation, twist])
    el *= ELEVATION_SIGN[JOINT[joint]]
    return np.array([el * np.cos(az), -el * np.sin(az), tw])


def mirror_pose(pose: np.ndarray) -> np.ndarray:
    """The left-right mirror image of swing-twist poses (..., 25, 3), e.g. a left-handed throw.

    Reflecting x swaps the sides and flips the sign of the z swing and of the twist.
    """
    return pose[..., MIRROR_JOINTS, :] * np.array([1.0, -1.0, -1.0])


def minimum_jerk(tau: np.ndarray) -> np.ndarray:
    """The minimum-jerk profile 10 t^3 - 15 t^4 + 6 t^5 on [0, 1] (clipped outside)."""
    tau = np.clip(tau, 0.0, 1.0)
    return tau**3 * (10.0 - 15.0 * tau + 6.0 * tau**2)


# ---------------------------------------------------------------- performers


@dataclass(frozen=True)
class Performer:
    """A performer's anthropometrics, the same in all their samples (like a real subject).

    ``height`` (m) is the stature, ``offsets`` (25, 3) the rest bone vectors (row 0 unused)
    and ``ankle_height`` the ankle joint's height above the floor (m).
    """

    height: float
    offsets: np.ndarray
    ankle_height: float


def make_performer(performer: int, *, seed: int) -> Performer:
    """Performer ``performer``'s body: height uniform in HEIGHT_RANGE, proportions jittered."""
    rng = np.random.default_rng([seed, _PERFORMER_STREAM, performer])
    height = round(float(rng.uniform(*HEIGHT_RANGE)), 3)
    offsets = np.zeros((N_JOINTS, 3))
    for name, vector in REST_OFFSETS.items():
        offsets[JOINT[name]] = vector
    factors = 1.0 + PROPORTION_JITTER * rng.standard_normal(len(SEGMENTS))
    factors = np.clip(factors, 1.0 - PROPORTION_CLIP, 1.0 + PROPORTION_CLIP)
    for factor, names in zip(factors, SEGMENTS.values(), strict=True):
        offsets[[JOINT[name] for name in names]] *= factor
    scale = height / REFERENCE_HEIGHT
    return Performer(height, offsets * scale, ANKLE_HEIGHT * scale)


def performer_bone_lengths(performer: int, *, seed: int) -> np.ndarray:
    """The 24 bone lengths (m, in :data:`BONES` order) of performer ``performer``."""
    offsets = make_performer(performer, seed=seed).offsets
    return np.linalg.norm(offsets[[child for _, child in BONES]], axis=1)


# ---------------------------------------------------------------- action scripts

Angles = Mapping[str, tuple[float, float, float]]


@dataclass(frozen=True)
class Key:
    """A keyframe: joint angles (degrees, see :func:`joint_angles`) reached in ``move``
    seconds by a minimum-jerk transition and kept for ``hold`` seconds; joints it does
    not name go back to the rest pose. The move starts when the fraction ``blend`` of the
    previous key's move is still to go, so that a fast motion flows through the key."""

    angles: Angles
    move: float
    hold: float = 0.0
    blend: float = 0.0


#: Rest poses: standing with the arms hanging, and sitting on a chair (hips and knees
#: flexed about 90 degrees, forearms resting forward).
STANDING: Angles = {
    "spine_shoulder": (0, 2, 0),
    "neck": (0, 4, 0),
    "head": (0, -4, 0),
    "elbow_left": (90, 7, 0),
    "elbow_right": (-90, 7, 0),
    "wrist_left": (0, 12, 0),
    "wrist_right": (0, 12, 0),
    "hand_left": (0, 5, 0),
    "hand_right": (0, 5, 0),
    "knee_left": (90, 2, 0),
    "knee_right": (-90, 2, 0),
}
SITTING: Angles = {
    **STANDING,
    "spine_mid": (0, -4, 0),
    "elbow_left": (85, 12, 0),
    "elbow_right": (-85, 12, 0),
    "wrist_left": (0, 55, 0),
    "wrist_right": (0, 55, 0),
    "knee_left": (8, 90, 0),
    "knee_right": (-8, 90, 0),
    "ankle_left": (0, -90, 0),
    "ankle_right": (0, -90, 0),
}


def _drink(rng: np.random.Generator) -> list[Key]:
    """Drink water: the right hand brings a cup to the mouth, tips it, and goes back."""
    cup = {"elbow_right": (-12, 52, 29), "wrist_right": (0, 135, 0), "hand_right": (0, 5, 0)}
    sip = {**cup, "elbow_right": (-12, 64, 29), "neck": (0, -8, 0), "head": (0, -14, 0)}
    return [
        Key(cup, rng.uniform(0.7, 1.0), rng.uniform(0.05, 0.2)),
        Key(sip, rng.uniform(0.3, 0.5), rng.uniform(0.3, 0.9)),
        Key(cup, rng.uniform(0.3, 0.5), 0.1),
    ]


def _throw(rng: np.random.Generator) -> list[Key]:
    """Throw, right-handed overhead: wind-up behind the head, a fast release forward above
    the head, follow-through forward and down; the trunk turns and the left arm balances."""
    windup = {
        "elbow_right": (-102, 112, -140),
        "wrist_right": (0, 102, 0),
        "spine_mid": (0, -2, -8),
        "spine_shoulder": (0, -2, -8),
        "elbow_left": (20, 35, 0),
        "wrist_left": (0, 45, 0),
    }
    release = {
        "elbow_right": (-11, 159, 18),
        "wrist_right": (0, 9, 0),
        "spine_mid": (0, 4, 5),
        "spine_shoulder": (0, 4, 5),
        "elbow_left": (40, 30, 0),
        "wrist_left": (0, 40, 0),
    }
    follow = {
        "elbow_right": (14, 49, 0),
        "wrist_right": (0, 5, 0),
        "hand_right": (0, -8, 0),
        "spine_mid": (0, 8, 10),
        "spine_shoulder": (0, 7, 8),
        "elbow_left": (60, 20, 0),
        "wrist_left": (0, 30, 0),
    }
    return [
        Key(windup, rng.uniform(0.5, 0.8), rng.uniform(0.05, 0.2)),
        Key(release, rng.uniform(0.28, 0.4)),
        Key(follow, rng.uniform(0.25, 0.35), rng.uniform(0.1, 0.3), blend=0.3),
    ]


def _wave(rng: np.random.Generator) -> list[Key]:
    """Hand waving: the upper arm raised sideways, the forearm up and swinging from side to
    side 2-4 times at 1.6-2.6 Hz."""
    swing = rng.uniform(20, 35)
    half_period = 1.0 / (2.0 * rng.uniform(1.6, 2.6))

    def arm(flexion: float) -> dict[str, tuple[float, float, float]]:
        return {
            "elbow_right": (-77, 98, -76),
            "wrist_right": (0, flexion, 0),
            "hand_right": (0, 0, 0),
            "spine_shoulder": (90, 3, 0),
        }

    keys = [Key(arm(78 + swing), rng.uniform(0.5, 0.8))]
    for _ in range(rng.integers(2, 5)):
        keys += [Key(arm(78 - swing), half_period), Key(arm(78 + swing), half_period)]
    return keys


def _selfie(rng: np.random.Generator) -> list[Key]:
    """Taking a selfie: the right arm raised in front of the face, held (with a small
    adjustment) for a random time, then lowered."""
    pose = {
        "elbow_right": (-7, 98, 30),
        "wrist_right": (0, 48, -5),
        "hand_right": (0, -32, 0),
        "neck": (0, 3, 0),
        "head": (0, -6, 8),
    }
    adjusted = {
        name: tuple(value + rng.normal(0.0, 4.0) for value in angles)
        for name, angles in pose.items()
    }
    hold = rng.uniform(0.5, 2.0)
    split = rng.uniform(0.3, 0.7)
    return [
        Key(pose, rng.uniform(0.7, 1.0), hold * split),
        Key(adjusted, rng.uniform(0.3, 0.5), hold * (1.0 - split)),
    ]


def _salute(rng: np.random.Generator) -> list[Key]:
    """Salute: the right hand's fingertips to the forehead, held, then lowered."""
    pose = {
        "elbow_right": (-61, 105, -39),
        "wrist_right": (0, 125, 0),
        "hand_right": (0, 2, 0),
        "neck": (0, -3, 0),
        "head": (0, -2, 0),
    }
    return [Key(pose, rng.uniform(0.6, 0.9), rng.uniform(0.4, 1.2))]


ACTION_SCRIPTS: dict[str, Callable[[np.random.Generator], list[Key]]] = {
    "A001": _drink,
    "A007": _throw,
    "A023": _wave,
    "A032": _selfie,
    "A038": _salute,
}
assert tuple(ACTION_SCRIPTS) == THESIS_ACTIONS

#: Secondary motion: amplitude (degrees) of the slow sway of the trunk and head bones,
#: made of two sinusoids per angle with frequencies in SWAY_HZ.
SWAY_DEG = {"spine_base": 0.3, "spine_mid": 0.4, "spine_shoulder": 0.4, "neck": 0.8, "head": 1.2}
SWAY_HZ = (0.1, 0.5)


# ---------------------------------------------------------------- performances


@dataclass(frozen=True)
class Performance:
    """One performance of an action, as all cameras of the setup see it.

    ``pose`` (T, 25, 3) swing-twist rotations and ``root`` (T, 3) spine_base positions in
    the performer's frame; the performer stands at ``position`` (3,) of the rig frame
    (origin on the floor where the cameras aim, camera 2 on its +z axis), turned by
    ``facing`` radians about the vertical. The action starts at frame ``idle_frames``.
    """

    pose: np.ndarray
    root: np.ndarray
    idle_frames: int
    sitting: bool
    left_handed: bool
    facing: float
    position: np.ndarray


def _pose_array(angles: Angles) -> np.ndarray:
    """A (25, 3) swing-twist pose from named joint angles (other bones at rest)."""
    pose = np.zeros((N_JOINTS, 3))
    for name, values in angles.items():
        pose[JOINT[name]] = joint_angles(name, *values)
    return pose


def _rest_pose(rng: np.random.Generator, sitting: bool) -> dict[str, tuple[float, ...]]:
    """This performance's rest pose (named angles), the scripted one slightly changed."""
    base = SITTING if sitting else STANDING
    return {
        name: tuple(value + rng.normal(0.0, REST_JITTER_DEG) for value in angles)
        for name, angles in base.items()
    }


def _key_pose(rest: Angles, key: Key, amplitude: float, rng: np.random.Generator) -> np.ndarray:
    """The (25, 3) pose of ``key``: its angles jittered, its excursion from rest scaled."""
    rest_pose = _pose_array(rest)
    angles = {
        name: tuple(value + rng.normal(0.0, KEY_JITTER_DEG) for value in values)
        for name, values in key.angles.items()
    }
    target = _pose_array({**rest, **angles})
    return rest_pose + amplitude * (target - rest_pose)


def _frame_budget(rng: np.random.Generator, action_frames: float) -> tuple[int, int, float]:
    """Idle lead-in, file length and time scale of the action so the file fits FRAME_RANGE.

    The lead-in and the idle tail are random; a long action first shortens the lead-in,
    then is played faster.
    """
    idle = int(rng.integers(IDLE_RANGE[0], IDLE_RANGE[1] + 1))
    tail = int(rng.integers(TAIL_RANGE[0], TAIL_RANGE[1] + 1))
    room = FRAME_RANGE[1] - TAIL_RANGE[0]
    idle = min(idle, max(IDLE_RANGE[0], room - int(np.ceil(action_frames))))
    scale = min(1.0, (room - idle) / action_frames)
    n_frames = idle + int(np.ceil(action_frames * scale)) + tail
    return idle, int(np.clip(n_frames, *FRAME_RANGE)), scale


def _schedule(keys: Sequence[Key], moves: np.ndarray, holds: np.ndarray) -> np.ndarray:
    """Start (frames after the lead-in) of each key's move: after the previous key's move
    and hold, less the part of the previous move that this one overlaps."""
    blends = np.array([key.blend for key in keys[1:]])
    steps = moves[:-1] + holds[:-1] - blends * moves[:-1]
    return np.concatenate([[0.0], np.cumsum(steps)])


def _timeline(
    rest: np.ndarray,
    poses: Sequence[np.ndarray],
    starts: np.ndarray,
    moves: np.ndarray,
    n_frames: int,
) -> np.ndarray:
    """Poses (T, 25, 3) at every frame: the rest pose plus each key's change, made by a
    minimum-jerk move of ``moves`` frames from ``starts`` on (overlapping moves add up,
    like the submovements of human reaching)."""
    changes = np.diff(np.stack([rest, *poses]), axis=0)
    t = np.arange(n_frames, dtype=np.float64)[:, None]
    progress = minimum_jerk((t - starts) / moves)
    return rest + np.einsum("tk,kjd->tjd", progress, changes)


def _sway(rng: np.random.Generator, n_frames: int) -> np.ndarray:
    """Small slow sway (T, 25, 3) of the trunk and head, as a person standing still has."""
    sway = np.zeros((n_frames, N_JOINTS, 3))
    t = np.arange(n_frames)[:, None, None] / FPS
    rows = [JOINT[name] for name in SWAY_DEG]
    amplitude = np.radians(list(SWAY_DEG.values()))[:, None] / np.sqrt(2.0)
    freq = rng.uniform(*SWAY_HZ, size=(2, len(rows), 3))
    phase = rng.uniform(0.0, 2.0 * np.pi, size=(2, len(rows), 3))
    waves = np.sin(2.0 * np.pi * freq[0] * t + phase[0]) + np.sin(
        2.0 * np.pi * freq[1] * t + phase[1]
    )
    sway[:, rows] = amplitude * waves
    return sway


def _root_height(body: Performer, rest: np.ndarray) -> float:
    """The spine_base height at which a standing performer's ankles are at ankle height."""
    positions, _ = forward_kinematics(body.offsets, rest[None], np.zeros((1, 3)))
    ankles = positions[0, [JOINT["ankle_left"], JOINT["ankle_right"]], 1]
    return body.ankle_height - float(ankles.min())


def script_performance(name: SampleName, *, seed: int) -> Performance:
    """The performance recorded in sample ``name`` (the same for all its cameras).

    Draws sitting and handedness, the tempo, amplitude and durations of the action's
    script, the idle lead-in and the performer's place in the room.
    """
    if name.action_id not in ACTION_SCRIPTS:
        raise ValueError(
            f"action {name.action_id} has no script; expected one of {list(ACTION_SCRIPTS)}"
        )
    rng = np.random.default_rng(
        [seed, _PERFORMANCE_STREAM, name.setup, name.performer, name.replication, name.action]
    )
    action = name.action_id
    sitting = bool(rng.random() < SITTING_RATE.get(action, DEFAULT_SITTING_RATE))
    left_handed = bool(rng.random() < LEFT_HANDED_RATE.get(action, 0.0))
    rest_angles = _rest_pose(rng, sitting)
    keys = [*ACTION_SCRIPTS[action](rng), Key({}, rng.uniform(*RETURN_SECONDS))]
    amplitude = rng.uniform(*AMPLITUDE_RANGE.get(action, DEFAULT_AMPLITUDE_RANGE))
    poses = [_key_pose(rest_angles, key, amplitude, rng) for key in keys]
    jitter = 1.0 + DURATION_JITTER * rng.uniform(-1.0, 1.0, size=(2, len(keys)))
    tempo = rng.uniform(*TEMPO_RANGE) * FPS
    moves = np.array([key.move for key in keys]) * tempo * jitter[0]
    holds = np.array([key.hold for key in keys]) * tempo * jitter[1]
    starts = _schedule(keys, moves, holds)
    idle, n_frames, scale = _frame_budget(rng, float(starts[-1] + moves[-1] + holds[-1]))
    rest = _pose_array(rest_angles)
    pose = _timeline(rest, poses, idle + starts * scale, moves * scale, n_frames)
    pose += _sway(rng, n_frames)
    if left_handed:
        pose = mirror_pose(pose)
        rest = mirror_pose(rest)
    body = make_performer(name.performer, seed=seed)
    height = rng.uniform(*SEAT_HEIGHT) if sitting else _root_height(body, rest)
    facing = np.radians(rng.uniform(-FACING_JITTER_DEG, FACING_JITTER_DEG))
    offset = rng.uniform(-STANDING_OFFSET, STANDING_OFFSET, size=2)
    return Performance(
        pose=pose,
        root=np.tile([0.0, height, 0.0], (n_frames, 1)),
        idle_frames=idle,
        sitting=sitting,
        left_handed=left_handed,
        facing=float(facing),
        position=np.array([offset[0], 0.0, offset[1]]),
    )


# ---------------------------------------------------------------- cameras


@dataclass(frozen=True)
class Camera:
    """A Kinect in the rig frame: ``rotation`` rows are its x, y, z axes, ``position`` (m)."""

    rotation: np.ndarray
    position: np.ndarray


def make_camera(setup: int, camera: int, *, seed: int) -> Camera:
    """Camera ``camera`` of setup ``setup``.

    As in NTU, a setup fixes the cameras' distance (2.5-4 m) and height (0.8-1.2 m) for
    all three views; each camera deviates a little and has a small tilt.
    """
    if camera not in CAMERA_VIEW_DEG:
        raise ValueError(f"camera must be one of {sorted(CAMERA_VIEW_DEG)}, got {camera}")
    rig = np.random.default_rng([seed, _SETUP_STREAM, setup])
    distance, height = rig.uniform(*CAMERA_DISTANCE), rig.uniform(*CAMERA_HEIGHT)
    rng = np.random.default_rng([seed, _CAMERA_STREAM, setup, camera])
    distance += rng.normal(0.0, CAMERA_DEVIATION[0])
    height += rng.normal(0.0, CAMERA_DEVIATION[1])
    view = np.radians(CAMERA_VIEW_DEG[camera] + rng.normal(0.0, VIEW_JITTER_DEG))
    heading = view + np.pi + np.radians(rng.normal(0.0, AIM_JITTER_DEG))
    tilt = np.radians(rng.uniform(-CAMERA_TILT_DEG, CAMERA_TILT_DEG))
    forward = np.array(
        [np.cos(tilt) * np.sin(heading), np.sin(tilt), np.cos(tilt) * np.cos(heading)]
    )
    x_axis = np.cross([0.0, 1.0, 0.0], forward)
    x_axis /= np.linalg.norm(x_axis)
    position = np.array([distance * np.sin(view), height, distance * np.cos(view)])
    return Camera(np.stack([x_axis, np.cross(forward, x_axis), forward]), position)


def _project(joints: np.ndarray) -> np.ndarray:
    """depthX, depthY, colorX, colorY (..., 4) of camera-space points (pinhole models)."""
    x, y = joints[..., 0], joints[..., 1]
    z = np.maximum(joints[..., 2], 0.1)
    columns = []
    for (focal, cx, cy), shift in ((DEPTH_CAMERA, 0.0), (COLOR_CAMERA, COLOR_BASELINE)):
        columns += [cx + focal * (x + shift) / z, cy - focal * y / z]
    return np.stack(columns, axis=-1)


def _quaternions(matrices: np.ndarray) -> np.ndarray:
    """Unit quaternions (w, x, y, z) with w >= 0 of rotation matrices (..., 3, 3).

    Each row of ``candidates`` is the quaternion times 4 of one of its components; the
    row of the largest component is the well-conditioned one (Shepperd's method).
    """
    m = matrices
    m00, m11, m22 = m[..., 0, 0], m[..., 1, 1], m[..., 2, 2]
    sx, sy, sz = (
        m[..., 2, 1] + m[..., 1, 2],
        m[..., 0, 2] + m[..., 2, 0],
        m[..., 1, 0] + m[..., 0, 1],
    )
    dx, dy, dz = (
        m[..., 2, 1] - m[..., 1, 2],
        m[..., 0, 2] - m[..., 2, 0],
        m[..., 1, 0] - m[..., 0, 1],
    )
    candidates = np.stack(
        [
            np.stack([1.0 + m00 + m11 + m22, dx, dy, dz], axis=-1),
            np.stack([dx, 1.0 + m00 - m11 - m22, sz, sy], axis=-1),
            np.stack([dy, sz, 1.0 - m00 + m11 - m22, sx], axis=-1),
            np.stack([dz, sy, sx, 1.0 - m00 - m11 + m22], axis=-1),
        ],
        axis=-2,
    )
    best = np.argmax(np.diagonal(candidates, axis1=-2, axis2=-1), axis=-1)
    q = np.take_along_axis(candidates, best[..., None, None], axis=-2)[..., 0, :]
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    return np.where(q[..., :1] < 0.0, -q, q)


# ---------------------------------------------------------------- recording


@dataclass(frozen=True)
class Recording:
    """A performance as one camera sees it before sensor noise: camera-space ``joints``
    (T, 25, 3) and bone ``rotations`` (T, 25, 3, 3), the joint ``positions`` (T, 25, 3) in
    the performer's frame, the ``performance`` and the ``performer``."""

    joints: np.ndarray
    positions: np.ndarray
    rotations: np.ndarray
    performance: Performance
    performer: Performer


def record(name: SampleName, *, seed: int) -> Recording:
    """Sample ``name`` as camera ``name.camera`` records it, without noise (exact FK)."""
    performance = script_performance(name, seed=seed)
    performer = make_performer(name.performer, seed=seed)
    camera = make_camera(name.setup, name.camera, seed=seed)
    positions, rotations = forward_kinematics(performer.offsets, performance.pose, performance.root)
    to_camera = camera.rotation @ _rot_y(performance.facing)
    origin = camera.rotation @ (performance.position - camera.position)
    joints = positions @ to_camera.T + origin
    return Recording(
        joints=joints,
        positions=positions,
        rotations=to_camera @ rotations,
        performance=performance,
        performer=performer,
    )


def clean_joints(name: SampleName, *, seed: int) -> np.ndarray:
    """Noise-free camera-space joints (T, 25, 3) of sample ``name``: the FK output that
    :func:`generate_sample` adds sensor noise and faults to."""
    return record(name, seed=seed).joints


# ---------------------------------------------------------------- sensor


def _ar1(white: np.ndarray, rho: float) -> np.ndarray:
    """A stationary unit-variance AR(1) process along axis 0 driven by ``white`` noise."""
    out = np.empty_like(white)
    out[0] = white[0]
    gain = np.sqrt(1.0 - rho**2)
    for t in range(1, len(white)):
        out[t] = rho * out[t - 1] + gain * white[t]
    return out


def _smooth_noise(rng: np.random.Generator, shape: tuple[int, ...], rho: float) -> np.ndarray:
    """Unit-variance noise of ``shape``, smooth along axis 0 (two cascaded AR(1) filters,
    run in for NOISE_BURN_IN steps so that the first frames are as noisy as the rest)."""
    white = rng.standard_normal((shape[0] + NOISE_BURN_IN, *shape[1:]))
    noise = _ar1(_ar1(white, rho), rho)[NOISE_BURN_IN:]
    return noise / np.sqrt((1.0 + rho**2) / (1.0 - rho**2))


def _jitter(rng: np.random.Generator, n_frames: int) -> np.ndarray:
    """Kinect-like joint jitter (T, 25, 3) in metres: a few mm, correlated in time."""
    return _smooth_noise(rng, (n_frames, N_JOINTS, 3), JITTER_RHO) * np.array(JITTER_STD)


def _ramp(length: int, ramp: int) -> np.ndarray:
    """(length,) weights rising from 0 to 1 over ``ramp`` frames and falling at the end."""
    t = np.arange(1, length + 1)
    return minimum_jerk(np.minimum(t, length + 1 - t) / (ramp + 1.0))


def _infer_joints(rng: np.random.Generator, joints: np.ndarray, tracking: np.ndarray) -> None:
    """Mark a few short episodes of joints (mostly hands, wrists, feet) as inferred
    (trackingState 1) and move them a few cm off, in place, as the Kinect does."""
    n_frames = len(joints)
    weights = np.array([weight for _, weight in INFERRED_GROUPS])
    for _ in range(rng.poisson(INFERRED_EPISODES)):
        group = INFERRED_GROUPS[rng.choice(len(weights), p=weights / weights.sum())][0]
        length = int(min(rng.integers(*INFERRED_LENGTH, endpoint=True), n_frames))
        start = int(rng.integers(0, n_frames - length + 1))
        error = rng.normal(0.0, INFERRED_ERROR_STD, size=3)
        error = error + 0.3 * INFERRED_ERROR_STD * _smooth_noise(rng, (length, 3), 0.9)
        error *= _ramp(length, INFERRED_RAMP)[:, None]
        frames, idx = slice(start, start + length), [JOINT[name] for name in group]
        joints[frames, idx] += error[:, None, :]
        tracking[frames, idx] = INFERRED


def _hand_track(rng: np.random.Generator, n_frames: int) -> np.ndarray:
    """(T, 2) handConfidence and handState of one hand: random states held for stretches."""
    out = np.empty((n_frames, 2))
    start = 0
    while start < n_frames:
        stop = start + int(rng.integers(*HAND_STRETCH, endpoint=True))
        state = rng.choice(len(HAND_STATE_P), p=HAND_STATE_P)
        out[start:stop] = [float(state >= 2 and rng.random() < HAND_CONFIDENCE), state]
        start = stop
    return out


def _body_info(rng: np.random.Generator, recording: Recording) -> np.ndarray:
    """The (T, 9) body-line fields: clipedEdges 0, hand confidences/states, isResticted 0,
    leanX/leanY from the trunk's tilt, trackingState 2."""
    positions = recording.positions
    trunk = positions[:, JOINT["spine_shoulder"]] - positions[:, 0]
    trunk /= np.linalg.norm(trunk, axis=1, keepdims=True)
    n_frames = len(trunk)
    lean = LEAN_GAIN * np.stack([-trunk[:, 0], trunk[:, 2]], axis=1)
    lean = np.clip(lean + LEAN_NOISE * _smooth_noise(rng, (n_frames, 2), 0.9), -1.0, 1.0)
    zeros, tracked = np.zeros((n_frames, 1)), np.full((n_frames, 1), TRACKED)
    left, right = _hand_track(rng, n_frames), _hand_track(rng, n_frames)
    return np.hstack([zeros, left, right, zeros, lean, tracked])


def round_significant(values: np.ndarray, digits: int = SIGNIFICANT_DIGITS) -> np.ndarray:
    """``values`` rounded to ``digits`` significant digits, as Kinect files print them.

    The result is the float nearest to the rounded decimal, so that it prints short.
    """
    values = np.asarray(values, dtype=np.float64)
    magnitude = np.abs(values)
    small = magnitude < 1e-15
    exponent = np.floor(np.log10(np.where(small, 1.0, magnitude)))
    scale = 10.0 ** np.clip(digits - 1 - exponent, 0, 22)
    return np.where(small, 0.0, np.rint(values * scale) / scale)


def _body(
    body_id: int,
    frames: np.ndarray,
    joints: np.ndarray,
    tracking: np.ndarray,
    info: np.ndarray,
    orientations: np.ndarray,
) -> Body:
    """A :class:`Body` with the projections filled in and every number rounded like Kinect
    output; joints at exactly (0, 0, 0) (lost by the sensor) get zero extras."""
    lost = ~joints.any(axis=-1)
    extra = np.concatenate([_project(joints), orientations], axis=-1)
    extra[lost] = 0.0
    return Body(
        body_id=body_id,
        frames=frames,
        joints=round_significant(joints),
        tracking=tracking.astype(np.int8),
        info=round_significant(info),
        joint_extra=round_significant(extra),
    )


# ---------------------------------------------------------------- faults


def _choose_fault(rng: np.random.Generator, fault_rate: float) -> str:
    """Each fault strikes with probability ``fault_rate``; of several, one is kept."""
    hits = np.flatnonzero(rng.random(len(FAULTS)) < fault_rate)
    return FAULTS[int(rng.choice(hits))] if len(hits) else "none"


def _gaps(
    rng: np.random.Generator, n_frames: int, count: int, length: tuple[int, int], margin: int
) -> np.ndarray:
    """A (T,) mask that is False in ``count`` random gaps of ``length`` frames (at least
    ``margin`` frames from either end)."""
    present = np.ones(n_frames, dtype=bool)
    for _ in range(count):
        size = int(rng.integers(*length, endpoint=True))
        start = int(rng.integers(margin, max(margin, n_frames - size - margin) + 1))
        present[start : start + size] = False
    return present


def _occlude(rng: np.random.Generator, joints: np.ndarray, tracking: np.ndarray) -> None:
    """Lose many joints (state 0) over most frames, in place: an occluded performer.

    Like the Kinect, lost joints are written either as zeros or as garbage positions.
    """
    n_frames = len(joints)
    weights = np.ones(N_JOINTS)
    for part, weight in OCCLUSION_WEIGHTS.items():
        weights[[JOINT[name] for name in JOINT_NAMES if part in name]] *= weight
    count = int(rng.integers(*OCCLUDED_JOINTS, endpoint=True))
    lost = rng.choice(N_JOINTS, size=count, replace=False, p=weights / weights.sum())
    length = int(rng.integers(int(np.ceil(OCCLUDED_FRACTION * n_frames)), n_frames + 1))
    start = int(rng.integers(0, n_frames - length + 1))
    frames = slice(start, start + length)
    tracking[frames, lost] = NOT_TRACKED
    if rng.random() < 0.5:
        joints[frames, lost] = 0.0
    else:
        garbage = rng.normal(0.0, OCCLUDED_GARBAGE_STD, size=(length, count, 3))
        joints[frames, lost] = joints[frames, :1] + garbage


def _furniture(rng: np.random.Generator, n_frames: int, performer_id: int) -> Body:
    """A piece of furniture taken for a body: a different bodyID, joints spread widely in x
    and little in y, static but for a little jitter, present in most frames."""
    centre = np.array([rng.uniform(*axis) for axis in FURNITURE_CENTRE])
    half = np.array(
        [
            rng.uniform(*FURNITURE_WIDTH) / 2.0,
            rng.uniform(*FURNITURE_HALF_HEIGHT),
            rng.uniform(*FURNITURE_DEPTH) / 2.0,
        ]
    )
    layout = centre + rng.uniform(-1.0, 1.0, size=(N_JOINTS, 3)) * half
    present = _gaps(rng, n_frames, int(rng.integers(0, 3)), (3, max(3, n_frames // 6)), 0)
    frames = np.flatnonzero(present)
    joints = layout + FURNITURE_JITTER * _smooth_noise(rng, (len(frames), N_JOINTS, 3), JITTER_RHO)
    states = rng.choice(len(FURNITURE_STATE_P), size=N_JOINTS, p=FURNITURE_STATE_P)
    info = np.zeros((len(frames), 9))
    info[:, 8] = TRACKED
    identity = np.broadcast_to([1.0, 0.0, 0.0, 0.0], (len(frames), N_JOINTS, 4))
    furniture_id = performer_id + int(rng.integers(1, 300))
    return _body(furniture_id, frames, joints, np.tile(states, (len(frames), 1)), info, identity)


# ---------------------------------------------------------------- samples


def _sample_rng(name: SampleName, *tags: int, seed: int) -> np.random.Generator:
    """The generator of one sample (and of one of its ``tags`` streams)."""
    parts = [name.setup, name.camera, name.performer, name.replication, name.action]
    return np.random.default_rng([seed, *tags, *parts])


def generate_sample(
    name: SampleName, *, seed: int, fault_rate: float = 0.03
) -> tuple[SkeletonFile, dict]:
    """The skeleton file of sample ``name`` and its manifest row (see :func:`generate_dataset`).

    Adds Kinect jitter and inferred joints to :func:`record`'s exact FK, fills the body
    line and the projections, and injects a fault with probability ``fault_rate`` per
    kind; a "truncated" file is returned whole (:func:`generate_dataset` cuts it).
    """
    recording = record(name, seed=seed)
    performance = recording.performance
    n_frames = len(recording.joints)
    rng = _sample_rng(name, seed=seed)
    faults = _sample_rng(name, _FAULT_STREAM, seed=seed)
    fault = _choose_fault(faults, fault_rate)

    joints = recording.joints + _jitter(rng, n_frames)
    tracking = np.full((n_frames, N_JOINTS), TRACKED, dtype=np.int8)
    _infer_joints(rng, joints, tracking)
    info = _body_info(rng, recording)
    orientations = _quaternions(recording.rotations)
    body_id = BODY_ID_BASE + int(rng.integers(0, BODY_ID_SPREAD))
    frames = np.arange(n_frames)
    if fault == "occluded":
        _occlude(faults, joints, tracking)
    if fault == "dropout":
        gaps = int(faults.integers(*DROPOUT_GAPS, endpoint=True))
        frames = np.flatnonzero(_gaps(faults, n_frames, gaps, DROPOUT_LENGTH, 5))
    body = _body(
        body_id, frames, joints[frames], tracking[frames], info[frames], orientations[frames]
    )
    bodies = [] if fault == "no_skeleton" else [body]
    if fault == "furniture":
        bodies.append(_furniture(faults, n_frames, body_id))
    row = {
        "sample_id": str(name),
        "setup": name.setup,
        "camera": name.camera,
        "performer": name.performer,
        "replication": name.replication,
        "action": name.action_id,
        "n_frames": n_frames,
        "idle_frames": performance.idle_frames,
        "sitting": performance.sitting,
        "left_handed": performance.left_handed,
        "fault": fault,
        "performer_height": recording.performer.height,
    }
    return SkeletonFile(n_frames, bodies), row


# ---------------------------------------------------------------- data set


def setup_of(performer: int) -> int:
    """The NTU setup (1..17) in which performer ``performer`` is recorded."""
    return 1 + (performer - 1) % N_SETUPS


def sample_grid(
    *,
    seed: int,
    n_performers: int,
    n_replications: int,
    cameras: Sequence[int],
    actions: Sequence[str],
    keep_fraction: float,
) -> list[SampleName]:
    """The sample names of the data set, sorted: the full grid of performers, cameras,
    replications and actions, each kept with probability ``keep_fraction``."""
    names = []
    for performer in range(1, n_performers + 1):
        for camera in cameras:
            for replication in range(1, n_replications + 1):
                for action in actions:
                    name = SampleName(
                        setup_of(performer), camera, performer, replication, int(action[1:])
                    )
                    if _sample_rng(name, _KEEP_STREAM, seed=seed).random() < keep_fraction:
                        names.append(name)
    return sorted(names, key=str)


def truncate_file(path: Path, rng: np.random.Generator) -> None:
    """Cut the file at ``path`` in the middle of a joint line in its middle part, as an
    interrupted copy leaves a file."""
    data = path.read_bytes()
    lines = data.split(b"\r\n")
    starts = np.concatenate([[0], np.cumsum([len(line) + 2 for line in lines])])
    joint_lines = [i for i, line in enumerate(lines) if line.count(b" ") == 11]
    middle = joint_lines[len(joint_lines) // 5 : 4 * len(joint_lines) // 5] or joint_lines
    if not middle:
        path.write_bytes(data[: len(data) // 2])
        return
    line = int(middle[rng.integers(len(middle))])
    cut = int(starts[line]) + lines[line].index(b" ", lines[line].index(b" ") + 1)
    path.write_bytes(data[:cut])


def _write_sample(name: SampleName, *, out_dir: Path, seed: int, fault_rate: float) -> dict:
    """Generate and write one file; returns its manifest row."""
    skeleton, row = generate_sample(name, seed=seed, fault_rate=fault_rate)
    path = out_dir / f"{name}.skeleton"
    write_skeleton(path, skeleton)
    if row["fault"] == "truncated":
        truncate_file(path, _sample_rng(name, _TRUNCATE_STREAM, seed=seed))
    return row


def _run(task: Callable[[SampleName], dict], names: list[SampleName], workers: int) -> Iterator:
    """``task`` over ``names`` in order, in a process pool when ``workers`` > 1."""
    if workers == 1:
        yield from map(task, names)
        return
    with ProcessPoolExecutor(max_workers=workers) as pool:
        yield from pool.map(task, names, chunksize=8)


def write_missing_list(path: Path, sample_ids: Sequence[str]) -> None:
    """The release's samples_with_missing_skeletons.txt: 3 header lines, one name a line."""
    path.write_bytes("".join(f"{line}\r\n" for line in (*MISSING_HEADER, *sample_ids)).encode())


def _check_arguments(
    seed: int,
    n_performers: int,
    n_replications: int,
    cameras: Sequence[int],
    actions: Sequence[str],
    keep_fraction: float,
    fault_rate: float,
    workers: int,
) -> None:
    """ValueError naming the first argument of :func:`generate_dataset` that is not allowed."""

    def is_int(value: object) -> bool:
        return isinstance(value, int | np.integer) and not isinstance(value, bool)

    if not is_int(seed) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    for label, value in (("n_performers", n_performers), ("n_replications", n_replications)):
        if not is_int(value) or not 1 <= value <= MAX_ID:
            raise ValueError(f"{label} must be an integer in 1..{MAX_ID}, got {value!r}")
    if not cameras or len(set(cameras)) != len(cameras) or set(cameras) - set(CAMERA_VIEW_DEG):
        raise ValueError(
            f"cameras must be distinct camera ids out of {sorted(CAMERA_VIEW_DEG)}, got {cameras!r}"
        )
    if not actions or len(set(actions)) != len(actions) or set(actions) - set(ACTION_SCRIPTS):
        raise ValueError(
            f"actions must be distinct action ids out of {list(ACTION_SCRIPTS)} (the scripted"
            f" thesis actions), got {actions!r}"
        )
    if not 0.0 < keep_fraction <= 1.0:
        raise ValueError(f"keep_fraction must be in (0, 1], got {keep_fraction!r}")
    if not 0.0 <= fault_rate <= 0.5:
        raise ValueError(f"fault_rate must be in [0, 0.5], got {fault_rate!r}")
    if not is_int(workers) or workers < 1:
        raise ValueError(f"workers must be a positive integer, got {workers!r}")


def generate_dataset(
    out_dir: str | Path,
    *,
    seed: int,
    n_performers: int = 40,
    n_replications: int = 2,
    cameras: Sequence[int] = (1, 2, 3),
    actions: Sequence[str] = THESIS_ACTIONS,
    keep_fraction: float = 0.85,
    fault_rate: float = 0.03,
    workers: int = 1,
    progress: bool | None = None,
) -> pd.DataFrame:
    """Write the synthetic data set to ``out_dir`` and return its manifest.

    Writes ``<SsssCcccPpppRrrrAaaa>.skeleton`` for every sample of :func:`sample_grid`,
    ``samples_with_missing_skeletons.txt`` (the files whose every frame has no body, in
    the release's format) and ``manifest.parquet``, the ground truth with one row per
    file: sample_id, setup, camera, performer, replication, action (``"A001"``),
    n_frames, idle_frames (the frame where the action starts), sitting, left_handed,
    fault (``"none"`` or one of :data:`FAULTS`) and performer_height (m). The files do
    not depend on ``workers`` (> 1: a process pool); ``progress`` shows a tqdm bar
    (None: only when stderr is a terminal).
    """
    _check_arguments(
        seed, n_performers, n_replications, cameras, actions, keep_fraction, fault_rate, workers
    )
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    names = sample_grid(
        seed=seed,
        n_performers=n_performers,
        n_replications=n_replications,
        cameras=cameras,
        actions=actions,
        keep_fraction=keep_fraction,
    )
    task = partial(_write_sample, out_dir=out, seed=seed, fault_rate=fault_rate)
    show = sys.stderr.isatty() if progress is None else progress
    rows = list(
        tqdm(_run(task, names, workers), total=len(names), disable=not show, desc="synthesize")
    )
    manifest = pd.DataFrame(rows, columns=list(MANIFEST_DTYPES)).astype(MANIFEST_DTYPES)
    missing = manifest.loc[manifest["fault"] == "no_skeleton", "sample_id"]
    write_missing_list(out / MISSING_LIST, list(missing))
    manifest.to_parquet(out / MANIFEST, index=False)
    return manifest
