"""Comparing predictors on the same trajectories (not in the thesis, which averages each
method over whatever it scored): the test trajectories that every compared method scored,
and each method's failure rate.

A method that diverges on the hard trajectories would otherwise be averaged over the easy
ones only and look better than a method that scored them all. So comparisons average over
:func:`common_trajectories` and report :func:`failure_rates` beside the means. A trajectory
is a test trajectory with a number of observed frames (``sample_id``, ``observed``).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

#: The columns that name one trajectory of a prediction table.
TRAJECTORY: tuple[str, ...] = ("sample_id", "observed")

#: The statuses of a prediction that was made but not scored
#: (:func:`aepromp.prediction.protocol.prediction_status`).
FAILED_STATUS: tuple[str, ...] = ("diverged", "nan")


def failed(rows: pd.DataFrame) -> np.ndarray:
    """Per row of a prediction table: True if its prediction failed (a status of
    :data:`FAILED_STATUS` or a value that is not finite)."""
    value = pd.to_numeric(rows["value"]).to_numpy(dtype=np.float64, na_value=np.nan)
    return rows["status"].isin(FAILED_STATUS).to_numpy(dtype=bool) | ~np.isfinite(value)


def common_trajectories(rows: pd.DataFrame, compared: Sequence[str]) -> pd.DataFrame:
    """The rows of ``rows`` (a prediction table of one metric) whose trajectory every
    group of the ``compared`` columns (e.g. ``["method", "space"]``) scored: every row of
    every group for that trajectory has not :func:`failed`. A trajectory that a group has
    no row of is not common either."""
    compared = list(compared)
    if rows.empty:
        return rows
    keys = [*compared, *TRAJECTORY]
    scored = rows[keys].assign(scored=~failed(rows))
    per_group = scored.groupby(keys, dropna=False, sort=False)["scored"].all()
    n_groups = rows.groupby(compared, dropna=False, sort=False).ngroups
    good = per_group[per_group].reset_index()
    counts = good.groupby(list(TRAJECTORY), sort=False).size()
    common = counts.index[counts.to_numpy() == n_groups]
    return rows[pd.MultiIndex.from_frame(rows[list(TRAJECTORY)]).isin(common)]


def failure_rates(rows: pd.DataFrame, compared: Sequence[str]) -> pd.DataFrame:
    """Per group of the ``compared`` columns of ``rows`` (a prediction table of one
    metric): its number of rows ``n``, of rows whose prediction :func:`failed`
    (``failures``) and their fraction ``failure_rate``."""
    compared = list(compared)
    counted = rows[compared].assign(failures=failed(rows))
    rates = counted.groupby(compared, dropna=False, sort=True).agg(
        n=("failures", "size"), failures=("failures", "sum")
    )
    rates = rates.reset_index().astype({"n": "int64", "failures": "int64"})
    rates["failure_rate"] = rates["failures"] / rates["n"]
    return rates[[*compared, "n", "failures", "failure_rate"]]
