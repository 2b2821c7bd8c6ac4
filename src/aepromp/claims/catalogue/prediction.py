"""The thesis' result statements of section 4.4, movement prediction."""

from __future__ import annotations

from .statement import Statement

STATEMENTS: tuple[Statement, ...] = (
    Statement(
        "4.4.1",
        "we can see a general trend that high degrees require lower amounts of variances",
        "pred_more_bases_narrower",
    ),
    Statement(
        "4.4.1",
        "lower degrees don't work well for predicting movements, especially for the ProMP trained "
        "directly in the joint space",
        "pred_few_bases_worse",
    ),
    Statement(
        "4.4.1",
        "This is for example also the case for the joint space ProMP using high scale values",
        reason=(
            "too few units: one space (the joint space) of one seed; the widths' share of "
            "unstable cells is pred_many_wide_unstable's, in every space"
        ),
    ),
    Statement(
        "4.4.1",
        "using 25 basis functions and a scale of 0.001 works well for prediction in all spaces and"
        " all actions",
        "pred_basis_thesis_setting",
    ),
    Statement(
        "4.4.1",
        "the recurrent AEs have a higher tolerance against this numerical instability and are less"
        " choosy in the kinds of settings used",
        "pred_basis_tolerance",
    ),
    Statement(
        "4.4.1",
        "Especially the models trained in the LSTM AE and VAE spaces have really low MSE in "
        "comparison to the other models",
        "pred_lstm_spaces_low_sweep",
    ),
    Statement(
        "4.4.1",
        "high degrees mixed with high variances often result in numerical instabilities",
        "pred_many_wide_unstable",
    ),
    Statement(
        "4.4.2",
        "whether or not it is actually viable to use AE ProMP instead of ProMP",
        "pred_ae_promp_as_accurate",
    ),
    Statement(
        "4.4.2",
        "It turns out that it is a lot quicker to do so than generating them by using a ProMP in "
        "the joint space",
        "pred_ae_promp_faster",
    ),
    Statement(
        "4.4.2",
        "The overhead from using a recurrent AE instead of a linear one seems neglectable",
        "pred_recurrent_overhead_negligible",
    ),
    Statement(
        "4.4.2",
        "the baselines actually outperform all ProMP based models by quite a bit",
        "pred_baselines_faster",
    ),
    Statement(
        "4.4.2",
        "This is the case because the conditioning takes a long time",
        reason=(
            "already implied by gen_faster_than_prediction: without conditioning the ProMPs "
            "generate faster than they predict"
        ),
    ),
    Statement(
        "4.4.2",
        "A lower number of basis functions also reduces the time it takes to sample from a ProMP",
        reason=(
            "a setting the pipeline does not run: the prediction is timed with one basis setting "
            "(25 bases) only"
        ),
    ),
    Statement(
        "4.4.2",
        "the joint space ProMP takes on average five seconds, while the AE ProMPs only take a bit "
        "more than 0.1 seconds",
        "pred_ae_promp_faster",
    ),
    Statement(
        "4.4.3",
        "the hand waving action seems to be one of the two most difficult motions for the ProMPs "
        "to predict. The other being the take selfie action",
        "pred_hardest_actions",
    ),
    Statement(
        "4.4.3",
        "The selfie taking action is rather difficult to accurately predict because there is no "
        "knowing how long a person may wait",
        reason=(
            "a cause the pipeline cannot isolate: the waiting before the picture is not measured"
        ),
    ),
    Statement(
        "4.4.3",
        "when the ProMP gets to observe 60% of the movement ... making the MSE go down for all of "
        "the model types",
        "pred_more_observed",
    ),
    Statement(
        "4.4.3",
        "The action that seems to be the easiest to predict is the drink action",
        "pred_drink_easiest",
    ),
    Statement(
        "4.4.3",
        "followed by the salute and the throw actions",
        "pred_salute_before_throw",
    ),
    Statement(
        "4.4.3",
        "Only the linear AE seems to have some problems with the salute action when observing 8% "
        "of the observation",
        "pred_linear_salute_trouble",
    ),
    Statement(
        "4.4.3",
        "The models with the lowest MSE in the majority of cases are the LSTM VAE based models",
        "pred_vae_spaces_lowest",
    ),
    Statement(
        "4.4.3",
        "Depending on the action either the linear decoder version or the full LSTM version does a"
        " little bit better, but overall the results are pretty comparable",
        "pred_vaes_comparable",
    ),
    Statement(
        "4.4.3",
        "Interestingly the RNN seems to do best on the hand waving action when having observed 60%"
        " of the trajectory",
        "pred_rnn_hand_waving",
    ),
    Statement(
        "4.4.3",
        "Because the RNN is outperformed when not much of the trajectory ... is observed",
        reason=(
            "already implied by pred_vae_spaces_lowest (measured per observed fraction, 8 % too)"
        ),
    ),
    Statement(
        "4.4.4",
        "the VAE versions outperform their AE counterparts in terms of prediction MSE",
        "pred_vae_better",
    ),
    Statement(
        "4.4.4",
        "In some cases of the linear decoder, the difference is quite significant even",
        "pred_vae_gain_linear",
    ),
    Statement(
        "4.4.4",
        "the baselines seem to perform better with a linear decoder in most cases",
        "pred_baselines_prefer_linear_decoder",
    ),
    Statement(
        "4.4.4",
        "This seems to have the opposite effect for the ProMP though",
        "pred_promp_prefers_lstm_decoder",
    ),
    Statement(
        "4.4.4",
        "For the versions with an LSTM decoder both ProMPs outperform the baseline approaches",
        "pred_promp_beats_baselines_lstm",
    ),
    Statement(
        "4.4.4",
        "For the linear decoder, versions the exact opposite is the case. The baselines mostly "
        "outperform the ProMP approaches",
        "pred_baselines_beat_promp_linear",
    ),
    Statement(
        "4.4.4",
        "Only when having observed 60% of the trajectory here does the ProMP outperform the "
        "baselines",
        "pred_promp_beats_baselines_linear_60",
    ),
    Statement(
        "4.4.4",
        "The first few frames of a decoded trajectory are going to be terrible for the LSTM "
        "decoder models",
        "ae_lstm_first_frames",
    ),
    Statement(
        "4.4.4",
        "terrible for the LSTM decoder models, because of the random initialization",
        "ae_random_state_first_frames",
    ),
    Statement(
        "4.4.4",
        "the baselines do even worse in many cases for these actions",
        "pred_baselines_worse_hard_actions",
    ),
    Statement(
        "4.4.5",
        "both models seem to profit from increasing the influence the KL Loss has on the training",
        "pred_kl_lstm_vae",
    ),
    Statement(
        "4.4.5",
        "both models seem to profit from increasing the influence the KL Loss has on the training",
        "pred_kl_lstm_vae_linear",
    ),
    Statement(
        "4.4.5",
        "sometimes having a static person is good enough to get a relatively high MSE",
        reason=(
            "a cause the pipeline cannot isolate: the prediction tables have errors only, no "
            "measure of how much a prediction moves"
        ),
    ),
    Statement(
        "4.4.5",
        "The MSEs for KL Factors smaller than ... are higher than the ones of the LSTM decoder "
        "model, though not by a huge amount",
        "pred_kl_linear_higher",
    ),
    Statement(
        "4.4.5",
        "the error seems to be higher for a VAE without KL Loss than for an AE with a very similar"
        " architecture",
        "pred_vae_without_kl_worse",
    ),
    Statement(
        "4.4.5",
        "The main reason for this is the random sampling that is performed after the linear layers"
        " of the VAE output a mean and variance",
        reason=(
            "a cause the pipeline cannot isolate: no VAE space is run without the encoder's "
            "sampling"
        ),
    ),
    Statement(
        "4.4.6",
        "seem to confirm our speculations ... on why higher KL Factors lead to higher MSEs in pure"
        " AE reconstruction and lower MSE in ProMP prediction",
        reason=(
            "the thesis' own sample pictures: one predicted throw per KL factor (figures 4.14, "
            "4.15)"
        ),
    ),
    Statement(
        "4.4.6",
        "If the whole KL Loss is added to the total Loss in training, you can end up with very "
        "stiff predictions",
        reason=(
            "the thesis' own sample pictures; the prediction tables have no measure of how much a "
            "prediction moves"
        ),
    ),
    Statement(
        "4.4.6",
        "This is the case because the VAE learns to prioritize the latent space over the "
        "reconstructed joint space",
        reason=(
            "a cause the pipeline cannot isolate: the latent and the joint-space loss terms are "
            "not compared"
        ),
    ),
    Statement(
        "4.4.6",
        "The skeletons of the LSTM decoder are much more coherent and remain the same size "
        "throughout the whole motion",
        reason=(
            "the thesis' own sample pictures (one prediction per model); in generated motion this "
            "is gen_linear_stretch"
        ),
    ),
    Statement(
        "4.4.7",
        "Both have good reconstructions from the first frame on. Both have the arch of the arm "
        "movement at around the same time, and both kind of stop working",
        reason="the thesis' own sample pictures: one predicted throw per model (figure 4.16)",
    ),
    Statement(
        "4.4.7",
        "Our best guess as to why this happens is because most demonstrations were finished at "
        "around that time",
        reason="a cause the pipeline cannot isolate: the demonstrations' lengths are not varied",
    ),
    Statement(
        "4.4.7",
        "The RNN also suffers from the problem of random initialization at the beginning",
        "ae_rnn_first_frames",
    ),
    Statement(
        "4.4.7",
        "The main difference we noticed between using AEs and VAEs is that VAEs are a lot more "
        "static",
        reason=(
            "the thesis' own sample pictures (figure 4.17); in generated motion this is "
            "gen_vae_static"
        ),
    ),
    Statement(
        "4.4.7",
        "Here the linear decoder helps a little bit. ... although not anatomically correct, "
        "because the arm gets a lot longer",
        "gen_linear_stretch",
    ),
    Statement(
        "4.4.7",
        "Even though the models with the Linear decoder don't do a whole lot better than the other"
        " models, in fact, they do worse in most cases",
        "pred_promp_prefers_lstm_decoder",
    ),
    Statement(
        "4.4.7",
        "sequences could be decoded multiple times and each time the result would be the same. For"
        " all of the RNN based models, this is not the case",
        "ae_decode_spread",
    ),
    Statement(
        "4.4.7",
        "can actually make the difference between an awful reconstruction and a good one",
        reason=(
            "judged by eye: no size of the decoding spread is named that makes a reconstruction "
            "awful"
        ),
    ),
    Statement(
        "4.4.7",
        "Notice how the models not using a linear decoder are more stable in the body size",
        "gen_linear_stretch",
    ),
    Statement(
        "4.4.7",
        "but the first few frames are messed up",
        "ae_lstm_first_frames",
    ),
    Statement(
        "4.4.8",
        "concluded that small amounts of KL Loss work best",
        reason=(
            "the thesis' own sample pictures (figures 4.14, 4.15): no measure of how usable a "
            "prediction is"
        ),
    ),
    Statement(
        "4.4.8",
        "it seems like using LSTMs as a decoder for predictions is the way to go",
        "pred_promp_prefers_lstm_decoder",
    ),
    Statement(
        "4.4.8",
        "multiple decodings result in the same sequence every time",
        "ae_decode_spread",
    ),
    Statement(
        "4.4.8",
        "The second most likely won't matter and could be a disadvantage depending on the "
        "circumstance",
        reason=(
            "a speculation the pipeline cannot test: no use of the decodings' spread is measured"
        ),
    ),
)
