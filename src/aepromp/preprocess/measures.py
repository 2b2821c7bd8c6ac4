"""Motion measures shared by filtering and trimming, and the input checks of both steps.

Array functions take and return numpy arrays (``joints`` of shape ``(frames, 25, 3)``,
metres, checked by :func:`check_joints`); :func:`require_columns` checks the tables.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..ntu import Body
from ..skeleton import N_JOINTS, NOT_TRACKED


def check_joints(joints: np.ndarray) -> np.ndarray:
    """``joints`` as float64; ValueError unless its shape is (frames >= 1, 25, 3)."""
    joints = np.asarray(joints, dtype=np.float64)
    if joints.ndim != 3 or joints.shape[1:] != (N_JOINTS, 3) or len(joints) == 0:
        raise ValueError(
            f"joints must have shape (frames, {N_JOINTS}, 3) with frames >= 1, got {joints.shape}"
        )
    return joints


def moving_average(x: np.ndarray, window: int) -> np.ndarray:
    """Centred moving average along axis 0, edges padded by repetition; same length."""
    if window <= 1 or len(x) == 0:
        return x
    before = (window - 1) // 2
    padded = np.concatenate(
        [np.repeat(x[:1], before, axis=0), x, np.repeat(x[-1:], window - 1 - before, axis=0)]
    )
    cumsum = np.concatenate([np.zeros_like(padded[:1]), np.cumsum(padded, axis=0)])
    return (cumsum[window:] - cumsum[:-window]) / window


def require_columns(df: pd.DataFrame, columns: Sequence[str], name: str) -> None:
    """ValueError naming the table ``name`` unless ``df`` has all of ``columns``."""
    absent = [c for c in columns if c not in df.columns]
    if absent:
        raise ValueError(f"{name} lacks the columns {absent}")


# ---------------------------------------------------------------- body measures


def joint_speeds(joints: np.ndarray, frames: np.ndarray, fps: float) -> np.ndarray:
    """Per-joint speeds (m/s) between consecutive observations, shape (n - 1, 25).

    ``frames`` are the observations' frame indices, so a gap of k frames counts k / fps
    seconds (a repeated index counts as one frame).
    """
    joints = check_joints(joints)
    steps = np.linalg.norm(np.diff(joints, axis=0), axis=2)
    dt = np.diff(np.asarray(frames, dtype=np.float64)) / fps
    if len(dt) != len(steps):
        raise ValueError(f"frames must have length {len(joints)}, got {len(frames)}")
    return steps / np.maximum(dt, 1.0 / fps)[:, None]


def mean_body_speed(body: Body, fps: float) -> float:
    """Mean joint speed (m/s) of a body over its frames and joints; 0 for one frame."""
    speeds = joint_speeds(body.joints, body.frames, fps)
    return float(speeds.mean()) if speeds.size else 0.0


def total_motion(joints: np.ndarray) -> float:
    """Summed path length (m) of all joints over the frames."""
    joints = check_joints(joints)
    return float(np.linalg.norm(np.diff(joints, axis=0), axis=2).sum())


def flatness(joints: np.ndarray) -> float:
    """Median over frames of the joints' x-spread divided by their y-spread (camera space).

    A frame without y-spread counts as infinitely flat.
    """
    joints = check_joints(joints)
    spread = joints.max(axis=1) - joints.min(axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = spread[:, 0] / spread[:, 1]
    return float(np.median(np.nan_to_num(ratio, nan=np.inf)))


def untracked_fraction(tracking: np.ndarray) -> float:
    """Fraction of joint observations whose tracking state is 0 (not tracked)."""
    tracking = np.asarray(tracking)
    return float(np.mean(tracking == NOT_TRACKED)) if tracking.size else 1.0


def smoothed_speed(joints: np.ndarray, fps: float = 30.0, smooth_frames: int = 7) -> np.ndarray:
    """Mean over the 25 joints of the speed (m/s) of the smoothed joint positions.

    Shape (n - 1,): element t is the motion from frame t to t + 1 of the positions smoothed
    by a centred ``smooth_frames`` moving average. Smoothing the positions before
    differencing averages the sensor's frame-to-frame noise out of the velocity (its speed
    falls about ``smooth_frames``-fold), whereas smoothing the speeds would keep its size:
    with Kinect v2 noise (several mm per frame at the hands) the mean joint speed of a
    performer standing still would exceed a 0.1 m/s threshold.
    """
    joints = check_joints(joints)
    smoothed = moving_average(joints, smooth_frames)
    return np.linalg.norm(np.diff(smoothed, axis=0), axis=2).mean(axis=1) * fps
