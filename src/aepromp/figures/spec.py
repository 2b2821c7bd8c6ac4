"""What a figure of the registry is (:class:`FigureSpec`), the report sections, and the
builders of the specs that several figures share (the baseline comparisons, the prediction
and generation pictures, the 2D latent pictures). :mod:`aepromp.figures.registry` lists
the figures.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

#: Report categories, in the order of the thesis.
SECTION_DATA = "4.1-4.2 Data"
SECTION_AUTOENCODERS = "4.3 Autoencoders"
SECTION_PREDICTION = "4.4 Movement prediction"
SECTION_GENERATION = "4.5 Motion generation"
SECTION_FUTURE = "Future work (thesis chapters 5 and 6)"
SECTION_PRIMITIVES = "Movement primitives side by side (ours)"


@dataclass(frozen=True)
class FigureSpec:
    """One figure of the pipeline.

    ``id``: thesis number (``fig4_2``, ``figA_1``) or a new name; the rule name.
    ``file``: file name in ``results/figures`` without ``.png``; ``{action}`` stands for
        the name of a single-action figure's action (:func:`aepromp.actions.action_slug`).
    ``section``: the report category (a thesis section).
    ``tables``: names of the tables it reads (``figures.smk`` maps them to rule outputs).
    ``draw``: its draw function, ``"<module>.<function>"`` of :mod:`aepromp.figures`; it
        turns :class:`aepromp.figures.draw.FigureInputs` (and ``params``) into
        :class:`aepromp.figures.draw.Drawn`.
    ``caption``: the caption template, filled from ``Drawn.facts``.
    ``settings``: dotted config keys it reads (only these re-run it when changed).
    ``single_action``: it shows the one action ``figures.actions[id]``.
    ``params``: the draw function's keyword arguments (e.g. the spaces of a comparison).
    ``min_actions``: it is only drawn with at least this many ``data.actions``.
    """

    id: str
    file: str
    section: str
    tables: tuple[str, ...]
    draw: str
    caption: str
    settings: tuple[str, ...] = ()
    single_action: bool = False
    params: Mapping[str, Any] = field(default_factory=dict)
    min_actions: int = 1


# ---------------------------------------------------------------- spec builders


def comparison_spec(
    figure_id: str, file: str, spaces: Sequence[str], text: str, half: int | None = None
) -> FigureSpec:
    """Thesis figure 4.10/4.11 (``half`` None) or A.4-A.7: the ProMP against the baselines."""
    per_action = half is not None
    scope = "per action ({actions})" if per_action else "over the actions ({actions})"
    return FigureSpec(
        figure_id, file, SECTION_PREDICTION, ("prediction",), "prediction.comparison",
        text + " prediction MSE (m², predicted frames, joint space) of {methods} in the latent "
        "spaces of {spaces} ({seeds} each; the learned baselines trained per seed), after "
        "observing {fractions} of the frames, " + scope + ": the ProMP's sampled estimate "
        "(thesis: mean error of posterior samples) and posterior mean (ours) a panel each, "
        "the deterministic baselines in both. Means over the test trajectories x observed "
        "fractions that every method and estimate scored in one AE's space ({common}); "
        "dots are seeds, diamonds their mean with a 95 % bootstrap interval (min-max below 3 "
        "seeds), each panel names its failure rates. LSTM-3LR: three stacked LSTM layers "
        "(Fragkiadaki et al. 2015); GRU: one residual GRU layer (Martinez et al. 2017); zero "
        "velocity repeats the last observed frame, constant velocity extrapolates its last "
        "change. Failure rates (NaN or diverged): {failure_rates}.",
        params={"spaces": tuple(spaces), "per_action": per_action, "half": half},
        min_actions=2 if half == 1 else 1,
    )  # fmt: skip


def generation_picture_spec(figure_id: str, number: str, finding: str) -> FigureSpec:
    """Thesis figures 4.19-4.21: the generated motions of one action."""
    return FigureSpec(
        figure_id, figure_id + "_generation_{action}", SECTION_GENERATION,
        ("generation_examples", "generation"), "generation.pictures",
        f"Thesis figure {number}: generated *{{action_name}}* ({{action}}) motion of every "
        "generator (AE seed {seed}, first generation seed), {n_frames} frames from the front, "
        "beside a real test motion: the ProMPs sampled without conditioning in the latent "
        "spaces and in joint space, decoded, and LSTM-3LR rolled out from a random first "
        "latent frame. Recognised by the classifier (share of this action's generated "
        "motions): {accuracy}. Bone-length deviation: {bones}. " + finding,
        settings=("generation.examples_seed", "figures.poses_per_strip"), single_action=True,
    )  # fmt: skip


def picture_spec(figure_id: str, number: str, variants: Sequence[str], text: str) -> FigureSpec:
    """A prediction picture (thesis figures 4.14-4.17): ground truth and the predictions of
    ``variants`` (``"joint"``, a main model, or ``"<model>@kl"``: that model at every KL
    factor of ``prediction.pictures.kl_factors``)."""
    return FigureSpec(
        figure_id, figure_id + "_prediction_{action}", SECTION_PREDICTION,
        ("prediction_pictures",), "prediction.pictures",
        f"Thesis figure {number}: " + text + " *{action_name}* ({action}), test sample "
        "{sample_id}: the ground truth and the ProMP's posterior-mean prediction after "
        "observing {k} of {n_frames} frames (observed frames in grey, the prediction starts at "
        "the marker); {strips} (one prediction, one thread). Translucent discs around the "
        "hands (ours, not in the thesis): the radius of the 95 % band of the ProMP's model "
        "variant (its observation noise chosen on the calibration performers; "
        "fig_prediction_reliability).",
        single_action=True, params={"variants": tuple(variants)},
    )  # fmt: skip


def latent2d_spec(figure_id: str, number: str, finding: str) -> FigureSpec:
    """A 2D latent picture (thesis figures 4.6, A.2, A.3) of the action it is configured for."""
    return FigureSpec(
        figure_id, figure_id + "_latent2d_{action}", SECTION_AUTOENCODERS, ("ae_latent2d",),
        "autoencoders.latent2d",
        f"Thesis figure {number}: the 2-dimensional latent trajectories of {{trajectories}} of "
        "*{action_name}* ({action}), one panel per autoencoder trained with a latent dimension "
        "of 2 ({models}); each line becomes more opaque as time goes on, open circles mark the "
        "first and black triangles the last frame. No error bars: every trajectory is drawn. "
        + finding,
        single_action=True,
    )  # fmt: skip


def primitive_specs() -> tuple[FigureSpec, ...]:
    """The figures of the report's section on the primitives side by side (ours,
    :mod:`aepromp.figures.primitives`)."""
    return (
        FigureSpec(
            "fig_start_jump", "fig_start_jump", SECTION_PRIMITIVES, ("prediction",),
            "primitives.start_jump",
            "Not a thesis figure: what a robot that follows a prediction would feel at its "
            "start, per method and space ({spaces}; {seeds}), after observing {fractions} of "
            "the frames: the start jump, the mean over the 25 joints of the distance from "
            "the last observed frame to the first predicted one (m; a frame of the motion "
            "itself moves the joints too), and the velocity jump, the change of velocity "
            "there (m/s, frame differences at align_trim.fps). Posterior mean or deterministic "
            "prediction; a dot per seed (the mean over its ok test trajectories and "
            "actions), diamonds at the mean over seeds. The ProDMP rolls out from the last "
            "observed position and velocity. Means over spaces, seeds and fractions: "
            "{jumps}.",
        ),
    )  # fmt: skip


def future_specs() -> tuple[FigureSpec, ...]:
    """The figures of the report's "Future work" section (thesis chapters 5 and 6,
    :mod:`aepromp.figures.future`): the future work's models beside the thesis' six."""
    return (
        FigureSpec(
            "fig_future_reconstruction", "fig_future_reconstruction", SECTION_FUTURE,
            ("ae_grid", "ae_runs"), "future.reconstruction",
            "Not a thesis figure: the models of the thesis' future work ({future_models}; "
            "chapters 5 and 6, built here) beside its six ({thesis_models}) at the main "
            "setting, {seeds} AE seeds each: the test reconstruction MSE of all frames and of "
            "the first five (thesis: the recurrent decoders' first frames are poor; NLPCA "
            "should keep the linear AE's). NLPCA: the linear AE with a tanh layer more on each "
            "side of its linear bottleneck; Graph AE: the linear encoder and a graph "
            "convolution decoder over the Kinect tree placing each joint from its parent; "
            "Graph AE (FK): the same with unit bone directions and given bone lengths; LSTM VAE "
            "per action: one LSTM VAE per action trained on that action's motion only; Linear "
            "AE (adversarial): the linear AE's training, then its decoder fine-tuned against "
            "a discriminator of real and generated motion. Means over seeds: {summary}.",
        ),
        FigureSpec(
            "fig_future_prediction", "fig_future_prediction", SECTION_FUTURE, ("prediction",),
            "future.prediction",
            "Not a thesis figure: the ProMPs' prediction MSE (m², predicted frames, joint "
            "space; the thesis' estimate, the mean error of posterior samples) in the latent "
            "spaces of the future work's models ({future_models}) beside the thesis' "
            "({thesis_models}), {seeds} AE seeds each, one panel per observed fraction; means "
            "over the {common} test trajectories x observed fractions that every space and seed "
            "scored. Means over seeds: {summary}.",
        ),
        FigureSpec(
            "fig_future_generation", "fig_future_generation", SECTION_FUTURE,
            ("generation", "generation_future"), "future.generation",
            "Not a thesis figure: the motion generated by the ProMPs (7 Gaussian bases, no "
            "conditioning, decoded) in the latent spaces of the future work's models "
            "({future_models}) beside the thesis' ({thesis_models}), {seeds} AE seeds each "
            "(a value: the mean over the generation seeds), all actions, measured as in "
            "fig_generation_quality; dashed: real test motion ({real}). The Graph AE (FK) "
            "gives the bones the mean lengths of the action's demonstrations, so its "
            "bone-length deviation is that of those lengths from the training medians. Means "
            "over seeds: {summary}.",
        ),
        FigureSpec(
            "fig_future_throw", "fig_future_generation_{action}", SECTION_FUTURE,
            ("generation_future_examples", "generation_examples", "generation_future"),
            "future.throw",
            "Not a thesis figure: generated *{action_name}* ({action}) motion of the ProMP in "
            "the latent space of every model of the future work (AE seed {seed}, first "
            "generation seed), {n_frames} frames from the front, beside a real test motion "
            "(the thesis saw the linear decoder stretch the arm in a throw, section 4.4.7). "
            "Recognised by the classifier (share of this action's generated motions): "
            "{accuracy}. Bone-length deviation: {bones}.",
            settings=("generation.examples_seed", "figures.poses_per_strip"),
            single_action=True,
        ),
    )  # fmt: skip
