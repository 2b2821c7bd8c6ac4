"""The claims of thesis sections 4.4.3 and 4.4.4, movement prediction by the spaces, the
actions and the learned baselines (``prediction``).

Errors are the prediction MSE (m², predicted frames, joint space) of the thesis' estimate
(:func:`~aepromp.claims.rows.thesis_estimate`), averaged over the test trajectories that
every compared space, method and seed scored (:func:`~aepromp.claims.rows.mean_errors`);
ratios are compared on a log10 scale. The basis sweep is :mod:`~aepromp.claims.basis`, the
wall times :mod:`~aepromp.claims.speed`, the KL grid :mod:`~aepromp.claims.kl`.
"""

from __future__ import annotations

from collections.abc import Sequence

import pandas as pd

from ..models.registry import PREDICTION_BASELINES
from .rows import (
    DECODER_PAIRS,
    log_ratio,
    mean_errors,
    observed_bounds,
    prediction_rows,
    require,
)
from .rule import COMPARABLE, RATIO, Claim, NotMeasured, Tables

#: Each VAE with the AE of the same architecture (thesis figure 3.1).
VAE_PAIRS = {"lstm_vae": "lstm", "lstm_vae_linear": "lstm_ae_linear"}


#: The actions the thesis found hardest to predict: hand waving and taking a selfie.
HARDEST = ("A023", "A032")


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
    AE-ProMP's (the lowest of the autoencoders' spaces), both of the seed's replicate
    (:mod:`aepromp.streams`: the same demonstrations)."""
    means = promp_errors(tables).groupby(["space", "observed", "seed"], dropna=False).mean()
    require(means.reset_index(), "space", ["joint"], "the ProMP predictions")
    joint = means.xs("joint", level="space")
    best = means.drop("joint", level="space").groupby(["observed", "seed"]).min()
    if best.empty:
        raise NotMeasured("no AE-ProMP predicted")
    return log_ratio(joint, best)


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


CLAIMS: tuple[Claim, ...] = (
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
)
