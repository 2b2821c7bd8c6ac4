"""Performances: an action script played by one performer, as all cameras of a setup see it.

After an idle lead-in, the script's keys follow each other with random tempo, amplitude
and durations, with a little torso and head sway throughout; some performances are done
sitting, some throws and drinks left-handed (mirrored).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..ntu import SampleName
from ..skeleton import JOINT, N_JOINTS
from .kinematics import forward_kinematics, minimum_jerk, mirror_pose
from .performers import Performer, make_performer
from .scripts import ACTION_SCRIPTS, SITTING, STANDING, Angles, Key, pose_array
from .streams import PERFORMANCE_STREAM

#: Frame rate (Hz) of the Kinect v2 recordings.
FPS = 30.0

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
#: Pelvis (spine_base) height range when sitting on a chair (m).
SEAT_HEIGHT = (0.43, 0.50)
#: The performer faces camera 2 up to this yaw (degrees) and stands this far (m) off the
#: point the cameras aim at.
FACING_JITTER_DEG = 12.0
STANDING_OFFSET = 0.25
#: Secondary motion: amplitude (degrees) of the slow sway of the trunk and head bones,
#: made of two sinusoids per angle with frequencies in SWAY_HZ.
SWAY_DEG = {"spine_base": 0.3, "spine_mid": 0.4, "spine_shoulder": 0.4, "neck": 0.8, "head": 1.2}
SWAY_HZ = (0.1, 0.5)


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


def _rest_pose(rng: np.random.Generator, sitting: bool) -> dict[str, tuple[float, ...]]:
    """This performance's rest pose (named angles), the scripted one slightly changed."""
    base = SITTING if sitting else STANDING
    return {
        name: tuple(value + rng.normal(0.0, REST_JITTER_DEG) for value in angles)
        for name, angles in base.items()
    }


def _key_pose(rest: Angles, key: Key, amplitude: float, rng: np.random.Generator) -> np.ndarray:
    """The (25, 3) pose of ``key``: its angles jittered, its excursion from rest scaled."""
    rest_pose = pose_array(rest)
    angles = {
        name: tuple(value + rng.normal(0.0, KEY_JITTER_DEG) for value in values)
        for name, values in key.angles.items()
    }
    target = pose_array({**rest, **angles})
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
        [seed, PERFORMANCE_STREAM, name.setup, name.performer, name.replication, name.action]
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
    rest = pose_array(rest_angles)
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
