"""The Kinect v2 sensor model: what the SDK reports of a performer's exact joints.

The Kinect v2 body tracker estimates every joint from each depth frame on its own
(per-pixel body-part classification, Shotton et al. 2013) and smooths little, which shows
in real NTU RGB-D skeletons (the statistics of :mod:`aepromp.realism`, the config's
``realism.reference``) as

- joint noise that is close to white from frame to frame, largest at the extremities
  (hands, hand tips, thumbs, feet: small, fast and often occluded) and smallest at the
  torso, and growing with the distance to the sensor (a roughly constant error in
  depth-image pixels is an error in metres proportional to the depth); for Kinect v2 joint
  and bone-length errors against motion capture see Wang et al. 2015, "Evaluation of pose
  tracking accuracy in the first and second generations of Microsoft Kinect";
- bone lengths that vary by about 10 % within a recording, because nothing ties the joints
  together: modelled as a slow offset of every joint (smooth over a few tenths of a second,
  like the pose-dependent errors it stands for), so that it moves the bone lengths without
  adding frame-to-frame jitter;
- hand "flips": a few short bursts per file in which a hand's joints jump by several cm
  for a few frames (the tracker mistakes the hand's orientation or loses it to the body);
- joints that the tracker infers (tracking state 1) for a while, with a larger error.

The constants below are chosen so that the statistics of :mod:`aepromp.realism` of the
default data set fall in the middle of the real ranges (per-action medians: bone-length std
12 mm, CV 0.12, jitter 1.4-1.7 mm, hand jitter 10-13 mm, acceleration 3.4-3.7 m/s^2).
Alongside come the body line's fields (hand states, lean) and the rounding of the file.
"""

from __future__ import annotations

import numpy as np

from ..ntu import Body
from ..skeleton import INFERRED, JOINT, JOINT_NAMES, N_JOINTS, TRACKED
from .cameras import Recording, project
from .kinematics import minimum_jerk
from .performances import FPS

# ---------------------------------------------------------------- constants: joint noise

#: Kinect noise per joint (both sides alike), per-axis standard deviations in mm:
#: ``(white, offset)``. ``white`` is the frame-to-frame noise at REFERENCE_DEPTH: it sets
#: the jitter and acceleration statistics (white noise of sigma per axis has a median jitter
#: of 1.38 sigma and a median acceleration of 3390 sigma per s^2); the 4.5-6.5 mm of the
#: hands and hand tips give them about 11 mm of jitter (real: 7-18 mm). ``offset`` is the
#: size of the slow per-joint offset that sets the bone-length variation. Torso joints are
#: the steadiest; the hands, hand tips, thumbs and feet the worst.
JOINT_NOISE_MM: dict[str, tuple[float, float]] = {
    "spine_base": (0.3, 7.0),
    "spine_mid": (0.3, 7.0),
    "spine_shoulder": (0.3, 7.0),
    "neck": (0.4, 8.0),
    "head": (0.5, 10.0),
    "shoulder": (0.5, 10.0),
    "elbow": (0.7, 12.0),
    "wrist": (0.9, 12.0),
    "hand": (4.5, 10.0),
    "hand_tip": (6.5, 10.0),
    "thumb": (3.0, 10.0),
    "hip": (0.4, 8.0),
    "knee": (0.7, 12.0),
    "ankle": (0.9, 12.0),
    "foot": (1.5, 12.0),
}
#: Depth (m) at which the white noise has the JOINT_NOISE_MM size; it scales in
#: proportion to each joint's depth (NTU's performers stand 2.5-4.5 m from a camera).
REFERENCE_DEPTH = 3.0
#: Relative size of the noise along the camera's x, y and z axes: the depth of a joint
#: centre, hidden behind the body's surface, is the hardest to estimate.
AXIS_GAIN = (1.0, 1.0, 1.5)
#: Time scale (frames, standard deviation of the Gaussian smoothing kernel) of the slow
#: per-joint offsets: half a second, short against a file (2-5 s) so that the bones vary
#: within it, long against the 5-frame window of the jitter statistic, and slow enough
#: that a performer standing still stays below the idle trim's speed threshold.
OFFSET_FRAMES = 15.0

# ---------------------------------------------------------------- constants: hand flips

#: Mean number of flips per hand and second, their length (frames) and size (m): the
#: hand, hand tip and thumb of the hand jump together by one random displacement.
HAND_FLIP_RATE = 0.6
HAND_FLIP_FRAMES = (2, 6)
HAND_FLIP_SIZE = (0.02, 0.06)
HAND_FLIP_JOINTS = ("hand", "hand_tip", "thumb")

# ---------------------------------------------------------------- constants: inferred joints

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
#: Time scale (frames, Gaussian kernel standard deviation) of the slow random wobble of an
#: inferred joint's error, of the lean values and of a piece of furniture's "joints".
WOBBLE_FRAMES = 5.0

# ---------------------------------------------------------------- constants: body line, file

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


def _per_joint(column: int) -> np.ndarray:
    """(25,) column ``column`` of JOINT_NOISE_MM for every joint, in metres."""
    names = [name.removesuffix("_left").removesuffix("_right") for name in JOINT_NAMES]
    return np.array([JOINT_NOISE_MM[name][column] for name in names]) / 1000.0


_WHITE_STD, _OFFSET_STD = _per_joint(0), _per_joint(1)


# ---------------------------------------------------------------- noise processes


def smooth_noise(rng: np.random.Generator, shape: tuple[int, ...], frames: float) -> np.ndarray:
    """Unit-variance Gaussian noise of ``shape``, smooth along axis 0: white noise convolved
    with a Gaussian kernel of standard deviation ``frames`` (the first frames as smooth and
    as large as the rest)."""
    half = int(np.ceil(3.0 * frames))
    kernel = np.exp(-0.5 * (np.arange(-half, half + 1) / frames) ** 2)
    kernel /= np.sqrt(np.sum(kernel**2))
    white = rng.standard_normal((shape[0] + 2 * half, *shape[1:]))
    return np.lib.stride_tricks.sliding_window_view(white, len(kernel), axis=0) @ kernel


def white_noise(rng: np.random.Generator, joints: np.ndarray) -> np.ndarray:
    """Frame-to-frame joint noise (T, 25, 3) in metres, independent per frame, joint and axis,
    of the joint's JOINT_NOISE_MM size scaled by its depth over REFERENCE_DEPTH."""
    depth = np.maximum(joints[..., 2:], 0.0) / REFERENCE_DEPTH
    std = _WHITE_STD[:, None] * np.array(AXIS_GAIN) * depth
    return std * rng.standard_normal(joints.shape)


def joint_offsets(rng: np.random.Generator, n_frames: int) -> np.ndarray:
    """Slow per-joint offsets (T, 25, 3) in metres: smooth over OFFSET_FRAMES, of the
    joint's JOINT_NOISE_MM offset size; they make the bone lengths vary."""
    noise = smooth_noise(rng, (n_frames, N_JOINTS, 3), OFFSET_FRAMES)
    return noise * _OFFSET_STD[:, None] * np.array(AXIS_GAIN)


def hand_flips(rng: np.random.Generator, n_frames: int) -> np.ndarray:
    """Displacements (T, 25, 3) in metres of the hand flips: per hand a Poisson number of
    bursts (HAND_FLIP_RATE per second) in which its HAND_FLIP_JOINTS jump together."""
    flips = np.zeros((n_frames, N_JOINTS, 3))
    for side in ("left", "right"):
        joints = [JOINT[f"{name}_{side}"] for name in HAND_FLIP_JOINTS]
        for _ in range(rng.poisson(HAND_FLIP_RATE * n_frames / FPS)):
            length = int(rng.integers(*HAND_FLIP_FRAMES, endpoint=True))
            start = int(rng.integers(0, max(1, n_frames - length + 1)))
            direction = rng.standard_normal(3)
            jump = rng.uniform(*HAND_FLIP_SIZE) * direction / np.linalg.norm(direction)
            flips[start : start + length, joints] += jump
    return flips


def sensor_joints(rng: np.random.Generator, joints: np.ndarray) -> np.ndarray:
    """The Kinect's estimate (T, 25, 3) of the exact camera-space ``joints``: white noise,
    slow joint offsets and hand flips added (inferred joints: :func:`infer_joints`)."""
    n_frames = len(joints)
    return (
        joints + white_noise(rng, joints) + joint_offsets(rng, n_frames) + hand_flips(rng, n_frames)
    )


def _ramp(length: int, ramp: int) -> np.ndarray:
    """(length,) weights rising from 0 to 1 over ``ramp`` frames and falling at the end."""
    t = np.arange(1, length + 1)
    return minimum_jerk(np.minimum(t, length + 1 - t) / (ramp + 1.0))


def infer_joints(rng: np.random.Generator, joints: np.ndarray, tracking: np.ndarray) -> None:
    """Mark a few short episodes of joints (mostly hands, wrists, feet) as inferred
    (trackingState 1) and move them a few cm off, in place, as the Kinect does."""
    n_frames = len(joints)
    weights = np.array([weight for _, weight in INFERRED_GROUPS])
    for _ in range(rng.poisson(INFERRED_EPISODES)):
        group = INFERRED_GROUPS[rng.choice(len(weights), p=weights / weights.sum())][0]
        length = int(min(rng.integers(*INFERRED_LENGTH, endpoint=True), n_frames))
        start = int(rng.integers(0, n_frames - length + 1))
        error = rng.normal(0.0, INFERRED_ERROR_STD, size=3)
        error = error + 0.3 * INFERRED_ERROR_STD * smooth_noise(rng, (length, 3), WOBBLE_FRAMES)
        error *= _ramp(length, INFERRED_RAMP)[:, None]
        frames, idx = slice(start, start + length), [JOINT[name] for name in group]
        joints[frames, idx] += error[:, None, :]
        tracking[frames, idx] = INFERRED


# ---------------------------------------------------------------- body line and file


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


def body_info(rng: np.random.Generator, recording: Recording) -> np.ndarray:
    """The (T, 9) body-line fields: clipedEdges 0, hand confidences/states, isResticted 0,
    leanX/leanY from the trunk's tilt, trackingState 2."""
    positions = recording.positions
    trunk = positions[:, JOINT["spine_shoulder"]] - positions[:, 0]
    trunk /= np.linalg.norm(trunk, axis=1, keepdims=True)
    n_frames = len(trunk)
    lean = LEAN_GAIN * np.stack([-trunk[:, 0], trunk[:, 2]], axis=1)
    lean = np.clip(lean + LEAN_NOISE * smooth_noise(rng, (n_frames, 2), WOBBLE_FRAMES), -1.0, 1.0)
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


def kinect_body(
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
    extra = np.concatenate([project(joints), orientations], axis=-1)
    extra[lost] = 0.0
    return Body(
        body_id=body_id,
        frames=frames,
        joints=round_significant(joints),
        tracking=tracking.astype(np.int8),
        info=round_significant(info),
        joint_extra=round_significant(extra),
    )
