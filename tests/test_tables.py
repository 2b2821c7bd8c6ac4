"""Comparing the tables of two runs (the cluster run against the local one)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from aepromp.tables import table_differences, write_table


def write_run(root: Path, value: float, seconds: float, path: str) -> None:
    rows = pd.DataFrame({"metric": ["mse", "seconds"], "value": [value, seconds],
                         "path": [path, path]})  # fmt: skip
    write_table(rows, root / "results/tables/t.parquet")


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
