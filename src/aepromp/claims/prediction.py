"""The claims of thesis section 4.4, movement prediction (``prediction``,
``prediction_timing``).

Errors are the prediction MSE (m², predicted frames, joint space) of the thesis' estimate
(:func:`~aepromp.claims.rows.thesis_estimate`), averaged over the test trajectories that
every compared space, method and seed scored (:func:`~aepromp.claims.rows.mean_errors`);
ratios are compared on a log10 scale. Wall times are those of the thesis' path: condition
the ProMP on the observed frames, then predict, one trajectory at a time.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..models.registry import PREDICTION_BASELINES
from .autoencoders import rank_correlation
from .rows import (
    LATENT_METRIC,
    PREDICTION_COLUMNS,
    having,
    log_ratio,
    mean_errors,
    metric_rows,
    observed_bounds,
    prediction_rows,
    prediction_seconds,
    require,
    table,
)
from .rule import COMPARABLE, RANK, RATIO, SHARE, TIME, Claim, NotMeasured, Tables

#: Each VAE with the AE of the same architecture (thesis figure 3.1).
VAE_PAIRS = {"lstm_vae": "lstm", "lstm_vae_linear": "lstm_ae_linear"}
#: Each LSTM decoder with its linear-decoder counterpart on the same encoder (figure 3.1).
DECODER_PAIRS = {"lstm": "lstm_ae_linear", "lstm_vae": "lstm_vae_linear"}
#: The KL factors "smaller than 1e-5" of thesis section 4.4.5.
SMALL_KL = 1e-5
#: The thesis' basis setting of the prediction (section 4.4.1: 25 Gaussians of width 0.001).
THESIS_BASIS = ("gaussian", 25, 1e-3)
#: "lower degrees don't work well" (4.4.1): at most this many bases per dimension.
FEW_BASES = 5
#: The corner of the basis sweep that figure 4.7's caption finds unstable: at least this
#: many bases and at least this width.
MANY_WIDE = (25, 1e-2)
#: The actions the thesis found hardest to predict: hand waving and taking a selfie.
HARDEST = ("A023", "A032")
#: "much faster": at least this ratio of wall times (the thesis measured about 50).
MUCH_FASTER = 10.0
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


def unstable_flags(rows: pd.DataFrame) -> pd.Series:
    """Per space and sweep cell: whether it is unstable (:func:`unstable_cells`' rule)."""
    finite = rows.groupby(["space", *SWEEP_CELL])["value"].agg(
        lambda v: float(v.mean()) if np.isfinite(v).all() else np.inf
    )
    best = finite.groupby(level="space").min()
    return (finite / best.reindex(finite.index, level="space") >= UNSTABLE).rename("unstable")


def basis_tolerance(tables: Tables) -> pd.Series:
    """Per recurrent AE space: the share of unstable cells of the basis sweep
    (:func:`unstable_cells`) in the linear AE's space minus that in the recurrent one's."""
    rows = metric_rows(table(tables, "prediction", PREDICTION_COLUMNS), "prediction",
                       [LATENT_METRIC])  # fmt: skip
    rows = having(rows, "experiment", ["basis_sweep"], "the prediction rows")
    rows = rows[(rows["experiment"] == "basis_sweep") & (rows["estimate"] == "mean")]
    require(rows, "space", ["linear"], "the basis sweep")
    unstable = unstable_cells(rows)
    recurrent = unstable.drop(["linear", "joint"], errors="ignore")
    if recurrent.empty:
        raise NotMeasured("the basis sweep has no recurrent autoencoder's space")
    return (unstable["linear"] - recurrent).rename_axis("space")


def vae_better(tables: Tables) -> pd.Series:
    """Per VAE/AE pair, observed frames and seed: log10 of the AE-ProMP's MSE over the
    VAE-ProMP's."""
    spaces = [*VAE_PAIRS, *VAE_PAIRS.values()]
    rows = prediction_rows(tables, "main", ["promp"], spaces)
    rows = rows[rows["method"] == "promp"]
    means = mean_errors(rows, ["space", "seed"], ["space", "observed", "seed"])
    return pd.concat({vae: log_ratio(means[ae], means[vae]) for vae, ae in VAE_PAIRS.items()})


def more_observed(tables: Tables) -> pd.Series:
    """Per space and seed: log10 of the ProMP's MSE after the fewest observed frames over
    that after the most."""
    rows = prediction_rows(tables, "main", ["promp"])
    rows = rows[rows["method"] == "promp"]
    few, most = observed_bounds(rows)
    if few == most:
        raise NotMeasured("the predictions observe one number of frames only")
    means = mean_errors(rows, ["space", "seed"], ["observed", "space", "seed"])
    return log_ratio(means[few], means[most])


def hardest_actions(tables: Tables) -> pd.Series:
    """Per space, observed frames and seed: log10 of the lower ProMP MSE of hand waving and
    taking a selfie over the highest of the other actions."""
    rows = prediction_rows(tables, "main", ["promp"])
    rows = rows[rows["method"] == "promp"]
    require(rows, "action", list(HARDEST), "the predictions")
    if rows["action"].nunique() == len(HARDEST):
        raise NotMeasured("the predictions have no action besides A023 and A032")
    means = mean_errors(rows, ["space", "seed"], ["space", "observed", "seed", "action"])
    per_action = means.unstack("action")
    require(per_action.columns.to_frame(), "action", list(HARDEST),
            "the trajectories every space and seed scored")  # fmt: skip
    hardest = per_action[list(HARDEST)].min(axis=1)
    return log_ratio(hardest, per_action.drop(columns=list(HARDEST)).max(axis=1))


def promp_errors(tables: Tables, experiment: str = "main",
                 spaces: Sequence[str] | None = None) -> pd.Series:  # fmt: skip
    """The ProMP's mean error per space, observed frames, seed and action of ``experiment``
    (in ``spaces``, if given), over the trajectories every space and seed scored."""
    rows = prediction_rows(tables, experiment, ["promp"], spaces)
    rows = rows[rows["method"] == "promp"]
    if spaces is not None:
        rows = rows[rows["space"].isin(spaces)]
    return mean_errors(rows, ["space", "seed"], ["space", "observed", "seed", "action"])


def ae_promp_as_accurate(tables: Tables) -> pd.Series:
    """Per observed frames and seed: log10 of the joint-space ProMP's MSE over the best
    AE-ProMP's (the lowest of the autoencoders' spaces)."""
    means = promp_errors(tables).groupby(["space", "observed", "seed"], dropna=False).mean()
    require(means.reset_index(), "space", ["joint"], "the ProMP predictions")
    joint = means.xs("joint", level="space").droplevel("seed")
    best = means.drop("joint", level="space").groupby(["observed", "seed"]).min()
    if best.empty:
        raise NotMeasured("no AE-ProMP predicted")
    return log_ratio(joint.reindex(best.index, level="observed"), best)


def action_easier(easier: str, than: Sequence[str] | None = None):
    """The measure of "``easier`` is easier to predict than ``than`` (default: every other
    action)": per space, observed frames and seed, log10 of the lowest ProMP MSE of the
    other actions over that of ``easier``."""

    def measure(tables: Tables) -> pd.Series:
        per_action = promp_errors(tables).unstack("action")
        others = [a for a in (than or per_action.columns) if a != easier]
        require(per_action.columns.to_frame(), "action", [easier, *others],
                "the trajectories every space and seed scored")  # fmt: skip
        if not others:
            raise NotMeasured(f"the predictions have no action besides {easier}")
        return log_ratio(per_action[others].min(axis=1), per_action[easier])

    return measure


def vaes_alike(tables: Tables) -> pd.Series:
    """Per action, observed frames and seed: log10 of the ProMP's MSE in the LSTM VAE's
    space over that in the LSTM VAE Linear's."""
    means = promp_errors(tables, spaces=list(VAE_PAIRS))
    require(means.reset_index(), "space", list(VAE_PAIRS), "the ProMP predictions")
    return log_ratio(means.loc["lstm_vae"], means.loc["lstm_vae_linear"])


def recurrent_overhead(tables: Tables) -> pd.Series:
    """Per recurrent AE space: log10 of the seconds to predict one trajectory with the
    thesis' algorithm (:data:`THESIS_ALGORITHM`, the mean over the observed frames) in that
    space over those in the linear AE's."""
    seconds = prediction_seconds(tables)
    if THESIS_ALGORITHM not in seconds.index.get_level_values("method"):
        raise NotMeasured(f"{THESIS_ALGORITHM} was not timed")
    per_space = seconds.loc[THESIS_ALGORITHM].groupby(level="space").mean()
    require(per_space.reset_index(), "space", ["linear"], f"the {THESIS_ALGORITHM} timings")
    recurrent = per_space.drop(["linear", "joint"], errors="ignore")
    if recurrent.empty:
        raise NotMeasured("no recurrent AE's space was timed")
    return np.log10(recurrent / per_space["linear"]).rename_axis("space")


def vae_spaces_lowest(tables: Tables) -> pd.Series:
    """Per observed frames, seed and action: log10 of the lowest ProMP MSE of the other
    autoencoders' spaces over the lower of the two LSTM VAEs' spaces."""
    means = promp_errors(tables)
    vaes = list(VAE_PAIRS)
    require(means.reset_index(), "space", vaes, "the ProMP predictions")
    by_space = means.drop("joint", level="space", errors="ignore").unstack("space")
    others = [s for s in by_space.columns if s not in vaes]
    if not others:
        raise NotMeasured("the predictions have no autoencoder's space besides the VAEs'")
    return log_ratio(by_space[others].min(axis=1), by_space[vaes].min(axis=1))


def decoder_preference(methods: Sequence[str], linear_better: bool):
    """The measure of "``methods`` predict better with (``linear_better``) or without a
    linear decoder": per LSTM/linear decoder pair on one encoder (thesis figure 3.1),
    method, observed frames and seed, log10 of the MSE in the space of the worse decoder
    the claim names over that of the better."""

    def measure(tables: Tables) -> pd.Series:
        spaces = [*DECODER_PAIRS, *DECODER_PAIRS.values()]
        rows = prediction_rows(tables, "main", list(methods), spaces)
        rows = rows[rows["space"].isin(spaces) & rows["method"].isin(methods)]
        means = mean_errors(rows, ["space", "method", "seed"],
                            ["space", "method", "observed", "seed"])  # fmt: skip
        ratios = {}
        for lstm, linear in DECODER_PAIRS.items():
            worse, better = (lstm, linear) if linear_better else (linear, lstm)
            ratios[lstm] = log_ratio(means[worse], means[better])
        return pd.concat(ratios, names=["pair"])

    return measure


def linear_vae_higher_at_small_kl(tables: Tables) -> pd.Series:
    """Per KL factor below :data:`SMALL_KL` of the KL grid, observed frames and seed: log10
    of the ProMP's MSE in the LSTM VAE Linear's space over that in the LSTM VAE's."""
    spaces = ["lstm_vae", "lstm_vae_linear"]
    rows = prediction_rows(tables, "kl", ["promp"], spaces)
    rows = rows[rows["space"].isin(spaces) & (rows["method"] == "promp")
                & (rows["kl_factor"] < SMALL_KL)]  # fmt: skip
    if rows.empty:
        raise NotMeasured(f"the KL grid has no KL factor below {SMALL_KL}")
    means = mean_errors(rows, ["space", "kl_factor", "seed"],
                        ["space", "kl_factor", "observed", "seed"])  # fmt: skip
    return log_ratio(means["lstm_vae_linear"], means["lstm_vae"])


def vae_without_kl_worse(tables: Tables) -> pd.Series:
    """Per observed frames and seed: log10 of the ProMP's MSE in the space of the LSTM VAE
    trained without KL loss (the KL grid's factor 0) over that in the LSTM AE's (main)."""
    vae = prediction_rows(tables, "kl", ["promp"], ["lstm_vae"])
    vae = vae[(vae["space"] == "lstm_vae") & (vae["method"] == "promp") & (vae["kl_factor"] == 0)]
    if vae.empty:
        raise NotMeasured("the KL grid has no LSTM VAE of KL factor 0")
    ae = prediction_rows(tables, "main", ["promp"], ["lstm"])
    ae = ae[(ae["space"] == "lstm") & (ae["method"] == "promp")]
    means = mean_errors(pd.concat([vae, ae]), ["space", "seed"], ["space", "observed", "seed"])
    return log_ratio(means["lstm_vae"], means["lstm"])


def sweep_cells(tables: Tables) -> pd.Series:
    """The basis sweep's decoded MSE per space and cell (the thesis' estimate, mean over
    the cell's predictions; infinite where any failed)."""
    rows = prediction_rows(tables, "basis_sweep", ["promp"])
    return rows.groupby(["space", *SWEEP_CELL])["value"].agg(
        lambda v: float(v.mean()) if np.isfinite(v).all() else np.inf
    )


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
    rows = metric_rows(table(tables, "prediction", PREDICTION_COLUMNS), "prediction",
                       [LATENT_METRIC])  # fmt: skip
    rows = having(rows, "experiment", ["basis_sweep"], "the prediction rows")
    rows = rows[(rows["experiment"] == "basis_sweep") & (rows["estimate"] == "mean")]
    flags = unstable_flags(rows).reset_index()
    corner = (flags["n_basis"] >= MANY_WIDE[0]) & (flags["width"] >= MANY_WIDE[1])
    if not corner.any() or corner.all():
        raise NotMeasured(f"the basis sweep has no cells of >= {MANY_WIDE[0]} bases and width "
                          f">= {MANY_WIDE[1]}, or only those")  # fmt: skip
    shares = [flags[part].groupby("space")["unstable"].mean() for part in (corner, ~corner)]
    return (shares[0] - shares[1]).dropna()


def action_error_against_spaces(space: str, action: str, observed: str):
    """The measure of "``space``'s ProMP predicts ``action`` worse than the other spaces'"
    (or better, read with ``greater=False``) after the ``observed`` ("fewest"/"most")
    frames: per seed, log10 of its MSE over the median of the other autoencoders'."""

    def measure(tables: Tables) -> pd.Series:
        means = promp_errors(tables).drop("joint", level="space", errors="ignore")
        frame = means.reset_index()
        require(frame, "space", [space], "the ProMP predictions")
        require(frame, "action", [action], "the ProMP predictions")
        few, most = observed_bounds(frame)
        means = means.xs((few if observed == "fewest" else most, action),
                         level=("observed", "action"))  # fmt: skip
        by_space = means.unstack("space")
        others = by_space.drop(columns=space)
        if others.empty:
            raise NotMeasured(f"the predictions have no autoencoder's space besides {space}")
        return log_ratio(by_space[space], others.median(axis=1))

    return measure


def vae_gain_larger_linear(tables: Tables) -> pd.Series:
    """Per observed frames and seed: the VAE's log10 gain over its AE counterpart (:func:`
    vae_better`) with linear decoders minus that with LSTM decoders."""
    gains = vae_better(tables)
    return (gains.loc["lstm_vae_linear"] - gains.loc["lstm_vae"]).dropna()


def baselines_worse_on_hard_actions(tables: Tables) -> pd.Series:
    """Per baseline, space, observed frames and seed of the LSTM spaces: log10 of a learned
    baseline's MSE over the ProMP's on hand waving and taking a selfie minus the same on
    the other actions."""
    spaces = [*DECODER_PAIRS, *DECODER_PAIRS.values()]
    rows = prediction_rows(tables, "main", ["promp", *PREDICTION_BASELINES], spaces)
    rows = rows[rows["space"].isin(spaces)]
    require(rows, "action", list(HARDEST), "the predictions")
    rows = rows.assign(hard=rows["action"].isin(HARDEST))
    means = mean_errors(rows, ["space", "method", "seed"],
                        ["method", "space", "observed", "seed", "hard"])  # fmt: skip
    ratios = pd.concat({b: log_ratio(means[b], means["promp"]) for b in PREDICTION_BASELINES},
                       names=["method"])  # fmt: skip
    by_part = ratios.unstack("hard")
    if True not in by_part or False not in by_part:
        raise NotMeasured("the predictions have no action besides the hardest two")
    return (by_part[True] - by_part[False]).dropna()


def kl_lowers_error(model: str):
    """The measure of "the KL factor lowers the prediction error in the space of ``model``":
    per observed frames and seed, Spearman's rank correlation between the KL factors of the
    KL grid and the ProMP's MSE."""

    def measure(tables: Tables) -> pd.Series:
        rows = prediction_rows(tables, "kl", ["promp"], [model])
        rows = rows[(rows["space"] == model) & (rows["method"] == "promp")]
        if rows["kl_factor"].nunique() < 2:
            raise NotMeasured(f"the KL grid of {model} has fewer than 2 KL factors")
        means = mean_errors(rows, ["kl_factor", "seed"], ["observed", "seed", "kl_factor"])
        pairs = means.rename("value").reset_index()
        return pairs.groupby(["observed", "seed"], dropna=False)[["kl_factor", "value"]].apply(
            rank_correlation
        )

    return measure


def promp_against_baselines(spaces: list[str], observed: str | None = None):
    """The measure of "the ProMP predicts better than the learned baselines in ``spaces``":
    per space, baseline, observed frames (only the fewest or the most, with ``observed``
    "fewest"/"most") and seed, log10 of the baseline's MSE over the ProMP's."""

    def measure(tables: Tables) -> pd.Series:
        rows = prediction_rows(tables, "main", ["promp", *PREDICTION_BASELINES], spaces)
        rows = rows[rows["space"].isin(spaces)]
        if observed is not None:
            few, most = observed_bounds(rows)
            rows = rows[rows["observed"] == (few if observed == "fewest" else most)]
        means = mean_errors(rows, ["space", "method", "seed"],
                            ["method", "space", "observed", "seed"])  # fmt: skip
        return pd.concat({b: log_ratio(means[b], means["promp"]) for b in PREDICTION_BASELINES})

    return measure


#: The ProMP's prediction as the thesis timed it (section 4.4.2: condition frame by frame,
#: form the posterior, predict; the movement_primitives library), and ours (condition all
#: frames in one update, draw the posterior sample pathwise: :mod:`aepromp.timing`).
THESIS_ALGORITHM, OUR_ALGORITHM = "movement_primitives", "promp"


def ae_promp_faster(method: str):
    """The measure of "an AE-ProMP predicts much faster than the joint-space ProMP" with
    the ProMP's algorithm ``method`` (the same in both spaces): per autoencoder space and
    observed frames, log10 of the joint-space ProMP's seconds over the AE-ProMP's."""

    def measure(tables: Tables) -> pd.Series:
        seconds = having(prediction_seconds(tables).reset_index(), "method", [method],
                         "the prediction timings")  # fmt: skip
        seconds = seconds[seconds["method"] == method]
        require(seconds, "space", ["joint"], f"the {method} timings")
        seconds = seconds.set_index(["space", "observed"])["seconds"]
        joint = seconds.loc["joint"]
        latent = seconds.drop("joint", level="space")
        if latent.empty:
            raise NotMeasured("no AE-ProMP was timed")
        return log_ratio(joint.reindex(latent.index, level="observed"), latent)

    return measure


def baselines_faster(tables: Tables) -> pd.Series:
    """Per learned baseline, space and observed frames: log10 of the ProMP's seconds over
    the baseline's in that space."""
    seconds = prediction_seconds(tables)
    methods = set(seconds.index.get_level_values("method"))
    timed = [b for b in PREDICTION_BASELINES if b in methods]
    if "promp" not in methods or not timed:
        raise NotMeasured("the ProMP or the learned baselines were not timed")
    return pd.concat({b: log_ratio(seconds.loc["promp"], seconds.loc[b]) for b in timed},
                     names=["method"])  # fmt: skip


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
    Claim(
        "pred_ae_promp_faster",
        "Predicting with an AE-ProMP is much faster than with the joint-space ProMP.",
        "4.4.2",
        "log10 of the joint-space ProMP's wall time over an AE-ProMP's to predict one "
        "trajectory with the thesis' algorithm in both (movement_primitives: condition frame "
        "by frame, form the posterior, predict; prediction_timing, method "
        "movement_primitives, path full, mode single, AE seed 0), per AE space (mean over "
        'the observed frames); holds above log10(10) ("much": ten times; the thesis measured '
        "about 50)",
        '"To predict a 50 frame long sequence with the joint space ProMP takes on average '
        'five seconds, while the AE ProMPs only take a bit more than 0.1 seconds."',
        "fig4_8",
        ("prediction_timing",),
        ae_promp_faster(THESIS_ALGORITHM),
        TIME,
        np.log10(MUCH_FASTER),
        unit=("space",),
    ),
    Claim(
        "pred_ae_promp_faster_ours",
        "Ours: with our algorithm too, an AE-ProMP predicts much faster than the joint-space "
        "ProMP.",
        "4.4.2",
        "the same ratio with our algorithm in both spaces (one batched update on all observed "
        "frames, a pathwise posterior sample; prediction_timing, method promp, path full, mode "
        "single, AE seed 0), per AE space; holds above log10(10)",
        "(ours, beside the thesis' statement on its algorithm)",
        "fig4_8",
        ("prediction_timing",),
        ae_promp_faster(OUR_ALGORITHM),
        TIME,
        np.log10(MUCH_FASTER),
        unit=("space",),
        ours=True,
    ),
    Claim(
        "pred_ae_promp_as_accurate",
        "The best AE-ProMP predicts better than the joint-space ProMP.",
        "4.4.2",
        "log10 of the joint-space ProMP's MSE over the lowest AE-ProMP's (prediction mse, "
        "experiment main, estimate sample, common trajectories), per observed frames x AE "
        "seed; holds above 0 (no meaningful difference: an AE-ProMP is as accurate)",
        '"whether or not it is actually viable to use AE ProMP instead of ProMP" (read for '
        "accuracy)",
        "fig4_9",
        ("prediction",),
        ae_promp_as_accurate,
        RATIO,
    ),
    Claim(
        "pred_recurrent_overhead_negligible",
        "A recurrent AE adds no meaningful time to a prediction over the linear AE.",
        "4.4.2",
        "log10 of the wall time to predict one trajectory with the thesis' algorithm "
        "(prediction_timing, method movement_primitives, path full, mode single, mean over "
        "the observed frames, AE seed 0) in a recurrent AE's space over that in the linear "
        "AE's, per recurrent AE space; an equivalence: holds within 0 ± log10 1.5",
        '"The overhead from using a recurrent AE instead of a linear one seems neglectable."',
        "fig4_8",
        ("prediction_timing",),
        recurrent_overhead,
        TIME,
        unit=("space",),
        equivalent=True,
    ),
    Claim(
        "pred_baselines_faster",
        "The learned baselines predict faster than the ProMP.",
        "4.4.2",
        "log10 of the ProMP's wall time over a learned baseline's (LSTM-3LR, GRU) in the same "
        "space to predict one trajectory (prediction_timing, path full, mode single), per "
        "baseline x space x observed frames; holds above 0",
        '"the baselines actually outperform all ProMP based models by quite a bit. This is '
        'the case because the conditioning takes a long time."',
        "fig4_8",
        ("prediction_timing",),
        baselines_faster,
        TIME,
        unit=("method", "space"),
    ),
    Claim(
        "pred_more_observed",
        "Observing 60 % instead of 8 % of the motion lowers the ProMPs' prediction error.",
        "4.4.3",
        "log10 of the ProMP's MSE after the fewest observed frames over that after the most "
        "(4 and 30 in the default config; prediction mse, experiment main, estimate sample, "
        "common trajectories), per space x AE seed; holds above 0",
        '"when the ProMP gets to observe 60% of the movement [...] making the MSE go down '
        'for all of the model types"',
        "fig4_9",
        ("prediction",),
        more_observed,
        RATIO,
    ),
    Claim(
        "pred_hardest_actions",
        "Hand waving (A023) and taking a selfie (A032) are the hardest actions to predict.",
        "4.4.3",
        "log10 of the lower ProMP MSE of A023 and A032 over the highest of the other actions "
        "(prediction mse, experiment main, estimate sample, common trajectories), per space x "
        "observed frames x AE seed; holds above 0",
        '"the hand waving action seems to be one of the two most difficult motions for the '
        'ProMPs to predict. The other being the take selfie action."',
        "fig4_9",
        ("prediction",),
        hardest_actions,
        RATIO,
    ),
    Claim(
        "pred_drink_easiest",
        "Drinking water (A001) is the easiest action to predict.",
        "4.4.3",
        "log10 of the lowest ProMP MSE of the other actions over that of A001 (prediction mse, "
        "experiment main, estimate sample, common trajectories), per space x observed frames "
        "x AE seed; holds above 0",
        '"The action that seems to be the easiest to predict is the drink action, followed by '
        'the salute and the throw actions."',
        "fig4_9",
        ("prediction",),
        action_easier("A001"),
        RATIO,
    ),
    Claim(
        "pred_salute_before_throw",
        "Saluting (A038) is easier to predict than throwing (A007).",
        "4.4.3",
        "log10 of the ProMP MSE of A007 over that of A038 (prediction mse, experiment main, "
        "estimate sample, common trajectories), per space x observed frames x AE seed; holds "
        "above 0",
        '"The action that seems to be the easiest to predict is the drink action, followed by '
        'the salute and the throw actions."',
        "fig4_9",
        ("prediction",),
        action_easier("A038", ["A007"]),
        RATIO,
    ),
    Claim(
        "pred_vaes_comparable",
        "The ProMPs predict comparably well in the LSTM VAE's and the LSTM VAE Linear's spaces.",
        "4.4.3",
        "log10 of the ProMP's MSE in the LSTM VAE's space over that in the LSTM VAE Linear's "
        "(prediction mse, experiment main, estimate sample, common trajectories), per action x "
        "observed frames x AE seed; an equivalence: holds within 0 ± log10 1.25",
        '"Depending on the action either the linear decoder version or the full LSTM version '
        'does a little bit better, but overall the results are pretty comparable."',
        "fig4_9",
        ("prediction",),
        vaes_alike,
        COMPARABLE,
        equivalent=True,
    ),
    Claim(
        "pred_vae_spaces_lowest",
        "The ProMPs predict best in the LSTM VAEs' spaces.",
        "4.4.3",
        "log10 of the lowest ProMP MSE of the other autoencoders' spaces over the lower of "
        "the LSTM VAE's and the LSTM VAE Linear's (prediction mse, experiment main, estimate "
        "sample, common trajectories), per observed frames x action x AE seed; holds above 0",
        '"The models with the lowest MSE in the majority of cases are the LSTM VAE based models."',
        "fig4_9",
        ("prediction",),
        vae_spaces_lowest,
        RATIO,
    ),
    Claim(
        "pred_linear_salute_trouble",
        "After 8 % observed the linear AE's ProMP predicts the salute worse than the other "
        "spaces'.",
        "4.4.3",
        "log10 of the ProMP's MSE of A038 in the linear AE's space over the median of the "
        "other autoencoders' spaces after the fewest observed frames (prediction mse, "
        "experiment main, estimate sample, common trajectories), per AE seed; holds above 0",
        '"Only the linear AE seems to have some problems with the salute action when observing '
        '8% of the observation."',
        "fig4_9",
        ("prediction",),
        action_error_against_spaces("linear", "A038", "fewest"),
        RATIO,
    ),
    Claim(
        "pred_rnn_hand_waving",
        "After 60 % observed the RNN AE's ProMP predicts hand waving best of the spaces.",
        "4.4.3",
        "log10 of the ProMP's MSE of A023 in the RNN AE's space over the median of the other "
        "autoencoders' spaces after the most observed frames (prediction mse, experiment "
        "main, estimate sample, common trajectories), per AE seed; holds below 0",
        '"Interestingly the RNN seems to do best on the hand waving action when having '
        'observed 60% of the trajectory."',
        "fig4_9",
        ("prediction",),
        action_error_against_spaces("rnn", "A023", "most"),
        RATIO,
        0.0,
        False,
    ),
    Claim(
        "pred_vae_better",
        "The ProMPs predict better in the VAEs' spaces than in those of their AE counterparts.",
        "4.4.4",
        "log10 of the AE-ProMP's MSE over the VAE-ProMP's (LSTM AE - LSTM VAE, LSTM AE Linear "
        "- LSTM VAE Linear; prediction mse, experiment main, estimate sample, common "
        "trajectories), per pair x observed frames x AE seed; holds above 0",
        '"the VAE versions outperform their AE counterparts in terms of prediction MSE"; '
        '"The models with the lowest MSE in the majority of cases are the LSTM VAE based '
        'models." (section 4.4.3)',
        "fig4_9",
        ("prediction",),
        vae_better,
        RATIO,
    ),
    Claim(
        "pred_baselines_prefer_linear_decoder",
        "The learned baselines predict better with a linear decoder than with an LSTM decoder.",
        "4.4.4",
        "log10 of a learned baseline's (LSTM-3LR, GRU) MSE in the LSTM-decoder space over "
        "that in its linear-decoder counterpart's (LSTM AE - LSTM AE Linear, LSTM VAE - LSTM "
        "VAE Linear; prediction mse, experiment main, common trajectories), per pair x "
        "baseline x observed frames x AE seed; holds above 0",
        '"Also, the baselines seem to perform better with a linear decoder in most cases."',
        "fig4_11",
        ("prediction",),
        decoder_preference(PREDICTION_BASELINES, linear_better=True),
        RATIO,
    ),
    Claim(
        "pred_promp_prefers_lstm_decoder",
        "The ProMP predicts better with an LSTM decoder than with a linear decoder.",
        "4.4.4",
        "log10 of the ProMP's MSE in the linear-decoder space over that in its LSTM-decoder "
        "counterpart's (the same pairs; prediction mse, experiment main, estimate sample, "
        "common trajectories), per pair x observed frames x AE seed; holds above 0",
        '"This seems to have the opposite effect for the ProMP though."',
        "fig4_11",
        ("prediction",),
        decoder_preference(["promp"], linear_better=False),
        RATIO,
    ),
    Claim(
        "pred_vae_gain_linear",
        "The VAEs' advantage over their AE counterparts is larger with linear decoders.",
        "4.4.4",
        "log10(MSE LSTM AE Linear / LSTM VAE Linear) minus log10(MSE LSTM AE / LSTM VAE) of "
        "the ProMP (prediction mse, experiment main, estimate sample, common trajectories), "
        "per observed frames x AE seed; holds above 0",
        '"In some cases of the linear decoder, the difference is quite significant even."',
        "fig4_11",
        ("prediction",),
        vae_gain_larger_linear,
        RATIO,
    ),
    Claim(
        "pred_baselines_worse_hard_actions",
        "Against the ProMP, the learned baselines do worse on hand waving and taking a selfie "
        "than on the other actions.",
        "4.4.4",
        "log10 of a learned baseline's (LSTM-3LR, GRU) MSE over the ProMP's on A023 and A032 "
        "minus the same on the other actions, in the four LSTM spaces (prediction mse, "
        "experiment main, common trajectories), per baseline x space x observed frames x AE "
        "seed; holds above 0",
        '"the baselines do even worse in many cases for these actions"',
        "fig4_10",
        ("prediction",),
        baselines_worse_on_hard_actions,
        RATIO,
    ),
    Claim(
        "pred_promp_beats_baselines_lstm",
        "With LSTM decoders the ProMP predicts better than the learned baselines.",
        "4.4.4",
        "log10 of a learned baseline's (LSTM-3LR, GRU) MSE over the ProMP's in the spaces of "
        "the LSTM AE and the LSTM VAE (prediction mse, experiment main, estimate sample for "
        "the ProMP, common trajectories), per baseline x space x observed frames x AE seed; "
        "holds above 0",
        '"For the versions with an LSTM decoder both ProMPs outperform the baseline approaches."',
        "fig4_10",
        ("prediction",),
        promp_against_baselines(["lstm", "lstm_vae"]),
        RATIO,
    ),
    Claim(
        "pred_baselines_beat_promp_linear",
        "With linear decoders the learned baselines predict better than the ProMP after 8 % "
        "observed.",
        "4.4.4",
        "log10 of a learned baseline's (LSTM-3LR, GRU) MSE over the ProMP's in the spaces of "
        "the LSTM AE Linear and the LSTM VAE Linear after the fewest observed frames (4 in the "
        "default config; prediction mse, experiment main, common trajectories), per baseline "
        "x space x AE seed; holds below 0",
        '"For the linear decoder, versions the exact opposite is the case. The baselines '
        'mostly outperform the ProMP approaches."',
        "fig4_11",
        ("prediction",),
        promp_against_baselines(["lstm_ae_linear", "lstm_vae_linear"], "fewest"),
        RATIO,
        0.0,
        False,
    ),
    Claim(
        "pred_promp_beats_baselines_linear_60",
        "With linear decoders the ProMP predicts better than the learned baselines after 60 % "
        "observed.",
        "4.4.4",
        "log10 of a learned baseline's (LSTM-3LR, GRU) MSE over the ProMP's in the spaces of "
        "the LSTM AE Linear and the LSTM VAE Linear after the most observed frames (30 in the "
        "default config; prediction mse, experiment main, common trajectories), per baseline "
        "x space x AE seed; holds above 0",
        '"Only when having observed 60% of the trajectory here does the ProMP outperform the '
        'baselines."',
        "fig4_11",
        ("prediction",),
        promp_against_baselines(["lstm_ae_linear", "lstm_vae_linear"], "most"),
        RATIO,
    ),
    Claim(
        "pred_kl_linear_higher",
        "With KL factors below 1e-5 the ProMP predicts worse in the LSTM VAE Linear's space "
        "than in the LSTM VAE's.",
        "4.4.5",
        "log10 of the ProMP's MSE in the LSTM VAE Linear's space over that in the LSTM VAE's "
        "at the KL factors below 1e-5 (0 and 1e-6 in the default config; prediction mse, "
        "experiment kl, estimate sample, common trajectories), per KL factor x observed "
        "frames x AE seed; holds above 0",
        '"The MSEs for KL Factors smaller than 1e-5 are higher than the ones of the LSTM '
        'decoder model, though not by a huge amount."',
        "fig4_13",
        ("prediction",),
        linear_vae_higher_at_small_kl,
        RATIO,
    ),
    Claim(
        "pred_vae_without_kl_worse",
        "The ProMP predicts worse in the space of an LSTM VAE trained without KL loss than in "
        "the LSTM AE's.",
        "4.4.5",
        "log10 of the ProMP's MSE in the space of the LSTM VAE of KL factor 0 (experiment kl) "
        "over that in the LSTM AE's (experiment main; prediction mse, estimate sample, common "
        "trajectories), per observed frames x AE seed; holds above 0",
        '"the error seems to be higher for a VAE without KL Loss than for an AE with a very '
        'similar architecture"',
        "fig4_12",
        ("prediction",),
        vae_without_kl_worse,
        RATIO,
    ),
    Claim(
        "pred_kl_lstm_vae",
        "The more KL loss, the lower the prediction error in the LSTM VAE's space.",
        "4.4.5",
        "Spearman's rank correlation between the KL factor and the ProMP's MSE in the LSTM "
        "VAE's space (prediction mse, experiment kl, estimate sample, common trajectories), "
        "per observed frames x AE seed; holds below 0",
        '"both models seem to profit from increasing the influence the KL Loss has on the '
        'training"',
        "fig4_12",
        ("prediction",),
        kl_lowers_error("lstm_vae"),
        RANK,
        0.0,
        False,
    ),
    Claim(
        "pred_kl_lstm_vae_linear",
        "The more KL loss, the lower the prediction error in the LSTM VAE Linear's space.",
        "4.4.5",
        "Spearman's rank correlation between the KL factor and the ProMP's MSE in the LSTM "
        "VAE Linear's space (prediction mse, experiment kl, estimate sample, common "
        "trajectories), per observed frames x AE seed; holds below 0",
        '"both models seem to profit from increasing the influence the KL Loss has on the '
        'training"',
        "fig4_13",
        ("prediction",),
        kl_lowers_error("lstm_vae_linear"),
        RANK,
        0.0,
        False,
    ),
)
