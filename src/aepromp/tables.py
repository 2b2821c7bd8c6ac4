"""Parquet tables of the pipeline: one declared schema per table, read/write, provenance.

Every table the pipeline writes has one :class:`Schema` here: its columns in order and their
pandas dtypes. Its writer passes the schema to :func:`write_table` (which refuses a table
with other columns and casts to the declared dtypes) and its readers to :func:`read_table`
or :meth:`Schema.require` (which name the columns a table lacks). Tables are tidy: one row
per observation, typed columns, no pickles (docs/architecture.md, "Table contracts").
Where each table lives is :mod:`aepromp.layout`'s business.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from .skeleton import JOINT_NAMES

#: The 75 coordinate columns of a skeleton frame, ``x, y, z`` interleaved per joint in NTU
#: joint order (metres), and the 25 tracking states.
COORD_COLUMNS: list[str] = [f"{joint}_{axis}" for joint in JOINT_NAMES for axis in "xyz"]
STATE_COLUMNS: list[str] = [f"{joint}_state" for joint in JOINT_NAMES]


@dataclass(frozen=True)
class Schema:
    """One table's columns, in order, and their pandas dtypes (``"str"`` is pandas' default
    text dtype, ``"string"`` the one with ``pd.NA``; capitalised integer and float dtypes
    are nullable)."""

    name: str
    columns: Mapping[str, str]

    def require(self, table: pd.DataFrame, what: str | None = None) -> None:
        """Raise ValueError naming the declared columns that ``table`` lacks."""
        missing = [c for c in self.columns if c not in table.columns]
        if missing:
            raise ValueError(
                f"{what or self.name} table lacks column(s) {missing}; has {list(table.columns)}"
            )

    def conform(self, table: pd.DataFrame) -> pd.DataFrame:
        """``table`` with exactly the declared columns, in order, cast to their dtypes;
        raises ValueError naming missing or undeclared columns."""
        self.require(table)
        extra = [c for c in table.columns if c not in self.columns]
        if extra:
            raise ValueError(f"{self.name} table has undeclared column(s) {extra}")
        return table[list(self.columns)].astype(dict(self.columns))

    def empty(self) -> pd.DataFrame:
        """A table of this schema without rows."""
        return pd.DataFrame({c: pd.Series(dtype=t) for c, t in self.columns.items()})


def _coordinates(dtype: str = "float32") -> dict[str, str]:
    return dict.fromkeys(COORD_COLUMNS, dtype)


#: The parameters that identify an autoencoder run, in the order of the run directories,
#: with their dtypes in the per-run tables (:mod:`aepromp.grid` builds the runs).
RUN_COLUMNS = {
    "model": "str", "latent": "int64", "hidden": "int64", "batch_size": "int64",
    "seq_len": "int64", "kl_factor": "float64", "init_state": "str", "seed": "int64",
}  # fmt: skip
_SAMPLE = {
    "sample_id": "string", "setup": "Int16", "camera": "Int16", "performer": "Int16",
    "replication": "Int16", "action": "string", "action_name": "string", "n_frames": "int32",
    "n_bodies": "int32", "source": "string",
}  # fmt: skip
_FRAMES = {"sample_id": "str", "body_id": "int64", "frame": "int32", **_coordinates(),
           **dict.fromkeys(STATE_COLUMNS, "int8")}  # fmt: skip

MANIFEST = Schema("manifest", {
    "sample_id": "str", "setup": "int64", "camera": "int64", "performer": "int64",
    "replication": "int64", "action": "str", "n_frames": "int64", "idle_frames": "int64",
    "sitting": "bool", "left_handed": "bool", "fault": "str", "performer_height": "float64",
})  # fmt: skip
SAMPLES = Schema("samples", {**_SAMPLE, "status": "string", "path": "string"})
FRAMES = Schema("frames", _FRAMES)
KEPT = Schema("kept", _FRAMES)
FILTER_REPORT = Schema("filter_report", {
    **_SAMPLE, "status": "str", "path": "string", "detail": "str", "main_body_id": "Int64",
    "n_frames_main": "Int64",
})  # fmt: skip
DROPPED_BODIES = Schema("dropped_bodies", {"sample_id": "str", "body_id": "int64",
                                           "reason": "str"})  # fmt: skip
TRAJECTORIES = Schema("trajectories", {"sample_id": "str", "frame": "int32", **_coordinates()})
TRIMS = Schema("trims", {
    "sample_id": "string", "status": "string", "detail": "string", "n_frames_in": "int64",
    "n_interpolated_frames": "int64", "trim_frame": "Int64", "n_frames_after_trim": "Int64",
    "n_padded": "Int64", "speed_crossed": "boolean", "yaw_deg": "Float64",
})  # fmt: skip
SPLIT = Schema("split", {"sample_id": "string", "action": "string", "performer": "Int16",
                         "split": "string", "validation": "bool",
                         "promp_demo": "bool"})  # fmt: skip
FILTER_SUMMARY = Schema("filter_summary", {"action": "string", "action_name": "str",
                                           "status": "str", "count": "int64"})  # fmt: skip
DATA_REALISM = Schema("data_realism", {
    "source": "str", "action": "str", "action_name": "str", "sample_id": "str", "metric": "str",
    "value": "float64", "reference_low": "float64", "reference_high": "float64",
})  # fmt: skip
#: One autoencoder run's test metrics (``results/ae/<run>/metrics.parquet``); ``ae_grid``
#: gathers them.
AE_METRICS = Schema("ae_metrics", {
    "metric": "string", "frame": "Int64", "joint": "string", "value": "float64", **RUN_COLUMNS,
    "epochs": "int64",
})  # fmt: skip
AE_GRID = Schema("ae_grid", AE_METRICS.columns)
AE_HISTORY = Schema("ae_history", {
    "epoch": "int64", "train_loss": "float64", "train_mse": "float64", "train_kl": "float64",
    "test_mse": "float64", "seconds": "float64", **RUN_COLUMNS,
})  # fmt: skip
AE_RUNS = Schema("ae_runs", {"experiment": "string", **RUN_COLUMNS, "model": "string",
                             "init_state": "string"})  # fmt: skip
AE_LATENT2D = Schema("ae_latent2d", {
    "model": "str", "action": "str", "action_name": "str", "sample_id": "str", "frame": "int64",
    "z0": "float32", "z1": "float32",
})  # fmt: skip
#: Every prediction (one per test trajectory x method x observed x seed x metric); the
#: per-space parts (``results/prediction/<run>/*.parquet``) have the same columns.
PREDICTION = Schema("prediction", {
    "experiment": "string", "space": "string", "method": "string", "model": "string",
    "latent": "Int64", "hidden": "Int64", "batch_size": "Int64", "seq_len": "Int64",
    "kl_factor": "Float64", "init_state": "string", "seed": "Int64", "epochs": "Int64",
    "action": "string", "action_name": "string", "sample_id": "string", "observed": "int64",
    "observed_fraction": "float64", "estimate": "string", "variant": "string",
    "promp_basis": "string",
    "n_basis": "Int64", "width": "Float64", "metric": "string", "frame": "Int64",
    "value": "float64", "status": "string",
})  # fmt: skip
PROMP_NOISE = Schema("promp_noise", {
    "method": "string", "space": "string", "model": "string", "latent": "Int64", "hidden": "Int64",
    "batch_size": "Int64", "seq_len": "Int64", "kl_factor": "Float64", "init_state": "string",
    "seed": "Int64", "epochs": "Int64", "shrinkage": "float64", "noise_scale": "float64",
    "nll": "float64", "chosen": "bool",
})  # fmt: skip
PREDICTION_TIMING = Schema("prediction_timing", {
    "method": "str", "space": "str", "action": "str", "path": "str", "mode": "str",
    "observed": "int64", "seconds": "float64", "repeats": "int64", "n_trajectories": "int64",
    "threads": "int64",
})  # fmt: skip
#: The joints whose 95 % band the prediction pictures draw (``band_<joint>`` columns, m).
BAND_JOINTS = ("hand_left", "hand_right")
PREDICTION_PICTURES = Schema("prediction_pictures", {
    "figure": "str", "label": "str", "order": "int64", "sample_id": "str", "action": "str",
    "observed": "int64", "mse": "float64", "seconds": "float64", "frame": "int64",
    **_coordinates(), **{f"band_{joint}": "float64" for joint in BAND_JOINTS},
})  # fmt: skip
BASELINE_HISTORY = Schema("baseline_history", {
    "epoch": "int64", "train_mse": "float64", "val_mse": "float64", "seconds": "float64",
    "best_epoch": "int64", "method": "str", **RUN_COLUMNS,
})  # fmt: skip
CLASSIFIER_HISTORY = Schema("classifier_history", {
    "epoch": "int64", "train_loss": "float64", "val_loss": "float64", "val_accuracy": "float64",
    "seconds": "float64", "best_epoch": "int64",
})  # fmt: skip
#: The evaluation classifier's accuracy and share of saturated features per split part.
CLASSIFIER_ACCURACY = Schema("classifier_accuracy", {
    "part": "str", "metric": "str", "value": "float64", "n": "int64",
})  # fmt: skip
_QUALITY = {
    "model": "string", "space": "string", "seed": "int64", "generation_seed": "int64",
    "action": "string", "metric": "string", "value": "float64", "n": "int64",
}  # fmt: skip
#: Generated-motion quality of one generation job (``results/generation/<run>/quality.parquet``).
GENERATION_PART = Schema("generation_part", _QUALITY)
#: Generated-motion quality of every job, each row with the mean and the 95 % interval
#: (:func:`aepromp.intervals.seed_interval`) of its generator, action and metric over all
#: its AE seeds x generation seeds (``n_values`` values).
GENERATION = Schema("generation", {
    **_QUALITY, "mean": "float64", "ci_low": "float64", "ci_high": "float64",
    "n_values": "int64",
})  # fmt: skip
#: The generation and its examples of the thesis' future work (experiment "future" of
#: :mod:`aepromp.grid`): the rows of ``generation`` and ``generation_examples``, kept apart so
#: that the thesis' figures and claims show its own generators.
GENERATION_FUTURE = Schema("generation_future", GENERATION.columns)
#: The quality metrics of graded corruptions of real test motion (all actions).
METRIC_SENSITIVITY = Schema("metric_sensitivity", {
    "corruption": "str", "strength": "float64", "generation_seed": "int64", "metric": "str",
    "value": "float64", "n": "int64",
})  # fmt: skip
GENERATION_TIMING = Schema("generation_timing", {
    "model": "str", "space": "str", "mode": "str", "seconds": "float64", "repeats": "int64",
    "n_trajectories": "int64", "threads": "int64",
})  # fmt: skip
#: The thesis' claims checked against the result tables (:mod:`aepromp.claims`).
CLAIMS = Schema("claims", {
    "claim_id": "str", "claim": "str", "section": "str", "quantity": "str", "thesis": "str",
    "threshold": "float64", "side": "str",
    "measured": "float64", "ci_low": "float64", "ci_high": "float64", "margin": "float64",
    "margin_reason": "str", "p_improvement": "float64", "n_units": "int64", "verdict": "str",
    "timed": "bool", "figure": "str", "data_source": "str", "commit": "str",
})  # fmt: skip
#: Every unit's value of every measured claim, and every condition's mean over the units
#: (:func:`aepromp.claims.claims_table`): ``breakdown`` "unit" or "condition", the ``label``
#: as ``name=value`` of the measure's index levels (e.g. ``seed=0``, ``space=lstm``), the
#: ``measured`` value and whether the claim is ``timed`` (of wall times: run-specific).
CLAIM_UNITS = Schema("claim_units", {"claim_id": "str", "breakdown": "str", "label": "str",
                                     "measured": "float64", "timed": "bool"})  # fmt: skip
GENERATION_EXAMPLES = Schema("generation_examples", {
    "model": "str", "space": "str", "seed": "int64", "action": "str", "sample": "int64",
    "frame": "int64", **_coordinates(),
})  # fmt: skip
GENERATION_FUTURE_EXAMPLES = Schema("generation_future_examples", GENERATION_EXAMPLES.columns)

#: Every schema by table name.
SCHEMAS: dict[str, Schema] = {
    schema.name: schema
    for schema in (
        MANIFEST, SAMPLES, FRAMES, KEPT, FILTER_REPORT, DROPPED_BODIES, TRAJECTORIES, TRIMS,
        SPLIT, FILTER_SUMMARY, DATA_REALISM, AE_METRICS, AE_GRID, AE_HISTORY, AE_RUNS,
        AE_LATENT2D, PREDICTION, PROMP_NOISE, PREDICTION_TIMING, PREDICTION_PICTURES,
        BASELINE_HISTORY,
        CLASSIFIER_HISTORY, CLASSIFIER_ACCURACY, GENERATION_PART, GENERATION,
        METRIC_SENSITIVITY, GENERATION_TIMING, GENERATION_EXAMPLES, GENERATION_FUTURE,
        GENERATION_FUTURE_EXAMPLES, CLAIMS, CLAIM_UNITS,
    )
}  # fmt: skip


def provenance(**extra: object) -> dict[str, str]:
    """Run metadata stored in a table's Parquet schema: package versions and ``extra``.

    Deterministic (no timestamps), so that the same config gives identical files.
    """
    import pyarrow

    from . import __version__

    meta: dict[str, object] = {
        "aepromp": __version__,
        "numpy": np.__version__,
        "pandas": pd.__version__,
        "pyarrow": pyarrow.__version__,
    }
    meta.update(extra)
    return {"aepromp.provenance": json.dumps(meta, sort_keys=True, default=str)}


def write_table(df: pd.DataFrame, path: str | Path, schema: Schema, **metadata: object) -> None:
    """Write ``df`` as Parquet (zstd) with provenance metadata, conformed to its ``schema``
    (:meth:`Schema.conform`); creates parent folders."""
    path = Path(path)
    try:
        df = schema.conform(df)
    except ValueError as error:
        raise ValueError(f"cannot write {path}: {error}") from None
    path.parent.mkdir(parents=True, exist_ok=True)
    table = pa.Table.from_pandas(df, preserve_index=False)
    schema_meta = dict(table.schema.metadata or {})
    schema_meta.update({k.encode(): v.encode() for k, v in provenance(**metadata).items()})
    pq.write_table(table.replace_schema_metadata(schema_meta), path, compression="zstd")


def read_table(
    path: str | Path,
    schema: Schema | None = None,
    columns: Sequence[str] | None = None,
    where: Mapping[str, Sequence[object]] | None = None,
) -> pd.DataFrame:
    """Read a Parquet table written by :func:`write_table` (only ``columns``, if given, and
    only the rows whose column ``c`` is one of ``where[c]``, for every ``c`` of ``where``);
    with its ``schema``, a table that lacks a declared column is refused, naming the file."""
    filters = [(column, "in", list(values)) for column, values in (where or {}).items()]
    table = pd.read_parquet(path, columns=list(columns) if columns is not None else None,
                            filters=filters or None)  # fmt: skip
    if schema is not None and columns is None:
        try:
            schema.require(table)
        except ValueError as error:
            raise ValueError(f"{path}: {error}") from None
    return table


def condition_values(value: object) -> list[object]:
    """The values a row condition allows (a ``where`` of :func:`read_table`, a condition of
    :func:`aepromp.figures.select.matching`): those of a tuple, else ``value`` alone."""
    return list(value) if isinstance(value, tuple) else [value]


def read_concat(paths: Sequence[str | Path], schema: Schema) -> pd.DataFrame:
    """The tables at ``paths`` (each of ``schema``, :func:`read_table`) one after another."""
    if not paths:
        raise ValueError(f"no {schema.name} tables to gather")
    return pd.concat([read_table(path, schema) for path in paths], ignore_index=True)


def gather_sorted(
    paths: Sequence[str | Path],
    out: str | Path,
    schema: Schema,
    by: Sequence[str],
    **metadata: object,
) -> int:
    """Write the tables at ``paths`` (parts of one table of ``schema``, each written by
    :func:`write_table`) as one table at ``out``, its rows sorted by the columns ``by``; the
    number of rows. A part that lacks a column of ``schema`` is refused, naming the file.

    In Arrow, without pandas: the peak memory is about twice the gathered table's, so that
    the parts of all NTU RGB-D 120 actions gather within a few GB."""
    if not paths:
        raise ValueError(f"no tables to gather into {out}")
    parts = [pq.read_table(path) for path in paths]
    for path, part in zip(paths, parts, strict=True):
        missing = [column for column in schema.columns if column not in part.column_names]
        if missing:
            raise ValueError(f"{path}: the {schema.name} table lacks column(s) {missing}")
    table = pa.concat_tables(parts, promote_options="permissive")
    table = table.sort_by([(column, "ascending") for column in by])
    largest = max(parts, key=lambda part: part.num_rows)  # an empty part may lack types
    schema_meta = dict(largest.schema.metadata or {})
    schema_meta.update({k.encode(): v.encode() for k, v in provenance(**metadata).items()})
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    pq.write_table(table.replace_schema_metadata(schema_meta), out, compression="zstd")
    return table.num_rows


def read_provenance(path: str | Path) -> dict[str, object]:
    """The provenance metadata of a table written by :func:`write_table`."""
    meta = pq.read_schema(path).metadata or {}
    raw = meta.get(b"aepromp.provenance")
    return json.loads(raw) if raw else {}


#: Columns that may differ between two runs of the same config: file paths and wall times,
#: and the commit the claims came from.
RUN_SPECIFIC_COLUMNS: tuple[str, ...] = ("path", "seconds", "commit")
#: The columns of a claim's measurement (``claims``, ``claim_units``): run-specific in the
#: rows of a claim of wall times (``timed``), deterministic in the others.
CLAIM_MEASURED_COLUMNS: tuple[str, ...] = ("measured", "ci_low", "ci_high", "p_improvement",
                                           "verdict")  # fmt: skip


def deterministic_part(table: pd.DataFrame) -> pd.DataFrame:
    """``table`` without what may differ between runs of the same config and seed: the
    :data:`RUN_SPECIFIC_COLUMNS`, the rows whose ``metric`` is ``seconds``, and the
    measurement (:data:`CLAIM_MEASURED_COLUMNS`) of the claims of wall times."""
    table = table.drop(columns=list(RUN_SPECIFIC_COLUMNS), errors="ignore")
    if "metric" in table:
        table = table[table["metric"] != "seconds"]
    if "timed" in table:
        timed = table["timed"].to_numpy(dtype=bool)
        measured = [c for c in CLAIM_MEASURED_COLUMNS if c in table]
        table = table.astype({c: "object" for c in measured if table[c].dtype != "float64"})
        table.loc[timed, measured] = np.nan
    return table.reset_index(drop=True)


def table_differences(a: str | Path, b: str | Path, names: Sequence[str]) -> list[str]:
    """Why the tables ``names`` (paths relative to the run directories ``a`` and ``b``)
    differ between the two runs, after :func:`deterministic_part`; empty if they are equal."""
    problems = []
    for name in names:
        paths = [Path(root) / name for root in (a, b)]
        missing = [str(path) for path in paths if not path.is_file()]
        if missing:
            problems.append(f"{name}: missing in {', '.join(missing)}")
            continue
        left, right = (deterministic_part(read_table(path)) for path in paths)
        try:
            pd.testing.assert_frame_equal(left, right, obj=name)
        except AssertionError as err:
            problems.append(str(err).strip().splitlines()[0])
    return problems
