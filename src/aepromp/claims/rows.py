"""The rows the claims compare, selected from the result tables.

A table that lacks a column or a metric that the claims read is a ``ValueError`` naming it
(a table of older code); a configuration that does not run the compared settings is
:class:`~aepromp.claims.rule.NotMeasured`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..grid import RUN_PARAMS, experiment_rows
from ..prediction.compare import common_trajectories
from .rule import NotMeasured, Tables

#: Each autoencoder with an LSTM decoder and its linear-decoder counterpart on the same LSTM
#: encoder (thesis figure 3.1).
DECODER_PAIRS = {"lstm": "lstm_ae_linear", "lstm_vae": "lstm_vae_linear"}


def table(tables: Tables, name: str, columns: Sequence[str]) -> pd.DataFrame:
    """The table ``name`` of ``tables``; ValueError naming the ``columns`` it lacks."""
    frame = tables[name]
    missing = [c for c in columns if c not in frame.columns]
    if missing:
        raise ValueError(f"{name} lacks the column(s) {missing} (written since issue 16)")
    return frame


def metric_rows(frame: pd.DataFrame, name: str, metrics: Sequence[str]) -> pd.DataFrame:
    """The rows of ``frame`` (the table ``name``) whose ``metric`` is one of ``metrics``;
    ValueError naming the metrics it has none of."""
    missing = [m for m in metrics if not (frame["metric"] == m).any()]
    if missing:
        present = sorted(frame["metric"].dropna().unique())
        raise ValueError(f"{name} has no rows of the metric(s) {missing} (it has {present})")
    return frame[frame["metric"].isin(list(metrics))]


def require(frame: pd.DataFrame, column: str, values: Sequence[object], what: str) -> None:
    """NotMeasured naming the ``values`` that no row of ``frame`` has in ``column``
    (``what``: the rows, for the message)."""
    missing = [v for v in values if not (frame[column] == v).any()]
    if missing:
        present = sorted(frame[column].dropna().unique())
        raise NotMeasured(f"{what} have no {column} {missing} (only {present})")


def having(frame: pd.DataFrame, column: str, values: Sequence[object], what: str) -> pd.DataFrame:
    """The rows of ``frame`` whose ``column`` is one of ``values``, each of which some row
    has (:func:`require`)."""
    require(frame, column, values, what)
    return frame[frame[column].isin(list(values))]


def log_ratio(numerator: pd.Series, denominator: pd.Series) -> pd.Series:
    """``log10(numerator / denominator)`` where both are given (aligned on their index)."""
    return np.log10(numerator / denominator).dropna()


# ---------------------------------------------------------------- autoencoders


def ae_values(tables: Tables, experiment: str, metrics: Sequence[str]) -> pd.DataFrame:
    """The per-run values of ``metrics`` of the autoencoder runs of ``experiment``: the run
    parameters, ``metric`` and ``value`` (``ae_grid`` rows without frame and joint of the
    runs that ``ae_runs`` lists for the experiment)."""
    grid = table(tables, "ae_grid", ["metric", "frame", "joint", "value", *RUN_PARAMS])
    runs = table(tables, "ae_runs", ["experiment", *RUN_PARAMS])
    grid = metric_rows(grid, "ae_grid", metrics)
    grid = grid[grid["frame"].isna() & grid["joint"].isna()]
    try:
        rows = experiment_rows(grid, runs, experiment)
    except ValueError as error:
        raise NotMeasured(str(error)) from None
    return rows[[*RUN_PARAMS, "metric", "value"]]


def per_model(rows: pd.DataFrame, metric: str, models: Sequence[str]) -> pd.DataFrame:
    """``metric`` of ``rows`` (:func:`ae_values`) as a table of seeds x ``models``
    (NotMeasured naming the models the rows lack)."""
    rows = having(rows[rows["metric"] == metric], "model", models, f"the {metric} rows")
    return rows.pivot(index="seed", columns="model", values="value")[list(models)]


def models_of(rows: pd.DataFrame) -> list[str]:
    """The models of ``rows``, in table order."""
    return list(dict.fromkeys(rows["model"]))


def split_ratio(rows: pd.DataFrame, small: pd.Series, varied: str) -> pd.Series:
    """Per cell of the run parameters but ``varied``: ``log10`` of the mean value of the
    ``small`` rows over that of the others (NotMeasured unless both exist)."""
    if not small.any() or small.all():
        raise NotMeasured(f"the grid does not vary {varied} across the compared bound")
    keys = [p for p in RUN_PARAMS if p != varied]
    means = [rows[mask].groupby(keys)["value"].mean() for mask in (small, ~small)]
    return log_ratio(*means)


# ---------------------------------------------------------------- prediction


#: The prediction rows the claims read: the error of the predicted frames (m²), and where
#: the ProMP lives, in the latent space (the basis sweep's stability).
PREDICTION_METRIC = "mse"
LATENT_METRIC = "mse_latent"
#: The columns of the prediction table that the claims read.
PREDICTION_COLUMNS = ("experiment", "space", "method", "kl_factor", "seed", "action",
                      "sample_id", "observed", "estimate", "promp_basis", "n_basis", "width",
                      "metric", "value", "status")  # fmt: skip


def thesis_estimate(rows: pd.DataFrame) -> pd.DataFrame:
    """The rows of the thesis' estimate: the posterior samples' mean error (``sample``)
    where a method has it in a space, else its only estimate (``mean``: the deterministic
    baselines)."""
    sampled = rows.loc[rows["estimate"] == "sample", ["space", "method"]].drop_duplicates()
    has_sample = pd.MultiIndex.from_frame(rows[["space", "method"]]).isin(
        pd.MultiIndex.from_frame(sampled)
    )
    return rows[np.where(has_sample, rows["estimate"] == "sample", rows["estimate"] == "mean")]


def prediction_rows(
    tables: Tables, experiment: str, methods: Sequence[str], spaces: Sequence[str] | None = None
) -> pd.DataFrame:
    """The ``mse`` rows (:func:`thesis_estimate`) of ``experiment`` of ``methods`` (in
    ``spaces``, if given)."""
    rows = table(tables, "prediction", PREDICTION_COLUMNS)
    rows = metric_rows(rows, "prediction", [PREDICTION_METRIC])
    rows = having(rows, "experiment", [experiment], "the prediction rows")
    rows = having(rows[rows["experiment"] == experiment], "method", methods,
                  f"the {experiment} predictions")  # fmt: skip
    if spaces is not None:
        rows = having(rows, "space", spaces, f"the {experiment} predictions")
    return thesis_estimate(rows)


def mean_errors(rows: pd.DataFrame, compared: Sequence[str], by: Sequence[str]) -> pd.Series:
    """The mean error per group of ``by`` over the trajectories that every group of
    ``compared`` scored (:func:`aepromp.prediction.compare.common_trajectories`)."""
    common = common_trajectories(rows, compared)
    if common.empty:
        raise NotMeasured(f"no test trajectory that every {' x '.join(compared)} scored")
    return common.groupby(list(by), dropna=False)["value"].mean()


def observed_bounds(rows: pd.DataFrame) -> tuple[int, int]:
    """The fewest and the most observed frames of ``rows``."""
    return int(rows["observed"].min()), int(rows["observed"].max())


# ---------------------------------------------------------------- timing and generation


def prediction_seconds(tables: Tables) -> pd.Series:
    """Seconds to predict one trajectory on the thesis' path (``path`` full: condition on the
    observed frames, then predict), one at a time (``mode`` single), per method, space and
    observed frames."""
    rows = table(tables, "prediction_timing", ["method", "space", "mode", "path", "observed",
                                               "seconds"])  # fmt: skip
    rows = rows[(rows["path"] == "full") & (rows["mode"] == "single")]
    if rows.empty:
        raise NotMeasured("prediction_timing has no row of path full and mode single")
    return rows.groupby(["method", "space", "observed"])["seconds"].mean()


def generation_seconds(tables: Tables) -> pd.Series:
    """Seconds to generate one motion one at a time (``mode`` single), per model and space."""
    rows = table(tables, "generation_timing", ["model", "space", "mode", "seconds"])
    rows = rows[rows["mode"] == "single"]
    if rows.empty:
        raise NotMeasured("generation_timing has no row of mode single")
    return rows.groupby(["model", "space"])["seconds"].mean()


def generation_values(
    tables: Tables, metric: str, models: Sequence[str], name: str = "generation"
) -> pd.DataFrame:
    """``metric`` of the generated motion of all actions (``action`` all) of ``models`` (their
    AE-ProMPs) in the table ``name`` (``generation``, or ``generation_future``), mean over
    the generation seeds, as a table of AE seeds x models."""
    rows = table(tables, name, ["model", "space", "seed", "generation_seed", "action",
                                "metric", "value"])  # fmt: skip
    rows = metric_rows(rows, name, [metric])
    rows = rows[(rows["action"] == "all") & (rows["model"] == rows["space"])]
    rows = having(rows, "model", models, f"the generated {metric} rows")
    means = rows.groupby(["seed", "model"])["value"].mean()
    return means.unstack("model")[list(models)]
