"""Alignment, idle trimming and fixed length (thesis section 4.2).

"All skeletons were moved to the same position and rotated in the same direction";
leading frames are cut "depending on when the average joint velocity first reaches a
certain threshold"; sequences are cut off or extended to 50 frames. A sample whose
skeleton is too degenerate to be aligned is reported as such and the step goes on.

Aligned frame: origin at the performer's ``spine_base`` (mean of the first reference
frames), ``+y`` up the spine, ``+x`` from the performer's right side to their left,
``+z = x × y`` the direction the performer faces.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..skeleton import JOINT, N_JOINTS
from ..tables import COORD_COLUMNS
from .configs import AlignTrimConfig
from .measures import check_joints, require_columns, smoothed_speed

#: Shortest spine (spine_base to spine_shoulder) and hip+shoulder axis (m) that define the
#: aligned frame; real adults have about 0.45 m and 0.5 m, so shorter means degenerate.
MIN_AXIS_LENGTH = 0.05


# ---------------------------------------------------------------- alignment


def alignment_transform(
    joints: np.ndarray, reference_frames: int = 5
) -> tuple[np.ndarray, np.ndarray]:
    """The rigid transform ``aligned = (p - origin) @ rotation.T`` of a sample.

    The reference pose is the mean of the first ``reference_frames`` frames. ``origin``
    is its spine_base. ``rotation`` (proper, det +1) has the aligned axes as rows: ``y``
    along spine_base→spine_shoulder; ``x`` along (hip_left - hip_right) +
    (shoulder_left - shoulder_right) made orthogonal to ``y`` (the performer's right to
    left); ``z = x × y`` (the direction the performer faces).

    Raises ValueError ("cannot align: ...") when the reference pose is degenerate: any
    coordinate not finite, or the spine or the lateral axis shorter than
    :data:`MIN_AXIS_LENGTH` (coinciding joints, all-zero coordinates).
    """
    joints = check_joints(joints)
    if reference_frames < 1:
        raise ValueError(f"reference_frames must be positive, got {reference_frames}")
    ref = joints[:reference_frames].mean(axis=0)
    if not np.isfinite(ref).all():
        raise ValueError("cannot align: non-finite coordinates in the reference frames")
    up = ref[JOINT["spine_shoulder"]] - ref[JOINT["spine_base"]]
    lateral = (ref[JOINT["hip_left"]] - ref[JOINT["hip_right"]]) + (
        ref[JOINT["shoulder_left"]] - ref[JOINT["shoulder_right"]]
    )
    up_norm = np.linalg.norm(up)
    if not up_norm >= MIN_AXIS_LENGTH:
        raise ValueError(
            f"cannot align: spine_base and spine_shoulder are {up_norm:.3g} m apart"
            f" (< {MIN_AXIS_LENGTH} m)"
        )
    y_axis = up / up_norm
    lateral = lateral - (lateral @ y_axis) * y_axis
    lateral_norm = np.linalg.norm(lateral)
    if not lateral_norm >= MIN_AXIS_LENGTH:
        raise ValueError(
            f"cannot align: the hip/shoulder axis across the spine is {lateral_norm:.3g} m"
            f" (< {MIN_AXIS_LENGTH} m; coinciding or spine-parallel hips and shoulders)"
        )
    x_axis = lateral / lateral_norm
    z_axis = np.cross(x_axis, y_axis)
    return np.stack([x_axis, y_axis, z_axis]), ref[JOINT["spine_base"]].copy()


def alignment_problem(joints: np.ndarray, reference_frames: int = 5) -> str:
    """Why ``joints`` cannot be aligned (:func:`alignment_transform`), or "" if they can.

    Beyond the reference pose, every frame must be finite: the trajectory is aligned
    and scored as a whole.
    """
    joints = check_joints(joints)
    bad_frames = int((~np.isfinite(joints).all(axis=(1, 2))).sum())
    if bad_frames:
        return f"cannot align: non-finite coordinates in {bad_frames} frames"
    try:
        alignment_transform(joints, reference_frames)
    except ValueError as err:
        return str(err)
    return ""


def align(joints: np.ndarray, reference_frames: int = 5) -> np.ndarray:
    """``joints`` moved and rotated into the aligned frame (see :func:`alignment_transform`)."""
    joints = check_joints(joints)
    rotation, origin = alignment_transform(joints, reference_frames)
    return (joints - origin) @ rotation.T


def yaw_degrees(rotation: np.ndarray) -> float:
    """The rotation about the vertical in ``rotation``, degrees in [0, 360).

    The yaw of a y-x-z Euler decomposition; 180 for a performer squarely facing the
    camera (Kinect's x points to the sensor's left, i.e. the performer's right).
    """
    return float(np.degrees(np.arctan2(rotation[0, 2], rotation[2, 2])) % 360.0)


# ---------------------------------------------------------------- trimming and length


def idle_onset(joints: np.ndarray, cfg: AlignTrimConfig) -> int | None:
    """First frame where the smoothed mean joint speed exceeds the threshold, or None."""
    speed = smoothed_speed(joints, cfg.fps, cfg.smooth_frames)
    crossed = np.flatnonzero(speed > cfg.speed_threshold)
    return int(crossed[0]) if crossed.size else None


def fix_length(joints: np.ndarray, seq_len: int) -> tuple[np.ndarray, int]:
    """Cut ``joints`` to ``seq_len`` frames or extend it by repeating the last frame.

    Returns the (seq_len, 25, 3) array and the number of frames added.
    """
    joints = check_joints(joints)
    if seq_len < 1:
        raise ValueError(f"seq_len must be positive, got {seq_len}")
    n_padded = max(seq_len - len(joints), 0)
    padding = np.repeat(joints[-1:], n_padded, axis=0)
    return np.concatenate([joints[:seq_len], padding]), n_padded


# ---------------------------------------------------------------- DataFrame level


def align_trim_samples(
    kept_frames: pd.DataFrame, cfg: AlignTrimConfig
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Align, idle-trim and fix the length of every sample of a frames table.

    ``kept_frames`` must hold one body per sample (as returned by
    :func:`filter_samples`); its rows are taken in frame order as the sequence, frame
    frames missing inside a body's span are interpolated (:func:`fill_frame_gaps`).

    Returns ``(trajectories, trims)``: ``trajectories`` has ``sample_id``, ``frame``
    (int32, 0..seq_len-1) and the 75 float32 coordinate columns, seq_len rows per aligned
    sample; ``trims`` one row per input sample with ``status`` ("aligned", or
    "degenerate_skeleton" when :func:`alignment_problem` finds one: the sample then has
    no trajectory and the step goes on), ``detail`` (the problem, "" if aligned),
    ``n_frames_in``, ``n_interpolated_frames`` (frames absent between the body's first
    and last frame), and for aligned samples ``trim_frame`` (0 if the speed never crossed
    the threshold), ``n_frames_after_trim``, ``n_padded``, ``speed_crossed`` and
    ``yaw_deg`` (:func:`yaw_degrees` of the applied rotation); these are null otherwise.
    """
    require_columns(kept_frames, ("sample_id", "body_id", "frame", *COORD_COLUMNS), "kept_frames")
    ordered = kept_frames.sort_values(["sample_id", "frame"], kind="stable")
    sample_ids = ordered["sample_id"].astype(str).to_numpy()
    per_sample = ordered.groupby("sample_id", sort=False)["body_id"].nunique()
    if (per_sample > 1).any():
        several = per_sample.index[per_sample > 1].tolist()
        raise ValueError(f"kept_frames holds several bodies for the samples {several}")
    coords = ordered[COORD_COLUMNS].to_numpy(np.float64).reshape(len(ordered), N_JOINTS, 3)
    frame_idx = ordered["frame"].to_numpy(np.int64)
    starts = np.flatnonzero(np.r_[True, sample_ids[1:] != sample_ids[:-1]]) if len(ordered) else []
    bounds = [*starts, len(ordered)]
    outputs, aligned_ids, trims = [], [], []
    for a, b in zip(bounds[:-1], bounds[1:], strict=True):
        try:
            joints = fill_frame_gaps(frame_idx[a:b], coords[a:b])
        except ValueError as err:
            raise ValueError(f"sample {sample_ids[a]}: {err}") from err
        row = {
            "sample_id": sample_ids[a],
            "n_frames_in": len(joints),
            "n_interpolated_frames": len(joints) - (b - a),
        }
        problem = alignment_problem(joints, cfg.reference_frames)
        if problem:
            trims.append({**row, "status": "degenerate_skeleton", "detail": problem})
            continue
        output, trim = _align_trim_one(joints, cfg)
        outputs.append(output)
        aligned_ids.append(sample_ids[a])
        trims.append({**row, **trim, "status": "aligned", "detail": ""})
    return _trajectories_table(np.asarray(aligned_ids, dtype=str), outputs, cfg.seq_len), (
        _trims_table(trims)
    )


def fill_frame_gaps(frames: np.ndarray, joints: np.ndarray) -> np.ndarray:
    """Joints at every frame from the first to the last observed one.

    Frames in which Kinect lost the body (absent from the file) are linearly
    interpolated between their observed neighbours, so that speeds, the idle trim and
    the 50-frame cut see real time. ``frames`` must be strictly increasing.
    """
    joints = check_joints(joints)
    frames = np.asarray(frames, dtype=np.int64)
    if len(frames) != len(joints) or np.any(np.diff(frames) <= 0):
        raise ValueError(
            f"frames must be {len(joints)} strictly increasing indices, got {frames.tolist()}"
        )
    full = np.arange(frames[0], frames[-1] + 1)
    if len(full) == len(frames):
        return joints
    flat = joints.reshape(len(frames), -1)
    filled = np.column_stack([np.interp(full, frames, column) for column in flat.T])
    return filled.reshape(len(full), N_JOINTS, 3)


def _align_trim_one(joints: np.ndarray, cfg: AlignTrimConfig) -> tuple[np.ndarray, dict]:
    """One sample's (seq_len, 25, 3) aligned, trimmed array and its trims-table fields."""
    rotation, origin = alignment_transform(joints, cfg.reference_frames)
    aligned = (joints - origin) @ rotation.T
    onset = idle_onset(aligned, cfg)
    trim = 0 if onset is None else onset
    output, n_padded = fix_length(aligned[trim:], cfg.seq_len)
    return output, {
        "trim_frame": trim,
        "n_frames_after_trim": len(joints) - trim,
        "n_padded": n_padded,
        "speed_crossed": onset is not None,
        "yaw_deg": yaw_degrees(rotation),
    }


def _trajectories_table(
    sample_ids: np.ndarray, outputs: Sequence[np.ndarray], seq_len: int
) -> pd.DataFrame:
    n = len(outputs)
    values = (
        np.stack(outputs).reshape(n * seq_len, len(COORD_COLUMNS))
        if n
        else np.empty((0, len(COORD_COLUMNS)))
    )
    table = pd.DataFrame(values.astype(np.float32), columns=COORD_COLUMNS)
    table.insert(0, "frame", np.tile(np.arange(seq_len, dtype=np.int32), n))
    table.insert(0, "sample_id", pd.Series(np.repeat(sample_ids, seq_len), dtype=str))
    return table


def _trims_table(trims: Sequence[dict]) -> pd.DataFrame:
    dtypes = {
        "sample_id": "string",
        "status": "string",
        "detail": "string",
        "n_frames_in": "int64",
        "n_interpolated_frames": "int64",
        "trim_frame": "Int64",
        "n_frames_after_trim": "Int64",
        "n_padded": "Int64",
        "speed_crossed": "boolean",
        "yaw_deg": "Float64",
    }
    return pd.DataFrame(list(trims), columns=list(dtypes)).astype(dtypes)
