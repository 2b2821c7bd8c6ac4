"""The registry of figures: every figure the pipeline draws, declared once.

A :class:`~aepromp.figures.spec.FigureSpec` states what a figure is: its id (the thesis
figure number, or a new name), its file, the tables it reads, the config values it uses,
the function that draws it, its caption template and its report section. The Snakemake
rules of ``workflow/rules/figures.smk``, ``rule all``, the choices of ``aepromp plot`` and
the captions of ``snakemake --report`` are all generated from :data:`FIGURES`.

Captions are :meth:`str.format` templates whose fields the figure's draw function fills
from the data it drew and the config values it was given (:mod:`aepromp.figures.facts`), so
that no caption states a number that the config can change. A figure that shows one action
takes it from ``figures.actions[<id>]``; when that action is not among ``data.actions`` the
figure is left out of ``rule all``, and drawing it anyway gives a placeholder that says why.

Importing this module is cheap (Snakemake does it when it parses the workflow): a spec
names its draw function as ``"<module>.<function>"`` of :mod:`aepromp.figures`, imported
only when the figure is drawn (:func:`aepromp.figures.draw.draw_figure`).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ..actions import action_slug
from .spec import (
    SECTION_AUTOENCODERS,
    SECTION_DATA,
    SECTION_FUTURE,
    SECTION_GENERATION,
    SECTION_PREDICTION,
    FigureSpec,
    comparison_spec,
    future_specs,
    generation_picture_spec,
    latent2d_spec,
    picture_spec,
    primitive_specs,
)

__all__ = ["FIGURES", "SECTION_AUTOENCODERS", "SECTION_DATA", "SECTION_FUTURE",
           "SECTION_GENERATION", "SECTION_PREDICTION", "FigureSpec", "figure_action", "figure_file",
           "figure_settings", "wanted_figures"]  # fmt: skip


# ---------------------------------------------------------------- the registry


FIGURES: dict[str, FigureSpec] = {
    spec.id: spec
    for spec in (
        FigureSpec(
            "filter_summary", "filter_summary", SECTION_DATA, ("filter_summary",),
            "data.filter_summary",
            "Samples per action ({actions}) and filter outcome: ``kept``, or the reason a "
            "sample was dropped. Every input file is counted once: {n_kept} of {n_samples} "
            "samples were kept; dropped: {reasons}.",
        ),
        FigureSpec(
            "data_realism", "data_realism", SECTION_DATA, ("data_realism",), "data.data_realism",
            "Kinect realism of the {source} data: per-sample statistics of the main body of "
            "{n_samples} kept samples ({actions}): bone-length variation, jitter (distance to "
            "the centred 5-frame moving average) of all joints and of the hands, joint "
            "acceleration and head-to-feet height of standing performers "
            "(definitions in ``aepromp.realism``). The shaded bands are the ranges measured on "
            "real NTU RGB-D files (``realism.reference`` in the config).",
        ),
        FigureSpec(
            "figA_1", "figA_1_skeleton_samples", SECTION_DATA, ("trajectories", "split"),
            "data.skeleton_samples",
            "Thesis figure A.1: one aligned, idle-trimmed {seq_len}-frame sample per action "
            "({actions}; the first ProMP demonstration of each: {samples}), shown as {n_poses} "
            "poses at evenly spaced frames from the front; colour darkens with time.",
            settings=("figures.poses_per_strip",),
        ),
        FigureSpec(
            "fig4_2", "fig4_2_ae_latent_hidden", SECTION_AUTOENCODERS, ("ae_grid", "ae_runs"),
            "autoencoders.latent_hidden",
            "Thesis figure 4.2: test reconstruction MSE by latent dimension (x: {latent}) and "
            "hidden dimension (y: {hidden}), one heatmap per autoencoder ({models}), at batch "
            "size {batch_size}, sequence length {seq_len}, KL factor {kl_factor} (variational "
            "models), decoder initial state {init_state} (a linear decoder has none: zeros) "
            "and {epochs} epochs; each cell is the mean "
            "over {seeds} (annotated mean ± sd; the value alone for one seed), on one shared "
            "logarithmic colour scale. The thesis found the linear AE lowest for every "
            "setting, the recurrent models comparable to each other and struggling below a "
            "latent size of six, the LSTM AE Linear better than the LSTM AE and the LSTM VAE "
            "Linear the least stable; it warns that the differences are largely due to random "
            "initialization and keeps a hidden dimension of 60 and a latent dimension of 16.",
        ),
        FigureSpec(
            "fig4_3", "fig4_3_ae_batch_seq", SECTION_AUTOENCODERS, ("ae_grid", "ae_runs"),
            "autoencoders.batch_seq",
            "Thesis figure 4.3: test reconstruction MSE by batch size (y: {batch_size}) and "
            "sequence length (x: {seq_len}) on full-body data, one heatmap per model "
            "({models}) at hidden dimension {hidden}, latent dimension {latent} and {epochs} "
            "epochs; each cell is the mean over {seeds} (annotated mean ± sd; the value alone "
            "for one seed), on a shared logarithmic colour scale. The thesis found the MSE very "
            "high for batch sizes above 40 and best for very small batches, with the RNN doing "
            "well on short sequences where the LSTM still needs time to settle its cell state, "
            "and kept sequence length 50 and batch size 10.",
        ),
        FigureSpec(
            "fig4_4", "fig4_4_kl_lstm_vae", SECTION_AUTOENCODERS, ("ae_grid", "ae_runs"),
            "autoencoders.kl",
            "Thesis figure 4.4: test reconstruction MSE of the LSTM VAE against the KL factor "
            "(the weight of the KL loss; {kl_factor}), on a symmetric-log axis whose shaded "
            "left part holds KL factor 0, at latent {latent}, hidden {hidden} and {epochs} "
            "epochs. Dots are single seeds ({seeds} per factor); the line is their mean with a "
            "95 % bootstrap interval (min-max below 3 seeds). The thesis found the MSE rising "
            "with the influence of the KL loss, with some randomness from initialization and "
            "test sampling, and kept a KL factor of 1e-6 (dashed line, where it is on the grid) "
            "for later experiments.",
            params={"model": "lstm_vae"},
        ),
        FigureSpec(
            "fig4_5", "fig4_5_kl_lstm_vae_linear", SECTION_AUTOENCODERS, ("ae_grid", "ae_runs"),
            "autoencoders.kl",
            "Thesis figure 4.5: as figure 4.4 for the LSTM VAE with the linear decoder (LSTM "
            "VAE Linear): test reconstruction MSE against the KL factor ({kl_factor}; "
            "symmetric-log axis, factor 0 in the shaded left part), single seeds ({seeds} per "
            "factor) as dots and the mean over seeds with a 95 % bootstrap interval (min-max "
            "below 3 seeds). The thesis found it behaving like the LSTM VAE, its MSE growing as "
            "the KL factor rises, and chose a KL factor of 1e-6 (dashed line, where it is on "
            "the grid).",
            params={"model": "lstm_vae_linear"},
        ),
        latent2d_spec(
            "fig4_6", "4.6",
            "For *salute* the thesis found all AEs mapping the demonstrations very similarly, "
            "most ending in the same point, the linear AE with the largest spread, and the LSTM "
            "AE/VAE looking much like their linear-decoder counterparts.",
        ),
        latent2d_spec(
            "figA_2", "A.2",
            "For *throw* the thesis found the LSTM VAE and LSTM VAE Linear ending throws in the "
            "same hook towards the top left as salutes (both motions end by lowering the right "
            "arm), the LSTM AEs less so and the linear and RNN AE least, with the chaotic middle "
            "part differing in all models.",
        ),
        latent2d_spec(
            "figA_3", "A.3",
            "For *hand waving*, the only one of the three actions with many sitting "
            "demonstrations, the thesis found most AEs (perhaps not the LSTM AE) mapping sitting "
            "and standing waves to two separate regions, most clearly the two VAEs with the "
            "sitting variant lower.",
        ),
        FigureSpec(
            "fig_init_state", "fig_init_state_first_frames", SECTION_AUTOENCODERS,
            ("ae_grid", "ae_runs"), "autoencoders.init_state",
            "Not a thesis figure: per-frame test reconstruction MSE (log scale) of the models "
            "with a recurrent decoder ({models}) by the decoder's initial state: random (a new "
            "draw from N(0, I) on every decode, the thesis' decoders and the main setting; the "
            "distribution is not in the thesis), zeros, or learned from the first latent "
            "frame, otherwise at the main setting (latent {latent}, hidden {hidden}, batch "
            "{batch_size}, {epochs} epochs); the lines are the mean over {seeds} with "
            "seaborn's bootstrapped 95 % confidence band (fixed bootstrap seed), and each panel "
            "title gives the mean MSE of the first frames for every state. It tests the "
            "thesis's explanation (sections 4.3.2, 4.4.4 and 4.5) that the first few frames "
            "decoded by the recurrent decoders are poor \"because of the random "
            "initialization\", a disadvantage the linear-decoder models do not have.",
        ),
        FigureSpec(
            "fig_ae_seeds", "fig_ae_main_seeds", SECTION_AUTOENCODERS, ("ae_grid", "ae_runs"),
            "autoencoders.main_seeds",
            "The autoencoders at the main setting of thesis section 4.3.5 ({models}; latent "
            "{latent}, hidden {hidden}, batch {batch_size}, {seq_len} frames, KL factor "
            "{kl_factor}, {epochs} epochs), each trained with {seeds}: test reconstruction MSE "
            "of every seed (grey dots) and the mean with a 95 % bootstrap interval (bootstrap "
            "seed 0). The thesis stresses that the random initialisation of the recurrent "
            "models changes their results; this shows how much.",
        ),
        FigureSpec(
            "fig4_7", "fig4_7_promp_basis", SECTION_PREDICTION, ("prediction",),
            "prediction.basis_sweep",
            "Thesis figure 4.7: prediction MSE (m², joint space) by the number of basis "
            "functions ({n_basis}) and their width ({width}), for the {basis} bases, of the "
            "ProMPs in the spaces of {spaces} (one seed), as the sampled estimate (thesis: the "
            "mean error of posterior samples) and the posterior mean (ours) side by side, "
            "averaged over the actions ({actions}), the observed fractions ({fractions}) and "
            "the test trajectories that both estimates scored at the cell's setting. Marked "
            "cells had predictions that were NaN, diverged (a joint farther than the "
            "configured distance from the skeleton's origin) or failed, annotated with their "
            "failure rate: {n_unstable} of {n_predictions} predictions (failure rates: "
            "{failure_rates}); boxed cells are the thesis settings 25/0.001 "
            "(prediction) and 7/0.05 (generation). The thesis found high degrees with high "
            "widths unstable, the Von Mises basis unusable at low widths, and the recurrent "
            "AEs more tolerant of the settings.",
        ),
        FigureSpec(
            "fig4_8", "fig4_8_prediction_time", SECTION_PREDICTION, ("prediction_timing",),
            "prediction.timing",
            "Thesis figure 4.8: wall time to predict one 50-frame trajectory per space, like "
            "for like: every method encodes the observed frames, predicts and decodes; the "
            "ProMP's full path conditions on the observed frames and then draws a posterior "
            "sample (the thesis' prediction and timing), the baselines roll out; darker: the "
            "ProMP through our cached affine map of the posterior mean. One at a time (median "
            "of {repeats} calls after a warm-up, {threads} thread) and batched over all test "
            "trajectories (per trajectory), log scale, for {observed} observed frames. From {k} "
            "frames, one at a time, full path: {medians}; cached map: {cached}. {reference}; "
            "the horizontal lines are the thesis' measurements (about 5 s in joint space, "
            "0.1 s with an AE).",
        ),
        FigureSpec(
            "fig4_9", "fig4_9_prediction_per_ae", SECTION_PREDICTION, ("prediction",),
            "prediction.per_action",
            "Thesis figure 4.9: prediction MSE (m², joint space, predicted frames only) per "
            "action and space ({spaces}; {seeds} each, dots) after observing {fractions} of the "
            "frames ({observed}), for the sampled estimate (thesis: the mean error of "
            "posterior samples) and the posterior mean (ours) in panels of their own; mean "
            "over the {common} test trajectories x observed fractions that every space and "
            "estimate scored, then over seeds with a 95 % bootstrap interval. "
            "{n_unstable} of {n_predictions} predictions were not scored (NaN or diverged; "
            "failure rates: {failure_rates}). The thesis found "
            "the error falling from 8 % to 60 % observed, hand waving and taking a selfie "
            "hardest, drink water easiest, and the LSTM VAE spaces best.",
        ),
        FigureSpec(
            "fig4_12", "fig4_12_kl_prediction_lstm_vae", SECTION_PREDICTION, ("prediction",),
            "prediction.kl",
            "Thesis figure 4.12: prediction MSE (m²) per action of the ProMPs in the spaces of "
            "LSTM VAEs trained with KL factors {kl_factors} ({seeds} each), after observing "
            "{fractions} of the frames, for the sampled estimate (thesis: the mean error of "
            "posterior samples) and the posterior mean (ours) in panels of their own; dots are "
            "seeds (the mean over the {common} test trajectories x observed fractions that "
            "every KL factor and estimate scored), lines their mean with a 95 % "
            "bootstrap interval (min-max below 3 seeds). Failure rates (NaN or diverged): "
            "{failure_rates}. The thesis found the "
            "opposite trend to reconstruction: the more KL loss, the lower the prediction error.",
            params={"model": "lstm_vae"},
        ),
        FigureSpec(
            "fig4_13", "fig4_13_kl_prediction_lstm_vae_linear", SECTION_PREDICTION,
            ("prediction",), "prediction.kl",
            "Thesis figure 4.13: as figure 4.12 for the LSTM VAE Linear (KL factors "
            "{kl_factors}; {seeds} each; {fractions} observed; means over the {common} "
            "trajectories that every KL factor and estimate scored; failure rates: "
            "{failure_rates}). The thesis drew the same conclusion, with "
            "higher errors than the LSTM decoder below a KL factor of 1e-5.",
            params={"model": "lstm_vae_linear"},
        ),
        picture_spec(
            "fig4_14", "4.14", ["lstm_vae@kl"],
            "predictions in the latent spaces of LSTM VAEs trained with different KL factors, of",
        ),
        picture_spec(
            "fig4_15", "4.15", ["lstm_vae_linear@kl"],
            "as figure 4.14 with the linear decoder (LSTM VAE Linear), for",
        ),
        picture_spec(
            "fig4_16", "4.16", ["joint", "linear", "rnn"],
            "predictions of the joint-space ProMP and the ProMPs of the linear and the RNN AE, of",
        ),
        picture_spec(
            "fig4_17", "4.17", ["lstm", "lstm_vae", "lstm_ae_linear", "lstm_vae_linear"],
            "predictions of the ProMPs of the four LSTM-based AEs, of",
        ),
        comparison_spec(
            "fig4_10", "fig4_10_baselines_lstm_decoders", ["lstm", "lstm_vae"],
            "Thesis figure 4.10: the ProMP against the baselines with LSTM decoders:",
        ),
        comparison_spec(
            "fig4_11", "fig4_11_baselines_linear_decoders", ["lstm_ae_linear", "lstm_vae_linear"],
            "Thesis figure 4.11: the ProMP against the baselines with linear decoders:",
        ),
        comparison_spec(
            "figA_4", "figA_4_baselines_lstm_decoders_actions", ["lstm", "lstm_vae"],
            "Thesis figure A.4 (first half of the actions): as figure 4.10,", half=0,
        ),
        comparison_spec(
            "figA_5", "figA_5_baselines_lstm_decoders_actions", ["lstm", "lstm_vae"],
            "Thesis figure A.5 (the other actions): as figure 4.10,", half=1,
        ),
        comparison_spec(
            "figA_6", "figA_6_baselines_linear_decoders_actions",
            ["lstm_ae_linear", "lstm_vae_linear"],
            "Thesis figure A.6 (first half of the actions): as figure 4.11,", half=0,
        ),
        comparison_spec(
            "figA_7", "figA_7_baselines_linear_decoders_actions",
            ["lstm_ae_linear", "lstm_vae_linear"],
            "Thesis figure A.7 (the other actions): as figure 4.11,", half=1,
        ),
        FigureSpec(
            "fig4_18", "fig4_18_generation_time", SECTION_GENERATION, ("generation_timing",),
            "generation.timing",
            "Thesis figure 4.18: wall time to generate one 50-frame motion per generator "
            "(sample the fitted ProMP, or roll out LSTM-3LR from a random first frame, then "
            "decode), one at a time (median of {repeats} calls after a warm-up, {threads} "
            "thread) and {batch} at once (per motion), log scale; the dashed line is the "
            "joint-space ProMP, the reference. One at a time: {medians}. "
            "The thesis found generation much faster than prediction (no conditioning, 7 "
            "instead of 25 bases) and the AE-ProMPs faster than LSTM-3LR.",
        ),
        generation_picture_spec(
            "fig4_19", "4.19",
            "The thesis found the linear and LSTM-AE-linear decoders good right away but "
            "conservative, and throw the hardest action for them.",
        ),
        generation_picture_spec(
            "fig4_20", "4.20",
            "The thesis found the VAEs more static than the other models.",
        ),
        generation_picture_spec(
            "fig4_21", "4.21",
            "The thesis saw salutes without recognisable movement (LSTM AE Linear) and "
            "LSTM-3LR with an LSTM decoder barely of human shape.",
        ),
        FigureSpec(
            "fig_generation_quality", "fig_generation_quality", SECTION_GENERATION,
            ("generation", "classifier_accuracy"), "generation.quality",
            "Not a thesis figure: generated motion measured as in the action-conditioned "
            "generation literature (ACTOR, Petrovich et al. 2021), over all actions "
            "({actions}); dots are AE seeds ({seeds}) x generation seeds "
            "({generation_seeds}), diamonds their mean with its 95 % interval (bootstrap; "
            "min-max below three values; the columns mean, ci_low, ci_high of "
            "generation.parquet). Every set is measured "
            "against the real test motion of one half of the test performers (drawn per "
            "generation seed) with as many motions per action as the other half, which is "
            "the real row (dashed lines: FID {real_fid}, KID {real_kid}). Features: a GRU "
            "action classifier (Guo et al. 2020) of the joints' positions and velocities, "
            "stopped early on held-out training performers, with label smoothing and "
            "dropout; it recognises {val_accuracy} of the validation and {test_accuracy} of "
            "the test motion, {saturated} of its test "
            "features are saturated (|f| > 0.99). KID is unbiased (Binkowski et al. 2018); "
            "precision and recall (Kynkaanniemi et al. 2019) and density and coverage (Naeem "
            "et al. 2020) use {k} nearest neighbours (``generation.nearest_k``); diversity "
            "is the mean feature distance of {pairs} random pairs, multimodality that of "
            "same-action pairs. Skeleton: bone-length deviation relative to the training "
            "median bone lengths, jerk (third difference x fps³), mean joint speed, range of "
            "motion (per joint the norm of its extent over the motion) and the seated share. "
            "Memorisation: the mean distance (MPJPE) to the nearest ProMP demonstration and "
            "to the nearest reference motion, and their ratio. FID: {fid}. KID: {kid}. "
            "Precision: {precision}. Recall: {recall}.",
            ("generation.nearest_k",),
        ),
        FigureSpec(
            "fig_generation_magnitude", "fig_generation_magnitude", SECTION_GENERATION,
            ("generation",), "generation.magnitude",
            "Not a thesis figure: how much the generated motion moves, per action ({actions}) "
            "and over all: the mean joint speed (first difference x fps) and the range of "
            "motion (per joint the norm of its extent over the motion, mean over joints and "
            "motions); dots are AE seeds x generation seeds, diamonds their mean with its "
            "95 % interval, dashed lines real test motion. The thesis (4.5) saw the VAEs' "
            "motion \"more static\" and the linear decoders' \"more conservative in how far "
            "they move\". Range of motion as a share of real motion's, all actions: {range}. "
            "Mean joint speed: {speed}.",
        ),
        FigureSpec(
            "fig_metric_sensitivity", "fig_metric_sensitivity", SECTION_GENERATION,
            ("metric_sensitivity",), "generation.sensitivity",
            "Not a thesis figure: does a quality metric measure what it claims? Real test "
            "motion of one half of the test performers, corrupted at graded strengths (joint "
            "noise, a monotone random time warp, the right arm's bones stretched, mode "
            "dropping: motions replaced by copies of three, copies of the ProMP "
            "demonstrations, blending toward a static mean pose, time reversal), measured "
            "against the other half exactly like a generator; lines are means over "
            "{generation_seeds} generation seeds with 95 % intervals. Arrows mark the metrics "
            "that should respond to a corruption and the direction, stated before measuring "
            "(aepromp.generation.sensitivity.EXPECTED); green panels respond monotonically "
            "(paired with the uncorrupted value of the same seed, up to the intervals, and "
            "beyond zero at the strongest corruption), red ones do not. {failing}.",
        ),
        FigureSpec(
            "fig_calibration", "fig_prediction_calibration", SECTION_PREDICTION, ("prediction",),
            "prediction.calibration",
            "Not a thesis figure: calibration of the ProMP's raw predictive distribution "
            "(variant raw: the posterior as the thesis fits it, without observation noise) in "
            "the spaces of {spaces}, after observing {fractions} of the frames. In joint space "
            "the posterior gives every predicted coordinate a Gaussian; in a latent space the "
            "Gaussian is fitted to the decoded posterior samples (mean and variance per "
            "coordinate). Shown: the fraction of true coordinates inside the central 50 % and "
            "95 % intervals (a calibrated predictor gives 0.50 and 0.95, dashed), the mean "
            "negative log-likelihood of the truth and the mean CRPS (m) per coordinate. Means: "
            "joint space {joint}; latent spaces {latent}. The deterministic baselines "
            "({deterministic}) have no predictive distribution: their raw rows say so (status "
            "deterministic). The ProMP with its observation noise (variant model) and the "
            "split-conformal intervals of every method are in fig_prediction_reliability and "
            "fig_prediction_sharpness.",
        ),
        FigureSpec(
            "fig_reliability", "fig_prediction_reliability", SECTION_PREDICTION,
            ("prediction",), "prediction.reliability",
            "Not a thesis figure: reliability diagram of the ProMP's predictive distributions "
            "in the spaces of {spaces} ({seeds} each), after observing {fractions} of the "
            "frames: the empirical coverage of the central interval of each nominal level "
            "({levels}), i.e. the fraction of a test trajectory's predicted coordinates inside "
            "it, averaged over the ok test trajectories and then over seeds (error bars: "
            "{interval} over seeds), one line per space, one panel per variant and observed "
            "fraction. On the dashed diagonal a distribution is calibrated; below it, it is "
            "overconfident. Variants: raw, the posterior as the thesis fits it (joint space: its "
            "Gaussian; latent spaces: the Gaussian of the decoded posterior samples); model, "
            "the ProMP with its observation noise Sigma_y (thesis eq. 2.13), noise scale and "
            "shrinkage chosen on the calibration performers; conformal, split-conformal "
            "intervals from the calibration performers' scores. Coverage of the 50 % and 95 % "
            "intervals (nominal 0.50 and 0.95), mean over spaces and observed fractions (and "
            "the space farthest from nominal): {coverage}.",
        ),
        FigureSpec(
            "fig_sharpness", "fig_prediction_sharpness", SECTION_PREDICTION, ("prediction",),
            "prediction.sharpness",
            "Not a thesis figure: the sharpness-calibration trade-off of the 95 % predictive "
            "intervals: their mean full width per coordinate (m) against their coverage (the "
            "fraction of a test trajectory's predicted coordinates inside), after observing "
            "{fractions} of the frames (a panel each), in the spaces of {spaces} (marker). "
            "Colour: the ProMP's raw posterior, the ProMP with its observation noise (model) "
            "and split-conformal intervals around the ProMP and the baselines ({baselines}; "
            "having no predictive distribution, they have conformal intervals only), "
            "calibrated on the calibration performers. Points are means over the ok test "
            "trajectories, then over seeds ({seeds}; error bars: {interval} over seeds); "
            "nominal 0.95 dashed, the band {band} shaded. Narrow inside the band is best. "
            "Narrowest interval with a coverage within {band}: {narrowest}.",
        ),
        FigureSpec(
            "fig_prediction_horizon", "fig_prediction_horizon", SECTION_PREDICTION,
            ("prediction",), "prediction.horizon",
            "Not a thesis figure: prediction MSE (m², posterior mean) of each predicted frame "
            "against its distance from the last observed frame, per space ({spaces}; {seeds}), "
            "after observing {fractions} of the frames; mean over actions, test trajectories "
            "and seeds with a 95 % band (mean +- 1.96 standard errors: hundreds of values per "
            "point, where a bootstrap band is the same). The motion-prediction literature "
            "reports this curve (Martinez et al. 2017: 80-400 ms, that is 2-12 frames at 30 fps). "
            "Start jumps (the first predicted frame against the last observed one, "
            "fig_start_jump; means over spaces, seeds and fractions): {jumps}.",
        ),
        *primitive_specs(),
        *future_specs(),
        FigureSpec(
            "claims", "fig_claims", "Claims of the thesis", ("claims",), "claims.claims",
            "The {n_claims} claims checked (claims.parquet): the mean effect over the units (AE "
            "seeds, else grid cells or timed models) and its 95 % t-interval, in units of the "
            "claim's margin (the smallest effect that matters) from its threshold (dashed). "
            "Holds if the interval lies beyond the margin on the claimed side (right), does not "
            "hold if beyond it on the other side, no meaningful difference if within the "
            "margin (shaded), else inconclusive; an equivalence claim holds within the margin "
            "({n_not_measured} not measured). {verdicts}.",
        ),
    )
}  # fmt: skip


# ---------------------------------------------------------------- config and files


def _lookup(config: Mapping[str, Any], key: str) -> Any:
    value: Any = config
    for part in key.split("."):
        value = value[part]
    return value


def figure_action(spec: FigureSpec, config: Mapping[str, Any]) -> str | None:
    """The action a single-action figure shows (``figures.actions``), or None."""
    if not spec.single_action:
        return None
    return config.get("figures", {}).get("actions", {}).get(spec.id)


def figure_file(spec: FigureSpec, config: Mapping[str, Any]) -> str | None:
    """The figure's file name (without ``.png``); None for a single-action figure that has
    no action in ``figures.actions``."""
    if not spec.single_action:
        return spec.file
    action = figure_action(spec, config)
    return spec.file.format(action=action_slug(action)) if action else None


def figure_settings(spec: FigureSpec, config: Mapping[str, Any]) -> dict[str, Any]:
    """The config values the figure reads (its ``settings``; for single-action figures also
    ``action`` and ``data.actions``), as ``aepromp plot --settings`` takes them."""
    settings = {key: _lookup(config, key) for key in spec.settings}
    if spec.single_action:
        settings["action"] = figure_action(spec, config)
        settings["data.actions"] = list(config["data"]["actions"])
    return settings


def wanted_figures(config: Mapping[str, Any]) -> list[str]:
    """File names (without ``.png``) of the figures ``rule all`` builds: every figure but
    the single-action ones whose action is not configured or not among ``data.actions``,
    those that need more actions than configured, and those of the future work when
    ``autoencoders.future.models`` is empty."""
    wanted = []
    for spec in FIGURES.values():
        action = figure_action(spec, config)
        if spec.single_action and action not in config["data"]["actions"]:
            continue
        if len(config["data"]["actions"]) < spec.min_actions:
            continue
        if spec.section == SECTION_FUTURE and not config["autoencoders"]["future"]["models"]:
            continue
        wanted.append(str(figure_file(spec, config)))
    return wanted
