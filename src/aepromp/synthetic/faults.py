"""Faults of the real NTU RGB-D files: no skeleton, body dropouts, furniture taken for a
body, truncated files, occluded performers.

Each sample draws its fault from its own stream, so that the performer's data do not change
with the fault rate.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..ntu import Body
from ..skeleton import JOINT, JOINT_NAMES, N_JOINTS, NOT_TRACKED, TRACKED
from .sensor import WOBBLE_FRAMES, kinect_body, smooth_noise

FAULTS: tuple[str, ...] = ("no_skeleton", "dropout", "furniture", "truncated", "occluded")
#: Body dropouts: number of gaps and gap length (frames).
DROPOUT_GAPS = (1, 3)
DROPOUT_LENGTH = (2, 6)
#: Furniture seen as a body: size (m) of the flat box its joints lie in, where it is, the
#: slow wobble (m) of its "joints" and how often each joint is tracked (0, 1, 2).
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


def choose_fault(rng: np.random.Generator, fault_rate: float) -> str:
    """Each fault strikes with probability ``fault_rate``; of several, one is kept."""
    hits = np.flatnonzero(rng.random(len(FAULTS)) < fault_rate)
    return FAULTS[int(rng.choice(hits))] if len(hits) else "none"


def gaps(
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


def occlude(rng: np.random.Generator, joints: np.ndarray, tracking: np.ndarray) -> None:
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


def furniture_body(rng: np.random.Generator, n_frames: int, performer_id: int) -> Body:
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
    present = gaps(rng, n_frames, int(rng.integers(0, 3)), (3, max(3, n_frames // 6)), 0)
    frames = np.flatnonzero(present)
    joints = layout + FURNITURE_JITTER * smooth_noise(
        rng, (len(frames), N_JOINTS, 3), WOBBLE_FRAMES
    )
    states = rng.choice(len(FURNITURE_STATE_P), size=N_JOINTS, p=FURNITURE_STATE_P)
    info = np.zeros((len(frames), 9))
    info[:, 8] = TRACKED
    identity = np.broadcast_to([1.0, 0.0, 0.0, 0.0], (len(frames), N_JOINTS, 4))
    furniture_id = performer_id + int(rng.integers(1, 300))
    return kinect_body(
        furniture_id, frames, joints, np.tile(states, (len(frames), 1)), info, identity
    )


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
