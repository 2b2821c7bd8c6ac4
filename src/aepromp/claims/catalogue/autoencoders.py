"""The thesis' result statements of section 4.3, the autoencoders."""

from __future__ import annotations

from .statement import Statement

STATEMENTS: tuple[Statement, ...] = (
    Statement(
        "4.3.1",
        "the purely linear AE has the lowest MSE out of the bunch, no matter the settings",
        "ae_linear_lowest",
    ),
    Statement(
        "4.3.1",
        "Only when the random initialization of the LSTM encoder is favorable does the LSTM AE "
        "with the linear decoder get similarly low MSEs",
        "ae_lstm_ae_linear_next",
    ),
    Statement(
        "4.3.1",
        "even though it looks like the hidden and latent dimensions matter a great deal, they "
        "don't",
        reason=(
            "a cause the pipeline cannot isolate: the latent x hidden grid trains one seed per "
            "cell, so the seed's and the sizes' effects are not separated"
        ),
    ),
    Statement(
        "4.3.1",
        "too high latent space and hidden dimensions do increase the MSE for the LSTM VAE Linear "
        "model",
        reason=(
            "too few units: the latent x hidden grid trains one seed per cell, and the LSTM VAE "
            "Linear has 3 cells at the largest hidden size (5 needed for an interval)"
        ),
    ),
    Statement(
        "4.3.1",
        "All of the models seem to struggle a bit with latent space sizes smaller than six",
        "ae_small_latent_worse",
    ),
    Statement(
        "4.3.1",
        "the overall performance is pretty comparable between the RNN AE, LSTM AE, and LSTM VAE",
        "ae_recurrent_comparable",
    ),
    Statement(
        "4.3.1",
        "The LSTM AE Linear, from a reconstruction MSE point of view, does seem to outperform its "
        "pure LSTM counterpart",
        "ae_lstm_ae_linear_beats_lstm",
    ),
    Statement(
        "4.3.1",
        "For the LSTM VAE and its linear decoder version, the same cannot be said necessarily. The"
        " LSTM VAE with the linear decoder is more unstable",
        "ae_lstm_vae_linear_unstable",
    ),
    Statement(
        "4.3.2",
        "the MSE gets really high for batch sizes larger than 40",
        "ae_large_batch_worse",
    ),
    Statement(
        "4.3.2",
        "and is best for really small batch sizes",
        "ae_small_batch_best",
    ),
    Statement(
        "4.3.2",
        "the LSTM takes longer to update the internal cell state and produce actual "
        "reconstructions, while the RNN with its simple recurrence performs well, very quickly",
        "ae_lstm_short_sequences",
    ),
    Statement(
        "4.3.3",
        "For both the MSE gets higher as the influence of the KL Loss on the training of the "
        "models rises",
        "ae_kl_mse_lstm_vae",
    ),
    Statement(
        "4.3.3",
        "For both the MSE gets higher as the influence of the KL Loss on the training of the "
        "models rises",
        "ae_kl_mse_lstm_vae_linear",
    ),
    Statement(
        "4.3.3",
        "There is some amount of randomness involved again ... this happens because of the random "
        "initialization and random sampling from the test set",
        reason=(
            "a cause the pipeline cannot isolate: one AE seed sets both the initialisation and the"
            " data order"
        ),
    ),
    Statement(
        "4.3.4",
        "The linear AE seems to have the largest amount of variance in how close the different "
        "demonstrations are located to one another",
        reason=(
            "a setting the pipeline does not run: the 2-D latent space experiment trains one run "
            "per model (no spread over seeds), and the thesis judges its figures by eye"
        ),
    ),
    Statement(
        "4.3.4",
        "for some of the AEs the trajectories look very similar. This is especially the case for "
        "the LSTM VAE and its linear decoder version",
        reason=(
            "a setting the pipeline does not run: the 2-D latent space experiment trains one run "
            "per model (no spread over seeds), and the thesis judges its figures by eye"
        ),
    ),
    Statement(
        "4.3.4",
        "Both LSTM AEs also capture this, but to a lesser extent. The linear and RNN AE do also "
        "show signs of this behavior, but much less so",
        reason=(
            "a setting the pipeline does not run: the 2-D latent space experiment trains one run "
            "per model (no spread over seeds), and the thesis judges its figures by eye"
        ),
    ),
    Statement(
        "4.3.4",
        "As far as we can tell all of the AEs do this besides maybe the LSTM AE",
        reason=(
            "a setting the pipeline does not run: the 2-D latent space experiment trains one run "
            "per model (no spread over seeds), and the thesis judges its figures by eye"
        ),
    ),
    Statement(
        "4.3.5",
        "it seems plausible that having a more meaningful latent space could outweigh perfect "
        "reconstruction performance",
        reason=(
            "a speculation the pipeline cannot test: no measure of how meaningful a latent space is"
        ),
    ),
    Statement(
        "4.3.5",
        "the reconstructions of the linear AE visibly stutter when looking at the output manually",
        reason=(
            "judged by eye: the autoencoder tables have no smoothness (jerk) of the reconstructions"
        ),
    ),
)
