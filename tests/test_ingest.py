"""Ingest of a directory and the curation lists (:mod:`aepromp.ingest`)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from aepromp import ntu
from aepromp.ingest import ingest_directory, read_exclusions, read_missing_list
from ntu_helpers import body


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


def test_a_second_file_of_a_sample_id_is_a_duplicate_row_naming_the_file_kept(tmp_path) -> None:
    write(tmp_path, "S001C001P001R001A001", [body(1, np.arange(10))])
    write(tmp_path, "S001C001P001R001A001 (1)", [body(2, np.arange(6))])  # a second download
    write(tmp_path, "S001C001P002R001A001 (1)", [body(3, np.arange(8))])  # no exact name:
    write(tmp_path, "S001C001P002R001A001 (2)", [body(4, np.arange(9))])  # the first is kept

    samples, frames = ingest_directory(tmp_path, ["A001"], "ntu")

    assert len(samples) == 4 and samples["path"].is_monotonic_increasing
    status = dict(zip(samples["path"].map(lambda p: Path(p).name), samples["status"], strict=True))
    assert status["S001C001P001R001A001.skeleton"] == "parsed"
    assert status["S001C001P001R001A001 (1).skeleton"] == (
        "duplicate: S001C001P001R001A001 (1).skeleton has the sample id of"
        " S001C001P001R001A001.skeleton, which is kept"
    )
    assert status["S001C001P002R001A001 (1).skeleton"] == "parsed"
    assert status["S001C001P002R001A001 (2).skeleton"].endswith(
        "has the sample id of S001C001P002R001A001 (1).skeleton, which is kept"
    )
    assert frames.groupby("sample_id")["body_id"].unique().map(list).to_dict() == {
        "S001C001P001R001A001": [1], "S001C001P002R001A001": [3],
    }  # fmt: skip


def test_ingest_gives_each_action_its_own_frames_one_action_at_a_time(tmp_path) -> None:
    write(tmp_path, "S001C001P001R001A007", [body(1, np.arange(10))])
    write(tmp_path, "S001C001P001R001A001", [body(2, np.arange(10))])
    (tmp_path / "notes.skeleton").write_text("1\r\n0\r\n")
    written = {}

    samples, frames = ingest_directory(tmp_path, ["A007", "A001"], "ntu",
                                       write_frames=written.__setitem__)  # fmt: skip

    assert frames is None and list(written) == ["A007", "A001"]
    assert {a: sorted(set(f["body_id"])) for a, f in written.items()} == {"A001": [2], "A007": [1]}
    assert written["A007"].columns.tolist() == written["A001"].columns.tolist()
    assert len(samples) == 3 and samples["status"].str.startswith("bad_name").sum() == 1


def test_an_action_without_a_file_is_named_at_ingest(tmp_path: Path) -> None:
    write(tmp_path, "S001C001P001R001A001", [body(2, np.arange(10))])
    with pytest.raises(
        FileNotFoundError,
        match=r"config key 'data.actions': no .skeleton file"
        r" of action\(s\) A007, A023 in .* S001C001P001R001A007.skeleton",
    ):
        ingest_directory(tmp_path, ["A001", "A007", "A023"], "ntu")
