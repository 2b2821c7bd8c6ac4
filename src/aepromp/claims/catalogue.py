"""The catalogue of the thesis' result statements (sections 4.3-4.5, 5 and 6): each is a
claim of :data:`aepromp.claims.CLAIMS` or marked not checkable, with the reason.

A test (tests/test_claims.py) keeps the catalogue and the registry in step: every claim of
the registry but ours is in the catalogue, every claim the catalogue names is in the
registry, and every statement without a claim says why it cannot be checked.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Statement:
    """One result statement of the thesis: its ``section``, its words (``quote``, short:
    the clause that makes the statement), and the ``claim`` id that checks it, or ``None``
    with the ``reason`` it is not checkable."""

    section: str
    quote: str
    claim: str | None = None
    reason: str = ""


CATALOGUE: tuple[Statement, ...] = (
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
    Statement(
        "4.5",
        "All models became faster because there was nothing to encode, and in the case of the "
        "ProMPs also no necessary conditioning",
        "gen_all_faster_than_prediction",
    ),
    Statement(
        "4.5",
        "Now there is a noticeable difference in how fast the different AEs decode",
        "gen_recurrent_decoders_slower",
    ),
    Statement(
        "4.5",
        "Both AE ProMPs outperform the baselines now",
        "gen_faster_than_lstm3lr",
    ),
    Statement(
        "4.5",
        "and still vastly outperform the joint space ProMP",
        "gen_faster_than_joint",
    ),
    Statement(
        "4.5",
        "the AE and the LSTM AE with the linear decoder produce as expected good results right "
        "away",
        "gen_linear_first_frame",
    ),
    Statement(
        "4.5",
        "They also do seem to perform quite good in general",
        reason="judged by eye (figures 4.19-4.21): no quality level is named that counts as good",
    ),
    Statement(
        "4.5",
        "albeit much more conservative in how far they move",
        "gen_linear_conservative",
    ),
    Statement(
        "4.5",
        "the only action the linear decoder models struggled with a lot was the throw action",
        "gen_linear_throw_hardest",
    ),
    Statement(
        "4.5",
        "Most trajectories generated from the LSTM-3LR with an LSTM decoder could barely be "
        "considered of human shape",
        "gen_lstm3lr_inhuman_lstm_decoder",
    ),
    Statement(
        "4.5",
        "The models using an LSTM as an encoder have in common that the size of the human body is "
        "more constant than without using one",
        "gen_lstm_encoder_body_size",
    ),
    Statement(
        "4.5",
        "the movements are more static, meaning that two frames next to each other differ less "
        "than other models",
        "gen_vae_static",
    ),
    Statement(
        "4.5",
        "there isn't any recognizable movement at all, like in the salute motion generated by the "
        "LSTM AE Linear ProMP",
        reason="the thesis' own sample pictures (figure 4.21)",
    ),
    Statement(
        "4.5",
        "This seems to happen more often when the motion doesn't actually have that much movement "
        "in it",
        "gen_static_where_little_moves",
    ),
    Statement(
        "4.5",
        "In terms of MSE it might be cheaper for the model to learn what the best mean standing "
        "pose is",
        reason="a cause the pipeline cannot isolate: the training loss is not split by pose",
    ),
    Statement(
        "4.5",
        "some of the samples retrieved from the ProMPs also look like the movement is performed "
        "while the person is sitting",
        "gen_selfie_seated",
    ),
    Statement(
        "5",
        "The only model that got close to the MSE of the linear AE is the LSTM AE Linear model",
        "ae_lstm_ae_linear_next",
    ),
    Statement(
        "5",
        "far more inconsistent than the full linear AE and strongly depends on the random "
        "initialization of the LSTM",
        "ae_lstm_ae_linear_inconsistent",
    ),
    Statement(
        "5",
        "saw that the variational models map movements into tighter space",
        reason=(
            "a setting the pipeline does not run: the 2-D latent space experiment trains one run "
            "per model (no spread over seeds), and the thesis judges its figures by eye"
        ),
    ),
    Statement(
        "5",
        "One possible way to take advantage of this behavior could be to train action specific "
        "VAEs",
        "future_action_vae",
    ),
    Statement(
        "5",
        "we could not use the Von Mises basis function for the prediction task, because it was "
        "even more unstable for low scale values",
        reason=(
            "a setting the pipeline does not run: von Mises bases are not in the default sweep "
            "(config/paper.yaml only)"
        ),
    ),
    Statement(
        "5",
        "there is not a noticeable difference in generated movements between the two basis "
        "functions",
        reason="a setting the pipeline does not run: the generation uses Gaussian bases only",
    ),
    Statement(
        "5",
        "high KL Factors lead to more restricted motion, but more stable poses",
        reason=(
            "the thesis' own sample pictures (figures 4.14, 4.15); the prediction tables have no "
            "measure of motion"
        ),
    ),
    Statement(
        "5",
        "This reduces the prediction MSE but also reduces the value of the prediction "
        "significantly",
        reason=(
            "judged by eye: the lower error is pred_kl_lstm_vae, the value of a prediction has no "
            "measure"
        ),
    ),
    Statement(
        "5",
        "This nullifies the issue of the numerical instabilities we experienced in the prediction "
        "experiments",
        reason=(
            "a setting the pipeline does not run: the generation uses one basis setting (7 bases, "
            "width 0.05), no sweep"
        ),
    ),
    Statement(
        "5",
        "The conditioning also takes a lot of time, which means that the ProMPs generate motions "
        "faster than they can predict them",
        "gen_faster_than_prediction",
    ),
    Statement(
        "6.1",
        "The idea now would be to use this framework to improve the generative capacity of the "
        "ProMP and the decoder",
        "future_adversarial_fid",
    ),
    Statement(
        "6.2",
        "This could prevent phenomena like the stretching of an arm to perform a throwing motion",
        "future_graph_bones",
    ),
    Statement(
        "6.2",
        "This helps to further encode the dependencies between different bones and joints",
        reason="future work that proposes without predicting a result",
    ),
    Statement(
        "6.3",
        "This would have the advantages of using a linear AE with ProMP, like good decoding of the"
        " first few frames",
        "future_nlpca",
    ),
)
