"""Parquet tables of the pipeline: column layouts, read/write helpers, tensors <-> tables.

Layouts (one row per observation, typed columns; see DESIGN.md section 3):

- frames (``results/data/frames.parquet``, ``results/data/kept.parquet``):
  ``sample_id``, ``body_id`` (int64), ``frame`` (int32), the 75 coordinates
  ``<joint>_x``/``_y``/``_z`` (float32, metres) and the 25 ``<joint>_state`` (int8).
- trajectories (``results/data/trajectories.parquet``): ``sample_id``, ``frame`` and the
  75 coordinates, exactly ``seq_len`` frames per sample.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from .ntu import Body
from .skeleton import JOINT_NAMES, N_JOINTS

COORD_COLUMNS: list[str] = [f"{joint}_{axis}" for joint in JOINT_NAMES for axis in "xyz"]
STATE_COLUMNS: list[str] = [f"{joint}_state" for joint in JOINT_NAMES]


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
    columns = {
        "sample_id": pd.Series(dtype=str),
        "body_id": pd.Series(dtype=np.int64),
        "frame": pd.Series(dtype=np.int32),
    }
    columns.update({c: pd.Series(dtype=np.float32) for c in COORD_COLUMNS})
    columns.update({c: pd.Series(dtype=np.int8) for c in STATE_COLUMNS})
    return pd.DataFrame(columns)


def bodies_by_sample(frames: pd.DataFrame) -> dict[str, list[Body]]:
    """Group a frames table back into bodies per sample (bodies in order of first frame).

    The inverse of :func:`frames_table` for the geometry: ``info`` and
    ``joint_extra`` are not stored in the table and come back as None.
    """
    out: dict[str, list[Body]] = {}
    frames = frames.sort_values(["sample_id", "body_id", "frame"], kind="stable")
    coords = frames[COORD_COLUMNS].to_numpy(np.float64).reshape(len(frames), N_JOINTS, 3)
    states = frames[STATE_COLUMNS].to_numpy(np.int8)
    frame_idx = frames["frame"].to_numpy(np.int64)
    keys = frames[["sample_id", "body_id"]]
    starts = np.flatnonzero((keys != keys.shift()).any(axis=1).to_numpy()).tolist() + [len(frames)]
    sample_ids = keys["sample_id"].to_numpy()
    body_ids = keys["body_id"].to_numpy()
    for a, b in zip(starts[:-1], starts[1:], strict=True):
        body = Body(int(body_ids[a]), frame_idx[a:b], coords[a:b], states[a:b])
        out.setdefault(str(sample_ids[a]), []).append(body)
    for bodies in out.values():
        bodies.sort(key=lambda body: int(body.frames[0]))
    return out
