"""Writer of NTU RGB-D ``.skeleton`` files, in the release's token layout (CRLF)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..skeleton import N_JOINTS
from .records import (
    BODY_FIELDS,
    INT64_MAX,
    INTEGER_INFO_COLUMNS,
    JOINT_STATES,
    MAX_BODIES,
    MAX_FRAMES,
    Body,
    SkeletonFile,
)

_DEFAULT_INFO = np.array([0, 0, 0, 0, 0, 0, 0.0, 0.0, 2], dtype=np.float64)


def _checked(array: np.ndarray, shape: tuple[int, ...], name: str, body_id: int) -> np.ndarray:
    """``array`` as float64 of ``shape`` with finite values; ValueError otherwise."""
    values = np.asarray(array, dtype=np.float64)
    if values.shape != shape:
        raise ValueError(f"body {body_id}: {name} has shape {values.shape}, expected {shape}")
    if not np.isfinite(values).all():
        raise ValueError(f"body {body_id}: {name} has values that are not finite")
    return values


def _checked_frames(body: Body, n_frames: int) -> np.ndarray:
    """``body.frames`` as int64, checked to be distinct frames of ``0..n_frames-1``."""
    frames = np.asarray(body.frames, dtype=np.int64)
    n = len(frames)
    in_range = n == 0 or (frames.min() >= 0 and frames.max() < n_frames)
    if frames.ndim != 1 or len(np.unique(frames)) != n or not in_range:
        raise ValueError(f"body {body.body_id}: frames must be distinct and in 0..{n_frames - 1}")
    return frames


def _checked_info(body: Body, n: int) -> np.ndarray:
    """``body.info`` (or the defaults), checked to hold integers where the release does."""
    info = np.tile(_DEFAULT_INFO, (n, 1)) if body.info is None else body.info
    info = _checked(info, (n, len(BODY_FIELDS)), "info", body.body_id)
    integers = info[:, INTEGER_INFO_COLUMNS]
    if not (integers == np.round(integers)).all():
        raise ValueError(
            f"body {body.body_id}: info columns {INTEGER_INFO_COLUMNS} must be integers"
        )
    return info


def _format_appearance(
    body_id: int, info: list[float], floats: list[list[float]], states: list[int]
) -> str:
    """Body line, joint count and joint lines of one body in one frame (CRLF, no final one)."""
    body_line = " ".join(
        [str(body_id)]
        + [str(int(value)) for value in info[:6]]
        + [repr(info[6]), repr(info[7]), str(int(info[8]))]
    )
    joint_lines = [
        " ".join(map(repr, values)) + f" {state}"
        for values, state in zip(floats, states, strict=True)
    ]
    return "\r\n".join([body_line, str(N_JOINTS), *joint_lines])


def _body_blocks(body: Body, n_frames: int) -> dict[int, str]:
    """The text of ``body`` in each of its frames; ValueError if it cannot be written."""
    if not 0 <= body.body_id <= INT64_MAX:
        raise ValueError(f"body {body.body_id}: bodyID must be in 0..2**63-1")
    frames = _checked_frames(body, n_frames)
    n = len(frames)
    joints = _checked(body.joints, (n, N_JOINTS, 3), "joints", body.body_id)
    tracking = _checked(body.tracking, (n, N_JOINTS), "tracking", body.body_id)
    if not np.isin(tracking, JOINT_STATES).all():
        raise ValueError(f"body {body.body_id}: tracking states must be 0, 1 or 2")
    info = _checked_info(body, n)
    extra = np.zeros((n, N_JOINTS, 8)) if body.joint_extra is None else body.joint_extra
    extra = _checked(extra, (n, N_JOINTS, 8), "joint_extra", body.body_id)
    appearances = zip(
        info.tolist(),
        np.concatenate([joints, extra], axis=2).tolist(),
        tracking.astype(np.int64).tolist(),
        strict=True,
    )
    return {
        frame: _format_appearance(body.body_id, *appearance)
        for frame, appearance in zip(frames.tolist(), appearances, strict=True)
    }


def _format_skeleton(skeleton: SkeletonFile) -> str:
    """The text of ``skeleton`` in the release's layout, CRLF line endings."""
    n_frames = skeleton.n_frames
    if not 0 <= n_frames <= MAX_FRAMES:
        raise ValueError(f"n_frames must be in 0..{MAX_FRAMES}, got {n_frames}")
    ids = [body.body_id for body in skeleton.bodies]
    if len(set(ids)) != len(ids):
        raise ValueError(f"bodyIDs must be distinct, got {ids}")
    per_frame: list[list[str]] = [[] for _ in range(n_frames)]
    for body in skeleton.bodies:
        for frame, block in _body_blocks(body, n_frames).items():
            per_frame[frame].append(block)
    out = [str(n_frames)]
    for frame, blocks in enumerate(per_frame):
        if len(blocks) > MAX_BODIES:
            raise ValueError(f"frame {frame} has {len(blocks)} bodies, at most {MAX_BODIES}")
        out.append(str(len(blocks)))
        out.extend(blocks)
    return "\r\n".join(out) + "\r\n"


def write_skeleton(path: str | Path, skeleton: SkeletonFile) -> None:
    """Write ``skeleton`` in the release's token layout with CRLF line endings.

    Floats are written in their shortest exact form (``repr``), so reading the file
    gives back the same float64 values; ``info`` and ``joint_extra`` of None are
    written as zeros (body trackingState 2). ValueError if ``skeleton`` cannot be
    written as a file the reader accepts (shapes, non-finite values, frames out of
    range, repeated bodyIDs, more than 6 bodies in a frame).
    """
    Path(path).write_bytes(_format_skeleton(skeleton).encode("ascii"))
