"""The draw functions of the movement-prediction section (thesis section 4.4): figures 4.7-4.17,
the horizon figure and the calibration figures (the raw distribution, the reliability diagram
and the sharpness)."""

from __future__ import annotations

from collections.abc import Sequence

import pandas as pd

from ..actions import action_label
from ..methods import THESIS_COMPARISON
from ..plots import calibration as calibration_plots
from ..plots import prediction as plots
from ..plots.estimates import ESTIMATES, SAME_AUTOENCODER
from ..plots.pictures import PICTURE_POSES, picture_strips
from ..plots.primitives import JUMP_METRICS
from ..plots.skeleton import strips_figure
from ..plots.sweep import fig4_7_basis_sweep
from ..plots.timing import fig4_8_timing
from . import facts
from .draw import Drawn, FigureInputs
from .primitives import jump_facts
from .select import action_half, picture_rows, prediction_rows, reads

#: Prediction times the thesis measured (section 4.4.2), drawn as reference marks (s).
THESIS_PREDICTION_SECONDS = {"thesis: joint-space ProMP": 5.0, "thesis: AE-ProMP": 0.1}


def _rows(inputs: FigureInputs, **conditions: object) -> pd.DataFrame:
    """The prediction rows of ``conditions`` (:func:`aepromp.figures.select.prediction_rows`)."""
    return prediction_rows(inputs.tables["prediction"], inputs.figure, **conditions)


def _compared(inputs: FigureInputs, **conditions: object) -> pd.DataFrame:
    """The rows of ``conditions`` of the estimates the comparison figures show
    (:data:`aepromp.plots.estimates.ESTIMATES`: the sampled one and the posterior mean)."""
    rows = _rows(inputs, **conditions)
    return rows[rows["estimate"].isin(list(ESTIMATES))]


@reads("prediction", experiment="basis_sweep", metric="mse", method="promp")
def basis_sweep(inputs: FigureInputs) -> Drawn:
    """Thesis figure 4.7."""
    rows = _compared(inputs)
    return Drawn(fig4_7_basis_sweep(rows), facts.comparison_facts(rows, ["estimate"]))


@reads("prediction", experiment="main", metric="mse", method="promp")
def per_action(inputs: FigureInputs) -> Drawn:
    """Thesis figure 4.9."""
    rows = _compared(inputs)
    return Drawn(plots.fig4_9_prediction(rows),
                 facts.comparison_facts(rows, ["space", "estimate"]))  # fmt: skip


@reads("prediction", experiment="kl", metric="mse", method="promp")
def kl(inputs: FigureInputs, model: str) -> Drawn:
    """Thesis figures 4.12 (``model`` lstm_vae) and 4.13 (lstm_vae_linear)."""
    rows = _compared(inputs, space=model)
    return Drawn(plots.fig_kl_prediction(rows, model),
                 facts.comparison_facts(rows, ["kl_factor", "estimate"]))  # fmt: skip


@reads("prediction", experiment="main", metric="mse", method=THESIS_COMPARISON)
def comparison(
    inputs: FigureInputs, spaces: Sequence[str], per_action: bool, half: int | None
) -> Drawn:
    """Thesis figures 4.10, 4.11 (``per_action`` False) and A.4-A.7: the methods in
    ``spaces``, for the first (``half`` 0) or the second (1) half of the actions (None:
    all)."""
    rows = _compared(inputs)
    rows = action_half(rows[rows["space"].isin(spaces)], half)
    if rows.empty:
        raise ValueError(f"{inputs.figure}: no main mse rows of the spaces {list(spaces)}")
    figure = plots.fig_method_comparison(rows, spaces, per_action=per_action)
    return Drawn(figure, facts.comparison_facts(rows, ["method", "estimate"], SAME_AUTOENCODER))


@reads("prediction", experiment="main", metric=("mse_frame", *JUMP_METRICS), estimate="mean")
def horizon(inputs: FigureInputs) -> Drawn:
    """The prediction MSE per predicted frame; the caption names every method's start jump."""
    rows = _rows(inputs)
    frames = rows[rows["metric"] == "mse_frame"]
    return Drawn(plots.fig_prediction_horizon(frames),
                 {**facts.prediction_facts(frames), **jump_facts(rows)})  # fmt: skip


@reads("prediction", experiment="main", estimate="predictive")
def calibration(inputs: FigureInputs) -> Drawn:
    """The calibration of the ProMP's raw predictive distribution (variant ``raw``)."""
    rows = _rows(inputs)
    promp = _rows(inputs, method="promp", variant="raw")
    return Drawn(calibration_plots.fig_calibration(promp), facts.calibration_facts(promp, rows))


@reads("prediction", experiment="main", estimate="predictive", method="promp")
def reliability(inputs: FigureInputs) -> Drawn:
    """The reliability diagram of the ProMP's predictive distributions (every variant)."""
    promp = _rows(inputs)
    return Drawn(calibration_plots.fig_reliability(promp), facts.reliability_facts(promp))


@reads("prediction", experiment="main", estimate="predictive")
def sharpness(inputs: FigureInputs) -> Drawn:
    """Width against coverage of every method's 95 % predictive intervals."""
    rows = _rows(inputs)
    return Drawn(calibration_plots.fig_sharpness(rows), facts.sharpness_facts(rows))


@reads("prediction_timing", method=THESIS_COMPARISON)
def timing(inputs: FigureInputs) -> Drawn:
    """Thesis figure 4.8: the full paths (the thesis') and the ProMP's cached map (ours)."""
    table = inputs.tables["prediction_timing"]
    return Drawn(fig4_8_timing(table, THESIS_PREDICTION_SECONDS),
                 facts.prediction_timing_facts(table))  # fmt: skip


def pictures(inputs: FigureInputs, variants: Sequence[str]) -> Drawn:
    """Thesis figures 4.14-4.17 (``variants``: the strips' spaces, :func:`aepromp.grid.
    picture_runs`)."""
    rows = picture_rows(inputs.tables["prediction_pictures"], inputs.figure)
    first = rows.sort_values("order").iloc[0]
    title = (f"{action_label(first['action'])}, sample {first['sample_id']}: "
             f"{int(first['observed'])} of {rows['frame'].nunique()} frames observed")  # fmt: skip
    figure = strips_figure(picture_strips(rows), PICTURE_POSES, title, legend=True)
    return Drawn(figure, facts.picture_facts(rows))
