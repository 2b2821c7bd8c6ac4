"""The skeleton tables as arrays and back: the frames tables (``frames``, ``kept``: one row per
body and frame) as :class:`aepromp.ntu.Body` objects, and the trajectories table as the
``(N, T, 75)`` float32 tensor of the data contract (metres, joints in NTU order, ``x, y, z``
interleaved per joint)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from .ntu import Body
from .skeleton import N_JOINTS
from .tables import COORD_COLUMNS, FRAMES, STATE_COLUMNS


def frames_table(sample_id: str, bodies: Sequence[Body]) -> pd.DataFrame:
    """The frames-table rows of one sample: one row per (body, frame)."""
    if not bodies:
        return empty_frames_table()
    parts = []
    for body in bodies:
        n = len(body.frames)
        part = pd.DataFrame(
            np.asarray(body.joints, dtype=np.float32).reshape(n, -1), columns=COORD_COLUMNS
        )
        states = pd.DataFrame(np.asarray(body.tracking, dtype=np.int8), columns=STATE_COLUMNS)
        part = pd.concat([part, states], axis=1)
        part.insert(0, "frame", np.asarray(body.frames, dtype=np.int32))
        part.insert(0, "body_id", np.int64(body.body_id))
        part.insert(0, "sample_id", sample_id)
        parts.append(part)
    return pd.concat(parts, ignore_index=True)


def empty_frames_table() -> pd.DataFrame:
    """A frames table with no rows and the right column types."""
    return FRAMES.empty()


def bodies_by_sample(frames: pd.DataFrame) -> dict[str, list[Body]]:
    """Group a frames table back into bodies per sample (bodies in order of first frame).

    The inverse of :func:`frames_table` for the geometry: ``info`` and
    ``joint_extra`` are not stored in the table and come back as None.
    """
    out: dict[str, list[Body]] = {}
    if frames.empty:
        return out
    frames = frames.sort_values(["sample_id", "body_id", "frame"], kind="stable")
    coords = frames[COORD_COLUMNS].to_numpy(np.float64).reshape(len(frames), N_JOINTS, 3)
    states = frames[STATE_COLUMNS].to_numpy(np.int8)
    frame_idx = frames["frame"].to_numpy(np.int64)
    sample_ids = frames["sample_id"].to_numpy()
    body_ids = frames["body_id"].to_numpy(np.int64)
    new_body = (sample_ids[1:] != sample_ids[:-1]) | (body_ids[1:] != body_ids[:-1])
    starts = [0, *(np.flatnonzero(new_body) + 1).tolist(), len(frames)]
    for a, b in zip(starts[:-1], starts[1:], strict=True):
        body = Body(int(body_ids[a]), frame_idx[a:b], coords[a:b], states[a:b])
        out.setdefault(str(sample_ids[a]), []).append(body)
    for bodies in out.values():
        bodies.sort(key=lambda body: int(body.frames[0]))
    return out


def trajectory_tensor(trajectories: pd.DataFrame) -> tuple[list[str], np.ndarray]:
    """Sample ids and the ``(N, T, 75)`` float32 tensor of a trajectories table."""
    trajectories = trajectories.sort_values(["sample_id", "frame"], kind="stable")
    ids = trajectories["sample_id"].drop_duplicates().tolist()
    values = trajectories[COORD_COLUMNS].to_numpy(np.float32)
    return ids, values.reshape(len(ids), -1, len(COORD_COLUMNS))
