"""Our claims on the movement primitives side by side (no thesis statement; issue 32,
:mod:`aepromp.primitives`): the ProDMP against the ProMP, in the joint space and in every
space of the main setting (``prediction``).

Errors are the prediction MSE of the thesis' estimate (the posterior samples' mean error),
the start jumps those of the posterior mean (``start_jump``, ``velocity_jump``), each
averaged over the test trajectories that both primitives scored in every space and seed
(:func:`~aepromp.claims.rows.mean_errors`); ratios are compared on a log10 scale.
"""

from __future__ import annotations

import pandas as pd

from .rows import (
    PREDICTION_COLUMNS,
    having,
    log_ratio,
    mean_errors,
    metric_rows,
    prediction_rows,
    table,
)
from .rule import COMPARABLE, RATIO, Claim, NotMeasured, Tables

#: The primitives these claims compare: ours against the thesis'.
PRIMITIVES = ["promp", "prodmp"]
#: The start-jump metrics of the prediction table (:func:`aepromp.prediction.protocol.
#: start_jumps`).
JUMPS = ("start_jump", "velocity_jump")


def jump_rows(tables: Tables, metric: str) -> pd.DataFrame:
    """The ``main`` rows of the start-jump ``metric`` of the primitives' posterior mean."""
    rows = metric_rows(table(tables, "prediction", PREDICTION_COLUMNS), "prediction", [metric])
    rows = rows[(rows["experiment"] == "main") & (rows["estimate"] == "mean")]
    return having(rows, "method", PRIMITIVES, f"the main {metric} rows")


def common_means(rows: pd.DataFrame) -> pd.Series:
    """Each primitive's mean value per space, observed frames and seed on the trajectories
    both primitives scored in every space and seed."""
    rows = rows[rows["method"].isin(PRIMITIVES)]
    return mean_errors(rows, ["space", "method", "seed"], ["method", "space", "observed", "seed"])


def per_primitive(rows: pd.DataFrame) -> pd.DataFrame:
    """Per seed (rows) the mean over spaces and observed frames of each primitive's
    :func:`common_means` (columns)."""
    return common_means(rows).groupby(["method", "seed"]).mean().unstack("method")


def prodmp_lower(metric: str | None):
    """The measure of "the ProDMP's ``metric`` (None: the prediction MSE) is lower than the
    ProMP's": per seed, log10 of the ProMP's mean over the ProDMP's (every space and observed
    fraction averaged within the seed)."""

    def measure(tables: Tables) -> pd.Series:
        rows = (prediction_rows(tables, "main", PRIMITIVES) if metric is None
                else jump_rows(tables, metric))  # fmt: skip
        means = per_primitive(rows)
        return log_ratio(means["promp"], means["prodmp"])

    return measure


def latent_gain_alike(tables: Tables) -> pd.Series:
    """Per seed: the ProDMP's gain from the latent spaces minus the ProMP's, each the mean
    over the autoencoders' spaces and observed fractions of log10 of the joint-space MSE over
    the latent space's."""
    means = common_means(prediction_rows(tables, "main", PRIMITIVES))
    if "joint" not in means.index.get_level_values("space"):
        raise NotMeasured("the primitives did not predict in the joint space")
    joint = means.xs("joint", level="space")
    latent = means.drop("joint", level="space")
    if latent.empty:
        raise NotMeasured("the primitives did not predict in a latent space")
    gains = log_ratio(joint.reindex(latent.index.droplevel("space")).set_axis(latent.index),
                      latent)  # fmt: skip
    by_method = gains.groupby(["method", "seed"]).mean().unstack("method")
    return (by_method["prodmp"] - by_method["promp"]).dropna()


def _claim(claim_id: str, claim: str, quantity: str, figure: str, measure, **kw) -> Claim:
    return Claim(claim_id, claim, "4.4", quantity, "(ours: no thesis statement)", figure,
                 ("prediction",), measure, kw.pop("margin", RATIO), ours=True, **kw)  # fmt: skip


CLAIMS: tuple[Claim, ...] = (
    _claim(
        "prim_prodmp_starts_at_the_motion",
        "The ProDMP's predictions start closer to the observed motion than the ProMP's.",
        "log10 of the ProMP's start jump over the ProDMP's (prediction start_jump, the mean "
        "over joints of the distance from the last observed to the first predicted frame; "
        "experiment main, posterior mean, common trajectories; spaces and observed fractions "
        "averaged), per AE seed; holds above 0",
        "fig_start_jump",
        prodmp_lower("start_jump"),
    ),
    _claim(
        "prim_prodmp_keeps_the_velocity",
        "The ProDMP's predictions change the observed velocity less at their start than the "
        "ProMP's.",
        "log10 of the ProMP's velocity jump over the ProDMP's (prediction velocity_jump, m/s; "
        "experiment main, posterior mean, common trajectories; spaces and observed fractions "
        "averaged), per AE seed; holds above 0",
        "fig_start_jump",
        prodmp_lower("velocity_jump"),
    ),
    _claim(
        "prim_prodmp_more_accurate",
        "The ProDMP predicts more accurately than the ProMP.",
        "log10 of the ProMP's MSE over the ProDMP's (prediction mse, experiment main, "
        "estimate sample, common trajectories; the joint space and every AE space and both "
        "observed fractions averaged), per AE seed; holds above 0",
        "fig_prediction_horizon",
        prodmp_lower(None),
    ),
    _claim(
        "prim_latent_helps_prodmp_alike",
        "A latent space changes the ProDMP's prediction error as much as the ProMP's.",
        "the ProDMP's mean log10 ratio of the joint-space MSE over an AE space's minus the "
        "ProMP's (prediction mse, experiment main, estimate sample, common trajectories; AE "
        "spaces and observed fractions averaged), per AE seed; an equivalence: holds within "
        "0 ± log10 1.25",
        "fig_prediction_horizon",
        latent_gain_alike,
        margin=COMPARABLE,
        equivalent=True,
    ),
)
