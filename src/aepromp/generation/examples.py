"""Generated motions as tables: the example rows of ``generation_examples`` and a frames
table of generated motion (the format of ``results/data/frames.parquet``, which ``aepromp
generate`` writes; its GIFs are drawn by :mod:`aepromp.plots.skeleton`)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from ..frames import frames_table
from ..ntu import Body
from ..tables import COORD_COLUMNS
from .quality import joint_positions


def example_rows(motion: np.ndarray, **keys: Any) -> pd.DataFrame:
    """Motions ``(n, T, 75)`` as rows: ``keys``, ``sample``, ``frame``, the coordinates."""
    n, n_frames, _ = motion.shape
    part = pd.DataFrame(motion.reshape(n * n_frames, -1).astype(np.float32), columns=COORD_COLUMNS)
    part.insert(0, "frame", np.tile(np.arange(n_frames, dtype=np.int64), n))
    part.insert(0, "sample", np.repeat(np.arange(n, dtype=np.int64), n_frames))
    for i, (name, value) in enumerate(keys.items()):
        part.insert(i, name, value)
    return part


def motion_frames(motion: np.ndarray, prefix: str) -> pd.DataFrame:
    """Motions ``(n, T, 75)`` as a frames table (:func:`aepromp.tables.frames_table`): one
    sample ``<prefix>_<i>`` per motion, body 0, every joint tracked."""
    joints = joint_positions(motion)
    n, n_frames = joints.shape[:2]
    tracked = np.full((n_frames, joints.shape[2]), 2, dtype=np.int8)
    return pd.concat(
        [frames_table(f"{prefix}_{i:03d}", [Body(0, np.arange(n_frames), joints[i], tracked)])
         for i in range(n)], ignore_index=True,
    )  # fmt: skip
