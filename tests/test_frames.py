"""The skeleton tables as arrays and back (:mod:`aepromp.frames`)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from aepromp.frames import bodies_by_sample, frames_table
from aepromp.tables import FRAMES, read_provenance, write_table
from ntu_helpers import body


def test_frames_table_round_trip_keeps_geometry(tmp_path: Path) -> None:
    bodies = [body(72057594037944735, np.arange(2, 9), 1), body(72057594037944734, np.arange(5))]
    table = frames_table("S001C001P001R001A001", bodies)
    write_table(table, tmp_path / "f.parquet", FRAMES, step="test")
    back = bodies_by_sample(pd.read_parquet(tmp_path / "f.parquet"))["S001C001P001R001A001"]
    assert [b.body_id for b in back] == [72057594037944734, 72057594037944735]
    np.testing.assert_array_equal(back[1].frames, np.arange(2, 9))
    np.testing.assert_allclose(back[1].joints, bodies[0].joints, atol=1e-6)
    np.testing.assert_array_equal(back[1].tracking, bodies[0].tracking)
    assert read_provenance(tmp_path / "f.parquet")["step"] == "test"
