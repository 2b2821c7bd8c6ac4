"""Comparing predictors on the same trajectories (:mod:`aepromp.prediction.compare`)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from aepromp.prediction.compare import common_trajectories, failure_rates
from prediction_tables import prediction_table, spoil

COMPARED = ["method", "space"]


def _table() -> pd.DataFrame:
    """promp in two spaces (the AE space with two seeds) and gru in the AE space, on 2
    actions x 2 observed x 3 samples = 12 trajectories."""
    promp = prediction_table(spaces=("joint", "linear"), seeds=(0, 1))
    gru = prediction_table(spaces=("linear",), seeds=(0,), methods=("gru",))
    return pd.concat([promp, gru], ignore_index=True)


def _trajectories(rows: pd.DataFrame) -> set[tuple[str, int]]:
    return set(zip(rows["sample_id"], rows["observed"], strict=True))


def test_all_scored_keeps_every_row() -> None:
    table = _table()
    kept = common_trajectories(table, COMPARED)
    pd.testing.assert_frame_equal(kept, table)
    rates = failure_rates(table, COMPARED)
    assert rates["failure_rate"].eq(0.0).all()
    assert rates.set_index(COMPARED)["n"].to_dict() == {
        ("gru", "linear"): 12, ("promp", "joint"): 12, ("promp", "linear"): 24,
    }  # fmt: skip


def test_a_failure_of_one_group_drops_the_trajectory_from_every_group() -> None:
    table = _table()
    first = table.iloc[0]
    one = (table["sample_id"] == first["sample_id"]) & (table["observed"] == first["observed"])
    diverged = spoil(table, table.index[one & (table["method"] == "gru")], "diverged")
    kept = common_trajectories(diverged, COMPARED)
    assert _trajectories(kept) == _trajectories(table) - {(first["sample_id"], first["observed"])}
    assert len(kept) == len(table) - one.sum()
    # one seed of an AE space failing is enough: the group did not score all its rows
    seed = one & (table["space"] == "linear") & (table["seed"] == 1) & (table["method"] == "promp")
    nan = spoil(table, table.index[seed], "nan")
    assert len(common_trajectories(nan, COMPARED)) == len(table) - one.sum()
    rates = failure_rates(nan, COMPARED).set_index(COMPARED)
    assert rates.loc[("promp", "linear"), "failures"] == 1
    assert np.isclose(rates.loc[("promp", "linear"), "failure_rate"], 1 / 24)
    assert rates.loc[("gru", "linear"), "failures"] == 0


def test_non_finite_value_and_missing_rows_are_not_scored() -> None:
    table = _table()
    infinite = table.copy()
    infinite.loc[0, "value"] = np.inf  # status says ok, the value says otherwise
    dropped = common_trajectories(infinite, COMPARED)
    assert len(dropped) < len(table)
    assert failure_rates(infinite, COMPARED)["failures"].sum() == 1
    # a trajectory that gru never predicted is not common
    gru = (table["method"] == "gru") & (table["sample_id"] == table.loc[0, "sample_id"])
    kept = common_trajectories(table[~gru], COMPARED)
    assert table.loc[0, "sample_id"] not in set(kept["sample_id"])
    assert len(kept) == len(table[~gru]) - 3 * 2  # promp joint + 2 seeds, both observed


def test_other_statuses_and_groups_with_missing_keys() -> None:
    table = _table()
    # "failed: ..." rows of the sweep have no value: a failure too
    failed = spoil(table, table.index[:1], "failed: singular")
    assert failure_rates(failed, COMPARED)["failures"].sum() == 1
    # the joint space has NA model columns: still one group of its own
    rates = failure_rates(table, ["method", "model"])
    assert len(rates) == 3 and rates["model"].isna().sum() == 1
    assert len(common_trajectories(table.iloc[:0], COMPARED)) == 0
