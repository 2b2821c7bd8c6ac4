"""The claims measured on the autoencoder grid (``ae_grid``, ``ae_runs``): thesis section 4.3
and what sections 4.4 and 4.5 say about the decoders' first frames and their randomness.

Errors are the test reconstruction MSE (m²) of the runs of one experiment; a ratio of two
errors is compared on a log10 scale, so that 0 means equal.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..grid import RUN_PARAMS
from ..models.registry import RECURRENT_DECODERS
from .rows import DECODER_PAIRS, ae_values, having, log_ratio, models_of, per_model, split_ratio
from .rule import COMPARABLE, MILLIMETRE, RANK, RATIO, Claim, NotMeasured, Tables

AE_TABLES = ("ae_grid", "ae_runs")
#: The autoencoders whose reconstruction the thesis finds "pretty comparable" (4.3.1).
COMPARABLE_AES = ("rnn", "lstm", "lstm_vae")
#: The latent size below which the thesis found every model struggling (section 4.3.1).
SMALL_LATENT = 6
#: The batch size from which the thesis found the error "really high" (section 4.3.2).
LARGE_BATCH = 40


def linear_lowest(tables: Tables) -> pd.Series:
    """Per seed: log10 of the lowest MSE of the other models over the linear AE's."""
    rows = ae_values(tables, "main", ["mse"])
    mse = per_model(rows, "mse", ["linear", *[m for m in models_of(rows) if m != "linear"]])
    return log_ratio(mse.drop(columns="linear").min(axis=1), mse["linear"])


def lstm_ae_linear_next(tables: Tables) -> pd.Series:
    """Per seed: log10 of the lowest MSE of the models other than the linear AE and the
    LSTM AE Linear over the LSTM AE Linear's."""
    rows = ae_values(tables, "main", ["mse"])
    others = [m for m in models_of(rows) if m not in ("linear", "lstm_ae_linear")]
    mse = per_model(rows, "mse", ["lstm_ae_linear", *others])
    if not others:
        raise NotMeasured("the main setting has no model besides the linear AEs")
    return log_ratio(mse[others].min(axis=1), mse["lstm_ae_linear"])


def small_latent_worse(tables: Tables) -> pd.Series:
    """Per model, hidden size and seed of the latent/hidden grid: log10 of the mean MSE of
    the latent sizes below 6 over that of the others."""
    rows = ae_values(tables, "latent_hidden", ["mse"])
    return split_ratio(rows, rows["latent"] < SMALL_LATENT, "latent")


def large_batch_worse(tables: Tables) -> pd.Series:
    """Per model, sequence length and seed of the batch/sequence grid: log10 of the mean MSE
    of the batch sizes of 40 and more over that of the smaller batches."""
    rows = ae_values(tables, "batch_seq", ["mse"])
    return split_ratio(rows, rows["batch_size"] >= LARGE_BATCH, "batch_size")


def lstm_short_sequences(tables: Tables) -> pd.Series:
    """Per batch size and sequence length shorter than the longest of the batch/sequence
    grid: log10 of the LSTM AE's MSE over the RNN AE's."""
    rows = ae_values(tables, "batch_seq", ["mse"])
    rows = having(rows[rows["seq_len"] < rows["seq_len"].max()], "model", ["lstm", "rnn"],
                  "the batch/sequence runs shorter than the longest")  # fmt: skip
    mse = rows.pivot_table(index=["batch_size", "seq_len", "seed"], columns="model",
                           values="value")  # fmt: skip
    return log_ratio(mse["lstm"], mse["rnn"])


def lstm_ae_linear_beats_lstm(tables: Tables) -> pd.Series:
    """Per seed: log10 of the LSTM AE's MSE over the LSTM AE Linear's (the same encoder)."""
    rows = ae_values(tables, "main", ["mse"])
    mse = per_model(rows, "mse", ["lstm", "lstm_ae_linear"])
    return log_ratio(mse["lstm"], mse["lstm_ae_linear"])


def recurrent_spread(tables: Tables) -> pd.Series:
    """Per seed: log10 of the highest MSE of the RNN AE, the LSTM AE and the LSTM VAE over
    the lowest, at the main setting."""
    rows = ae_values(tables, "main", ["mse"])
    mse = per_model(rows, "mse", list(COMPARABLE_AES))
    return np.log10(mse.max(axis=1) / mse.min(axis=1))


def more_inconsistent(model: str, than: str):
    """The measure of "``model`` reconstructs more inconsistently over the seeds than
    ``than``": per seed, the distance of ``log10`` of ``model``'s MSE from its median over the
    seeds minus the same of ``than``."""

    def measure(tables: Tables) -> pd.Series:
        rows = ae_values(tables, "main", ["mse"])
        logs = np.log10(per_model(rows, "mse", [model, than]))
        spread = (logs - logs.median()).abs()
        return spread[model] - spread[than]

    return measure


def small_batch_best(tables: Tables) -> pd.Series:
    """Per cell of the batch/sequence grid but the batch size (model, sequence length): log10
    of the lowest MSE of the larger batch sizes over that of the smallest."""
    rows = ae_values(tables, "batch_seq", ["mse"])
    smallest = rows["batch_size"] == rows["batch_size"].min()
    if smallest.all():
        raise NotMeasured("the batch/sequence grid has one batch size")
    keys = [p for p in RUN_PARAMS if p != "batch_size"]
    small = rows[smallest].groupby(keys, dropna=False)["value"].mean()
    return log_ratio(rows[~smallest].groupby(keys, dropna=False)["value"].min(), small)


def random_state_first_frames(tables: Tables) -> pd.Series:
    """Per LSTM decoder and seed of the init-state comparison: log10(mse_first / mse_rest)
    when decoding from a random initial state minus the same from zeros."""
    rows = ae_values(tables, "init_state", ["mse_first", "mse_rest"])
    rows = having(rows, "model", list(DECODER_PAIRS), "the init-state runs")
    rows = having(rows, "init_state", ["random", "zeros"], "the init-state runs")
    wide = rows.pivot_table(index=["model", "seed", "init_state"], columns="metric",
                            values="value")  # fmt: skip
    excess = np.log10(wide["mse_first"] / wide["mse_rest"]).unstack("init_state")
    return (excess["random"] - excess["zeros"]).dropna()


def kl_raises_mse(model: str):
    """The measure of "the KL factor raises the MSE of ``model``": per seed, Spearman's rank
    correlation between the KL factors of the KL grid and the MSE."""

    def measure(tables: Tables) -> pd.Series:
        rows = having(ae_values(tables, "kl", ["mse"]), "model", [model], "the KL runs")
        rows = rows[rows["model"] == model]
        if rows["kl_factor"].nunique() < 2:
            raise NotMeasured(f"the KL grid of {model} has fewer than 2 KL factors")
        return rows.groupby("seed")[["kl_factor", "value"]].apply(rank_correlation)

    return measure


def rank_correlation(pairs: pd.DataFrame) -> float:
    """Spearman's rank correlation of the two columns of ``pairs`` (0 when a column is
    constant: no monotonic trend)."""
    ranks = pairs.rank()
    if (ranks.nunique() < 2).any():
        return 0.0
    return float(ranks.iloc[:, 0].corr(ranks.iloc[:, 1]))


def first_frame_excess(tables: Tables, models: list[str]) -> pd.DataFrame:
    """Per seed (rows) and model: log10 of the MSE of the first frames (``mse_first``) over
    that of the rest (``mse_rest``) at the main setting."""
    rows = ae_values(tables, "main", ["mse_first", "mse_rest"])
    return np.log10(per_model(rows, "mse_first", models) / per_model(rows, "mse_rest", models))


def rnn_first_frames(tables: Tables) -> pd.Series:
    """Per seed: log10 of the RNN AE's first frames' MSE over the rest's."""
    return first_frame_excess(tables, ["rnn"])["rnn"]


def lstm_first_frames(tables: Tables) -> pd.Series:
    """Per LSTM decoder and seed: log10 of its first frames' MSE over the rest's."""
    return first_frame_excess(tables, list(DECODER_PAIRS)).stack()


def decode_spread(tables: Tables) -> pd.Series:
    """Per seed: the smallest decode spread (mm) of the recurrent decoders minus the largest
    of the linear decoders, at the main setting."""
    rows = ae_values(tables, "main", ["decode_spread"])
    models = models_of(rows)
    recurrent = [m for m in models if m in RECURRENT_DECODERS]
    linear = [m for m in models if m not in RECURRENT_DECODERS]
    if not recurrent or not linear:
        raise NotMeasured("the main setting lacks a recurrent or a linear decoder")
    spread = 1000.0 * per_model(rows, "decode_spread", recurrent + linear)
    return spread[recurrent].min(axis=1) - spread[linear].max(axis=1)


CLAIMS: tuple[Claim, ...] = (
    Claim(
        "ae_linear_lowest",
        "The linear AE reconstructs with the lowest MSE of the autoencoders.",
        "4.3.1",
        "log10 of the lowest test MSE of the other autoencoders over the linear AE's, at the "
        "main setting (ae_grid mse, experiment main), per AE seed; holds above 0",
        '"the purely linear AE has the lowest MSE out of the bunch, no matter the settings"',
        "fig_ae_seeds",
        AE_TABLES,
        linear_lowest,
        RATIO,
    ),
    Claim(
        "ae_lstm_ae_linear_inconsistent",
        "The LSTM AE Linear's reconstruction varies more over the seeds than the linear AE's.",
        "5",
        "per AE seed, the distance of log10 of the LSTM AE Linear's test MSE from its median "
        "over the seeds minus that of the linear AE (ae_grid mse, experiment main); holds "
        "above 0",
        '"The quality of these reconstructions in terms of MSE is far more inconsistent than '
        'the full linear AE and strongly depends on the random initialization of the LSTM."',
        "fig_ae_seeds",
        AE_TABLES,
        more_inconsistent("lstm_ae_linear", "linear"),
        RATIO,
    ),
    Claim(
        "ae_lstm_ae_linear_next",
        "Of the other autoencoders, the LSTM AE Linear comes closest to the linear AE's MSE.",
        "5",
        "log10 of the lowest test MSE of the autoencoders other than the linear AE and the "
        "LSTM AE Linear over the LSTM AE Linear's (ae_grid mse, experiment main), per AE seed; "
        "holds above 0",
        '"The only model that got close to the MSE of the linear AE is the LSTM AE Linear '
        'model." (also section 4.3.1)',
        "fig_ae_seeds",
        AE_TABLES,
        lstm_ae_linear_next,
        RATIO,
    ),
    Claim(
        "ae_lstm_ae_linear_beats_lstm",
        "The LSTM AE Linear reconstructs better than the LSTM AE.",
        "4.3.1",
        "log10 of the LSTM AE's test MSE over the LSTM AE Linear's at the main setting "
        "(ae_grid mse, experiment main), per AE seed; holds above 0",
        '"The LSTM AE Linear, from a reconstruction MSE point of view, does seem to '
        'outperform its pure LSTM counterpart."',
        "fig_ae_seeds",
        AE_TABLES,
        lstm_ae_linear_beats_lstm,
        RATIO,
    ),
    Claim(
        "ae_lstm_vae_linear_unstable",
        "The LSTM VAE Linear's reconstruction varies more over the seeds than the LSTM VAE's.",
        "4.3.1",
        "per AE seed, the distance of log10 of the LSTM VAE Linear's test MSE from its median "
        "over the seeds minus that of the LSTM VAE (ae_grid mse, experiment main); holds above "
        "0",
        '"The LSTM VAE with the linear decoder is more unstable in how well it reconstructs '
        'the movement."',
        "fig_ae_seeds",
        AE_TABLES,
        more_inconsistent("lstm_vae_linear", "lstm_vae"),
        RATIO,
    ),
    Claim(
        "ae_recurrent_comparable",
        "The RNN AE, the LSTM AE and the LSTM VAE reconstruct comparably well.",
        "4.3.1",
        "log10 of the highest test MSE of the three over the lowest at the main setting "
        "(ae_grid mse, experiment main), per AE seed; an equivalence: holds within 0 ± log10 "
        "1.25",
        '"the overall performance is pretty comparable between the RNN AE, LSTM AE, and LSTM VAE"',
        "fig_ae_seeds",
        AE_TABLES,
        recurrent_spread,
        COMPARABLE,
        equivalent=True,
    ),
    Claim(
        "ae_small_latent_worse",
        "Latent spaces smaller than six dimensions reconstruct worse.",
        "4.3.1",
        "log10 of the mean test MSE at latent sizes below 6 over that at the other sizes "
        "(ae_grid mse, experiment latent_hidden), per model x hidden size x seed; holds above 0",
        '"All of the models seem to struggle a bit with latent space sizes smaller than six"',
        "fig4_2",
        AE_TABLES,
        small_latent_worse,
        RATIO,
        unit=("model", "hidden"),
    ),
    Claim(
        "ae_large_batch_worse",
        "Batch sizes of 40 and more give a much higher reconstruction MSE.",
        "4.3.2",
        "log10 of the mean test MSE at batch sizes >= 40 over that at the smaller ones "
        "(ae_grid mse, experiment batch_seq), per model x sequence length x seed; holds above "
        'log10(2) ("much": at least twice; our reading)',
        '"the MSE gets really high for batch sizes larger than 40 and is best for really '
        'small batch sizes"',
        "fig4_3",
        AE_TABLES,
        large_batch_worse,
        RATIO,
        np.log10(2.0),
        unit=("model", "seq_len"),
    ),
    Claim(
        "ae_small_batch_best",
        "The smallest batch size reconstructs best.",
        "4.3.2",
        "log10 of the lowest test MSE at the larger batch sizes over that at the smallest "
        "(5 in the default config; ae_grid mse, experiment batch_seq, one seed), per model x "
        "sequence length; holds above 0",
        '"the MSE [...] is best for really small batch sizes"',
        "fig4_3",
        AE_TABLES,
        small_batch_best,
        RATIO,
        unit=("model", "seq_len"),
    ),
    Claim(
        "ae_lstm_short_sequences",
        "On short sequences the LSTM AE reconstructs worse than the RNN AE.",
        "4.3.2",
        "log10 of the LSTM AE's test MSE over the RNN AE's at the sequence lengths shorter "
        "than the longest of the batch/sequence grid (10 and 30 in the default config; "
        "ae_grid mse, experiment batch_seq, one seed), per batch size x sequence length; "
        "holds above 0",
        '"the LSTM takes longer to update the internal cell state and produce actual '
        "reconstructions, while the RNN with its simple recurrence performs well, very "
        'quickly"',
        "fig4_3",
        AE_TABLES,
        lstm_short_sequences,
        RATIO,
        unit=("batch_size", "seq_len"),
    ),
    Claim(
        "ae_kl_mse_lstm_vae",
        "The more KL loss, the higher the LSTM VAE's reconstruction MSE.",
        "4.3.3",
        "Spearman's rank correlation between the KL factor and the test MSE of the LSTM VAE "
        "(ae_grid mse, experiment kl), per AE seed; holds above 0",
        '"For both the MSE gets higher as the influence of the KL Loss on the training of '
        'the models rises."',
        "fig4_4",
        AE_TABLES,
        kl_raises_mse("lstm_vae"),
        RANK,
    ),
    Claim(
        "ae_kl_mse_lstm_vae_linear",
        "The more KL loss, the higher the LSTM VAE Linear's reconstruction MSE.",
        "4.3.3",
        "Spearman's rank correlation between the KL factor and the test MSE of the LSTM VAE "
        "Linear (ae_grid mse, experiment kl), per AE seed; holds above 0",
        '"For both the MSE gets higher as the influence of the KL Loss on the training of '
        'the models rises."',
        "fig4_5",
        AE_TABLES,
        kl_raises_mse("lstm_vae_linear"),
        RANK,
    ),
    Claim(
        "ae_lstm_first_frames",
        "The LSTM decoders decode the first frames worse than the rest.",
        "4.4.4",
        "log10 of the test MSE of the first 5 frames (mse_first) over that of the rest "
        "(mse_rest) of the LSTM AE and the LSTM VAE at the main setting (ae_grid, experiment "
        "main), per model x AE seed; holds above 0",
        '"The first few frames of a decoded trajectory are going to be terrible for the LSTM '
        'decoder models, because of the random initialization."',
        "fig_init_state",
        AE_TABLES,
        lstm_first_frames,
        RATIO,
    ),
    Claim(
        "ae_random_state_first_frames",
        "The LSTM decoders' first frames are bad because of the random initial state.",
        "4.4.4",
        "log10(mse_first / mse_rest) of the LSTM AE and the LSTM VAE decoding from a random "
        "initial state minus the same decoding from zeros (ae_grid, experiment init_state), "
        "per model x AE seed; holds above 0",
        '"The first few frames of a decoded trajectory are going to be terrible for the LSTM '
        'decoder models, because of the random initialization."',
        "fig_init_state",
        AE_TABLES,
        random_state_first_frames,
        RATIO,
    ),
    Claim(
        "ae_rnn_first_frames",
        "The RNN decoder decodes the first frames worse than the rest, too.",
        "4.4.7",
        "log10 of the RNN AE's test MSE of the first 5 frames over that of the rest at the "
        "main setting (ae_grid, experiment main), per AE seed; holds above 0",
        '"The RNN also suffers from the problem of random initialization at the beginning."',
        "fig_init_state",
        AE_TABLES,
        rnn_first_frames,
        RATIO,
    ),
    Claim(
        "ae_decode_spread",
        "Two decodings of a latent trajectory differ with a recurrent decoder, not with a "
        "linear one.",
        "4.4.7",
        "the smallest decode_spread (mm: RMS joint distance between two decodings of the same "
        "latent test trajectories) of the recurrent decoders minus the largest of the linear "
        "decoders, at the main setting (ae_grid, experiment main), per AE seed; holds above 0",
        '"because there is no randomness in the decoding process, sequences could be '
        "decoded multiple times and each time the result would be the same. For all of the "
        'RNN based models, this is not the case"',
        "fig4_17",
        AE_TABLES,
        decode_spread,
        MILLIMETRE,
    ),
)
