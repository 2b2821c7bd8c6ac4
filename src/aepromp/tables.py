"""Parquet tables of the pipeline: column layouts, read/write helpers, tensors <-> tables.

Layouts (one row per observation, typed columns; see DESIGN.md section 3):

- frames (``results/data/frames.parquet``, ``results/data/kept.parquet``):
  ``sample_id``, ``body_id`` (int64), ``frame`` (int32), the 75 coordinates
  ``<joint>_x``/``_y``/``_z`` (float32, metres) and the 25 ``<joint>_state`` (int8).
- trajectories (``results/data/trajectories.parquet``): ``sample_id``, ``frame`` and the
  75 coordinates, exactly ``seq_len`` frames per sample.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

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


def provenance(**extra: object) -> dict[str, str]:
    """Run metadata stored in a table's Parquet schema: package versions and ``extra``.

    Deterministic (no timestamps), so that the same config gives identical files.
    """
    import pyarrow

    from . import __version__

    meta: dict[str, object] = {
        "aepromp": __version__,
        "numpy": np.__version__,
        "pandas": pd.__version__,
        "pyarrow": pyarrow.__version__,
    }
    meta.update(extra)
    return {"aepromp.provenance": json.dumps(meta, sort_keys=True, default=str)}


def write_table(df: pd.DataFrame, path: str | Path, **metadata: object) -> None:
    """Write ``df`` as Parquet (zstd) with provenance metadata; creates parent folders."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    table = pa.Table.from_pandas(df, preserve_index=False)
    schema_meta = dict(table.schema.metadata or {})
    schema_meta.update({k.encode(): v.encode() for k, v in provenance(**metadata).items()})
    pq.write_table(table.replace_schema_metadata(schema_meta), path, compression="zstd")


def read_table(path: str | Path, columns: Sequence[str] | None = None) -> pd.DataFrame:
    """Read a Parquet table written by :func:`write_table`."""
    return pd.read_parquet(path, columns=list(columns) if columns is not None else None)


def read_provenance(path: str | Path) -> dict[str, object]:
    """The provenance metadata of a table written by :func:`write_table`."""
    meta = pq.read_schema(path).metadata or {}
    raw = meta.get(b"aepromp.provenance")
    return json.loads(raw) if raw else {}


def trajectory_tensor(trajectories: pd.DataFrame) -> tuple[list[str], np.ndarray]:
    """Sample ids and the ``(N, T, 75)`` float32 tensor of a trajectories table."""
    trajectories = trajectories.sort_values(["sample_id", "frame"], kind="stable")
    ids = trajectories["sample_id"].drop_duplicates().tolist()
    values = trajectories[COORD_COLUMNS].to_numpy(np.float32)
    return ids, values.reshape(len(ids), -1, len(COORD_COLUMNS))


#: Columns that may differ between two runs of the same config: file paths and wall times.
RUN_SPECIFIC_COLUMNS: tuple[str, ...] = ("path", "seconds")


def deterministic_part(table: pd.DataFrame) -> pd.DataFrame:
    """``table`` without what may differ between runs of the same config and seed: the
    :data:`RUN_SPECIFIC_COLUMNS` and the rows whose ``metric`` is ``seconds``."""
    table = table.drop(columns=list(RUN_SPECIFIC_COLUMNS), errors="ignore")
    if "metric" in table:
        table = table[table["metric"] != "seconds"]
    return table.reset_index(drop=True)


def table_differences(a: str | Path, b: str | Path, names: Sequence[str]) -> list[str]:
    """Why the tables ``names`` (paths relative to the run directories ``a`` and ``b``)
    differ between the two runs, after :func:`deterministic_part`; empty if they are equal."""
    problems = []
    for name in names:
        paths = [Path(root) / name for root in (a, b)]
        missing = [str(path) for path in paths if not path.is_file()]
        if missing:
            problems.append(f"{name}: missing in {', '.join(missing)}")
            continue
        left, right = (deterministic_part(read_table(path)) for path in paths)
        try:
            pd.testing.assert_frame_equal(left, right, obj=name)
        except AssertionError as err:
            problems.append(str(err).strip().splitlines()[0])
    return problems
