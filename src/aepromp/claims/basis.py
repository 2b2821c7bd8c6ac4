"""The claims of thesis section 4.4.1, the ProMP's basis (the basis sweep of figure 4.7:
``prediction``, experiment ``basis_sweep``, one AE seed; the unit is the space or the cell).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .autoencoders import rank_correlation
from .rows import (
    LATENT_METRIC,
    PREDICTION_COLUMNS,
    having,
    log_ratio,
    metric_rows,
    prediction_rows,
    require,
    table,
)
from .rule import RANK, RATIO, SHARE, Claim, NotMeasured, Tables

#: The thesis' basis setting of the prediction (section 4.4.1: 25 Gaussians of width 0.001).
THESIS_BASIS = ("gaussian", 25, 1e-3)
#: "lower degrees don't work well" (4.4.1): at most this many bases per dimension.
FEW_BASES = 5
#: The corner of the basis sweep that figure 4.7's caption finds unstable: at least this
#: many bases and at least this width.
MANY_WIDE = (25, 1e-2)
#: The columns of one cell of the basis sweep (thesis figure 4.7).
SWEEP_CELL = ["promp_basis", "n_basis", "width"]
#: A cell of the basis sweep is unstable when its latent error is this many times that of
#: the space's best cell: two orders of magnitude, a failed fit or conditioning rather than
#: an underfitting one (too few bases stay within 10x; chosen before the first measurement
#: in the latent space, issue 31).
UNSTABLE = 100.0


def unstable_cells(rows: pd.DataFrame) -> pd.Series:
    """Per space: the share of the basis sweep's cells (basis kind, number, width) where the
    ProMP fails in its own space: the mean latent error of the posterior mean (``rows``:
    ``mse_latent``, estimate ``mean``) is not finite or :data:`UNSTABLE` times that of the
    space's best cell or more. Relative to the space's own best, so that every space is
    judged alike whatever its latent scale and whatever its decoder makes of a failed latent
    prediction (a recurrent decoder's output is bounded, a linear one's is not). A space
    whose every cell fails would show none: in every space of figure 4.7 the best cells fit
    well."""
    return unstable_flags(rows).groupby(level="space").mean()


def cell_means(rows: pd.DataFrame) -> pd.Series:
    """Per space and sweep cell: the mean ``value`` of ``rows``, infinite where any is not
    finite (a failed prediction fails its cell)."""
    return rows.groupby(["space", *SWEEP_CELL])["value"].agg(
        lambda v: float(v.mean()) if np.isfinite(v).all() else np.inf
    )


def latent_sweep_rows(tables: Tables) -> pd.DataFrame:
    """The basis sweep's latent errors of the posterior mean (``mse_latent``, estimate
    ``mean``): where the ProMP's stability is judged."""
    rows = metric_rows(table(tables, "prediction", PREDICTION_COLUMNS), "prediction",
                       [LATENT_METRIC])  # fmt: skip
    rows = having(rows, "experiment", ["basis_sweep"], "the prediction rows")
    return rows[(rows["experiment"] == "basis_sweep") & (rows["estimate"] == "mean")]


def unstable_flags(rows: pd.DataFrame) -> pd.Series:
    """Per space and sweep cell: whether it is unstable (:func:`unstable_cells`' rule)."""
    finite = cell_means(rows)
    best = finite.groupby(level="space").min()
    return (finite / best.reindex(finite.index, level="space") >= UNSTABLE).rename("unstable")


def basis_tolerance(tables: Tables) -> pd.Series:
    """Per recurrent AE space: the share of unstable cells of the basis sweep
    (:func:`unstable_cells`) in the linear AE's space minus that in the recurrent one's."""
    rows = latent_sweep_rows(tables)
    require(rows, "space", ["linear"], "the basis sweep")
    unstable = unstable_cells(rows)
    recurrent = unstable.drop(["linear", "joint"], errors="ignore")
    if recurrent.empty:
        raise NotMeasured("the basis sweep has no recurrent autoencoder's space")
    return (unstable["linear"] - recurrent).rename_axis("space")


def sweep_cells(tables: Tables) -> pd.Series:
    """The basis sweep's decoded MSE per space and cell (the thesis' estimate, mean over
    the cell's predictions; infinite where any failed)."""
    return cell_means(prediction_rows(tables, "basis_sweep", ["promp"]))


def default_basis_good(tables: Tables) -> pd.Series:
    """Per space: log10 of the basis sweep's median cell MSE over that of the thesis'
    setting (:data:`THESIS_BASIS`)."""
    cells = sweep_cells(tables)
    default = cells.reset_index()
    default = default[(default["promp_basis"] == THESIS_BASIS[0])
                      & (default["n_basis"] == THESIS_BASIS[1])
                      & np.isclose(default["width"], THESIS_BASIS[2])]  # fmt: skip
    if default.empty:
        raise NotMeasured(f"the basis sweep has no cell {THESIS_BASIS}")
    median = cells.groupby(level="space").median()
    return np.log10(median / default.set_index("space")["value"]).dropna()


def more_bases_narrower(tables: Tables) -> pd.Series:
    """Per space: Spearman's rank correlation between the number of basis functions and the
    width of the lowest-MSE cell at that number (Gaussian bases)."""
    cells = sweep_cells(tables).reset_index()
    cells = cells[(cells["promp_basis"] == "gaussian") & np.isfinite(cells["value"])]
    if cells["n_basis"].nunique() < 2:
        raise NotMeasured("the basis sweep has fewer than 2 numbers of Gaussian bases")
    best = cells.loc[cells.groupby(["space", "n_basis"])["value"].idxmin()]
    return best.groupby("space")[["n_basis", "width"]].apply(rank_correlation)


def few_bases_worse(tables: Tables) -> pd.Series:
    """Per space: log10 of the basis sweep's mean cell MSE with at most :data:`FEW_BASES`
    Gaussian bases over that with the thesis' 25 (failed cells left out of both)."""
    cells = sweep_cells(tables).reset_index()
    cells = cells[(cells["promp_basis"] == "gaussian") & np.isfinite(cells["value"])]
    few = cells[cells["n_basis"] <= FEW_BASES].groupby("space")["value"].mean()
    many = cells[cells["n_basis"] == THESIS_BASIS[1]].groupby("space")["value"].mean()
    if few.empty or many.empty:
        raise NotMeasured(f"the basis sweep lacks <= {FEW_BASES} or {THESIS_BASIS[1]} bases")
    return log_ratio(few, many).rename_axis("space")


def lstm_spaces_lowest_in_sweep(tables: Tables) -> pd.Series:
    """Per cell of the basis sweep: log10 of the lowest MSE of the other spaces over the
    lower of the LSTM AE's and the LSTM VAE's (failed cells infinite)."""
    cells = sweep_cells(tables).unstack("space")
    lstm = [s for s in ("lstm", "lstm_vae") if s in cells]
    others = [s for s in cells if s not in lstm]
    if not lstm or not others:
        raise NotMeasured("the basis sweep lacks the LSTM spaces or any other")
    ratio = np.log10(cells[others].min(axis=1) / cells[lstm].min(axis=1))
    return ratio[np.isfinite(ratio)]


def wide_many_unstable(tables: Tables) -> pd.Series:
    """Per space: the share of unstable cells (:func:`unstable_cells`' rule) among those of
    many bases and wide widths (:data:`MANY_WIDE`) minus that among the others."""
    flags = unstable_flags(latent_sweep_rows(tables)).reset_index()
    corner = (flags["n_basis"] >= MANY_WIDE[0]) & (flags["width"] >= MANY_WIDE[1])
    if not corner.any() or corner.all():
        raise NotMeasured(f"the basis sweep has no cells of >= {MANY_WIDE[0]} bases and width "
                          f">= {MANY_WIDE[1]}, or only those")  # fmt: skip
    shares = [flags[part].groupby("space")["unstable"].mean() for part in (corner, ~corner)]
    return (shares[0] - shares[1]).dropna()


CLAIMS: tuple[Claim, ...] = (
    Claim(
        "pred_basis_tolerance",
        "The ProMPs in the recurrent AEs' spaces have fewer unstable basis settings than in the "
        "linear AE's.",
        "4.4.1",
        "the share of unstable cells (basis kind x number x width whose latent error of the "
        "posterior mean is not finite or at least 100x the space's best cell's) of the basis "
        "sweep in the linear AE's space minus that in a recurrent AE's (prediction "
        "mse_latent, estimate mean, experiment basis_sweep, one AE seed), per recurrent AE "
        "space; holds above 0",
        '"the recurrent AEs have a higher tolerance against this numerical instability and '
        'are less choosy in the kinds of settings used"',
        "fig4_7",
        ("prediction",),
        basis_tolerance,
        SHARE,
        unit=("space",),
    ),
    Claim(
        "pred_few_bases_worse",
        "Few basis functions (at most 5 per dimension) predict worse than 25.",
        "4.4.1",
        "log10 of the basis sweep's mean cell MSE with at most 5 Gaussian bases over that "
        "with 25 (prediction mse, experiment basis_sweep, estimate sample, failed cells left "
        "out), per space; holds above 0",
        "\"lower degrees don't work well for predicting movements, especially for the ProMP "
        'trained directly in the joint space"',
        "fig4_7",
        ("prediction",),
        few_bases_worse,
        RATIO,
        unit=("space",),
    ),
    Claim(
        "pred_lstm_spaces_low_sweep",
        "In the basis sweep the ProMPs predict best in the LSTM AE's and LSTM VAE's spaces.",
        "4.4.1",
        "log10 of the lowest MSE of the other spaces over the lower of the LSTM AE's and the "
        "LSTM VAE's, per cell of the basis sweep (prediction mse, experiment basis_sweep, "
        "estimate sample; cells where both LSTM spaces or every other space failed left "
        "out), per cell; holds above 0",
        '"Especially the models trained in the LSTM AE and VAE spaces have really low MSE in '
        'comparison to the other models"',
        "fig4_7",
        ("prediction",),
        lstm_spaces_lowest_in_sweep,
        RATIO,
        unit=tuple(SWEEP_CELL),
    ),
    Claim(
        "pred_many_wide_unstable",
        "Many basis functions with wide widths are unstable more often than the other settings.",
        "4.4.1",
        "the share of unstable cells (pred_basis_tolerance's rule) among those of >= 25 bases "
        "and width >= 0.01 minus that among the other cells of the basis sweep (prediction "
        "mse_latent, estimate mean, experiment basis_sweep), per space; holds above 0",
        '"high degrees mixed with high variances often result in numerical instabilities"',
        "fig4_7",
        ("prediction",),
        wide_many_unstable,
        SHARE,
        unit=("space",),
    ),
    Claim(
        "pred_basis_thesis_setting",
        "25 Gaussian bases of width 0.001 predict better than the typical setting of the sweep "
        "in every space.",
        "4.4.1",
        "log10 of the median cell's MSE of the basis sweep over that of the cell of 25 "
        "Gaussian bases of width 0.001 (prediction mse, experiment basis_sweep, estimate "
        "sample, a failed cell infinite), per space; holds above 0",
        '"we found that using 25 basis functions and a scale of 0.001 works well for '
        'prediction in all spaces and all actions"',
        "fig4_7",
        ("prediction",),
        default_basis_good,
        RATIO,
        unit=("space",),
    ),
    Claim(
        "pred_more_bases_narrower",
        "The more basis functions, the narrower the best basis width.",
        "4.4.1",
        "Spearman's rank correlation between the number of Gaussian bases and the width of "
        "the lowest-MSE cell at that number (prediction mse, experiment basis_sweep, estimate "
        "sample), per space; holds below 0",
        '"From figure 4.7 we can see a general trend that high degrees require lower amounts '
        'of variances."',
        "fig4_7",
        ("prediction",),
        more_bases_narrower,
        RANK,
        0.0,
        False,
        unit=("space",),
    ),
)
