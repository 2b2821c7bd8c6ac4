"""The draw functions of the report's "Future work" section (thesis chapters 5 and 6): the
models of :data:`aepromp.models.registry.FUTURE_WORK` (experiment "future") beside the
thesis' six (experiment "main") in reconstruction, prediction and generation, and a
generated motion of each."""

from __future__ import annotations

import pandas as pd

from ..actions import action_label
from ..grid import experiment_rows
from ..models.registry import FUTURE_WORK
from ..names import METRIC_NAMES, MODEL_NAMES, count_range, join, model_label
from ..plots.future import fig_future_models, model_order
from ..plots.generation import example_strips
from ..plots.skeleton import strips_figure
from ..prediction.compare import common_trajectories
from . import facts
from .draw import Drawn, FigureInputs
from .select import example_rows, generation_rows, prediction_rows, reads

#: The experiments compared: the thesis' main models and its future work.
EXPERIMENTS = ("main", "future")
#: The reconstruction errors of the autoencoder runs (``ae_grid``), by panel title.
RECONSTRUCTION = {"mse": "test reconstruction MSE (m²)",
                  "mse_first": "MSE of the first 5 frames (m²)"}  # fmt: skip
#: The generation measures drawn (``generation``, all actions), by metric id.
GENERATION_METRICS = ("fid", "kid", "bone_length_deviation", "mean_speed", "range_of_motion")


def _summary(rows: pd.DataFrame) -> str:
    """Per panel the mean over seeds of every future-work model, and the range of those of
    the thesis' models."""
    parts = []
    for panel, group in rows.groupby("panel", sort=False):
        means = group.groupby("model")["value"].mean()
        thesis = means.drop([m for m in FUTURE_WORK if m in means.index])
        future = [m for m in model_order(group) if m in FUTURE_WORK]
        values = join(f"{model_label(m)} {means[m]:.3g}" for m in future)
        parts.append(f"{panel}: {values} (the thesis' models {thesis.min():.3g} to"
                     f" {thesis.max():.3g})")  # fmt: skip
    return "; ".join(parts)


def _model_facts(rows: pd.DataFrame) -> dict[str, str]:
    models = model_order(rows)
    return {
        "thesis_models": join(model_label(m) for m in models if m not in FUTURE_WORK),
        "future_models": join(model_label(m) for m in models if m in FUTURE_WORK),
        "seeds": count_range(rows.groupby("model")["seed"].nunique()),
        "summary": _summary(rows),
    }


def reconstruction(inputs: FigureInputs) -> Drawn:
    """Reconstruction and first-frame MSE of the autoencoders at the main setting."""
    grid, runs = inputs.tables["ae_grid"], inputs.tables["ae_runs"]
    grid = grid[grid["frame"].isna() & grid["joint"].isna() & grid["metric"].isin(RECONSTRUCTION)]
    rows = pd.concat([experiment_rows(grid, runs, experiment) for experiment in EXPERIMENTS])
    rows = rows.assign(panel=rows["metric"].map(RECONSTRUCTION))[["model", "seed", "panel",
                                                                   "value"]]  # fmt: skip
    figure = fig_future_models(rows, list(RECONSTRUCTION.values()), "Reconstruction", {})
    return Drawn(figure, _model_facts(rows))


@reads("prediction", experiment=EXPERIMENTS, metric="mse", method="promp", estimate="sample")
def prediction(inputs: FigureInputs) -> Drawn:
    """The ProMPs' prediction MSE per observed fraction in the autoencoders' spaces."""
    rows = prediction_rows(inputs.tables["prediction"], inputs.figure)
    rows = rows[rows["space"].isin(list(MODEL_NAMES))]
    common = common_trajectories(rows, ["space", "seed"])
    if common.empty:
        raise ValueError(f"{inputs.figure}: no test trajectory that every space and seed scored")
    means = common.groupby(["space", "seed", "observed_fraction"])["value"].mean().reset_index()
    means["panel"] = [f"{f:.0%} observed: MSE (m²)" for f in means["observed_fraction"]]
    means = means.rename(columns={"space": "model"})
    panels = list(dict.fromkeys(means.sort_values("observed_fraction")["panel"]))
    figure = fig_future_models(means, panels, "ProMP prediction", {})
    n_common = common[["sample_id", "observed"]].drop_duplicates().shape[0]
    return Drawn(figure, {**_model_facts(means), "common": n_common})


def generation(inputs: FigureInputs) -> Drawn:
    """Quality and magnitude of the generated motion of every AE-ProMP, all actions."""
    tables = [inputs.tables["generation"], inputs.tables["generation_future"]]
    rows = pd.concat([generation_rows(table, action="all") for table in tables])
    rows = rows[rows["metric"].isin(GENERATION_METRICS)]
    real = rows[rows["model"] == "real"].groupby("metric")["value"].mean()
    rows = rows[(rows["model"] == rows["space"]) & rows["model"].isin(list(MODEL_NAMES))]
    means = rows.groupby(["model", "seed", "metric"])["value"].mean().reset_index()
    means["panel"] = means["metric"].map(_metric_title)
    panels = [_metric_title(m) for m in GENERATION_METRICS]
    references = {_metric_title(m): float(v) for m, v in real.items()}
    figure = fig_future_models(means, panels, "Generation", references)
    reals = join(f"{_metric_title(m)} {real[m]:.3g}" for m in GENERATION_METRICS if m in real)
    return Drawn(figure, {**_model_facts(means), "real": reals})


#: The units of the magnitudes drawn (:mod:`aepromp.generation.metrics`).
_UNITS = {"mean_speed": " (m/s)", "range_of_motion": " (m)", "bone_length_deviation": ""}


def _metric_title(metric: str) -> str:
    return METRIC_NAMES[metric] + _UNITS.get(metric, "")


def throw(inputs: FigureInputs) -> Drawn:
    """A generated motion of the figure's action from every model of the future work,
    beside a real test motion."""
    seed, action = inputs.settings["generation.examples_seed"], str(inputs.action)
    future = example_rows(inputs.tables["generation_future_examples"], seed, action)
    thesis = example_rows(inputs.tables["generation_examples"], seed, action)
    examples = pd.concat([thesis[thesis["model"] == "real"], future], ignore_index=True)
    quality = generation_rows(inputs.tables["generation_future"], seed, action)
    strips = example_strips(examples)
    figure = strips_figure(
        strips,
        inputs.settings["figures.poses_per_strip"],
        f"{action_label(action)}: generated by the future work's models",
    )
    return Drawn(figure, facts.generation_picture_facts(examples, quality, seed))
