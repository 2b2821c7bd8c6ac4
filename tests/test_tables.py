"""Parquet tables (:mod:`aepromp.tables`): the declared schemas, reading and writing them, and
comparing the tables of two runs (the cluster run against the local one)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from aepromp.tables import (
    SCHEMAS,
    Schema,
    read_concat,
    read_provenance,
    read_table,
    table_differences,
    write_table,
)

#: The table of :func:`write_run`: a metric, its value and a run-specific path.
RUN_TABLE = Schema("t", {"metric": "str", "value": "float64", "path": "str"})
SCHEMA = Schema("example", {"sample_id": "string", "frame": "int32", "value": "float64",
                            "kept": "bool", "seed": "Int64"})  # fmt: skip


def write_run(root: Path, value: float, seconds: float, path: str) -> None:
    rows = pd.DataFrame({"metric": ["mse", "seconds"], "value": [value, seconds],
                         "path": [path, path]})  # fmt: skip
    write_table(rows, root / "results/tables/t.parquet", RUN_TABLE)


def test_runs_that_differ_only_in_paths_and_wall_times_are_equal(tmp_path: Path) -> None:
    write_run(tmp_path / "a", 0.5, 1.0, "/a/x")
    write_run(tmp_path / "b", 0.5, 7.0, "/b/x")
    assert table_differences(tmp_path / "a", tmp_path / "b", ["results/tables/t.parquet"]) == []


def test_a_changed_value_or_a_missing_table_is_named(tmp_path: Path) -> None:
    write_run(tmp_path / "a", 0.5, 1.0, "/a/x")
    write_run(tmp_path / "b", 0.6, 1.0, "/a/x")
    names = ["results/tables/t.parquet", "results/tables/u.parquet"]
    problems = table_differences(tmp_path / "a", tmp_path / "b", names)
    assert len(problems) == 2
    assert "results/tables/t.parquet" in problems[0]
    assert problems[1].startswith("results/tables/u.parquet: missing in")


# ---------------------------------------------------------------- schemas


def rows() -> pd.DataFrame:
    """Rows of :data:`SCHEMA` in another column order and with other dtypes."""
    return pd.DataFrame({"seed": [0, 1], "kept": [1, 0], "value": [1, 2], "frame": [3, 4],
                         "sample_id": ["a", "b"]})  # fmt: skip


def test_every_table_has_one_schema_under_its_name() -> None:
    assert all(name == schema.name for name, schema in SCHEMAS.items())
    assert {"split", "trajectories", "prediction", "generation"} <= set(SCHEMAS)


def test_conform_orders_and_casts_the_columns() -> None:
    table = SCHEMA.conform(rows())
    assert list(table.columns) == list(SCHEMA.columns)
    assert {c: str(t) for c, t in table.dtypes.items()} == {
        "sample_id": "string", "frame": "int32", "value": "float64", "kept": "bool",
        "seed": "Int64",
    }  # fmt: skip
    assert table["kept"].tolist() == [True, False] and table["value"].tolist() == [1.0, 2.0]
    empty = SCHEMA.empty()
    assert len(empty) == 0 and list(empty.dtypes) == list(table.dtypes)


def test_conform_refuses_missing_and_undeclared_columns_naming_them() -> None:
    missing = re.escape("example table lacks column(s) ['frame', 'kept']")
    with pytest.raises(ValueError, match=missing):
        SCHEMA.conform(rows().drop(columns=["kept", "frame"]))
    undeclared = re.escape("example table has undeclared column(s) ['path']")
    with pytest.raises(ValueError, match=undeclared):
        SCHEMA.conform(rows().assign(path="x"))
    with pytest.raises(ValueError, match=re.escape("the test table lacks column(s) ['seed']")):
        SCHEMA.require(rows().drop(columns="seed"), "the test")
    SCHEMA.require(rows().assign(path="x"))  # a reader needs the declared columns, no others


def test_write_table_refuses_a_table_of_other_columns_naming_the_file(tmp_path: Path) -> None:
    path = tmp_path / "out" / "example.parquet"
    with pytest.raises(ValueError, match=rf"cannot write {re.escape(str(path))}: .*\['seed'\]"):
        write_table(rows().drop(columns="seed"), path, SCHEMA)
    with pytest.raises(ValueError, match=rf"cannot write {re.escape(str(path))}: .*\['extra'\]"):
        write_table(rows().assign(extra=1.0), path, SCHEMA)
    assert not path.parent.exists()
    write_table(rows(), path, SCHEMA, step="test")
    back = read_table(path, SCHEMA)
    pd.testing.assert_frame_equal(back, SCHEMA.conform(rows()))
    assert read_provenance(path)["step"] == "test"


def test_read_table_with_a_schema_names_the_missing_column_and_the_file(tmp_path: Path) -> None:
    path = tmp_path / "example.parquet"
    rows().drop(columns="frame").to_parquet(path)
    expected = rf"^{re.escape(str(path))}: example table lacks column\(s\) \['frame'\]"
    with pytest.raises(ValueError, match=expected):
        read_table(path, SCHEMA)
    assert list(read_table(path).columns) == ["seed", "kept", "value", "sample_id"]
    assert list(read_table(path, SCHEMA, columns=["value"]).columns) == ["value"]


def test_read_concat_stacks_the_tables_and_refuses_none(tmp_path: Path) -> None:
    paths = [tmp_path / "a.parquet", tmp_path / "b.parquet"]
    for path, frame in zip(paths, (3, 4), strict=True):
        write_table(rows().assign(frame=frame), path, SCHEMA)
    table = read_concat(paths, SCHEMA)
    assert table["frame"].tolist() == [3, 3, 4, 4] and table.index.tolist() == [0, 1, 2, 3]
    with pytest.raises(ValueError, match="no example tables to gather"):
        read_concat([], SCHEMA)
    assert np.array_equal(read_concat(paths[:1], SCHEMA)["value"], [1.0, 2.0])
