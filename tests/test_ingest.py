"""Ingest of a directory, the curation lists, and the split."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from aepromp import ntu
from aepromp.ingest import ingest_directory, read_exclusions, read_missing_list
from aepromp.split import split_samples
from aepromp.tables import bodies_by_sample, frames_table, read_provenance, write_table


def body(body_id: int, frames: np.ndarray, seed: int = 0) -> ntu.Body:
    rng = np.random.default_rng(seed)
    n = len(frames)
    return ntu.Body(body_id, frames, rng.normal(size=(n, 25, 3)), rng.integers(0, 3, (n, 25)))


def write(directory: Path, name: str, bodies: list[ntu.Body], n_frames: int = 10) -> Path:
    path = directory / f"{name}.skeleton"
    ntu.write_skeleton(path, ntu.SkeletonFile(n_frames, bodies))
    return path


def test_every_file_is_one_row_and_bad_files_are_listed(tmp_path: Path) -> None:
    write(tmp_path, "S001C001P001R001A001", [body(72057594037944734, np.arange(10))])
    write(tmp_path, "S001C001P002R001A007", [body(5, np.arange(10)), body(6, np.arange(4, 10))])
    truncated = write(tmp_path, "S001C002P001R002A023", [body(1, np.arange(10))])
    truncated.write_bytes(truncated.read_bytes()[:-500])
    (tmp_path / "not_a_sample.skeleton").write_text("1\r\n0\r\n")
    write(tmp_path, "S001C001P001R001A002", [body(1, np.arange(10))])  # action not asked for

    samples, frames = ingest_directory(tmp_path, ["A001", "A007", "A023"], "ntu", workers=2)

    assert sorted(samples["sample_id"]) == [
        "S001C001P001R001A001", "S001C001P002R001A007", "S001C002P001R002A023", "not_a_sample",
    ]  # fmt: skip
    status = samples.set_index("sample_id")["status"]
    assert status["S001C001P001R001A001"] == "parsed"
    assert status["S001C002P001R002A023"].startswith("parse_error: ")
    assert "S001C002P001R002A023.skeleton" in status["S001C002P001R002A023"]
    assert status["not_a_sample"].startswith("bad_name: ")
    row = samples.set_index("sample_id").loc["S001C001P002R001A007"]
    assert (row["n_bodies"], row["n_frames"], row["performer"], row["action"]) == (2, 10, 2, "A007")
    assert row["action_name"] == "throw"
    per_body = frames.groupby(["sample_id", "body_id"]).size().to_dict()
    assert per_body == {
        ("S001C001P001R001A001", 72057594037944734): 10,
        ("S001C001P002R001A007", 5): 10,
        ("S001C001P002R001A007", 6): 6,
    }


def test_frames_table_round_trip_keeps_geometry(tmp_path: Path) -> None:
    bodies = [body(72057594037944735, np.arange(2, 9), 1), body(72057594037944734, np.arange(5))]
    table = frames_table("S001C001P001R001A001", bodies)
    write_table(table, tmp_path / "f.parquet", step="test")
    back = bodies_by_sample(pd.read_parquet(tmp_path / "f.parquet"))["S001C001P001R001A001"]
    assert [b.body_id for b in back] == [72057594037944734, 72057594037944735]
    np.testing.assert_array_equal(back[1].frames, np.arange(2, 9))
    np.testing.assert_allclose(back[1].joints, bodies[0].joints, atol=1e-6)
    np.testing.assert_array_equal(back[1].tracking, bodies[0].tracking)
    assert read_provenance(tmp_path / "f.parquet")["step"] == "test"


def test_missing_list_in_release_format(tmp_path: Path) -> None:
    path = tmp_path / "missing.txt"
    path.write_bytes(
        b"header 1\r\nheader 2\r\n\r\nS001C002P005R002A008\r\nS001C002P006R001A008\r\n"
    )
    assert read_missing_list(path) == {"S001C002P005R002A008", "S001C002P006R001A008"}
    assert read_missing_list(None) == set()
    path.write_text("a\nb\nc\nS001C002P005R002A008\nnonsense\n")
    with pytest.raises(ValueError, match=r"missing.txt, line 5: expected a sample name"):
        read_missing_list(path)


def test_exclusions_file(tmp_path: Path) -> None:
    path = tmp_path / "ex.tsv"
    path.write_text("sample_id\treason\nS001C001P001R001A007\ttwo-handed throw\n\n")
    assert read_exclusions(path) == {"S001C001P001R001A007": "two-handed throw"}
    path.write_text("sample\treason\n")
    with pytest.raises(ValueError, match=r"ex.tsv, line 1: expected the header"):
        read_exclusions(path)
    path.write_text("sample_id\treason\nS001C001P001R001A007\n")
    with pytest.raises(ValueError, match=r"ex.tsv, line 2: expected 2 tab-separated fields"):
        read_exclusions(path)
    path.write_text("sample_id\treason\nA007\tbad\n")
    with pytest.raises(ValueError, match=r"ex.tsv, line 2: expected a sample name"):
        read_exclusions(path)


def samples_grid(performers: range, actions: list[str]) -> pd.DataFrame:
    rows = [
        {"sample_id": f"S001C00{c}P{p:03d}R001{a}", "action": a, "performer": p}
        for p in performers for a in actions for c in (1, 2, 3)
    ]  # fmt: skip
    return pd.DataFrame(rows)


def test_split_is_cross_subject_and_deterministic() -> None:
    samples = samples_grid(range(1, 11), ["A001", "A007"])
    split = split_samples(samples, [1, 2, 4, 5], n_promp_demos=5, seed=3)
    assert len(split) == len(samples)
    train = split[split["split"] == "train"]
    assert set(train["performer"]) == {1, 2, 4, 5}
    assert set(split.loc[split["split"] == "test", "performer"]) == {3, 6, 7, 8, 9, 10}
    demos = split[split["promp_demo"]]
    assert demos.groupby("action").size().to_dict() == {"A001": 5, "A007": 5}
    assert (demos["split"] == "train").all()
    again = split_samples(samples.sample(frac=1, random_state=1), [1, 2, 4, 5], 5, 3)
    pd.testing.assert_frame_equal(split, again)
    other = split_samples(samples, [1, 2, 4, 5], 5, 4)
    assert set(other.loc[other["promp_demo"], "sample_id"]) != set(demos["sample_id"])


def test_split_says_when_demos_are_too_few() -> None:
    samples = samples_grid(range(1, 4), ["A001"])
    with pytest.raises(ValueError, match=r"'split.n_promp_demos': 25 .* has only 6 samples"):
        split_samples(samples, [1, 2], 25, 0)
    with pytest.raises(ValueError, match=r"'split.train_performers': no training samples"):
        split_samples(samples_grid(range(5, 7), ["A001"]), [1, 2], 2, 0)
