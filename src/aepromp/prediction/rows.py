"""The rows of the prediction table (:data:`aepromp.tables.PREDICTION`): one per test
trajectory x number of observed frames x estimate x metric (and predicted frame), keyed by
the experiment, the space, the method and the autoencoder run."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from ..actions import action_name
from ..grid import RUN_PARAMS, experiment_rows
from ..primitives import PrimitiveSettings
from ..tables import PREDICTION, PROMP_NOISE
from .cases import Batch
from .protocol import Scores

#: The key columns of the prediction table: the experiment, the space and method, and the
#: autoencoder run (null for the joint space). The rows of a batch (:func:`score_rows`) have
#: the other columns.
KEY_COLUMNS: tuple[str, ...] = ("experiment", "space", "method", *RUN_PARAMS, "epochs")


@dataclass(frozen=True)
class Rows:
    """Rows of the prediction table (its columns but :data:`KEY_COLUMNS`) column by column:
    ``n`` rows whose ``columns`` are each an ``(n,)`` array or one value for every row.
    A space's thousands of blocks of rows become one table in :func:`typed`: a pandas
    frame per block cost more than the predictions (issue 30's profiles)."""

    n: int
    columns: Mapping[str, Any]


def score_rows(
    batch: Batch,
    k: int,
    estimate: str,
    settings: PrimitiveSettings | None,
    scores: Scores,
    *,
    latent_metric: bool = True,
    per_frame: bool = True,
    jumps: bool = True,
) -> list[Rows]:
    """Tidy rows of one batch: per trajectory ``mse`` (and ``mse_latent`` when
    ``latent_metric``; ``start_jump`` and ``velocity_jump`` when ``jumps``) and, when
    ``per_frame``, one ``mse_frame`` row per predicted frame with its frame index.
    ``settings`` None: not a primitive (null ``promp_basis``, ``n_basis``, ``width``)."""
    metrics = {"mse": scores.mse, **({"mse_latent": scores.mse_latent} if latent_metric else {})}
    if jumps:
        metrics.update(start_jump=scores.start_jump, velocity_jump=scores.velocity_jump)
    parts = metric_rows(batch, k, estimate, settings, metrics, scores.status)
    if per_frame:
        frames = np.arange(k, batch.trajectories.shape[1])
        parts.append(_rows(batch, k, estimate, settings, "mse_frame", scores.mse_frame, frames,
                           scores.status))  # fmt: skip
    return parts


def metric_rows(
    batch: Batch,
    k: int,
    estimate: str,
    settings: PrimitiveSettings | None,
    metrics: Mapping[str, np.ndarray],
    status: np.ndarray,
    variant: str | None = None,
) -> list[Rows]:
    """One row per trajectory and metric of ``metrics`` (name -> ``(B,)`` values);
    ``variant`` names the predictive distribution of ``predictive`` rows
    (:mod:`aepromp.prediction.uncertainty`)."""
    return [
        _rows(batch, k, estimate, settings, metric, np.asarray(values, dtype=np.float64)[:, None],
              None, status, variant)
        for metric, values in metrics.items()
    ]  # fmt: skip


def _rows(
    batch: Batch,
    k: int,
    estimate: str,
    settings: PrimitiveSettings | None,
    metric: str,
    values: np.ndarray,
    frames: np.ndarray | None,
    status: np.ndarray,
    variant: str | None = None,
) -> Rows:
    """Rows of one metric: ``values`` ``(B, F)`` for ``F`` frames (or one value, F = 1)."""
    n, width = values.shape
    n_frames = batch.trajectories.shape[1]
    basis = (None, None, None) if settings is None else settings.basis_columns
    return Rows(n * width, {
        "action": batch.action, "action_name": action_name(batch.action),
        "sample_id": np.repeat(np.asarray(batch.sample_ids, dtype=object), width),
        "observed": k, "observed_fraction": k / n_frames, "estimate": estimate,
        "variant": variant, "promp_basis": basis[0], "n_basis": basis[1], "width": basis[2],
        "metric": metric, "frame": None if frames is None else np.tile(frames, n),
        "value": values.ravel(), "status": np.repeat(np.asarray(status, dtype=object), width),
    })  # fmt: skip


def failed_rows(
    batch: Batch,
    k: int,
    settings: PrimitiveSettings,
    error: Exception,
    estimate: str = "mean",
    *,
    latent_metric: bool,
) -> list[Rows]:
    """Rows of a batch whose ProMP could not be fitted, conditioned or sampled for
    ``estimate`` (status "failed: <error>")."""
    n = len(batch.sample_ids)
    status = np.full(n, f"failed: {error}", dtype=object)
    nan = np.full(n, np.nan)
    scores = Scores(nan, nan, nan[:, None], status, nan, nan)
    return score_rows(batch, k, estimate, settings, scores, latent_metric=latent_metric,
                      per_frame=False, jumps=False)  # fmt: skip


#: The columns of :class:`Rows`, in the order of the prediction table.
ROW_COLUMNS: tuple[str, ...] = tuple(c for c in PREDICTION.columns if c not in KEY_COLUMNS)


def _column(parts: Sequence[Rows], name: str) -> np.ndarray:
    """One column of all ``parts``: their arrays joined, a part's one value repeated."""
    sizes = [part.n for part in parts]
    values = [part.columns[name] for part in parts]
    if not any(isinstance(value, np.ndarray) for value in values):
        return np.repeat(np.array(values, dtype=object), sizes)
    return np.concatenate([value if isinstance(value, np.ndarray)
                           else np.full(size, value, dtype=object)
                           for value, size in zip(values, sizes, strict=True)])  # fmt: skip


def typed(parts: Sequence[Rows]) -> pd.DataFrame:
    """The rows of ``parts`` as one table with the column types of the prediction table
    (:data:`aepromp.tables.PREDICTION`), its key columns left out."""
    table = pd.DataFrame({name: _column(parts, name) for name in ROW_COLUMNS})
    return table.astype({column: PREDICTION.columns[column] for column in ROW_COLUMNS})


def with_keys(
    rows: pd.DataFrame,
    *,
    experiment: str | None,
    space: str,
    method: str,
    run: Mapping[str, Any] | None = None,
    epochs: int | None = None,
) -> pd.DataFrame:
    """``rows`` with the :data:`KEY_COLUMNS` in front (the prediction table,
    :data:`aepromp.tables.PREDICTION`); ``run`` holds the autoencoder run parameters (for
    the joint space None, or its replicate's seed: :func:`replicate_run`) and
    ``experiment`` may be left null for the gather step to fill in
    (:func:`label_experiments`)."""
    keys = dict.fromkeys(KEY_COLUMNS)
    keys.update(run or {})
    keys.update(experiment=experiment, space=space, method=method, epochs=epochs if run else None)
    front = pd.DataFrame({name: [value] * len(rows) for name, value in keys.items()})
    return PREDICTION.conform(pd.concat([front, rows.reset_index(drop=True)], axis=1))


def replicate_run(run: Mapping[str, Any] | None, replicate: int | None) -> dict[str, Any] | None:
    """The run keys of a space's rows: its autoencoder ``run``, or for the joint space only
    the ``seed`` of its replicate (None outside the replicates)."""
    if run is not None or replicate is None:
        return None if run is None else dict(run)
    return {"seed": replicate}


def noise_choice_keys(
    choices: pd.DataFrame,
    *,
    method: str,
    space: str,
    run: Mapping[str, Any] | None = None,
    epochs: int | None = None,
) -> pd.DataFrame:
    """The candidates of the noise model of primitive ``method`` in a space
    (:func:`~aepromp.prediction.uncertainty.choose_noise`) with the primitive, the space and
    its autoencoder run in front (:data:`aepromp.tables.PROMP_NOISE`)."""
    keys = {**dict.fromkeys(RUN_PARAMS), **(run or {}), "method": method, "space": space,
            "epochs": epochs if run else None}  # fmt: skip
    front = pd.DataFrame({name: [value] * len(choices) for name, value in keys.items()})
    return PROMP_NOISE.conform(pd.concat([front, choices.reset_index(drop=True)], axis=1))


#: The experiments of ``ae_runs`` whose runs the prediction protocol runs in (the rows of
#: the basis sweep carry their experiment already).
PREDICTION_EXPERIMENTS: tuple[str, ...] = ("main", "kl", "future")


def label_experiments(
    rows: pd.DataFrame, runs: pd.DataFrame, experiments: Sequence[str]
) -> pd.DataFrame:
    """Rows whose ``experiment`` is null, once per experiment of ``experiments`` that uses
    their autoencoder run (``runs``: ``ae_runs.parquet``), with ``experiment`` set; rows
    with an experiment pass unchanged."""
    labelled, unlabelled = rows[rows["experiment"].notna()], rows[rows["experiment"].isna()]
    parts = [labelled]
    for experiment in experiments:
        used = runs[runs["experiment"] == experiment]
        if used.empty or unlabelled.empty:
            continue
        chosen = experiment_rows(unlabelled.drop(columns="experiment"), used, experiment)
        parts.append(chosen.assign(experiment=experiment)[list(rows.columns)])
    used = runs.loc[runs["experiment"].isin(list(experiments)), list(RUN_PARAMS)]
    nowhere = unlabelled.merge(used.drop_duplicates(), how="left", on=list(RUN_PARAMS),
                               indicator=True)  # fmt: skip
    if (nowhere["_merge"] == "left_only").any():
        raise ValueError(f"prediction rows of autoencoder runs that none of the experiments"
                         f" {list(experiments)} uses")  # fmt: skip
    return PREDICTION.conform(pd.concat(parts, ignore_index=True))
