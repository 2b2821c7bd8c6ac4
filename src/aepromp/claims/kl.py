"""The claims of thesis section 4.4.5, the KL factor's influence on the ProMPs'
predictions (``prediction``, experiment ``kl``), per AE seed.
"""

from __future__ import annotations

import pandas as pd

from .autoencoders import rank_correlation
from .rows import (
    log_ratio,
    mean_errors,
    prediction_rows,
)
from .rule import RANK, RATIO, Claim, NotMeasured, Tables

#: The KL factors "smaller than 1e-5" of thesis section 4.4.5.
SMALL_KL = 1e-5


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


CLAIMS: tuple[Claim, ...] = (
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
