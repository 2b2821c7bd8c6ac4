"""The claims of the thesis' future work (chapters 5 and 6): what it expects of the models it
proposes, each checked against the model it would improve on, per AE seed.

- the skeleton-graph decoders (section 6.2) against the linear AE, whose encoder they share;
- nonlinear PCA (6.3) against the linear AE it extends;
- one LSTM VAE per action (chapter 5) against the shared LSTM VAE;
- the adversarially fine-tuned linear AE (6.1) against the linear AE it starts from (the same
  training, seed for seed, before the fine-tuning).

Their rows are the experiment "future" of ``ae_grid`` and ``prediction`` and the table
``generation_future``; the thesis' models' are the experiment "main" and ``generation``.
Ratios are compared on a log10 scale.
"""

from __future__ import annotations

import pandas as pd

from .rows import (
    ae_values,
    generation_values,
    log_ratio,
    mean_errors,
    per_model,
    prediction_rows,
)
from .rule import RATIO, Claim, Tables

#: The skeleton-graph decoders (aepromp.models.skeletal), on the linear AE's encoder.
GRAPH_DECODERS = ("graph", "graph_fk")
#: The tables of the generation claims.
GENERATION_TABLES = ("generation", "generation_future")


def _generated(tables: Tables, metric: str, thesis: str, future: list[str]) -> pd.DataFrame:
    """``metric`` of the generated motion of the thesis model ``thesis`` and the ``future``
    models, as a table of AE seeds x models (:func:`generation_values`)."""
    return pd.concat([generation_values(tables, metric, [thesis]),
                      generation_values(tables, metric, future, "generation_future")],
                     axis=1)  # fmt: skip


def graph_bones(tables: Tables) -> pd.Series:
    """Per graph decoder and AE seed: log10 of the linear AE's bone-length deviation of
    generated motion over the graph decoder's."""
    values = _generated(tables, "bone_length_deviation", "linear", list(GRAPH_DECODERS))
    return pd.concat({m: log_ratio(values["linear"], values[m]) for m in GRAPH_DECODERS})


def nlpca_errors(tables: Tables) -> pd.Series:
    """Per error (reconstruction MSE, first-frame MSE) and AE seed: log10 of the linear AE's
    over NLPCA's."""
    errors = {}
    for metric in ("mse", "mse_first"):
        linear = per_model(ae_values(tables, "main", [metric]), metric, ["linear"])["linear"]
        nlpca = per_model(ae_values(tables, "future", [metric]), metric, ["nlpca"])["nlpca"]
        errors[metric] = log_ratio(linear, nlpca)
    return pd.concat(errors)


def action_vae(tables: Tables) -> pd.Series:
    """Per observed frames and AE seed: log10 of the shared LSTM VAE's ProMP prediction MSE
    over that of the per-action LSTM VAEs, on the trajectories both scored."""
    rows = pd.concat(
        [
            prediction_rows(tables, "main", ["promp"], ["lstm_vae"]),
            prediction_rows(tables, "future", ["promp"], ["lstm_vae_action"]),
        ]
    )
    rows = rows[(rows["method"] == "promp") & rows["space"].isin(["lstm_vae", "lstm_vae_action"])]
    means = mean_errors(rows, ["space", "seed"], ["space", "observed", "seed"])
    return log_ratio(means["lstm_vae"], means["lstm_vae_action"])


def adversarial_fid(tables: Tables) -> pd.Series:
    """Per AE seed: log10 of the linear AE's FID over the fine-tuned one's."""
    values = _generated(tables, "fid", "linear", ["linear_adv"])
    return log_ratio(values["linear"], values["linear_adv"])


CLAIMS: tuple[Claim, ...] = (
    Claim(
        "future_action_vae",
        "Action-specific LSTM VAEs predict better than the LSTM VAE shared by all actions.",
        "5",
        "log10 of the shared LSTM VAE's ProMP MSE over that of the per-action LSTM VAEs "
        "(prediction mse, experiments main and future, estimate sample, common trajectories), "
        "per observed frames x AE seed; holds above 0",
        '"the variational models map movements into tighter space. This is useful when '
        "demonstrations of the same action are mapped into similar spaces, and rather harmful "
        "when this happens for different actions. One possible way to take advantage of this "
        'behavior could be to train action specific VAEs"',
        "fig_future_prediction",
        ("prediction",),
        action_vae,
        RATIO,
    ),
    Claim(
        "future_adversarial_fid",
        "Adversarial fine-tuning of the decoder lowers the FID of the generated motion.",
        "6.1",
        "log10 of the linear AE's FID over that of the same AE after the adversarial "
        "fine-tuning of its decoder (generation and generation_future fid, all actions, mean "
        "over generation seeds), per AE seed; holds above 0",
        '"The idea now would be to use this framework to improve the generative capacity of '
        'the ProMP and the decoder."',
        "fig_future_generation",
        GENERATION_TABLES,
        adversarial_fid,
        RATIO,
    ),
    Claim(
        "future_graph_bones",
        "The skeleton-graph decoders (plain and with the forward-kinematic head) reduce the "
        "bone-length deviation of generated motion.",
        "6.2",
        "log10 of the linear AE's bone-length deviation of generated motion over the graph "
        "decoder's, on the same linear encoder (generation and generation_future "
        "bone_length_deviation, all actions, mean over generation seeds), per decoder x AE "
        "seed; holds above 0",
        '"This could prevent phenomena like the stretching of an arm to perform a throwing '
        'motion."',
        "fig_future_generation",
        GENERATION_TABLES,
        graph_bones,
        RATIO,
    ),
    Claim(
        "future_nlpca",
        "NLPCA keeps the linear AE's first-frame error and lowers its reconstruction MSE.",
        "6.3",
        "log10 of the linear AE's test MSE over NLPCA's, of all frames (mse) and of the first "
        "five (mse_first), at the main setting (ae_grid, experiments main and future), per "
        "error x AE seed; holds above 0",
        '"This would have the advantages of using a linear AE with ProMP, like good decoding '
        "of the first few frames, while also possibly more accurately representing the "
        'skeleton in the latent space."',
        "fig_future_reconstruction",
        ("ae_grid", "ae_runs"),
        nlpca_errors,
        RATIO,
    ),
)
