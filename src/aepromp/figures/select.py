"""The rows a figure draws, selected once: the draw functions of the sections
(:mod:`aepromp.figures.data` ... :mod:`aepromp.figures.generation`) select here, then hand
the same rows to the plot function and to the caption facts (:mod:`aepromp.figures.facts`).
The plot functions only draw and check what they were given.

A selection that leaves nothing raises ValueError naming the first condition that emptied
it and the values present.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from ..grid import experiment_rows
from ..tables import (
    AE_GRID,
    AE_LATENT2D,
    AE_RUNS,
    GENERATION,
    GENERATION_EXAMPLES,
    PREDICTION,
    PREDICTION_PICTURES,
    condition_values,
)

if TYPE_CHECKING:
    from .draw import FigureInputs


def matching(table: pd.DataFrame, what: str, name: str, **conditions: object) -> pd.DataFrame:
    """The rows of ``table`` (named ``name``) whose columns equal ``conditions`` (applied
    in order; a tuple: one of its values); ValueError naming the first condition that
    leaves no row and the values present."""
    rows, chosen = table, []
    for column, value in conditions.items():
        matched = rows[rows[column].isin(condition_values(value))]
        if matched.empty:
            present = sorted(rows[column].dropna().astype(str).unique())
            among = f" among the rows with {', '.join(chosen)}" if chosen else ""
            raise ValueError(
                f"{what}: no {name} rows with {column} {value!r}{among} (present: {present})"
            )
        chosen.append(f"{column} {value!r}")
        rows = matched
    return rows


def reads(table: str, **conditions: object) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Declare that a draw function reads only the rows of ``table`` whose columns equal
    ``conditions``: the wrapped function gets those rows (:func:`matching`, its errors), and
    its ``reads`` attribute (``{table: conditions}``) lets the ``plot`` command read no
    other rows from the file (:func:`aepromp.figures.draw.read_tables`)."""

    def declare(draw: Callable[..., Any]) -> Callable[..., Any]:
        @functools.wraps(draw)
        def filtered(inputs: FigureInputs, *args: object, **kwargs: object) -> Any:
            rows = matching(inputs.tables[table], inputs.figure, table, **conditions)
            return draw(replace(inputs, tables={**inputs.tables, table: rows}), *args, **kwargs)

        filtered.reads = {table: conditions}  # type: ignore[attr-defined]
        return filtered

    return declare


# ---------------------------------------------------------------- autoencoders


def ae_rows(
    grid: pd.DataFrame,
    runs: pd.DataFrame,
    experiment: str,
    metric: str,
    what: str,
    models: Sequence[str] | None = None,
) -> pd.DataFrame:
    """The ``ae_grid`` rows of the runs of ``experiment`` (``runs``: ``ae_runs``) and
    ``metric``: per run, no joint; per frame only for ``mse_frame``; of ``models`` (None:
    all); with a value."""
    AE_GRID.require(grid)
    AE_RUNS.require(runs)
    rows = experiment_rows(grid, runs, experiment)
    rows = rows[(rows["metric"] == metric) & rows["joint"].isna()]
    rows = rows[rows["frame"].notna()] if metric == "mse_frame" else rows[rows["frame"].isna()]
    if models is not None:
        rows = rows[rows["model"].isin(models)]
    rows = rows[rows["value"].notna()]
    if rows.empty:
        scope = f" for model(s) {list(models)}" if models is not None else ""
        raise ValueError(
            f"{what}: no rows of experiment {experiment!r} with metric {metric!r}{scope} in "
            f"ae_grid (metrics present: {sorted(grid['metric'].dropna().unique())}, models "
            f"present: {sorted(grid['model'].dropna().unique())})"
        )
    return rows.copy()


def latent2d_rows(latent: pd.DataFrame, action: str, what: str) -> pd.DataFrame:
    """The ``ae_latent2d`` rows of ``action`` (an id or a name) with both coordinates,
    sorted by model, sample and frame."""
    AE_LATENT2D.require(latent)
    rows = latent[(latent["action"] == action) | (latent["action_name"] == action)]
    rows = rows.dropna(subset=["z0", "z1", "frame"])
    if rows.empty:
        present = sorted(latent["action"].dropna().unique())
        raise ValueError(f"{what}: no latent rows for action {action!r} (present: {present})")
    return rows.sort_values(["model", "sample_id", "frame"])


# ---------------------------------------------------------------- prediction


def prediction_rows(table: pd.DataFrame, what: str, **conditions: object) -> pd.DataFrame:
    """The ``prediction`` rows matching ``conditions`` (:func:`matching`) with ``value`` as
    float and a boolean column ``ok``: status ok and a finite value (only ok rows enter a
    mean; the others are counted as not ok)."""
    PREDICTION.require(table)
    rows = matching(table, what, "prediction", **conditions)
    value = rows["value"].astype(float)
    return rows.assign(value=value, ok=rows["status"].astype(str).eq("ok") & np.isfinite(value))


def action_half(rows: pd.DataFrame, half: int | None) -> pd.DataFrame:
    """The rows of the first (``half`` 0) or second (1) half of the sorted actions (None:
    all), for the per-action figures A.4-A.7."""
    if half is None:
        return rows
    actions = sorted(rows["action"].unique())
    middle = -(-len(actions) // 2)
    return rows[rows["action"].isin(actions[:middle] if half == 0 else actions[middle:])]


def picture_rows(pictures: pd.DataFrame, figure_id: str) -> pd.DataFrame:
    """The ``prediction_pictures`` rows of figure ``figure_id``."""
    PREDICTION_PICTURES.require(pictures)
    rows = pictures[pictures["figure"] == figure_id]
    if rows.empty:
        raise ValueError(f"no rows of figure {figure_id} in the prediction pictures table")
    return rows


# ---------------------------------------------------------------- generation


def generation_rows(
    table: pd.DataFrame, seed: int | None = None, action: str | None = None
) -> pd.DataFrame:
    """The ``generation`` rows (of AE seed ``seed``, every generator's of that replicate, and
    of ``action``, if given)."""
    GENERATION.require(table)
    rows = table
    if seed is not None:
        rows = _of_seed(rows, seed, "generation")
    return rows if action is None else matching(rows, "generation", "generation", action=action)


def example_rows(examples: pd.DataFrame, seed: int, action: str) -> pd.DataFrame:
    """The ``generation_examples`` rows of ``action`` at AE seed ``seed`` (the joint space's
    and real motion's of that replicate, :mod:`aepromp.streams`)."""
    GENERATION_EXAMPLES.require(examples)
    rows = _of_seed(examples, seed, "generation_examples")
    return matching(rows, "generation_examples", "generation_examples", action=action)


def _of_seed(rows: pd.DataFrame, seed: int, name: str) -> pd.DataFrame:
    """The rows of AE seed ``seed`` (every generator's of that replicate); ValueError naming
    the seeds present if there are none."""
    chosen = rows[rows["seed"] == seed]
    if chosen.empty:
        present = sorted(rows["seed"].dropna().unique().tolist())
        raise ValueError(f"no {name} rows of AE seed {seed} (present: {present})")
    return chosen
